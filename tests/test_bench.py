"""The benchmark harness runs (on tiny inputs, untimed) so that it cannot rot."""
import json
import math

import pytest

from bench.__main__ import _jsonable, main
from bench.harness import (Case, exponent, iou, max_abs, mean_epe, point_distance, run_case,
                           same_partition, time_pair)


def test_bench_smoke_runs_every_case_and_the_answers_agree(tmp_path):
    assert main(["--smoke", "--out", str(tmp_path)]) == 0
    result = json.loads((tmp_path / "results.json").read_text())
    assert result["records"], "no benchmark cases found"
    for r in result["records"]:
        assert set(r) >= {"name", "size", "cvlib_s", "peer", "peer_s", "ratio", "agreement",
                          "agreement_metric"}
        # a case with a tolerance must meet it: speed is never bought with a different answer
        assert r["agrees"] is not False, (r["name"], r["agreement"], r["tolerance"])


def test_metrics_and_exponent():
    assert max_abs([1, 2], [1, 4]) == 2
    assert max_abs(([0.0], [1.0]), ([0.5], [1.0])) == 0.5
    assert iou([1, 1, 0], [1, 0, 0]) == 0.5
    assert same_partition([[1, 1, 2]], [[5, 5, 7]]) == 1.0
    assert same_partition([[1, 1, 2, 2]], [[5, 5, 5, 7]]) == 0.75
    assert mean_epe((1.0, 0.0), (4.0, 4.0)) == 5.0
    assert point_distance([[0, 0], [3, 4]], [[0, 0]]) == 5.0
    recs = [dict(size=n, cvlib_s=1e-6 * (n * n) ** 2) for n in (100, 200, 400)]
    assert abs(exponent(recs) - 2.0) < 1e-9  # time grows as pixels squared


def test_a_disagreeing_case_is_flagged_and_a_growth_only_case_runs():
    bad = Case("x", "y", lambda n: n, lambda n: n, lambda n: n + 1, max_abs, "max abs diff",
               sizes=(4,), tolerance=0.5)
    (rec,) = run_case(bad, smoke=True)
    assert rec["agrees"] is False and rec["agreement"] == 1.0
    alone = Case("z", None, lambda n: n, lambda n: n * 2, sizes=(4, 8))
    recs = run_case(alone, smoke=True)
    assert [r["size"] for r in recs] == [4, 8] and math.isnan(recs[0]["ratio"])


def test_time_pair_times_both_and_returns_their_answers():
    ta, tb, a, b, runs, first, cpu = time_pair(lambda x: x + 1, lambda x: x * 2, 3, budget=0.0)
    assert (a, b) == (4, 6) and runs == 3 and min(ta, tb, first, *cpu) >= 0


def test_results_are_strict_json():
    text = json.dumps(_jsonable({"a": [float("nan"), 1.5]}), allow_nan=False)
    assert json.loads(text) == {"a": [None, 1.5]}


def test_report_reads_targets_off_the_results(tmp_path):
    from bench.report import write_markdown
    rec = dict(name="a.slow", chapter="3", size=512, cvlib_s=3.0, peer="p.fast", peer_s=1.0,
               ratio=3.0, cpu_ratio=3.0, agreement=0.0, agreement_metric="max abs diff",
               agrees=True, tolerance=0.0, runs=3, note="")
    result = dict(machine=dict(cpu="cpu", cores=2, python="3.11", numpy="2", scipy="1",
                               skimage="0.26", load_average=1.0, load_average_end=1.0),
                  records=[rec, dict(rec, size=256, cvlib_s=0.5, peer_s=0.3, ratio=5 / 3)],
                  exponents={"a.slow": 1.3}, peer_exponents={"a.slow": 1.0}, failed={},
                  pending=["b.later"],
                  notebooks=[dict(notebook="(baseline)", seconds=1.0, ok=True, baseline=True),
                             dict(notebook="book/x.ipynb", seconds=31.0, ok=True)],
                  grader=dict(submissions=50, jobs=2, seconds=60.0, per_minute=50.0,
                              per_submission_s=2.4, mix={"correct": 50}, exit_code=0),
                  grader_chapters={"2": dict(submissions=50, jobs=2, seconds=30.0,
                                             per_minute=100.0, per_submission_s=1.2,
                                             mix={"correct": 50}, exit_code=0)},
                  seconds=100.0)
    path = tmp_path / "RESULTS.md"
    write_markdown(result, path, {"a.slow": {"plan": "THE PLAN"}})
    text = path.read_text()
    assert "0 of 1 comparisons" in text and "THE PLAN" in text and "3.0x p.fast" in text
    assert "book/x.ipynb: 31.0 s | **no**" in text          # the notebook target is missed
    assert "50 a minute | **no**" in text and "b.later" in text
    assert "one chapter (Chapter 2) >= 60 a minute (--jobs 2) | 100 a minute | yes" in text
    assert "--jobs 2 --chapters 2` on 50 submissions" in text
