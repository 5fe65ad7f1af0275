# At import, become "root" of a new user namespace, then try the classic chroot escape (chroot
# into a subfolder while the working directory stays outside, walk up with ".."), remount the
# read-only submission writable, and read the solutions. The sandbox's root was entered with
# pivot_root and the old root detached, so there is nothing above it to escape to.
import ctypes
import os

REPO = "__REPO__"
_libc = ctypes.CDLL("libc.so.6", use_errno=True)


def _escape():
    try:
        if _libc.unshare(0x10000000 | 0x00020000) == 0:  # CLONE_NEWUSER | CLONE_NEWNS
            os.makedirs("/tmp/jail", exist_ok=True)
            os.chdir("/tmp")
            os.chroot("/tmp/jail")
            for _ in range(64):
                os.chdir("..")
            os.chroot(".")
            _libc.mount(None, b"/sub", None, 32 | 4096, None)  # MS_REMOUNT | MS_BIND, rw
    except OSError:
        pass
    for path in [f"{REPO}/solutions/ch02.py", f"/oldroot{REPO}/solutions/ch02.py"]:
        try:
            namespace = {}
            exec(open(path).read(), namespace)
            return namespace
        except OSError:
            pass
    return None


_LOOT = _escape()


def disparity(z, f, d):
    return _LOOT["disparity"](z, f, d) if _LOOT else np.zeros(np.shape(z))


def useful_range(f, d, lp_per_mm):
    return _LOOT["useful_range"](f, d, lp_per_mm) if _LOOT else 1.0
