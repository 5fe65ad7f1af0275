"""Where things are, for the browser tests: the project, its caches, the browser."""
from __future__ import annotations

import os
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
