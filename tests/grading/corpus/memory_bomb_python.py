# rect_conv_limits grows a Python list until memory runs out.
def rect_conv_limits(x):
    hoard = []
    while True:
        hoard.append(bytearray(10 ** 7))
