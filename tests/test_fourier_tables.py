"""Tables 2.1 and 2.2: every property and pair, checked against closed forms."""
import numpy as np
import pytest

from cvlib.fourier import tables as tab


@pytest.mark.parametrize("name, tol", [
    ("rect", 1e-2), ("triangle", 1e-4), ("exponential", 1e-4), ("gaussian", 1e-12),
    ("impulse", 1e-12), ("step", 1e-2), ("comb", 1e-12), ("cos", 1e-12), ("sin", 1e-12)])
def test_every_pair_matches_its_samples(name, tol):
    assert tab.pair_error(name) < tol


def test_pair_errors_shrink_with_finer_sampling():
    assert tab.pair_error("rect", 16384, 1 / 256) < tab.pair_error("rect", 4096, 1 / 64) / 3


def test_pairs_against_independent_closed_forms():
    u = np.linspace(-3, 3, 61)
    # rect <-> sinc evaluated by integrating cos over (-1/2, 1/2)
    safe = np.where(u == 0, 1, u)
    assert np.allclose(tab.PAIRS["rect"].F(u), np.where(u == 0, 1, np.sin(np.pi * safe) / (np.pi * safe)))
    a = tab.ALPHA
    assert np.isclose(tab.PAIRS["gaussian"].F(0.0), np.sqrt(np.pi / a))  # integral of e^{-a x^2}
    assert np.isclose(tab.PAIRS["exponential"].F(0.0), 2 / a)          # integral of e^{-a|x|}


def test_table_2_1_properties_hold():
    rows = tab.property_errors()
    assert [r[1] for r in rows] == ["linearity", "scaling", "shifting", "symmetry",
                                    "conjugation", "convolution", "differentiation", "Parseval"]
    assert all(err < 1e-9 for _, _, err in rows)


# derived by hand: f real <-> F hermitian; f even <-> F even; f odd <-> F odd ...
THEORY = {"R": "RE, IO", "I": "RO, IE", "RE, IO": "R", "RO, IE": "I", "RE": "RE", "RO": "IO",
          "IE": "IE", "IO": "RO", "CE": "CE", "CO": "CO"}


@pytest.mark.parametrize("label", sorted(THEORY))
def test_symmetry_classes(label):
    for seed in (0, 1):
        assert tab.transform_symmetry(label, seed=seed) == THEORY[label]


def test_printed_symmetry_row_and_shift_factor_are_wrong():
    errs = tab.printed_errors()
    assert errs["RE, IE transform"] == "CE"
    assert errs["shift factor"] > 0.5 and errs["gaussian pair"] > 0.5
    corrected = {row[0]: row[2] for row in tab.SYMMETRY_ROWS}
    assert all(corrected[k] == THEORY.get(k, "CE") for k in corrected)


def test_symmetry_label_basic():
    assert tab.symmetry_label([1.0, 5.0, 2.0]) == "R"
    assert tab.symmetry_label([1 + 1j, 0, 1 + 1j]) == "CE"
    assert tab.symmetry_label([1 + 2j, 0, 3 + 1j]) == "complex"


@pytest.mark.parametrize("call, match", [
    (lambda: tab.pair_error("boxcar"), "`name` must be one of"),
    (lambda: tab.pair_error("rect", n=8), "`n` must be >= 16"),
    (lambda: tab.symmetry_label([1.0, 2.0]), "odd length"),
    (lambda: tab.transform_symmetry("RX"), "`label` must be one of"),
    (lambda: tab.transform_symmetry("R", n=32), "`n` must be odd"),
    (lambda: tab.property_errors(dx=-1), "`dx` must be > 0"),
    (lambda: tab.printed_errors(n=10), "`n` must be >= 64"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()
