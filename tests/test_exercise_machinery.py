"""Single source: stubs are generated from solutions; hidden tests pass on one, fail on the other."""
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from cvlib import exercises

ROOT = Path(__file__).resolve().parent.parent

SOLUTION = '''"""Chapter 9 exercises."""
import numpy as np


def area(r):
    """Exercise 9.1: the area of a disc of radius `r`."""
    ### BEGIN SOLUTION
    return np.pi * r ** 2
    ### END SOLUTION


def helper(x):
    return x
'''


def test_stub_replaces_each_solution_block_with_a_named_raise():
    stub = exercises.stub_source(SOLUTION, "ch09.py")
    assert "np.pi * r" not in stub
    assert "raise NotImplementedError('Exercise 9.1: the area of a disc of radius `r`.')" in stub
    assert "GENERATED from solutions/ch09.py" in stub
    assert "def helper(x):\n    return x" in stub
    namespace = {}
    exec(compile(stub, "ch09.py", "exec"), namespace)
    with pytest.raises(NotImplementedError, match="Exercise 9.1"):
        namespace["area"](1.0)


@pytest.mark.parametrize("text, message", [
    ("def f():\n    '''Exercise 1.1'''\n    ### BEGIN SOLUTION\n    return 1\n", "never closed"),
    ("def f():\n    '''Exercise 1.1'''\n    return 1\n    ### END SOLUTION\n", "without"),
    ("def f():\n    '''No number.'''\n    ### BEGIN SOLUTION\n    return 1\n    ### END SOLUTION\n",
     "does not cite 'Exercise N.M'"),
])
def test_stub_generation_rejects_malformed_sources(text, message):
    with pytest.raises(ValueError, match=message):
        exercises.stub_source(text, "ch01.py")


def test_committed_exercises_are_up_to_date_with_solutions():
    assert exercises.differences() == []


def test_no_solution_text_leaks_into_the_stubs():
    for src in sorted((ROOT / "solutions").glob("ch*.py")):
        stub = " ".join((ROOT / "exercises" / src.name).read_text().split())
        for line in exercises.solution_lines(src.read_text()):
            assert line not in stub, f"{src.name}: solution line leaked: {line}"


SCAFFOLDED = f"""def f(x):
    '''Exercise 9.1: f.'''
    x = np.asarray(x, dtype=float)
    {exercises.BEGIN}
    x = np.asarray(x, dtype=float)
    # a comment that is long enough
    return np.sqrt(x)   *  2.0 + 1.0
    {exercises.END}
"""


def test_solution_lines_leave_out_scaffolding_and_comments():
    assert exercises.solution_lines(SCAFFOLDED) == {"return np.sqrt(x) * 2.0 + 1.0"}


def test_generated_stub_must_compile():
    # legal Python (the markers are comments), but the stub's raise lands outside the `if`
    text = (f"def f(x):\n    '''Exercise 9.1: f.'''\n    if x:\n{exercises.BEGIN}\n"
            f"        return 1\n{exercises.END}\n    return 2\n")
    with pytest.raises(ValueError, match="does not compile"):
        exercises.stub_source(text, "ch09.py")


def _run_hidden_tests(impl: str, tmp_path: Path) -> ET.Element:
    report = tmp_path / f"{impl}.xml"
    subprocess.run([sys.executable, "-m", "pytest", "tests/exercises", f"--impl={impl}", "-q",
                    "-p", "no:cacheprovider", f"--junitxml={report}"],
                   cwd=ROOT, capture_output=True, text=True, timeout=900)
    return ET.parse(report).getroot()


def test_hidden_tests_fail_one_by_one_on_the_stubs(tmp_path):
    cases = _run_hidden_tests("exercises", tmp_path).iter("testcase")
    outcomes = {}
    for case in cases:
        failed = case.find("failure") is not None or case.find("error") is not None
        outcomes[f"{case.get('classname')}::{case.get('name')}"] = failed
    if not outcomes:
        pytest.skip("no hidden exercise tests yet")
    passed_on_stub = [name for name, failed in outcomes.items() if not failed]
    assert passed_on_stub == [], "these hidden tests do not call the student's code"


def test_consistency_and_stale_files_are_reported(tmp_path):
    import nbformat
    (tmp_path / "solutions").mkdir()
    (tmp_path / "exercises").mkdir()
    (tmp_path / "solutions" / "ch09.py").write_text(SOLUTION)
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("Exercise 9.1")])
    nb.cells[0].metadata["tags"] = ["ex-3.1"]
    nbformat.write(nb, tmp_path / "solutions" / "ch09.ipynb")
    (tmp_path / "exercises" / "ch08.py").write_text("# stale\n")
    found = " | ".join(exercises.differences(tmp_path))
    assert "tag ex-3.1 is not a Chapter 9 exercise" in found
    assert "has no cells tagged ex-9.1" in found
    assert "exercises/ch08.py has no source in solutions/" in found
    assert "exercises/ch09.py is missing" in found
    exercises.generate(tmp_path)
    stub_nb = nbformat.read(tmp_path / "exercises" / "ch09.ipynb", as_version=4)
    assert stub_nb.metadata["cvlib"]["generated_from"] == "solutions/ch09.ipynb"


def _load(path: Path):
    import importlib.util
    spec = importlib.util.spec_from_file_location(f"checked_{path.parent.name}_{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _exercises_with_checks():
    from cvlib import checks
    checks._load_all()
    return sorted(checks._CHECKS, key=lambda e: tuple(map(int, e.split("."))))


@pytest.mark.parametrize("exercise", _exercises_with_checks())
def test_public_checks_pass_on_the_solution_and_fail_on_the_stub(exercise):
    import cvlib
    name = f"ch{int(exercise.split('.')[0]):02d}.py"
    solved = cvlib.check(exercise, module=_load(ROOT / "solutions" / name))
    assert solved, repr(solved)
    stub = cvlib.check(exercise, module=_load(ROOT / "exercises" / name))
    assert stub.passed == 0, f"checks that pass on the stub check nothing:\n{stub!r}"
