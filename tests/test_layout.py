"""The package layout: topic packages, no import cycle, plotting never imported by an algorithm.

The import graph is read from the source with ``ast`` (every ``import``, at module level or
inside a function), so the test does not depend on what importing cvlib happens to load.
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

CVLIB = Path(__file__).resolve().parents[1] / "cvlib"

# Support modules and chapter topics that are one module each; everything else is a package.
TOP_LEVEL_MODULES = {"__init__", "__main__", "_validate", "book", "cli", "doctor", "exercises",
                     "notebooks", "geometry", "contours", "flow", "shading", "pyramids",
                     "representation", "guided_search"}
# Layers above the algorithms: an algorithm module imports none of them.
UPPER = ("cvlib.plot", "cvlib.explore", "cvlib.checks", "cvlib.grading", "cvlib.cli",
         "cvlib.book", "cvlib.exercises", "cvlib.notebooks", "cvlib.doctor",
         "cvlib.classroom")
TOOLING = UPPER + ("cvlib.data", "cvlib.registry", "cvlib.__main__")


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(CVLIB.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _imports(path: Path) -> set[str]:
    """Absolute names of the cvlib modules (or packages) that ``path`` imports."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "cvlib"}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != "cvlib":
                continue
            # `from pkg import x` imports the submodule pkg.x where there is one, else a name of pkg.
            for alias in node.names:
                sub = CVLIB.parent / (target + "." + alias.name).replace(".", "/")
                if sub.with_suffix(".py").exists() or (sub / "__init__.py").exists():
                    found.add(f"{target}.{alias.name}")
                else:
                    found.add(target)
    return found - {name}


@pytest.fixture(scope="module")
def graph() -> dict[str, set[str]]:
    modules = {_module_name(p): p for p in CVLIB.rglob("*.py") if "__pycache__" not in p.parts}
    edges = {}
    for name, path in modules.items():
        # An import of a package means its __init__; map each target onto a known module.
        edges[name] = {t for t in _imports(path) if t in modules}
    return edges


def test_top_level_holds_only_support_modules_and_packages():
    modules = {p.stem for p in CVLIB.glob("*.py")}
    assert modules - TOP_LEVEL_MODULES == set(), "new top-level modules: put them in a topic package"
    packages = [p for p in CVLIB.iterdir() if p.is_dir() and (p / "__init__.py").exists()]
    assert len(packages) >= 20


def test_no_import_cycle(graph):
    # Tarjan's strongly connected components; a component of two or more modules is a cycle.
    index, low, stack, on, cycles = {}, {}, [], set(), []

    def visit(v, counter=[0]):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    assert cycles == []


def test_algorithms_never_import_plotting_or_tooling(graph):
    bad = {}
    for name, targets in graph.items():
        if name == "cvlib" or name.startswith(TOOLING):
            continue
        up = sorted(t for t in targets if t.startswith(UPPER))
        if up:
            bad[name] = up
    assert bad == {}


def test_every_package_reexports_its_modules_public_names():
    import importlib

    for init in sorted(CVLIB.glob("*/__init__.py")):
        pkg = init.parent.name
        if pkg in {"plot", "explore", "checks", "grading", "data", "registry"}:
            continue
        package = importlib.import_module(f"cvlib.{pkg}")
        for mod in sorted(init.parent.glob("[!_]*.py")):
            module = importlib.import_module(f"cvlib.{pkg}.{mod.stem}")
            for public in getattr(module, "__all__", []):
                assert getattr(package, public, None) is getattr(module, public), \
                    f"cvlib.{pkg}.{public} is not cvlib.{pkg}.{mod.stem}.{public}"


def test_the_cycle_detector_finds_a_planted_cycle(tmp_path, monkeypatch):
    # The check above must be able to fail: plant a two-module cycle and look for it.
    a = {"cvlib.x": {"cvlib.y"}, "cvlib.y": {"cvlib.x"}, "cvlib.z": set()}
    with pytest.raises(AssertionError):
        test_no_import_cycle(a)
