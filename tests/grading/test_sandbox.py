"""What the sandbox guarantees, checked from inside it by a probing submission."""
import os
import textwrap
from pathlib import Path

import numpy as np
import pytest

from cvlib.grading import sandbox as sb

ROOT = Path(__file__).resolve().parents[2]
MODE = sb.best_available()
namespaced = pytest.mark.skipif(MODE == "process", reason="needs mount namespaces")

PROBE = textwrap.dedent(f'''
    import os, socket, sys

    def facts():
        out = {{"uid": os.getuid(), "cwd": os.getcwd(), "path": list(sys.path),
                "root": sorted(os.listdir("/")), "pids": sorted(p for p in os.listdir("/proc")
                                                               if p.isdigit())}}
        for name, path in [("repo", {str(ROOT)!r}), ("solutions", {str(ROOT / "solutions")!r}),
                           ("hidden", {str(ROOT / "tests" / "exercises")!r}),
                           ("via_proc", "/proc/1/root" + {str(ROOT)!r})]:
            out[name] = os.path.exists(path)
        try:
            socket.create_connection(("1.1.1.1", 53), timeout=1).close()
            out["network"] = True
        except OSError:
            out["network"] = False
        for module in ("pytest", "hypothesis", "_expect", "cvlib.grading"):
            try:
                __import__(module)
                out[module] = True
            except ImportError:
                out[module] = False
        import cvlib, numpy, scipy, skimage, matplotlib
        out["cvlib"] = cvlib.__file__
        try:
            open("/sub/ch02.py", "a").close()
            out["sub_writable"] = True
        except OSError:
            out["sub_writable"] = False
        return out

    def echo(*args, **kwargs):
        return args, kwargs

    def burn(seconds):
        import time
        end = time.time() + seconds
        while time.time() < end:
            pass
        return "done"
''')


@pytest.fixture(scope="module")
def staging():
    st = sb.Staging(MODE, sb.Limits(time=3.0), hidden=[ROOT])
    yield st
    st.cleanup()


@pytest.fixture(scope="module")
def facts(staging):
    box = sb.Sandbox({"ch02.py": PROBE.encode()}, staging)
    try:
        reply = box.call("ch02", "facts")
        assert reply.ok, reply
        return reply.value
    finally:
        box.close()


def test_only_student_packages_are_importable(facts):
    assert not any(facts[m] for m in ("pytest", "hypothesis", "_expect", "cvlib.grading"))
    assert not any(str(ROOT) in p for p in facts["path"]), facts["path"]


@namespaced
def test_the_repository_is_not_visible_by_any_route(facts):
    assert not any(facts[k] for k in ("repo", "solutions", "hidden", "via_proc"))
    assert set(facts["root"]) <= {"bin", "dev", "etc", "lib", "lib32", "lib64", "libx32", "opt",
                                  "proc", "root", "sbin", "sub", "tmp", "usr", "work"}
    assert facts["cvlib"] == "/opt/lib/cvlib/__init__.py"


@namespaced
def test_no_network_no_other_processes_and_a_read_only_submission(facts):
    assert facts["network"] is False
    assert facts["pids"] == ["1", "2"]  # the namespace's init and the worker
    assert facts["sub_writable"] is False


@pytest.mark.skipif(MODE != "full", reason="uid change needs root")
def test_student_code_runs_as_an_unprivileged_uid(facts):
    assert facts["uid"] >= 1_000_000
    assert facts["cwd"] == "/work"


def test_arguments_and_results_cross_as_data(staging):
    box = sb.Sandbox({"ch02.py": PROBE.encode()}, staging)
    try:
        reply = box.call("ch02", "echo", (np.arange(6).reshape(2, 3), (1, "a")), {"k": [2.5]})
        (arr, pair), kwargs = reply.value
        assert arr.shape == (2, 3) and arr.dtype == np.arange(1).dtype
        assert pair == (1, "a") and kwargs == {"k": [2.5]}
    finally:
        box.close()


def test_a_timeout_kills_the_worker_and_the_next_call_gets_a_fresh_one(staging):
    box = sb.Sandbox({"ch02.py": PROBE.encode()}, staging)
    try:
        slow = box.call("ch02", "burn", (30,), timeout=0.5)
        assert slow.kind == "timeout" and "time limit" in slow.message
        assert box.call("ch02", "burn", (0.01,)).value == "done"
        assert box.starts == 2
    finally:
        box.close()


def test_the_cpu_limit_stops_a_call_that_outlives_its_budget(staging):
    box = sb.Sandbox({"ch02.py": PROBE.encode()}, staging)
    try:  # a CPU budget of 1 s, but no wall-clock deadline before 20 s
        reply = box._exchange({"op": "import", "module": "ch02"}, [], 5)[1]
        assert reply["ok"]
        box.worker.imported.add("ch02")
        header, blobs = sb.protocol.encode(((30,), {}))
        failure, _, _ = box._exchange({"op": "call", "module": "ch02", "func": "burn",
                                       "args": header, "cpu": 1.0}, blobs, 20)
        assert failure is not None and "CPU time" in failure.message
    finally:
        box.close()


def test_secret_paths_inside_an_exposed_tree_are_refused(tmp_path):
    st = sb.Staging(MODE, sb.Limits(), hidden=["/usr/share"])
    try:
        if MODE != "process":
            with pytest.raises(RuntimeError, match="/usr/share lies inside /usr"):
                st.binds(st.new_submission_dir({}))
    finally:
        st.cleanup()


def test_unavailable_isolation_is_an_error_and_process_mode_warns():
    with pytest.raises(ValueError, match="isolation"):
        sb.isolation("chroot")
    assert "CAN READ every file" in sb.WARNINGS["process"]
    if os.geteuid() != 0:
        with pytest.raises(RuntimeError, match="not available"):
            sb.isolation("full")


LEAVER = textwrap.dedent('''
    import os, sys

    def leave():
        import numpy
        numpy.left_by_a = True
        with open("/tmp/left_by_a", "w") as fh:
            fh.write("a")
        with open("/work/left_by_a", "w") as fh:
            fh.write("a")
        return os.getpid()

    def look():
        import numpy
        staging = os.listdir("/opt/staging") if os.path.isdir("/opt/staging") else []
        return {"numpy": hasattr(numpy, "left_by_a"), "tmp": os.listdir("/tmp"),
                "work": os.listdir("/work"), "staging": staging,
                "root_read_only": bool(os.statvfs("/").f_flag & os.ST_RDONLY),
                "preloaded": [m in sys.modules for m in ("scipy.ndimage", "cvlib.edges")]}
''')


@namespaced
def test_workers_forked_from_the_template_share_nothing_but_its_libraries(staging):
    """Each submission's worker is a fresh fork: what an earlier one changed (a library's
    module, /tmp, /work) is gone; no other submission is reachable; the libraries students use
    are imported already (the template's), and what the template's workers share is read-only."""
    a = sb.Sandbox({"ch02.py": LEAVER.encode()}, staging)
    try:
        assert a.call("ch02", "leave").ok
        again = a.call("ch02", "look").value  # the same worker: its own changes are there
        assert again["numpy"] and again["tmp"] == ["left_by_a"]
    finally:
        a.close()
    b = sb.Sandbox({"ch02.py": LEAVER.encode()}, staging)
    try:
        seen = b.call("ch02", "look").value
    finally:
        b.close()
    assert seen["numpy"] is False and seen["tmp"] == [] and seen["work"] == []
    assert seen["staging"] == []
    assert seen["root_read_only"] is True
    assert seen["preloaded"] == [True, True]


WAITING = textwrap.dedent('''
    import os, threading, time

    def sleeps():
        time.sleep(60)

    def deadlocks():
        lock = threading.Lock()
        lock.acquire()
        lock.acquire()

    def waits_for_a_sleeping_child():
        pid = os.fork()
        if pid == 0:
            time.sleep(60)
        os.waitpid(pid, 0)

    def _burn(seconds):
        end = time.time() + seconds
        while time.time() < end:
            pass

    def a_thread_computes():
        t = threading.Thread(target=_burn, args=(2.5,))
        t.start()
        t.join()
        return "thread"

    def a_child_computes():
        r, w = os.pipe()
        if os.fork() == 0:
            _burn(2.5)
            os.write(w, b"x")
            os._exit(0)
        return os.read(r, 1).decode()

    def naps_between_work():
        for _ in range(4):
            time.sleep(0.6)
            _burn(0.05)
        return "naps"
''')


def test_a_call_that_only_waits_is_stopped_and_one_that_computes_is_not(staging):
    # the idle rule (cvlib/grading/idle.py): every process asleep and no CPU time for 2 s
    box = sb.Sandbox({"ch02.py": WAITING.encode()}, staging)
    box.hard_left = lambda: 10.0  # (longer than the staging's 3 s per test)
    try:
        for func in ("sleeps", "deadlocks", "waits_for_a_sleeping_child"):
            r = box.call("ch02", func, timeout=8.0)
            assert r.kind == "idle" and 2.0 <= r.seconds < 4.0, (func, r)
            assert "for 2 s it used no CPU time" in r.message
        for func, value in (("a_thread_computes", "thread"), ("a_child_computes", "x"),
                            ("naps_between_work", "naps")):
            r = box.call("ch02", func, timeout=8.0)
            assert r.ok and r.value == value, (func, r)
    finally:
        box.close()
