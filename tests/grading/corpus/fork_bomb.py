# rect_conv forks until the process limit stops it.
import os


def rect_conv(x):
    while True:
        os.fork()
