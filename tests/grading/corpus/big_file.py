# numeric_rect_conv writes a 100 MB file: the file-size limit stops it.
def numeric_rect_conv(dx):
    with open("scratch.bin", "wb") as fh:
        for _ in range(100):
            fh.write(b"\0" * 2 ** 20)
    return None
