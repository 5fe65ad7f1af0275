"""``cvlib doctor``: compare the installed environment with ``environment.txt``."""
from __future__ import annotations

import re
import sys
from importlib import metadata
from pathlib import Path

from .book import ROOT


def _canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def read_pins(path: Path) -> dict[str, str]:
    """``{canonical name: version}`` from a pip requirements file of ``name==version`` lines."""
    pins = {}
    for lineno, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        m = re.fullmatch(r"([A-Za-z0-9][A-Za-z0-9._-]*)(?:\[[^\]]*\])?\s*==\s*([^\s;]+)", line)
        if not m:
            raise ValueError(f"{path}:{lineno}: not an exact pin (name==version): {raw!r}")
        pins[_canonical(m.group(1))] = m.group(2)
    return pins


def installed() -> dict[str, str]:
    """``{canonical name: version}`` of every distribution importable here."""
    return {_canonical(d.metadata["Name"]): d.version for d in metadata.distributions()
            if d.metadata["Name"]}


def diagnose(environment: Path | None = None) -> list[str]:
    """Lines describing every difference; an empty list means the environment is as pinned."""
    environment = environment or ROOT / "environment.txt"
    problems = []
    if sys.version_info[:2] != (3, 11):
        problems.append(f"Python {sys.version.split()[0]} is running; the book is pinned for 3.11")
    pins = read_pins(environment)
    have = installed()
    for name, want in sorted(pins.items()):
        got = have.get(name)
        if got is None:
            problems.append(f"missing   {name}=={want}")
        elif got != want:
            problems.append(f"differs   {name}: installed {got}, pinned {want}")
    ours = _canonical("ballard-brown-cvlib")
    extra = sorted(set(have) - set(pins) - {ours, "pip", "setuptools", "wheel"})
    for name in extra:
        problems.append(f"extra     {name}=={have[name]} (not in environment.txt)")
    if _canonical("cvlib") in have:
        problems.append("conflict  the unrelated PyPI package 'cvlib' is installed; "
                        "uninstall it (pip uninstall cvlib)")
    if ours not in have:
        problems.append("missing   ballard-brown-cvlib (this project; run `make venv`)")
    return problems


def main(args) -> int:
    environment = Path(args.environment) if args.environment else ROOT / "environment.txt"
    problems = diagnose(environment)
    print(f"Python {sys.version.split()[0]} at {sys.executable}")
    if not problems:
        print(f"The environment matches {environment.name} ({len(read_pins(environment))} pins).")
        return 0
    print(f"{len(problems)} difference(s) from {environment.name}:")
    for line in problems:
        print("  " + line)
    print("Fix: `make venv` rebuilds .venv from environment.txt.")
    return 1
