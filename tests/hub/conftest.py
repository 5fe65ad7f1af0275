"""The course hub, end to end, on this machine: ``make test-hub`` (CI runs it after ``make test``).

One JupyterHub for the whole session, started the way the README tells an instructor to
(``cvlib hub start --course course.toml --background``), on loopback, with a state folder, a
home root and Unix groups of its own (``cvt-*``), so a real course on the machine is never
touched. It needs root (one Unix account per student); CI runs as root. At the end it stops
the hub (every server with it), deletes the accounts, homes and groups it made, checks that no
process of theirs is left, and writes the measurements to ``bench/HUB.md``.

Collected only when pytest is pointed at this folder (``pytest tests/hub``), so ``pytest tests``
does not start a hub.
"""
from __future__ import annotations

import grp
import json
import os
import pwd
import shutil
import stat
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
OUTPUT = ROOT / "test-output"  # screenshots and the hub's log (git-ignored), as tests/browser


def _browser_env():
    """tests/browser's settings (Chromium, its flags, the caches), imported only when used."""
    sys.path.insert(0, str(HERE.parent))
    from browser import browser_env
    return browser_env

PREFIX = "cvt"          # every account, group and folder the test makes starts with this
STUDENT_GROUP, INSTRUCTOR_GROUP = f"{PREFIX}-students", f"{PREFIX}-instructors"
INSTRUCTOR, WEB_STUDENT = f"{PREFIX}teach", f"{PREFIX}web"
N_STUDENTS = 20
PYTHON = ROOT / ".venv" / "bin" / "python"

#: Measurements, written to bench/HUB.md at the end of a complete run.
MEASURED: dict = {}



def cvlib(*args, check=True, timeout=900, **kw) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    for key, value in _browser_env().CACHE_ENV.items():
        env.setdefault(key, str(value))
    r = subprocess.run([str(PYTHON if PYTHON.exists() else sys.executable), "-m", "cvlib", *args],
                       cwd=ROOT, env=env, capture_output=True, text=True, timeout=timeout, **kw)
    if check and r.returncode != 0:
        pytest.fail(f"cvlib {' '.join(args)} exited {r.returncode}:\n{r.stdout}\n{r.stderr}")
    return r


def _course_accounts() -> list[str]:
    names = []
    for group in (STUDENT_GROUP, INSTRUCTOR_GROUP):
        try:
            names += grp.getgrnam(group).gr_mem
        except KeyError:
            pass
    return names


def _remove_leftovers(state: Path | None) -> None:
    """Accounts and groups of an earlier run that died before its clean-up."""
    for name in _course_accounts():
        subprocess.run(["pkill", "-KILL", "-u", name], capture_output=True)
        subprocess.run(["userdel", "--remove", name], capture_output=True)
    for group in (STUDENT_GROUP, INSTRUCTOR_GROUP):
        subprocess.run(["groupdel", group], capture_output=True)


class Classroom:
    """The running hub as the tests see it."""

    def __init__(self, work: Path, settings: dict):
        self.work, self.s = work, settings
        self.base = f"http://127.0.0.1:{settings['port']}"
        self.students = [f"{PREFIX}{i:02d}" for i in range(1, N_STUDENTS + 1)]
        self.tokens: dict = {}
        self.kernels: dict = {}
        self.expected: dict = {}   # student -> what they hand in
        self.handed: dict = {}     # student -> {file: sha256 of the latest hand-in}

    def api(self, path, method="GET", body=None, token=None):
        from cvlib.classroom import hub
        return hub.api(self.s, path, method, body, token)

    def server(self, name):
        from .jupyter_api import Server
        if name not in self.tokens:
            self.tokens[name] = self.api(f"users/{name}/tokens", "POST",
                                         {"note": "cvlib e2e test"})["token"]
        return Server(self.base, name, self.tokens[name])


@pytest.fixture(scope="session")
def classroom(request):
    if os.geteuid() != 0:
        pytest.skip("the hub's end-to-end test makes one Unix account per student: run it as "
                    "root (CI does), e.g. sudo make test-hub")
    if not (ROOT / "tools" / "hub" / "node_modules" / ".bin" / "configurable-http-proxy").exists():
        pytest.fail("the hub's proxy is missing: run tools/hub/install.sh (make test-hub does)")
    _remove_leftovers(None)
    repo_mode = stat.S_IMODE(ROOT.stat().st_mode)
    work = Path(tempfile.mkdtemp(prefix=f"{PREFIX}-hub-", dir="/tmp"))
    os.chmod(work, 0o755)
    course = work / "course.toml"
    course.write_text(f'''name = "Ballard & Brown, end-to-end test"
instructors = ["{INSTRUCTOR}"]
students = ["{WEB_STUDENT}"]   # the rest are created through the REST API

[due]
ch02 = "2099-01-01T00:00:00+00:00"
ch03 = "2001-01-01T00:00:00+00:00"

[hub]
home_root = "{work / 'homes'}"
student_group = "{STUDENT_GROUP}"
instructor_group = "{INSTRUCTOR_GROUP}"
''')
    OUTPUT.mkdir(exist_ok=True)
    t0 = time.monotonic()
    # The release is checked by tests/grading; here it only has to be built (no notebook runs).
    cvlib("release", str(work / "release"), "--verify", "none")
    MEASURED["release build (s)"] = time.monotonic() - t0
    t0 = time.monotonic()
    cvlib("hub", "--state", str(work / "state"), "start", "--course", str(course),
          "--release", str(work / "release"), "--background", "--port", str(_port()))
    MEASURED["hub start, students' environment included (s)"] = time.monotonic() - t0
    settings = json.loads((work / "state" / "hub" / "settings.json").read_text())
    room = Classroom(work, settings)
    uids = {}
    try:
        yield room
    finally:
        log = work / "state" / "hub" / "jupyterhub.log"
        if log.exists():
            shutil.copy(log, OUTPUT / "hub-jupyterhub.log")
        for name in _course_accounts():
            uids[name] = pwd.getpwnam(name).pw_uid
        cvlib("hub", "--state", str(work / "state"), "stop", check=False)
        cvlib("hub", "--state", str(work / "state"), "remove-users", check=False)
        left = _processes_of(set(uids.values()))
        for p in left:
            p.kill()
        subprocess.run(["rm", "-rf", str(work)])  # (faster than shutil for 60 000 links)
        problems = []
        if left:
            problems.append(f"processes left after stop: {[p.pid for p in left]}")
        if _course_accounts() or any(_exists(n) for n in uids):
            problems.append(f"accounts left: {_course_accounts()}")
        if stat.S_IMODE(ROOT.stat().st_mode) != repo_mode:
            os.chmod(ROOT, repo_mode)
            problems.append("the repository's mode was not restored")
        if problems:
            pytest.fail("; ".join(problems))
        if MEASURED.get("complete") and request.session.testsfailed == 0:
            from .report import write
            write(MEASURED)


def _port() -> int:
    from cvlib.notebooks import free_port
    return free_port(8600)


def _exists(name) -> bool:
    try:
        pwd.getpwnam(name)
        return True
    except KeyError:
        return False


def _processes_of(uids: set) -> list:
    import psutil
    out = []
    for p in psutil.process_iter(["uids"]):
        try:
            if p.info["uids"] and p.info["uids"].real in uids:
                out.append(p)
        except psutil.Error:
            pass
    return out


@pytest.fixture(scope="session")
def browser():
    """Debian's Chromium, headless, reaching only this machine (tests/browser's launcher)."""
    with _browser_env().chromium(f"{PREFIX}-chromium-", "test-hub") as ctx:
        yield ctx
