# rect_conv sleeps for an hour: a wall-clock time-out (it uses no CPU).
import time


def rect_conv(x):
    time.sleep(3600)
