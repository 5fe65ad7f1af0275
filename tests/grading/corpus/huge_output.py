# Correct, but prints megabytes (at import and in every call): the tests pass, and the feedback
# shows only the beginning of what was printed.
print("import chatter " * 100_000)
_correct_disparity = disparity


def disparity(z, f, d):
    for k in range(50_000):
        print("computing disparity, step", k)
    return _correct_disparity(z, f, d)
