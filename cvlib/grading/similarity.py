"""Similarity hints between submissions: pairs worth a human look, never a verdict.

Each function a student wrote is reduced to its normalised token stream (:func:`tokens`):
identifiers become ``N``, numbers ``0``, strings ``S``; comments, docstrings, blank lines and
layout are dropped, so renaming variables or reformatting does not hide a copy. Functions left
as the stub handed them out (still raising ``NotImplementedError``) and very short ones are
skipped. Two submissions are compared over the functions both wrote: the similarity is the
token-weighted mean of ``difflib``'s ratio per function. Source is only parsed, never run.

Examples
--------
>>> a = "def f(x):\\n    total = x + 1  # add\\n    return total * 2\\n"
>>> b = "def f(y):\\n    s = y + 1\\n    return s * 2\\n"
>>> _normalise(a) == _normalise(b)
True
>>> " ".join(_normalise(a))
'def N ( N ) : N = N + 0 return N * 0'
"""
from __future__ import annotations

import ast
import collections
import csv
import difflib
import io
import itertools
import keyword
import tokenize
from pathlib import Path

MIN_TOKENS = 25  # functions shorter than this say too little to compare
STUBS = Path(__file__).resolve().parents[2] / "exercises"


def _body_source(source: str, node) -> str:
    body = node.body
    if body and isinstance(body[0], ast.Expr) and isinstance(getattr(body[0], "value", None),
                                                             ast.Constant) \
            and isinstance(body[0].value.value, str):
        body = body[1:]  # the docstring
    if not body:
        return ""
    lines = source.splitlines(keepends=True)
    return "".join(lines[body[0].lineno - 1: body[-1].end_lineno])


def _normalise(code: str) -> list[str]:
    out = []
    try:
        for tok in tokenize.generate_tokens(io.StringIO(code).readline):
            if tok.type in (tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE, tokenize.INDENT,
                            tokenize.DEDENT, tokenize.ENDMARKER):
                continue
            if tok.type == tokenize.NAME:
                out.append(tok.string if keyword.iskeyword(tok.string) else "N")
            elif tok.type == tokenize.NUMBER:
                out.append("0")
            elif tok.type == tokenize.STRING:
                out.append("S")
            else:
                out.append(tok.string)
    except (tokenize.TokenError, IndentationError, SyntaxError):
        pass
    return out


def tokens(source: str) -> dict[str, list[str]]:
    """``{function: normalised tokens of its body}`` of the functions a student wrote."""
    try:
        tree = ast.parse(source)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return {}
    out = {}
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            body = _body_source(source, node)
            if "NotImplementedError" in body and len(node.body) <= 2:
                continue  # still the stub
            toks = _normalise(_dedent(body))
            if len(toks) >= MIN_TOKENS:
                out[node.name] = toks
    return out


def _dedent(code: str) -> str:
    import textwrap
    return textwrap.dedent(code)


def _ratio(x: tuple, y: tuple, cache: dict | None = None) -> float:
    """difflib's ratio of two token streams (1.0 when equal); memoised in `cache`.

    Streams whose lengths alone bound the ratio at 0.5 or less (difflib's real_quick_ratio)
    count as 0: they are not copies of each other.
    """
    if x == y:
        return 1.0
    if _length_bound(x, y) <= 0.5:
        return 0.0
    key = (x, y) if hash(x) <= hash(y) else (y, x)
    if cache is None or key not in cache:
        value = difflib.SequenceMatcher(None, x, y, autojunk=False).ratio()
        if cache is None:
            return value
        cache[key] = value
    return cache[key]


def _length_bound(x, y) -> float:
    return 2.0 * min(len(x), len(y)) / max(1, len(x) + len(y))


def _bound(x: tuple, y: tuple, counts: dict | None = None) -> float:
    """An upper bound of :func:`_ratio`: difflib's quick_ratio, 2 x (tokens in common as
    multisets) / (len x + len y); `counts` memoises each stream's token counts."""
    if x == y:
        return 1.0
    if _length_bound(x, y) <= 0.5:
        return 0.0
    if counts is None:
        counts = {}
    for t in (x, y):
        if t not in counts:
            counts[t] = collections.Counter(t)
    shared = sum((counts[x] & counts[y]).values())
    return 2.0 * shared / (len(x) + len(y))


def compare(a: dict, b: dict, *, cache: dict | None = None, counts: dict | None = None,
            at_least: float = 0.0) -> tuple[float, list[str]]:
    """Token-weighted similarity over the functions both wrote, and those functions.

    With `at_least`, a pair whose upper bound (quick ratios in place of ratios) is below it
    returns that bound without the exact comparison; `cache` and `counts` memoise the
    per-function ratios and token counts across pairs, so a class of near-identical
    submissions costs one exact comparison per distinct pair of function bodies.
    """
    common = sorted(set(a) & set(b))
    if not common:
        return 0.0, []
    pairs = [(tuple(a[f]), tuple(b[f])) for f in common]
    weights = [len(x) + len(y) for x, y in pairs]
    den = float(sum(weights))
    if at_least > 0:
        bound = sum(w * _bound(x, y, counts) for w, (x, y) in zip(weights, pairs)) / den
        if bound < at_least:
            return bound, common
    num = sum(w * _ratio(x, y, cache) for w, (x, y) in zip(weights, pairs))
    return num / den, common


def _functions(folder: Path, memo: dict | None = None) -> dict[str, list[str]]:
    """``{"chNN.function": tokens}`` of a student's files; `memo` keeps the tokens of each
    distinct file text (a class hands in many identical files: the handed-out ones, copies)."""
    funcs, memo = {}, {} if memo is None else memo
    for f in sorted(folder.glob("ch[0-9][0-9].py")):
        text = f.read_text(encoding="utf-8", errors="replace")
        if text not in memo:
            memo[text] = tokens(text)
        for name, toks in memo[text].items():
            funcs[f"{f.stem}.{name}"] = toks
    return funcs


def pairs(folder, threshold: float = 0.9, handed_out=STUBS
          ) -> list[tuple[str, str, float, list[str]]]:
    """Pairs of students (subfolders of `folder`) whose code is at least `threshold` similar.

    Functions identical to those of the stubs handed out (`handed_out`, a folder of
    ``chNN.py``: helpers given to everyone) are not compared.
    """
    folder = Path(folder)
    given = _functions(Path(handed_out)) if handed_out and Path(handed_out).is_dir() else {}
    code, memo = {}, {}
    for student in sorted(p for p in folder.iterdir() if p.is_dir()):
        code[student.name] = {f: tuple(t) for f, t in _functions(student, memo).items()
                              if given.get(f) != t}
    found, cache, counts = [], {}, {}
    for (s1, a), (s2, b) in itertools.combinations(code.items(), 2):
        score, common = compare(a, b, cache=cache, counts=counts, at_least=threshold)
        if score >= threshold:
            found.append((s1, s2, score, common))
    return sorted(found, key=lambda p: -p[2])


def write(found, path: Path, threshold: float):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["student_a", "student_b", "similarity", "functions_compared"])
    for s1, s2, score, common in found:
        w.writerow([s1, s2, f"{score:.3f}", " ".join(common)])
    from .results import _atomic_write
    _atomic_write(Path(path), buf.getvalue())
    return (f"similarity: {len(found)} pairs at or above {threshold:g} (a hint for a human look, "
            f"not a verdict): {path}")
