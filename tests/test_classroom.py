"""The classroom's pieces without a hub: the course file, the hand-in store, collection,
return of feedback, the student's submit. (The hub itself: tests/hub, `make test-hub`.)"""
from __future__ import annotations

import csv
import hashlib
import json
import os
from datetime import datetime, timedelta, timezone
from pathlib import Path

import pytest

from cvlib.classroom import cli as hubcli
from cvlib.classroom import client
from cvlib.classroom.course import Course, parse_time
from cvlib.classroom.exchange import MAX_FILE_BYTES, HandinError, Store, write_manifest

T0 = datetime(2027, 1, 15, 12, 0, tzinfo=timezone.utc)
COURSE = Course.from_text('instructors = ["teach"]\nstudents = ["ada", "alan"]\n'
                          '[due]\nch02 = "2027-01-15T23:59:00+01:00"\n')


@pytest.mark.parametrize("text, message", [
    ('students = ["ada"]', "at least one instructor"),
    ('instructors = ["Teach"]', "lower-case"),
    ('instructors = ["t"]\nstudents = ["t"]', "students and instructors"),
    ('instructors = ["t"]\nstudents = ["a", "a"]', "twice"),
    ('instructors = ["t"]\n[due]\nch2x = "2027-01-01T00:00:00Z"', "chapter"),
    ('instructors = ["t"]\n[due]\nch02 = "2027-01-01T00:00:00"', "no zone"),
    ('instructors = ["t"]\nteachers = []', "unknown keys"),
    ('instructors = ["../etc"]', "lower-case"),
])
def test_course_file_refuses_what_it_cannot_use(text, message):
    with pytest.raises(ValueError, match=message):
        Course.from_text(text)


def test_lateness_is_decided_in_the_due_dates_own_zone():
    due = datetime(2027, 1, 15, 22, 59, tzinfo=timezone.utc)  # 23:59 at +01:00
    assert not COURSE.is_late("ch02.py", due)
    assert COURSE.is_late("ch02.py", due + timedelta(microseconds=1))
    assert not COURSE.is_late("ch03.py", due + timedelta(days=999))  # no due date: never late


def test_class_list_from_a_file(tmp_path):
    (tmp_path / "class.txt").write_text("ada   # first row\n\nalan\n")
    (tmp_path / "course.toml").write_text('instructors = ["t"]\nstudents_file = "class.txt"\n')
    assert Course.load(tmp_path / "course.toml").students == ["ada", "alan"]


def test_store_keeps_every_handin_and_collects_the_latest_of_each_file(tmp_path):
    store = Store(tmp_path / "store", COURSE)
    store.record("ada", {"ch02.py": b"v1", "ch03.py": b"c3"}, when=T0)
    store.record("ada", {"ch02.py": b"v2"}, when=T0 + timedelta(hours=20))   # after the due date
    store.record("alan", {"ch02.py": b"a1"}, when=T0)
    assert [m["files"] for m in store.history("ada")] == [
        {"ch02.py": hashlib.sha256(b"v1").hexdigest(), "ch03.py": hashlib.sha256(b"c3").hexdigest()},
        {"ch02.py": hashlib.sha256(b"v2").hexdigest()}]
    rows = store.collect(tmp_path / "subs")
    assert (tmp_path / "subs" / "ada" / "ch02.py").read_bytes() == b"v2"
    assert (tmp_path / "subs" / "ada" / "ch03.py").read_bytes() == b"c3"
    assert (tmp_path / "subs" / "alan" / "ch02.py").read_bytes() == b"a1"
    late = {(r["student"], r["file"]): r["late"] for r in rows}
    assert late == {("ada", "ch02.py"): True, ("ada", "ch03.py"): False,
                    ("alan", "ch02.py"): False}
    assert {r["file"]: r["handins"] for r in rows if r["student"] == "ada"} == \
        {"ch02.py": 2, "ch03.py": 1}
    write_manifest(rows, tmp_path / "handins.csv")
    back = list(csv.DictReader(open(tmp_path / "handins.csv")))
    assert [(r["student"], r["file"], r["late"]) for r in back] == \
        [("ada", "ch02.py", "True"), ("ada", "ch03.py", "False"), ("alan", "ch02.py", "False")]


def test_two_handins_in_the_same_instant_are_both_kept_in_order(tmp_path):
    store = Store(tmp_path, COURSE)
    store.record("ada", {"ch02.py": b"first"}, when=T0)
    store.record("ada", {"ch02.py": b"second"}, when=T0)
    assert len(store.history("ada")) == 2
    store.collect(tmp_path / "out")
    assert (tmp_path / "out" / "ada" / "ch02.py").read_bytes() == b"second"


@pytest.mark.parametrize("student, files, message", [
    ("ada", {}, "nothing to hand in"),
    ("ada", {"ch02.txt": b""}, "not a chapter file"),
    ("ada", {"../alan/ch02.py": b""}, "not a chapter file"),
    ("ada", {"ch02.py": "text"}, "must be bytes"),
    ("ada", {"ch02.py": b"x" * (MAX_FILE_BYTES + 1)}, "at most"),
    ("../alan", {"ch02.py": b""}, "not a user name"),
    ("ada", {f"ch{i:02d}.py": b"" for i in range(13)}, "at most 12 files"),
])
def test_store_refuses_bad_handins(tmp_path, student, files, message):
    store = Store(tmp_path, COURSE)
    with pytest.raises(HandinError, match=message):
        store.record(student, files)
    assert not list(tmp_path.rglob("ch*.py"))


def _settings(tmp_path) -> dict:
    return {"root": False, "store": str(tmp_path / "store"), "home_root": str(tmp_path / "homes"),
            "course": COURSE.to_json()}


def _graded(tmp_path, name, score):
    folder = tmp_path / "graded" / name
    folder.mkdir(parents=True)
    (folder / "results.json").write_text(json.dumps(
        {"score": score, "tests": [{"max_score": 3}, {"max_score": 4}]}))
    (folder / "feedback.md").write_text(f"# Feedback for {name}\n")


def test_return_puts_each_students_feedback_in_their_own_home_only(tmp_path):
    s = _settings(tmp_path)
    for name in ("ada", "alan"):
        (tmp_path / "homes" / name).mkdir(parents=True)
    _graded(tmp_path, "ada", 5)
    _graded(tmp_path, "alan", 7)
    rows = [{"student": "ada", "file": "ch02.py", "time": "2027-01-16T00:00:00+00:00",
             "late": True, "sha256": "", "handins": 1}]
    write_manifest(rows, tmp_path / "handins.csv")
    done = hubcli.return_feedback(s, tmp_path / "graded", tmp_path / "handins.csv")
    assert sorted(done) == ["ada", "alan"]
    ada = tmp_path / "homes" / "ada" / "feedback"
    assert json.loads((ada / "score.json").read_text()) == {"score": 5, "max_score": 7}
    assert "(late)" in (ada / "feedback.md").read_text()
    assert (ada / "feedback.md").read_text().endswith("# Feedback for ada\n")
    alan = (tmp_path / "homes" / "alan" / "feedback" / "feedback.md").read_text()
    assert "ada" not in alan and "(late)" not in alan
    assert Store(s["store"]).feedback("alan")["feedback.md"].decode() == alan


def test_return_does_not_follow_a_students_symbolic_links(tmp_path):
    s = _settings(tmp_path)
    home, target = tmp_path / "homes" / "ada", tmp_path / "elsewhere"
    home.mkdir(parents=True)
    target.mkdir()
    (home / "feedback").symlink_to(target)            # the folder is a link
    _graded(tmp_path, "ada", 5)
    hubcli.return_feedback(s, tmp_path / "graded")
    assert not list(target.iterdir())
    assert (home / "feedback").is_dir() and not (home / "feedback").is_symlink()
    (home / "feedback" / "feedback.md").unlink()
    (home / "feedback" / "feedback.md").symlink_to(target / "x")   # a file is a link
    hubcli.return_feedback(s, tmp_path / "graded")
    assert not (target / "x").exists()
    assert not (home / "feedback" / "feedback.md").is_symlink()


def test_chapter_names():
    assert [client.chapter_file(c) for c in (2, "3", "ch04", "ch05.py", " 6 ")] == \
        ["ch02.py", "ch03.py", "ch04.py", "ch05.py", "ch06.py"]
    for bad in ("x", "ch", "2.1", "123", ""):
        with pytest.raises(ValueError, match="chapter"):
            client.chapter_file(bad)


def test_submit_outside_a_hub_says_so(monkeypatch, tmp_path):
    monkeypatch.delenv(client.ENV_URL, raising=False)
    with pytest.raises(client.SubmitError, match="no course hub here"):
        client.submit("2", folder=tmp_path)


def test_submit_gathers_the_files_asked_for(monkeypatch, tmp_path):
    (tmp_path / "ch02.py").write_text("two")
    (tmp_path / "ch03.py").write_text("three")
    assert client.gather(["2"], tmp_path) == {"ch02.py": b"two"}
    assert client.gather([], tmp_path) == {"ch02.py": b"two", "ch03.py": b"three"}
    with pytest.raises(client.SubmitError, match="does not exist"):
        client.gather(["4"], tmp_path)
    monkeypatch.chdir(tmp_path)
    assert client.exercises_folder() == tmp_path


def test_feedback_before_and_after_return(tmp_path):
    assert "No feedback" in client.feedback(home=tmp_path)
    (tmp_path / "feedback").mkdir()
    (tmp_path / "feedback" / "feedback.md").write_text("# 5 / 7\n")
    assert client.feedback(home=tmp_path) == "# 5 / 7\n"


def test_times_need_a_zone():
    assert parse_time("2027-01-15T23:59:00Z") == datetime(2027, 1, 15, 23, 59, tzinfo=timezone.utc)
    with pytest.raises(TypeError):
        parse_time(20270115)


def test_the_example_course_file_loads():
    example = Path(__file__).resolve().parents[1] / "tools" / "hub" / "course.example.toml"
    if not example.exists():
        pytest.skip("the student release has no tools/hub/")
    course = Course.load(example)
    assert course.instructors == ["teach"] and len(course.students) == 3
    assert set(course.due) == {"ch02.py", "ch03.py"}
    assert course.late == {"grace_minutes": 15, "per_day": 0.10, "max_days": 7}


@pytest.mark.filterwarnings("ignore:.*getdefaultlocale:DeprecationWarning")  # nativeauthenticator
def test_not_root_every_server_runs_as_the_hubs_user_and_says_so(monkeypatch, tmp_path):
    from traitlets.config import Config

    from cvlib.classroom import hub, hubconfig
    monkeypatch.setattr(os, "geteuid", lambda: 1000)
    state = tmp_path / "state"
    (state / "hub").mkdir(parents=True)
    (state / "hub" / "admin-token").write_text("t" * 64)
    s = hub.make_settings(COURSE, state, port=18100)
    assert s["root"] is False and s["home_root"] == str(state / "homes")
    c = Config()
    hubconfig.configure(c, s)
    assert c.JupyterHub.spawner_class.__name__ == "SharedAccountSpawner"
    assert c.SimpleLocalProcessSpawner.home_dir_template == str(state / "homes" / "{username}")
    # a home gets the release (never the repository) and a feedback folder
    release = tmp_path / "release"
    (release / "book").mkdir(parents=True)
    (release / "book" / "index.ipynb").write_text("{}")
    s["release"] = str(release)
    home = hub.prepare_home("ada", s)
    assert home == state / "homes" / "ada"
    assert (home / "course" / "book" / "index.ipynb").read_text() == "{}"
    assert (home / "feedback").is_dir()
    said = []

    class Stop(Exception):
        pass

    def log(message):
        said.append(message)
        raise Stop

    monkeypatch.setattr(hub, "PROXY", tmp_path)  # exists: start gets as far as the warning
    with pytest.raises(Stop):
        hub.start(COURSE, state, port=18100, log=log)
    assert "NOT root" in said[0] and "can read one another's files" in said[0]


def test_collect_and_return_away_from_the_hub(tmp_path, capsys):
    """Zero to JupyterHub: the store copied out of the hub pod, collected and returned here."""
    from cvlib.cli import main
    store = Store(tmp_path / "store", COURSE)
    store.record("ada", {"ch02.py": b"late"}, when="2027-01-16T00:00:00+00:00")
    (tmp_path / "course.toml").write_text('instructors = ["teach"]\nstudents = ["ada"]\n'
                                          '[due]\nch02 = "2027-01-15T23:59:00+00:00"\n')
    away = ["--store", str(tmp_path / "store"), "--course", str(tmp_path / "course.toml")]
    assert main(["hub", "collect", str(tmp_path / "term"), *away]) == 0
    assert (tmp_path / "term" / "submissions" / "ada" / "ch02.py").read_bytes() == b"late"
    assert "1 handed in late" in capsys.readouterr().out
    _graded(tmp_path, "ada", 6)
    assert main(["hub", "return", str(tmp_path / "graded"), "--handins",
                 str(tmp_path / "term" / "handins.csv"), *away]) == 0
    kept = Store(tmp_path / "store").feedback("ada")
    assert json.loads(kept["score.json"]) == {"score": 6, "max_score": 7}
    assert "(late)" in kept["feedback.md"].decode()


def test_free_port_skips_a_port_in_use_and_says_when_all_are():
    import socket

    from cvlib.notebooks import free_port
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        busy = taken.getsockname()[1]
        with pytest.raises(RuntimeError, match=f"no free port from {busy} to {busy}"):
            free_port(busy, 1)
        port = free_port(busy, 50)
        assert busy < port < busy + 50
        with socket.socket() as probe:  # the port it gave can really be bound
            probe.bind(("127.0.0.1", port))


def test_course_late_policy_is_checked_and_written_for_the_grader(tmp_path):
    from cvlib.grading import course as assignment_file
    for text, message in [("[late]\nper_week = 0.1", "unknown key"),
                          ("[late]\nper_day = 2", "at most 1"),
                          ('[late]\ngrace_minutes = "15"', "non-negative number")]:
        with pytest.raises(ValueError, match=message):
            Course.from_text('instructors = ["t"]\n' + text)
    c = Course.from_text('name = "CV, \\"winter\\""\ninstructors = ["t"]\n'
                         '[due]\nch02 = "2027-01-15T23:59:00+01:00"\n'
                         'ch03 = "2027-01-29T23:59:00Z"\n'
                         '[late]\ngrace_minutes = 15\nper_day = 0.25\nmax_days = 3\n')
    assert Course.from_json(json.loads(json.dumps(c.to_json()))).late == c.late
    (tmp_path / "a.toml").write_text(c.assignment_toml(chapters=[2]))
    a = assignment_file.load(tmp_path / "a.toml")  # the grader reads what the hub wrote
    assert a.name == 'CV, "winter"' and a.chapters == [2] and a.due is None
    assert a.due_files == {"ch02.py": datetime(2027, 1, 15, 22, 59, tzinfo=timezone.utc),
                           "ch03.py": datetime(2027, 1, 29, 23, 59, tzinfo=timezone.utc)}
    assert (a.late.grace_minutes, a.late.per_day, a.late.max_days) == (15, 0.25, 3)


def test_hours_late_per_file_against_its_own_due_date(tmp_path):
    from cvlib.grading import course as assignment_file
    due2 = datetime(2027, 1, 15, 23, 59, tzinfo=timezone.utc)
    a = assignment_file.Assignment(chapters=[2, 3], due_files={
        "ch02.py": due2, "ch03.py": due2 + timedelta(days=14)})
    on_time = {"ch02.py": due2 - timedelta(hours=1), "ch03.py": due2 + timedelta(days=13)}
    assert a.hours_late(on_time) == 0.0   # ch03 after ch02's date, before its own
    late = {"ch02.py": due2 + timedelta(hours=5), "ch03.py": due2 + timedelta(days=14, hours=7)}
    assert a.hours_late(late) == 7.0      # the later of 5 h and 7 h
    assert a.hours_late({"ch04.py": due2 + timedelta(days=99)}) == 0.0  # not graded: no date
    a.chapters = [2]
    assert a.hours_late(late) == 5.0      # ch03 is not graded in this assignment
    # a hub's handins.csv as --times: one row per student and file
    rows = [{"student": "ada", "file": "ch02.py", "time": "2027-01-16T04:59:00+00:00",
             "late": True, "sha256": "", "handins": 2},
            {"student": "ada", "file": "ch03.py", "time": "2027-01-20T00:00:00+00:00",
             "late": False, "sha256": "", "handins": 1}]
    write_manifest(rows, tmp_path / "handins.csv")
    times = assignment_file.submission_times(tmp_path / "handins.csv")
    assert times == {"ada": {"ch02.py": due2 + timedelta(hours=5),
                             "ch03.py": datetime(2027, 1, 20, tzinfo=timezone.utc)}}
    (tmp_path / "bad.csv").write_text("student,when\nada,2027-01-16T04:59:00+00:00\n")
    with pytest.raises(ValueError, match="student, file, time"):
        assignment_file.submission_times(tmp_path / "bad.csv")


def test_hub_grade_applies_the_course_late_policy_to_the_handin_times(tmp_path, capsys):
    """`cvlib hub grade`: collected times, the course's due dates and [late], the gradebook."""
    from cvlib.cli import main
    root = Path(__file__).resolve().parents[1]
    course = ('instructors = ["teach"]\nstudents = ["ada", "alan"]\n'
              '[due]\nch02 = "2027-01-15T23:59:00+00:00"\nch03 = "2027-01-01T00:00:00+00:00"\n'
              '[late]\nper_day = 0.25\n')
    (tmp_path / "course.toml").write_text(course)
    store = Store(tmp_path / "store", Course.from_text(course))
    answer = (root / "solutions" / "ch02.py").read_bytes()
    store.record("ada", {"ch02.py": answer, "ch03.py": b"X = 1\n"},  # ch03 late, not graded
                 when="2027-01-15T20:00:00+00:00")
    store.record("alan", {"ch02.py": b"first try\n"}, when="2027-01-14T00:00:00+00:00")
    store.record("alan", {"ch02.py": answer}, when="2027-01-17T05:59:00+00:00")  # 30 h late
    away = ["--store", str(tmp_path / "store"), "--course", str(tmp_path / "course.toml")]
    assert main(["hub", "grade", str(tmp_path / "term"), "--chapters", "2", "--jobs", "1",
                 *away]) == 0
    book = {r["student"]: r for r in csv.DictReader(open(tmp_path / "term" / "graded" /
                                                         "gradebook.csv"))}
    full = float(book["ada"]["raw_score"])
    assert full > 0 and float(book["alan"]["raw_score"]) == full  # the same correct file
    assert float(book["ada"]["hours_late"]) == 0 and float(book["ada"]["total"]) == full
    assert float(book["alan"]["hours_late"]) == 30.0
    # two started days late at 25 % a day: half the points
    assert float(book["alan"]["total"]) == pytest.approx(full * (1 - 0.25 * 2), abs=0.01)
    kept = Store(tmp_path / "store").feedback("alan")["feedback.md"].decode()
    assert "30.0 hours late" in kept and "(late)" in kept
