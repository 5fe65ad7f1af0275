# sys.exit at import: reported as such for every test.
import sys

sys.exit("bye")
