"""What a student sees: a chNN.py that does not load, progress per chapter, `where`, the CLI.

The broken files are written here with the error at a known line and column, so the view is
judged against the file's own text, not against what the checks module computed.
"""
from __future__ import annotations

import contextlib
import io
import re
import sys
from pathlib import Path

import pytest

import cvlib
from cvlib import book, checks, cli
from student_files import mixed_chapter  # tests/student_files.py

ROOT = Path(__file__).resolve().parent.parent
needs_solutions = pytest.mark.skipif(not (ROOT / "solutions").is_dir(),
                                     reason="the student release has no solutions/")


@pytest.fixture
def student(tmp_path, monkeypatch):
    """A folder on sys.path standing in for exercises/; ch02 is never left in sys.modules."""
    monkeypatch.syspath_prepend(str(tmp_path))
    sys.modules.pop("ch02", None)
    yield tmp_path
    sys.modules.pop("ch02", None)


def _caret_column(text: str, offending: str) -> tuple[int, int]:
    """(column of the shown offending line's start, column of the caret) in the view."""
    lines = text.splitlines()
    i = next(k for k, line in enumerate(lines) if line.strip() == offending.strip())
    start = len(lines[i]) - len(lines[i].lstrip())
    return start, lines[i + 1].index("^") - start


def test_a_syntax_error_is_shown_alone_with_its_line_and_a_caret(student):
    source = ("import numpy as np\n\n\ndef disparity(z, f, d):\n"
              "    return 2 * d * f / (f - z\n")
    (student / "ch02.py").write_text(source)
    shown = cvlib.check("2.1")
    text = repr(shown)
    assert not shown and shown.passed == 0
    assert "ch02.py, line 5: SyntaxError" in text
    start, caret = _caret_column(text, "return 2 * d * f / (f - z")
    assert "return 2 * d * f / (f - z"[caret] == "("   # the bracket that is never closed
    assert "Traceback" not in text and text.count("SyntaxError") == 1
    assert "cvlib/" not in text  # nothing of the library's internals
    advice = text.strip().splitlines()[-1]
    assert advice.count(". ") == 0 and advice.endswith(".")  # one sentence of what to do
    # the same view for the chapter and the book: shown first, and alone
    assert repr(cvlib.check("2")) == text
    assert "ch02.py cannot be loaded (SyntaxError, line 5)" in repr(cvlib.check("all"))


def test_an_import_error_points_at_the_import(student):
    (student / "ch02.py").write_text("import numpy as np\nimport numpyy as npp\n")
    text = repr(cvlib.check("2.7"))
    assert "ch02.py, line 2: ModuleNotFoundError: No module named 'numpyy'" in text
    start, caret = _caret_column(text, "import numpyy as npp")
    assert caret == 0 and "check the spelling of the import" in text
    assert "Traceback" not in text


def test_an_error_at_the_top_level_points_at_its_line(student):
    (student / "ch02.py").write_text("import numpy as np\n\nTABLE = np.zeros(3)[7]\n")
    text = repr(cvlib.check("2.1"))
    assert "ch02.py, line 3: IndexError" in text
    start, caret = _caret_column(text, "TABLE = np.zeros(3)[7]")
    assert "TABLE = np.zeros(3)[7]"[caret:].startswith("np.zeros(3)[7]")
    assert "outside any function" in text


@needs_solutions
def test_chapter_progress_says_which_exercises_pass(student):
    names = mixed_chapter(student, "2.1")
    assert names, "no function of Exercise 2.1 found in the stub"
    shown = cvlib.check("2")
    statuses = {e: r.status for e, r in shown.reports.items()}
    assert set(statuses) == {e for e in checks.exercises(2)}
    assert statuses.pop("2.1") == "not started"
    assert set(statuses.values()) == {"done"}
    text = repr(shown)
    assert f"Chapter 2: {len(statuses)}/{len(statuses) + 1} exercises pass" in text
    assert re.search(r"· Exercise 2\.1 .*not started", text)
    assert re.search(r"✓ Exercise 2\.2 .*all checks pass", text)


@needs_solutions
def test_book_progress_and_the_command_line_agree(student, capsys):
    mixed_chapter(student, "2.7")
    for chapter in (3, 4, 5, 6):
        (student / f"ch{chapter:02d}.py").write_text(
            (ROOT / "exercises" / f"ch{chapter:02d}.py").read_text())
    total = len(checks.exercises())
    done = len(checks.exercises(2)) - 1
    progress = checks.book_progress(folder=student)
    assert (progress.done, progress.total) == (done, total)
    assert cli.main(["progress", str(student)]) == 0
    out = capsys.readouterr().out
    assert f"Your progress: {done}/{total} exercises pass their self-checks" in out
    assert re.search(rf"· Chapter 2: {done}/{done + 1} .*\n\s+✓ done: .*\n\s+· not started:\s+2\.7\n",
                     out), out
    for chapter in (3, 4, 5, 6):
        assert f"· Chapter {chapter}: 0/{len(checks.exercises(chapter))} exercises" in out
    (student / "ch03.py").write_text("def f(:\n    pass\n")
    assert cli.main(["progress", str(student), "--chapter", "3"]) == 1
    assert "ch03.py, line 1: SyntaxError" in capsys.readouterr().out


@needs_solutions
def test_the_notebook_view_colours_the_marks(student):
    mixed_chapter(student, "2.1")
    page = cvlib.check("2")._repr_html_()
    assert page.count('<span style="color:#1a7f37') == len(checks.exercises(2)) - 1  # 2.2-2.9
    assert '<span style="color:#6e7781;font-weight:bold">·</span>' in page
    failing = cvlib.check("2.1")._repr_html_()
    assert '<span style="color:#cf222e;font-weight:bold">✗</span>' in failing


def test_an_edited_file_that_breaks_is_reported_once_before_a_cell(student):
    """The kernel hook that replaces autoreload's two tracebacks with the short view."""
    (student / "ch02.py").write_text("def disparity(z, f, d):\n    return z\n")
    import ch02  # noqa: F401 - the notebook's first cell does this
    checks._install_in_ipython()  # no IPython here: a no-op
    checks._SEEN["ch02"] = (student / "ch02.py").stat().st_mtime_ns
    (student / "ch02.py").write_text("def disparity(z, f, d)\n    return z\n")
    cell = type("Info", (), {"raw_cell": "dx = ch02.disparity(1, 2, 3)"})
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        checks._before_cell(cell)
        checks._before_cell(cell)  # unchanged since: said once
    assert err.getvalue().count("could not be loaded") == 1
    assert "ch02.py, line 1: SyntaxError" in err.getvalue()
    (student / "ch02.py").write_text("def disparity(z, f, d)\n    return -z\n")
    err = io.StringIO()
    with contextlib.redirect_stderr(err):  # a check cell says it itself
        checks._before_cell(type("Info", (), {"raw_cell": 'cvlib.check("2.1")'}))
    assert err.getvalue() == ""


@needs_solutions
def test_where_shows_well_and_names_no_hidden_file_for_students(monkeypatch):
    shown = book.where("fig-3.22")
    text = str(shown)
    assert text.splitlines()[0] == "fig-3.22 (Figure 3.22 — Edge relaxation results)"
    assert repr(shown) == text and "\\n" not in text
    md = shown._repr_markdown_()
    assert md.startswith("**Figure 3.22 — Edge relaxation results**")
    assert "| notebook | `book/ch03_3b_edges_3d_relaxation.ipynb` |" in md
    full = str(book.where("ex-2.1"))
    assert "notebook: exercises/ch02.ipynb" in full and "hidden test: tests/exercises/" in full
    monkeypatch.setattr(book, "student_edition", lambda: True)
    student = str(book.where("ex-2.1"))
    assert "solutions/" not in student and "tests/exercises" not in student
    assert "your answer goes in: exercises/ch02.py" in student


@needs_solutions
def test_the_student_command_line_offers_only_what_a_student_can_use(monkeypatch):
    def commands():
        parser = cli.build_parser()
        sub = next(a for a in parser._actions if a.dest == "command")
        return set(sub.choices)
    assert {"generate", "grade", "release", "progress"} <= commands()
    monkeypatch.setattr(book, "student_edition", lambda: True)
    student = commands()
    assert {"doctor", "coverage", "where", "progress"} <= student
    assert not student & {"generate", "grade", "release"}


def test_in_the_student_edition_exercises_count_as_covered(monkeypatch):
    monkeypatch.setattr(book, "student_edition", lambda: True)
    ex = book.coverage()
    assert sum(ex[c]["ex"][0] for c in ex if "ex" in ex[c]) == 37
