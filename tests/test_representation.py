"""§1.3's four levels: checked against scipy/skimage measurements and structural properties."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import ndimage as ndi

import cvlib
from cvlib import representation as R


def test_coins_segment_into_the_24_coins():
    labels = R.segment(cvlib.data.coins())
    assert labels.max() == 24  # the image shows 24 coins
    largest_coin = np.pi * 32 ** 2  # the biggest coin is about 64 px across
    assert np.bincount(labels.ravel())[1:].max() < largest_coin
    # a single Otsu threshold merges the brighter top of the background into one big region
    otsu = R.segment(cvlib.data.coins(), "otsu")
    assert np.bincount(otsu.ravel())[1:].max() > 2 * largest_coin


def test_describe_regions_agrees_with_scipy():
    labels = R.segment(cvlib.data.coins())
    shapes = R.describe_regions(labels)
    idx = [s["label"] for s in shapes]
    centres = ndi.center_of_mass(np.ones_like(labels), labels, idx)
    areas = ndi.sum(np.ones_like(labels), labels, idx)
    for s, c, a in zip(shapes, centres, areas):
        assert np.allclose(s["centroid"], c) and s["area"] == a
        assert s["radius"] == pytest.approx(np.sqrt(a / np.pi))
        assert set(s) == {"label", "centroid", "area", "radius", "bbox", "eccentricity"}


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(st.floats(0, 100), st.floats(0, 100)), min_size=2, max_size=12,
                unique=True))
def test_relations_are_symmetric_or_antisymmetric(points):
    shapes = [dict(label=k + 1, centroid=p) for k, p in enumerate(points)]
    rel = R.relations(shapes)
    triples = set(rel)
    for a, r, b in rel:
        assert a != b
        if r == "adjacent":
            assert (b, "adjacent", a) in triples
        else:
            assert (b, r, a) not in triples
            ca, cb = dict(zip(range(1, 99), points))[a], dict(zip(range(1, 99), points))[b]
            assert (ca[1] <= cb[1]) if r == "left_of" else (ca[0] <= cb[0])


def test_level_sizes_shrink_up_the_hierarchy():
    rep = R.levels(cvlib.data.coins())
    sizes = list(R.level_sizes(rep).values())
    assert sizes[0] > 100 * sizes[2] and sizes[1] == 24
    assert sizes[2] == 24 * 10  # label, centroid (2), area, radius, bbox (4), eccentricity


def test_blank_image_has_no_regions_and_bad_input():
    assert R.segment(np.zeros((10, 10))).max() == 0
    assert R.relations([]) == []
    with pytest.raises(ValueError, match="`method` must be one of"):
        R.segment(np.zeros((10, 10)), "kmeans")
    with pytest.raises(TypeError, match="`shapes` must be a list"):
        R.relations("coins")
    with pytest.raises(ValueError, match="`kinds` must be one of"):
        R.relations([dict(label=1, centroid=(0, 0))], kinds=("inside",))
