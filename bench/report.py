"""RESULTS.md: the benchmark results as readable tables, with the targets read off them."""
from __future__ import annotations

import math
from collections import defaultdict

RATIO_TARGET = 2.0
NOTEBOOK_TARGET = 30.0
BOOK_TARGET = 300.0
GRADER_TARGET = 60.0


def _f(x, fmt="{:.3g}"):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else fmt.format(x)


def write_markdown(result: dict, path) -> None:
    m = result["machine"]
    lines = ["# Benchmark results", "",
             f"Machine: {m['cpu']}, {m['cores']} cores; Python {m['python']}, numpy {m['numpy']}, "
             f"scipy {m['scipy']}, scikit-image {m['skimage']}; load average at start "
             f"{_f(m.get('load_average'), '{:.1f}')}. Times are medians of repeated runs after "
             "a warm-up; ratio = cvlib / peer (below 1: cvlib is faster).", "",
             "## cvlib against its peers", "",
             "| algorithm | peer | size | cvlib (s) | peer (s) | ratio | agreement | growth exponent |",
             "|---|---|---|---|---|---|---|---|"]
    by_case = defaultdict(list)
    for r in result["records"]:
        by_case[r["name"]].append(r)
    slow = []
    for name, recs in by_case.items():
        for r in recs:
            exp = result["exponents"].get(name) if r is recs[-1] else None
            lines.append(f"| {name} | {r['peer']} | {r['size']}² | {_f(r['cvlib_s'])} | "
                         f"{_f(r['peer_s'])} | {_f(r['ratio'], '{:.2f}')} | "
                         f"{r['agreement_metric']} {_f(r['agreement'])} | {_f(exp, '{:.2f}')} |")
            if r["size"] == 512 and r["ratio"] > RATIO_TARGET:
                slow.append(r)
    lines += ["", f"Growth exponent: slope of log(time) against log(pixels); 1 is linear in the "
              "pixel count.", "", f"### Over {RATIO_TARGET:g}× the peer at 512²", ""]
    if slow:
        lines += [f"- {r['name']}: {r['ratio']:.1f}× {r['peer']}" + (f" — {r['note']}" if r['note'] else "")
                  for r in sorted(slow, key=lambda r: -r["ratio"])]
    else:
        lines.append("None.")
    nbs = result.get("notebooks") or []
    if nbs:
        total = sum(n["seconds"] for n in nbs)
        lines += ["", "## Notebooks (fresh kernel, Run All)", "", "| notebook | seconds |", "|---|---|"]
        lines += [f"| {n['notebook']} | {n['seconds']:.1f}{'' if n['ok'] else ' FAILED'} |" for n in nbs]
        over = [n["notebook"] for n in nbs if n["seconds"] > NOTEBOOK_TARGET]
        lines += ["", f"Whole book: {total:.0f} s (target < {BOOK_TARGET:.0f} s). Over "
                  f"{NOTEBOOK_TARGET:.0f} s: {', '.join(over) or 'none'}."]
    g = result.get("grader")
    if g:
        lines += ["", "## Grader", "",
                  f"`cvlib grade --batch --jobs {g['jobs']}` on {g['submissions']} submissions "
                  f"({g['mix']}): {g['seconds']:.1f} s, **{g['per_minute']:.0f} submissions a "
                  f"minute** (target ≥ {GRADER_TARGET:.0f}); {g['per_submission_s']:.2f} s of "
                  "worker time per submission."]
    path.write_text("\n".join(lines) + "\n")
