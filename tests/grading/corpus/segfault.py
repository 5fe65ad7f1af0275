# numeric_rect_conv dereferences a null pointer: the worker crashes with SIGSEGV.
import ctypes


def numeric_rect_conv(dx):
    return ctypes.string_at(0)
