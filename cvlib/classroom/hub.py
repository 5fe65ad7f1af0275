"""The hub on one machine: state folder, student environment, Unix users and homes, processes.

``cvlib hub start --course course.toml`` (``make hub``) prepares, then runs JupyterHub:

* **State** (``[hub] state``, default ``/srv/cvlib-hub`` as root, ``.hub/`` in the repository
  otherwise): ``hub/`` (database, cookie secret, tokens, logs; mode 0700), ``release/`` (the
  student release, built once by ``cvlib release``), ``env/`` (the students' Python
  environment), ``exchange/`` (the hand-in store, ``root:cvlib-instructors`` 2750).
* **The students' environment** is the project's ``.venv`` linked file by file (hard links;
  a copy across file systems) into ``env/`` with cvlib replaced by the student release's
  cvlib (no grader) and the scripts pointed at it. Students never run anything from the
  repository, which the hub closes to other users (``chmod o-rwx``; ``stop`` restores the
  mode it found), so ``solutions/`` and the hidden tests are out of their reach.
* **Users**, as root: every hub user gets a Unix account of the same name on first start of
  their server (``useradd``, supplementary group ``cvlib-students`` or
  ``cvlib-instructors``), a home of mode 0700 under ``[hub] home_root`` with a copy of the
  release in ``~/course``, and their server runs as that user. A name that already belongs to
  an account outside those groups (``root``, ``daemon``, a colleague) is refused. Not root:
  every server runs as the user who started the hub, in ``STATE/homes/NAME``; students could
  read one another's files, so this is for trying the hub, never for a class.
"""
from __future__ import annotations

import grp
import json
import os
import pwd
import secrets
import shutil
import signal
import stat
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

from ..notebooks import free_port
from .course import USERNAME, Course

ROOT = Path(__file__).resolve().parents[2]
STUDENTS, INSTRUCTORS = "cvlib-students", "cvlib-instructors"
PROXY = ROOT / "tools" / "hub" / "node_modules" / ".bin" / "configurable-http-proxy"
SERVICE = "cvlib-exchange"
FRONT_PAGE = "/lab/tree/course/book/index.ipynb"
_ACCOUNTS = threading.Lock()
ENV_LAYOUT = 3  # bump when build_env changes what it makes: existing environments are rebuilt


def is_root() -> bool:
    return os.geteuid() == 0


def default_state() -> Path:
    return Path("/srv/cvlib-hub") if is_root() else ROOT / ".hub"


# --- settings: what `start` decided, read by the hub's config and the service ---------------

def make_settings(course: Course, state: Path, port: int | None = None,
                  home_root: Path | None = None) -> dict:
    hub = course.hub
    state = Path(state).resolve()
    port = port or int(hub.get("port", 0)) or free_port(8000)
    return {
        "course": course.to_json(), "root": is_root(), "repo": str(ROOT),
        "state": str(state), "store": str(state / "exchange"), "env": str(state / "env"),
        "release": str(state / "release"),
        "home_root": str(home_root or hub.get("home_root", "/home" if is_root()
                                              else state / "homes")),
        "ip": "127.0.0.1" if "ip" not in hub else str(hub["ip"]), "port": port,
        "hub_port": free_port(port + 1), "proxy_api_port": free_port(port + 11),
        "service_port": free_port(port + 21), "proxy": str(PROXY),
        "front_page": FRONT_PAGE,
        "student_group": str(hub.get("student_group", STUDENTS)),
        "instructor_group": str(hub.get("instructor_group", INSTRUCTORS)),
    }


def settings_path(state) -> Path:
    return Path(state) / "hub" / "settings.json"


def load_settings(state) -> dict:
    path = settings_path(state)
    if not path.is_file():
        raise SystemExit(f"no hub was started with state {state} ({path} is missing)")
    return json.loads(path.read_text())


# --- preparing the state folder ---------------------------------------------------------------

def ensure_group(name: str) -> int:
    try:
        return grp.getgrnam(name).gr_gid
    except KeyError:
        subprocess.run(["groupadd", "--system", name], check=True)
        return grp.getgrnam(name).gr_gid


def prepare_state(s: dict, release_from: Path | None = None, log=print) -> None:
    state = Path(s["state"])
    for sub, mode in (("", 0o755), ("hub", 0o700)):
        (state / sub).mkdir(parents=True, exist_ok=True)
        os.chmod(state / sub, mode)
    store = Path(s["store"])
    store.mkdir(exist_ok=True)
    if s["root"]:
        os.chown(store, 0, ensure_group(s["instructor_group"]))
        ensure_group(s["student_group"])
        os.chmod(store, 0o2750)
    build_release(Path(s["release"]), release_from, log)
    build_env(Path(s["env"]), Path(s["release"]), log)
    token = state / "hub" / "admin-token"
    if not token.exists():
        token.write_text(secrets.token_hex(32))
        os.chmod(token, 0o600)


def build_release(release: Path, release_from: Path | None, log) -> None:
    if (release / "book" / "index.ipynb").is_file():
        return
    if release.exists():
        shutil.rmtree(release)
    if release_from is not None:
        log(f"cvlib hub: the student release from {release_from}")
        shutil.copytree(release_from, release, symlinks=True)
    else:
        log("cvlib hub: building the student release (cvlib release; a few minutes, once)")
        r = subprocess.run([sys.executable, "-m", "cvlib", "release", str(release)])
        if r.returncode != 0:
            shutil.rmtree(release, ignore_errors=True)
            raise SystemExit("cvlib hub: the student release did not build; see above")
    _world_readable(release)


def _world_readable(top: Path) -> None:
    for dirpath, dirnames, filenames in os.walk(top):
        os.chmod(dirpath, 0o755)
        for f in filenames:
            p = os.path.join(dirpath, f)
            if not os.path.islink(p):
                os.chmod(p, os.stat(p).st_mode | 0o444)


def _link_tree(src: Path, dst: Path) -> None:
    """Hard-link every file of `src` into `dst` (copy where links cannot cross file systems)."""
    def link(s, d):
        try:
            os.link(s, d)
        except OSError:
            shutil.copy2(s, d)
    shutil.copytree(src, dst, symlinks=True, copy_function=link)


def _open_to_others(path: str) -> bool:
    """Can a user who is neither owner nor group member run `path` (every folder on the way)?"""
    real = Path(os.path.realpath(path))
    return all(os.stat(p).st_mode & 0o001 for p in [real, *real.parents])


def base_python() -> str:
    """The interpreter the students' environment runs on: .venv's own if students can run it,
    else the system's Python of the same minor version (3.11 wheels run on any 3.11)."""
    venv_python = ROOT / ".venv" / "bin" / "python"
    if _open_to_others(str(venv_python)):
        return os.path.realpath(venv_python)
    minor = f"python{sys.version_info.major}.{sys.version_info.minor}"
    for folder in ("/usr/local/bin", "/usr/bin"):
        candidate = os.path.join(folder, minor)
        if os.path.exists(candidate) and _open_to_others(candidate):
            return candidate
    raise SystemExit(f"cvlib hub: students cannot run {os.path.realpath(venv_python)} (a folder "
                     f"on its path is closed to other users) and there is no /usr/bin/{minor}; "
                     f"install Debian's {minor} or build .venv from a Python outside /root")


def build_env(env: Path, release: Path, log) -> None:
    """The students' environment: the project's .venv, linked, without the repository's cvlib."""
    venv = ROOT / ".venv"
    stamp_src = venv / ".environment-installed"
    stamp = env / ".from-environment"
    want = f"{ENV_LAYOUT} {stamp_src.stat().st_mtime_ns if stamp_src.exists() else 0}"
    if stamp.is_file() and stamp.read_text() == want:
        return
    base = base_python()
    log(f"cvlib hub: the students' environment in {env} ({base}, packages linked from .venv)")
    if env.exists():
        shutil.rmtree(env)
    subprocess.run([base, "-m", "venv", "--without-pip", str(env)], check=True)
    site_src = next((venv / "lib").glob("python3*/site-packages"))
    site = env / "lib" / site_src.parent.name / "site-packages"
    shutil.rmtree(site)
    _link_tree(site_src, site)
    for sub in ("share", "etc"):
        if (venv / sub).is_dir():
            _link_tree(venv / sub, env / sub)
    for junk in list(site.glob("__editable__*cvlib*")) + list(site.glob("ballard_brown_cvlib*")):
        (shutil.rmtree if junk.is_dir() else os.unlink)(junk)
    shutil.copytree(release / "cvlib", site / "cvlib")
    _world_readable(site / "cvlib")
    for script in (venv / "bin").iterdir():
        target = env / "bin" / script.name
        if script.is_symlink() or target.exists() or target.is_symlink():
            continue
        data = script.read_bytes()
        if data.startswith(b"#!"):  # console scripts, activate: point them at env
            target.write_bytes(data.replace(str(venv).encode(), str(env).encode()))
            os.chmod(target, 0o755)
    (env / "bin" / "cvlib").write_text(f"#!{env}/bin/python\nimport sys\nfrom cvlib.cli import "
                                       "main\nsys.exit(main())\n")
    os.chmod(env / "bin" / "cvlib", 0o755)
    stamp.write_text(want)


# --- the repository, closed to students ----------------------------------------------------

def close_repository(s: dict, log=print) -> None:
    """``chmod o-rwx`` the repository as root (students must not read solutions/); remembered."""
    if not s["root"]:
        return
    repo = Path(s["repo"])
    mode = stat.S_IMODE(repo.stat().st_mode)
    saved = Path(s["state"]) / "hub" / "repo-mode"
    if not saved.exists():
        saved.write_text(oct(mode))
    if mode & 0o007:
        os.chmod(repo, mode & ~0o007)
        log(f"cvlib hub: closed {repo} to other users (was {oct(mode)}), so that students cannot "
            "read solutions/ or the hidden tests; `cvlib hub stop` restores it")


def reopen_repository(s: dict) -> None:
    saved = Path(s["state"]) / "hub" / "repo-mode"
    if saved.exists():
        os.chmod(s["repo"], int(saved.read_text(), 8))
        saved.unlink()


# --- users and homes (called by the hub before each spawn) ---------------------------------

def role_of(name: str, s: dict) -> str:
    return "instructor" if name in s["course"]["instructors"] else "student"


def ensure_user(name: str, s: dict) -> pwd.struct_passwd:
    """The Unix account of hub user `name`, created on first use; refuses any other account."""
    if not USERNAME.match(name):
        raise ValueError(f"{name!r} is not a course user name")
    group = s["instructor_group"] if role_of(name, s) == "instructor" else s["student_group"]
    with _ACCOUNTS:  # useradd locks /etc/passwd: one at a time
        user = _account(name, group, s)
    if name not in grp.getgrnam(group).gr_mem:
        raise PermissionError(f"the Unix account {name!r} exists and is not in {group}: it is not "
                              "a course account, so the hub will not run a server as it")
    return user


def _account(name: str, group: str, s: dict) -> pwd.struct_passwd:
    try:
        return pwd.getpwnam(name)
    except KeyError:
        Path(s["home_root"]).mkdir(parents=True, exist_ok=True)
        subprocess.run(["useradd", "--create-home", "--base-dir", s["home_root"],
                        "--user-group", "--groups", group, "--shell", "/bin/bash",
                        "--comment", "cvlib course", name], check=True, capture_output=True)
        return pwd.getpwnam(name)


def prepare_home(name: str, s: dict) -> Path:
    """Home with ``course/`` (a copy of the release) and ``feedback/``; returns the home."""
    if s["root"]:
        user = ensure_user(name, s)
        home, uid, gid = Path(user.pw_dir), user.pw_uid, user.pw_gid
    else:
        home, uid, gid = Path(s["home_root"]) / name, None, None
        home.mkdir(parents=True, exist_ok=True)
    if not (home / "course").exists():
        shutil.copytree(s["release"], home / "course", symlinks=True)
        (home / "feedback").mkdir(exist_ok=True)
        if role_of(name, s) == "instructor":
            (home / "handins").symlink_to(Path(s["store"]) / "handins")
        if uid is not None:
            for dirpath, dirnames, filenames in os.walk(home):
                for p in [dirpath] + [os.path.join(dirpath, f) for f in filenames + dirnames]:
                    os.lchown(p, uid, gid)
    if uid is not None:
        os.chmod(home, 0o700)
    return home


def remove_users(s: dict, log=print) -> list[str]:
    """Delete the Unix accounts (and homes) of the course groups; the groups too."""
    removed = []
    for group in (s["student_group"], s["instructor_group"]):
        try:
            members = grp.getgrnam(group).gr_mem
        except KeyError:
            continue
        for name in members:
            subprocess.run(["userdel", "--remove", name], capture_output=True)
            removed.append(name)
        subprocess.run(["groupdel", group], capture_output=True)
    log(f"cvlib hub: removed {len(removed)} accounts and their homes")
    return removed


# --- the hub's processes --------------------------------------------------------------------

def hub_env(s: dict) -> dict:
    env = dict(os.environ, CVLIB_HUB_SETTINGS=str(settings_path(s["state"])),
               PYTHONDONTWRITEBYTECODE="1")
    env.pop("JUPYTERHUB_API_TOKEN", None)
    return env


def write_config(s: dict) -> Path:
    config = Path(s["state"]) / "hub" / "jupyterhub_config.py"
    config.write_text("# Written by `cvlib hub start`; the settings are in settings.json.\n"
                      "from cvlib.classroom.hubconfig import configure\n"
                      "configure(get_config())  # noqa: F821\n")
    settings_path(s["state"]).write_text(json.dumps(s, indent=1))
    return config


def api(s: dict, path: str, method: str = "GET", body=None, token: str | None = None,
        timeout: float = 30):
    """A call to the hub's REST API (``/hub/api/PATH``) with the course's admin token."""
    token = token or (Path(s["state"]) / "hub" / "admin-token").read_text().strip()
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(f"http://127.0.0.1:{s['port']}/hub/api/{path}", data=data,
                                 method=method, headers={"Authorization": f"token {token}"})
    with urllib.request.urlopen(req, timeout=timeout) as resp:
        raw = resp.read()
    return json.loads(raw) if raw else None


def start(course: Course, state=None, port=None, home_root=None, release_from=None,
          background: bool = False, log=print) -> dict:
    """Prepare and start the hub; in the foreground (Ctrl-C stops it) unless `background`."""
    if not PROXY.exists():
        raise SystemExit(f"cvlib hub: {PROXY} is missing; run tools/hub/install.sh "
                         "(make hub does)")
    s = make_settings(course, Path(state or default_state()), port, home_root)
    if not s["root"]:
        log("cvlib hub: NOT root, so every student's server runs as "
            f"{pwd.getpwuid(os.getuid()).pw_name}, in {s['home_root']}/NAME, and students can "
            "read one another's files and hand-ins. That is for trying the hub; for a class "
            "start it as root (sudo make hub), which gives every student a Unix account.")
    prepare_state(s, release_from, log)
    close_repository(s, log)
    config = write_config(s)
    cmd = [sys.executable, "-m", "jupyterhub", "-f", str(config)]
    log(f"cvlib hub: {course.name}: http://{s['ip']}:{s['port']}/ "
        f"({len(course.students)} students on the class list; instructors "
        f"{', '.join(course.instructors)})")
    if not background:
        proc = subprocess.Popen(cmd, cwd=Path(s["state"]) / "hub", env=hub_env(s))
        try:
            proc.wait()
        except KeyboardInterrupt:  # JupyterHub got the same Ctrl-C: it stops every server
            proc.wait()
        finally:
            reopen_repository(s)
        return s
    logfile = open(Path(s["state"]) / "hub" / "jupyterhub.log", "ab")
    proc = subprocess.Popen(cmd, cwd=Path(s["state"]) / "hub", env=hub_env(s), stdout=logfile,
                            stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                            start_new_session=True)
    (Path(s["state"]) / "hub" / "hub.pid").write_text(str(proc.pid))
    deadline = time.monotonic() + 120
    while True:
        if proc.poll() is not None:
            reopen_repository(s)
            tail = (Path(s["state"]) / "hub" / "jupyterhub.log").read_text()[-3000:]
            raise SystemExit(f"cvlib hub: JupyterHub exited ({proc.returncode}):\n{tail}")
        try:
            api(s, "", timeout=5)
            break
        except OSError:
            if time.monotonic() > deadline:
                raise SystemExit("cvlib hub: JupyterHub did not answer within 120 s")
            time.sleep(0.3)
    s["pid"] = proc.pid
    return s


def stop(state=None, log=print) -> None:
    """Stop a background hub (its servers stop with it) and reopen the repository."""
    s = load_settings(state or default_state())
    pidfile = Path(s["state"]) / "hub" / "hub.pid"
    if pidfile.exists():
        pid = int(pidfile.read_text())
        try:
            os.killpg(pid, signal.SIGTERM)
            for _ in range(300):
                os.killpg(pid, 0)
                time.sleep(0.1)
            os.killpg(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        pidfile.unlink()
        log("cvlib hub: stopped")
    reopen_repository(s)
