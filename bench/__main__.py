"""``python -m bench`` (``make bench``): run every benchmark, write results.json and RESULTS.md.

Options: ``--smoke`` (tiny inputs, one call each, no timing; what ``make test`` runs so the
harness cannot rot), ``--only NAME`` (substring of case names, repeatable), ``--no-notebooks``,
``--no-grader``, ``--out DIR`` (default: bench/).
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

from .harness import discover, exponent, run_case
from .notebooks import time_notebooks
from .grader import grader_throughput
from .report import write_markdown

HERE = Path(__file__).resolve().parent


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
    return dict(cpu=cpu, cores=os.cpu_count(), python=platform.python_version(),
                numpy=numpy.__version__, scipy=scipy.__version__, skimage=skimage.__version__,
                load_average=os.getloadavg()[0] if hasattr(os, "getloadavg") else None)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench", description=__doc__)
    p.add_argument("--smoke", action="store_true")
    p.add_argument("--only", action="append")
    p.add_argument("--no-notebooks", action="store_true")
    p.add_argument("--no-grader", action="store_true")
    p.add_argument("--out", default=str(HERE))
    args = p.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cases = discover(args.only)
    records, exponents = [], {}
    started = time.perf_counter()
    for k, case in enumerate(cases, 1):
        print(f"[{k}/{len(cases)}] {case.name} vs {case.peer_name}", flush=True)
        try:
            recs = run_case(case, sizes=(32,) if args.smoke else None, smoke=args.smoke)
        except Exception as exc:  # noqa: BLE001 - a broken case is reported, not fatal
            print(f"    FAILED: {type(exc).__name__}: {exc}", file=sys.stderr)
            if args.smoke:
                raise
            continue
        records += recs
        exponents[case.name] = None if args.smoke else exponent(recs)
        for r in recs:
            print(f"    {r['size']:>5}: cvlib {r['cvlib_s']:.4g} s, peer {r['peer_s']:.4g} s, "
                  f"ratio {r['ratio']:.2f}, {r['agreement_metric']} {r['agreement']:.3g}")
    notebooks = [] if (args.smoke or args.no_notebooks) else time_notebooks()
    grader = None if (args.smoke or args.no_grader) else grader_throughput()
    result = dict(machine=machine(), records=records, exponents=exponents, notebooks=notebooks,
                  grader=grader, seconds=time.perf_counter() - started)
    (out / "results.json").write_text(json.dumps(result, indent=1, default=float) + "\n")
    if not args.smoke:
        write_markdown(result, out / "RESULTS.md")
    print(f"wrote {out / 'results.json'}" + ("" if args.smoke else f" and {out / 'RESULTS.md'}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
