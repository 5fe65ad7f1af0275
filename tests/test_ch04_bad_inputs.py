"""Bad input to the remaining Chapter 4 functions raises errors that name the parameter."""
import numpy as np
import pytest

import cvlib
from cvlib import dynprog as dp, graph_search as gs
from cvlib.data import cells, chest, shapes

S = np.ones((5, 5))


@pytest.mark.parametrize("call, exc, match", [
    (lambda: gs.arc_allowed(S, np.ones((5, 4)), (1, 1), (2, 1), 0.5), ValueError, "same shape"),
    (lambda: gs.arc_allowed(S, S, (1, 1), (9, 1), 0.5), ValueError, "`j` must be a pixel"),
    (lambda: gs.arc_allowed(S, S, (1, 1.5), (2, 1), 0.5), TypeError, "`i\\[1\\]`"),
    (lambda: gs.gradient_graph(S, S, T="x"), TypeError, "`T`"),
    (lambda: gs.negative_cost_search(None, 0, 1), TypeError, "`successors`"),
    (lambda: gs.polar_boundary(S, (2, 2), 2, method="mean"), ValueError, "`method`"),
    (lambda: gs.polar_boundary(S, (2, 2), 2, polarity="up"), ValueError, "`polarity`"),
    (lambda: gs.streak_direction([[0, 0]]), ValueError, "at least 2"),
    (lambda: gs.suppress_parallel([], np.ones(3)), ValueError, "`s` must be 2-D"),
    (lambda: gs.suppress_parallel([], S, parallel_dist=0), ValueError, "`parallel_dist`"),
    (lambda: gs.prime_streaks([], S, min_len=0), ValueError, "`min_len`"),
    (lambda: gs.split_at_corners([[0, 0], [1, 1]], tol=0), ValueError, "`tol`"),
    (lambda: gs.fit_segments([np.zeros((5, 3))]), ValueError, "`points` must have shape"),
    (lambda: dp.interaction_graph("h1"), TypeError, "`factors`"),
    (lambda: dp.allowed_steps(S, "north"), ValueError, "`successors`"),
    (lambda: dp.allowed_steps(np.ones(3)), ValueError, "`phi` must be 2-D"),
    (lambda: dp.relation_angles([[[0, 0, 0]]]), ValueError, "`keypoints` must have shape"),
    (lambda: chest.chest_radiograph(shape=(16, 16)), ValueError, "`shape\\[0\\]` must be >= 32"),
    (lambda: chest.chest_radiograph(ribs=10), ValueError, "`ribs` must be <= 9"),
    (lambda: chest.tumour(background="lung"), ValueError, "`background`"),
    (lambda: chest.tumour(radius=-1), ValueError, "`radius`"),
    (lambda: shapes.polygon_mask((5, 5), [[0, 0], [1, 1]]), ValueError, "at least 3"),
    (lambda: shapes.blurred_disk(radius=0), ValueError, "`radius`"),
    (lambda: shapes.ellipse_scene(a=0), ValueError, "`a`"),
    (lambda: shapes.pond_scene(scale=0), ValueError, "`scale`"),
    (lambda: shapes.ght_shapes(sigma=-1), ValueError, "`sigma`"),
    (lambda: shapes.oblique_step(angle_deg="a"), TypeError, "`angle_deg`"),
    (lambda: cells.cells_scene(n=1), ValueError, "`n` must be >= 3"),
    (lambda: cells.blocks_world(shape=(10, 10)), ValueError, "`shape\\[0\\]` must be >= 64"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_small_blob_is_a_fresh_copy():
    a = shapes.small_blob()
    a[:] = False
    assert shapes.small_blob().sum() == 52
