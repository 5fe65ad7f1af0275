"""`cvlib grade`: the command line, what it writes, and what it refuses to do."""
import ast
import csv
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from cvlib.grading import grade as grading
from cvlib.grading import results as res
from cvlib.grading.runner import SubmissionResult, TestResult

ROOT = Path(__file__).resolve().parents[2]


def _hidden_points(chapter: int) -> float:
    """The points of a chapter's hidden tests, read from the test file's decorators."""
    tree = ast.parse((ROOT / "tests" / "exercises" / f"test_ch{chapter:02d}.py").read_text())
    total = 0.0
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name.startswith("test_ex"):
            marks = [d for d in node.decorator_list if isinstance(d, ast.Call)
                     and getattr(d.func, "attr", "") == "points"]
            total += marks[0].args[0].value if marks else 1
    return total


def _cvlib(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "cvlib", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=600)


def test_grading_the_stub_file_gives_zero_out_of_the_chapter_maximum(tmp_path):
    run = _cvlib("grade", ROOT / "exercises" / "ch02.py", "--out", tmp_path / "out")
    assert run.returncode == 0, run.stderr
    result = json.loads((tmp_path / "out" / "results.json").read_text())
    assert result["score"] == 0
    assert sum(t["max_score"] for t in result["tests"]) == _hidden_points(2)
    feedback = (tmp_path / "out" / "feedback.md").read_text()
    assert "not implemented yet" in feedback and f"0 / {_hidden_points(2):g}" in feedback


def test_batch_from_the_command_line_shows_progress_and_writes_a_gradebook(tmp_path):
    subs = tmp_path / "subs"
    for student, source in [("ada", "solutions"), ("bob", "exercises")]:
        (subs / student).mkdir(parents=True)
        shutil.copy(ROOT / source / "ch02.py", subs / student / "ch02.py")
    run = _cvlib("grade", "--batch", subs, "--out", tmp_path / "out", "--jobs", "2",
                 "--chapters", "2")
    assert run.returncode == 0, run.stderr
    assert "grading" in run.stderr and "2/2" in run.stderr  # the progress bar
    rows = {r["student"]: r for r in csv.DictReader((tmp_path / "out" / "gradebook.csv").open())}
    assert float(rows["ada"]["total"]) == _hidden_points(2) == float(rows["ada"]["max_score"])
    assert float(rows["bob"]["total"]) == 0
    assert (tmp_path / "out" / "bob" / "feedback.md").exists()


def test_output_inside_the_submission_is_refused_and_nothing_is_written(tmp_path):
    sub = tmp_path / "sub"
    sub.mkdir()
    shutil.copy(ROOT / "solutions" / "ch02.py", sub / "ch02.py")
    run = _cvlib("grade", sub, "--out", sub / "results")
    assert run.returncode == 2 and "never writes into a submission" in run.stderr
    assert sorted(p.name for p in sub.iterdir()) == ["ch02.py"]


def test_unknown_chapters_are_a_usage_error(tmp_path):
    run = _cvlib("grade", ROOT / "solutions", "--out", tmp_path / "o", "--chapters", "9")
    assert run.returncode == 2 and "no hidden tests for test_ch09.py" in run.stderr


def test_a_missing_file_still_counts_towards_the_maximum(tmp_path):
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "README.txt").write_text("nothing here\n")
    r = grading.grade(sub, tmp_path / "out", chapters=[2])
    assert r.score == 0 and r.max_score == _hidden_points(2)
    assert all("has no ch02.py" in t.message for t in r.tests)


def test_not_graded_lists_every_hidden_test_with_its_points():
    r = grading.not_graded("x", [2], "not graded")
    assert r.score == 0 and r.max_score == _hidden_points(2)


def _result(isolation="full"):
    tests = [TestResult("test_ex2_1_a", "2.1", "a works", 3, 3, True),
             TestResult("test_ex2_7_b", "2.7", "b works", 2, 0, False, "b raised X", "hello\n")]
    return SubmissionResult("ada", ["ch02.py"], ["a note"], tests, isolation, 0.5, 1)


def test_results_json_has_the_gradescope_fields():
    r = res.results_json(_result(), visibility="after_due_date")
    assert r["score"] == 3 and [t["max_score"] for t in r["tests"]] == [3, 2]
    assert r["tests"][1]["output"] == "b raised X\n\nYour code printed:\nhello\n"
    assert {t["visibility"] for t in r["tests"]} == {"after_due_date"}
    assert "Note: a note" in r["output"]


def test_feedback_is_readable_and_warns_about_weak_isolation():
    text = res.feedback_md(_result("process"))
    assert "**Score: 3 / 5**" in text and "| 2.7 | 0 / 2 | 0 of 1 |" in text
    assert "    b raised X" in text and "CAN READ" in text
    assert "CAN READ" not in res.feedback_md(_result("full"))


def test_feedback_says_once_that_a_chapter_file_is_missing():
    missing = "the submission has no ch03.py, so its exercises cannot be graded"
    tests = [TestResult("test_ex2_1_a", "2.1", "a works", 3, 3, True),
             TestResult("test_ex3_1_a", "3.1", "c works", 2, 0, False, missing),
             TestResult("test_ex3_1_b", "3.1", "d works", 1, 0, False, missing),
             TestResult("test_ex3_2_a", "3.2", "e works", 1, 0, False, "e raised X")]
    text = res.feedback_md(SubmissionResult("ada", ["ch02.py"], [], tests, "full", 0.5, 1))
    assert "| 3.1 | 0 / 3 | not submitted |" in text and "| 3.2 | 0 / 1 | 0 of 1 |" in text
    assert text.count(missing) == 1 and "c works" not in text
    assert "**e works**" in text and "    e raised X" in text


@pytest.mark.parametrize("text, size", [("2G", 2 ** 31), ("512M", 2 ** 29), ("100", 100)])
def test_memory_sizes(text, size):
    assert grading._size(text) == size


HYPOTHESIS_TESTS = '''
import pytest
from hypothesis import given, strategies as st
from _expect import close


@pytest.mark.points(2)
@given(st.floats(-10, 10))
def test_ex9_1_square_property(impl, x):
    close(impl.ch09.square(x), x * x, f"square({x})", rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("bad", ["a", None])
def test_ex9_1_rejects(impl, bad):
    with pytest.raises(TypeError):  # the student's TypeError crosses as a TypeError
        impl.ch09.square(bad)
'''


def test_hypothesis_parametrize_and_raises_work_through_the_sandbox(tmp_path):
    hidden = tmp_path / "hidden"
    hidden.mkdir()
    for helper in ("conftest.py", "_expect.py"):
        shutil.copy(ROOT / "tests" / "exercises" / helper, hidden / helper)
    (hidden / "test_ch09.py").write_text(HYPOTHESIS_TESTS)
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "ch09.py").write_text("def square(x):\n    return x * x\n")
    r = grading.grade(sub, tmp_path / "out", chapters=[9], tests_dir=hidden)
    assert [(t.title, t.passed) for t in r.tests] == [
        ("square property", True), ("rejects [a]", True), ("rejects [None]", True)]
    assert r.max_score == 4


def test_a_grading_process_that_dies_costs_only_its_submission(tmp_path):
    hidden = tmp_path / "hidden"
    hidden.mkdir()
    for helper in ("conftest.py", "_expect.py"):
        shutil.copy(ROOT / "tests" / "exercises" / helper, hidden / helper)
    (hidden / "test_ch09.py").write_text(
        "import os\n\n\ndef test_ex9_1_value(impl):\n"
        "    if impl.ch09.square(2) == -1:\n"
        "        os._exit(1)  # a grader-side crash (a bug in a hidden test, say)\n"
        "    assert impl.ch09.square(2) == 4\n")
    subs = tmp_path / "subs"
    for student, body in [("ada", "x * x"), ("crash", "-1"), ("zoe", "x * x")]:
        (subs / student).mkdir(parents=True)
        (subs / student / "ch09.py").write_text(f"def square(x):\n    return {body}\n")
    found = grading.grade_batch(subs, tmp_path / "out", jobs=1, chapters=[9],
                                tests_dir=hidden, progress=False)
    by = {r.student: r for r in found}
    assert by["ada"].score == by["zoe"].score == 1
    assert by["crash"].score == 0 and "not graded" in by["crash"].notes[0]
    rows = list(csv.DictReader((tmp_path / "out" / "gradebook.csv").open()))
    assert [r["student"] for r in rows] == ["ada", "crash", "zoe"]
    assert json.loads((tmp_path / "out" / "crash" / "results.json").read_text())["tests"]
