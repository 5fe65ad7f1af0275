"""Time every book notebook executed from a fresh kernel (outputs are not written back)."""
from __future__ import annotations

import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def time_notebooks(pattern: str = "book/*.ipynb") -> list[dict]:
    import nbformat
    from nbclient import NotebookClient
    out = []
    for path in sorted(ROOT.glob(pattern)):
        nb = nbformat.read(path, as_version=4)
        start = time.perf_counter()
        try:
            NotebookClient(nb, timeout=600, kernel_name="python3",
                           resources={"metadata": {"path": str(path.parent)}}).execute()
            ok = True
        except Exception:  # noqa: BLE001 - report the failure in the results
            ok = False
        seconds = time.perf_counter() - start
        print(f"    {path.name}: {seconds:.1f} s{'' if ok else ' (FAILED)'}", flush=True)
        out.append(dict(notebook=str(path.relative_to(ROOT)), seconds=seconds, ok=ok))
    return out
