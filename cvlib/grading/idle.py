"""Is a sandboxed call computing, or only waiting? Its process tree's CPU time and states.

A call whose every process sleeps (state ``S`` in ``/proc``) and which uses no CPU time for
:data:`IDLE_SECONDS` waits for something that never comes (``time.sleep``, a lock, a child it
waits for that itself waits, input): the grader stops it then, with a message saying so,
instead of after the whole time limit. A process that computes, or waits for the CPU on a
loaded machine, is running (``R``) or in the kernel (``D``), and its CPU time grows: it is never
stopped as idle. The tree is read from ``/proc/PID/task/TID/children`` (Linux); where that is
missing, nothing is stopped as idle.

Examples
--------
>>> import os, subprocess, time
>>> p = subprocess.Popen(["sleep", "5"])
>>> time.sleep(0.2)
>>> ticks, waiting = activity(p.pid)
>>> waiting
True
>>> p.kill(); _ = p.wait()
"""
from __future__ import annotations

import os
import time

IDLE_SECONDS = 2.0   # every process asleep and no CPU time used this long: the call is stopped
SAMPLE = 0.25        # seconds between two looks at the tree while a call runs


def root_pid(pidfd: int) -> int | None:
    """The process id (in this namespace) that a pidfd refers to."""
    try:
        with open(f"/proc/self/fdinfo/{pidfd}", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("Pid:"):
                    pid = int(line.split()[1])
                    return pid if pid > 0 else None
    except (OSError, ValueError):
        pass
    return None


def _fields(path: str) -> list[bytes]:
    with open(path, "rb") as fh:
        data = fh.read()
    return data[data.rindex(b")") + 2:].split()  # (the command name may hold spaces)


def activity(root: int, skip_root: bool = False) -> tuple[int, bool] | None:
    """``(CPU clock ticks, every thread asleep)`` of `root` and every process below it.

    `skip_root`: the root's own state does not count (a namespace's init always waits).
    None when `root` is gone or the tree cannot be read.
    """
    ticks, waiting, seen, todo = 0, True, 0, [root]
    while todo:
        pid = todo.pop()
        try:
            fields = _fields(f"/proc/{pid}/stat")
            tids = os.listdir(f"/proc/{pid}/task")
        except (OSError, ValueError):
            continue
        ticks += int(fields[11]) + int(fields[12])  # utime, stime
        seen += 1
        for tid in tids:
            try:
                state = _fields(f"/proc/{pid}/task/{tid}/stat")[0]
                with open(f"/proc/{pid}/task/{tid}/children", encoding="ascii") as fh:
                    todo.extend(int(c) for c in fh.read().split())
            except (OSError, ValueError):
                continue
            if not (skip_root and pid == root) and state not in (b"S", b"Z"):
                waiting = False
    return (ticks, waiting) if seen else None


class Watch:
    """Looks at a call's process tree now and then; :meth:`idle` says for how long it has done
    nothing (0.0 while it computes, and always 0.0 where the tree cannot be read)."""

    def __init__(self, root: int | None, skip_root: bool):
        self.root, self.skip_root = root, skip_root
        self.last = None
        self.since = None

    def idle(self) -> float:
        if self.root is None:
            return 0.0
        now, seen = time.monotonic(), activity(self.root, self.skip_root)
        if seen is None:
            self.root = None
            return 0.0
        ticks, waiting = seen
        if not (waiting and self.last is not None and self.last[1] and ticks == self.last[0]):
            self.since = now
        self.last = seen
        return now - self.since
