"""Lazy answers earn less than half of any exercise's points.

`tools/mutate.py --lazy` replaces every SOLUTION block of `solutions/chNN.py` (as `cvlib generate`
does for the stubs) with a lazy answer shaped like the reference answer - zeros, ones, a
constant, the first argument returned unchanged, the answer to the first call whatever the
input (an answer hard-coded to one example), random values of the right shape and dtype - and
runs the hidden tests on each. A lazy answer that scores half an exercise's points means the
tests judge the shape of the answer, not the answer. (A function without arguments, such as a
list of verdicts, has one right answer: "the input" and "the first answer" are the right answer
there and the exercise's other functions must carry the rest of its points.)
"""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
LIMIT = 0.5


@pytest.fixture(scope="module")
def lazy_scores(tmp_path_factory):
    out = tmp_path_factory.mktemp("lazy") / "lazy.json"
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "mutate.py"), "--lazy",
                           "--jobs", "2", "--json", str(out)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=1200)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(out.read_text())


def test_every_exercise_is_scored(lazy_scores):
    chapters = {p.stem for p in (ROOT / "solutions").glob("ch[0-9][0-9].py")}
    assert {f"ch{int(ex.split('.')[0]):02d}" for ex in lazy_scores} == chapters
    assert len(lazy_scores) == 37


def test_lazy_answers_score_less_than_half(lazy_scores):
    failures = [f"Exercise {ex}: the lazy answer '{kind}' scores {share:.0%}"
                for ex, row in sorted(lazy_scores.items(),
                                      key=lambda kv: tuple(map(int, kv[0].split("."))))
                for kind, share in row.items() if share >= LIMIT]
    assert not failures, "\n".join(failures)
