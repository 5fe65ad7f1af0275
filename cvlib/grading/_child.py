"""The sandboxed worker: the only process that ever runs a student's code.

Started by :mod:`cvlib.grading.sandbox` as ``python -I -S -B _child.py CONFIG_JSON`` (isolation
``process``), or forked from the warm template ``python -I -S -B _child.py --zygote CONFIG_JSON``
inside ``unshare --mount --net`` (:func:`zygote`, with namespace isolation; each fork makes new
mount, pid and network namespaces of its own). It is a plain script (no cvlib import): as root in
its new mount namespace it builds a private root file system from read-only bind mounts (the
system's /usr, the Python installation, the allowed site packages, a copy of cvlib and of the
submission) on a small tmpfs, makes it the root with ``pivot_root`` (the old root is detached),
sets resource limits, drops to an unprivileged uid (or, in a user namespace, drops every
capability), forks (an init process stays pid 1), and only then imports numpy and serves
requests: import a chapter module, call a function with plain-data arguments (the functions
any exercise forbids are guarded once, ``cvlib/checks/_forbid.py`` ``guard_all``, and raise
while the call's exercise forbids them), reply with plain data. Requests arrive on one pipe and replies leave on another, framed as in ``protocol.py``
(read as text before the new root is entered and executed after, since the repository is not
visible then).
"""
import builtins
import ctypes
import importlib
import io
import json
import os
import resource
import signal
import sys
import traceback
import types

MS_RDONLY, MS_NOSUID, MS_NODEV, MS_NOEXEC = 1, 2, 4, 8
MS_NOATIME, MS_NODIRATIME, MS_REMOUNT, MS_BIND = 1024, 2048, 32, 4096
MS_REC, MS_PRIVATE, MS_RELATIME = 16384, 1 << 18, 1 << 21
ST_TO_MS = {1: MS_RDONLY, 2: MS_NOSUID, 4: MS_NODEV, 8: MS_NOEXEC, 1024: MS_NOATIME,
            2048: MS_NODIRATIME, 4096: MS_RELATIME}
PR_SET_NO_NEW_PRIVS = 38
EXIT_DISCONNECTED = 70  # the worker's exit status when it can no longer reach the grader


def _libc():
    return ctypes.CDLL("libc.so.6", use_errno=True)


def _mount(libc, src, target, fstype, flags, data=None):
    enc = (lambda s: None if s is None else s.encode())
    if libc.mount(enc(src), enc(target), enc(fstype), ctypes.c_ulong(flags), enc(data)) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"mount {src} on {target}: {os.strerror(err)}")


def _bind(libc, src, target, kind):
    """A read-only (devices: read-write) bind mount of `src` on `target`, nosuid."""
    if kind == "dir":
        os.makedirs(target, exist_ok=True)
    else:
        os.makedirs(os.path.dirname(target), exist_ok=True)
        open(target, "a").close()
    _mount(libc, src, target, None, MS_BIND)
    kept = 0  # flags the kernel locks on the original mount must be kept on the remount
    for st, ms in ST_TO_MS.items():
        if os.statvfs(src).f_flag & st:
            kept |= ms
    extra = MS_NOSUID | (0 if kind == "dev" else MS_RDONLY | MS_NODEV)
    _mount(libc, None, target, None, MS_BIND | MS_REMOUNT | kept | extra)


def _mount_binds(libc, cfg):
    """The private root's tmpfs and its read-only binds (not yet entered)."""
    root = cfg["root"]
    _mount(libc, None, "/", None, MS_REC | MS_PRIVATE)
    _mount(libc, "tmpfs", root, "tmpfs", MS_NOSUID | MS_NODEV, f"size={cfg['tmpfs']},mode=755")
    for src, dst, kind in cfg["binds"]:
        target = root + dst
        if kind == "symlink":
            os.makedirs(os.path.dirname(target), exist_ok=True)
            os.symlink(src, target)
            continue
        _bind(libc, src, target, kind)


def _scratch(cfg, root=""):
    for d, mode in (("/tmp", 0o1777), ("/work", 0o700)):
        os.makedirs(root + d, exist_ok=True)
        os.chmod(root + d, mode)
        if cfg.get("uid") is not None:
            os.chown(root + d, cfg["uid"], cfg["uid"])


def build_root(cfg):
    """Mount the private root (tmpfs plus read-only binds) and chroot into it."""
    libc, root = _libc(), cfg["root"]
    _mount_binds(libc, cfg)
    os.makedirs(root + "/proc", exist_ok=True)
    _mount(libc, "proc", root + "/proc", "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC)
    _scratch(cfg, root)
    _pivot(libc, root)


SYS_PIVOT_ROOT = {"x86_64": 155, "aarch64": 41, "ppc64le": 203, "s390x": 217}
MNT_DETACH = 2


def _pivot(libc, root):
    """Make `root` the root of this mount namespace and detach the old one entirely.

    Unlike chroot, nothing of the old file system stays reachable (a chroot can be escaped by a
    process that gains CAP_SYS_CHROOT in a user namespace of its own).
    """
    import platform
    number = SYS_PIVOT_ROOT.get(platform.machine())
    if number is None:  # an unknown architecture: chroot is still a wall for this process
        os.chroot(root)
        os.chdir("/")
        return
    os.chdir(root)
    os.mkdir("oldroot")
    if libc.syscall(number, b".", b"oldroot") != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"pivot_root: {os.strerror(err)}")
    os.chdir("/")
    if libc.umount2(b"/oldroot", MNT_DETACH) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"umount of the old root: {os.strerror(err)}")
    os.rmdir("/oldroot")


def drop_capabilities(libc):
    """Clear every capability (in a user namespace the worker would otherwise keep them)."""
    header = (ctypes.c_uint32 * 2)(0x20080522, 0)   # _LINUX_CAPABILITY_VERSION_3, this process
    data = (ctypes.c_uint32 * 6)()                  # effective, permitted, inheritable x 2
    for cap in range(64):
        libc.prctl(24, cap, 0, 0, 0)                # PR_CAPBSET_DROP (fails harmlessly if absent)
    if libc.capset(header, data) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"capset: {os.strerror(err)}")


def confine(cfg):
    """Resource limits, then (as root) drop to the unprivileged uid for good."""
    lim = cfg["limits"]
    for name, value in (("RLIMIT_AS", lim["memory"]), ("RLIMIT_NPROC", lim["nproc"]),
                        ("RLIMIT_FSIZE", lim["fsize"]), ("RLIMIT_NOFILE", lim["nofile"]),
                        ("RLIMIT_CORE", 0)):
        resource.setrlimit(getattr(resource, name), (value, value))
    resource.setrlimit(resource.RLIMIT_CPU, (lim["cpu_total"], lim["cpu_total"] + 1))
    uid, libc = cfg.get("uid"), _libc()
    if uid is not None:
        os.setgroups([])
        os.setresgid(uid, uid, uid)
        os.setresuid(uid, uid, uid)  # from root to another uid: all capabilities go too
    elif cfg["mode"] == "userns":
        drop_capabilities(libc)
    libc.prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0)
    os.chdir(cfg["cwd"])


class Capture(io.TextIOBase):
    """stdout/stderr during a call: keeps the first `limit` characters, counts the rest."""

    def __init__(self, limit):
        self.limit, self.parts, self.kept, self.total = limit, [], 0, 0

    def write(self, s):
        s = str(s)
        self.total += len(s)
        if self.kept < self.limit:
            piece = s[: self.limit - self.kept]
            self.parts.append(piece)
            self.kept += len(piece)
        return len(s)

    def text(self):
        return "".join(self.parts)


def _no_input(prompt=""):
    raise EOFError("input() was called, but nobody can type while the grader runs")


def _where(exc, sub):
    """'ch02.py line 12, in disparity' for the deepest frame in the student's files."""
    frames = [f for f in traceback.extract_tb(exc.__traceback__) if f.filename.startswith(sub)]
    if not frames:
        return "", ""
    last = frames[-1]
    text = "".join(traceback.format_list(frames[-8:])).replace(sub.rstrip("/") + "/", "")
    return f"{os.path.basename(last.filename)} line {last.lineno}, in {last.name}", text


LIMITS = {}  # the worker's limits, for messages


def _process_limit(exc) -> bool:
    """Whether `exc` is fork() or a thread's start refused by RLIMIT_NPROC (EAGAIN)."""
    if isinstance(exc, BlockingIOError) and exc.errno == 11:
        return True
    return isinstance(exc, RuntimeError) and "can't start new thread" in str(exc)


def _error(exc, sub, kind="raised"):
    try:
        message = str(exc)
    except BaseException:  # noqa: B036 - a student's __str__ may itself fail
        message = "<the exception's message could not be printed>"
    where, tb = _where(exc, sub)
    if isinstance(exc, SyntaxError) and str(exc.filename or "").startswith(sub):
        where = f"{os.path.basename(exc.filename)} line {exc.lineno}"
        message = exc.msg
    if _process_limit(exc):
        message += (f" (the process limit was reached: at most {LIMITS.get('nproc', '?')} "
                    "processes and threads may run at once while grading; start fewer, and "
                    "none when the module is imported)")
    cls = type(exc)
    return {"ok": False, "kind": kind, "type": cls.__name__,
            "builtin": getattr(builtins, cls.__name__, None) is cls,
            "message": message[:2000], "where": where, "traceback": tb[:4000]}


def serve(cfg, proto, forbid):
    req, resp, sub = cfg["req_fd"], cfg["resp_fd"], cfg["sub"]
    max_bytes, out_limit = cfg["max_bytes"], cfg["output_limit"]
    modules, me = {}, os.getpid()
    guards = getattr(forbid, "worker_guards", None)  # (guard_all's state: the call's exercise)
    # In a pid namespace the worker may signal every process in it but init (pid 1): after each
    # request, whatever the student's code forked and left running is killed, so that a fork
    # bomb's survivors or a lingering child cannot eat the CPU of the tests that follow.
    sweep = os.kill if cfg["mode"] in ("full", "userns") else None
    proto.write_frame(resp, {"ok": True, "ready": True, "uid": os.getuid(),
                             "pid": os.getpid(), "cwd": os.getcwd()})
    while True:
        try:
            msg, blobs = proto.read_frame(req, max_bytes)
        except EOFError:
            return
        op = msg.get("op")
        if op == "exit":
            return
        cap = Capture(out_limit)
        sys.stdout = sys.stderr = cap
        reply_blobs = []
        try:
            name = msg.get("module", "")
            if op == "import":
                if not (name.startswith("ch") and name[2:].isdigit() and len(name) == 4):
                    raise ValueError(f"not a chapter module: {name!r}")
                modules[name] = importlib.import_module(name)
                reply = {"ok": True}
            else:
                soft, hard = resource.getrlimit(resource.RLIMIT_CPU)
                used = sum(resource.getrusage(resource.RUSAGE_SELF)[:2])
                budget = int(used + msg["cpu"]) + 1
                if soft != resource.RLIM_INFINITY and budget < hard:
                    resource.setrlimit(resource.RLIMIT_CPU, (budget, hard))
                func = getattr(modules[name], msg["func"], None)
                if func is None:
                    reply = {"ok": False, "kind": "missing"}
                elif not callable(func):
                    reply = {"ok": False, "kind": "notcallable", "type": type(func).__name__}
                else:
                    args, kwargs = proto.decode(msg["args"], blobs)
                    if guards is not None:
                        guards["current"] = msg.get("exercise")
                    value = func(*args, **kwargs)
                    try:
                        header, reply_blobs = proto.encode(value)
                    except proto.NotPlainData as exc:
                        reply = {"ok": False, "kind": "unencodable", "message": str(exc)}
                    else:
                        if sum(map(len, reply_blobs)) > max_bytes // 2:
                            reply, reply_blobs = {"ok": False, "kind": "toolarge"}, []
                        else:
                            reply = {"ok": True, "value": header}
        except SystemExit as exc:
            reply = _error(exc, sub, "exit")
            reply["message"] = repr(exc.code)[:200]
        except MemoryError as exc:
            reply = _error(exc, sub, "memory")
        except BaseException as exc:  # noqa: BLE001 - report everything the student's code does
            reply = _error(exc, sub)
        finally:
            if os.getpid() != me:  # a process the student forked got back here: it must not
                os._exit(0)        # answer for the worker
            if guards is not None:
                guards["current"] = None
            sys.stdout, sys.stderr = sys.__stdout__, sys.__stderr__
        if sweep is not None:
            try:
                sweep(-1, signal.SIGKILL)
            except OSError:  # nothing left to kill
                pass
        _reap()
        reply["seq"] = msg.get("seq")
        reply["output"], reply["output_chars"] = cap.text(), cap.total
        reply["cpu"] = sum(resource.getrusage(resource.RUSAGE_SELF)[:2])
        try:
            try:
                proto.write_frame(resp, reply, reply_blobs)
            except (TypeError, ValueError):  # a non-JSON message from a hostile str() subclass
                proto.write_frame(resp, {"ok": False, "kind": "unencodable",
                                         "seq": msg.get("seq"),
                                         "message": "a value that could not be sent"})
        except OSError:  # the student's code closed or broke the connection
            os._exit(EXIT_DISCONNECTED)


def _reap():
    """Collect finished child processes (as pid 1 of its namespace, the worker inherits them)."""
    while True:
        try:
            pid, _ = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            return
        if pid == 0:
            return


def init(worker: int, status_fd=None):
    """Be pid 1 of the namespace: reap every orphan, exit as the worker did.

    The worker must not be pid 1 itself: the kernel ignores signals with default actions for
    pid 1, which would make it immune to SIGXCPU (the CPU limit) and to its own os.kill().
    Signals are reported as exit status 128 + signal number (also written to `status_fd`, for
    a grader that is not this process's parent: a worker forked by the zygote).
    """
    while True:
        pid, status = os.wait()
        if pid == worker:
            code = (128 + os.WTERMSIG(status) if os.WIFSIGNALED(status)
                    else os.WEXITSTATUS(status))
            if status_fd is not None:
                try:
                    os.write(status_fd, str(code).encode())
                except OSError:
                    pass
            os._exit(code)


CLONE_NEWNS, CLONE_NEWPID, CLONE_NEWNET = 0x00020000, 0x20000000, 0x40000000
PR_SET_PDEATHSIG = 1
_SUB = "/sub"


def zygote(cfg, proto_source, forbid_source):
    """The warm template of a grading process's workers (``--zygote``): fork one per start.

    Built like a worker's private root (read-only binds of the system, Python, the allowed
    packages, the student copy of cvlib) plus the grading process's staging folder at
    ``/opt/staging``, then the root is made read-only; it imports the libraries students use
    (numpy, scipy, scikit-image, cvlib ...: ``cfg["preload"]``) once and never runs student
    code. On ``spawn`` (with three pipe ends passed over the control socket) a fork enters new
    mount, pid and network namespaces, binds only its submission's folder at ``/sub``, mounts a
    fresh tmpfs for /tmp and /work, detaches the staging folder, and forks the namespace's init
    (resource limits, unprivileged uid), which forks the worker: the worker starts with every
    library imported (copy-on-write) instead of importing them for each submission. The
    zygote answers with a pidfd of that init (killing it kills the whole namespace).
    """
    import gc
    import socket
    libc = _libc()
    ctl = socket.socket(fileno=cfg["ctl_fd"])
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)  # dies with the grading process
    root = cfg["root"]
    _mount_binds(libc, cfg)
    for d in ("/proc", "/tmp", "/work", _SUB, "/opt/scratch"):
        os.makedirs(root + d, exist_ok=True)
    if cfg["mode"] == "userns":  # a visible proc lets the workers' namespaces mount theirs
        _mount(libc, "proc", root + "/proc", "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC)
    _pivot(libc, root)
    # what every worker shares is read-only (a worker's own /tmp, /work and /sub are mounts)
    _mount(libc, None, "/", None, MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV)
    proto, forbid = prepare(cfg, proto_source, forbid_source, keep_stderr=True)
    sys.path[:] = [p for p in sys.path if p != _SUB]
    for name in cfg["preload"]:
        try:
            importlib.import_module(name)
        except Exception:  # noqa: BLE001 - a worker imports it itself, or fails as it would
            pass
    sys.path.insert(0, _SUB)
    if cfg.get("forbidden"):  # guarded once here, for every worker forked from the template
        forbid.worker_guards = forbid.guard_all(cfg["forbidden"])
    gc.collect()
    gc.freeze()  # (the collector does not touch the template's objects: fewer copied pages)
    me = os.getpid()
    ctl.send(json.dumps({"ok": True, "ready": True, "modules": len(sys.modules)}).encode())
    children = set()
    while True:
        for pid in list(children):
            try:
                if os.waitpid(pid, os.WNOHANG)[0]:
                    children.discard(pid)
            except ChildProcessError:
                children.discard(pid)
        try:
            data, fds, _, _ = socket.recv_fds(ctl, 1 << 16, 3)
        except OSError:
            break
        if not data:
            break
        try:
            req = json.loads(data)
            sub = req.get("sub", "")
            if req.get("op") != "spawn" or len(fds) != 3 or not (
                    sub[:1] == "s" and sub[1:].isdigit()):
                raise ValueError(f"a request the template does not serve: {data[:200]!r}")
            here, there = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
            pid = os.fork()
            if pid == 0:
                status = 1
                try:
                    ctl.close()
                    here.close()
                    _spawned(cfg, sub, fds, there, proto, forbid, me)
                    status = 0
                except BaseException as exc:  # noqa: BLE001 - tell the grader, then go
                    try:
                        there.send(f"{type(exc).__name__}: {exc}".encode()[:4000])
                    except OSError:
                        pass
                finally:
                    os._exit(status)
            children.add(pid)
            there.close()
            here.settimeout(cfg["startup"])
            try:
                text, pidfds, _, _ = socket.recv_fds(here, 4096, 1)
            except OSError as exc:
                text, pidfds = str(exc).encode(), []
            here.close()
            if pidfds:
                socket.send_fds(ctl, [b'{"ok": true}'], pidfds)
                for fd in pidfds:
                    os.close(fd)
            else:
                ctl.send(json.dumps({"ok": False, "message": text.decode("utf-8", "replace")
                                     or "the worker's set-up ended"}).encode())
        except (ValueError, OSError) as exc:
            ctl.send(json.dumps({"ok": False, "message": str(exc)[:2000]}).encode())
        finally:
            for fd in fds:
                os.close(fd)
    for pid in children:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass
    os._exit(0)


def _spawned(cfg, sub, fds, back, proto, forbid, zygote_pid):
    """(A fork of the zygote, still root) namespaces, mounts, then the init and the worker."""
    import socket
    libc = _libc()
    req_r, resp_w, status_w = fds
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    if os.getppid() != zygote_pid:
        raise RuntimeError("the template process ended")
    if libc.unshare(CLONE_NEWNS | CLONE_NEWPID | CLONE_NEWNET) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"unshare: {os.strerror(err)}")
    _mount(libc, None, "/", None, MS_REC | MS_PRIVATE)
    _bind(libc, f"/opt/staging/{sub}/sub", _SUB, "dir")
    if libc.umount2(b"/opt/staging", MNT_DETACH) != 0:  # no other submission, by any path
        err = ctypes.get_errno()
        raise OSError(err, f"umount of the staging folder: {os.strerror(err)}")
    scratch = "/opt/scratch"
    _mount(libc, "tmpfs", scratch, "tmpfs", MS_NOSUID | MS_NODEV, f"size={cfg['tmpfs']},mode=755")
    _scratch(cfg, scratch)  # one tmpfs (one size limit) for both
    for d in ("/tmp", "/work"):
        _mount(libc, scratch + d, d, None, MS_BIND)
    if libc.umount2(scratch.encode(), MNT_DETACH) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"umount of the scratch folder: {os.strerror(err)}")
    init_pid = os.fork()
    if init_pid == 0:
        status = 1
        try:
            back.close()
            _spawned_init(cfg, req_r, resp_w, status_w, proto, forbid)
            status = 0  # (the worker, after its last request)
        except BaseException as exc:  # noqa: BLE001
            try:
                os.write(status_w, f"E{type(exc).__name__}: {exc}".encode()[:4000])
            except OSError:
                pass
        finally:
            os._exit(status)
    for fd in fds:
        os.close(fd)
    pidfd = os.pidfd_open(init_pid)
    socket.send_fds(back, [b"ok"], [pidfd])
    os.close(pidfd)
    back.close()
    while True:
        try:
            pid, status = os.waitpid(init_pid, 0)
        except ChildProcessError:
            return
        if pid == init_pid:
            return


def _spawned_init(cfg, req_r, resp_w, status_w, proto, forbid):
    """pid 1 of a spawned worker's namespace: its /proc, limits and uid; then the worker."""
    libc = _libc()
    _mount(libc, "proc", "/proc", "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC)
    confine(cfg)
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)  # (a uid change cleared it)
    LIMITS.update(cfg["limits"])
    worker = os.fork()
    if worker:
        os.close(req_r)
        os.close(resp_w)
        init(worker, status_w)
    os.close(status_w)
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)
    devnull = os.open(os.devnull, os.O_RDWR)
    os.dup2(devnull, 2)
    os.close(devnull)
    sys.path_importer_cache.pop(_SUB, None)
    importlib.invalidate_caches()
    serve(dict(cfg, req_fd=req_r, resp_fd=resp_w), proto, forbid)


def main():
    if sys.argv[1] == "--zygote":
        cfg = json.loads(sys.argv[2])
        with open(cfg["protocol"], encoding="utf-8") as fh:
            proto_source = fh.read()
        with open(cfg["forbid"], encoding="utf-8") as fh:
            forbid_source = fh.read()
        zygote(cfg, proto_source, forbid_source)
        return
    cfg = json.loads(sys.argv[1])
    with open(cfg["protocol"], encoding="utf-8") as fh:
        proto_source = fh.read()
    with open(cfg["forbid"], encoding="utf-8") as fh:
        forbid_source = fh.read()
    if cfg["mode"] in ("full", "userns"):
        build_root(cfg)
    confine(cfg)
    LIMITS.update(cfg["limits"])
    if cfg["mode"] in ("full", "userns"):
        worker = os.fork()
        if worker:
            os.close(cfg["req_fd"])
            os.close(cfg["resp_fd"])
            init(worker)
    # (the worker only, never its init) children that have exited are reaped by the kernel at
    # once, so only processes alive at the same time count towards the process limit: short-
    # lived children forked at import cost what the same forks in a call cost
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)
    proto, forbid = prepare(cfg, proto_source, forbid_source)
    for name in cfg["preimport"]:
        importlib.import_module(name)
    if cfg.get("forbidden"):
        forbid.worker_guards = forbid.guard_all(cfg["forbidden"])
    serve(cfg, proto, forbid)


def prepare(cfg, proto_source, forbid_source, keep_stderr=False):
    """The interpreter as student code finds it: environment, sys.path, no stdin, no input(),
    standard streams on /dev/null; the protocol and forbidden-call modules from their source."""
    os.environ.clear()
    os.environ.update(cfg["env"])
    sys.path[:] = cfg["sys_path"]
    sys.dont_write_bytecode = True
    devnull = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1) if keep_stderr else (0, 1, 2):
        os.dup2(devnull, fd)
    os.close(devnull)
    sys.stdin = io.StringIO("")
    builtins.input = _no_input
    proto = types.ModuleType("cvlib_grading_protocol")
    exec(compile(proto_source, "protocol.py", "exec"), proto.__dict__)
    forbid = types.ModuleType("cvlib_grading_forbid")
    sys.modules[forbid.__name__] = forbid  # (its exception class must be picklable by name)
    exec(compile(forbid_source, "forbid.py", "exec"), forbid.__dict__)
    return proto, forbid


if __name__ == "__main__":
    main()
