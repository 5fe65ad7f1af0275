# rect_conv is missing (deleted, or renamed).
del rect_conv
