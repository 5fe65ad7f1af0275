"""The instructor's course workflow end to end: config, intake, gradebooks, summary, hints."""
import csv
import json
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from cvlib.grading import course, intake, manual, similarity
from cvlib.grading import grade as grading

ROOT = Path(__file__).resolve().parents[2]
SOLUTION, STUB = ROOT / "solutions" / "ch02.py", ROOT / "exercises" / "ch02.py"

CONFIG = '''
[assignment]
name = "Chapter 2"
chapters = [2]
exercises = ["2.1", "2.7"]
due = 2026-12-20T23:59:00Z
canvas_column = "Chapter 2 (4711)"

[points]
"2.1" = 10
"2.7" = 5

[late]
grace_minutes = 15
per_day = 0.1
max_days = 7
'''


def _rows(path):
    return {r["student"]: r for r in csv.DictReader(Path(path).open())}


def _canvas_download(folder: Path):
    """A flat folder as Canvas exports it: name[_late]_userid_submissionid_file."""
    folder.mkdir()
    shutil.copy(SOLUTION, folder / "smithjane_12345_678901_ch02.py")
    shutil.copy(SOLUTION, folder / "doejohn_late_23456_678902_ch02 (1).py")  # renamed copy
    shutil.copy(STUB, folder / "roeann_34567_678903_ch02.py")
    (folder / "poeedgar_45678_678904_ch02.py").write_text("def disparity(:\n")
    shutil.copy(ROOT / "solutions" / "ch02.ipynb", folder / "smithjane_12345_678905_ch02.ipynb")
    (folder / "readme.txt").write_text("downloaded 2026-12-21\n")


@pytest.fixture(scope="module")
def course_run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("course")
    (tmp / "a2.toml").write_text(CONFIG)
    (tmp / "times.csv").write_text("student,submitted_at\n"
                                   "doejohn_23456,2026-12-22T10:00:00Z\n"       # 34 h late
                                   "smithjane_12345,2026-12-21T00:10:00Z\n")   # within grace
    _canvas_download(tmp / "download")
    run = subprocess.run([sys.executable, "-m", "cvlib", "grade", "--batch", tmp / "download",
                          "--out", tmp / "out", "--config", tmp / "a2.toml", "--times",
                          tmp / "times.csv", "--jobs", "2", "--no-progress"],
                         capture_output=True, text=True, timeout=900, cwd=ROOT)
    return tmp, run


def test_the_intake_report_lists_every_file_with_the_reason(course_run):
    tmp, run = course_run
    assert run.returncode == 0, run.stderr
    assert "intake: 4 students (4 with a chapter file), 4 files taken, 2 ignored" in run.stderr
    rows = list(csv.DictReader((tmp / "out" / "intake.csv").open()))
    by_file = {r["file"]: r for r in rows}
    assert len(rows) == 6
    assert by_file["doejohn_late_23456_678902_ch02 (1).py"]["action"] == "taken as ch02.py"
    assert by_file["doejohn_late_23456_678902_ch02 (1).py"]["reason"] == \
        "renamed from ch02 (1).py"
    assert by_file["smithjane_12345_678905_ch02.ipynb"]["action"] == "ignored"
    assert "notebooks are not graded" in by_file["smithjane_12345_678905_ch02.ipynb"]["reason"]
    assert "not in a student's folder" in by_file["readme.txt"]["reason"]


def test_points_per_exercise_and_the_late_policy_make_the_gradebook(course_run):
    tmp, _ = course_run
    rows = _rows(tmp / "out" / "gradebook.csv")
    assert set(rows) == {"smithjane_12345", "doejohn_23456", "roeann_34567", "poeedgar_45678"}
    jane, john = rows["smithjane_12345"], rows["doejohn_23456"]
    assert (jane["ex-2.1"], jane["ex-2.7"], jane["total"], jane["max_score"]) == \
        ("10", "5", "15", "15")                      # the weights, not the tests' own points
    assert float(john["raw_score"]) == 15 and float(john["total"]) == 15 * 0.8  # 2 days late
    assert "graded as ch02.py" in john["notes"]
    assert float(rows["roeann_34567"]["total"]) == 0
    result = json.loads((tmp / "out" / "doejohn_23456" / "results.json").read_text())
    assert result["score"] == 12
    assert sum(t["max_score"] for t in result["tests"]) == pytest.approx(15, abs=1e-9)
    assert "hours late" in result["output"]


def test_a_syntax_error_is_reported_once_and_noted_in_the_gradebook(course_run):
    tmp, _ = course_run
    feedback = (tmp / "out" / "poeedgar_45678" / "feedback.md").read_text()
    assert feedback.count("invalid syntax") == 1
    assert "| 2.1 | 0 / 10 | not imported |" in feedback
    notes = _rows(tmp / "out" / "gradebook.csv")["poeedgar_45678"]["notes"]
    assert "importing ch02.py raised SyntaxError: invalid syntax (ch02.py line 1)" in notes


def test_the_class_summary_and_the_canvas_gradebook(course_run):
    tmp, _ = course_run
    summary = {r["exercise"]: r for r in csv.DictReader((tmp / "out" / "summary.csv").open())}
    assert set(summary) == {"2.1", "2.7"}
    assert float(summary["2.1"]["mean"]) == pytest.approx((10 + 10 + 0 + 0) / 4)
    assert float(summary["2.1"]["share_full_marks"]) == 0.5
    # one student's stub, one student's syntax error: each counted once per student
    assert summary["2.1"]["students_with_that_failure"] == "1"
    assert "| 2.1 | 5.00 / 10 | 50% |" in (tmp / "out" / "summary.md").read_text()
    rows = list(csv.reader((tmp / "out" / "gradebook_canvas.csv").open()))
    assert rows[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section",
                       "Chapter 2 (4711)"]
    assert rows[1][0] == "Points Possible" and rows[1][5] == "15"
    assert ["doejohn", "23456", "", "", "", "12"] in rows


def test_similarity_flags_the_identical_pair_only(course_run):
    tmp, _ = course_run
    pairs = list(csv.DictReader((tmp / "out" / "similarity.csv").open()))
    assert [(p["student_a"], p["student_b"]) for p in pairs] == [
        ("doejohn_23456", "smithjane_12345")]
    assert float(pairs[0]["similarity"]) == 1.0


def test_regrading_one_student_updates_the_gradebook(course_run, tmp_path):
    tmp, _ = course_run
    out = tmp_path / "out"
    shutil.copytree(tmp / "out", out)
    download = tmp_path / "download"
    shutil.copytree(tmp / "download", download)
    shutil.copy(SOLUTION, download / "roeann_34567_678903_ch02.py")  # the corrected file
    before = _rows(out / "gradebook.csv")
    run = subprocess.run([sys.executable, "-m", "cvlib", "grade", "--batch", download,
                          "--out", out, "--config", tmp / "a2.toml", "--student",
                          "roeann_34567", "--no-progress"],
                         capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    assert "graded 1 submissions" in run.stdout
    after = _rows(out / "gradebook.csv")
    assert float(after["roeann_34567"]["total"]) == 15
    del before["roeann_34567"], after["roeann_34567"]
    assert after == before  # the others' rows untouched


def test_manual_scores_merge_into_every_students_results(course_run, tmp_path):
    tmp, _ = course_run
    out = tmp_path / "out"
    shutil.copytree(tmp / "out", out)
    scores = tmp_path / "scores.csv"
    scores.write_text("student,exercise,points,max_points,comment\n"
                      "smithjane_12345,2.4,3,4,\"argument right, units missing\"\n")
    print(manual.merge(scores, out))
    rows = _rows(out / "gradebook.csv")
    assert rows["smithjane_12345"]["ex-2.4"] == "3" and rows["smithjane_12345"]["total"] == "18"
    assert {r["max_score"] for r in rows.values()} == {"19"}  # the same maximum for everyone
    assert "argument right, units missing" in (out / "smithjane_12345" / "feedback.md").read_text()
    manual.merge(scores, out)  # merging again replaces, never adds twice
    assert _rows(out / "gradebook.csv")["smithjane_12345"]["total"] == "18"
    bad = tmp_path / "bad.csv"
    bad.write_text("student,exercise,points,max_points\nnobody,2.4,1,4\n")
    with pytest.raises(ValueError, match="no graded results in .* for nobody"):
        manual.merge(bad, out)


def test_intake_of_student_folders_and_a_zip(tmp_path):
    subs = tmp_path / "subs"
    (subs / "ada" / "work").mkdir(parents=True)
    shutil.copy(SOLUTION, subs / "ada" / "work" / "ch02 (1).py")
    shutil.copy(STUB, subs / "ada" / "ch02-2.py")  # a higher copy number wins
    (subs / "bob").mkdir()
    shutil.copy(SOLUTION, subs / "bob" / "ch02.py")
    shutil.copy(STUB, subs / "bob" / "Ch02 (3).py")  # the exact name wins over any copy
    (subs / "bob" / "notes.md").write_text("x\n")
    (subs / "cy").mkdir()                             # nothing: graded 0, not skipped
    zipped = tmp_path / "class.zip"
    with zipfile.ZipFile(zipped, "w") as zf:
        for p in sorted(subs.rglob("*")):
            zf.write(p, Path("class") / p.relative_to(subs))
        zf.writestr("class/../../escape_ch02.py", "x = 1\n")  # never leaves the extraction
        zf.writestr("class/bob/ch03.py", "y = 2\n")
    for source in (subs, zipped):
        work = tmp_path / f"work_{source.name}"
        it = intake.intake(source, work)
        taken = {(e.student, e.file): e for e in it.entries}
        assert set(it.students) == {"ada", "bob", "cy"}
        assert taken[("ada", "ada/ch02-2.py")].action == "taken as ch02.py"
        assert taken[("ada", "ada/work/ch02 (1).py")].action == "ignored"
        assert taken[("bob", "bob/ch02.py")].action == "taken as ch02.py"
        assert "bob/ch02.py is graded as ch02.py instead" in taken[("bob", "bob/Ch02 (3).py")].reason
        assert taken[("bob", "bob/notes.md")].reason == "not a chapter file (chNN.py)"
        assert (it.folder / "ada" / "ch02.py").read_bytes() == STUB.read_bytes()
        assert (it.folder / "bob" / "ch02.py").read_bytes() == SOLUTION.read_bytes()
        assert sorted(p.name for p in (it.folder / "cy").iterdir()) == []
        assert not list(tmp_path.rglob("escape_ch02.py"))
    assert (it.folder / "bob" / "ch03.py").read_text() == "y = 2\n"


def test_an_empty_download_is_an_error_not_zero_submissions(tmp_path):
    empty = tmp_path / "download"
    empty.mkdir()
    (empty / "export.csv").write_text("nothing\n")
    run = subprocess.run([sys.executable, "-m", "cvlib", "grade", "--batch", empty, "--out",
                          tmp_path / "out", "--chapters", "2", "--no-progress"],
                         capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert run.returncode == 2
    assert "found no submissions" in run.stderr and "intake.csv" in run.stderr
    assert "not in a student's folder" in (tmp_path / "out" / "intake.csv").read_text()


@pytest.mark.parametrize("text, match", [
    ("[assignment]\nchapters = 2\n", "chapters must be a list"),
    ("[points]\n\"2.1\" = -1\n", "non-negative"),
    ("[late]\nper_day = 5\n", "per_day must be a fraction"),
    ("[assignment]\nweights = 1\n", "unknown key"),
    ("[grading]\nx = 1\n", r"unknown table \[grading\]"),
    ("[assignment]\ndue = \"soon\"\n", "must be a date-time"),
])
def test_a_wrong_assignment_file_says_what_is_wrong(tmp_path, text, match):
    (tmp_path / "a.toml").write_text(text)
    with pytest.raises(ValueError, match=match):
        course.load(tmp_path / "a.toml")


def test_similarity_sees_through_renaming_and_comments_but_not_different_code():
    a = SOLUTION.read_text()
    renamed = a.replace("rect_conv", "rc").replace("    # ", "    #~ ")
    ta, tb = similarity.tokens(a), similarity.tokens(renamed)
    score, _ = similarity.compare({f: t for f, t in ta.items()},
                                  {f.replace("rect_conv", "rc"): t for f, t in tb.items()})
    assert score == 1.0
    other = {"f": similarity._normalise("for i in range(10):\n    x = x * i + 1\n" * 5)}
    longest = max(ta, key=lambda f: len(ta[f]))
    assert similarity.compare({"f": ta[longest]}, other)[0] < 0.5
