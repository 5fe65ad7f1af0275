"""tools/lab.py's working copies, without a browser: made once, kept, renewed when the book
changes, safe when the file manager asks from several threads at once."""
from __future__ import annotations

import os
import sys
import threading

from .browser_env import ROOT

sys.path.insert(0, str(ROOT / "tools"))
import lab  # noqa: E402  (tools/lab.py)


def test_a_copy_is_made_once_kept_and_renewed_when_the_book_changes(tmp_path):
    real, copies = tmp_path / "book.ipynb", tmp_path / "copies"
    real.write_text("committed")
    copy = lab.working_copy("book/x.ipynb", real, copies)
    assert copy.read_text() == "committed"
    copy.write_text("the reader's outputs")
    assert lab.working_copy("book/x.ipynb", real, copies).read_text() == "the reader's outputs"
    real.write_text("committed, after a pull")
    os.utime(real, ns=(1, 10**18))
    assert lab.working_copy("book/x.ipynb", real, copies).read_text() == "committed, after a pull"


def test_many_threads_never_renew_a_copy_by_mistake(tmp_path):
    copies, paths = tmp_path / "copies", []
    for i in range(40):
        real = tmp_path / f"nb{i}.ipynb"
        real.write_text(f"committed {i}")
        paths.append((f"book/nb{i}.ipynb", real))
    for rel, real in paths:
        lab.working_copy(rel, real, copies).write_text("saved by the reader")
    threads = [threading.Thread(target=lambda: [lab.working_copy(r, p, copies) for r, p in paths])
               for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert {(copies / rel).read_text() for rel, _ in paths} == {"saved by the reader"}


def test_only_the_book_and_exercise_notebooks_get_copies():
    assert lab.COPIED.match("book/ch01_computer_vision.ipynb")
    assert lab.COPIED.match("exercises/ch02.ipynb")
    for path in ("exercises/ch02.py", "solutions/ch02.ipynb", "book/sub/x.ipynb",
                 "tests/browser/fixtures/harness.ipynb"):
        assert not lab.COPIED.match(path), path


def test_a_read_never_meets_a_save_half_way(tmp_path, monkeypatch):
    """Lab hashes the file before each save of a notebook; a hash taken while another save
    is rewriting the file (an autosave and File > Save at once) made Lab show "File Changed".
    Every hash read while saves run must be the hash of the whole saved file."""
    import asyncio
    import hashlib

    import nbformat
    (tmp_path / "book").mkdir()
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("x = 1\n" * 40000)])
    nbformat.write(notebook, tmp_path / "book" / "x.ipynb")
    monkeypatch.setenv("CVLIB_READER_COPY", str(tmp_path / "copies"))
    manager = lab._contents_manager()(root_dir=str(tmp_path))

    async def saves_and_reads():
        model = await manager.get("book/x.ipynb")
        body = {"type": "notebook", "format": "json", "content": model["content"]}
        seen = []
        for _ in range(10):
            answers = await asyncio.gather(
                *[manager.save(body, "book/x.ipynb") for _ in range(3)],
                *[manager.get("book/x.ipynb", content=False, require_hash=True)
                  for _ in range(6)])
            seen += [a["hash"] for a in answers[3:]]
        return seen

    # In a thread of its own: Playwright's session-wide event loop runs in this one.
    seen = []
    worker = threading.Thread(target=lambda: seen.extend(asyncio.run(saves_and_reads())))
    worker.start()
    worker.join()
    assert seen, "the saves and reads did not run"
    whole = hashlib.sha256((tmp_path / "copies" / "book" / "x.ipynb").read_bytes()).hexdigest()
    partial = sum(h != whole for h in seen)
    assert partial == 0, f"{partial} of {len(seen)} reads hashed a file half-way through a save"
