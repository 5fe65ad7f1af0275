"""Mutation testing of the exercises' SOLUTION blocks against the hidden tests, and lazy answers.

``make mutation`` (``python tools/mutate.py``) makes small faults in the reference solutions -
only inside ``### BEGIN SOLUTION`` / ``### END SOLUTION`` blocks, one fault per mutant - and runs
the exercise's hidden tests on each mutant in-process (``pytest --impl MUTANT_FOLDER``, two worker
processes). A mutant is *killed* when at least one of the exercise's tests fails. It also runs
the exercise's public self-checks (``cvlib.check``) on the mutant, to measure how many wrong
answers a student would see flagged before submitting.

The mutation operators are those of the kinds of mistake a student makes: arithmetic operators
(+ -, * /, ** *), comparisons (< <=, > >=, == !=), and/or, a dropped minus sign or `not`,
numeric constants +1, -1 and x2, swapped first two arguments of a call, another axis, a
forgotten square root / absolute value / transpose, max for min (and the like), a deleted
statement, and a returned constant. Mutants are enumerated deterministically; at most ``--cap``
per exercise are run, sampled with ``--seed``.

A surviving mutant is either a gap in the tests or *equivalent* (it computes the same function).
Equivalent mutants are listed with their justification in ``EQUIVALENT`` below, keyed by the
exercise and the mutated source line; the table counts them apart.

``--lazy`` instead replaces every SOLUTION block with a lazy answer (zeros, ones, a constant,
the input returned, the answer to the first call whatever the input, random values of the right
shape) and reports the share of each exercise's points that each lazy answer earns
(``tests/test_lazy_answers.py`` asserts it is under half).
"""
from __future__ import annotations

import argparse
import ast
import copy
import json
import multiprocessing as mp
import os
import random
import re
import signal
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BEGIN, END = "### BEGIN SOLUTION", "### END SOLUTION"
_EXERCISE = re.compile(r"Exercise\s+(\d+\.\d+)")

# Surviving mutants that are not gaps in the tests, each with its justification:
# (exercise, function, a substring of the mutated line, a substring of the mutation, why).
# "equivalent": the mutant computes the same answer on every input the exercise allows.
# "tolerated": it changes the answer by less than the exercise's own tolerance (a vote moved by
# under a pixel, a choice the docstring leaves open), so no test may reject it.
_CONVERSION = ("equivalent: it drops a conversion (np.asarray, float, int) of a value that is "
               "already of that type wherever the docstring allows")
_ROBUST = ("tolerated: a detector's internal threshold, margin or border test; the answer is "
           "judged by where the objects are found (within the exercise's pixel tolerance), and "
           "the change moves no detection beyond it")
EQUIVALENT: list[tuple[str, str, str, str, str]] = [
    ("*", "", "np.asarray(", "delete the statement", _CONVERSION),
    ("*", "", "", "forget float()", _CONVERSION),
    ("*", "", "goal = (int(", "delete the statement", _CONVERSION),
    ("2.4", "reconstruct_periodic", "if n % 2 == 0", "",
     "equivalent: for real samples the Nyquist coefficient is real, so leaving it all at -n/2 "
     "has the same real part (F cos(pi t)) as splitting it; the function returns the real part"),
    ("2.5", "hex_lattice", "", "negate the returned value",
     "equivalent: -t1, -t2 generate the same lattice"),
    ("2.5", "density_ratio", "rho = 1.0", "", "equivalent: the ratio does not depend on rho"),
    ("2.7", "numeric_rect_conv", "n = int(round(1.0 / dx))", "",
     "tolerated: one sample more or less of Rect changes h by at most dx, inside the 2 dx "
     "the exercise allows for a Riemann sum"),
    ("3.2", "zh_normal", "zh_kernel(f.shape[0])", "", "equivalent: the volume is cubic"),
    ("3.3", "relax_gradient_edges", "update = np.zeros((4, 4))", "",
     "equivalent: only indices 0..3 are used"),
    ("3.3", "relax_gradient_edges", "for c in range(8)}", "",
     "equivalent: direction class 8 never occurs (the classes are taken mod 8)"),
    ("3.4", "estimate_light", "lit = I > tau", "GtE",
     "equivalent: a pixel exactly at tau has probability 0"),
    ("3.5", "horn_schunck_pyramid", "order=1", "", "tolerated: nearest-neighbour warping "
     "changes the mean flow by far less than the 10% the test allows"),
    ("3.6", "fresnel_weight", "np.clip(", "constant 1.0 +1", "equivalent: cos i <= 1"),
    ("3.6", "grazing_reflectance", "np.maximum(ci, 0.0)", "constant 0.0 -1",
     "equivalent: where cos i <= 0 the Fresnel weight is 1, so the diffuse term's weight 1 - F "
     "is 0 (up to rounding) and its clamp changes nothing"),
    ("4.1", "crack_edge_search", "if i > 0:", "Gt -> GtE",
     "equivalent: the extra vertices above row 0 are outside the lattice, and a path through them "
     "always costs more than the top-border path below them (the same horizontal steps at "
     "M + eps, without two vertical ones): the least cost is unchanged, and the tests accept any "
     "least-cost path"),
    ("4.3", "dp_cycle", "range(tabs[0].shape[0])", "", "equivalent: the tables are K x K"),
    *[("4.5", "hough_ellipse_rotated", t, "", _ROBUST) for t in (
        "len(i) > max_pairs", "far = np.hypot(", "ok = ((row0 >= 0)", "& (((a >= a_range[0])",
        "| ((b >= a_range[0])")],
    ("4.6", "hexagon_rtable", "np.arange(6) * np.pi / 3", "",
     "equivalent: the first six of twelve corners at 60-degree steps are the same six"),
    ("4.6", "hexagon_rtable", "(k + 1) % 6", "", "equivalent: the same sides, walked backwards"),
    ("4.6", "hexagon_rtable", "mid = (p + q) / 2", "",
     "equivalent: only the direction of mid is used (arctan2)"),
    ("4.6", "hexagon_rtable", "np.linspace(0.05, 0.95", "",
     "tolerated: how many points sample a side (and in which order) is free"),
    ("4.6", "detect_hexagons", "RTable(n_bins, entries, np.zeros(2), -rt", "",
     "equivalent: the model-point field of RTable is not used for voting"),
    *[("4.6", "detect_hexagons", t, "", _ROBUST) for t in (
        "n_bins = 72", "mag_thresh=0.3", "tol_bins=1", "accumulator_peaks(best")],
    ("5.1", "resolve_equivalences", "parent = list(range(", "",
     "equivalent: an extra, unused colour changes no class number"),
    ("5.2", "crack_statistics", "int(s < T1)", "LtE",
     "equivalent: a difference exactly equal to T1 has probability 0 with random grey levels"),
    ("5.3", "histogram_modes", "np.convolve(", "swap the first two arguments",
     "equivalent: convolution is commutative, and np.convolve's 'valid' mode gives the same "
     "samples with either array first"),
    ("5.3", "histogram_modes", "radius = int(np.ceil(4 * smooth_sigma))", "",
     "tolerated: where the Gaussian is truncated is left open (the tests' smoothed scenes give "
     "the same peaks and valleys for any truncation from 3 to 8 sigma)"),
    ("5.3", "histogram_modes", "kernel /= kernel.sum()", "",
     "equivalent: an unnormalised kernel scales the smoothed histogram by a constant; peaks, "
     "prominence relative to the maximum and valleys do not depend on that scale"),
    ("5.3", "histogram_modes", "if s[i] > left and s[i] > right", "Gt -> GtE",
     "equivalent: the plateau walk leaves neighbours that differ from the plateau, and the "
     "minimum beyond an end is never above a bin, so equality never occurs"),
    ("5.3", "histogram_modes", "if np.ptp(s) == 0", "constant 0 -1",
     "equivalent: without the early return a constant histogram still has no peak (no bin is "
     "above its neighbours)"),
    ("5.3", "histogram_modes", "np.argmin(s[p:q + 1])", "constant 1 -1",
     "equivalent: the last bin of the range is a peak, never the lowest bin between two peaks"),
    ("5.4", "neighbour_lists", "zip(a[diff]", "swap", "equivalent: adjacency is symmetric"),
    ("5.4", "merge_regions", "touched", "", "tolerated: the count may include a list read "
     "once more; the test bounds it from below (the lists that must change) and above"),
    ("5.5", "junction_degrees", "if np.any(cracks == k)", "",
     "equivalent: a key with count 0 may be left out or kept (the docstring allows both)"),
    ("5.6", "cell_complex_3d", "zip(a[1:][diff]", "swap", "equivalent: adjacency is symmetric"),
    ("5.6", "cell_complex_3d", "P, R, C = lab.shape", "delete the statement",
     "equivalent: P, R and C are not used"),
    ("5.6", "cell_complex_3d", "others = [ax for ax in range(3)", "constant 3",
     "equivalent: only the first two other axes are used, and a longer range adds axes after "
     "them"),
    ("5.6", "cell_complex_3d", "stack.extend(", "And -> Or",
     "equivalent: at a vertex that is not a junction point every junction edge has the same "
     "volumes, so the test of the sets is always true there, and edges already seen are skipped "
     "when they come off the stack"),
    ("5.6", "cell_complex_3d", "start = [0, 0, 0]", "constant 0",
     "equivalent: all three entries of start are set before it is used"),
    *[("5.6", "cell_complex_3d", "points = {vtx", m,
       "equivalent: at a lattice vertex with two junction edges or fewer the edges never have two "
       "different volume sets (all 4140 labellings of the 8 voxels around a vertex checked), so "
       "'two sets or more' already implies 'more than two edges' and a stricter count of sets "
       "changes no junction point")
      for m in ("GtE -> Gt", "constant 2 +1 in `len({edges[e]", "constant 2 x2 in `len({edges[e]")],
    ("6.1", "resolution_is_appropriate", "if len(usable) >= 2", "constant 2 -1",
     "equivalent: one usable window means a single window (the exercise compares several) or "
     "others of one texel, for which the statistic is undefined"),
    ("6.1", "resolution_is_appropriate", "usable = [s for s in sets if len(s) >= 2]",
     "constant 2 -1", "tolerated: a window of one texel has no within-window deviation, so the "
     "statistic is undefined with it (left out here; a NaN is as defensible), and such a window "
     "fails min_texels anyway unless min_texels <= 1"),
    ("6.1", "resolution_is_appropriate", "s.var(axis=0, ddof=1)", "constant 1 -1",
     "tolerated: the statistic is the student's design, and the population deviation (ddof 0) "
     "serves as well as the sample one: it scales the statistic by a factor near 1 that the "
     "default tolerance (also the student's choice) absorbs"),
    ("6.2", "checkerboard_parallel", "B = -1", "", "equivalent: any blank marker other than 0 "
     "and 1 works"),
    ("6.3", "is_context_free", "", "negate the returned value",
     "equivalent: -True is truthy and -False falsy, and the tests judge bool(verdict)"),
    ("6.3", "is_context_free", "str(lhs[0])[:1]", "", "equivalent: a one-symbol left side is "
     "read the same from either end"),
    ("6.4", "detect_texels_ght", "bins = ((t_phi[rr, cc] + np.pi)", "",
     "equivalent: a shift by a whole turn (n_bins bins) disappears mod n_bins"),
    *[("6.4", "detect_texels_ght", t, "", _ROBUST) for t in (
        "background = float(", "if not sel.any()", "votes = np.rint(", "ok = (votes[:, 0] >= 0)",
        "(votes[:, 1] < acc.shape[1])", "exclude_border=False")],
    ("6.5", "local_scale_map", "np.maximum(g2, 1e-12)", "",
     "equivalent: the floor only guards a flat window"),
    ("6.5", "local_scale_map", "- mean ** 2, 0.0)", "",
     "tolerated: the clamp only removes rounding below 0 in flat windows"),
    ("6.7", "rectify_plane", "cval=0.0", "x2", "equivalent: 0 x 2 = 0"),
    ("6.7", "rectify_plane", "if np.hypot(n[0], n[1]) < 1e-12", "constant 1e-12 x2",
     "tolerated: a normal within 2e-12 of the optical axis is fronto-parallel far beyond any "
     "input's precision; its tilt, and with it the docstring's e1, is undefined there, and "
     "either choice of axes is right"),
    *[("6.8", "texture_region_grow", t, "", "tolerated: the merge order of equal small regions, "
     "the bounds of the grid walk and the labels of the last partial blocks move labels only "
     "at block boundaries, inside the segmentation tolerance (adapted Rand error)") for t in (
        "k = small[0]", "if 0 <= rr < nr", "np.minimum(np.arange(f.shape",
        "nr, nc = f.shape[0] // block")],
    ("2.2", "answers_2_2", "", "constant",
     "equivalent: the exercise's colours moved, but their three names are unchanged (the answer "
     "is the names)"),
    ("2.2", "name_color", "ravel()[:3]", "", "equivalent: a 3-vector is read either way"),
    ("2.2", "name_color", "(float(v)", "forget float", "equivalent: numpy floats compare alike"),
    ("2.2", "name_color", "by > 0", "GtE", "equivalent: by == 0 reaches this line only for "
     "rg == by == wb == 0, black, which the rule leaves unnamed"),
    ("2.8", "", "np.asarray(", "delete the statement",
     "equivalent: numpy broadcasts lists and arrays alike here"),
    ("2.8", "shift_rect", "< a, b, 0.0)", "LtE", "tolerated: the value at the jumps is free "
     "(the docstring says any value there)"),
]


def justification(ex, func, line, desc):
    """The reason a surviving mutant is not a gap in the tests, or None."""
    for e, f, text, mut, why in EQUIVALENT:
        if e in (ex, "*") and (not f or f == func) and text in line and mut in desc:
            return why
    return None


# ------------------------------------------------------------------------------------------
# Where the solution blocks are
# ------------------------------------------------------------------------------------------

def blocks(text: str):
    """[(first line, last line, function name, exercise id)] of every solution block."""
    tree = ast.parse(text)
    funcs = [(n.lineno, n.end_lineno, n.name, _EXERCISE.search(ast.get_docstring(n) or ""))
             for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)]
    out, start = [], None
    for lineno, line in enumerate(text.splitlines(), 1):
        if line.strip() == BEGIN:
            start = lineno
        elif line.strip() == END and start is not None:
            owners = [f for f in funcs if f[0] <= start <= f[1]]
            if owners:  # a module-level block is a written answer (ANSWER_N_M): graded by hand
                owner = max(owners, key=lambda f: f[0])
                out.append((start, lineno, owner[2], owner[3].group(1) if owner[3] else None))
            start = None
    return out


# ------------------------------------------------------------------------------------------
# Mutation operators
# ------------------------------------------------------------------------------------------
_BINOP = {ast.Add: [ast.Sub], ast.Sub: [ast.Add], ast.Mult: [ast.Div], ast.Div: [ast.Mult],
          ast.Pow: [ast.Mult], ast.FloorDiv: [ast.Div], ast.Mod: [ast.FloorDiv],
          ast.BitAnd: [ast.BitOr], ast.BitOr: [ast.BitAnd], ast.MatMult: [ast.Mult]}
_CMP = {ast.Lt: [ast.LtE, ast.Gt], ast.LtE: [ast.Lt], ast.Gt: [ast.GtE, ast.Lt],
        ast.GtE: [ast.Gt], ast.Eq: [ast.NotEq], ast.NotEq: [ast.Eq], ast.Is: [ast.IsNot],
        ast.IsNot: [ast.Is], ast.In: [ast.NotIn], ast.NotIn: [ast.In]}
_FUNC_SWAP = {"max": "min", "min": "max", "maximum": "minimum", "minimum": "maximum",
              "argmax": "argmin", "argmin": "argmax", "floor": "ceil", "ceil": "floor",
              "sin": "cos", "cos": "sin", "any": "all", "all": "any", "nanmax": "nanmin",
              "nanmin": "nanmax", "arctan2": "arctan2", "hypot": "hypot"}
_DROP_CALL = {"sqrt", "abs", "absolute", "round", "rint", "radians", "deg2rad", "degrees",
              "rad2deg", "hypot", "exp", "log", "float"}
# swapping the arguments of these changes nothing (an equivalent mutant, not generated)
_COMMUTATIVE = {"maximum", "minimum", "hypot", "add", "multiply", "logical_and", "logical_or",
                "max", "min", "isclose", "allclose", "array_equal", "intersect1d", "union1d"}


def _func_name(call: ast.Call):
    f = call.func
    return f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else None


def _sites(node: ast.AST, assigned_before: set):
    """The mutations possible at `node`: [(description, apply(node, parent, field, index))]."""
    out = []
    if isinstance(node, ast.BinOp):
        for new in _BINOP.get(type(node.op), []):
            out.append((f"{type(node.op).__name__} -> {new.__name__}",
                        lambda n, p, f, i, new=new: setattr(n, "op", new())))
    elif isinstance(node, ast.AugAssign):
        for new in _BINOP.get(type(node.op), []):
            out.append((f"{type(node.op).__name__}= -> {new.__name__}=",
                        lambda n, p, f, i, new=new: setattr(n, "op", new())))
    elif isinstance(node, ast.Compare):
        for k, op in enumerate(node.ops):
            for new in _CMP.get(type(op), []):
                def apply(n, p, f, i, k=k, new=new):
                    n.ops[k] = new()
                out.append((f"{type(op).__name__} -> {new.__name__}", apply))
    elif isinstance(node, ast.BoolOp):
        new = ast.Or if isinstance(node.op, ast.And) else ast.And
        out.append((f"{type(node.op).__name__} -> {new.__name__}",
                    lambda n, p, f, i, new=new: setattr(n, "op", new())))
    elif isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.Not)):
        out.append((f"drop {type(node.op).__name__}", lambda n, p, f, i: _replace(p, f, i, n.operand)))
    elif isinstance(node, ast.Constant) and type(node.value) in (int, float):
        v = node.value
        for desc, new in (("+1", v + 1), ("-1", v - 1), ("x2", v * 2 if v else 1)):
            if new != v:
                out.append((f"constant {v!r} {desc}",
                            lambda n, p, f, i, new=new: setattr(n, "value", new)))
    elif isinstance(node, ast.Constant) and isinstance(node.value, bool):
        out.append((f"constant {node.value} -> {not node.value}",
                    lambda n, p, f, i: setattr(n, "value", not n.value)))
    elif isinstance(node, ast.Call):
        name = _func_name(node)
        shown = ast.unparse(node.func)
        pos = [a for a in node.args if not isinstance(a, ast.Starred)]
        if len(pos) >= 2 and len(pos) == len(node.args) and name not in _COMMUTATIVE:
            def swap(n, p, f, i):
                n.args[0], n.args[1] = n.args[1], n.args[0]
            out.append((f"swap the first two arguments of {shown}()", swap))
        if name in _FUNC_SWAP and _FUNC_SWAP[name] != name:
            def rename(n, p, f, i, new=_FUNC_SWAP[name]):
                if isinstance(n.func, ast.Attribute):
                    n.func.attr = new
                else:
                    n.func.id = new
            out.append((f"{shown}() -> {_FUNC_SWAP[name]}()", rename))
        if name in _DROP_CALL and len(node.args) == 1 and not node.keywords:
            out.append((f"forget {shown}()", lambda n, p, f, i: _replace(p, f, i, n.args[0])))
        for k, kw in enumerate(node.keywords):
            if kw.arg == "axis" and isinstance(kw.value, (ast.Constant, ast.UnaryOp)):
                def other_axis(n, p, f, i, k=k):
                    val = ast.literal_eval(n.keywords[k].value)
                    n.keywords[k].value = ast.Constant(0 if val not in (0,) else 1)
                out.append(("another axis", other_axis))
    elif isinstance(node, ast.Attribute) and node.attr == "T":
        out.append(("forget the transpose .T", lambda n, p, f, i: _replace(p, f, i, n.value)))
    elif isinstance(node, ast.Return) and node.value is not None:
        out.append(("return a constant (0.0)",
                    lambda n, p, f, i: setattr(n, "value", ast.Constant(0.0))))
        if not isinstance(node.value, (ast.Tuple, ast.Constant, ast.List, ast.Dict)):
            out.append(("negate the returned value",
                        lambda n, p, f, i: setattr(n, "value", ast.UnaryOp(ast.USub(), n.value))))
    if isinstance(node, (ast.AugAssign, ast.Expr)) and not (
            isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)):
        out.append(("delete the statement", lambda n, p, f, i: _replace(p, f, i, ast.Pass())))
    elif isinstance(node, ast.Assign) and (
            any(not isinstance(t, ast.Name) for t in node.targets)
            or any(isinstance(t, ast.Name) and t.id in assigned_before for t in node.targets)):
        out.append(("delete the statement", lambda n, p, f, i: _replace(p, f, i, ast.Pass())))
    return out


def _replace(parent, field, index, new):
    if index is None:
        setattr(parent, field, new)
    else:
        getattr(parent, field)[index] = new


def _walk_with_parents(tree):
    """Every node once, in a fixed order, with (parent, field name, list index or None)."""
    out = [(tree, None, None, None)]
    for node, *_ in out:
        for field, value in ast.iter_fields(node):
            if isinstance(value, list):
                for k, v in enumerate(value):
                    if isinstance(v, ast.AST):
                        out.append((v, node, field, k))
            elif isinstance(value, ast.AST):
                out.append((value, node, field, None))
    return out


def mutants(text: str):
    """Every mutant of the solution blocks of module source `text`.

    Returns [(exercise id, function name, line number, description, original line, source)];
    duplicates (the same mutated function) are left out. Only the function holding the block is
    re-parsed and unparsed; the module's other lines are kept as they are.
    """
    spans = blocks(text)
    lines = text.splitlines(keepends=True)
    module = ast.parse(text)
    funcs = {n.name: n for n in module.body if isinstance(n, ast.FunctionDef)}
    out = []
    for name in dict.fromkeys(s[2] for s in spans):
        fn = funcs.get(name)
        if fn is None:
            continue
        first = min([fn.lineno] + [d.lineno for d in fn.decorator_list])
        f_src = "".join(lines[first - 1:fn.end_lineno])
        offset = first - 1
        mine = [s for s in spans if s[2] == name and s[3]]
        base = ast.unparse(ast.parse(f_src))
        seen = {base}
        nodes = _walk_with_parents(ast.parse(f_src))
        plan = []
        for k, (node, *_rest) in enumerate(nodes):
            line = getattr(node, "lineno", None)
            owner = next((s for s in mine if line is not None and s[0] < line + offset < s[1]),
                         None)
            if owner is None:
                continue
            before = _names_assigned_before(nodes, line)
            for j, (desc, _) in enumerate(_sites(node, before)):
                plan.append((k, j, owner, line, desc))
        plan = _disambiguate(plan, nodes)
        for k, j, owner, line, desc in plan:
            tree = ast.parse(f_src)
            nodes = _walk_with_parents(tree)
            node, parent, field, index = nodes[k]
            _sites(node, _names_assigned_before(nodes, line))[j][1](node, parent, field, index)
            ast.fix_missing_locations(tree)
            try:
                mutated = ast.unparse(tree)
            except (ValueError, TypeError, AttributeError):
                continue
            if mutated in seen:
                continue
            seen.add(mutated)
            src = "".join(lines[:first - 1]) + mutated + "\n" + "".join(lines[fn.end_lineno:])
            try:
                compile(src, "mutant", "exec")
            except SyntaxError:
                continue
            out.append((owner[3], name, line + offset, desc, lines[line + offset - 1].strip(),
                        src))
    return out


def _disambiguate(plan, nodes):
    """Where one line has the same mutation twice (two constants 2, two comparisons >=), add the
    expression that holds each one, so that a justification can name the one it means."""
    seen = {}
    for _k, _j, _owner, line, desc in plan:
        seen[(line, desc)] = seen.get((line, desc), 0) + 1
    out = []
    for k, j, owner, line, desc in plan:
        if seen[(line, desc)] > 1:
            node, parent = nodes[k][0], nodes[k][1]
            holder = parent if isinstance(node, ast.Constant) and isinstance(parent, ast.expr) \
                else node
            text = ast.unparse(holder)
            desc = f"{desc} in `{text if len(text) <= 60 else text[:57] + '...'}`"
        out.append((k, j, owner, line, desc))
    return out


def _names_assigned_before(nodes, line):
    """Names bound in the function (arguments, assignments) on lines before `line`."""
    names = set()
    for node, *_ in nodes:
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store) and node.lineno < line:
            names.add(node.id)
        elif isinstance(node, ast.arg):
            names.add(node.arg)
    return names


# ------------------------------------------------------------------------------------------
# Lazy answers
# ------------------------------------------------------------------------------------------
LAZY_KINDS = ("zeros", "ones", "constant", "input", "first_answer", "random")

_LAZY_HELPER = '''

def __lazy_answer__(kind, name, scope):
    """A lazy answer of `kind` shaped like the reference solution's answer (tools/mutate.py)."""
    import importlib.util, inspect
    import numpy as _np
    global __lazy_solution__
    if "__lazy_solution__" not in globals():
        spec = importlib.util.spec_from_file_location("lazy_reference", __LAZY_REFERENCE__)
        __lazy_solution__ = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(__lazy_solution__)
    func = getattr(__lazy_solution__, name)
    params = list(inspect.signature(func).parameters)
    args = {p: scope[p] for p in params if p in scope}
    cache = globals().setdefault("__lazy_first__", {})
    if kind == "first_answer":
        if name not in cache:
            cache[name] = func(**args)
        return cache[name]
    answer = func(**args)
    import zlib
    rng = _np.random.default_rng(zlib.crc32(name.encode()))     # the same in every run
    first_input = next(iter(args.values()), None)

    def lazy(x):
        if isinstance(x, (tuple, list)):
            return type(x)(lazy(v) for v in x)
        if isinstance(x, dict):
            return {k: lazy(v) for k, v in x.items()}
        if isinstance(x, str):
            return "" if kind == "zeros" else "none"
        if isinstance(x, (bool, _np.bool_)):
            return {"zeros": False, "ones": True, "constant": False}.get(kind, bool(rng.random() < .5))
        a = _np.asarray(x)
        if a.dtype.kind not in "biuf":
            return x
        if kind == "zeros":
            v = _np.zeros_like(a)
        elif kind == "ones":
            v = _np.ones_like(a)
        elif kind == "constant":
            v = _np.full_like(a, 3 if a.dtype.kind in "iu" else 0.37)
        elif a.dtype.kind == "b":
            v = rng.random(a.shape) < 0.5
        elif a.dtype.kind in "iu":
            hi = int(a.max()) + 1 if a.size else 2
            v = rng.integers(0, max(hi, 2), a.shape).astype(a.dtype)
        else:
            v = rng.uniform(0, 1, a.shape).astype(a.dtype)
        return v if a.ndim else v.item()
    if kind == "input":
        return first_input if first_input is not None else answer
    return lazy(answer)
'''


def lazy_source(text: str, kind: str, reference: Path) -> str:
    """Module source `text` with every solution block replaced by a lazy answer of `kind`."""
    spans = {s[0]: s for s in blocks(text)}
    out, skip = [], False
    for lineno, line in enumerate(text.splitlines(keepends=True), 1):
        if lineno in spans:
            indent = line[: len(line) - len(line.lstrip())]
            out.append(f"{indent}return __lazy_answer__({kind!r}, {spans[lineno][2]!r}, locals())\n")
            skip = True
        elif line.strip() == END and skip:
            skip = False
        elif not skip:
            out.append(line)
    return "".join(out) + _LAZY_HELPER + f"\n__LAZY_REFERENCE__ = {str(reference)!r}\n"


# ------------------------------------------------------------------------------------------
# Running the hidden tests in-process
# ------------------------------------------------------------------------------------------

def _points_plugin():
    import pytest

    class Plugin:
        def __init__(self):
            self.results = {}

        @pytest.hookimpl(hookwrapper=True)
        def pytest_runtest_makereport(self, item, call):
            outcome = yield
            rep = outcome.get_result()
            mark = item.get_closest_marker("points")
            pts = mark.args[0] if mark else 1
            name = item.name
            ok = self.results.get(name, (True, pts))[0]
            if rep.when in ("setup", "call", "teardown") and rep.outcome == "failed":
                ok = False
            if rep.when == "setup" and rep.outcome == "skipped":
                ok = False
            self.results[name] = (ok, pts)
    return Plugin()


class _Timeout(BaseException):
    """A mutant ran too long (not an Exception: ``cvlib.check``'s cases cannot swallow it)."""


def _alarm(signum, frame):
    raise _Timeout("mutant timed out")


TESTS = ROOT / "tests" / "exercises"


def run_tests(folder: Path, chapter: str, exercise: str | None, stop_first=True, timeout=60):
    """{test name: (passed, points)} of the hidden tests of `exercise` (all of the chapter's if
    None) on the chapter module in `folder`."""
    import pytest
    plugin = _points_plugin()
    args = [str(TESTS / f"test_ch{chapter}.py"), "-q", "-p",
            "no:cacheprovider", "--impl", str(folder), "--no-header", "-p", "no:randomly",
            "--tb=no", "-o", "addopts=", "-p", "no:nbval", "-p", "no:xdist", "-p", "no:anyio"]
    if exercise:
        a, b = exercise.split(".")
        args += ["-k", f"test_ex{a}_{b}_"]
    if stop_first:
        args.append("-x")
    signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, timeout, 1.0)  # (then every second: each loop)
    devnull = open(os.devnull, "w")
    old = sys.stdout
    try:
        sys.stdout = devnull
        pytest.main(args, plugins=[plugin])
    except _Timeout:
        plugin.results["(timeout)"] = (False, 0)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        sys.stdout = old
        devnull.close()
    return plugin.results


def run_checks(folder: Path, chapter: str, exercise: str, timeout=30):
    """True when the public self-checks of `exercise` flag the module in `folder`."""
    import importlib.util

    from cvlib.checks import check
    signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, timeout, 1.0)  # (then every second: each loop)
    try:
        spec = importlib.util.spec_from_file_location(f"checked_ch{chapter}",
                                                      folder / f"ch{chapter}.py")
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        return not bool(check(exercise, module=mod))
    except ValueError:
        return None  # no checks for this exercise
    except BaseException:  # noqa: BLE001 - an import failure is flagged too
        return True
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


def _worker_init():
    try:
        import resource
        resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))
    except (ImportError, ValueError, OSError):
        pass
    os.chdir(ROOT)
    import warnings
    warnings.simplefilter("ignore")


def _run_mutant(job):
    chapter, exercise, src, checks = job
    with tempfile.TemporaryDirectory() as tmp:
        Path(tmp, f"ch{chapter}.py").write_text(src)
        t0 = time.perf_counter()
        res = run_tests(Path(tmp), chapter, exercise)
        killed = not res or not all(ok for ok, _ in res.values())
        caught = run_checks(Path(tmp), chapter, exercise) if checks else None
        return killed, caught, time.perf_counter() - t0


def _run_lazy(job):
    chapter, kind, src = job
    with tempfile.TemporaryDirectory() as tmp:
        Path(tmp, f"ch{chapter}.py").write_text(src)
        return run_tests(Path(tmp), chapter, None, stop_first=False, timeout=600)


def exercise_points(results):
    """{exercise: (earned, total)} from run_tests' results."""
    out = {}
    for name, (ok, pts) in results.items():
        m = re.match(r"test_ex(\d+)_(\d+)_", name)
        if not m:
            continue
        ex = f"{m.group(1)}.{m.group(2)}"
        e, t = out.get(ex, (0, 0))
        out[ex] = (e + (pts if ok else 0), t + pts)
    return out


# ------------------------------------------------------------------------------------------
# Command line
# ------------------------------------------------------------------------------------------

def lazy_main(chapters, jobs, out_json=None):
    work = []
    for ch in chapters:
        path = ROOT / "solutions" / f"ch{ch}.py"
        for kind in LAZY_KINDS:
            work.append((ch, kind, lazy_source(path.read_text(), kind, path)))
    with mp.get_context("fork").Pool(jobs, initializer=_worker_init) as pool:
        results = pool.map(_run_lazy, work, chunksize=1)
    table = {}
    for (ch, kind, _), res in zip(work, results):
        for ex, (earned, total) in exercise_points(res).items():
            table.setdefault(ex, {})[kind] = earned / total if total else 0.0
    if out_json:
        Path(out_json).write_text(json.dumps(table, indent=1, sort_keys=True))
    for ex in sorted(table, key=lambda e: tuple(map(int, e.split(".")))):
        print(ex, " ".join(f"{k}={v:.2f}" for k, v in table[ex].items()))
    return table


_ROW = re.compile(r"^\| (\d+\.\d+) \| (\d+) \| (\d+) \| (\d+) \| (\d+) \| (\d+) \| [^|]+ \| "
                  r"(-|\d+%) \|$")
_SURVIVOR = re.compile(r"^- \*\*(\d+\.\d+)\*\* `([^`]+)` line (\d+), (.*?): `(.*)` — (.*)$")


def read_table(path):
    """The rows of a table written by write_table, in the form mutation_main builds them
    (the self-check counts recovered from the percentages: at most a few dozen mutants a row,
    so a whole percent identifies the count)."""
    rows = {}
    for line in Path(path).read_text().splitlines():
        m = _ROW.match(line)
        if m:
            ex, enum, run, killed, _surv, eq, chk = m.groups()
            run = int(run)
            checked = 0 if chk == "-" else run
            caught = 0 if chk == "-" else round(int(chk[:-1]) * run / 100)
            rows[ex] = {"enumerated": int(enum), "run": run, "killed": int(killed),
                        "equivalent": int(eq), "caught": caught, "checked": checked,
                        "survivors": [], "secs": 0.0}
            continue
        m = _SURVIVOR.match(line)
        if m and m.group(1) in rows:
            ex, func, lineno, desc, orig, why = m.groups()
            rows[ex]["survivors"].append((func, int(lineno), desc, orig, "",
                                          None if why == "NOT KILLED" else why))
    return rows


def mutation_main(chapters, exercises, cap, seed, jobs, out, checks=True, update=False):
    work, meta = [], []
    for ch in chapters:
        text = (ROOT / "solutions" / f"ch{ch}.py").read_text()
        by_ex = {}
        for m in mutants(text):
            by_ex.setdefault(m[0], []).append(m)
        for ex, ms in sorted(by_ex.items()):
            if exercises and ex not in exercises:
                continue
            total = len(ms)
            if cap and len(ms) > cap:
                ms = random.Random(f"{seed}-{ex}").sample(ms, cap)
                ms.sort(key=lambda m: m[2])
            for m in ms:
                work.append((ch, ex, m[5], checks))
                meta.append((ex, total, m))
    t0 = time.perf_counter()
    with mp.get_context("fork").Pool(jobs, initializer=_worker_init) as pool:
        results = []
        for k, r in enumerate(pool.imap(_run_mutant, work, chunksize=1)):
            results.append(r)
            if (k + 1) % 50 == 0:
                print(f"  {k + 1}/{len(work)} mutants, {time.perf_counter() - t0:.0f} s",
                      file=sys.stderr)
    rows = {}
    for (ex, total, m), (killed, caught, secs) in zip(meta, results):
        row = rows.setdefault(ex, {"enumerated": total, "run": 0, "killed": 0, "equivalent": 0,
                                   "caught": 0, "checked": 0, "survivors": [], "secs": 0.0})
        row["run"] += 1
        row["secs"] += secs
        if caught is not None:
            row["checked"] += 1
            row["caught"] += bool(caught)
        if killed:
            row["killed"] += 1
            continue
        after = f"{m[4]} :: {m[3]}"
        why = justification(ex, m[1], m[4], m[3])
        if why:
            row["equivalent"] += 1
        row["survivors"].append((m[1], m[2], m[3], m[4], after, why))
    secs = time.perf_counter() - t0
    note = ""
    if update and Path(out).exists():
        kept = {ex: r for ex, r in read_table(out).items() if ex not in rows}
        for ex, r in kept.items():       # justifications added since that run apply too
            for k, (func, line, desc, orig, after, why) in enumerate(r["survivors"]):
                why_now = justification(ex, func, orig, desc)
                if why is None and why_now:
                    r["survivors"][k] = (func, line, desc, orig, after, why_now)
                    r["equivalent"] += 1
        note = (f" (this run: {', '.join(sorted(rows, key=_order))}; the other rows are kept "
                "from an earlier run)")
        rows = {**kept, **rows}
    write_table(rows, out, cap, seed, secs, note)
    return rows


def _order(ex):
    return tuple(map(int, ex.split(".")))



def write_table(rows, out, cap, seed, secs, note=""):
    order = sorted(rows, key=lambda e: tuple(map(int, e.split("."))))
    lines = ["# Mutation testing of the hidden tests", "",
             "Generated by `make mutation` (`tools/mutate.py`): one fault per mutant inside a "
             "SOLUTION block of `solutions/chNN.py`, the exercise's hidden tests run on it; "
             f"at most {cap} mutants per exercise (seed {seed}). *score* = killed / "
             "(run - justified), *justified* = surviving mutants shown equivalent or within the exercise's "
             "tolerance (`EQUIVALENT` in `tools/mutate.py`); *self-check* = share of the mutants "
             "that `cvlib.check` flags.",
             f"Run time {secs:.0f} s{note}.", "",
             "| exercise | enumerated | run | killed | surviving | justified | score | self-check |",
             "|---|---|---|---|---|---|---|---|"]
    chap = {}
    for ex in order:
        r = rows[ex]
        surv = r["run"] - r["killed"]
        denom = r["run"] - r["equivalent"]
        score = r["killed"] / denom if denom else 1.0
        chk = f"{r['caught'] / r['checked']:.0%}" if r["checked"] else "-"
        lines.append(f"| {ex} | {r['enumerated']} | {r['run']} | {r['killed']} | {surv} | "
                     f"{r['equivalent']} | {score:.0%} | {chk} |")
        c = chap.setdefault(ex.split(".")[0], [0, 0, 0, 0, 0])
        c[0] += r["run"]; c[1] += r["killed"]; c[2] += r["equivalent"]
        c[3] += r["caught"]; c[4] += r["checked"]
    lines += ["", "| chapter | run | killed | justified | score | self-check |", "|---|---|---|---|---|---|"]
    for ch, (run, killed, eq, caught, checked) in sorted(chap.items(), key=lambda kv: int(kv[0])):
        denom = run - eq
        lines.append(f"| {ch} | {run} | {killed} | {eq} | {killed / denom if denom else 1:.0%} | "
                     f"{caught / checked if checked else 0:.0%} |")
    lines += ["", "## Surviving mutants", ""]
    for ex in order:
        for func, line, desc, orig, after, why in rows[ex]["survivors"]:
            lines.append(f"- **{ex}** `{func}` line {line}, {desc}: `{orig}` — "
                         + (why if why else "NOT KILLED"))
    Path(out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines[:len(order) + 20]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--chapters", default="2,3,4,5,6")
    ap.add_argument("--exercises", default="", help="comma-separated ids, e.g. 3.7,6.8")
    ap.add_argument("--cap", type=int, default=30,
                    help="mutants per exercise at most (30, as make mutation and the table)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=str(ROOT / "tests" / "exercises" / "MUTATION.md"))
    ap.add_argument("--no-checks", action="store_true", help="do not run the self-checks")
    ap.add_argument("--update", action="store_true", help="run only --exercises and replace "
                    "their rows in the existing --out table (the others are kept)")
    ap.add_argument("--lazy", action="store_true", help="score the lazy answers instead")
    ap.add_argument("--json", default=None, help="with --lazy: write the table as JSON here")
    ap.add_argument("--tests", default=None, help="the hidden tests' folder (default "
                    "tests/exercises; e.g. an older version's, to measure it)")
    a = ap.parse_args(argv)
    if a.tests:
        global TESTS
        TESTS = Path(a.tests).resolve()
    chapters = [f"{int(c):02d}" for c in a.chapters.split(",") if c]
    if a.lazy:
        lazy_main(chapters, a.jobs, a.json)
        return 0
    exercises = {e for e in a.exercises.split(",") if e}
    mutation_main(chapters, exercises, a.cap, a.seed, a.jobs, a.out, not a.no_checks, a.update)
    return 0


if __name__ == "__main__":
    sys.exit(main())
