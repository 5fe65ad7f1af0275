"""``python -m bench`` (``make bench``): run every benchmark, write results.json and RESULTS.md.

Options: ``--smoke`` (tiny inputs, one call each, no timing; what ``make test`` runs so the
harness cannot rot), ``--only NAME`` (substring of case names, repeatable), ``--sizes 256,512``,
``--no-cases``, ``--no-notebooks``, ``--no-grader``, ``--grader-chapters all,2`` (grade the class
on the whole book, ``all``, the default, and/or on single chapters: per-chapter throughput, as
a course grades one chapter per assignment), ``--out DIR`` (default: bench/), ``--merge``
(keep the records of the previous results.json that this run does not replace: to re-time a few
cases, or the notebooks alone, without running everything again), ``--report`` (only rewrite
RESULTS.md from results.json), ``--interaction`` (only the interaction timings: explorer steps
and self-checks, into interaction.json and the "Interaction" section of RESULTS.md; with
``--only``, just the explorers whose name contains it; ``--interaction-baseline`` makes this
run the "before" column), ``--startup`` (only the browser timings of ``bench/startup.py``: `make
lab` to a rendered front page, and an explorer step through the real widget in Chromium, into
startup.json and the "Start-up and browser" section of RESULTS.md).
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

from .harness import discover, exponent, run_case
from .notebooks import time_notebooks
from .grader import grader_throughput
from .report import write_markdown

HERE = Path(__file__).resolve().parent


def load_average() -> float | None:
    return os.getloadavg()[0] if hasattr(os, "getloadavg") else None


def machine() -> dict:
    import numpy
    import scipy
    import skimage
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    info = dict(cpu=cpu, cores=os.cpu_count(), python=platform.python_version(),
                numpy=numpy.__version__, scipy=scipy.__version__, skimage=skimage.__version__,
                load_average=load_average())
    try:
        import cv2
        import numba
        info.update(opencv=cv2.__version__, opencv_threads=cv2.getNumThreads(),
                    numba=numba.__version__)
    except ImportError:
        pass
    try:
        info["commit"] = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=HERE,
                                        capture_output=True, text=True).stdout.strip() or None
    except OSError:
        info["commit"] = None
    info["date"] = time.strftime("%Y-%m-%d %H:%M %Z")
    return info


def _print_record(r):
    err = (f", {r['error_metric']} cvlib {r['cvlib_error']:.3g} / peer {r['peer_error']:.3g}"
           if "error_metric" in r else "")
    agree = (f", {r['agreement_metric']} {r['agreement']:.3g}"
             if not math.isnan(r["agreement"]) else "")
    print(f"    {r['size']:>5}: cvlib {r['cvlib_s']:.4g} s, peer {r['peer_s']:.4g} s, "
          f"ratio {r['ratio']:.2f}{agree}{err}", flush=True)


def _jsonable(x):
    """NaN becomes null (strict JSON); numpy scalars become Python numbers."""
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if hasattr(x, "item") and not isinstance(x, (str, bytes)):
        x = x.item()
    if isinstance(x, float) and math.isnan(x):
        return None
    return x


def _merge(old: dict, new: dict | None) -> dict:
    """`new`, plus what `old` measured that `new` did not (cases, notebooks, graders); with
    ``new=None``, `old` as read back (nulls become NaN again)."""
    if new is None:
        new = dict(old, records=[], exponents={}, peer_exponents={}, failed={}, notebooks=None,
                   grader=None, grader_chapters=None, seconds=0)
    else:
        earlier = old.get("machine", {})
        new["machine"]["merged_with"] = (
            earlier.get("merged_with") or []) + [dict(date=earlier.get("date"),
                                                      load_average=earlier.get("load_average"))]
    redone = {r["name"] for r in new["records"]} | set(new["failed"])
    new["records"] = [r for r in old.get("records", []) if r["name"] not in redone] + new["records"]
    for key in ("exponents", "peer_exponents"):
        new[key] = {**{k: v for k, v in old.get(key, {}).items() if k not in redone}, **new[key]}
    new["failed"] = {**{k: v for k, v in old.get("failed", {}).items() if k not in redone},
                     **new["failed"]}
    for key in ("notebooks", "grader"):
        if not new[key]:
            new[key] = old.get(key)
    new["grader_chapters"] = {**(old.get("grader_chapters") or {}),
                              **(new.get("grader_chapters") or {})} or None
    new["records"] = [{k: (math.nan if v is None and k in _FLOATS else v) for k, v in r.items()}
                      for r in new["records"]]
    new["seconds"] += old.get("seconds", 0)
    return new


_FLOATS = {"cvlib_s", "peer_s", "ratio", "agreement", "cvlib_first_s", "cvlib_error",
           "peer_error", "cvlib_cpu_s", "peer_cpu_s", "cpu_ratio"}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench", description=__doc__)
    p.add_argument("--smoke", action="store_true")
    p.add_argument("--only", action="append")
    p.add_argument("--sizes", help="comma-separated sides, overriding each case's sizes")
    p.add_argument("--no-cases", action="store_true")
    p.add_argument("--no-notebooks", action="store_true")
    p.add_argument("--no-grader", action="store_true")
    p.add_argument("--grader-chapters", default="all",
                   help="comma-separated: 'all' (every chapter) and/or chapter numbers")
    p.add_argument("--out", default=str(HERE))
    p.add_argument("--merge", action="store_true")
    p.add_argument("--report", action="store_true")
    p.add_argument("--interaction", action="store_true")
    p.add_argument("--interaction-baseline", action="store_true")
    p.add_argument("--startup", action="store_true")
    args = p.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.interaction or args.interaction_baseline:
        from . import interaction
        os.chdir(HERE.parent / "book")            # the notebooks run from their folder
        result = interaction.run(out / "interaction.json", only=args.only,
                                 baseline=args.interaction_baseline)
        interaction.write_section(result, out / "RESULTS.md")
        print(f"wrote {out / 'interaction.json'} and the Interaction section of "
              f"{out / 'RESULTS.md'}")
        return 0
    if args.startup:
        from . import startup
        result = startup.run(out / "startup.json")
        startup.write_section(result, out / "RESULTS.md")
        print(f"wrote {out / 'startup.json'} and the Start-up section of {out / 'RESULTS.md'}")
        return 0
    if args.report:
        result = _merge(json.loads((out / "results.json").read_text()), None)
        meta = {c.name: dict(plan=c.plan) for c in discover(include_unavailable=True)}
        write_markdown(result, out / "RESULTS.md", meta)
        print(f"wrote {out / 'RESULTS.md'}")
        return 0
    info = machine()
    cases = [] if args.no_cases else discover(args.only)
    pending = [] if args.no_cases else sorted(
        c.name for c in discover(args.only, include_unavailable=True) if not c.available())
    sizes = tuple(int(s) for s in args.sizes.split(",")) if args.sizes else None
    records, exponents, peer_exponents, failed = [], {}, {}, {}
    started = time.perf_counter()
    for k, case in enumerate(cases, 1):
        print(f"[{k}/{len(cases)}] {case.name} vs {case.peer_name}", flush=True)
        try:
            recs = run_case(case, sizes=(case.smoke_size,) if args.smoke else sizes,
                            smoke=args.smoke, log=None if args.smoke else _print_record)
        except Exception as exc:  # noqa: BLE001 - a broken case is reported, not fatal
            print(f"    FAILED: {type(exc).__name__}: {exc}", file=sys.stderr)
            if args.smoke:
                raise
            failed[case.name] = f"{type(exc).__name__}: {exc}"
            continue
        records += recs
        exponents[case.name] = None if args.smoke else exponent(recs)
        peer_exponents[case.name] = None if args.smoke else exponent(recs, "peer_s")
    notebooks = [] if (args.smoke or args.no_notebooks) else time_notebooks()
    wanted = [w.strip() for w in args.grader_chapters.split(",") if w.strip()]
    run_grader = not (args.smoke or args.no_grader)
    grader = grader_throughput() if run_grader and "all" in wanted else None
    grader_chapters = {w: grader_throughput(chapter=int(w)) for w in wanted
                       if w != "all" and run_grader} or None
    info["load_average_end"] = load_average()
    result = dict(machine=info, records=records, exponents=exponents,
                  peer_exponents=peer_exponents, failed=failed, pending=pending,
                  notebooks=notebooks, grader=grader, grader_chapters=grader_chapters,
                  seconds=time.perf_counter() - started)
    if args.merge and (out / "results.json").exists():
        result = _merge(json.loads((out / "results.json").read_text()), result)
    (out / "results.json").write_text(json.dumps(_jsonable(result), indent=1) + "\n")
    if not args.smoke:
        meta = {c.name: dict(plan=c.plan) for c in discover(include_unavailable=True)}
        write_markdown(result, out / "RESULTS.md", meta)
    print(f"wrote {out / 'results.json'}" + ("" if args.smoke else f" and {out / 'RESULTS.md'}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
