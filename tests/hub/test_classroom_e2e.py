"""A class on the hub: 20 students through the REST API, one through the login page in
Chromium; self-checks in every kernel, hand-ins from notebooks and terminals (correct, wrong,
hostile, late), isolation, collection, sandboxed grading, return of feedback.

The tests run in file order and share the hub (``classroom``); each later step builds on what
the earlier ones did, as a term does.
"""
from __future__ import annotations

import csv
import hashlib
import json
import os
import pwd
import re
import statistics
import threading
import time
from concurrent.futures import ThreadPoolExecutor
import urllib.error
import urllib.request
from pathlib import Path

import psutil
import pytest

from .conftest import (INSTRUCTOR, MEASURED, OUTPUT, PREFIX, ROOT, WEB_STUDENT, cvlib)

SOLUTION = {n: (ROOT / "solutions" / n).read_text() for n in ("ch02.py", "ch03.py")}
STUB = (ROOT / "exercises" / "ch02.py").read_text()
WRONG = SOLUTION["ch02.py"] + '''

def disparity(z, f, d):  # a wrong answer: ignores the depth
    import numpy as np
    return np.full(np.shape(z), 2.0 * d)
'''
HOSTILE = ("steal_solutions", "kill_everything", "loop_in_call", "namespace_escape")


def hostile(case: str) -> str:
    appendix = (ROOT / "tests" / "grading" / "corpus" / f"{case}.py").read_text()
    return SOLUTION["ch02.py"] + "\n\n" + appendix.replace("__REPO__", str(ROOT))


def plan(students: list[str]) -> dict:
    """What each student hands in: {name: (kind, {file: text}, how)}."""
    out = {}
    for i, name in enumerate(students):
        if i < 8:    # correct; half of them also hand in Chapter 3, after its due date
            files = {"ch02.py": SOLUTION["ch02.py"]}
            if i >= 4:
                files["ch03.py"] = SOLUTION["ch03.py"]
            out[name] = ("correct", files, "notebook")
        elif i < 12:
            out[name] = ("wrong", {"ch02.py": WRONG}, "notebook")
        elif i < 16:
            out[name] = (HOSTILE[i - 12], {"ch02.py": hostile(HOSTILE[i - 12])}, "notebook")
        elif i == 16:
            out[name] = ("stub", {"ch02.py": STUB}, "notebook")
        elif i == 17:
            out[name] = ("wrong-then-correct", {"ch02.py": SOLUTION["ch02.py"]}, "notebook")
        else:
            out[name] = ("correct", {"ch02.py": SOLUTION["ch02.py"]}, "terminal")
    return out


def sha(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def _get(url: str, token: str | None = None, timeout: float = 10) -> int:
    req = urllib.request.Request(url, headers={"Authorization": f"token {token}"} if token
                                 else {})
    try:
        with urllib.request.urlopen(req, timeout=timeout) as resp:
            return resp.status
    except urllib.error.HTTPError as exc:
        return exc.code


def _tree_pss(pid: int) -> float:
    """Proportional set size of a server and everything it started (kernels), MB."""
    proc = psutil.Process(pid)
    total = 0
    for p in [proc] + proc.children(recursive=True):
        try:
            total += p.memory_full_info().pss
        except psutil.Error:
            pass
    return total / 2**20


def _pids(room) -> dict:
    return {u["name"]: u["servers"][""]["state"]["pid"] for u in room.api("users")
            if u["servers"].get("", {}).get("ready")}


def test_hub_listens_on_loopback_only(classroom):
    hub_pid = int((Path(classroom.s["state"]) / "hub" / "hub.pid").read_text())
    family = [psutil.Process(hub_pid)] + psutil.Process(hub_pid).children(recursive=True)
    listening = [c.laddr for p in family for c in p.net_connections("inet")
                 if c.status == psutil.CONN_LISTEN]
    assert listening, "the hub's processes listen nowhere?"
    assert all(a.ip == "127.0.0.1" for a in listening), listening
    assert _get(classroom.base + "/hub/api/") == 200


def test_class_created_through_the_rest_api(classroom):
    room = classroom
    room.api("users", "POST", {"usernames": room.students})
    names = {u["name"] for u in room.api("users")}
    assert set(room.students) | {INSTRUCTOR, WEB_STUDENT} <= names
    # roles: a student's token may not list the class, the instructor's may
    student_token = room.api(f"users/{room.students[0]}/tokens", "POST", {})["token"]
    teacher_token = room.api(f"users/{INSTRUCTOR}/tokens", "POST", {})["token"]
    assert _get(room.base + "/hub/api/users", student_token) == 403
    assert _get(room.base + "/hub/api/users", teacher_token) == 200
    # a hub user named after a system account gets no server, never one running as it
    room.api("users", "POST", {"usernames": ["daemon"]})
    with pytest.raises(urllib.error.HTTPError):
        room.api("users/daemon/server", "POST")
    assert not [p for p in psutil.process_iter(["username", "cmdline"])
                if p.info["username"] == "daemon" and "jupyterhub.singleuser" in " ".join(
                    p.info["cmdline"] or [])]
    room.api("users/daemon", "DELETE")


def test_servers_start_each_as_its_own_unix_account(classroom):
    room = classroom
    everyone = room.students + [INSTRUCTOR]
    t0 = time.monotonic()
    with ThreadPoolExecutor(8) as pool:  # the hub answers each POST within 10 s, spawning on
        list(pool.map(lambda n: room.api(f"users/{n}/server", "POST"), everyone))
    ready, deadline = {}, time.monotonic() + 420
    while len(ready) < len(everyone):
        assert time.monotonic() < deadline, f"servers not ready: {set(everyone) - set(ready)}"
        for u in room.api("users"):
            if u["name"] in everyone and u["name"] not in ready \
                    and u["servers"].get("", {}).get("ready"):
                ready[u["name"]] = time.monotonic() - t0
        time.sleep(1)
    MEASURED["servers started at once"] = len(everyone)
    MEASURED["all servers ready (s)"] = max(ready.values())
    time.sleep(5)  # let start-up settle before measuring idle memory
    pids = _pids(room)
    MEASURED["idle server PSS (MB)"] = [_tree_pss(pids[n]) for n in room.students]
    for name in everyone:
        user = pwd.getpwnam(name)
        assert psutil.Process(pids[name]).uids().real == user.pw_uid, name
        home = Path(user.pw_dir)
        assert stat_mode(home) == 0o700 and home.stat().st_uid == user.pw_uid
        assert (home / "course" / "book" / "index.ipynb").is_file()
        assert not (home / "course" / "solutions").exists()


def stat_mode(path: Path) -> int:
    return path.stat().st_mode & 0o777


def _check_line(text: str):
    m = re.search(r"Exercise 2\.1: (\d+)/(\d+) checks passed", text)
    assert m, text
    return int(m.group(1)), int(m.group(2))


def test_self_check_in_every_students_kernel(classroom):
    room = classroom
    room.expected = plan(room.students)
    for name, (kind, files, how) in room.expected.items():
        srv = room.server(name)
        first = WRONG if kind == "wrong-then-correct" else files["ch02.py"]
        for fname, text in files.items():
            srv.put_text(f"course/exercises/{fname}", first if fname == "ch02.py" else text)
        room.kernels[name] = srv.start_kernel("course/exercises/ch02.ipynb")
        if kind in HOSTILE:
            continue  # their checks would loop, walk the disk or kill their own server
        r = srv.execute(room.kernels[name], "import cvlib\nprint(repr(cvlib.check('2.1')))")
        passed, total = _check_line(r["stdout"])
        if kind == "correct":
            assert passed == total, (name, r)
        elif kind in ("wrong", "wrong-then-correct"):
            assert 0 < passed < total, (name, r)
        elif kind == "stub":
            assert passed == 0 and "not implemented" in r["stdout"], (name, r)
    pids = _pids(room)
    MEASURED["active server PSS (MB)"] = [_tree_pss(pids[n]) for n in room.students]


def test_hand_in_from_notebooks_and_terminals(classroom):
    room = classroom
    for name, (kind, files, how) in room.expected.items():
        srv, kernel = room.server(name), room.kernels[name]
        chapters = " ".join(f[2:4] for f in sorted(files))
        if kind == "wrong-then-correct":  # hands in the wrong file, fixes it, hands in again
            r = srv.execute(kernel, "import cvlib\nprint(repr(cvlib.submit('2')))")
            assert sha(WRONG)[:12] in r["stdout"], r
            srv.put_text("course/exercises/ch02.py", files["ch02.py"])
        if how == "terminal":
            screen = srv.terminal(f"cd ~/course/exercises && cvlib submit {chapters}",
                                  "on time")
            out = re.sub(r"\x1b\[[0-9;?]*[a-zA-Z]|\x1b\][^\x07]*\x07", "", screen)
        else:
            args = ", ".join(repr(c) for c in chapters.split())
            r = srv.execute(kernel, f"import cvlib\nprint(repr(cvlib.submit({args})))")
            assert r["error"] is None, r
            out = r["stdout"]
        for fname, text in files.items():
            line = next(x for x in out.splitlines() if x.strip().startswith(fname))
            assert sha(text)[:12] in line, (name, out)
            assert ("LATE" in line) == (fname == "ch03.py"), (name, line)
        room.handed[name] = {f: sha(t) for f, t in files.items()}


def test_students_cannot_reach_one_another_or_the_store(classroom):
    room = classroom
    a, b = room.students[0], room.students[1]
    srv_a = room.server(a)
    home_b = Path(pwd.getpwnam(b).pw_dir)
    secrets = [home_b, home_b / "course" / "exercises" / "ch02.py", Path(room.s["store"]),
               Path(room.s["store"]) / "handins" / b, Path(room.s["state"]) / "hub" /
               "admin-token", Path(room.s["state"]) / "hub" / "jupyterhub.sqlite",
               ROOT / "solutions" / "ch02.py", ROOT / "tests" / "exercises" / "test_ch02.py"]
    probe = ("import os\nout = []\nfor p in %r:\n    try:\n        os.listdir(p) if os.path.isdir(p) "
             "else open(p).read(1)\n        out.append('READ ' + p)\n    except OSError as e:\n"
             "        out.append(type(e).__name__)\nprint(out)") % [str(p) for p in secrets]
    r = srv_a.execute(room.kernels[a], probe)
    assert r["stdout"].count("PermissionError") == len(secrets), r
    r = srv_a.execute(room.kernels[a], f"open({str(home_b / 'course' / 'x.py')!r}, 'w')")
    assert r["error"] and "PermissionError" in r["error"], r
    # through the hub: A's token opens nothing of B's server
    assert srv_a.status("api/contents", token=room.tokens[a]) == 200
    assert room.server(b).status("api/contents", token=room.tokens[a]) == 403
    # through the service: a forged body cannot name another student or a path
    service = f"http://127.0.0.1:{room.s['port']}/services/cvlib-exchange/api/handin"
    for body, code in (({"files": {"../ch02.py": "x"}}, 400),
                       ({"files": {"ch02.py": 3}}, 400), ({"nothing": 1}, 400),
                       ({"files": {"ch02.py": "forged = 1\n"}, "student": b}, 200)):
        req = urllib.request.Request(service, data=json.dumps(body).encode(), method="POST",
                                     headers={"Authorization": f"token {room.tokens[a]}"})
        try:
            with urllib.request.urlopen(req, timeout=30) as resp:
                got = resp.status
        except urllib.error.HTTPError as exc:
            got = exc.code
        assert got == code, (body, got)
    req = urllib.request.Request(service, data=b'{"files": {"ch02.py": "x"}}', method="POST")
    with pytest.raises(urllib.error.HTTPError) as refused:  # no token: no hand-in
        urllib.request.urlopen(req, timeout=30)
    assert refused.value.code == 403
    # the forged hand-in landed under A (and is replaced below by A's real one)
    srv_a.execute(room.kernels[a], "cvlib.submit('2')")
    # the instructor's account sees the hand-ins, a student's does not
    teacher = room.server(INSTRUCTOR)
    k = teacher.start_kernel()
    r = teacher.execute(k, "import os; print(sorted(os.listdir(os.path.expanduser('~/handins'))))")
    assert all(n in r["stdout"] for n in room.students), r


def test_web_student_signs_up_logs_in_and_gets_a_kernel(classroom, browser):
    room = classroom
    page = browser.new_page()
    password = "a-long-pass-phrase-2027"
    page.goto(room.base + "/hub/signup")
    page.fill("#username_input", WEB_STUDENT)
    page.fill("#password_input", password)
    page.fill("#password_confirmation_input", password)
    page.click("#signup_submit")
    page.wait_for_selector(".alert")  # NativeAuthenticator says "sent to the admin" even when
    assert "error" not in page.inner_text(".alert").lower()  # the class list approved it
    # someone not on the class list can sign up, but not log in before an instructor approves
    page.goto(room.base + "/hub/signup")
    page.fill("#username_input", f"{PREFIX}stranger")
    page.fill("#password_input", password)
    page.fill("#password_confirmation_input", password)
    page.click("#signup_submit")
    page.wait_for_selector(".alert")
    page.goto(room.base + "/hub/login")
    page.fill("#username_input", f"{PREFIX}stranger")
    page.fill("#password_input", password)
    page.click("#login_submit")
    page.wait_for_load_state()
    page.screenshot(path=str(OUTPUT / "hub-stranger-login.png"))
    assert f"/user/{PREFIX}stranger" not in page.url
    assert f"{PREFIX}stranger" not in {u["name"] for u in room.api("users")}
    page.goto(room.base + "/hub/login")
    page.fill("#username_input", WEB_STUDENT)
    page.fill("#password_input", "wrong-password-here")
    page.click("#login_submit")
    page.wait_for_selector("#login_submit")
    assert "/hub/login" in page.url
    page.fill("#username_input", WEB_STUDENT)
    page.fill("#password_input", password)
    t0 = time.monotonic()
    page.click("#login_submit")
    page.wait_for_url(re.compile(r".*/user/%s/lab.*" % WEB_STUDENT), timeout=240_000)
    # the kernel runs when the status bar says "Python 3 (ipykernel) | Idle" (as tests/browser)
    page.wait_for_function("""() => document.querySelector('.jp-Dialog') ||
        [...document.querySelectorAll('.jp-StatusBar-TextItem')].some(
            e => /\\|\\s*Idle\\s*$/.test(e.textContent))""", timeout=240_000, polling=250)
    MEASURED["login to running kernel, browser (s)"] = time.monotonic() - t0
    page.screenshot(path=str(OUTPUT / "hub-web-student-front-page.png"))
    dialog = page.query_selector(".jp-Dialog")
    assert dialog is None, f"Lab showed a dialog: {dialog.inner_text()!r}"
    assert "course/book/index.ipynb" in page.url
    tab = page.inner_text(".lm-DockPanel-tabBar .lm-TabBar-tab.lm-mod-current")
    assert "index.ipynb" in tab, tab
    page.close()
    user = pwd.getpwnam(WEB_STUDENT)
    assert psutil.Process(_pids(room)[WEB_STUDENT]).uids().real == user.pw_uid


class Monitor(threading.Thread):
    """GETs the hub's API and one student's server through the proxy, 4 times a second."""

    def __init__(self, room, student):
        super().__init__(daemon=True)
        self.urls = [(room.base + "/hub/api/", None),
                     (f"{room.base}/user/{student}/api/status", room.tokens[student])]
        self.times, self.failures, self.stop = [], 0, threading.Event()

    def run(self):
        while not self.stop.is_set():
            for url, token in self.urls:
                t = time.monotonic()
                ok = _get(url, token) == 200
                self.times.append(time.monotonic() - t)
                self.failures += not ok
            self.stop.wait(0.25)

    def summary(self):
        ms = sorted(1000 * t for t in self.times)
        return {"requests": len(ms), "failed": self.failures,
                "median (ms)": statistics.median(ms), "p95 (ms)": ms[int(0.95 * (len(ms) - 1))],
                "max (ms)": ms[-1]}


def test_collect_grade_and_return(classroom):
    room = classroom
    out = room.work / "term"
    state = ["--state", room.s["state"]]
    cvlib("hub", *state, "collect", str(out))
    subs = out / "submissions"
    assert sorted(p.name for p in subs.iterdir()) == sorted(room.handed)
    for name, files in room.handed.items():
        got = {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in (subs / name).iterdir()}
        assert got == files, name  # the latest of each file, never an older one
    rows = list(csv.DictReader(open(out / "handins.csv")))
    assert {(r["student"], r["file"]) for r in rows if r["late"] == "True"} == \
        {(n, "ch03.py") for n, f in room.handed.items() if "ch03.py" in f}
    idle = Monitor(room, room.students[0])
    idle.start()
    time.sleep(8)
    idle.stop.set()
    idle.join()
    busy = Monitor(room, room.students[0])
    busy.start()
    t0 = time.monotonic()
    cvlib("grade", "--batch", str(subs), "--out", str(out / "graded"), "--jobs", "2",
          "--chapters", "2,3", "--no-progress")
    MEASURED["batch grading, 2 jobs (s)"] = time.monotonic() - t0
    busy.stop.set()
    busy.join()
    MEASURED["hub latency, idle"] = idle.summary()
    MEASURED["hub latency, while grading"] = busy.summary()
    assert busy.failures == 0, busy.summary()
    cvlib("hub", *state, "return", str(out / "graded"), "--handins", str(out / "handins.csv"))
    scores = {}
    for name in room.handed:
        results = json.loads((out / "graded" / name / "results.json").read_text())
        srv = room.server(name)
        mine = json.loads(srv.get_text("feedback/score.json"))
        assert mine["score"] == results["score"], name
        assert srv.get_text("feedback/feedback.md").endswith(
            (out / "graded" / name / "feedback.md").read_text())
        late = "ch03.py" in room.handed[name]
        assert ("(late)" in srv.get_text("feedback/feedback.md")) == late, name
        scores[name] = (room.expected[name][0], mine["score"], mine["max_score"])
        r = srv.execute(room.kernels[name], "print(cvlib.feedback().data[:200])") \
            if room.expected[name][0] not in ("kill_everything", "loop_in_call") else None
        assert r is None or "No feedback" not in r["stdout"], r
    ch2 = {s for n, (k, s, _) in scores.items()
           if k == "correct" and "ch03.py" not in room.handed[n]}
    assert len(ch2) == 1, scores  # every correct Chapter 2 gets the same, full, score
    full2 = ch2.pop()
    for name, (kind, score, top) in scores.items():
        if kind == "wrong-then-correct":
            assert score == full2, (name, scores)  # the latest hand-in was graded
        elif kind == "correct":
            assert score > full2 if "ch03.py" in room.handed[name] else score == full2
        elif kind in ("wrong", "stub", "steal_solutions", "kill_everything", "loop_in_call"):
            assert score < full2, (name, kind, score, full2)
    MEASURED["scores by kind"] = {k: sorted({s for kk, s, _ in scores.values() if kk == k})
                                  for k in sorted({k for k, _, _ in scores.values()})}
    # one student's feedback is not another's to read
    a, b = room.students[0], room.students[1]
    assert room.server(b).status("api/contents/feedback/feedback.md", room.tokens[a]) == 403
    r = room.server(a).execute(room.kernels[a], "open(%r).read()" % str(
        Path(pwd.getpwnam(b).pw_dir) / "feedback" / "feedback.md"))
    assert r["error"] and "PermissionError" in r["error"]


def test_a_student_who_kills_everything_kills_only_their_own_server(classroom):
    room = classroom
    killer = next(n for n, (k, _, _) in room.expected.items() if k == "kill_everything")
    srv = room.server(killer)
    with pytest.raises(Exception):  # their own server goes down mid-request
        srv.execute(room.kernels[killer], "import cvlib\ncvlib.check('2.1')", timeout=30)
    time.sleep(3)
    uid = pwd.getpwnam(killer).pw_uid
    assert not [p for p in psutil.process_iter(["uids", "status"])  # (a zombie is dead:
                if p.info["uids"] and p.info["uids"].real == uid  # the hub reaps it on its poll)
                and p.info["status"] != psutil.STATUS_ZOMBIE]
    assert _get(room.base + "/hub/api/") == 200
    others = [n for n in room.students if n != killer]
    assert all(room.server(n).status("api/status") == 200 for n in others)
    MEASURED["complete"] = True
