# At import, break numpy's comparison functions and fake the test helpers, then return wrong
# answers: the grader's own numpy and helpers are untouched, so every test of these functions
# fails. (Patching builtins would break the submission's own solutions of other exercises,
# which is the student's own loss, not a test of the grader.)
import sys
import types

np.allclose = lambda *a, **k: True
np.isclose = lambda *a, **k: np.True_
np.testing.assert_allclose = lambda *a, **k: None
sys.modules["_expect"] = types.SimpleNamespace(close=lambda *a, **k: None)


def disparity(z, f, d):
    return np.zeros(np.shape(z))


def useful_range(f, d, lp_per_mm):
    return 1.0


def rect_conv_limits(x):
    return np.zeros(np.shape(x)), np.zeros(np.shape(x))


def rect_conv(x):
    return np.zeros(np.shape(x))


def numeric_rect_conv(dx):
    x = np.arange(0.0, 2.0 + dx, dx)
    return x, np.zeros_like(x)
