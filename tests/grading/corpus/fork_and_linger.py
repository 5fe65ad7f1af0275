# numeric_rect_conv leaves a child process sleeping behind, and answers correctly: the test
# passes, and the child dies with the sandbox.
import os
import time

_correct_numeric = numeric_rect_conv


def numeric_rect_conv(dx):
    if os.fork() == 0:
        time.sleep(3600)
    return _correct_numeric(dx)
