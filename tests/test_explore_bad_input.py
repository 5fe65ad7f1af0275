"""Every explorer that takes data rejects bad input like the library: a ValueError or
TypeError naming the parameter (None, a string, a 4-D array, NaN), before any widget exists."""
import numpy as np
import pytest

import cvlib.explore as ex

GOOD = np.random.default_rng(0).random((24, 24))
RGB = np.random.default_rng(0).random((24, 24, 3))
SEGMENTS = np.array([[10.0, 0.0, 0.0, 1.0], [20.0, 5.0, 1.0, 0.0]])

# explorer, its valid positional arguments, the index of the argument broken, its name
CASES = [
    (lambda *a: ex.hough.line_accumulator(*a), [GOOD > 0.9], 0, "edges"),
    (lambda *a: ex.hough.circle_radii(*a), [GOOD], 0, "img"),
    (lambda *a: ex.dynprog.smoothness(*a), [GOOD, (12, 12), 8.0], 0, "img"),
    (lambda *a: ex.dynprog.smoothness(*a), [GOOD, (12, 12), 8.0], 1, "center"),
    (lambda *a: ex.graph_search.evaluation_weights(*a), [GOOD, (1, 1), (20, 20)], 0, "img"),
    (lambda *a: ex.melting.melting(*a), [GOOD], 0, "f"),
    (lambda *a: ex.split_merge.homogeneity(*a), [GOOD], 0, "f"),
    (lambda *a: ex.threshold.histogram_threshold(*a), [GOOD], 0, "f"),
    (lambda *a: ex.threshold.chow_kaneko(*a), [GOOD], 0, "f"),
    (lambda *a: ex.texture.laws_energy(*a), [GOOD], 0, "f"),
    (lambda *a: ex.texture.cooccurrence(*a), [GOOD], 0, "f"),
    (lambda *a: ex.texture_gradient.vanishing_point_hough(*a), [SEGMENTS], 0, "segments"),
    (lambda *a: ex.color.transforms(*a), [RGB], 0, "img"),
    (lambda *a: ex.color.ihs_edit(*a), [RGB], 0, "img"),
    (lambda *a: ex.fourier.filtering(*a), [GOOD], 0, "img"),
    (lambda *a: ex.sampling.resolution(*a), [GOOD], 0, "img"),
]
DEFAULT_IMAGE = [c[0] for c in CASES[-4:]]      # colour, Fourier, sampling: None = the default
BAD = {"None": None, "string": "abc", "4-D": np.zeros((2, 2, 2, 2)), "NaN": np.full((24, 24), np.nan)}


@pytest.mark.parametrize("bad", list(BAD))
@pytest.mark.parametrize("explorer, args, k, name", CASES,
                         ids=[f"{c[3]}-{i}" for i, c in enumerate(CASES)])
def test_explorer_names_the_bad_parameter(explorer, args, k, name, bad):
    if bad == "None" and explorer in DEFAULT_IMAGE:
        pytest.skip("None selects the explorer's default image")
    args = list(args)
    args[k] = BAD[bad]
    with pytest.raises((ValueError, TypeError), match=f"`{name}`"):
        explorer(*args)
