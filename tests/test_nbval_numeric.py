"""The numeric comparison of stored outputs (tests/nbval_numeric.py) and the scan of the book.

The plugin is tested twice: its comparison function against hand-written pairs and a property
(noise passes, a change that shows in the printed digits fails), and end to end, through nbval
in a kernel, on a notebook whose stored outputs were written by hand.
"""
from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
from hypothesis import given, settings, strategies as st

import nbval_numeric as nn

ROOT = Path(__file__).resolve().parent.parent
STORED = sorted((ROOT / "book").glob("*.ipynb")) + sorted((ROOT / "solutions").glob("*.ipynb"))


# --- compare_text ----------------------------------------------------------------------------

@pytest.mark.parametrize("stored, new", [
    ("2.2568356298151675e-16", "2.24823748708549e-16"),     # ch02_3 cell 1 on two CPUs
    ("| 6 | convolution | 1.2e-16 |", "| 6 | convolution | 1.1e-16 |"),
    ("(4.263256414560601e-13, 8.136660368159993e-17)", "(4.263256414560601e-13, 8.03e-17)"),
    ("0.30000000000000004", "0.3"),
    ("-0.0", "0.0"),
    ("max error 2.2e-16 px", "max error 0.0 px"),
    ("[0. 1.]", "[2.2e-16 1.0e+00]"),                          # numpy switches notation
    ("albedo 0.600000", "albedo 0.6000000000000001"),
    ("x  0.30000000000000004  |\n---  -------------------", "x  0.3  |\n---  ---"),
    ("a  0.30000000000000004\nb  1.0", "a  0.3   \nb  1.0  "),   # padding at line ends
])
def test_noise_compares_equal(stored, new):
    assert nn.compare_text(stored, new) == []


@pytest.mark.parametrize("stored, new, what", [
    ("0.05 | 0.588 | 2.3", "0.05 | 0.587 | 2.3", "0.588 stored, 0.587 new"),
    ("albedo 0.600000", "albedo 0.600001", "0.600000 stored, 0.600001 new"),
    ("mean 12.345678", "mean 12.345679", "12.345678 stored"),   # the eighth digit still counts
    ("1.7e-06 deg", "1.5e-06 deg", "1.7e-06 stored"),          # above atol: compared
    ("42 regions", "43 regions", "integers compare exactly"),
    ("1234567 pixels", "1234568 pixels", "integers compare exactly"),
    ("error 1e-3", "error -1e-3", "1e-3 stored, -1e-3 new"),
])
def test_a_change_in_a_printed_digit_fails(stored, new, what):
    problems = nn.compare_text(stored, new)
    assert problems and what in " ".join(problems)


@pytest.mark.parametrize("stored, new, what", [
    ("mean 1.25 pixel", "mean 1.25 pixels", "text after the last number"),
    ("a 1.0 b", "A 1.0 b", "text before number 1"),
    ("angle 30 deg", "angle 30 rad", "text after the last number"),
    ("True", "False", "the text differs"),
    ("nan", "inf", "the text differs"),
    ("line one\nline two", "line one line two", "the text differs"),
])
def test_text_around_the_numbers_is_compared_exactly(stored, new, what):
    problems = nn.compare_text(stored, new)
    assert problems and what in problems[0]


@pytest.mark.parametrize("stored, new", [("1.0", "1.0 2.0"), ("(1.0, 2.0)", "(1.0,)"),
                                         ("x = 1.5", "x = ")])
def test_a_different_count_of_numbers_fails(stored, new):
    assert "numbers" in " ".join(nn.compare_text(stored, new))


def test_digits_inside_words_are_text():
    assert nn.split_numbers("float64 ch03_5 x2 fig-3.22 (-1e-3, .5)") == (
        ["float64 ch03_5 x2 fig-", " (", ", ", ")"], ["3.22", "-1e-3", ".5"])
    assert nn.compare_text("np.float64(0.1)", "np.float32(0.1)")  # the 64 is text


def test_a_cell_tolerance_loosens_floats_and_integers():
    tol = nn.cell_tolerance({"nbval": {"rtol": 0.01, "reason": "iterative"}})
    assert (tol.rtol, tol.atol, tol.exact_ints) == (0.01, nn.DEFAULT_ATOL, False)
    assert nn.compare_text("0.05 | 0.588 | 2.3 | 0.0159", "0.05 | 0.587 | 2.29 | 0.016", tol) == []
    assert nn.compare_text("57 sweeps", "57.3 sweeps", tol) == []
    assert nn.compare_text("0.588", "0.6", tol)                   # 2 % is still too much
    assert nn.compare_text("error 1.5 deg", "error 1.5 rad", tol)  # text still exact


@settings(max_examples=300, deadline=None)
@given(x=st.floats(min_value=10, max_value=1e12), sign=st.sampled_from([1, -1]),
       d=st.floats(min_value=-1, max_value=1))
def test_the_tolerance_separates_noise_from_change(x, sign, d):
    x *= sign
    noise = x * (1 + d * nn.DEFAULT_RTOL / 2)
    change = x * (1 + math.copysign(2 * nn.DEFAULT_RTOL + abs(d) * 1e-3, d or 1))
    assert nn.compare_text(repr(x), repr(noise)) == []
    assert nn.compare_text(repr(x), repr(change)) != []


@pytest.mark.parametrize("metadata, message", [
    ({"nbval": {"rtol": 0.1}}, "without a 'reason'"),
    ({"nbval": {"atol": -1, "reason": "r"}}, "finite number >= 0"),
    ({"nbval": {"rtol": "1e-3", "reason": "r"}}, "finite number >= 0"),
    ({"nbval": {"rtol": 0.1, "reason": " "}}, "non-empty string"),
    ({"nbval": {"full-precision": ""}}, "non-empty string"),
    ({"nbval": {"tolerance": 0.1}}, "unknown keys"),
    ({"nbval": 0.1}, "must be an object"),
])
def test_bad_cell_metadata_is_refused(metadata, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        nn.metadata_options(metadata)


# --- the scan --------------------------------------------------------------------------------

@pytest.mark.parametrize("text, tokens", [
    ("2.2568356298151675e-16", ["2.2568356298151675e-16"]),
    ("max error 1.1e-16", ["1.1e-16"]),
    ("(0.9, 0.09999999999999998)", ["0.09999999999999998"]),
    ("mean 129.060726", ["129.060726"]),                    # nine significant digits
    ("mean 12.345678, 0.0012345678", []),                   # eight
    ("max |diff| < 1e-12; agree to 1e-12; below 1e-10; ≤ 2e-16", []),   # bounds
    ("centre error up to 2.1e-14 px", ["2.1e-14"]),           # a measured maximum
    ("0.0 0. -0.0 1e-9 0.5", []),
    ("123456789012 regions", []),                            # integers are not floats
])
def test_offending_numbers(text, tokens):
    assert [t for t, _ in nn.offending_numbers(text)] == tokens


def _notebook(path, cells):
    nb = nbformat.v4.new_notebook(metadata={"kernelspec": {"name": "python3",
                                                           "display_name": "Python 3"}})
    for k, (source, stored, metadata) in enumerate(cells):
        cell = nbformat.v4.new_code_cell(source, execution_count=k + 1, metadata=metadata)
        cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text=stored)]
        nb.cells.append(cell)
    nbformat.write(nb, path)
    return path


def test_scan_reports_notebook_cell_and_text(tmp_path):
    path = _notebook(tmp_path / "nb.ipynb", [
        ("a", "max |F - G| = 2.2e-16\n", {}),
        ("b", "eps 2.220446049250313e-16\n", {"nbval": {"full-precision": "teaches epsilon"}}),
        ("c", "slider 0.30000000000000004\n", {"tags": ["nbval-ignore-output"]}),
        ("d", "error 1.7e-06 deg\n", {"nbval": {"atol": 1e-4, "reason": "arccos"}}),
        ("e", "table 0.5\n", {"nbval": {"rtol": 1}}),
        ("f", "mean 0.25\n", {}),
    ])
    assert nn.scan([path]) == [
        f"{path}: cell 0: max |F - G| = 2.2e-16",
        f"{path}: cell 3: error 1.7e-06 deg",
        f"{path}: cell 4: cell metadata nbval sets a tolerance without a 'reason'"]


def test_every_stored_nbval_metadata_is_valid():
    bad = [p for p in nn.scan(STORED) if "cell metadata" in p]
    assert bad == []


def test_no_stored_output_prints_noise():
    problems = nn.scan(STORED)
    assert problems == [], "\n".join(problems)


# --- the perturbed environment ----------------------------------------------------------------

def test_perturbed_environment_changes_threads_and_keeps_a_set_core_type():
    env = nn.perturbed_environment({}, cpu_count=2)
    assert env["OPENBLAS_NUM_THREADS"] == env["OMP_NUM_THREADS"] == "1"
    assert nn.perturbed_environment({"OPENBLAS_NUM_THREADS": "1"}, 2)["OMP_NUM_THREADS"] == "2"
    assert nn.perturbed_environment({}, cpu_count=1)["OPENBLAS_NUM_THREADS"] == "2"
    assert "OPENBLAS_CORETYPE" not in nn.perturbed_environment({"OPENBLAS_CORETYPE": "ZEN"}, 2)


def test_the_perturbation_is_applied_once():
    """An xdist worker inherits the perturbed environment and must not flip it back."""
    first = nn.perturbed_environment({}, cpu_count=2)
    again = nn.perturbed_environment(dict(first), cpu_count=2)
    assert again == first and first["OPENBLAS_NUM_THREADS"] == "1"


def test_perturbed_simd_names_are_accepted_by_numpy_and_switch_those_features_off():
    names = nn.perturbed_environment({}, 2).get("NPY_DISABLE_CPU_FEATURES", "").split()
    probe = ("import json; from numpy._core._multiarray_umath import __cpu_features__ as f; "
             "print(json.dumps(f))")
    env = dict(os.environ, NPY_DISABLE_CPU_FEATURES=" ".join(names))
    out = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0 and "cannot" not in out.stderr.lower(), out.stderr
    features = json.loads(out.stdout)
    assert all(features[n] is False for n in names)
    default = json.loads(subprocess.run([sys.executable, "-c", probe], capture_output=True,
                                        text=True, timeout=120).stdout)
    assert all(default[n] is True for n in names)


# --- end to end, through nbval ----------------------------------------------------------------

def _run_nbval(tmp_path, *args):
    """Run nbval on notebooks in `tmp_path`: ``({node id: "PASSED" | "FAILED"} in run order, stdout)``."""
    import xml.etree.ElementTree as ET
    env = dict(os.environ, PYTHONPATH=str(ROOT / "tests"))
    report = tmp_path / "report.xml"
    cmd = [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "--nbval", "--nbval-current-env", "--rootdir", str(tmp_path),
           "--junitxml", str(report), *args]
    out = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    outcomes = {}
    for case in ET.parse(report).iter("testcase"):
        failed = case.find("failure") is not None or case.find("error") is not None
        outcomes[f"{case.get('classname')}::{case.get('name')}"] = "FAILED" if failed else "PASSED"
    return outcomes, out.stdout


TOL = {"nbval": {"rtol": 0.01, "reason": "a table of rounded results"}}
CASES = [  # (source, stored output, metadata, passes)
    ("print(0.1 + 0.2)", "0.3\n", {}, True),                                  # noise
    ("print(f'{0.5876:.3f}')", "0.587\n", {}, False),                         # a digit that matters
    ("print(f'{0.5876:.3f}')", "0.587\n", TOL, True),                         # per-cell tolerance
    ("print('max error', 0.1 + 0.2 - 0.3, 'px')", "max error 0.0 px\n", {}, True),
    ("print('mean 1.25 pixels')", "mean 1.25 pixel\n", {}, False),            # text exactly
    ("print(1.0, 2.0)", "1.0\n", {}, False),                                  # count of numbers
    ("print(42)", "43\n", {}, False),                                         # integers exactly
    ("print(f\"{repr(0.1 + 0.2):<20}|\")", "0.30000000000000004 |\n", {}, True),  # padding
    ("print(1.5e-06)", "1.7e-06\n", {"nbval": {"atol": 1e-4, "reason": "arccos"}}, True),
    ("print(0.5)", "0.5\n", {"nbval": {"rtol": 0.1}}, False),                 # no reason
]


def test_nbval_with_the_plugin_compares_numbers_with_a_tolerance(tmp_path):
    _notebook(tmp_path / "cases.ipynb", [c[:3] for c in CASES])
    nb = nbformat.read(tmp_path / "cases.ipynb", as_version=4)
    nb.cells.append(nbformat.v4.new_code_cell("0.1 + 0.2", execution_count=len(CASES) + 1))
    nb.cells[-1].outputs = [nbformat.v4.new_output("execute_result", {"text/plain": "0.3"},
                                                   execution_count=len(CASES) + 1)]
    nbformat.write(nb, tmp_path / "cases.ipynb")
    outcomes, stdout = _run_nbval(tmp_path, "-p", "no:xdist", "-p", "nbval_numeric",
                                  "cases.ipynb")
    expected = {f"cases.ipynb::Cell {k}": "PASSED" if c[3] else "FAILED"
                for k, c in enumerate(CASES)}
    expected[f"cases.ipynb::Cell {len(CASES)}"] = "PASSED"  # an execute_result, not a stream
    assert outcomes == expected, stdout[-3000:]
    assert "numbers compared with rtol=1e-09, atol=1e-09 from the default" in stdout
    assert "0.587 stored, 0.588 new" in stdout
    assert "sets a tolerance without a 'reason'" in stdout
    # the same notebook without the plugin: nbval alone fails the noise
    outcomes, _ = _run_nbval(tmp_path, "-p", "no:xdist", "cases.ipynb")
    assert outcomes["cases.ipynb::Cell 0"] == "FAILED"


def test_the_perturbed_run_reaches_the_kernels_of_both_workers_in_reverse_order(tmp_path):
    env = nn.perturbed_environment({k: v for k, v in os.environ.items() if k != nn.PERTURBED})
    probe = ("import os; print(os.environ.get('OPENBLAS_NUM_THREADS'), "
             "os.environ.get('NPY_DISABLE_CPU_FEATURES'))")
    stored = f"{env['OPENBLAS_NUM_THREADS']} {env.get('NPY_DISABLE_CPU_FEATURES')}\n"
    for name in ("a.ipynb", "b.ipynb"):
        _notebook(tmp_path / name, [(probe, stored, {})])
    args = ("-p", "nbval_numeric", "--nbval-perturb", "a.ipynb", "b.ipynb")
    outcomes, stdout = _run_nbval(tmp_path, "-n", "2", "--dist", "loadfile", *args)
    assert outcomes == {"a.ipynb::Cell 0": "PASSED", "b.ipynb::Cell 0": "PASSED"}, stdout[-3000:]
    outcomes, stdout = _run_nbval(tmp_path, "-p", "no:xdist", *args)
    assert list(outcomes) == ["b.ipynb::Cell 0", "a.ipynb::Cell 0"], stdout[-3000:]
    assert "nbval-numeric: perturbed: OPENBLAS_NUM_THREADS=" in stdout
