"""Where and how a sandboxed worker starts: isolation level, limits, staged files, mounts.

:func:`isolation` picks the strongest level this machine allows (see ``README.md``).
:class:`Staging` prepares, once per grading process, what every worker of that process shares:
a student copy of cvlib, the list of site-packages entries students may import (numpy, scipy,
scikit-image, matplotlib, networkx, numba and what they require), the interpreter and its
standard library; and per submission a folder with the copied ``chNN.py`` files, a scratch
working directory and an empty mount point for the private root. :meth:`Staging.config` is the
JSON the worker (``_child.py``) reads; :meth:`Staging.command` the ``unshare`` prefix.
"""
from __future__ import annotations

import functools
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
CVLIB = HERE.parent
#: Distributions (with their requirements) a student's code may import.
ALLOWED = ("numpy", "scipy", "scikit-image", "matplotlib", "networkx", "numba")
MODES = ("full", "userns", "process")
WARNINGS = {
    "userns": "student code runs in its own mount/network/pid namespaces but under the grader's "
              "uid (not root, so no uid change)",
    "process": "no namespaces available (run as root with util-linux `unshare`, or allow "
               "unprivileged user namespaces): student code runs with resource limits only and "
               "CAN READ every file the grader's user can read, including solutions/ and "
               "tests/exercises/",
}


@dataclass
class Limits:
    """Per-test limits on student code (options of ``cvlib grade``)."""
    time: float = 10.0                 # wall-clock seconds per test, over all its calls
    # where the model solutions are at hand, a test's limit is `scale` times what the solution
    # takes in that test's calls (measured in this grading process), at least `floor` seconds
    # and at most `time`: an endless loop costs seconds, not the full limit (0: no scaling).
    # The floor is generous: the book's algorithms written as plain Python loops run 10-100x
    # slower than the vectorised model solution, and a right answer must not time out.
    scale: float = 20.0
    floor: float = 5.0
    budget: float = 300.0              # wall-clock seconds for a whole submission (all tests)
    memory: int = 2 * 1024 ** 3        # address space of the worker, bytes
    nproc: int = 32                    # processes and threads of the worker's uid
    output: int = 8000                 # characters of printed output kept per call
    fsize: int = 64 * 1024 ** 2        # largest file the worker may write, bytes
    nofile: int = 256                  # open files
    max_bytes: int = 512 * 1024 ** 2   # largest message (arguments or result), bytes
    startup: float = 60.0              # seconds to start a worker (grader's code, not student's)
    tmpfs: str = "256m"                # size of the worker's private /tmp + /work



@functools.lru_cache(maxsize=None)
def _probe(args: tuple) -> bool:
    try:
        return subprocess.run(list(args) + ["true"], capture_output=True,
                              timeout=20).returncode == 0
    except (OSError, subprocess.TimeoutExpired):
        return False


HOW_TO_ISOLATE = (
    "For `full` isolation run the grader as root on Linux with util-linux `unshare` (in a "
    "Docker container: --privileged, or --cap-add SYS_ADMIN with the default seccomp profile "
    "relaxed); for `userns`, allow unprivileged user namespaces (sysctl "
    "kernel.unprivileged_userns_clone=1 and user.max_user_namespaces > 0). To grade anyway, "
    "with student code able to read and change every file your user can (solutions, hidden "
    "tests, other submissions), pass --isolation process explicitly.")


class IsolationUnavailable(RuntimeError):
    """``auto`` found no namespaces: grading would trust student code."""


def _available() -> dict[str, bool]:
    unshare = shutil.which("unshare")
    return {"full": bool(unshare) and os.geteuid() == 0
            and _probe((unshare, "--mount", "--net", "--pid", "--fork", "--kill-child")),
            "userns": bool(unshare) and _probe((unshare, "--user", "--map-root-user",
                                                "--mount", "--net", "--pid", "--fork")),
            "process": True}


def best_available() -> str:
    """The strongest isolation level this machine allows (``process`` at worst)."""
    available = _available()
    return next(m for m in MODES if available[m])


def isolation(requested: str = "auto") -> str:
    """The isolation level to use: `requested`, or with ``"auto"`` the best one available.

    ``auto`` never settles for ``process``: it raises :class:`IsolationUnavailable`, saying how
    to get ``full``; ``process`` must be asked for by name.
    """
    if requested not in MODES + ("auto",):
        raise ValueError(f"`isolation` must be one of auto, {', '.join(MODES)}; got {requested!r}")
    available = _available()
    if requested != "auto":
        if not available[requested]:
            raise RuntimeError(f"isolation {requested!r} is not available on this machine. "
                               + HOW_TO_ISOLATE)
        return requested
    best = best_available()
    if best == "process":
        raise IsolationUnavailable(
            "refusing to grade: this machine allows no namespaces, so the sandbox would be "
            "resource limits only. " + HOW_TO_ISOLATE)
    return best


def _distribution_entries(names) -> dict[str, Path]:
    """Top-level site-packages entries of distributions `names` and everything they require."""
    from importlib import metadata
    from packaging.requirements import Requirement
    seen, todo, entries = set(), list(names), {}
    while todo:
        name = todo.pop()
        try:
            dist = metadata.distribution(name)
        except metadata.PackageNotFoundError:
            continue
        key = dist.metadata["Name"].lower().replace("_", "-")
        if key in seen:
            continue
        seen.add(key)
        site = Path(dist.locate_file(""))
        for f in dist.files or []:
            top = f.parts[0]
            if top not in ("..", "__pycache__") and not top.endswith(".pth"):
                entries[top] = site / top
        for req in dist.requires or []:
            r = Requirement(req)
            if r.marker is None or r.marker.evaluate({"extra": ""}):
                todo.append(r.name)
    return {k: p for k, p in entries.items() if p.exists()}


#: cvlib packages a worker never needs (figures, widgets, the command line, the hub)
_NOT_PRELOADED = {"plot", "explore", "classroom", "cli", "notebooks", "doctor", "book",
                  "registry", "exercises", "checks", "grading", "__main__"}


def preload_modules(lib: Path) -> list[str]:
    """What the workers' template imports: numpy, and every module of the student copy of
    cvlib in `lib` (with what they import: scipy, scikit-image ...) but its figures, widgets
    and tools. Nothing here comes from the solutions or the hidden tests."""
    names = ["numpy"]
    base = Path(lib) / "cvlib"
    for path in sorted(base.rglob("*.py")):
        parts = list(path.relative_to(base).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        if parts and (parts[0] in _NOT_PRELOADED or any(
                p.startswith("_") and p != "_validate" for p in parts)):
            continue
        names.append(".".join(["cvlib"] + parts))
    return names


def copy_student_cvlib(dest: Path) -> Path:
    """Copy the cvlib package to ``dest/cvlib`` as students get it (no grader).

    Its bytecode caches come along (``make venv`` writes them; modification times are kept,
    so a stale one is ignored as Python always does): the workers' template then imports
    cvlib without compiling its ~200 modules (0.4 s of every grading process's start)."""
    ignore = shutil.ignore_patterns("grading", "grading.*.pyc")
    target = Path(dest) / "cvlib"
    shutil.copytree(CVLIB, target, ignore=ignore)
    return target


def _forbidden() -> dict:
    """Every exercise's forbidden calls (``cvlib/registry/forbidden.toml``), for the workers."""
    from ..checks import _forbid
    return _forbid.registry()


class Staging:
    """The grader-side files shared by the sandboxes of one grading process."""

    def __init__(self, mode: str, limits: Limits, hidden=()):
        self.mode, self.limits = mode, limits
        self.dir = Path(tempfile.mkdtemp(prefix="cvlib-grade-"))
        os.chmod(self.dir, 0o711)
        (self.dir / "lib").mkdir(mode=0o755)
        copy_student_cvlib(self.dir / "lib")
        _chmod_tree(self.dir / "lib")
        self.site = _distribution_entries(ALLOWED)
        stdlib = Path(os.__file__).resolve().parent
        zipped = stdlib.parent / f"python{sys.version_info[0]}{sys.version_info[1]}.zip"
        self.stdlib = [str(zipped), str(stdlib), str(stdlib / "lib-dynload")]
        self.python = str(Path(sys._base_executable if hasattr(sys, "_base_executable")
                               else sys.executable).resolve())
        self.prefix = str(Path(sys.base_prefix).resolve())
        self.hidden = [str(Path(h).resolve()) for h in hidden]
        self.uid = 1_000_000 + os.getpid() if mode == "full" else None
        self.counter = 0
        self.template = None  # the zygote the workers are forked from (sandbox.Zygote)

    def new_submission_dir(self, files: dict[str, bytes]) -> Path:
        self.counter += 1
        base = self.dir / f"s{self.counter}"
        (base / "sub").mkdir(parents=True, mode=0o755)
        (base / "root").mkdir(mode=0o755)
        (base / "work").mkdir(mode=0o700)
        for name, data in files.items():
            (base / "sub" / name).write_bytes(data)
            os.chmod(base / "sub" / name, 0o644)
        if self.uid is not None:
            os.chown(base / "work", self.uid, self.uid)
        return base

    def binds(self, base: Path) -> list:
        out = []
        for top in ("/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"):
            if os.path.islink(top):
                out.append([os.readlink(top), top, "symlink"])
            elif os.path.isdir(top):
                out.append([top, top, "dir"])
        for f in ("/etc/ld.so.cache", "/etc/localtime"):
            if os.path.isfile(f):
                out.append([os.path.realpath(f), f, "file"])
        for dev in ("null", "zero", "urandom", "random"):
            out.append([f"/dev/{dev}", f"/dev/{dev}", "dev"])
        if not self.prefix.startswith("/usr/"):
            out.append([self.prefix, self.prefix, "dir"])
        for name, path in sorted(self.site.items()):
            out.append([str(path), f"/opt/site/{name}", "dir" if path.is_dir() else "file"])
        out.append([str(self.dir / "lib"), "/opt/lib", "dir"])
        out.append([str(base / "sub"), "/sub", "dir"])
        for h in self.hidden:  # anything secret that a bound tree happens to contain
            for src, dst, kind in list(out):
                if kind == "dir" and (h + "/").startswith(src.rstrip("/") + "/"):
                    raise RuntimeError(f"{h} lies inside {src}, which the sandbox exposes")
        return out

    def config(self, base: Path, req_fd: int, resp_fd: int) -> dict:
        lim = self.limits
        ns = self.mode in ("full", "userns")
        sub = "/sub" if ns else str(base / "sub")
        site = ["/opt/site"] if ns else sorted({str(p.parent) for p in self.site.values()})
        work = "/work" if ns else str(base / "work")
        cfg = {
            "mode": self.mode, "req_fd": req_fd, "resp_fd": resp_fd,
            "protocol": str(HERE / "protocol.py"), "root": str(base / "root"),
            "forbid": str(CVLIB / "checks" / "_forbid.py"), "forbidden": _forbidden(),
            "binds": self.binds(base) if ns else [], "uid": self.uid, "tmpfs": lim.tmpfs,
            "sub": sub + "/", "cwd": work,
            "sys_path": [sub, "/opt/lib" if ns else str(self.dir / "lib")] + site + self.stdlib,
            "limits": {"memory": lim.memory, "nproc": lim.nproc, "fsize": lim.fsize,
                       "nofile": lim.nofile, "cpu_total": int(lim.time * 200 + 60)},
            "max_bytes": lim.max_bytes, "output_limit": lim.output, "preimport": ["numpy"],
            "env": {"HOME": work, "TMPDIR": "/tmp" if ns else work, "PATH": "/usr/bin:/bin",
                    "MPLBACKEND": "Agg", "MPLCONFIGDIR": work + "/.matplotlib",
                    "NUMBA_CACHE_DIR": work + "/.numba", "OPENBLAS_NUM_THREADS": "1",
                    "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "LANG": "C.UTF-8",
                    "PYTHONHASHSEED": "0"},
        }
        return cfg

    def command(self) -> list[str]:
        if self.mode == "full":
            return ["unshare", "--mount", "--net", "--pid", "--fork", "--kill-child"]
        if self.mode == "userns":
            return ["unshare", "--user", "--map-root-user", "--mount", "--net", "--pid",
                    "--fork", "--kill-child"]
        return []

    def uses_template(self) -> bool:
        """Whether workers are forked from a warm template (the namespace levels)."""
        return self.mode in ("full", "userns")

    def template_config(self, ctl_fd: int) -> dict:
        """What the zygote (``_child.py --zygote``) reads: a worker's configuration with the
        staging folder bound at /opt/staging instead of one submission at /sub."""
        cfg = self.config(self.dir, -1, -1)
        cfg["root"] = str(self.dir / "template-root")
        os.makedirs(cfg["root"], mode=0o755, exist_ok=True)
        cfg["binds"] = [b for b in cfg["binds"] if b[1] != "/sub"] + [
            [str(self.dir), "/opt/staging", "dir"]]
        cfg.update(ctl_fd=ctl_fd, preload=preload_modules(self.dir / "lib"),
                   startup=self.limits.startup)
        return cfg

    def template_command(self) -> list[str]:
        if self.mode == "full":
            return ["unshare", "--mount", "--net"]
        # (its own pid namespace, so that it may mount a proc the workers' namespaces can use)
        return ["unshare", "--user", "--map-root-user", "--mount", "--net", "--pid", "--fork",
                "--kill-child"]

    def cleanup(self):
        if self.template is not None:
            self.template.stop()
            self.template = None
        shutil.rmtree(self.dir, ignore_errors=True)


def _chmod_tree(path: Path):
    for p in [path, *path.rglob("*")]:
        os.chmod(p, 0o755 if p.is_dir() else 0o644)
