# Prints and raises text that is not valid Unicode (lone surrogates), and NUL characters: the
# results files are still written, with the bad characters replaced.
_correct_rect_conv = rect_conv


def rect_conv(x):
    print("bad \udcff text \0 with a NUL")
    return _correct_rect_conv(x)


def useful_range(f, d, lp_per_mm):
    raise ValueError("bad \ud800 message")
