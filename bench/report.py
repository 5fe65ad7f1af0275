"""RESULTS.md: the benchmark results as readable tables, with the targets read off them.

The targets (issue 10) are reported, never asserted: timings on a shared machine are noisy.
"""
from __future__ import annotations

import json
import math
from collections import defaultdict
from pathlib import Path

RATIO_TARGET = 2.0          # cvlib within 2x of its peer at 512 x 512
RATIO_SIZE = 512
NOTEBOOK_TARGET = 30.0      # seconds per notebook, fresh kernel
BOOK_TARGET = 300.0         # seconds for the whole book
GRADER_TARGET = 60.0        # submissions a minute with --jobs 2


def _nan(x) -> bool:
    return x is None or (isinstance(x, float) and math.isnan(x))


def _f(x, fmt="{:.3g}"):
    return "—" if _nan(x) else fmt.format(x)


def _at(recs, size):
    """The record at `size`, else the largest size below it (a case that cannot reach 512²)."""
    below = [r for r in recs if r["size"] <= size]
    return max(below, key=lambda r: r["size"]) if below else None


def _mark(ok) -> str:
    return "—" if ok is None else ("yes" if ok else "**no**")


def _header(result) -> list[str]:
    m = result["machine"]
    load = (f"load average {_f(m.get('load_average'), '{:.1f}')} at the start, "
            f"{_f(m.get('load_average_end'), '{:.1f}')} at the end")
    extra = ""
    if m.get("opencv"):
        extra = (f", OpenCV {m['opencv']} ({m.get('opencv_threads')} threads), "
                 f"numba {m.get('numba')}")
    return ["# Benchmark results", "",
            f"Written by `make bench` (`python -m bench`) at commit {m.get('commit') or '?'} on "
            f"{m.get('date', '?')}, in {result.get('seconds', 0) / 60:.0f} min.", "",
            *([f"Merged with earlier runs at the same or an earlier commit (`--merge`: what this "
               f"run did not re-measure comes from them): "
               + ", ".join(f"{e.get('what', 'a run')} at {e.get('date')} (load at its start "
                           f"{_f(e.get('load_average'), '{:.1f}')})"
                           for e in m["merged_with"]) + ".", ""] if m.get("merged_with") else []),
            f"Machine: {m['cpu']}, {m['cores']} cores; Python {m['python']}, numpy {m['numpy']}, "
            f"scipy {m['scipy']}, scikit-image {m['skimage']}{extra}; {load}. The machine is "
            "shared: absolute times are inflated by the load and vary from run to run by tens "
            "of per cent; the ratios are steadier because the two functions are timed "
            "alternately on the same input.", "",
            "Times are medians of repeated runs (at least 3, or 1 for calls over 5 s) after one "
            "warm-up call that is not counted (a call over a minute is timed once, warm-up "
            "included); ratio = cvlib / peer (below 1: cvlib is faster). "
            "*Ratio (CPU)* divides process CPU times instead (steadier under load, but it "
            "counts every thread of a multi-threaded peer). "
            "*Agreement* compares the two answers; *error* scores each against the input's "
            "ground truth where it has one.", ""]


def _targets(result, by_case, cases_meta) -> tuple[list[str], list[dict]]:
    peered = {name: recs for name, recs in by_case.items() if recs[0]["peer"]}
    slow = []
    for name, recs in peered.items():
        r = _at(recs, RATIO_SIZE)
        if r and not _nan(r["ratio"]) and r["ratio"] > RATIO_TARGET:
            slow.append(r)
    within = len(peered) - len(slow)
    lines = ["## Targets", "", "| target | result | met |", "|---|---|---|",
             f"| every algorithm with a peer within {RATIO_TARGET:g}x of it at {RATIO_SIZE}² | "
             f"{within} of {len(peered)} comparisons | {_mark(not slow) if peered else '—'} |"]
    nbs = [n for n in result.get("notebooks") or [] if not n.get("baseline")]
    if nbs:
        worst = max(nbs, key=lambda n: n["seconds"])
        total = sum(n["seconds"] for n in nbs)
        failed = [n for n in nbs if not n["ok"]]
        lines += [f"| no notebook over {NOTEBOOK_TARGET:.0f} s (fresh kernel) | slowest "
                  f"{worst['notebook']}: {worst['seconds']:.1f} s | "
                  f"{_mark(worst['seconds'] <= NOTEBOOK_TARGET and not failed)} |",
                  f"| whole book under {BOOK_TARGET / 60:.0f} min | {len(nbs)} notebooks, "
                  f"{total:.0f} s | {_mark(total < BOOK_TARGET and not failed)} |"]
    else:
        lines.append("| notebooks | not measured in this run | — |")
    g = result.get("grader")
    if g:
        lines.append(f"| grading >= {GRADER_TARGET:.0f} submissions a minute (--jobs {g['jobs']}) "
                     f"| {g['per_minute']:.0f} a minute | {_mark(g['per_minute'] >= GRADER_TARGET)} |")
    else:
        lines.append("| grader throughput | not measured (no `cvlib.grading` yet) | — |")
    for ch, gc in sorted((result.get("grader_chapters") or {}).items()):
        lines.append(f"| grading one chapter (Chapter {ch}) >= {GRADER_TARGET:.0f} a minute "
                     f"(--jobs {gc['jobs']}) | {gc['per_minute']:.0f} a minute | "
                     f"{_mark(gc['per_minute'] >= GRADER_TARGET)} |")
    disagree = [r for recs in by_case.values() for r in recs if r.get("agrees") is False]
    lines += ["", f"Answers that do not agree within the case's tolerance: "
              + (", ".join(f"{r['name']} at {r['size']}² ({r['agreement_metric']} "
                           f"{_f(r['agreement'])}, tolerance {_f(r['tolerance'])})"
                           for r in disagree) or "none") + "."]
    if slow:
        lines += ["", f"### Over {RATIO_TARGET:g}x the peer at {RATIO_SIZE}²: why, and the plan",
                  ""]
        for r in sorted(slow, key=lambda r: -r["ratio"]):
            plan = cases_meta.get(r["name"], {}).get("plan") or r.get("note") or ""
            lines.append(f"- **{r['name']}**: {r['ratio']:.1f}x {r['peer']}"
                         + (f" ({r['size']}²)" if r["size"] != RATIO_SIZE else "")
                         + f" ({_f(r['cvlib_s'])} s against {_f(r['peer_s'])} s)"
                         + (f". {plan}" if plan else ""))
    return lines, slow


def _worst(by_case, k=10) -> list[str]:
    rows = []
    for recs in by_case.values():
        r = _at(recs, RATIO_SIZE)
        if r and r["peer"] and not _nan(r["ratio"]):
            rows.append(r)
    rows.sort(key=lambda r: -r["ratio"])
    lines = [f"## Worst ratios at {RATIO_SIZE}²", "",
             "| algorithm | peer | ratio | cvlib (s) | peer (s) |", "|---|---|---|---|---|"]
    lines += [f"| {r['name']} | {r['peer']} | {r['ratio']:.2f} | {_f(r['cvlib_s'])} | "
              f"{_f(r['peer_s'])} |" for r in rows[:k]]
    slowest = sorted((_at(recs, RATIO_SIZE) for recs in by_case.values()),
                     key=lambda r: -(r["cvlib_s"] if r and not _nan(r["cvlib_s"]) else 0))
    slowest = [r for r in slowest if r and not _nan(r["cvlib_s"]) and r["cvlib_s"] >= 1.0]
    lines += ["", f"## Slowest in absolute terms (cvlib over 1 s at {RATIO_SIZE}²)", "",
              "What a reader waits for, whatever the peer does.", ""]
    lines += [f"- {r['name']} ({r['size']}²): {r['cvlib_s']:.1f} s"
              + (f"; {r['peer']}: {r['peer_s']:.2g} s" if r["peer"] else "; no peer")
              for r in slowest] or ["None."]
    return lines


def _case_tables(result, by_case) -> list[str]:
    lines = []
    chapters = defaultdict(list)
    for name, recs in by_case.items():
        chapters[recs[0].get("chapter") or "?"].append(name)
    for ch in sorted(chapters):
        names = chapters[ch]
        lines += ["", f"## Chapter {ch}", "",
                  "| algorithm | peer | size | cvlib (s) | peer (s) | ratio | ratio (CPU) | "
                  "agreement | agrees | error: cvlib / peer |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for name in names:
            for r in by_case[name]:
                err = (f"{_f(r['cvlib_error'])} / {_f(r['peer_error'])} ({r['error_metric']})"
                       if "error_metric" in r else "")
                agree = (f"{r['agreement_metric']} {_f(r['agreement'])}"
                         if not _nan(r["agreement"]) else "")
                lines.append(f"| {name} | {r['peer'] or '(none)'} | {r['size']}² | "
                             f"{_f(r['cvlib_s'])} | {_f(r['peer_s'])} | {_f(r['ratio'], '{:.2f}')} "
                             f"| {_f(r.get('cpu_ratio'), '{:.2f}')} | {agree} | {_mark(r.get('agrees'))} | {err} |")
        notes = [(n, by_case[n][0]["note"]) for n in names if by_case[n][0].get("note")]
        if notes:
            lines += [""] + [f"- {n}: {note}" for n, note in notes]
    return lines


def _growth(result, by_case) -> list[str]:
    lines = ["", "## Cost growth", "",
             "Slope of log(time) against log(pixel count) over the sizes measured (1 = linear "
             "in the number of pixels, 1.5 = n³ for an n x n image, 2 = quadratic).", "",
             "| algorithm | sizes | cvlib exponent | peer exponent |", "|---|---|---|---|"]
    for name, recs in by_case.items():
        sizes = ", ".join(str(r["size"]) for r in recs)
        lines.append(f"| {name} | {sizes} | {_f(result['exponents'].get(name), '{:.2f}')} | "
                     f"{_f((result.get('peer_exponents') or {}).get(name), '{:.2f}')} |")
    return lines


def _notebooks(result) -> list[str]:
    every = result.get("notebooks") or []
    nbs = [n for n in every if not n.get("baseline")]
    if not nbs:
        return []
    base = [n for n in every if n.get("baseline")]
    total = sum(n["seconds"] for n in nbs)
    lines = ["", "## Notebooks (fresh kernel each, Run All)", "",
             "Each notebook is executed from a fresh kernel, outputs discarded; the time includes "
             "starting the kernel, importing cvlib and (the first time in the run) compiling any "
             "numba function, with an empty numba cache as in a fresh clone.", "",
             "| notebook | seconds |", "|---|---|"]
    lines += [f"| {n['notebook']} | {n['seconds']:.1f}{'' if n['ok'] else ' FAILED'} |"
              for n in nbs]
    over = [n["notebook"] for n in nbs if n["seconds"] > NOTEBOOK_TARGET]
    lines += ["", f"Whole book: {total:.0f} s (target < {BOOK_TARGET:.0f} s). Over "
              f"{NOTEBOOK_TARGET:.0f} s: {', '.join(over) or 'none'}."]
    if base:
        lines.append(f"A notebook holding only the imports cell takes {base[0]['seconds']:.1f} s "
                     "(kernel start, numpy, cvlib): every notebook pays this first.")
    failed = [n for n in nbs if not n["ok"]]
    if failed:
        lines += [f"- FAILED {n['notebook']}: {n.get('error', '')}" for n in failed]
    return lines


def _grader(result) -> list[str]:
    lines = _grader_run(result.get("grader"), "## Grader", "")
    if not lines and result.get("grader_chapters"):
        lines = ["", "## Grader"]
    whole = result.get("grader")
    if whole:
        below = (f"Below the target of {GRADER_TARGET:g} a minute. "
                 if whole["per_minute"] < GRADER_TARGET else "")
        lines += ["", below + GRADER_NOTE]
    for ch, g in sorted((result.get("grader_chapters") or {}).items()):
        lines += _grader_run(g, f"### Grading one chapter (Chapter {ch})",
                             f" --chapters {ch}")
    return lines


# What a whole-book submission costs, and what moved the rate (2 cores, nothing else running).
GRADER_NOTE = (
    "What the whole-book rate is made of (measured 2026-12-24 02:39, load average 1.2-1.9, "
    "nothing else running on the 2-core machine): 47.3 s for this class on two jobs, 63/min "
    "(a second run: 46.5 s, 65/min); 41/min at the start of the day and 18/min the day before. "
    "A correct submission takes 1.3 s of grader time (median), of which the hidden tests "
    "in-process take 1.1 s: the sandbox adds about 0.3 s. "
    "What moved it: (1) the hidden tests' scenes: the student calls of a whole-book submission "
    "take 0.60 s instead of 1.23 s (4.5's trial angles on a 6- and 8-degree grid and 1500 pairs; "
    "6.8 at 128 px; 3.5 with 40 sweeps a level; 5.1 on the six blob images with the most "
    "equivalences; 6.4 on two grids a contrast), with every mutation kill count and wrong-"
    "answer score the same or stricter; 4.1's crack graphs, 5.2's and 5.4's Voronoi "
    "references and 6.5's textures built once per grading process, 2.5's overlap computed "
    "exactly instead of on a grid, 4.5's model solution counting votes on one integer per bin; "
    "(2) the grading process: one BLAS thread (3.7's reference minimiser 0.83 s with two, "
    "0.06 s with one), cvlib's bytecode read instead of compiled (template start 1.50 -> 1.27 s), "
    "the template booting while pytest collects, pytest's log and fd capture off, no "
    "interpreter teardown at the end; (3) the worker: the forbidden functions guarded once in "
    "the template (was an install and a restore per exercise in every worker, walking every "
    "loaded module), one liveness check and one read a call, .npy headers written directly; "
    "(4) a call that sleeps (every process asleep, no CPU time for 2 s) is stopped then: "
    "sleep_in_call 3.8 s instead of 7.3 s; (5) the class files: written answers parsed once a "
    "file (3.8 s -> 0.15 s after the last submission). "
    "What remains: each grading process's start (its pytest session, the template's imports, "
    "and grading the solutions once, which times the limits and builds the memoised "
    "references) is about 6 s of the 47; loop_in_call waits out the 5 s floor twice (11.4 s).")


def _grader_run(g, title, options) -> list[str]:
    if not g:
        return []
    mix = ", ".join(f"{v} {k}" for k, v in g["mix"].items())
    lines = ["", title, "",
             f"`cvlib grade --batch --jobs {g['jobs']}{options}` on {g['submissions']} "
             f"submissions ({mix}): "
             f"{g['seconds']:.1f} s wall clock, **{g['per_minute']:.0f} submissions a minute** "
             f"(target >= {GRADER_TARGET:.0f}); {g['per_submission_s']:.2f} s of grading-process "
             f"time per submission (wall clock x jobs / submissions); exit code {g['exit_code']}."]
    if g.get("isolation"):
        lines.append(f"Isolation: {g['isolation']}.")
    if g.get("load_average"):
        lines.append("Load average (1 min) before and after: "
                     + ", ".join(f"{x:.1f}" for x in g["load_average"]) + ".")
    if g.get("overhead_s") is not None:
        lines.append(f"Per-submission overhead: {g['overhead_s']:.1f} s (the grader's execution "
                     f"time for a correct submission, {g['execution_median_s']['correct']:.1f} s, "
                     f"minus the {g['in_process_s']:.1f} s the same hidden tests take in-process "
                     "without a sandbox).")
    for line in g.get("details", []):
        lines.append(f"- {line}")
    return lines


def write_markdown(result: dict, path, cases_meta: dict | None = None) -> None:
    by_case = defaultdict(list)
    for r in result["records"]:
        by_case[r["name"]].append(r)
    cases_meta = cases_meta or {}
    target_lines, _ = _targets(result, by_case, cases_meta)
    lines = _header(result) + target_lines + [""] + _worst(by_case)
    lines += _case_tables(result, by_case) + _growth(result, by_case)
    lines += _notebooks(result) + _grader(result)
    if result.get("failed"):
        lines += ["", "## Cases that failed to run", ""]
        lines += [f"- {k}: {v}" for k, v in result["failed"].items()]
    if result.get("pending"):
        lines += ["", "## Cases waiting for their chapter", "",
                  "Written, but their cvlib module is not in this checkout yet: "
                  + ", ".join(result["pending"]) + "."]
    interaction_json = Path(path).parent / "interaction.json"
    if interaction_json.exists():                 # measured by ``--interaction``, kept
        from .interaction import markdown
        lines += [""] + markdown(json.loads(interaction_json.read_text()))
    startup_json = Path(path).parent / "startup.json"
    if startup_json.exists():                     # measured by ``--startup``, kept
        from .startup import markdown as startup_markdown
        lines += [""] + startup_markdown(json.loads(startup_json.read_text()))
    path.write_text("\n".join(lines) + "\n")
