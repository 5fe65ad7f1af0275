"""Written answers: a place to write, read by parsing, exported with the model answer, merged."""
import csv
import json
from pathlib import Path

import pytest

from cvlib import exercises as gen
from cvlib.grading import manual, written
from cvlib.grading import results as res
from cvlib.grading.runner import SubmissionResult, TestResult

ROOT = Path(__file__).resolve().parents[2]
# Every part of the book's exercises that is an essay, a derivation or a proof ("explain",
# "discuss", "show", "derive", "why"); the other parts are answered by functions.
WRITTEN = {"02": ["2.4", "2.5", "2.6", "2.7"], "03": ["3.1", "3.4", "3.7"], "04": ["4.3", "4.4"],
           "05": ["5.1", "5.2", "5.5", "5.6"], "06": ["6.2", "6.3", "6.5", "6.6", "6.7"]}


@pytest.mark.parametrize("chapter", sorted(WRITTEN))
def test_every_written_part_has_a_field_and_a_your_answer_cell(chapter):
    stub = (ROOT / "exercises" / f"ch{chapter}.py").read_text()
    solution = (ROOT / "solutions" / f"ch{chapter}.py").read_text()
    assert gen.written_answers(stub) == dict.fromkeys(WRITTEN[chapter], "")  # placeholders only
    models = gen.written_answers(solution)
    assert set(models) == set(WRITTEN[chapter]) and all(len(m) > 150 for m in models.values())
    for model in models.values():  # the model answer never reaches the student
        assert model.splitlines()[0] not in stub
    cells = json.loads((ROOT / "exercises" / f"ch{chapter}.ipynb").read_text())["cells"]
    text = ["".join(c["source"]) for c in cells if c["cell_type"] == "markdown"]
    for ex in WRITTEN[chapter]:
        assert any(t.startswith(f"**Your answer (Exercise {ex}, written).**")
                   and f"ANSWER_{ex.replace('.', '_')}" in t for t in text), ex


def test_the_leaks_are_gone_from_stubs_and_notebooks():
    nb = {ch: (ROOT / "exercises" / f"ch{ch}.ipynb").read_text() for ch in ("02", "06")}
    assert "a flat line" not in nb["02"]
    assert "gradient of texel size" not in nb["06"]
    assert "may both grow into the same site" not in nb["06"]
    stub = (ROOT / "exercises" / "ch06.py").read_text()
    for hint in ("sibling subtrees expand independently", "local rules that agree",
                 "may both grow into the same site"):
        assert hint not in stub
    # the arguments of 4.3, 4.4 and 5.1 are their written answers, not the stubs' docstrings
    stubs = {ch: (ROOT / "exercises" / f"ch{ch}.py").read_text() for ch in ("04", "05")}
    assert "fix x_1 to each" not in stubs["04"] and "sum_d E(c - d)" not in stubs["04"]
    assert "equivalence appears only at its bottom" not in stubs["05"]
    assert "recognise the convolution" not in (ROOT / "exercises" / "ch04.ipynb").read_text()


def test_answers_are_read_by_parsing_never_by_running():
    source = ('raise SystemExit("never run")\n'
              'ANSWER_6_2 = """\nArray rules are local, so they can all fire at once.\n"""\n'
              'ANSWER_6_3: str = "typed, still read"\n'
              'ANSWER_6_5 = f"{1 + 1}"  # not a plain string: not an answer\n')
    assert gen.written_answers(source) == {
        "6.2": "Array rules are local, so they can all fire at once.", "6.3": "typed, still read"}
    assert gen.written_answers("def broken(:\n") == {}


def test_a_solution_block_in_an_answer_becomes_the_placeholder():
    stub = gen.stub_source('ANSWER_9_1 = """\n### BEGIN SOLUTION\nsecret model answer\n'
                           '### END SOLUTION\n"""\n', "ch09.py")
    assert "secret" not in stub
    assert 'ANSWER_9_1 = """\nYour answer to Exercise 9.1 (in words and equations; graded by ' \
           'hand).\n"""' in stub


def test_export_then_merge_the_filled_sheet(tmp_path):
    graded = tmp_path / "graded"
    for student, body in [("ada", 'ANSWER_5_5 = """\nThree regions meet: four is not generic.\n"""\n'),
                          ("bob", (ROOT / "exercises" / "ch05.py").read_text()),
                          ("cy", "def broken(:\n")]:
        (graded / student).mkdir(parents=True)
        (graded / student / "ch05.py").write_text(body)
    (graded / "dee").mkdir()
    out = tmp_path / "out"
    line = written.export(graded, out, chapters=[5], points={"5.5": 4})
    assert "4 exercises (5.1, 5.2, 5.5, 5.6)" in line  # every written part of Chapter 5
    md = (out / "written" / "ex-5.5.md").read_text()
    model = written.model_answers()["5.5"]
    assert model.splitlines()[0] in md and "Three regions meet: four is not generic." in md
    assert "_(no answer written)_" in md and "could not be parsed" in md
    assert "_(no ch05.py submitted)_" in md
    rows = list(csv.DictReader((out / "written" / "ex-5.5.csv").open()))
    assert [(r["student"], r["max_points"], r["answer"][:5]) for r in rows] == [
        ("ada", "4", "Three"), ("bob", "4", ""), ("cy", "4", ""), ("dee", "4", "")]
    for student in ("ada", "bob", "cy", "dee"):  # their graded results, 2 / 3 automatic points
        t = [TestResult("test_ex5_5_a", "5.5", "a", 2, 2, True),
             TestResult("test_ex5_5_b", "5.5", "b", 1, 0, False, "wrong")]
        res.write_submission(SubmissionResult(student, ["ch05.py"], [], t, "full"),
                             out / student)
    rows[0]["points"], rows[0]["comment"] = "3", "right idea; say why 4 needs a coincidence"
    with (out / "filled.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)  # bob, cy, dee not graded yet: skipped
    manual.merge(out / "filled.csv", out)
    book = {r["student"]: r for r in csv.DictReader((out / "gradebook.csv").open())}
    assert book["ada"]["ex-5.5"] == "5" and book["ada"]["max_score"] == "7"
    assert book["bob"]["ex-5.5"] == "2" and book["bob"]["max_score"] == "7"
