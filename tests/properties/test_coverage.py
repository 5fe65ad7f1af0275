"""Every public algorithm module has a property test over generated inputs.

A module counts as covered when one of its public functions is called by name in a property
test (a test function decorated with hypothesis's ``@given``, anywhere under tests/, outside
the two sweeps) or is an image function of the generated-image sweep (test_any_image.py). UNCOVERED lists the modules that have neither yet; the test fails
when a new module arrives without one, and when a listed module gains one (take it off).
"""
import ast
import functools
import importlib
import pkgutil
import re
from pathlib import Path

import pytest

import cvlib
from _sweep import NOT_ALGORITHMS, image_functions

SUPPORT = {"_validate", "geometry", "book", "cli", "doctor", "exercises", "notebooks",
           "classroom"}
# Not yet covered by a property test (empty: every module has one; keep it so for new ones).
UNCOVERED: set = set()
HERE = Path(__file__).parent


def algorithm_modules():
    """(module name, its public function names) for every algorithm module of cvlib."""
    for info in pkgutil.walk_packages(cvlib.__path__, "cvlib."):
        parts = info.name.split(".")
        if (info.ispkg or parts[1] in NOT_ALGORITHMS | SUPPORT
                or any(p.startswith("_") for p in parts[1:])):
            continue
        module = importlib.import_module(info.name)
        names = [n for n in getattr(module, "__all__", []) if callable(getattr(module, n))]
        if names:
            yield info.name, names


@functools.cache
def _property_tests():
    """The source of every @given test function, and the names the image sweep calls."""
    sources = []
    for path in sorted(HERE.parent.rglob("test_*.py")):
        if path.name in {"test_any_image.py", "test_bad_inputs.py", Path(__file__).name}:
            continue
        text = path.read_text()
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.FunctionDef) and any(
                    "given" in ast.unparse(d) for d in node.decorator_list):
                sources.append(ast.get_source_segment(text, node))
    return "\n".join(sources), {q for q, _, _ in image_functions()}


def covered(module, names):
    text, swept = _property_tests()
    if any(re.search(rf"\b{n}\(", text) for n in names):
        return True
    package = module.rsplit(".", 1)[0]
    return any(f"{package}.{n}" in swept or f"{module}.{n}" in swept for n in names)


MODULES = sorted(algorithm_modules())


def test_the_module_list_is_the_library():
    names = {m for m, _ in MODULES}
    assert {"cvlib.hough.circles", "cvlib.tomography.projection", "cvlib.texture.cooccurrence"} <= names
    assert UNCOVERED <= names
    assert len(names) > 80


@pytest.mark.parametrize("module, names", MODULES, ids=[m for m, _ in MODULES])
def test_every_algorithm_module_has_a_property_test(module, names):
    assert covered(module, names) == (module not in UNCOVERED), (
        f"{module}: {'no property test' if module not in UNCOVERED else 'covered now'}")
