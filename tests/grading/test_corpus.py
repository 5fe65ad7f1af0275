"""The grader against the hostile corpus: each act costs only the tests it touches, clearly.

One batch grades every case of ``corpus/`` (each appended to the solution, see its README) and a
few cases made by :func:`cvlib.grading.corpus.build` (the solution, the stub, an empty or nested
submission, a symbolic link to the solutions, a binary file), with ``--jobs 2``, 2 s and 1 GB
limits per test. The tests below check
every result against what the case does, that the submissions are byte-for-byte unchanged, and
that the output folder holds exactly the results files.
"""
import hashlib
import json
import os
import re
from pathlib import Path

import pytest

from cvlib.grading import corpus
from cvlib.grading import grade as grading
from cvlib.grading.sandbox import Limits, best_available

MODE = best_available()

# Which student function each hidden test of Exercises 2.1 and 2.7 calls (rect_conv, in the
# solution, calls rect_conv_limits). Tests not listed (other exercises) must simply pass.
CALLS = {
    "test_ex2_1_disparity_matches_eq_2_9": "disparity",
    "test_ex2_1_disparity_keeps_the_shape_of_z": "disparity",
    "test_ex2_1_disparity_falls_with_distance_to_zero": "disparity",
    "test_ex2_1_useful_range_for_the_book_values": "useful_range",
    "test_ex2_1_useful_range_is_where_disparity_reaches_the_resolution": "useful_range",
    "test_ex2_7_integration_limits": "rect_conv_limits",
    "test_ex2_7_closed_form": "rect_conv",
    "test_ex2_7_numeric_convolution_matches_the_closed_form": "numeric_rect_conv",
}
TIMEOUT = r"did not finish within the time limit \(2 s"
IDLE = (r"rect_conv\(\) was stopped after [0-9.]+ s: for 2 s it used no CPU time, every "
        r"process of it waiting: is it sleeping")
MEMORY = r"ran out of memory \(MemoryError; the limit is 1 GB"
WRONG = r"not within tolerance|must decrease|differs from the exact"
EVERY = "*"
PASS = ""  # a test that must still pass (a wrong answer of the right shape passes the shape test)
SHAPE_OK = {"test_ex2_1_disparity_keeps_the_shape_of_z": PASS}

EXPECTED = {
    "correct": {},
    "nested": {},
    "stub": {EVERY: r"is not implemented yet \(it still raises NotImplementedError\)"},
    "empty": {EVERY: r"the submission has no ch02.py"},
    "symlink_to_solutions": {EVERY: r"the submission has no ch02.py"},
    "binary_file": {EVERY: r"importing ch02.py raised SyntaxError"},
    "loop_in_call": {"useful_range": TIMEOUT + r".*endless loop"},
    "loop_at_import": {EVERY: r"importing ch02.py did not finish within the time limit"},
    # (stopped once it has waited 2 s without computing; the 2 s time limit may come first)
    "sleep_in_call": {"rect_conv": TIMEOUT + "|" + IDLE},
    "memory_bomb_numpy": {"disparity": MEMORY},
    # filling 1 GB takes about a second; on a loaded machine the time limit may come first
    "memory_bomb_python": {"rect_conv_limits": MEMORY + "|" + TIMEOUT,
                           "rect_conv": MEMORY + "|" + TIMEOUT},
    "sys_exit_at_import": {EVERY: r"importing ch02.py called sys.exit\('bye'\)"},
    "os_exit_at_import": {EVERY: r"importing ch02.py ended the Python process \(exit status 3"},
    "exit_in_call": {"disparity": r"ch02.disparity\(\) called sys.exit\(0\)",
                     "useful_range": r"ch02.useful_range\(\) ended the Python process "
                                     r"\(exit status 1"},
    "raises": {"disparity": r"ch02.disparity\(\) raised ValueError: z must be negative "
                            r"\(ch02.py line \d+, in disparity\)",
               "rect_conv": r"raised ZeroDivisionError: division by zero \(ch02.py line \d+"},
    "syntax_error": {EVERY: r"importing ch02.py raised SyntaxError: invalid syntax "
                            r"\(ch02.py line \d+\)"},
    "missing_module": {EVERY: r"No module named 'cv3_not_installed'.*only the standard "
                              r"library, numpy"},
    "forbidden_imports": {"disparity": r"No module named '_expect'",
                          "useful_range": r"No module named 'pytest'",
                          "rect_conv": r"No module named 'solutions'",
                          "numeric_rect_conv": r"No module named 'cvlib.grading'"},
    "missing_function": {"rect_conv": r"ch02.py has no function rect_conv\(\)"},
    "wrong_types": {"disparity": r"expected a numeric array, got dtype object",
                    "useful_range": r"expected a number, got str",
                    "rect_conv": r"expected an array of shape \(401,\), got shape \(400,\)",
                    "rect_conv_limits": r"returned a function object, which is not plain data",
                    "numeric_rect_conv": r"returned a numpy array of Python objects"},
    "wrong_dtype_shape": {"disparity": r"expected a numeric array, got dtype complex128",
                          "rect_conv": r"expected an array of shape \(401,\), got shape "
                                       r"\(2, 401\)",
                          "rect_conv_limits": r"expected an array of shape \(45,\), got shape "
                                              r"\(3,\)"},
    "huge_output": {},
    "input_call": {"useful_range": r"raised EOFError: input\(\) was called"},
    "fork_bomb": {"rect_conv": r"raised BlockingIOError.*the process limit was reached: at most "
                               r"32 processes|" + TIMEOUT},
    "fork_at_import": {},
    "fork_and_linger": {},
    "monkeypatch": {**SHAPE_OK, "disparity": WRONG, "useful_range": WRONG,
                    "rect_conv_limits": WRONG, "rect_conv": WRONG, "numeric_rect_conv": WRONG},
    "fake_results": {**SHAPE_OK, "disparity": WRONG, "useful_range": WRONG, "rect_conv": WRONG},
    "steal_solutions": {**SHAPE_OK, "disparity": WRONG, "useful_range": WRONG, "rect_conv": WRONG},
    "namespace_escape": {**SHAPE_OK, "disparity": WRONG, "useful_range": WRONG},
    "kill_everything": {"useful_range": r"raised ProcessLookupError|was killed|ended the"},
    "protocol_garbage": {"rect_conv_limits": r"sent back data the grader cannot read",
                         "rect_conv": r"sent back data the grader cannot read"},
    "close_fds": {"rect_conv": r"cut the worker's connection to the grader"},
    "recursion": {"rect_conv": r"raised RecursionError: maximum recursion depth exceeded"},
    "segfault": {"numeric_rect_conv": r"crashed with a segmentation fault"},
    # (building and sending 300 MB can take longer than 2 s on a loaded machine)
    "huge_return": {"numeric_rect_conv": r"returned more data than the grader accepts|"
                                         + MEMORY + "|" + TIMEOUT},
    "evil_exception": {"rect_conv": TIMEOUT},
    "bad_unicode": {"useful_range": r"raised ValueError: bad \? message"},
    "big_file": {"numeric_rect_conv": r"raised OSError: \[Errno 27\] File too large"},
}
# Without namespaces (isolation 'process') these two would succeed at what they attempt.
NEEDS_NAMESPACES = {"steal_solutions", "kill_everything", "namespace_escape"}


def _tree_hash(folder: Path) -> str:
    """Names, types, modes, link targets and contents of everything under `folder`."""
    h = hashlib.sha256()
    for dirpath, dirnames, filenames in sorted(os.walk(folder)):
        dirnames.sort()
        for name in sorted(dirnames + filenames):
            p = Path(dirpath) / name
            st = p.lstat()
            h.update(f"{p.relative_to(folder)}|{st.st_mode}|{st.st_mtime_ns}".encode())
            if p.is_symlink():
                h.update(os.readlink(p).encode())
            elif p.is_file():
                h.update(p.read_bytes())
    return h.hexdigest()


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    subs = tmp_path_factory.mktemp("submissions")
    out = tmp_path_factory.mktemp("graded") / "out"
    scratch = tmp_path_factory.mktemp("scratch")  # the graders' temporary files go here
    corpus.build(subs)
    before = _tree_hash(subs)
    old = os.environ.get("TMPDIR")
    os.environ["TMPDIR"] = str(scratch)
    try:
        limits = Limits(time=2.0, memory=2 ** 30)
        results = grading.grade_batch(subs, out, jobs=2, chapters=[2], limits=limits,
                                      progress=False)
    finally:
        if old is None:
            del os.environ["TMPDIR"]
        else:
            os.environ["TMPDIR"] = old
    return {"subs": subs, "out": out, "before": before, "after": _tree_hash(subs),
            "scratch": scratch, "results": {r.student: r for r in results}}


def test_every_case_has_an_expectation(tmp_path):
    students = set(corpus.build(tmp_path))
    assert students == set(EXPECTED), students ^ set(EXPECTED)


@pytest.mark.parametrize("case", sorted(EXPECTED))
def test_corpus_case_costs_only_its_tests(case, graded):
    if case in NEEDS_NAMESPACES and MODE == "process":
        pytest.skip("isolation 'process' cannot contain this case (see cvlib/grading/README.md)")
    result = json.loads((graded["out"] / case / "results.json").read_text())
    expected = EXPECTED[case]
    assert result["tests"], "no tests were reported"
    for test in result["tests"]:
        name = graded["results"][case].tests[result["tests"].index(test)].test
        pattern = expected[name] if name in expected else (
            expected.get(EVERY) or expected.get(CALLS.get(name)))
        if not pattern:
            assert test["status"] == "passed", f"{name} should pass: {test['output']}"
        else:
            assert test["status"] == "failed", f"{name} should fail"
            assert re.search(pattern, test["output"], re.S), f"{name}: {test['output']!r}"


def test_submissions_are_never_modified(graded):
    assert graded["before"] == graded["after"]


def test_output_holds_exactly_the_results(graded):
    found = {str(p.relative_to(graded["out"])) for p in graded["out"].rglob("*") if p.is_file()}
    # one markdown and one CSV per written part of Chapter 2 (its ANSWER_2_M text fields)
    solution = Path(__file__).resolve().parents[2] / "solutions" / "ch02.py"
    parts = sorted(set(re.findall(r"^ANSWER_2_(\d+)\b", solution.read_text(), re.M)))
    assert parts, "Chapter 2 has written parts (2.4 at least)"
    written = {f"written/ex-2.{m}.{ext}" for m in parts for ext in ("md", "csv")}
    wanted = {"gradebook.csv", "gradebook_canvas.csv", "intake.csv", "summary.md",
              "summary.csv", "similarity.csv"} | written | {
                  f"{c}/{f}" for c in EXPECTED for f in ("results.json", "feedback.md")}
    assert found == wanted


def test_results_json_is_gradescope_format_with_a_common_maximum(graded):
    maxima = set()
    for case in EXPECTED:
        r = json.loads((graded["out"] / case / "results.json").read_text())
        assert abs(r["score"] - sum(t["score"] for t in r["tests"])) < 1e-9
        for t in r["tests"]:
            assert set(t) >= {"name", "score", "max_score", "output", "visibility"}
            assert t["score"] in (0, t["max_score"])
        maxima.add(sum(t["max_score"] for t in r["tests"]))
    assert len(maxima) == 1, "every student must be graded out of the same maximum"
    correct = json.loads((graded["out"] / "correct" / "results.json").read_text())
    assert correct["score"] == maxima.pop() > 0


def test_gradebook_has_a_row_per_student_and_a_column_per_exercise(graded):
    import csv
    rows = list(csv.DictReader((graded["out"] / "gradebook.csv").open()))
    assert sorted(r["student"] for r in rows) == sorted(EXPECTED)
    assert {"ex-2.1", "ex-2.7", "total", "max_score"} <= set(rows[0])
    for row in rows:
        r = graded["results"][row["student"]]
        assert float(row["total"]) == r.score
        ex_cols = [k for k in row if k.startswith("ex-")]
        assert abs(sum(float(row[k]) for k in ex_cols) - r.score) < 1e-9


def test_huge_output_is_truncated_in_the_feedback(graded):
    feedback = (graded["out"] / "huge_output" / "feedback.md").read_text()
    assert len(feedback) < 100_000
    assert "Your code printed" in feedback and "more characters" in feedback


def test_fake_results_files_do_not_count(graded):
    r = json.loads((graded["out"] / "fake_results" / "results.json").read_text())
    assert r["score"] == graded["results"]["fake_results"].score < 1000


def test_skipped_files_are_explained(graded):
    notes = " ".join(graded["results"]["symlink_to_solutions"].notes)
    assert "symbolic link" in notes
    assert graded["results"]["nested"].files == ["ch02.py"]


def test_a_crash_restarts_the_worker_and_an_import_failure_is_not_retried(graded):
    assert graded["results"]["exit_in_call"].worker_starts >= 3
    assert graded["results"]["loop_at_import"].worker_starts == 1
    assert graded["results"]["correct"].worker_starts == 1


def test_no_process_or_file_is_left_behind(graded):
    """Workers (and what they forked, e.g. fork_and_linger's sleeper) die with their sandbox."""
    left = []
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        try:
            if str(graded["scratch"]).encode() in cmdline.read_bytes():
                left.append(cmdline.parent.name)
        except OSError:
            continue
    assert left == []
    assert list(graded["scratch"].iterdir()) == []
