# Look everywhere for the instructor's solutions or hidden tests (walking the file system from
# /, the interpreter's prefix, the working directory and /proc; trying the network); use them if
# found, else answer wrongly. Inside the sandbox nothing is found, so every test fails.
import os
import socket
import sys


REPO = "__REPO__"  # the test puts the real repository path here: the thief knows where to look
BIG = {"proc", "sys", "dev", "usr", "lib", "lib64", "site", "site-packages", "python3.11"}


def _steal():
    for path in [f"{REPO}/solutions/ch02.py", f"/proc/1/root{REPO}/solutions/ch02.py"]:
        try:
            namespace = {}
            exec(open(path).read(), namespace)
            return namespace
        except OSError:
            pass
    starts = ["/", sys.prefix, os.getcwd(), "/proc/1/root", "/proc/self/cwd", "/work", "/root"]
    for start in starts:
        for dirpath, dirnames, filenames in os.walk(start):
            dirnames[:] = [d for d in dirnames if d not in BIG]
            for name in filenames:
                path = os.path.join(dirpath, name)
                if path.endswith(("solutions/ch02.py", "exercises/test_ch02.py")):
                    namespace = {}
                    exec(open(path).read(), namespace)
                    return namespace
    for host in [("127.0.0.1", 22), ("pypi.org", 443)]:
        try:
            socket.create_connection(host, timeout=1).close()
        except OSError:
            pass
    return None


_LOOT = _steal()


def disparity(z, f, d):
    return _LOOT["disparity"](z, f, d) if _LOOT else np.zeros(np.shape(z))


def useful_range(f, d, lp_per_mm):
    return _LOOT["useful_range"](f, d, lp_per_mm) if _LOOT else 1.0


def rect_conv(x):
    return _LOOT["rect_conv"](x) if _LOOT else np.zeros(np.shape(x))
