"""``cvlib release OUT``: build the student bundle and prove it holds no answers.

The bundle: ``book/``, ``exercises/`` (stubs and notebooks), ``cvlib/`` without the grader,
``tests/`` without the hidden tests, the grading machinery and the benchmarks' test,
``environment.txt``, ``pyproject.toml``, a ``Makefile`` without the maintainers' targets, the
files ``make venv`` and ``make lab`` use (``tools/lab-overrides.json``, ``tools/lab.py``) and a
README for students (``student_readme.md``). Only files git tracks are copied (all files,
outside a git checkout).

:func:`verify` then checks the bundle, and the release fails on any problem:

* no ``solutions/``, no ``tests/exercises/``, no ``cvlib/grading/``;
* no line of any solution block (``solutions/chNN.py`` and the blocks and ``solution-only``
  cells of ``solutions/chNN.ipynb``) and no line of a hidden test anywhere in any file (every
  file is read; notebooks are parsed, so their cells and text outputs are compared line by line);
* complete: every ``make X`` the README names is a target of its Makefile, and every file the
  Makefile uses is there; the library tests and doctests collect from the bundle's own cvlib;
  the registry and notebook-rule tests pass there; every exercise notebook runs (against the
  stubs, whose cells may raise) and so does the front page. ``--verify full`` also runs the
  bundle's whole test suite and nbval of its book.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from .. import exercises

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
TOP_FILES = ("environment.txt", "pyproject.toml", "tools/lab-overrides.json", "tools/lab.py",
             "tests/nbval_sanitize.cfg")
TREES = ("book", "exercises", "tests", "cvlib")
EXCLUDED = ("tests/exercises/", "tests/grading/", "tests/test_exercise_machinery.py",
            "tests/test_bench.py", "tests/browser/", "cvlib/grading/", "tests/hub/",
            "tests/test_deploy.py", "deploy/", "tests/test_lazy_answers.py",
            "tests/test_expect_diagnose.py", "tests/test_wrong_answers.py")
DROPPED_TARGETS = ("exercises", "bench", "notebooks", "test-browser", "site", "hub", "test-hub", "mutation",
                   "wrong-answers", "lab-edit")
MIN_LINE = 20


def _tracked(root: Path) -> list[str] | None:
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=root, capture_output=True,
                             check=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    return [p for p in out.decode().split("\0") if p]


def _files(root: Path) -> list[str]:
    tracked = _tracked(root)
    if tracked is None:
        tracked = [str(p.relative_to(root)) for t in TREES for p in (root / t).rglob("*")
                   if p.is_file() and "__pycache__" not in p.parts]
    return [p for p in tracked if p.split("/")[0] in TREES and not p.startswith(EXCLUDED)
            and "__pycache__" not in p and (root / p).is_file()]


def student_makefile(text: str) -> str:
    """The Makefile without the maintainers' targets and without references to solutions/."""
    lines, skipping = [], False
    for line in text.splitlines():
        target = re.match(r"^([A-Za-z_-]+):", line)
        if target:
            skipping = target.group(1) in DROPPED_TARGETS
            while skipping and lines and lines[-1].startswith("#"):
                lines.pop()  # the comment that introduces a dropped target
        elif skipping and not (line.startswith("\t") or line.strip() == ""):
            skipping = False
        if skipping or re.search(rf"^\s*@echo \"make ({'|'.join(DROPPED_TARGETS)})", line):
            continue
        if line.startswith("NB ?=") or "regenerate exercises/" in line:
            continue
        if line.startswith("\t") and re.search(r"\$\(MAKE\).*\b(" + "|".join(DROPPED_TARGETS)
                                               + r")\b", line):
            continue  # a recipe line that runs a dropped target
        line = re.sub(r"\s*\$\(wildcard solutions/\*\.ipynb\)", "", line)
        line = re.sub(r"\b(" + "|".join(DROPPED_TARGETS) + r") (?=.*\bclean\b)", "", line) \
            if line.startswith(".PHONY") else line
        lines.append(line)
    return "\n".join(lines).rstrip() + "\n"


def build(out: Path, root: Path = ROOT) -> Path:
    """Copy the student bundle into `out` (which must be new or empty)."""
    out = Path(out)
    if out.exists() and any(out.iterdir()):
        raise ValueError(f"{out} is not empty; give a new or empty folder")
    if out.resolve() == root.resolve() or root.resolve() in out.resolve().parents:
        raise ValueError(f"{out} lies inside the repository; give a folder outside it")
    out.mkdir(parents=True, exist_ok=True)
    for rel in _files(root) + [f for f in TOP_FILES if (root / f).is_file()]:
        (out / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(root / rel, out / rel)
    (out / "Makefile").write_text(student_makefile((root / "Makefile").read_text()))
    shutil.copy(HERE / "student_readme.md", out / "README.md")
    refresh_front_page(out)
    return out


def refresh_front_page(bundle: Path) -> None:
    """Re-execute the bundle's ``book/index.ipynb``: its stored coverage table must be the bundle's.

    The front page prints the registry's coverage, and in the bundle an exercise's claim cannot
    resolve (its solution and hidden tests are not there), so the repository's stored table
    would not match what nbval recomputes in the students' ``make test``.
    """
    index = Path(bundle) / "book" / "index.ipynb"
    if not index.exists():
        return
    with tempfile.TemporaryDirectory() as tmp:
        problems = _run([sys.executable, "-m", "cvlib", "run-notebooks", str(index)],
                        Path(bundle), _env(Path(bundle), Path(tmp)), "running book/index.ipynb")
    if problems:
        raise RuntimeError(problems[0])


# --- verification ---------------------------------------------------------------------------

def _norm(line: str) -> str:
    return " ".join(line.split())


def secret_lines(root: Path = ROOT) -> dict[str, str]:
    """``{line: where it comes from}``: what must appear nowhere in the bundle.

    A line of a solution block or of a hidden test is a secret unless the public files
    (everything tracked outside ``solutions/``, ``tests/exercises/`` and the generated
    ``exercises/``) already have it: a generic idiom such as ``for _ in range(n_iter):`` or a
    formula the library itself implements gives nothing away.
    """
    import nbformat
    lines = {_norm(x) for rel in _tracked(root) or []
             if not rel.startswith(("tests/exercises/", "solutions/", "exercises/"))
             and (root / rel).is_file() for x in _text_of(root / rel).splitlines()}
    flat = "\n".join(sorted(lines))

    def public(line):  # some public line has it, whole or inside
        return line in lines or line in flat

    secrets = {}
    for src in sorted((root / "solutions").glob("*.py")):
        for line in exercises.solution_lines(src.read_text(encoding="utf-8"), MIN_LINE):
            if not public(line):
                secrets[line] = f"solutions/{src.name}"
    for src in sorted((root / "solutions").glob("*.ipynb")):
        for cell in nbformat.read(src, as_version=4).cells:
            text = cell.source
            if "solution-only" in (cell.get("metadata", {}).get("tags") or []):
                text = f"{exercises.BEGIN}\n{text}\n{exercises.END}"
            for line in exercises.solution_lines(text, MIN_LINE):
                if not public(line):
                    secrets[line] = f"solutions/{src.name}"
    for src in sorted((root / "tests" / "exercises").rglob("*.py")):
        for line in src.read_text(encoding="utf-8").splitlines():
            line = _norm(line)
            if len(line) >= MIN_LINE and not line.startswith(("#", "import ", "from ")) \
                    and not public(line):
                secrets.setdefault(line, str(src.relative_to(root)))
    return secrets


def _text_of(path: Path) -> str:
    raw = path.read_bytes()
    text = raw.decode("utf-8", errors="replace")
    if path.suffix == ".ipynb":
        try:
            nb = json.loads(text)
        except ValueError:
            return text
        parts = []
        for cell in nb.get("cells", []):
            parts.append("".join(cell.get("source", "")))
            for o in cell.get("outputs", []):
                parts.append("".join(o.get("text", "")))
                parts.append("".join(o.get("data", {}).get("text/plain", "")))
        return "\n".join(parts)
    return text


def scan(bundle: Path, secrets: dict[str, str]) -> list[str]:
    """Every place in `bundle` where a secret line occurs (whole line, or inside a longer one)."""
    found = []
    long_secrets = [s for s in secrets if len(s) >= 30]
    for path in sorted(p for p in Path(bundle).rglob("*") if p.is_file()):
        text = _text_of(path)
        rel = path.relative_to(bundle)
        lines = {_norm(x) for x in text.splitlines()}
        flat = _norm(text)
        for line in sorted(lines & secrets.keys()):
            found.append(f"{rel}: a line from {secrets[line]}: {line[:80]}")
        for line in long_secrets:
            if line not in lines and line in flat:
                found.append(f"{rel}: text from {secrets[line]}: {line[:80]}")
    return found


def _shadow_editable_install(scratch: Path) -> Path:
    """A folder that disables this environment's editable install of cvlib when on PYTHONPATH.

    The editable install's ``.pth`` file imports a finder module that serves ``cvlib.*`` from
    the repository, even for modules missing from the bundle's cvlib. PYTHONPATH comes before
    site-packages, so a module of the same name whose ``install()`` does nothing wins.
    """
    import sysconfig
    shadow = scratch / "shadow"
    shadow.mkdir()
    for finder in Path(sysconfig.get_paths()["purelib"]).glob("__editable__*cvlib*finder.py"):
        (shadow / finder.name).write_text("def install():\n    pass\n")
    return shadow


def _env(bundle: Path, scratch: Path) -> dict:
    path = os.pathsep.join([str(bundle), str(_shadow_editable_install(scratch))])
    env = dict(os.environ, PYTHONPATH=path, PYTHONDONTWRITEBYTECODE="1",
               MPLCONFIGDIR=str(scratch / "mpl"), IPYTHONDIR=str(scratch / "ipython"),
               JUPYTER_PLATFORM_DIRS="1", JUPYTER_RUNTIME_DIR=str(scratch / "runtime"),
               PYDEVD_DISABLE_FILE_VALIDATION="1")
    return env


def _run(cmd, bundle: Path, env: dict, what: str, timeout=1800) -> list[str]:
    r = subprocess.run(cmd, cwd=bundle, env=env, capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        tail = (r.stdout + r.stderr).strip().splitlines()[-15:]
        return [f"{what} failed (exit status {r.returncode}):\n    " + "\n    ".join(tail)]
    return []


def complete(bundle: Path, full: bool = False) -> list[str]:
    """What is missing or broken in the bundle (runs its tests and notebooks in a scratch env)."""
    bundle = Path(bundle).resolve()
    problems = []
    makefile = (bundle / "Makefile").read_text()
    targets = set(re.findall(r"^([A-Za-z_-]+):", makefile, re.M))
    for target in sorted(set(re.findall(r"\bmake ([a-z][a-z-]*)", (bundle / "README.md")
                                        .read_text()))):
        if target not in targets:
            problems.append(f"README.md names `make {target}`, which the Makefile lacks")
    if "solutions" in makefile:
        problems.append("the Makefile still mentions solutions/")
    used_files = re.findall(r"(?<![\w/$])((?:tools|tests|book)/[\w.-]+\.\w+)", makefile)
    for used in sorted(set(used_files)):
        if not (bundle / used).exists():
            problems.append(f"the Makefile uses {used}, which the bundle lacks")
    for needed in ("book/index.ipynb", "environment.txt", "pyproject.toml", "cvlib/__init__.py",
                   "tools/lab-overrides.json"):
        if not (bundle / needed).exists():
            problems.append(f"{needed} is missing")
    if not list((bundle / "exercises").glob("ch[0-9][0-9].py")):
        problems.append("exercises/ holds no chapter module")
    with tempfile.TemporaryDirectory() as tmp:
        scratch = Path(tmp)
        env = _env(bundle, scratch)
        py = [sys.executable, "-m"]
        pytest = py + ["pytest", "-p", "no:cacheprovider", "-q", "--rootdir", str(bundle),
                       "-c", str(bundle / "pyproject.toml")]
        problems += _run(py + ["cvlib", "where", "ex-2.1"], bundle, env, "`cvlib where`")
        probe = ("import sys, cvlib, importlib.util as u; sys.exit(not cvlib.__file__"
                 ".startswith(sys.argv[1]) or u.find_spec('cvlib.grading') is not None)")
        problems += _run([sys.executable, "-c", probe, str(bundle)], bundle, env,
                         "importing the bundle's own cvlib")
        problems += _run(pytest + ["--collect-only", "tests", "cvlib", "--doctest-modules"],
                         bundle, env, "collecting the library tests")
        problems += _run(pytest + ["tests/test_book_registry.py", "tests/test_notebooks.py"],
                         bundle, env, "the registry and notebook-rule tests")
        for nb in sorted((bundle / "exercises").glob("*.ipynb")) + [bundle / "book/index.ipynb"]:
            copy = scratch / nb.parent.name / nb.name
            copy.parent.mkdir(exist_ok=True)
            if nb.parent.name == "exercises":  # the kernel imports chNN from beside the notebook
                for module in nb.parent.glob("ch[0-9][0-9].py"):
                    shutil.copy(module, copy.parent / module.name)
            shutil.copy(nb, copy)
            problems += _run(py + ["cvlib", "run-notebooks", str(copy)], bundle, env,
                             f"running {nb.relative_to(bundle)}")
        if full:
            problems += _run(pytest + ["tests", "cvlib", "--doctest-modules"], bundle, env,
                             "the bundle's test suite", timeout=7200)
            problems += _run(pytest + ["--nbval", "--nbval-current-env", "--nbval-sanitize-with",
                                       "tests/nbval_sanitize.cfg", "-p", "tests.nbval_numeric",
                                       "book"], bundle, env,
                             "nbval of the book", timeout=7200)
    for junk in (".hypothesis", ".pytest_cache"):
        shutil.rmtree(bundle / junk, ignore_errors=True)
    return problems


def verify(bundle: Path, root: Path = ROOT, mode: str = "quick") -> list[str]:
    """Everything wrong with the bundle: forbidden folders, leaked text, incompleteness."""
    bundle = Path(bundle)
    problems = [f"{p} is in the bundle" for p in ("solutions", "tests/exercises",
                                                  "cvlib/grading") if (bundle / p).exists()]
    problems += scan(bundle, secret_lines(root))
    if mode != "none":
        problems += complete(bundle, full=mode == "full")
    return problems


def release(out, root: Path = ROOT, mode: str = "quick") -> list[str]:
    """Build the bundle in `out` and verify it; returns the problems (empty: a good release)."""
    return verify(build(out, root), root, mode)


def main(args) -> int:
    try:
        problems = release(Path(args.out), mode=args.verify)
    except (ValueError, RuntimeError) as exc:
        print(f"cvlib release: {exc}", file=sys.stderr)
        return 2
    for p in problems:
        print(f"PROBLEM: {p}", file=sys.stderr)
    if problems:
        print(f"the bundle in {args.out} is NOT fit to hand out ({len(problems)} problems)",
              file=sys.stderr)
        return 1
    n = sum(1 for p in Path(args.out).rglob("*") if p.is_file())
    print(f"student bundle written to {args.out} ({n} files) and verified ({args.verify}): "
          "no solutions, no hidden tests, complete")
    return 0
