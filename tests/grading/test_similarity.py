"""Similarity hints: the pruned, memoised comparison reports exactly the pairs (and scores) of
the plain formula - difflib's ratio per common function, token-weighted - computed pair by pair.
"""
from __future__ import annotations

import difflib
import itertools
import random
import shutil
from pathlib import Path

from cvlib.grading import similarity

ROOT = Path(__file__).resolve().parents[2]
SOLUTIONS, STUBS = ROOT / "solutions", ROOT / "exercises"


def _plain_pairs(folder: Path, threshold: float):
    """Every pair compared in full, with no bound, cache or shared token memo."""
    given = {}
    for f in sorted(STUBS.glob("ch0[2-3].py")):
        given.update({f"{f.stem}.{n}": t for n, t in similarity.tokens(f.read_text()).items()})
    code = {}
    for student in sorted(p for p in folder.iterdir() if p.is_dir()):
        funcs = {}
        for f in sorted(student.glob("ch*.py")):
            for n, t in similarity.tokens(f.read_text()).items():
                if given.get(f"{f.stem}.{n}") != t:
                    funcs[f"{f.stem}.{n}"] = t
        code[student.name] = funcs
    found = []
    for (s1, a), (s2, b) in itertools.combinations(code.items(), 2):
        common = sorted(set(a) & set(b))
        if not common:
            continue
        num = den = 0.0
        for f in common:
            m = difflib.SequenceMatcher(None, a[f], b[f], autojunk=False)
            w = len(a[f]) + len(b[f])
            num += w * (m.ratio() if m.real_quick_ratio() > 0.5 else 0.0)
            den += w
        if num / den >= threshold:
            found.append((s1, s2, num / den))
    return sorted(found, key=lambda p: -p[2])


def _class(tmp: Path) -> Path:
    """Copies, renamed copies, partly rewritten copies and stubs of Chapters 2-3."""
    rng = random.Random(0)
    folder = tmp / "class"
    sources = {name: (SOLUTIONS / name).read_text() for name in ("ch02.py", "ch03.py")}
    for k in range(10):
        dest = folder / f"s{k:02d}"
        dest.mkdir(parents=True)
        for name, text in sources.items():
            if k % 4 == 3:
                shutil.copy(STUBS / name, dest / name)
                continue
            lines = text.splitlines(keepends=True)
            for _ in range(k * 6):  # rewrite some lines: a changed constant or operator
                i = rng.randrange(len(lines))
                lines[i] = lines[i].replace(" + ", " - ", 1).replace("0.5", "0.25", 1)
            (dest / name).write_text("".join(lines).replace("result", f"r{k}"))
    return folder


def test_pairs_match_the_plain_pairwise_formula(tmp_path):
    folder = _class(tmp_path)
    for threshold in (0.9, 0.99):
        fast = [(a, b, s) for a, b, s, _ in similarity.pairs(folder, threshold,
                                                              handed_out=STUBS)]
        plain = _plain_pairs(folder, threshold)
        assert [(a, b) for a, b, _ in fast] == [(a, b) for a, b, _ in plain]
        assert all(abs(x[2] - y[2]) < 1e-12 for x, y in zip(fast, plain))
        assert fast, "the class has copies: some pairs must be reported"


def test_bound_is_an_upper_bound_of_the_ratio():
    rng = random.Random(1)
    for _ in range(200):
        x = tuple(rng.choice("abcd") for _ in range(rng.randrange(1, 40)))
        y = tuple(rng.choice("abce") for _ in range(rng.randrange(1, 40)))
        assert similarity._bound(x, y) >= similarity._ratio(x, y) - 1e-15
