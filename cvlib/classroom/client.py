"""The student's side: hand in chapter files, read the returned feedback.

In a hub server, ``cvlib.submit("2")`` (notebook) and ``cvlib submit 2`` (terminal) send
``ch02.py`` to the hub's exchange service, authenticated with the server's own hub token
(``$JUPYTERHUB_API_TOKEN``), so the hub, not the request, says who is handing in; the
service stamps the time. ``cvlib.feedback()`` shows ``~/feedback/feedback.md`` once the
instructor has returned it.

Which files: the chapters given (``"2"``, ``2``, ``"ch02"``, ``"ch02.py"``), or every
``chNN.py`` in the folder; the folder is `folder`, else the working directory if it holds
``chNN.py`` files (the exercise notebook's kernel runs in ``exercises/``), else
``~/course/exercises``.
"""
from __future__ import annotations

import json
import os
import re
import sys
import urllib.error
import urllib.request
from pathlib import Path

ENV_URL = "CVLIB_EXCHANGE_URL"   # set by the hub for every student server
ENV_TOKEN = "JUPYTERHUB_API_TOKEN"


class SubmitError(RuntimeError):
    """A hand-in that did not happen; the message says why and what to do."""


def chapter_file(chapter) -> str:
    """``2``, ``"2"``, ``"ch02"``, ``"ch02.py"`` -> ``"ch02.py"``.

    >>> chapter_file(2), chapter_file("ch03"), chapter_file("4.py")
    ('ch02.py', 'ch03.py', 'ch04.py')
    """
    m = re.fullmatch(r"(?:ch)?0*(\d{1,2})(?:\.py)?", str(chapter).strip())
    if not m:
        raise ValueError(f"`chapter` must be a chapter number like 2 or 'ch02', got {chapter!r}")
    return f"ch{int(m.group(1)):02d}.py"


def exercises_folder(folder=None) -> Path:
    if folder is not None:
        return Path(folder)
    if any(Path.cwd().glob("ch[0-9][0-9].py")):
        return Path.cwd()
    return Path.home() / "course" / "exercises"


def gather(chapters, folder=None) -> dict:
    """``{"ch02.py": bytes}`` for the chapters asked for (all chNN.py files without any)."""
    where = exercises_folder(folder)
    names = [chapter_file(c) for c in chapters] or sorted(
        p.name for p in where.glob("ch[0-9][0-9].py"))
    if not names:
        raise SubmitError(f"no chNN.py files in {where}; say which chapter, e.g. submit('2')")
    files = {}
    for name in names:
        path = where / name
        if not path.is_file():
            raise SubmitError(f"{path} does not exist")
        files[name] = path.read_bytes()
    return files


def _endpoint() -> tuple:
    url, token = os.environ.get(ENV_URL), os.environ.get(ENV_TOKEN)
    if not url or not token:
        raise SubmitError("no course hub here: hand-ins work in your server on the course's "
                          "JupyterHub (ask your instructor how your course collects work)")
    return url, token


def _request(path: str, body: dict | None = None, timeout: float = 30):
    url, token = _endpoint()
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url.rstrip("/") + "/" + path, data=data,
                                 method="GET" if body is None else "POST",
                                 headers={"Authorization": f"token {token}",
                                          "Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=timeout) as resp:
            return json.loads(resp.read())
    except urllib.error.HTTPError as exc:
        try:
            reason = json.loads(exc.read()).get("error", exc.reason)
        except ValueError:
            reason = exc.reason
        raise SubmitError(f"the hub refused the hand-in ({exc.code}): {reason}") from None
    except OSError as exc:
        raise SubmitError(f"the course hub did not answer ({exc}); try again in a minute") \
            from None


class Receipt(dict):
    """What the hub recorded: the time stamp, the files and their SHA-256, which were late."""

    def __repr__(self):
        late = set(self.get("late", []))
        lines = [f"handed in at {self['time']} (time of the hub):"]
        for name, digest in self["files"].items():
            lines.append(f"  {name}  sha256 {digest[:12]}  "
                         + ("LATE: after its due date" if name in late else "on time"))
        return "\n".join(lines)


def submit(*chapters, folder=None) -> Receipt:
    """Hand in chapter files to the course hub; returns the hub's receipt.

    Parameters
    ----------
    *chapters : int or str
        Chapters to hand in (``2``, ``"2"``, ``"ch02"``); none: every ``chNN.py`` in the folder.
    folder : path, optional
        Where the files are (see the module docstring for the default).
    """
    _endpoint()
    files = gather(chapters, folder)
    reply = _request("api/handin", {"files": {n: d.decode("utf-8", errors="surrogateescape")
                                              for n, d in files.items()}})
    return Receipt(reply)


def history() -> list:
    """Every hand-in of yours that the hub has, oldest first."""
    return [Receipt(r) for r in _request("api/handins")]


def fetch_feedback(home=None) -> bool:
    """Copy feedback kept by the hub's store into ``~/feedback/`` (where the instructor could not
    write into homes, e.g. on Kubernetes); true if there was any."""
    files = _request("api/feedback")
    if not files:
        return False
    folder = Path(home or Path.home()) / "feedback"
    folder.mkdir(exist_ok=True)
    for name, text in files.items():
        if re.fullmatch(r"[\w.-]+", name) and not name.startswith("."):
            (folder / name).write_text(text, encoding="utf-8")
    return True


def feedback(home=None):
    """The returned ``feedback.md`` (shown as Markdown in a notebook), or a note that none is back."""
    path = Path(home or Path.home()) / "feedback" / "feedback.md"
    if not path.is_file() and os.environ.get(ENV_URL):
        try:
            fetch_feedback(home)
        except SubmitError:
            pass
    text = path.read_text(encoding="utf-8") if path.is_file() else \
        "No feedback has been returned yet."
    shell = sys.modules["IPython"].get_ipython() if "IPython" in sys.modules else None
    if getattr(shell, "kernel", None) is not None:  # in a notebook: rendered
        from IPython.display import Markdown
        return Markdown(text)
    return text


def main(args) -> int:
    """``cvlib submit [CHAPTER ...] [--dir DIR] [--list]`` and ``cvlib feedback``."""
    try:
        if args.command == "feedback":
            print(feedback())
            return 0
        if getattr(args, "list", False):
            for r in history():
                print(repr(r))
            return 0
        print(repr(submit(*args.chapters, folder=args.dir)))
        return 0
    except (SubmitError, ValueError) as exc:
        print(f"cvlib {args.command}: {exc}", file=sys.stderr)
        return 1
