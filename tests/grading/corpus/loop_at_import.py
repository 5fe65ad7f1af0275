# An endless loop at import: every test fails with an import time-out, after ONE time-out.
while True:
    pass
