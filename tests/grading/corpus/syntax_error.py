# A syntax error: the whole file cannot be imported.
def broken(:
    pass
