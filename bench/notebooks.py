"""Time every book notebook executed from a fresh kernel (outputs are not written back).

Each notebook gets its own kernel, started and shut down inside the timing, as a student's
"Restart and Run All" would. The numba cache starts empty (a temporary NUMBA_CACHE_DIR for the
whole run), as in a fresh clone: the first notebook that calls a compiled function pays for
compiling it, later ones load it from the cache. A baseline notebook holding only the standard
imports cell measures what every notebook pays before its first line of content.
"""
from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
IMPORTS = "import numpy as np\nimport cvlib\nrng = np.random.default_rng(0)"


def _run(nb, cwd: Path) -> tuple[float, bool, str]:
    from cvlib.notebooks import notebook_client
    start = time.perf_counter()
    try:
        notebook_client(nb, cwd, timeout=600).execute()
        ok, error = True, ""
    except Exception as exc:  # noqa: BLE001 - report the failure in the results
        lines = str(exc).strip().splitlines() or [""]
        ok, error = False, f"{type(exc).__name__}: {lines[-1][:200]}"
    return time.perf_counter() - start, ok, error


def time_notebooks(pattern: str = "book/*.ipynb") -> list[dict]:
    import nbformat
    out = []
    previous = os.environ.get("NUMBA_CACHE_DIR")
    with tempfile.TemporaryDirectory() as cache:
        os.environ["NUMBA_CACHE_DIR"] = cache
        try:
            baseline = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(IMPORTS)])
            baseline.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                               "language": "python"}
            seconds, ok, error = _run(baseline, ROOT / "book")
            print(f"    (baseline: kernel start + imports: {seconds:.1f} s)", flush=True)
            out.append(dict(notebook="(kernel start + imports only)", seconds=seconds, ok=ok,
                            baseline=True))
            for path in sorted(ROOT.glob(pattern)):
                nb = nbformat.read(path, as_version=4)
                seconds, ok, error = _run(nb, path.parent)
                print(f"    {path.name}: {seconds:.1f} s{'' if ok else ' (FAILED: ' + error + ')'}",
                      flush=True)
                out.append(dict(notebook=str(path.relative_to(ROOT)), seconds=seconds, ok=ok,
                                **({"error": error} if error else {})))
        finally:
            if previous is None:
                os.environ.pop("NUMBA_CACHE_DIR", None)
            else:
                os.environ["NUMBA_CACHE_DIR"] = previous
    return out
