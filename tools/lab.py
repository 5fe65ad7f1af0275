"""Start JupyterLab on the book's front page and print the exact URL to open.

Used by `make lab`. Picks a free port (from 8888 up), makes a token, and opens
book/index.ipynb; passes --allow-root when run as root and --no-browser when there is no
display. Extra arguments go to `jupyter lab`.
"""
import os
import secrets
import socket
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def free_port(start: int = 8888) -> int:
    for port in range(start, start + 100):
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return port
    raise SystemExit("no free port between 8888 and 8987")


def main() -> None:
    port, token = free_port(), secrets.token_hex(16)
    page = "lab/tree/book/index.ipynb"
    args = [sys.executable, "-m", "jupyter", "lab", f"--ServerApp.root_dir={ROOT}",
            f"--ServerApp.port={port}", "--ServerApp.port_retries=0", "--ServerApp.ip=127.0.0.1",
            f"--IdentityProvider.token={token}", f"--ServerApp.default_url=/{page}"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        args.append("--allow-root")
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        args.append("--no-browser")
    args += sys.argv[1:]
    print(f"\n  The book: http://127.0.0.1:{port}/{page}?token={token}\n  (Ctrl-C stops JupyterLab)\n",
          flush=True)
    os.execv(sys.executable, args)


if __name__ == "__main__":
    main()
