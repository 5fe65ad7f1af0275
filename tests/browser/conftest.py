"""The browser tests' fixtures: one JupyterLab server and one headless Chromium per session.

These tests use the book the way a student does: in JupyterLab (started as ``make lab`` starts
it) and on the static HTML edition (``make site``), both in Debian's Chromium driven by
Playwright. They run with ``make test-browser`` (part of ``make test``), which installs Chromium
with ``tools/install-chromium.sh`` where it is missing; Playwright never downloads a browser.

They are collected only when pytest is pointed at this folder (``pytest tests/browser``), so the
library run ``pytest tests`` does not start a browser.

Everything the server and kernels write (Jupyter runtime files, IPython and matplotlib caches)
goes under the project's ``.cache/``; screenshots go to ``test-output/``.
"""
from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from .browser_env import CACHE_ENV, HERE, LAB_COPY, OUTPUT, ROOT, TIMINGS, chromium

LAB_START_TIMEOUT = 120  # seconds; a loaded 2-core machine needs ~10-30 s



@pytest.fixture(scope="session", autouse=True)
def _fresh_output():
    """Screenshots of an earlier run must not pass for this run's."""
    OUTPUT.mkdir(exist_ok=True)
    for old in OUTPUT.glob("*.png"):
        old.unlink()
    yield


# --- the JupyterLab server -----------------------------------------------------------------

class Lab:
    """A running JupyterLab server: ``url(path)`` gives the address of a file in the project."""

    def __init__(self, proc: subprocess.Popen, port: int | None, token: str | None, log: Path):
        self.proc, self.log = proc, log
        self.set_address(port, token)

    def set_address(self, port: int | None, token: str | None) -> None:
        self.port, self.token = port, token
        self.base = f"http://127.0.0.1:{port}"

    def url(self, relpath: str) -> str:
        # `?reset` starts from an empty workspace, so runs do not depend on the last one.
        return f"{self.base}/lab/tree/{relpath}?reset&token={self.token}"

    def api(self, path: str, method: str = "GET"):
        req = urllib.request.Request(f"{self.base}/api/{path}", method=method,
                                     headers={"Authorization": f"token {self.token}"})
        with urllib.request.urlopen(req, timeout=10) as resp:
            return resp.read()

    def log_tail(self, n: int = 40) -> str:
        try:
            return "\n".join(self.log.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return ""


def _stop(proc: subprocess.Popen, lab: Lab | None) -> None:
    """Shut the server down (its kernels too), then make sure nothing of it is left."""
    import psutil
    try:
        family = psutil.Process(proc.pid).children(recursive=True)
    except psutil.NoSuchProcess:
        family = []
    if proc.poll() is None and lab is not None:
        try:
            lab.api("shutdown", method="POST")  # shuts the kernels down, then the server
            proc.wait(timeout=15)
        except Exception:  # noqa: BLE001 - fall through to signals
            pass
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)
    # Kernels run in sessions of their own: end any the shutdown left behind.
    for child in family:
        try:
            child.kill()
        except psutil.NoSuchProcess:
            pass
    psutil.wait_procs(family, timeout=5)


def _snapshot() -> dict:
    """The files a Lab session could write back to: notebooks and exercise modules."""
    files = [p for pattern in ("book/*.ipynb", "exercises/*", "solutions/*.ipynb",
                               "tests/browser/fixtures/*.ipynb") for p in ROOT.glob(pattern)]
    return {p: p.read_bytes() for p in files if p.is_file()}


@pytest.fixture(scope="session")
def lab(tmp_path_factory):
    """One JupyterLab server for the whole session, started as `make lab` starts it
    (tools/lab.py), on a free port with a token of ours.

    Lab's autosave is turned off (user settings in a temporary folder), so running a notebook
    never writes its outputs back into the book; the notebooks are compared with a snapshot
    at the end, restored and reported if anything changed them all the same.
    """
    env = dict(os.environ)
    for key, value in CACHE_ENV.items():
        env.setdefault(key, str(value))
    for key in ("MPLCONFIGDIR", "IPYTHONDIR", "JUPYTER_RUNTIME_DIR"):
        Path(env[key]).mkdir(parents=True, exist_ok=True)
    settings = tmp_path_factory.mktemp("lab-user-settings")
    (settings / "@jupyterlab" / "docmanager-extension").mkdir(parents=True)
    (settings / "@jupyterlab" / "docmanager-extension" / "plugin.jupyterlab-settings").write_text(
        '{"autosave": false}')
    env["JUPYTERLAB_SETTINGS_DIR"] = str(settings)
    env["JUPYTERLAB_WORKSPACES_DIR"] = str(tmp_path_factory.mktemp("lab-workspaces"))
    # tools/lab.py saves the book's notebooks into working copies: here, a folder of the run's
    shutil.rmtree(LAB_COPY, ignore_errors=True)
    env["CVLIB_READER_COPY"] = str(LAB_COPY)
    env.pop("DISPLAY", None)
    env.pop("WAYLAND_DISPLAY", None)
    OUTPUT.mkdir(exist_ok=True)
    log = OUTPUT / "jupyterlab.log"
    python = ROOT / ".venv" / "bin" / "python"
    cmd = [str(python if python.exists() else sys.executable), str(ROOT / "tools" / "lab.py"),
           "--no-browser"]
    before = _snapshot()
    with open(log, "wb") as fh:
        proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=fh, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True)
    server = Lab(proc, None, None, log)
    started = time.monotonic()
    try:
        deadline = time.monotonic() + LAB_START_TIMEOUT
        while True:
            if proc.poll() is not None:
                pytest.fail(f"JupyterLab exited with {proc.returncode}:\n{server.log_tail()}")
            try:
                if server.token is None:  # tools/lab.py prints the URL it chose, then starts Lab
                    m = re.search(r"http://127\.0\.0\.1:(\d+)/\S*\?token=(\w+)",
                                  log.read_text(errors="replace"))
                    if m is None:
                        raise OSError("no URL yet")
                    server.set_address(int(m.group(1)), m.group(2))
                server.api("status")
                break
            except OSError:
                if time.monotonic() > deadline:
                    pytest.fail(f"JupyterLab did not answer within {LAB_START_TIMEOUT} s:\n"
                                f"{server.log_tail()}")
                time.sleep(0.3)
        TIMINGS["JupyterLab start-up"] = time.monotonic() - started
        yield server
    finally:
        _stop(proc, server)
        changed = [p for p, data in before.items() if not p.exists() or p.read_bytes() != data]
        for p in changed:
            p.write_bytes(before[p])
        if changed:
            pytest.fail("the Lab session changed (restored now): "
                        + ", ".join(p.relative_to(ROOT).as_posix() for p in changed))


# --- the browser ---------------------------------------------------------------------------

@pytest.fixture(scope="session")
def browser():
    """Debian's Chromium, headless, with a new empty profile; one for the whole session."""
    with chromium("cvlib-chromium-", "test-browser") as ctx:
        yield ctx


@pytest.fixture
def page(browser, request):
    """A fresh tab; on failure its screenshot is kept in test-output/ for a look."""
    pg = browser.new_page()
    pg.set_default_timeout(30_000)
    problems = []
    pg.on("pageerror", lambda exc: problems.append(str(exc)))
    pg.page_errors = problems
    seen = len(browser.external)
    pg.external = lambda: browser.external[seen:]
    yield pg
    failed = getattr(request.node, "rep_call", None)
    if failed is not None and failed.failed:
        OUTPUT.mkdir(exist_ok=True)
        try:
            pg.screenshot(path=str(OUTPUT / f"FAILED-{_safe(request.node.name)}.png"))
        except Exception:  # noqa: BLE001 - a screenshot is a courtesy, not the result
            pass
    pg.close()


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    rep = outcome.get_result()
    setattr(item, f"rep_{rep.when}", rep)


# --- the static site -----------------------------------------------------------------------

@pytest.fixture(scope="session")
def site():
    """The static edition, built by tools/build_site.py and served on a loopback port.

    ``CVLIB_SITE=reduced`` builds one notebook per chapter (quicker); the default builds the
    whole book into site/_build, as `make site` does, so a later `make site` (or test run) only
    rebuilds what changed. The build's time is printed.
    """
    import http.server
    import threading
    reduced = os.environ.get("CVLIB_SITE", "full") == "reduced"
    out = OUTPUT / "site" if reduced else ROOT / "site"
    cmd = [sys.executable, str(ROOT / "tools" / "build_site.py"), "--out", str(out)]
    start = time.perf_counter()
    proc = subprocess.run(cmd + (["--reduced"] if reduced else []), cwd=ROOT,
                          capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if proc.returncode:
        pytest.fail(f"tools/build_site.py failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    TIMINGS[f"site build ({'reduced' if reduced else 'full'}, incremental)"] = seconds
    html = out / "_build" / "html"

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def __init__(self, *args, **kwargs):
            super().__init__(*args, directory=str(html), **kwargs)

        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Quiet)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield Site(f"http://127.0.0.1:{server.server_address[1]}", html, reduced, seconds)
    finally:
        server.shutdown()
        server.server_close()


class Site:
    def __init__(self, base: str, html: Path, reduced: bool, seconds: float):
        self.base, self.html, self.reduced, self.seconds = base, html, reduced, seconds

    def url(self, page: str) -> str:
        return f"{self.base}/{page}"


def pytest_terminal_summary(terminalreporter):
    if TIMINGS:
        terminalreporter.write_sep("-", "browser tests: timings")
        for what, seconds in TIMINGS.items():
            terminalreporter.write_line(f"{seconds:7.1f} s  {what}")
