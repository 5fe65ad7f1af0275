# Ordinary exceptions: reported with their type, message and line.
def disparity(z, f, d):
    raise ValueError("z must be negative")


def rect_conv(x):
    return 1 / 0
