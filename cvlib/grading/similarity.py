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


def compare(a: dict, b: dict) -> tuple[float, list[str]]:
    """Token-weighted similarity over the functions both wrote, and those functions."""
    common = sorted(set(a) & set(b))
    if not common:
        return 0.0, []
    num = den = 0.0
    for f in common:
        weight = len(a[f]) + len(b[f])
        m = difflib.SequenceMatcher(None, a[f], b[f], autojunk=False)
        num += weight * (m.ratio() if m.real_quick_ratio() > 0.5 else 0.0)
        den += weight
    return num / den, common


def _functions(folder: Path) -> dict[str, list[str]]:
    funcs = {}
    for f in sorted(folder.glob("ch[0-9][0-9].py")):
        for name, toks in tokens(f.read_text(encoding="utf-8", errors="replace")).items():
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
    code = {}
    for student in sorted(p for p in folder.iterdir() if p.is_dir()):
        code[student.name] = {f: t for f, t in _functions(student).items()
                              if given.get(f) != t}
    found = []
    for (s1, a), (s2, b) in itertools.combinations(code.items(), 2):
        score, common = compare(a, b)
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
