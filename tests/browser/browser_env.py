"""Where things are, for the browser tests: the project, its caches, the browser."""
from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
import urllib.parse
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
CACHE = ROOT / ".cache"
OUTPUT = ROOT / "test-output"  # screenshots and logs (git-ignored)
LAB_COPY = OUTPUT / "lab-copy"  # where the tests' Lab saves the book's notebooks (tools/lab.py)
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
# Headless flags known to work on the project's machines (no GPU, no network but loopback).
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]
# The same caches as the Makefile's TEST_ENV, for a direct `pytest tests/browser`.
CACHE_ENV = {"MPLCONFIGDIR": CACHE / "matplotlib", "IPYTHONDIR": CACHE / "ipython",
             "JUPYTER_CONFIG_DIR": CACHE / "jupyter" / "config",
             "JUPYTER_DATA_DIR": CACHE / "jupyter" / "data",
             "JUPYTER_RUNTIME_DIR": CACHE / "jupyter" / "runtime",
             "JUPYTER_PLATFORM_DIRS": "1", "PYTHONDONTWRITEBYTECODE": "1",
             "PYDEVD_DISABLE_FILE_VALIDATION": "1"}

#: Seconds spent in the expensive steps (Lab start-up, site build, each notebook), reported at
#: the end of the run.
TIMINGS: dict = {}


def is_local(url: str) -> bool:
    """Does `url` stay on this machine (loopback, or an in-page data:/blob:/about: address)?"""
    parts = urllib.parse.urlsplit(url)
    return parts.scheme in ("data", "blob", "about") or parts.hostname in (
        "127.0.0.1", "localhost", "::1")


@contextlib.contextmanager
def chromium(profile_prefix: str, make_target: str):
    """Debian's Chromium, headless, with a new empty profile, reaching only this machine.

    Yields Playwright's browser context. A request to another host is refused in the browser
    and recorded in ``ctx.external`` (tests check it), so a page that needs the network is
    seen. `make_target` is the make target that installs Chromium, for the message when it is
    missing.
    """
    import pytest
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} is missing: run tools/install-chromium.sh (make {make_target} "
                    "does), or set CHROMIUM=/path/to/chromium")
    from playwright.sync_api import sync_playwright
    profile = tempfile.mkdtemp(prefix=profile_prefix)
    pw = sync_playwright().start()
    try:
        ctx = pw.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS,
            viewport={"width": 1280, "height": 900}, device_scale_factor=1)
        ctx.external = []

        def refuse(route):
            ctx.external.append(route.request.url)
            route.abort("blockedbyclient")

        ctx.route(lambda url: not is_local(url), refuse)
        try:
            yield ctx
        finally:
            ctx.close()
    finally:
        pw.stop()
        shutil.rmtree(profile, ignore_errors=True)
