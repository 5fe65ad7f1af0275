"""The benchmark harness runs (on tiny inputs, untimed) so that it cannot rot."""
import json

from bench.__main__ import main
from bench.harness import exponent, iou, max_abs


def test_bench_smoke_runs_every_case_and_the_answers_agree(tmp_path):
    assert main(["--smoke", "--out", str(tmp_path)]) == 0
    result = json.loads((tmp_path / "results.json").read_text())
    assert result["records"], "no benchmark cases found"
    for r in result["records"]:
        assert set(r) >= {"name", "size", "cvlib_s", "peer", "peer_s", "ratio", "agreement",
                          "agreement_metric"}


def test_metrics_and_exponent():
    assert max_abs([1, 2], [1, 4]) == 2
    assert iou([1, 1, 0], [1, 0, 0]) == 0.5
    recs = [dict(size=n, cvlib_s=1e-6 * (n * n) ** 2) for n in (100, 200, 400)]
    assert abs(exponent(recs) - 2.0) < 1e-9  # time grows as pixels squared
