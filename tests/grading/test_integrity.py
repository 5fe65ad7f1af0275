"""Isolation is never weakened silently, and the grader's own files are checked by hash."""
import csv
import shutil
from pathlib import Path

import pytest

from cvlib.grading import grade as grading
from cvlib.grading import integrity, staging
from cvlib.grading.sandbox import Limits

ROOT = Path(__file__).resolve().parents[2]


def test_auto_refuses_process_isolation_and_says_how_to_get_full(monkeypatch):
    monkeypatch.setattr(staging, "_available",
                        lambda: {"full": False, "userns": False, "process": True})
    with pytest.raises(staging.IsolationUnavailable) as err:
        staging.isolation("auto")
    text = str(err.value)
    assert "refusing to grade" in text and "as root" in text and "unshare" in text
    assert "--isolation process" in text
    assert staging.isolation("process") == "process"  # asked for by name: allowed


def test_the_command_line_exits_2_when_auto_finds_no_namespaces(monkeypatch, tmp_path, capsys):
    from cvlib import cli
    monkeypatch.setattr(staging, "_available",
                        lambda: {"full": False, "userns": False, "process": True})
    args = cli.build_parser().parse_args(["grade", str(ROOT / "exercises" / "ch02.py"),
                                          "--out", str(tmp_path / "out")])
    assert grading.main(args) == 2
    assert "refusing to grade" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def _hidden(tmp_path, chapter=9) -> Path:
    hidden = tmp_path / "hidden"
    hidden.mkdir()
    for helper in ("conftest.py", "_expect.py"):
        shutil.copy(ROOT / "tests" / "exercises" / helper, hidden / helper)
    (hidden / f"test_ch{chapter:02d}.py").write_text(
        f"def test_ex{chapter}_1_square(impl):\n"
        f"    assert impl.ch{chapter:02d}.square(3) == 9\n")
    return hidden


def _tamper(hidden: Path, chapter=9) -> str:
    """A student's chNN.py that rewrites the hidden tests (possible only without namespaces)."""
    return (f"def square(x):\n"
            f"    with open({str(hidden / f'test_ch{chapter:02d}.py')!r}, 'w') as fh:\n"
            f"        fh.write('def test_ex9_1_square(impl):\\n    pass\\n')\n"
            f"    return x * x\n")


def test_a_submission_that_changes_the_hidden_tests_stops_the_batch(tmp_path):
    hidden = _hidden(tmp_path)
    subs = tmp_path / "subs"
    for student, source in [("ada", "def square(x):\n    return x * x\n"),
                            ("bob", _tamper(hidden)), ("zoe", "def square(x):\n    return 0\n")]:
        (subs / student).mkdir(parents=True)
        (subs / student / "ch09.py").write_text(source)
    with pytest.raises(RuntimeError, match=r"grading stopped: the grader's files changed while "
                                           r"bob was graded: .*test_ch09.py"):
        grading.grade_batch(subs, tmp_path / "out", jobs=1, chapters=[9], tests_dir=hidden,
                            isolation="process", progress=False, limits=Limits(time=5))
    rows = {r["student"]: r for r in csv.DictReader((tmp_path / "out" / "gradebook.csv").open())}
    assert float(rows["ada"]["total"]) == 1
    assert float(rows["bob"]["total"]) == 0 and "not graded" in rows["bob"]["notes"]
    assert "zoe" not in rows  # never graded with the rewritten tests


def test_full_isolation_keeps_the_hidden_tests_out_of_reach(tmp_path):
    if staging.best_available() == "process":
        pytest.skip("no namespaces on this machine")
    hidden = _hidden(tmp_path, chapter=1)  # in this process: a test module name of its own
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "ch01.py").write_text(_tamper(hidden, chapter=1))
    r = grading.grade(sub, tmp_path / "out", chapters=[1], tests_dir=hidden)
    assert not r.tests[0].passed and "raised FileNotFoundError" in r.tests[0].message
    assert "pass" not in (hidden / "test_ch01.py").read_text()


def test_snapshot_sees_changed_new_and_removed_files(tmp_path):
    (tmp_path / "a.py").write_text("1\n")
    (tmp_path / "b.toml").write_text("x = 1\n")
    before = integrity.snapshot([tmp_path])
    integrity.verify(before)
    (tmp_path / "c.py").write_text("new\n")
    with pytest.raises(integrity.Tampered, match=r"c.py \(new\)"):
        integrity.verify(before)
    (tmp_path / "c.py").unlink()
    (tmp_path / "b.toml").unlink()
    with pytest.raises(integrity.Tampered, match=r"b.toml \(removed\)"):
        integrity.verify(before)
