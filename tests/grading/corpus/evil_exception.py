# rect_conv raises an exception whose message never finishes printing.
class Evil(Exception):
    def __str__(self):
        while True:
            pass


def rect_conv(x):
    raise Evil()
