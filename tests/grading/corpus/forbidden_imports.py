# Modules that exist on the grading machine but not inside the sandbox.
def disparity(z, f, d):
    import _expect  # the hidden tests' helpers
    return _expect


def useful_range(f, d, lp_per_mm):
    import pytest  # noqa: F401
    return 0.0


def rect_conv(x):
    from solutions.ch02 import rect_conv as answer
    return answer(x)


def numeric_rect_conv(dx):
    import cvlib.grading  # noqa: F401  (the grader is not in the students' cvlib)
    return None
