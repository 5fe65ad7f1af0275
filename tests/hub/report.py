"""Write the hub's measurements (a complete ``make test-hub`` run) to ``bench/HUB.md`` and
``bench/hub.json``."""
from __future__ import annotations

import json
import os
import platform
import statistics
import subprocess
import time
from pathlib import Path

START = "hub start, students' environment included (s)"
BENCH = Path(__file__).resolve().parents[2] / "bench"


def _spread(values) -> str:
    return (f"median {statistics.median(values):.0f}, min {min(values):.0f}, "
            f"max {max(values):.0f} (n = {len(values)})")


def _commit() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, cwd=BENCH, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "?"


def write(m: dict) -> None:
    m = {k: v for k, v in m.items() if k != "complete"}
    (BENCH / "hub.json").write_text(json.dumps(m, indent=1, default=float) + "\n")
    idle, active = m["idle server PSS (MB)"], m["active server PSS (MB)"]
    lat_idle, lat_busy = m["hub latency, idle"], m["hub latency, while grading"]
    gib = 2 ** 30
    mem = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / gib
    per_active = statistics.median(active)
    lines = [
        "# The course hub, measured",
        "",
        f"Written by `make test-hub` (tests/hub/) at {_commit()} on "
        f"{time.strftime('%Y-%m-%d', time.gmtime())}: {os.cpu_count()} cores, {mem:.0f} GiB, "
        f"{platform.python_implementation()} {platform.python_version()}; the machine is "
        "shared, so timings are noisy.",
        "",
        "| what | measured |",
        "|---|---|",
        f"| student servers started at once (REST API) | {m['servers started at once']}, all "
        f"ready after {m['all servers ready (s)']:.0f} s |",
        f"| memory of an idle student server (JupyterLab, no kernel), PSS MB | {_spread(idle)} |",
        f"| memory of an active one (plus the exercise notebook's kernel after a self-check), "
        f"PSS MB | {_spread(active)} |",
        f"| login page to a running kernel on the front page, Chromium (server start "
        f"included, {m['servers started at once']} other servers up) | "
        f"{m['login to running kernel, browser (s)']:.1f} s |",
        f"| hub + proxy + one server, GET latency, hub idle | median "
        f"{lat_idle['median (ms)']:.0f} ms, p95 {lat_idle['p95 (ms)']:.0f} ms, max "
        f"{lat_idle['max (ms)']:.0f} ms ({lat_idle['requests']} requests) |",
        f"| the same while `cvlib grade --batch --jobs 2` grades the class | median "
        f"{lat_busy['median (ms)']:.0f} ms, p95 {lat_busy['p95 (ms)']:.0f} ms, max "
        f"{lat_busy['max (ms)']:.0f} ms ({lat_busy['requests']} requests, "
        f"{lat_busy['failed']} failed) |",
        f"| batch grading of the hand-ins (chapters 2, 3) | "
        f"{m['batch grading, 2 jobs (s)']:.0f} s |",
        f"| hub start (students' environment linked from .venv) | "
        f"{m[START]:.0f} s |",
        "",
        f"Scores by kind of hand-in: {m['scores by kind']}.",
        "",
        "## What it means for class size",
        "",
        f"An active student costs about {per_active:.0f} MB (PSS; a notebook that holds large "
        "images costs more), an idle one about "
        f"{statistics.median(idle):.0f} MB. On one machine of this size ({mem:.0f} GiB, "
        f"{os.cpu_count()} cores) memory allows about {int(0.8 * mem * 1024 / per_active)} "
        "active servers, but 2 cores are the real limit for a class working at the same time: "
        "a self-check or a figure takes a core for a second or more. So one machine like this "
        "serves a class of about 20-30 working together (a lab session) and more when they "
        "work at different times; add cores for more (roughly 10-15 students per core while "
        "they run notebooks). Beyond one machine, Zero to JupyterHub (deploy/) spreads the "
        "servers over a cluster's nodes with a memory guarantee per student.",
        "",
    ]
    (BENCH / "HUB.md").write_text("\n".join(lines))
