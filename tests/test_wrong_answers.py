"""A few class-style answers of the corpus ``tools/wrong_answers/``, graded in ``make test``.

The whole corpus (every exercise, through the sandboxed grader) is ``make wrong-answers``, which
writes ``tests/exercises/WRONG_ANSWERS.md``. Here a handful of variants per chapter run through
the hidden tests in-process (``tools/wrong_answers.py --in-process``), and:

* every wrong answer loses points, with a message naming its kind where a diagnosis applies;
* every right answer written differently (numpy bools, a list for a pair, float32) keeps full
  marks and passes its self-check;
* no failure message prints an expected value or a scene parameter (item 5 of the hidden-tests
  issue): the numbers a test compared with (``close``/``equal``), what the reference solution
  returns for the same calls, and the parameters of the scenes built with ``cvlib.data`` are
  recorded while the tests run, and no message may show one - beyond generic sizes (integers up
  to 10, array sizes) and what the student knows anyway (the inputs of their functions and
  their own results).
"""
import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TOOL = ROOT / "tools" / "wrong_answers.py"

# A few variants per chapter: wrong answers with and without a diagnosis, and a right one.
SUBSET = {
    "02": ["2.1-negated", "2.5-rates-swapped", "2.7-limits-swapped", "2.3-no-sqrt",
           "2.4-np-false"],
    "03": ["3.3-ahead-behind", "3.6-fresnel-constant", "3.1-no-factor-4", "3.2-list"],
    "04": ["4.1-xy-swapped", "4.3-chain-only", "4.2-transposed", "4.1-list-path"],
    "05": ["5.2-merged-no-2", "5.5-at-least", "5.5-numpy-ints"],
    "06": ["6.6-outer-swapped", "6.3-one-symbol", "6.3-np-bool"],
}
IDS = [i for ids in SUBSET.values() for i in ids]


def _tool():
    spec = importlib.util.spec_from_file_location("wrong_answers_tool", TOOL)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module        # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def _run(tmp_path, *args):
    out = tmp_path / "out.json"
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    proc = subprocess.run([sys.executable, str(TOOL), "--in-process", "--ids", ",".join(IDS),
                           "--out", str(tmp_path / "table.md"), "--json", str(out), *args],
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(out.read_text())


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    rows = _run(tmp_path_factory.mktemp("wrong"), "--leaks")
    return {r["id"]: r for r in rows}


def test_the_subset_is_in_the_corpus(outcomes):
    assert sorted(outcomes) == sorted(IDS)


@pytest.mark.parametrize("vid", IDS)
def test_wrong_answers_lose_points_and_right_ones_keep_them(outcomes, vid):
    row = outcomes[vid]
    if row["correct"]:
        assert row["score"] == row["max_score"] > 0, (vid, row["hidden_messages"])
        assert not row["flagged"], (vid, row["check_text"])
    else:
        assert row["score"] < row["max_score"], f"{vid} keeps full marks"
        if row["diagnosis"]:
            assert row["hidden_named"], (vid, row["diagnosis"], row["hidden_messages"])


def test_self_checks_flag_most_of_the_subset(outcomes):
    wrong = [r for r in outcomes.values() if not r["correct"]]
    flagged = [r["id"] for r in wrong if r["flagged"]]
    assert len(flagged) >= 0.5 * len(wrong), flagged


@pytest.mark.parametrize("chapter", sorted(SUBSET))
def test_no_message_reveals_an_expected_value(outcomes, chapter):
    found = {vid: row["leaks"] for vid, row in outcomes.items()
             if row["leaks"] and vid.split(".")[0] == str(int(chapter))}
    assert not found, json.dumps(found, indent=1)[:3000]


# --- the leak detector itself -------------------------------------------------------------


def test_the_detector_finds_a_printed_expected_value():
    tool = _tool()
    secret, allowed = {0.7321, 14.0, 3.0}, {0.05, 250.0}
    assert tool.leaks("area: expected 0.732, got 0.05", secret, allowed) == ["0.732"]
    assert tool.leaks("the centre should be at row 14", secret, allowed) == ["14"]


def test_the_detector_ignores_generic_numbers_and_what_the_student_knows():
    tool = _tool()
    secret, allowed = {0.05, 3.0, 250.0, 1e-6}, {0.05, 250.0}
    for message in ["f(x, dx=0.05): 3 of 250 values (1%) are off; the largest error is of "
                    "order 1e-3 in absolute terms (rtol=1e-06)",
                    "Exercise 2.1, Eq. 2.9 (Fig. 2.3): 3 regions expected",
                    "a 250 x 250 image: your answer has 3 peaks"]:
        assert tool.leaks(message, secret, allowed) == [], message
