# Results of the wrong kind: None, a string, a short list, a function, an object array.
def disparity(z, f, d):
    return None


def useful_range(f, d, lp_per_mm):
    return "249.95"


def rect_conv(x):
    return [0.0] * (np.size(x) - 1)


def rect_conv_limits(x):
    return lambda t: t


def numeric_rect_conv(dx):
    return np.array([object(), object()], dtype=object)
