"""Start JupyterLab on the book's front page and print the exact URL to open.

Used by `make lab`. Picks a free port (from 8888 up), makes a token, and opens
book/index.ipynb; passes --allow-root when run as root and --no-browser when there is no
display. Extra arguments go to `jupyter lab`.

**The book stays as committed.** Lab shows ``book/`` and ``exercises/`` as they are, but every
notebook of theirs that Lab saves (autosave included) is written to a working copy in
``my-notebooks/`` (git-ignored; ``CVLIB_READER_COPY`` moves it) and read back from there, so
running a cell never changes a file git tracks and ``git pull`` never conflicts. A working copy
is replaced by the committed notebook when that changes (after a ``git pull``);
``make reset-book`` deletes them all. Your exercise answers (``exercises/chNN.py``) are ordinary
files and are saved in place. ``--edit-book`` (``make lab-edit``) turns the working copies off,
for maintainers who edit the book itself.

Kernels started from this Lab run ``import cvlib.checks`` first, so a self-check cell
(``cvlib.check("2.1")``) works on its own after a kernel restart.

**Start-up.** A reader's Lab loads only what reading and working the book needs: the server
extensions for authoring (jupytext, the language-server bridge, MathJax for the site) and
the front-end plugins nobody reading the book uses (jupytext's, the language-server client,
the debugger, the extension manager) are left out (``bench/startup.py`` measures the
difference). ``--all-extensions`` (``make lab-edit`` passes it) loads everything installed.
"""
import asyncio
import contextlib
import contextvars
import json
import os
import re
import secrets
import shutil
import sys
import threading
from pathlib import Path

from cvlib.notebooks import free_port

ROOT = Path(__file__).resolve().parent.parent
#: API paths of the notebooks that get a working copy (book/ and exercises/, not solutions/).
COPIED = re.compile(r"^(book|exercises)/[^/]+\.ipynb$")


def copy_dir() -> Path:
    return Path(os.environ.get("CVLIB_READER_COPY") or ROOT / "my-notebooks").resolve()


_LOCK = threading.Lock()  # the file manager calls from several threads


def working_copy(rel: str, real: Path, copies: Path) -> Path:
    """The reader's copy of the committed notebook `real` (API path `rel`), made on first use
    and made again when the committed notebook changes (its size or mtime)."""
    copy = copies / rel
    manifest = copies / ".sources.json"
    st = real.stat()
    stamp = [st.st_mtime_ns, st.st_size]
    with _LOCK:
        try:
            sources = json.loads(manifest.read_text())
        except (OSError, ValueError):
            sources = {}
        known = sources.get(rel)
        if known == stamp and copy.is_file():
            return copy
        if not copy.is_file() or known is not None:  # new, or the committed notebook changed
            copy.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(real, copy)
        sources[rel] = stamp  # (a copy without a record is the reader's: kept)
        copies.mkdir(parents=True, exist_ok=True)
        tmp = manifest.with_suffix(".tmp")
        tmp.write_text(json.dumps(sources, indent=1, sort_keys=True))
        tmp.replace(manifest)
    return copy


_HELD = contextvars.ContextVar("held", default=frozenset())


@contextlib.asynccontextmanager
async def _one_at_a_time(locks: dict, path: str):
    """Serialise the file manager's reads and saves of one file.

    Jupyter's save rewrites a file in place, and Lab checks the file's hash before each save
    of a notebook: a read that meets another save half-way hashes a partial file, and the next
    save then shows "File Changed" although nothing but Lab wrote it (two saves at once: an
    autosave and File > Save). A save's own closing read (it returns the new model) is let
    through, as the save already holds the file."""
    key = path.strip("/")
    if key in _HELD.get():
        yield
        return
    lock = locks.setdefault(key, asyncio.Lock())
    async with lock:
        token = _HELD.set(_HELD.get() | {key})
        try:
            yield
        finally:
            _HELD.reset(token)


def _contents_manager():
    """JupyterLab's file manager, with the book's notebooks read from and saved to their
    working copies (see the module's docstring)."""
    from jupyter_server.services.contents.largefilemanager import AsyncLargeFileManager

    class ReaderContentsManager(AsyncLargeFileManager):
        def _locks(self) -> dict:  # one lock per file, per file manager
            return vars(self).setdefault("_file_locks", {})

        async def get(self, path, *args, **kwargs):
            async with _one_at_a_time(self._locks(), path):
                return await super().get(path, *args, **kwargs)

        async def save(self, model, path=""):
            async with _one_at_a_time(self._locks(), path):
                return await super().save(model, path)

        def _get_os_path(self, path):
            real = super()._get_os_path(path)
            rel = path.strip("/")
            if COPIED.match(rel) and os.path.isfile(real):
                return str(working_copy(rel, Path(real), copy_dir()))
            return real

    return ReaderContentsManager


def kernel_dir() -> Path:
    """A kernelspec "python3" for this Lab: the venv's Python, which imports cvlib.checks first
    (so a check cell runs alone after a restart, and a broken chNN.py is reported briefly)."""
    spec = ROOT / ".cache" / "lab-kernel"
    kernel = spec / "kernels" / "python3"
    kernel.mkdir(parents=True, exist_ok=True)
    (kernel / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}",
                 "--IPKernelApp.exec_lines=import cvlib.checks"],
        "display_name": "Python 3 (ipykernel)", "language": "python",
        "metadata": {"debugger": True}}, indent=1))
    return spec


#: Server extensions a reader's Lab does not load (see the module's docstring).
SERVER_OFF = ("jupyter_server_mathjax", "jupyterlab_jupytext", "jupyter_lsp")
#: Front-end plugins (packages) a reader's Lab does not load.
PLUGINS_OFF = ("jupyterlab-jupytext", "@jupyterlab/lsp-extension",
               "@jupyterlab/debugger-extension", "@jupyterlab/extensionmanager-extension")


def lab_settings(all_extensions: bool = False) -> None:
    """Lab's overrides (no news, long code lines wrapped): tools/lab-overrides.json, copied to
    where Lab reads it whenever it changed (`make venv` copies it too); and the page config
    that leaves out :data:`PLUGINS_OFF` (unless `all_extensions`)."""
    settings = Path(sys.prefix) / "share" / "jupyter" / "lab" / "settings"
    target = settings / "overrides.json"
    source = ROOT / "tools" / "lab-overrides.json"
    if source.is_file() and (not target.is_file() or target.read_bytes() != source.read_bytes()):
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, target)
    page = settings / "page_config.json"
    settings.mkdir(parents=True, exist_ok=True)
    page.write_text(json.dumps({"disabledExtensions": [] if all_extensions else
                                list(PLUGINS_OFF)}, indent=1) + "\n")


def main() -> None:
    argv = sys.argv[1:]
    edit = "--edit-book" in argv
    every = "--all-extensions" in argv
    argv = [a for a in argv if a not in ("--edit-book", "--all-extensions")]
    lab_settings(every)
    try:
        port = free_port(8888, 100)
    except RuntimeError as exc:
        raise SystemExit(str(exc)) from None
    token = secrets.token_hex(16)
    page = "lab/tree/book/index.ipynb"
    args = [f"--ServerApp.root_dir={ROOT}",
            f"--ServerApp.port={port}", "--ServerApp.port_retries=0", "--ServerApp.ip=127.0.0.1",
            f"--IdentityProvider.token={token}", f"--ServerApp.default_url=/{page}"]
    # MathJax's server extension is installed for the static site (Lab has its own)
    off = SERVER_OFF[:1] if every else SERVER_OFF
    args += [f"--ServerApp.jpserver_extensions={name}=False" for name in off]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        args.append("--allow-root")
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        args.append("--no-browser")
    args += argv
    os.environ["JUPYTER_PATH"] = os.pathsep.join(
        [str(kernel_dir())] + [p for p in os.environ.get("JUPYTER_PATH", "").split(os.pathsep)
                               if p])
    where = copy_dir()
    where = where.relative_to(ROOT) if ROOT in where.parents else where
    saved = ("the book's notebooks are saved in place (--edit-book)" if edit else
             f"notebooks you run are saved in {where}/, never in the book; "
             "make reset-book clears them")
    print(f"\n  The book: http://127.0.0.1:{port}/{page}?token={token}\n  ({saved}; "
          f"Ctrl-C stops JupyterLab)\n", flush=True)
    if not edit:  # the class is looked up by name: this module is __main__ when run as a script
        globals()["ReaderContentsManager"] = _contents_manager()
        args.append(f"--ServerApp.contents_manager_class={__name__}.ReaderContentsManager")
    from jupyterlab.labapp import LabApp
    LabApp.launch_instance(argv=args)

if __name__ == "__main__":
    main()
