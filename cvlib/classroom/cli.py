"""``cvlib hub ...``: the instructor's commands for the course hub.

::

    cvlib hub start --course course.toml [--state DIR] [--port N] [--background]
    cvlib hub stop                       stop a --background hub (servers stop with it)
    cvlib hub students add NAME...       create hub users (the class list is read at start)
    cvlib hub collect OUT                OUT/submissions/NAME/chNN.py (latest), OUT/handins.csv
    cvlib hub return GRADED              GRADED/NAME/feedback.md, results.json -> ~NAME/feedback/
    cvlib hub grade OUT [--chapters 2,3] collect, `cvlib grade --batch`, return, in one go
                                         (the course's due dates and late policy applied)
    cvlib hub remove-users               delete the course's Unix accounts and homes
"""
from __future__ import annotations

import argparse
import csv
import json
import os
import pwd
import subprocess
import sys
from pathlib import Path

from . import hub
from .course import USERNAME, Course
from .exchange import Store, write_manifest


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--state", help="the hub's state folder (default /srv/cvlib-hub as root, "
                                   ".hub/ otherwise)")
    sub = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    a = sub.add_parser("start", help="start the hub for the course")
    a.add_argument("--course", required=True, help="the course file (course.toml)")
    a.add_argument("--port", type=int, help="the port students open (default: [hub] port, 8000)")
    a.add_argument("--home-root", help="where the students' homes go (default /home)")
    a.add_argument("--release", help="use this built student release instead of building one")
    a.add_argument("--background", action="store_true", help="return once the hub answers")
    sub.add_parser("stop", help="stop a hub started with --background")
    a = sub.add_parser("students", help="manage the class")
    a.add_argument("verb", choices=("add", "list"))
    a.add_argument("names", nargs="*")
    a = sub.add_parser("collect", help="the latest hand-in of every student, for the grader")
    a.add_argument("out")
    _away_from_hub(a)
    a = sub.add_parser("return", help="each student's feedback.md and score into their home")
    a.add_argument("graded", help="the --out folder of `cvlib grade --batch`")
    a.add_argument("--handins", help="handins.csv of the collection (adds late notes)")
    _away_from_hub(a)
    a = sub.add_parser("grade", help="collect, grade (sandboxed) and return")
    a.add_argument("out")
    a.add_argument("--chapters", help="chapters to grade, e.g. 2,3")
    a.add_argument("--jobs", type=int, default=2)
    a.add_argument("--config", help="an assignment file for the grader (points, due dates, late "
                                    "policy; default: the course file's [due] and [late])")
    _away_from_hub(a)
    sub.add_parser("remove-users", help="delete the course's Unix accounts and their homes")


def _away_from_hub(a) -> None:
    a.add_argument("--store", help="a copy of a hub's store (e.g. from a Zero to JupyterHub hub "
                                   "pod) instead of this machine's hub; homes are not touched")
    a.add_argument("--course", help="the course file, with --store")


def _settings(args) -> dict:
    if getattr(args, "store", None):
        if not args.course:
            raise SystemExit("cvlib hub: --store needs --course")
        return {"root": False, "store": args.store, "home_root": None,
                "course": Course.load(args.course).to_json()}
    return hub.load_settings(args.state or hub.default_state())


def _store(s: dict) -> Store:
    return Store(s["store"], Course.from_json(s["course"]))


def collect(s: dict, out: Path) -> list[dict]:
    out = Path(out)
    if (out / "submissions").exists():
        raise SystemExit(f"cvlib hub collect: {out / 'submissions'} exists; give a new folder")
    rows = _store(s).collect(out / "submissions")
    write_manifest(rows, out / "handins.csv")
    late = sum(r["late"] for r in rows)
    print(f"collected {len(rows)} files of {len({r['student'] for r in rows})} students into "
          f"{out / 'submissions'} ({late} handed in late); manifest {out / 'handins.csv'}")
    return rows


def _late_note(rows, student) -> str:
    mine = [r for r in rows if r["student"] == student]
    if not mine:
        return ""
    lines = ["## Hand-in", ""]
    for r in mine:
        late = str(r["late"]) in ("True", "true", "1")
        lines.append(f"- `{r['file']}` handed in {r['time']}" + (" **(late)**" if late else ""))
    return "\n".join(lines) + "\n\n"


def return_feedback(s: dict, graded: Path, handins: Path | None = None) -> list[str]:
    """Copy each graded student's feedback.md and score into their home's ``feedback/``."""
    graded = Path(graded)
    rows = list(csv.DictReader(open(handins))) if handins and Path(handins).is_file() else []
    store, done = _store(s), []
    for folder in sorted(p for p in graded.iterdir() if p.is_dir()):
        name = folder.name
        if not USERNAME.match(name) or not (folder / "results.json").is_file():
            continue
        results = json.loads((folder / "results.json").read_text())
        score = {"score": results.get("score"),
                 "max_score": sum(t.get("max_score", 0) for t in results.get("tests", []))}
        feedback = _late_note(rows, name) + (folder / "feedback.md").read_text(encoding="utf-8")
        files = {"feedback.md": feedback.encode(), "results.json": (folder / "results.json")
                 .read_bytes(), "score.json": (json.dumps(score) + "\n").encode()}
        store.keep_feedback(name, files)
        home = _home(s, name)
        if home is None:
            continue
        owner = pwd.getpwnam(name) if s["root"] else None
        _write_into(home, "feedback", files, owner)
        done.append(name)
    print(f"returned feedback to {len(done)} students")
    return done


def _home(s: dict, name: str) -> Path | None:
    if s["root"]:
        try:
            home = Path(pwd.getpwnam(name).pw_dir)
        except KeyError:
            return None
    elif s["home_root"]:
        home = Path(s["home_root"]) / name
    else:
        return None  # a store away from its hub: the students fetch it (cvlib.feedback())
    return home if home.is_dir() else None


def _write_into(home: Path, sub: str, files: dict, owner) -> None:
    """Write `files` into ``home/sub`` without following any link the student may have put there.

    The folder is opened with ``O_NOFOLLOW`` (a symlink in its place is removed first) and the
    files are created relative to that open folder, so root never writes outside it.
    """
    path = home / sub
    if path.is_symlink() or (path.exists() and not path.is_dir()):
        path.unlink()
    path.mkdir(exist_ok=True)
    dfd = os.open(path, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW)
    try:
        if owner:
            os.fchown(dfd, owner.pw_uid, owner.pw_gid)
        for fname, data in files.items():
            try:
                os.unlink(fname, dir_fd=dfd)
            except FileNotFoundError:
                pass
            fd = os.open(fname, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o644,
                         dir_fd=dfd)
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
                if owner:
                    os.fchown(fh.fileno(), owner.pw_uid, owner.pw_gid)
    finally:
        os.close(dfd)


def main(args) -> int:
    if args.action == "start":
        if not Path(args.course).is_file():
            print(f"cvlib hub: no course file {args.course}; start from the example: "
                  "cp tools/hub/course.example.toml course.toml (then edit it)", file=sys.stderr)
            return 2
        course = Course.load(args.course)
        s = hub.start(course, args.state, args.port, args.home_root,
                      Path(args.release) if args.release else None, args.background)
        if args.background:
            print(f"cvlib hub: running (pid {s['pid']}); `cvlib hub stop` stops it")
        return 0
    if args.action == "stop":
        hub.stop(args.state)
        return 0
    s = _settings(args)
    if args.action == "students":
        if args.verb == "add":
            bad = [n for n in args.names if not USERNAME.match(n)]
            if bad:
                print(f"cvlib hub students: not valid user names: {bad}", file=sys.stderr)
                return 2
            hub.api(s, "users", "POST", {"usernames": args.names})
            print(f"added {len(args.names)} users")
        for user in hub.api(s, "users"):
            if args.verb == "list":
                print(user["name"], "admin" if user.get("admin") else "")
        return 0
    if args.action == "collect":
        collect(s, Path(args.out))
        return 0
    if args.action == "return":
        return_feedback(s, Path(args.graded), Path(args.handins) if args.handins else None)
        return 0
    if args.action == "grade":
        out = Path(args.out)
        collect(s, out)
        config = Path(args.config) if args.config else out / "assignment.toml"
        if not args.config:  # the course's due dates and late policy, for the grader
            chapters = [int(c) for c in args.chapters.split(",")] if args.chapters else None
            config.write_text(Course.from_json(s["course"]).assignment_toml(chapters))
        cmd = [sys.executable, "-m", "cvlib", "grade", "--batch", str(out / "submissions"),
               "--out", str(out / "graded"), "--jobs", str(args.jobs), "--no-progress",
               "--config", str(config), "--times", str(out / "handins.csv")]
        if args.chapters:
            cmd += ["--chapters", args.chapters]
        r = subprocess.run(cmd)
        if r.returncode != 0:
            print("cvlib hub grade: the grader failed; nothing returned", file=sys.stderr)
            return r.returncode
        return_feedback(s, out / "graded", out / "handins.csv")
        return 0
    if args.action == "remove-users":
        if not s["root"]:
            print("cvlib hub: not root, there are no course accounts to remove")
            return 0
        hub.remove_users(s)
        return 0
    return 2
