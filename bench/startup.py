"""What a reader waits for in the browser: `make lab` to a rendered front page, and one explorer
step through the real widget.

* Front page: ``tools/lab.py`` is started as ``make lab`` starts it (the venv ready; a fresh
  workspace, caches in the project's ``.cache/``), then Debian's Chromium (headless, already
  running, as a reader's browser is) opens the URL it prints as soon as the server answers.
  Times from the start: the URL printed (Python and the launcher loaded), the server answering
  (``/api/status``), Lab's shell drawn (its JavaScript and extensions loaded), the front page's
  cells rendered (the reader can read), and its kernel idle.
  Each start alternates with one of ``tools/lab.py --all-extensions`` (every extension
  installed, as before the start-up was trimmed): an A/B on the same machine state.
* Explorer step: a notebook of two cells (the Hough line explorer on the edges of
  ``cvlib.data.camera()``, as in ``book/ch04_2_hough.ipynb``) is run in that Lab; then the
  explorer's first slider is moved one step with the keyboard (its handle focused, Right or
  Left) and the time until the new figure has loaded in the page is taken, `repeats` times.
  The same again after ``cvlib.explore.REBUILD_EVERY_STEP = True`` (the drawing before the
  speed-ups) gives an A/B in one session; the explorer's cache is emptied before every step.

Targets (issue 23): the front page within 10 s; an explorer step within 0.3 s.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import signal
import statistics
import subprocess
import tempfile
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FRONT_TARGET = 10.0
STEP_TARGET = 0.3
WORK = ROOT / "test-output" / "bench-startup"          # git-ignored

# The same headless flags and caches as the browser tests (one definition, theirs).
from tests.browser.browser_env import CACHE_ENV, CHROMIUM, CHROMIUM_ARGS  # noqa: E402

EXPLORER_CELLS = [
    "import numpy as np\nimport cvlib\nimport cvlib.explore\n"
    "camera = cvlib.data.camera().astype(float)\ns, phi = cvlib.edges.gradient(camera)\n"
    "strokes = cvlib.graph_search.stroke_mask(s, phi, np.percentile(s, 92))",
    "box = cvlib.explore.hough.line_accumulator(strokes)\nbox",
    "cvlib.explore.REBUILD_EVERY_STEP = True",
]
_IDLE_JS = """() => [...document.querySelectorAll('.jp-StatusBar-TextItem')].some(
    e => /\\|\\s*Idle\\s*$/.test(e.textContent))"""


def _env(settings: Path, workspaces: Path) -> dict:
    env = dict(os.environ)
    for key, value in CACHE_ENV.items():
        env.setdefault(key, str(value))
        if key.endswith("DIR") and key != "JUPYTER_PLATFORM_DIRS":
            Path(env[key]).mkdir(parents=True, exist_ok=True)
    (settings / "@jupyterlab" / "docmanager-extension").mkdir(parents=True, exist_ok=True)
    (settings / "@jupyterlab" / "docmanager-extension" / "plugin.jupyterlab-settings"
     ).write_text('{"autosave": false}')
    env.update(JUPYTERLAB_SETTINGS_DIR=str(settings), JUPYTERLAB_WORKSPACES_DIR=str(workspaces),
               CVLIB_READER_COPY=str(WORK / "copy"))
    env.pop("DISPLAY", None)
    env.pop("WAYLAND_DISPLAY", None)
    return env


class _Lab:
    """tools/lab.py in a process group of its own, with the moments of its start-up."""

    def __init__(self, env: dict, extra=()):
        self.log = WORK / "lab.log"
        self.t0 = time.monotonic()
        self.proc = subprocess.Popen(
            [str(ROOT / ".venv" / "bin" / "python"), str(ROOT / "tools" / "lab.py"),
             "--no-browser", *extra], cwd=ROOT, env=env, stdout=open(self.log, "wb"),
            stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, start_new_session=True)
        self.url = self.base = self.token = None
        self.printed = self.serving = None
        while True:
            if self.proc.poll() is not None:
                raise RuntimeError(f"tools/lab.py exited: {self.log.read_text()[-2000:]}")
            if time.monotonic() - self.t0 > 180:
                raise RuntimeError("JupyterLab did not answer within 180 s")
            if self.url is None:
                m = re.search(r"(http://127\.0\.0\.1:\d+)/(\S*)\?token=(\w+)",
                              self.log.read_text(errors="replace"))
                if m:
                    self.printed = time.monotonic() - self.t0
                    self.base, self.token = m.group(1), m.group(3)
                    self.url = f"{m.group(1)}/{m.group(2)}?reset&token={m.group(3)}"
            if self.url is not None:
                try:
                    self.api("status")
                    self.serving = time.monotonic() - self.t0
                    return
                except OSError:
                    pass
            time.sleep(0.05)

    def api(self, path: str, method: str = "GET"):
        req = urllib.request.Request(f"{self.base}/api/{path}", method=method,
                                     headers={"Authorization": f"token {self.token}"})
        with urllib.request.urlopen(req, timeout=10) as resp:
            return resp.read()

    def stop(self) -> None:
        try:
            self.api("shutdown", method="POST")
            self.proc.wait(timeout=20)
        except Exception:  # noqa: BLE001 - then by signal
            pass
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            self.proc.wait(timeout=20)


def _front_page(browser, env: dict, extra=()) -> dict:
    """One start of Lab and its front page; the moments in seconds from the start."""
    lab = _Lab(env, extra)
    try:
        page = browser.new_page()
        page.goto(lab.url)
        page.wait_for_selector(".jp-LabShell", timeout=180_000)
        shell = time.monotonic() - lab.t0
        page.wait_for_selector(".jp-NotebookPanel .jp-MarkdownCell .jp-RenderedHTMLCommon h1",
                               timeout=180_000)
        rendered = time.monotonic() - lab.t0
        page.wait_for_function(_IDLE_JS, timeout=180_000, polling=100)
        idle = time.monotonic() - lab.t0
        page.close()
        return dict(url_printed_s=lab.printed, server_answers_s=lab.serving,
                    lab_shell_s=shell, front_page_rendered_s=rendered, kernel_idle_s=idle)
    finally:
        lab.stop()


def _explorer_steps(browser, env: dict, repeats: int) -> dict:
    """Slider steps of the Hough line explorer in Lab: new drawing, and as before."""
    import nbformat
    from nbformat.v4 import new_code_cell, new_notebook

    nb = new_notebook(cells=[new_code_cell(src) for src in EXPLORER_CELLS])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3 (ipykernel)",
                                 "language": "python"}
    path = WORK / "explorer-step.ipynb"
    nbformat.write(nb, path)
    lab = _Lab(env)
    try:
        page = browser.new_page()
        page.set_default_timeout(120_000)
        page.goto(f"{lab.base}/lab/tree/{path.relative_to(ROOT).as_posix()}?reset&token="
                  f"{lab.token}")
        page.wait_for_selector(".jp-NotebookPanel .jp-Cell")
        page.wait_for_function(_IDLE_JS, polling=100)
        cells = page.locator(".jp-Notebook .jp-Cell")
        for i in (0, 1):
            cells.nth(i).locator(".jp-InputArea-editor").click()
            page.keyboard.press("Shift+Enter")
            page.wait_for_function("i => /\\[\\d+\\]/.test(document.querySelectorAll("
                                   "'.jp-Notebook .jp-Cell')[i].querySelector("
                                   "'.jp-InputPrompt').textContent)", arg=i, polling=100)
        explorer = cells.nth(1).locator(".cvlib-explorer")
        explorer.locator(".widget-output img").wait_for()
        handle = explorer.locator(".noUi-handle").first
        result = {"step": _steps(page, explorer, handle, repeats)}
        cells.nth(2).locator(".jp-InputArea-editor").click()
        page.keyboard.press("Shift+Enter")
        page.wait_for_timeout(1500)
        result["rebuild"] = _steps(page, explorer, handle, repeats)
        page.close()
        return result
    finally:
        lab.stop()


def _steps(page, explorer, handle, repeats: int) -> list[float]:
    """Keyboard steps of the slider, alternately right and left: the seconds from the key to
    the new figure loaded in the page."""
    times = []
    for k in range(repeats):
        page.evaluate("() => 0")                       # a round trip: the page is settled
        before = explorer.locator(".widget-output img").first.get_attribute("src")
        handle.focus()
        t = time.monotonic()
        page.keyboard.press("ArrowRight" if k % 2 == 0 else "ArrowLeft")
        page.wait_for_function(
            """([box, before]) => { const i = box.querySelector('.widget-output img');
                   return i && i.complete && i.naturalWidth > 0
                          && i.getAttribute('src') !== before; }""",
            arg=[explorer.element_handle(), before], polling="raf", timeout=120_000)
        times.append(time.monotonic() - t)
        page.wait_for_timeout(300)
    return times


def _fresh_clone(log=print) -> float | None:
    """Seconds of ``make venv`` in a fresh clone of this repository's HEAD (what a new reader
    waits for before ``make lab`` can start); None if git or make is missing or it fails."""
    where = Path(tempfile.mkdtemp(prefix="cvlib-bench-clone-"))
    try:
        subprocess.run(["git", "clone", "-q", str(ROOT), str(where / "clone")], check=True,
                       capture_output=True, timeout=300)
        start = time.monotonic()
        subprocess.run(["make", "venv"], cwd=where / "clone", check=True, capture_output=True,
                       timeout=1800)
        seconds = time.monotonic() - start
        log(f"  fresh clone: make venv {seconds:.1f} s")
        return seconds
    except (OSError, subprocess.SubprocessError) as exc:
        log(f"  fresh clone: not measured ({exc})")
        return None
    finally:
        shutil.rmtree(where, ignore_errors=True)


def run(path: Path, runs: int = 3, repeats: int = 7, log=print, fresh_clone=True) -> dict:
    """Measure `runs` front-page starts and `repeats` explorer steps, and (`fresh_clone`) the
    venv set-up of a fresh clone; write `path` (JSON)."""
    from playwright.sync_api import sync_playwright

    fresh = _fresh_clone(log) if fresh_clone else None

    shutil.rmtree(WORK, ignore_errors=True)
    WORK.mkdir(parents=True)
    settings, workspaces = Path(tempfile.mkdtemp()), Path(tempfile.mkdtemp())
    env = _env(settings, workspaces)
    profile = tempfile.mkdtemp(prefix="cvlib-bench-chromium-")
    pw = sync_playwright().start()
    try:
        browser = pw.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS,
            viewport={"width": 1280, "height": 900}, device_scale_factor=1)
        starts, every = [], []
        for k in range(runs):                 # A/B: a reader's Lab, then every extension
            for runs_, extra in ((starts, ()), (every, ("--all-extensions",))):
                runs_.append(_front_page(browser, env, extra))
                log(f"  front page {k + 1} {' '.join(extra) or '(make lab)'}: "
                    + ", ".join(f"{n} {s:.1f}" for n, s in runs_[-1].items()))
        steps = _explorer_steps(browser, env, repeats)
        log(f"  explorer step in Chromium: median {statistics.median(steps['step']):.3f} s, "
            f"as before {statistics.median(steps['rebuild']):.3f} s")
        browser.close()
    finally:
        pw.stop()
        shutil.rmtree(profile, ignore_errors=True)
        shutil.rmtree(settings, ignore_errors=True)
        shutil.rmtree(workspaces, ignore_errors=True)
    result = dict(date=time.strftime("%Y-%m-%d %H:%M %Z"), load_average=os.getloadavg()[0],
                  front_page=starts, front_page_all_extensions=every, explorer_step=steps,
                  fresh_clone_venv_s=fresh)
    path.write_text(json.dumps(result, indent=1) + "\n")
    return result


def markdown(result: dict) -> list[str]:
    """The "Start-up and browser" section of RESULTS.md."""
    med = statistics.median
    starts = result["front_page"]
    names = [("url_printed_s", "`tools/lab.py` printed the URL (Python, the launcher)"),
             ("server_answers_s", "the server answers (`/api/status`)"),
             ("lab_shell_s", "Lab's shell drawn (its JavaScript and extensions)"),
             ("front_page_rendered_s", "**the front page rendered** (target "
                                       f"{FRONT_TARGET:g} s)"),
             ("kernel_idle_s", "its kernel idle")]
    step, rebuild = result["explorer_step"]["step"], result["explorer_step"]["rebuild"]
    lines = ["## Start-up and browser", "",
             f"`python -m bench --startup` (`bench/startup.py`): {result['date']}, load average "
             f"{result['load_average']:.1f} on 2 cores (seconds, median of {len(starts)} "
             f"starts, with the venv ready; a fresh Lab workspace each time).", "",
             "| from the start of `make lab` until | median s | runs |", "|---|---|---|"]
    every = result.get("front_page_all_extensions") or []
    lines[-2:] = ["| from the start of `make lab` until | median s | runs | every extension "
                  "loaded (`--all-extensions`), alternating: median s |", "|---|---|---|---|"]
    for key, label in names:
        lines.append(f"| {label} | {med([s[key] for s in starts]):.1f} | "
                     + ", ".join(f"{s[key]:.1f}" for s in starts) + " | "
                     + (f"{med([s[key] for s in every]):.1f}" if every else "—") + " |")
    if result.get("fresh_clone_venv_s") is not None:
        lines += ["", f"Before all this, from a fresh clone: `make venv` took "
                      f"**{result['fresh_clone_venv_s']:.1f} s** (one run, pip from the registry "
                      f"or its local mirror), so a new reader waits about that plus the front "
                      f"page's time above."]
    lines += ["", f"Explorer step in Chromium through the real widget (the Hough line explorer; "
              f"one keyboard step of its first slider until the new figure has loaded in the "
              f"page; median of {len(step)}): **{med(step):.3f} s** (target {STEP_TARGET:g} s); "
              f"the same steps drawn as before the speed-ups, in the same session: "
              f"{med(rebuild):.3f} s ({med(rebuild) / med(step):.1f}x)."]
    return lines


def write_section(result: dict, results_md: Path) -> None:
    """Replace (or append) the "## Start-up and browser" section of `results_md`."""
    from .interaction import replace_section
    replace_section(results_md, markdown(result))
