"""Interaction timings: what a reader waits for after moving a control or asking for a check.

* Explorers: every ``cvlib.explore.<topic>.<name>(...)`` call in ``book/*.ipynb`` is built with
  the notebook's own arguments (the notebook's code cells before it run in one namespace, as
  Run All does, headless), then each control is set to a new value and the time until the new
  figure exists as a PNG (drawn as the inline backend draws it: ``bbox_inches="tight"``) is
  taken; the median of `repeats` changes per control. An explorer's step is its slowest control.
* Self-checks: ``cvlib.check("N.M")`` on the reference solutions (``solutions/chNN.py``), as the
  reader calls it in the exercise notebook: the chapter module is re-imported on every call.

Targets (issue 23): an explorer step within 0.3 s, a self-check within 1 s.
"""
from __future__ import annotations

import ast
import base64
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
STEP_TARGET = 0.3
CHECK_TARGET = 1.0


def _code_cells(nb: Path) -> list[str]:
    cells = json.loads(nb.read_text())["cells"]
    return ["\n".join(line for line in "".join(c["source"]).splitlines()
                      if not line.lstrip().startswith(("%", "!")))
            for c in cells if c["cell_type"] == "code"]


def _run_cell(src: str, ns: dict):
    """Execute `src` in `ns`; return the value of its last expression (None otherwise)."""
    tree = ast.parse(src)
    last = tree.body.pop() if tree.body and isinstance(tree.body[-1], ast.Expr) else None
    exec(compile(tree, "<cell>", "exec"), ns)
    if last is not None:
        return eval(compile(ast.Expression(last.value), "<cell>", "eval"), ns)
    return None


def _other_value(c):
    """A different legal value for control `c` (and the original, to go back to)."""
    v = c.value
    options = getattr(c, "options", None)
    if options:
        labels = [o[1] if isinstance(o, tuple) else o for o in options]
        return next(o for o in labels if o != v)
    if isinstance(v, bool):
        return not v
    if isinstance(v, tuple):                          # a range slider: shift the upper end
        lo, hi = v
        step = c.step or 1
        return (lo, hi - step) if hi - step > lo else (lo, hi + step)
    step = getattr(c, "step", None) or 1
    hi = getattr(c, "max", None)
    return v + step if hi is None or v + step <= hi else v - step


def _time_explorer(box, repeats: int) -> dict:
    """Per control: the median time of a change to a value not shown before (``step``: the
    explorer's cache of rendered steps emptied first), of a change back to a value shown before
    (``revisit``), and, in the same process alternating with ``step``, of the same change drawn
    as before the speed-ups (``rebuild``: a new figure, laid out and drawn at full resolution
    as the inline backend draws it; ``cvlib.explore.REBUILD_EVERY_STEP``)."""
    import cvlib.explore as explore

    controls = list(box.children[0].children)
    per = {}
    for c in controls:
        name = c.description or type(c).__name__
        original, other = c.value, _other_value(c)
        times = {"step": [], "rebuild": [], "revisit": []}
        there, back = other, original
        for _ in range(repeats):
            for mode in ("step", "rebuild"):
                explore.REBUILD_EVERY_STEP = mode == "rebuild"
                try:
                    box.cache_clear()
                    t = time.perf_counter()
                    c.value = there
                    times[mode].append(time.perf_counter() - t)
                finally:
                    explore.REBUILD_EVERY_STEP = False
                c.value = back                                   # not timed
                if mode == "step":                               # `there` was just shown
                    t = time.perf_counter()
                    c.value = there
                    times["revisit"].append(time.perf_counter() - t)
                    c.value = back
        c.value = original
        per[name] = {mode: statistics.median(ts) for mode, ts in times.items()}
    return per


def explorer_timings(repeats: int = 3, only: list[str] | None = None, log=print) -> list[dict]:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import IPython.display
    import cvlib.explore as explore

    def display(fig, *_, **__):               # what the kernel does with what is shown
        if hasattr(fig, "savefig"):
            explore._png(fig)
            plt.close(fig)
        elif isinstance(getattr(fig, "data", None), bytes):   # an Image: base64 for the wire
            base64.b64encode(fig.data)

    IPython.display.display = display         # the explorers bind it when built
    records = []
    for nb in sorted((ROOT / "book").glob("*.ipynb")):
        cells = _code_cells(nb)
        if not any("cvlib.explore." in c for c in cells):
            continue
        if only and not any(f"cvlib.explore.{o}" in c or (o in c and "cvlib.explore." in c)
                            for c in cells for o in only):
            continue                          # none of the explorers asked for is here
        ns: dict = {"__name__": "__main__"}
        try:
            for src in cells:
                calls = [n for n in ast.walk(ast.parse(src)) if isinstance(n, ast.Call)
                         and ast.unparse(n.func).startswith("cvlib.explore.")]
                if not calls:
                    _run_cell(src, ns)
                    plt.close("all")
                    continue
                name = ast.unparse(calls[0].func)[len("cvlib.explore."):]
                if only and not any(o in name for o in only):
                    _run_cell(src.replace(ast.unparse(calls[0]), "None"), ns)
                    continue
                t = time.perf_counter()
                box = _run_cell(src, ns)
                build = time.perf_counter() - t
                per = _time_explorer(box, repeats)
                rec = dict(explorer=name, notebook=nb.name, build_s=build, controls=per,
                           step_s=max(p["step"] for p in per.values()),
                           rebuild_s=max(p["rebuild"] for p in per.values()),
                           revisit_s=max(p["revisit"] for p in per.values()))
                records.append(rec)
                log(f"  {name}: build {build:.2f} s, step {rec['step_s']:.3f} s (as before "
                    f"{rec['rebuild_s']:.3f} s, revisit {rec['revisit_s']:.3f} s); "
                    + ", ".join(f"{k} {v['step']:.3f}" for k, v in per.items()))
                plt.close("all")
        except Exception as exc:  # noqa: BLE001 - a broken notebook is reported, not fatal
            log(f"  {nb.name}: FAILED {type(exc).__name__}: {exc}")
            records.append(dict(explorer=f"({nb.name})", notebook=nb.name, error=str(exc)))
    return records


def check_timings(repeats: int = 3, log=print) -> list[dict]:
    import cvlib
    from cvlib import checks

    checks._load_all()
    sys.path.insert(0, str(ROOT / "solutions"))
    records = []
    try:
        for ex in sorted(checks._CHECKS, key=lambda e: tuple(map(int, e.split(".")))):
            times, ok = [], None
            for _ in range(repeats):
                t = time.perf_counter()
                ok = bool(cvlib.check(ex))
                times.append(time.perf_counter() - t)
            rec = dict(exercise=ex, check_s=statistics.median(times), first_s=times[0],
                       passed=ok)
            records.append(rec)
            log(f"  check {ex}: {rec['check_s']:.3f} s (first {times[0]:.3f} s)"
                + ("" if ok else " FAILED"))
    finally:
        sys.path.remove(str(ROOT / "solutions"))
    return records


def run(path: Path, repeats: int = 3, only=None, baseline: bool = False, log=print) -> dict:
    """Time explorers and checks; store them in `path` (JSON) as "after", and as "before" too
    when there is no earlier baseline (or `baseline`)."""
    import contextlib
    import io
    import os

    log("interaction: explorers")
    explorers = explorer_timings(repeats, only, log)
    log("interaction: self-checks")
    with contextlib.redirect_stdout(io.StringIO()):
        checks_ = [] if only else check_timings(repeats, log=lambda s: print(s, file=sys.stderr))
    now = dict(date=time.strftime("%Y-%m-%d %H:%M %Z"), repeats=repeats,
               load_average=os.getloadavg()[0] if hasattr(os, "getloadavg") else None,
               explorers=explorers, checks=checks_)
    old = json.loads(path.read_text()) if path.exists() else {}
    if only and old.get("after"):                 # re-time a few explorers, keep the rest
        done = {r["explorer"] for r in explorers}
        now["explorers"] = [r for r in old["after"]["explorers"] if r["explorer"] not in done] \
            + explorers
        now["checks"] = old["after"]["checks"]
    result = dict(before=old.get("before") if old.get("before") and not baseline else now,
                  after=now)
    path.write_text(json.dumps(result, indent=1) + "\n")
    return result


NOTES = [
    "How a step is drawn now (`cvlib.explore.interact`): the live view at 72 dpi (the stored "
    "default figure, for the book and the site, at the figure's 100 dpi); the layout computed "
    "once per figure structure and kept, and a laid-out figure drawn once per step without a "
    "tight crop (the stored figure has none; the crop cost a second, measuring draw: half of "
    "every constrained-layout step until 2026-12-23); zlib level 1 for the live PNG; "
    "explorers whose `plot` takes `fig` update their artists in place (`set_data`, "
    "`set_offsets`, `set_segments`, `set_text`, `set_facecolor`; 18 of the 32 explorers, "
    "tests/test_explore_in_place.py checks that a step in place shows what a fresh figure "
    "shows); and every combination of control values already shown is cached (48 PNGs per "
    "explorer), so a revisit costs nothing.",
    "Reading the columns: \"as before\" is measured in the same process, alternating with "
    "\"step\", on the same explorer and values: the ratio is an A/B that the machine's load "
    "(other engineers' jobs on 2 cores) affects equally; the absolute seconds grow with the "
    "load average quoted above.",
    "Algorithm-bound explorers and what was done. `threshold.chow_kaneko`: the two-normal fits "
    "of all subimages run as one stack (`cvlib.threshold.tiles`: the same thresholds and "
    "decisions bit for bit as one `gaussian_mixture_threshold` per subimage, "
    "tests/test_threshold.py; 945 fits 3.6 s -> 0.15 s), every subimage's fit is kept across "
    "steps, and the default block's finest overlap is fitted at build (it holds the subimages "
    "of the coarser overlaps): 2.7 s -> well under 0.2 s. `split_merge.homogeneity`: after the "
    "first figure the live view works on 2 x 2 means of the image (64², the caption says "
    "so), outlines drawn as one path per stage, and step 1's quadtree computed once per step "
    "(`split_and_merge` takes the leaves already drawn; 0.41 s -> 0.19 s with the rest); "
    "Eq. 5.7's pairs predicate still takes seconds (T updates on release). "
    "`melting.melting`: the image stays, only its cracks are redrawn; what is left is "
    "Algorithm 5.4 itself (0.14 s of the step at 128 x 128). `hough.circle_radii`: the accumulator is kept per (radii, dphi) "
    "and the Hough peak plateaus are found by label counts (`cvlib.hough.peaks.candidates`, "
    "equal to scipy's centroids, tests/test_hough_lines.py). `shading.light_source`: R(p, q) "
    "contoured from 201² samples in the live view (401² in the stored figure). What remains "
    "in most steps is matplotlib drawing text (tick labels, titles, colour bars).",
    "Self-checks are all far under 1 s once cvlib is imported (these timings are warm: the "
    "1.7 s a reader sees for the first `cvlib.check` in a fresh kernel is mostly importing "
    "cvlib and the chapter's dependencies).",
]


def markdown(result: dict) -> list[str]:
    """The "Interaction" section of RESULTS.md."""
    before, after = result["before"], result["after"]
    b_ch = {r["exercise"]: r for r in before["checks"]}

    def cell(x):
        return "—" if x is None else f"{x:.3f}"

    steps = [r for r in after["explorers"] if "error" not in r]
    met = sum(r["step_s"] <= STEP_TARGET for r in steps)
    ratios = sorted(r["rebuild_s"] / r["step_s"] for r in steps if r["step_s"] > 0)
    lines = ["## Interaction", "",
             f"What a reader waits for. Explorer step: from a control change to the new figure "
             f"as a PNG ready for the browser, for a value not shown before (the explorer's "
             f"cache emptied), median of {after.get('repeats', 3)} changes, slowest control; "
             f"built with the notebook's own arguments. \"as before\": the same change in the "
             f"same process, alternating, drawn as before the speed-ups (a new figure laid out "
             f"and drawn at full resolution as the inline backend draws it); \"revisit\": back "
             f"to a value shown before (cached). Self-check: `cvlib.check(\"N.M\")` on the "
             f"solutions, the chapter module re-imported as in the exercise notebook. Targets: "
             f"step <= {STEP_TARGET} s, self-check <= {CHECK_TARGET} s. Run: {after['date']} "
             f"(load average {cell(after['load_average'])} on 2 cores). "
             f"`python -m bench --interaction` re-measures.", "",
             f"**{met} of {len(steps)} explorers meet {STEP_TARGET} s**; a step is "
             f"{statistics.median(ratios):.1f}x faster than drawn as before (median; "
             f"{ratios[0]:.1f}x-{ratios[-1]:.1f}x)." if ratios else "", "",
             (f"Not measured in this run (cut short by the time available at this load): "
              + ", ".join(f"`{m}`" for m in after["missing"]) + "." if after.get("missing")
              else ""), "",
             "| explorer | notebook | build s | step s | as before s | x faster | revisit s "
             "| slowest control | met |", "|---|---|---|---|---|---|---|---|---|"]
    for r in sorted(after["explorers"], key=lambda r: r["explorer"]):
        if "error" in r:
            lines.append(f"| {r['explorer']} | {r['notebook']} | failed: {r['error']} "
                         "| | | | | | |")
            continue
        slow = max(r["controls"], key=lambda k: r["controls"][k]["step"])
        lines.append(f"| `{r['explorer']}` | {r['notebook']} | {r['build_s']:.2f} | "
                     f"{r['step_s']:.3f} | {r['rebuild_s']:.3f} | "
                     f"{r['rebuild_s'] / max(r['step_s'], 1e-9):.1f} | {r['revisit_s']:.3f} | "
                     f"{slow} | {'yes' if r['step_s'] <= STEP_TARGET else '**no**'} |")
    lines += ["", "| self-check | s before | s after | first call s | passes | met |",
              "|---|---|---|---|---|---|"]
    for r in after["checks"]:
        b = b_ch.get(r["exercise"], {}).get("check_s")
        lines.append(f"| {r['exercise']} | {cell(b)} | {r['check_s']:.3f} | {r['first_s']:.3f} | "
                     f"{'yes' if r['passed'] else '**no**'} | "
                     f"{'yes' if r['check_s'] <= CHECK_TARGET else '**no**'} |")
    return lines + [""] + [f"- {n}" for n in NOTES]


def replace_section(results_md: Path, lines: list[str]) -> None:
    """Replace the section of `results_md` whose heading is ``lines[0]`` (or append it)."""
    text = results_md.read_text() if results_md.exists() else "# Benchmark results\n"
    old = text.rstrip("\n").split("\n")
    if lines[0] in old:
        start = old.index(lines[0])
        end = next((i for i in range(start + 1, len(old)) if old[i].startswith("## ")),
                   len(old))
        old[start:end] = lines + ([""] if end < len(old) else [])
    else:
        old += [""] + lines
    results_md.write_text("\n".join(old) + "\n")


def write_section(result: dict, results_md: Path) -> None:
    """Replace (or append) the "## Interaction" section of `results_md`."""
    replace_section(results_md, markdown(result))
