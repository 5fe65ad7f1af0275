# rect_conv recurses without end: RecursionError.
def rect_conv(x):
    return rect_conv(x) + 1
