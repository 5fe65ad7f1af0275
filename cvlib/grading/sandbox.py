"""Run a student's functions in a sandboxed worker process and get their results back as data.

A :class:`Sandbox` holds one submission (a few ``chNN.py`` files, copied); its first call starts
one worker process (``_child.py``) which serves every call of every test until it crashes, times
out or runs out of memory, and is then restarted for the next test. What the worker can reach
depends on the isolation level (:func:`isolation`); ``README.md`` beside this file lists the
guarantees of each.

* ``full`` (root, util-linux ``unshare``): new mount, network and pid namespaces; a private root
  file system holding only /usr, the Python installation, the allowed packages, a student copy
  of cvlib and the submission (all read-only), a tmpfs /tmp and /work; a fresh uid.
* ``userns`` (not root, unprivileged user namespaces allowed): the same, without the uid change.
* ``process`` (neither): resource limits, ``python -I -S`` and an explicit ``sys.path`` only;
  the worker can read whatever the grader's user can read. A warning says so.

All levels set wall-clock, CPU-time, address-space, process-count, file-size and open-file
limits, run in a scratch working directory, and exchange only plain data (``protocol.py``).
"""
from __future__ import annotations

import fcntl
import json
import os
import select
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from . import idle, protocol
from .staging import (WARNINGS, Limits, Staging, best_available, copy_student_cvlib,  # noqa: F401
                      isolation)

HERE = Path(__file__).resolve().parent
CHILD = HERE / "_child.py"
EXIT_DISCONNECTED = 70  # as in _child.py
F_SETPIPE_SZ = getattr(fcntl, "F_SETPIPE_SZ", 1031)


def _kill_group(proc, stderr) -> str:
    """Kill `proc`'s process group and reap it; the tail of what it wrote to `stderr`."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    proc.wait()
    stderr.seek(0)
    detail = stderr.read()[-2000:].decode("utf-8", "replace").strip()
    stderr.close()
    return detail


@dataclass
class Reply:
    """The outcome of one call: a value, or what went wrong (``kind``) and a message."""
    ok: bool
    value: object = None
    kind: str = ""          # raised, exit, memory, missing, notcallable, unencodable, toolarge,
    message: str = ""       # timeout, crashed, import, start
    error_type: str = ""
    builtin: bool = False
    where: str = ""
    traceback: str = ""
    output: str = ""
    output_chars: int = 0
    seconds: float = 0.0


class _Timeout(Exception):
    pass


class _Idle(Exception):
    """The call's processes all waited, using no CPU, for ``idle.IDLE_SECONDS``."""


def describe_status(returncode: int, limits: Limits) -> str:
    """What a worker's exit status means, in words for the student.

    A negative status is a signal (``subprocess``'s convention); in a namespace the worker's
    init reports a signal as 128 + its number.
    """
    if returncode < 0 or 128 < returncode < 128 + 65:
        sig = -returncode if returncode < 0 else returncode - 128
        text = {signal.SIGXCPU: f"used more CPU time than allowed ({limits.time:g} s per test)",
                signal.SIGSEGV: "crashed with a segmentation fault",
                signal.SIGABRT: "aborted (a C library gave up, or os.abort() was called)",
                signal.SIGXFSZ: f"tried to write a file larger than {limits.fsize >> 20} MB",
                signal.SIGKILL: "was killed (SIGKILL: it ran out of memory, or killed itself)"}
        try:
            name = signal.Signals(sig).name
        except ValueError:
            name = str(sig)
        return text.get(sig, f"was killed by signal {name}")
    if returncode == EXIT_DISCONNECTED:
        return "cut the worker's connection to the grader (were file descriptors closed?)"
    return (f"ended the Python process (exit status {returncode}; was os._exit() or "
            "os.kill() called?)")


class Zygote:
    """A grading process's warm template of workers (``_child.py --zygote``, see there).

    Started once per :class:`Staging` with namespace isolation; it imports numpy, scipy,
    scikit-image and the student copy of cvlib once, and :meth:`spawn` forks each worker from
    it into namespaces of the worker's own, so that a worker starts with its libraries
    imported. It never runs student code, and it never sees a submission's files (a worker's
    fork binds them).
    """

    def __init__(self, staging: Staging):
        self.staging, self.proc, self.sock, self.ready = staging, None, None, False
        here, there = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        cfg = staging.template_config(there.fileno())
        self.stderr = tempfile.TemporaryFile()
        cmd = staging.template_command() + [staging.python, "-I", "-S", "-B", str(CHILD),
                                            "--zygote", json.dumps(cfg)]
        try:
            self.proc = subprocess.Popen(cmd, pass_fds=(there.fileno(),),
                                         stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                         stderr=self.stderr, start_new_session=True,
                                         close_fds=True)
        finally:
            there.close()
        self.sock = here

    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def _wait_ready(self):
        self.sock.settimeout(self.staging.limits.startup)
        try:
            msg = self.sock.recv(1 << 16)
        except OSError:
            msg = b""
        if not msg:
            raise RuntimeError(f"the workers' template did not start: {self.stop()}")
        self.ready = True

    def spawn(self, base: Path, fds) -> int:
        """Fork a worker for the submission folder `base`; its pidfd (of its namespace's init).

        `fds` are the worker's ends of its request, reply and exit-status pipes."""
        if not self.ready:
            self._wait_ready()
        self.sock.settimeout(self.staging.limits.startup)
        try:
            socket.send_fds(self.sock, [json.dumps({"op": "spawn", "sub": base.name}).encode()],
                            list(fds))
            data, pidfds, _, _ = socket.recv_fds(self.sock, 1 << 16, 1)
        except OSError as exc:
            raise RuntimeError(f"the workers' template failed ({exc}): {self.stop()}") from None
        if not pidfds:
            try:
                why = json.loads(data).get("message", "")
            except ValueError:
                why = data[:300].decode("utf-8", "replace") or "the template ended"
            raise RuntimeError(f"a worker could not be forked from the template: {why}")
        return pidfds[0]

    def stop(self) -> str:
        detail = ""
        if self.sock is not None:
            self.sock.close()
            self.sock = None
        if self.proc is not None:
            detail = _kill_group(self.proc, self.stderr)
            self.proc = None
        return detail


def _template(staging: Staging) -> Zygote:
    """The staging's running template (started, or started again, on demand)."""
    z = staging.template
    if z is None or not z.alive():
        if z is not None:
            z.stop()
        z = staging.template = Zygote(staging)
    return z


def _pipes(n: int = 2) -> list[tuple[int, int]]:
    pipes = [os.pipe() for _ in range(n)]
    for _, w in pipes:  # 1 MB pipes: an image crosses in a few writes, not dozens
        try:
            fcntl.fcntl(w, F_SETPIPE_SZ, 1 << 20)
        except OSError:  # above /proc/sys/fs/pipe-max-size: keep the default
            pass
    return pipes


@dataclass
class Worker:
    """One sandboxed process; :meth:`request` sends a message and waits for the reply.

    With namespace isolation it is forked from the staging's :class:`Zygote` (``pidfd``, its
    namespace's init; its exit status comes on a pipe); otherwise it is a child process
    (``proc``)."""
    staging: Staging
    base: Path
    proc: subprocess.Popen = None
    fds: tuple = ()
    imported: set = field(default_factory=set)
    pidfd: int | None = None
    status_fd: int | None = None

    def start(self):
        if self.staging.uses_template():
            (req_r, req_w), (resp_r, resp_w), (st_r, st_w) = _pipes(3)
            try:
                self.pidfd = _template(self.staging).spawn(self.base, (req_r, resp_w, st_w))
            except RuntimeError:
                for fd in (req_w, resp_r, st_r):
                    os.close(fd)
                raise
            finally:
                for fd in (req_r, resp_w, st_w):
                    os.close(fd)
            self.status_fd = st_r
        else:
            (req_r, req_w), (resp_r, resp_w) = _pipes(2)
            cfg = self.staging.config(self.base, req_r, resp_w)
            self.stderr = tempfile.TemporaryFile()
            cmd = self.staging.command() + [self.staging.python, "-I", "-S", "-B", str(CHILD),
                                            json.dumps(cfg)]
            try:
                self.proc = subprocess.Popen(cmd, pass_fds=(req_r, resp_w),
                                             stdin=subprocess.DEVNULL,
                                             stdout=subprocess.DEVNULL, stderr=self.stderr,
                                             start_new_session=True, close_fds=True)
            finally:
                os.close(req_r)
                os.close(resp_w)
        os.set_blocking(req_w, False)
        self.fds = (req_w, resp_r)
        try:
            msg, _ = self.receive(self.staging.limits.startup)
        except (_Timeout, EOFError, protocol.ProtocolError) as exc:
            detail = self.stop()
            raise RuntimeError(f"the sandbox did not start ({type(exc).__name__}): {detail}")
        self.info = msg

    def alive(self) -> bool:
        if self.pidfd is not None:
            return not select.select([self.pidfd], [], [], 0)[0]
        return self.proc is not None and self.proc.poll() is None

    def exit_status(self, timeout: float) -> int | None:
        """The worker's exit status (waiting up to `timeout` s), or None."""
        if self.status_fd is not None:
            if not select.select([self.status_fd], [], [], timeout)[0]:
                return None
            text = os.read(self.status_fd, 4096)
            return int(text) if text.isdigit() else None
        if self.proc is None:
            return None
        try:
            return self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            return None

    def send(self, message: dict, blobs, deadline: float):
        view = memoryview(protocol.pack(message, blobs))
        while view:
            try:  # (a message that fits the pipe is written at once, without waiting)
                view = view[os.write(self.fds[0], view):]
                continue
            except BlockingIOError:
                pass
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([], [self.fds[0]], [], left)[1]:
                raise _Timeout()

    def receive(self, timeout: float, watch: bool = False):
        """The next frame within `timeout` s; with `watch`, a call that only waits is stopped
        after ``idle.IDLE_SECONDS`` (:class:`_Idle`)."""
        deadline = time.monotonic() + timeout
        watcher = self.watch() if watch else None

        def read(fd, n):
            while True:
                left = deadline - time.monotonic()
                if left <= 0:
                    raise _Timeout()
                step = min(left, idle.SAMPLE) if watcher is not None else left
                if select.select([fd], [], [], step)[0]:
                    return os.read(fd, n)
                if watcher is not None and watcher.idle() >= idle.IDLE_SECONDS:
                    raise _Idle()
        return protocol.read_frame(self.fds[1], self.staging.limits.max_bytes, read)

    def watch(self) -> idle.Watch:
        """A look at this worker's process tree (under its namespace's init, or itself); the
        root's pid is read once per worker, not once per call."""
        if self.pidfd is not None:
            if getattr(self, "_root", None) is None:
                self._root = idle.root_pid(self.pidfd)
            return idle.Watch(self._root, skip_root=True)
        return idle.Watch(self.proc.pid if self.proc is not None else None, skip_root=False)

    def stop(self) -> str:
        """Kill the worker (and, through its pid namespace, everything it started)."""
        detail = ""
        if self.pidfd is not None:
            try:
                signal.pidfd_send_signal(self.pidfd, signal.SIGKILL)
            except ProcessLookupError:
                pass
            select.select([self.pidfd], [], [], 5.0)  # (it is gone when the pidfd is readable)
            os.close(self.pidfd)
            self.pidfd = None
            if select.select([self.status_fd], [], [], 0)[0]:
                text = os.read(self.status_fd, 4096).decode("utf-8", "replace")
                detail = text[1:] if text.startswith("E") else ""
            os.close(self.status_fd)
            self.status_fd = None
        if self.proc is not None:
            detail = _kill_group(self.proc, self.stderr)
        for fd in self.fds:
            try:
                os.close(fd)
            except OSError:
                pass
        self.proc, self.fds = None, ()
        return detail


class Sandbox:
    """One submission's sandbox: call ``module.func(*args, **kwargs)`` in a worker process.

    Parameters
    ----------
    files : dict
        ``{"ch02.py": b"..."}``, the submission's chapter files (copied, never touched again).
    staging : Staging
        The grading process's shared staging area.
    """

    def __init__(self, files: dict[str, bytes], staging: Staging):
        self.staging, self.limits = staging, staging.limits
        self.base = staging.new_submission_dir(files)
        self.modules = {Path(n).stem for n in files}
        self.import_errors: dict[str, Reply] = {}
        self.worker: Worker | None = None
        self.starts = self.seq = 0
        self.test_limit = self.limits.time  # this test's limit (shorter near the budget's end)
        self.scaled_limit = None  # this test's limit from the model solution's time, if any
        self.import_seconds = 0.0
        self.exercise = None  # the current test's exercise: its forbidden calls raise
        self.hard_left = lambda: self.limits.time  # seconds before the submission's budget ends

    def _worker(self) -> Worker:
        if self.worker is None or not self.worker.alive():
            if self.worker is not None:
                self.worker.stop()
            self.worker = Worker(self.staging, self.base)
            self.starts += 1
            self.worker.start()
        return self.worker

    def _exchange(self, message: dict, blobs, timeout: float, w: Worker | None = None
                  ) -> tuple[Reply | None, dict, list]:
        """Send and wait (to `w`, a worker just found alive, or the current or a new one); a
        Reply on failure (timeout, crash), else (None, reply, blobs)."""
        try:
            w = w or self._worker()
        except RuntimeError as exc:
            return Reply(False, kind="start", message=str(exc)), {}, []
        start = time.monotonic()
        self.seq += 1
        message = dict(message, seq=self.seq)
        try:
            w.send(message, blobs, start + timeout)
            reply, rblobs = w.receive(max(timeout - (time.monotonic() - start), 0.001),
                                      watch=message.get("op") == "call")
            if not isinstance(reply, dict) or reply.get("seq") != self.seq:
                raise protocol.ProtocolError("a reply out of turn")
            reply["seconds"] = time.monotonic() - start
            return None, reply, rblobs
        except _Timeout:
            w.stop()
            return Reply(False, kind="timeout", seconds=timeout,
                         message=self.timeout_message()), {}, []
        except _Idle:
            w.stop()
            spent = time.monotonic() - start
            return Reply(False, kind="idle", seconds=spent, message=(
                f"was stopped after {spent:.2g} s: for {idle.IDLE_SECONDS:g} s it used no CPU "
                "time, every process of it waiting")), {}, []
        except (EOFError, OSError, protocol.ProtocolError) as exc:
            status = None
            if not isinstance(exc, protocol.ProtocolError):
                # the worker is normally dead already when its pipe closes
                status = w.exit_status(2)
            w.stop()
            if isinstance(exc, protocol.ProtocolError):
                text = f"sent back data the grader cannot read ({exc})"
            elif status is None:
                text = "closed its connection to the grader (did it close file descriptors?)"
            else:
                text = describe_status(status, self.limits)
            return Reply(False, kind="crashed", message=text,
                         seconds=time.monotonic() - start), {}, []

    def import_limit(self) -> float:
        return 3 * self.limits.time

    def timeout_message(self) -> str:
        if self.scaled_limit is not None and self.test_limit >= self.scaled_limit - 1e-9:
            return (f"did not finish within the time limit ({self.test_limit:.3g} s of "
                    f"wall-clock time for this test: {self.limits.scale:g} times what the model "
                    f"solution takes in it, at least {self.limits.floor:g} s)")
        if self.test_limit < self.limits.time:
            return (f"did not finish within the time limit ({self.test_limit:.3g} s of wall-clock "
                    f"time for this test, less than the usual {self.limits.time:g} s: the "
                    f"whole submission's time budget of {self.limits.budget:g} s was running "
                    "out)")
        return (f"did not finish within the time limit ({self.limits.time:g} s of wall-clock "
                "time per test)")

    def _ensure_import(self, module: str, timeout: float) -> Reply | None:
        if module in self.import_errors:
            return self.import_errors[module]
        try:
            w = self._worker()
        except RuntimeError as exc:
            return Reply(False, kind="start", message=str(exc))
        if module in w.imported:
            return None
        failure, reply, _ = self._exchange({"op": "import", "module": module}, [], timeout, w)
        if failure is None and reply.get("ok"):
            self.worker.imported.add(module)
            return None
        if failure is None:
            failure = _reply(reply, [])
        if failure.kind == "timeout" and timeout >= self.import_limit():
            failure.message = (f"did not finish within the time limit ({timeout:g} s of "
                               "wall-clock time for importing a module)")
        if failure.kind == "timeout" and timeout < self.import_limit():
            # cut short by the submission's budget, not a verdict on the import: not recorded
            failure.kind, failure.message = "import", _import_message(module, failure)
            return failure
        if failure.kind != "start":
            failure.kind, failure.message = "import", _import_message(module, failure)
            self.import_errors[module] = failure
        return failure

    def call(self, module: str, func: str, args=(), kwargs=None, timeout: float | None = None
             ) -> Reply:
        """Call ``module.func(*args, **kwargs)`` in the worker; never raises for student faults.

        `timeout` (seconds, default the per-test limit) bounds this call; a call that times out
        or crashes costs a restart of the worker before the next call.
        """
        timeout = self.limits.time if timeout is None else timeout
        if module not in self.modules:
            return Reply(False, kind="nofile", message=f"the submission has no {module}.py")
        # an import is paid once per worker, not per test: it may take three times the per-test
        # limit (importing cvlib, scipy and scikit-image takes seconds on a loaded machine),
        # whatever this test's share of the budget (never past the budget's end)
        began = time.monotonic()
        failure = self._ensure_import(module, max(timeout, min(self.import_limit(),
                                                               self.hard_left())))
        self.import_seconds = time.monotonic() - began  # not charged to the test's calls
        if failure is not None:
            return failure
        timeout = min(timeout, self.hard_left())
        if timeout <= 0:
            return Reply(False, kind="timeout", seconds=0.0, message=self.timeout_message())
        header, blobs = protocol.encode((tuple(args), dict(kwargs or {})))
        cpu = max(timeout, 0.01)
        failure, reply, rblobs = self._exchange(
            {"op": "call", "module": module, "func": func, "args": header, "cpu": cpu,
             "exercise": self.exercise},
            blobs, timeout, self.worker)  # (alive: _ensure_import just looked)
        if failure is not None:
            return failure
        if reply.get("kind") == "memory":  # the worker's heap may be in a bad state: restart
            self.worker.stop()
        return _reply(reply, rblobs)

    def close(self):
        if self.worker is not None:
            if self.worker.alive():
                try:
                    self.worker.send({"op": "exit"}, [], time.monotonic() + 1)
                except (_Timeout, OSError):
                    pass
            self.worker.stop()
            self.worker = None
        shutil.rmtree(self.base, ignore_errors=True)


def _text(value) -> str:
    """A string from the worker, made safe to write as UTF-8 (lone surrogates replaced)."""
    return str(value).encode("utf-8", "replace").decode("utf-8")


def _reply(reply: dict, blobs) -> Reply:
    out = Reply(bool(reply.get("ok")), kind=_text(reply.get("kind", "")),
                message=_text(reply.get("message", "")), error_type=_text(reply.get("type", "")),
                builtin=bool(reply.get("builtin")), where=_text(reply.get("where", "")),
                traceback=_text(reply.get("traceback", "")), output=_text(reply.get("output", "")),
                output_chars=int(reply.get("output_chars", 0) or 0),
                seconds=float(reply.get("seconds", 0.0)))
    if out.ok and "value" in reply:
        try:
            out.value = protocol.decode(reply["value"], blobs)
        except protocol.ProtocolError as exc:
            return Reply(False, kind="crashed", message=f"sent back data the grader cannot read "
                                                        f"({exc})", output=out.output)
    return out


def _import_message(module: str, r: Reply) -> str:
    if r.kind == "raised":
        where = f" ({r.where})" if r.where else ""
        hint = ""
        if r.error_type == "ModuleNotFoundError":
            hint = ("; while grading, only the standard library, numpy, scipy, scikit-image, "
                    "matplotlib, networkx, numba and cvlib can be imported")
        return f"importing {module}.py raised {r.error_type}: {r.message}{where}{hint}"
    if r.kind == "exit":
        return f"importing {module}.py called sys.exit({r.message}); remove that call"
    if r.kind == "memory":
        return f"importing {module}.py ran out of memory (MemoryError)"
    return f"importing {module}.py {r.message}"
