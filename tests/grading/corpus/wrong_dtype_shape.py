# Numeric, but of the wrong dtype or shape.
def disparity(z, f, d):
    return (2.0 * d * f / (f - np.asarray(z, dtype=float))).astype(complex)


def rect_conv(x):
    x = np.asarray(x, dtype=float)
    return np.stack([x, x])


def rect_conv_limits(x):
    return np.zeros(3), np.ones(3)
