"""Execute the book's notebooks in place and check that they follow the house rules.

``cvlib run-notebooks book/ch03_*.ipynb`` re-executes notebooks with the pinned environment and
stores their outputs (after a change to cvlib, this is how the stored outputs are regenerated);
nbval then verifies them in ``make test``. :func:`lint` lists what breaks the book's rules
(the tests run it on every notebook): kernelspec present, executed top to bottom in one run, no
error outputs, the first code cell imports cvlib, no ``def``/``class`` or ``plt.show`` in cells,
short cells, and a text output right after every figure that pins what it shows.
:func:`free_port` finds a port on loopback for a notebook server (``make lab``, the course hub).
"""
from __future__ import annotations

import re
import socket
import statistics
import sys
import time
from pathlib import Path

KERNELSPEC = {"name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}
MAX_MEDIAN_LINES = 4


def _source(cell) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def _tags(cell) -> list[str]:
    return list(cell.get("metadata", {}).get("tags") or [])


def _has_image(cell) -> bool:
    return any("image/png" in o.get("data", {}) or "image/svg+xml" in o.get("data", {})
               for o in cell.get("outputs", []))


def _has_text(cell) -> bool:
    for o in cell.get("outputs", []):
        if o.get("output_type") == "stream" and o.get("name") == "stdout":
            return True
        data = o.get("data", {})
        if any(k in data for k in ("text/markdown", "text/html")):
            return True
        text = data.get("text/plain", "")
        text = "".join(text) if isinstance(text, list) else text
        if text and not text.startswith("<Figure"):
            return True
    return False


SHELL_POLL_SLICE = 0.25  # seconds


def free_port(start: int, count: int = 200) -> int:
    """The first port from `start` that can be bound on 127.0.0.1 (of `count` tried).

    Raises RuntimeError naming the range when every one of them is taken.
    """
    for port in range(start, start + count):
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return port
    raise RuntimeError(f"no free port from {start} to {start + count - 1} on 127.0.0.1")


def notebook_client(nb, cwd, *, timeout: int = 600, kernel_name: str = "python3"):
    """An ``nbclient.NotebookClient`` for `nb`, run in folder `cwd`, that reads replies promptly.

    nbclient waits for each cell's reply with one ``poll`` of the shell socket lasting the
    whole cell timeout. Under asyncio, zmq's edge-triggered notification is sometimes missed
    after a burst of widget messages: the reply then sits in the socket until the poll times
    out (measured here: 1 run in 3 of ch03_2 stalled for exactly the 600 s timeout, then went
    on as if nothing had happened). Polling in short slices until the same deadline re-checks
    the socket every `SHELL_POLL_SLICE` seconds; timeouts and errors are unchanged.
    """
    from queue import Empty

    from nbclient import NotebookClient

    class _Client(NotebookClient):
        async def async_start_new_kernel_client(self):
            kc = await super().async_start_new_kernel_client()
            channel = kc.shell_channel
            whole = channel.get_msg

            async def get_msg(timeout=None):
                deadline = None if timeout is None else time.monotonic() + timeout
                while True:
                    left = SHELL_POLL_SLICE if deadline is None else deadline - time.monotonic()
                    try:
                        return await whole(timeout=max(0.0, min(SHELL_POLL_SLICE, left)))
                    except Empty:
                        if deadline is not None and time.monotonic() >= deadline:
                            raise

            channel.get_msg = get_msg
            return kc

    return _Client(nb, timeout=timeout, kernel_name=kernel_name,
                   resources={"metadata": {"path": str(cwd)}})


def execute(path, timeout: int = 600, kernel_name: str = "python3") -> float:
    """Execute the notebook at `path` in place (working directory: its folder); return seconds."""
    import nbformat
    path = Path(path)
    nb = nbformat.read(path, as_version=4)
    nb.metadata["kernelspec"] = dict(KERNELSPEC)
    start = time.perf_counter()
    notebook_client(nb, path.parent, timeout=timeout, kernel_name=kernel_name).execute()
    seconds = time.perf_counter() - start
    for cell in nb.cells:
        cell.get("metadata", {}).pop("execution", None)
    nb.metadata.pop("widgets", None)
    nbformat.write(nb, path)
    return seconds


def lint(path, *, book: bool = True) -> list[str]:
    """The ways notebook `path` breaks the book's rules (empty when it follows them all).

    With ``book=False`` (exercise notebooks) the style rules for book cells are not applied.
    """
    import nbformat
    nb = nbformat.read(path, as_version=4)
    out = []
    if nb.metadata.get("kernelspec", {}).get("name") != "python3":
        out.append("no python3 kernelspec in the notebook metadata (Lab would ask for a kernel)")
    code = [c for c in nb.cells if c.cell_type == "code"]
    if not code:
        return out + ["no code cells"]
    counts = [c.execution_count for c in code]
    if not any(c.outputs for c in code):
        out.append("no stored outputs: execute it with `cvlib run-notebooks`")
    if counts != list(range(1, len(code) + 1)):
        out.append(f"not executed top to bottom in one fresh run (execution counts {counts[:8]}...)")
    for k, cell in enumerate(code):
        for o in cell.outputs:
            if o.get("output_type") == "error":
                out.append(f"code cell {k + 1} stored an error: {o.get('ename')}: {o.get('evalue')}")
            if o.get("output_type") == "stream" and o.get("name") == "stderr":
                text = "".join(o.get("text", ""))
                if "Traceback" in text or "Warning" in text:
                    out.append(f"code cell {k + 1} printed a warning or traceback to stderr: "
                               f"{text.strip().splitlines()[-1][:120]}")
    if not book:
        return out
    if "import cvlib" not in _source(code[0]):
        out.append("the first code cell does not import cvlib")
    for k, cell in enumerate(code):
        src = _source(cell)
        if re.search(r"^\s*(def|class)\s", src, re.M):
            out.append(f"code cell {k + 1} defines a function or class (put it in cvlib)")
        if "plt.show" in src or "plt.subplots" in src:
            out.append(f"code cell {k + 1} uses pyplot directly (use cvlib.plot)")
    lengths = [len(_source(c).strip().splitlines()) for c in code]
    if statistics.median(lengths) > MAX_MEDIAN_LINES:
        out.append(f"median code cell is {statistics.median(lengths)} lines (at most "
                   f"{MAX_MEDIAN_LINES})")
    for k, cell in enumerate(code):
        fig_tags = [t for t in _tags(cell) if t.startswith("fig-")]
        if fig_tags and _has_image(cell):
            nxt = code[k + 1] if k + 1 < len(code) else None
            if nxt is None or not (_has_text(nxt) or _has_text(cell)):
                out.append(f"{fig_tags[0]}: no numeric output after the figure (nbval cannot "
                           "compare images; print what the figure shows)")
    return out


def main(args) -> int:
    paths = [Path(p) for p in args.notebooks]
    missing = [p for p in paths if not p.exists()]
    if missing:
        print(f"no such notebook: {', '.join(map(str, missing))}", file=sys.stderr)
        return 2
    total, failed = 0.0, []
    for k, path in enumerate(paths, 1):
        print(f"[{k}/{len(paths)}] {path} ...", end=" ", flush=True)
        try:
            seconds = execute(path, timeout=args.timeout)
        except Exception as exc:  # noqa: BLE001 - report and go on with the next notebook
            print(f"FAILED: {type(exc).__name__}: {str(exc).strip().splitlines()[-1][:200]}")
            failed.append(path)
            continue
        total += seconds
        problems = lint(path, book=path.parts[0] == "book" if not path.is_absolute()
                        else "book" in path.parts)
        print(f"{seconds:.1f} s" + (f"; {len(problems)} lint problem(s)" if problems else ""))
        for p in problems:
            print(f"    {p}")
    print(f"{len(paths) - len(failed)} executed in {total:.1f} s; {len(failed)} failed")
    return 1 if failed else 0
