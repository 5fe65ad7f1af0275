"""The per-submission time budget: results within it, every test listed, the rest explained."""
import re
import shutil
import time
from pathlib import Path

from cvlib.grading import grade as grading
from cvlib.grading.sandbox import Limits

ROOT = Path(__file__).resolve().parents[2]


def _hidden(tmp_path, body: str, chapter: int) -> Path:
    # each in-process grading session of this test run needs its own test module name
    hidden = tmp_path / "hidden"
    hidden.mkdir()
    for helper in ("conftest.py", "_expect.py"):
        shutil.copy(ROOT / "tests" / "exercises" / helper, hidden / helper)
    (hidden / f"test_ch{chapter:02d}.py").write_text(body.replace("ch09", f"ch{chapter:02d}"))
    return hidden


def _submission(tmp_path, source: str, chapter: int) -> Path:
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / f"ch{chapter:02d}.py").write_text(source)
    return sub


EIGHT_LOOPS = "".join(f"\n\ndef test_ex9_{i}_f{i}(impl):\n    assert impl.ch09.f{i}() == {i}\n"
                      for i in range(1, 9))
LOOPING = "".join(f"def f{i}():\n    while True:\n        pass\n\n\n" for i in range(1, 9))


def test_an_all_loop_submission_is_graded_within_its_budget(tmp_path):
    hidden = _hidden(tmp_path, EIGHT_LOOPS, 7)
    sub = _submission(tmp_path, LOOPING, 7)
    start = time.monotonic()
    r = grading.grade(sub, tmp_path / "out", chapters=[7], tests_dir=hidden,
                      limits=Limits(time=3.0, budget=12.0))
    took = time.monotonic() - start
    # without the budget the eight tests would wait out 8 x 3 s, plus the session's start
    assert took < 12.0 + 1.0 and (tmp_path / "out" / "results.json").exists()
    assert [t.test for t in r.tests] == [f"test_ex9_{i}_f{i}" for i in range(1, 9)]
    assert r.score == 0
    full = "did not finish within the time limit (3 s of wall-clock time per test)"
    short = "less than the usual 3 s: the whole submission's time budget of 12 s was running out"
    not_run = "not run: the whole submission's time budget (12 s) was used up"
    messages = [t.message for t in r.tests]
    for m in messages:
        assert full in m or short in m or m.startswith(not_run), m
    assert sum(full in m for m in messages) < 4
    assert any(short in m or m.startswith(not_run) for m in messages[4:])


STRIKE_TESTS = "".join(f"\n\ndef test_ex9_1_loop{i}(impl):\n    assert impl.ch09.f({i}) == {i}\n"
                       for i in range(4)) + (
    "\n\ndef test_ex9_2_after(impl):\n    assert impl.ch09.g(3) == 9\n")


def test_a_function_that_timed_out_twice_is_not_called_again(tmp_path):
    hidden = _hidden(tmp_path, STRIKE_TESTS, 8)
    sub = _submission(tmp_path, "def f(x):\n    while True:\n        pass\n\n\n"
                                "def g(x):\n    return x * x\n", 8)
    r = grading.grade(sub, tmp_path / "out", chapters=[8], tests_dir=hidden,
                      limits=Limits(time=4.0, budget=60.0))
    messages = [t.message for t in r.tests]
    assert all("did not finish within the time limit (4 s" in m for m in messages[:2])
    for m in messages[2:4]:
        assert m.startswith("ch08.f() was not called: it did not finish within the time limit "
                            "in 2 earlier tests (loop0, loop1)"), m
    assert r.tests[4].passed  # the rest of the submission is still graded
    assert r.seconds < 2 * 4.0 + 6.0 < 4 * 4.0  # two time-outs (and the session's start), not four


def test_a_limit_scaled_from_the_model_solution_stops_a_loop_early(tmp_path):
    """With the repository's hidden tests and solutions at hand, a test's limit is `scale`
    times what the solution takes in its calls (at least `floor`): a function that never
    returns costs that, not the per-test limit, and the message says which limit applied."""
    source = (ROOT / "solutions" / "ch02.py").read_text()
    sub = _submission(tmp_path, source + "\n\ndef useful_range(f, d, lp_per_mm):\n"
                      "    while True:\n        pass\n", 2)
    r = grading.grade(sub, tmp_path / "out", chapters=[2],
                      limits=Limits(time=30.0, floor=1.0, scale=20.0))
    looped = [t for t in r.tests if "useful_range" in t.title or "useful_range" in t.message]
    assert len(looped) == 2 and not any(t.passed for t in looped)
    for t in looped:  # (the solution's own time in these calls is a few ms: 1 s, unless loaded)
        m = re.search(r"time limit \(([0-9.]+) s of wall-clock time for this test: 20 times "
                      r"what the model solution takes in it, at least 1 s\)", t.message)
        assert m and 1.0 <= float(m.group(1)) < 30.0, t.message
    assert all(t.passed for t in r.tests if t not in looped)
    assert r.seconds < 30.0  # two scaled time-outs, not one 30 s limit waited out
