"""The ``cvlib`` command (also ``python -m cvlib``).

Subcommands::

    cvlib doctor              compare the installed environment with environment.txt
    cvlib coverage            which numbered items of the book the project covers, per chapter
    cvlib where ID            where an item (fig-3.22, alg-4.1, ex-2.1 ...) is covered
    cvlib progress [DIR]      which exercises of DIR/chNN.py pass their self-checks
    cvlib generate [--check]  write exercises/ from solutions/ (or check it is up to date)
    cvlib run-notebooks NB..  execute notebooks in place, storing their outputs
    cvlib grade SUB --out DIR grade a submission (folder or chNN.py) in a sandbox
    cvlib grade --batch SUBS --out DIR [--jobs N]   grade every student folder of SUBS
    cvlib gradescope --out ZIP [--config A.toml]   the Gradescope autograder zip
    cvlib release OUT         build the student bundle in OUT and verify it
    cvlib submit [N ...]      hand in chNN.py files to the course hub (in a hub server)
    cvlib feedback            show the feedback the instructor returned
    cvlib hub ACTION          the course's JupyterHub: start, stop, collect, grade, return ...

The student release has no solutions and no grader: there ``cvlib --help`` lists only what a
student can use (doctor, coverage, where, progress, run-notebooks, submit, feedback).
"""
from __future__ import annotations

import argparse
import importlib
import sys


def _coverage(args) -> int:
    from . import book
    table = book.coverage(args.chapter)
    kinds = book.KINDS
    header = f"{'chapter':<8}" + "".join(f"{book.KIND_NAMES[k]:>13}" for k in kinds)
    print(header)
    print("-" * len(header))
    totals = {k: [0, 0] for k in kinds}
    for chapter in sorted(table):
        row = f"{chapter:<8}"
        for k in kinds:
            c, t = table[chapter].get(k, (0, 0))
            totals[k][0] += c
            totals[k][1] += t
            row += f"{(f'{c}/{t}' if t else '-'):>13}"
        print(row)
    print("-" * len(header))
    print(f"{'all':<8}" + "".join(f"{f'{c}/{t}':>13}" for c, t in totals.values()))
    if book.student_edition():
        print("\n(exercises: those the edition sets, each with its notebook and the file you "
              "edit; `cvlib progress` shows which of yours pass their self-checks)")
    if args.missing:
        print()
        for iid, reason in book.missing(args.chapter):
            print(f"{iid:<12} {reason}")
    covered = sum(c for c, _ in totals.values())
    wanted = sum(t for _, t in totals.values())
    return 1 if args.strict and covered < wanted else 0


def _progress(args) -> int:
    from . import checks
    from .book import ROOT
    from pathlib import Path
    folder = Path(args.folder) if args.folder else (
        Path("exercises") if Path("exercises").is_dir() else ROOT / "exercises")
    if args.chapter:
        shown = checks.chapter_progress(args.chapter, folder=folder)
    else:
        shown = checks.book_progress(folder=folder)
    print(f"(the self-checks of {folder}/chNN.py)\n{shown}")
    chapters = [shown] if args.chapter else shown.chapters
    return 1 if any(c.problem is not None for c in chapters) else 0  # 1: a file does not load


def _where(args) -> int:
    from . import book
    try:
        print(book.where(args.id))
    except ValueError as exc:
        print(exc, file=sys.stderr)
        return 2
    return 0


def _instructor(module: str):
    """Run an instructor's command, which the student bundle does not include."""
    def run(args):
        try:
            mod = importlib.import_module(module)
        except ModuleNotFoundError:
            print(f"`cvlib {args.command}` is an instructor's command: this copy of cvlib has no "
                  "grader (the student bundle leaves it out)", file=sys.stderr)
            return 2
        return mod.main(args)
    return run


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="cvlib", description="Ballard & Brown, executable.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("doctor", help="compare the installed environment with environment.txt")
    p.add_argument("--environment", help="a requirements file other than environment.txt")
    p.set_defaults(run=lambda a: importlib.import_module("cvlib.doctor").main(a))

    p = sub.add_parser("coverage", help="the registry's per-chapter coverage table")
    p.add_argument("--chapter", type=int, choices=range(1, 7), metavar="N")
    p.add_argument("--missing", action="store_true", help="also list what is not covered")
    p.add_argument("--strict", action="store_true", help="exit 1 if anything is missing")
    p.set_defaults(run=_coverage)

    p = sub.add_parser("where", help="where the project covers a numbered item")
    p.add_argument("id", help="an item id: sec-2.2.4, fig-3.22, table-4.2, alg-4.1, ex-2.1")
    p.set_defaults(run=_where)

    p = sub.add_parser("progress", help="which exercises pass their self-checks, per chapter",
                       description="Run the public self-checks on DIR/chNN.py (default "
                                   "exercises/) and show, per chapter, which exercises pass.")
    p.add_argument("folder", nargs="?", metavar="DIR", help="the folder of your chNN.py files")
    p.add_argument("--chapter", type=int, choices=range(2, 7), metavar="N")
    p.set_defaults(run=_progress)

    p = sub.add_parser("run-notebooks", help="execute notebooks in place, storing outputs")
    p.add_argument("notebooks", nargs="+", metavar="NOTEBOOK")
    p.add_argument("--timeout", type=int, default=600, help="seconds per cell (default 600)")
    p.set_defaults(run=lambda a: importlib.import_module("cvlib.notebooks").main(a))

    p = sub.add_parser("submit", help="hand in chapter files to the course hub",
                       description="Hand in chNN.py files from your server on the course's "
                                   "JupyterHub; the hub records the time.")
    p.add_argument("chapters", nargs="*", metavar="CHAPTER",
                   help="chapters to hand in (2, ch02, ch02.py); none: every chNN.py")
    p.add_argument("--dir", help="the folder holding the files (default: here if it has chNN.py "
                                 "files, else ~/course/exercises)")
    p.add_argument("--list", action="store_true", help="list your hand-ins instead")
    p.set_defaults(run=lambda a: importlib.import_module("cvlib.classroom.client").main(a))

    p = sub.add_parser("feedback", help="show the feedback the instructor returned")
    p.set_defaults(run=lambda a: importlib.import_module("cvlib.classroom.client").main(a))

    if not _student():
        _instructor_commands(sub)
    return parser


def _student() -> bool:
    from .book import student_edition
    return student_edition()


def _instructor_commands(sub) -> None:
    """generate, grade, release: the maintainers' and instructors' commands (not in the
    student release, which has no solutions and no grader)."""
    p = sub.add_parser("generate", help="write exercises/ (stubs, notebooks) from solutions/")
    p.add_argument("--check", action="store_true",
                   help="regenerate into a temporary folder and fail on any difference")
    p.set_defaults(run=lambda a: importlib.import_module("cvlib.exercises").main(a))

    p = sub.add_parser("grade", help="grade a submission (or --batch a folder of them)",
                       description="Run the hidden tests on student code in a sandbox and write "
                                   "Gradescope results.json, feedback.md (and gradebook.csv).")
    p.add_argument("submission", metavar="SUBMISSION",
                   help="a folder holding chNN.py files, or one chNN.py; with --batch, a folder "
                        "with one subfolder per student")
    p.add_argument("--out", required=True, metavar="DIR", help="where to write the results")
    p.add_argument("--batch", action="store_true", help="SUBMISSION is a folder of submissions")
    p.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="grading processes in parallel (--batch; default 1)")
    p.add_argument("--chapters", metavar="N,M",
                   help="chapters to grade (default: a chNN.py file's own chapter, otherwise "
                        "every chapter with hidden tests)")
    p.add_argument("--config", metavar="ASSIGNMENT.toml",
                   help="the assignment: chapters/exercises, points per exercise, due date, "
                        "late policy, limits (see 'Grading a course' in the README); options "
                        "given here win over it")
    p.add_argument("--times", metavar="CSV",
                   help="submission times (columns student, submitted_at) for the late policy")
    p.add_argument("--student", action="append", metavar="NAME",
                   help="with --batch: regrade only this student (repeatable); the others' "
                        "results in --out are kept and the gradebook is rebuilt")
    p.add_argument("--manual", metavar="SCORES.csv",
                   help="merge manually graded written answers (student, exercise, points) "
                        "into the results and the gradebook in --out")
    p.add_argument("--time", type=float, default=None, metavar="SECONDS",
                   help="wall-clock limit on student code per test (default 10)")
    p.add_argument("--time-scale", type=float, default=None, metavar="FACTOR",
                   help="where the model solutions are at hand, a test's limit is FACTOR times "
                        "what the solution takes in it, at least 2 s and at most --time "
                        "(default 20; 0: --time for every test)")
    p.add_argument("--budget", type=float, default=None, metavar="SECONDS",
                   help="wall-clock limit on a whole submission's grading (default 300, half a "
                        "hosted autograder's usual 10 minutes): results are always written "
                        "within it, and tests it leaves no time for say so")
    p.add_argument("--memory", default=None, metavar="SIZE",
                   help="address-space limit of the student's process (default 2G)")
    p.add_argument("--isolation", default="auto", choices=("auto", "full", "userns", "process"),
                   help="sandbox level (default: the best available; see cvlib/grading/README.md)")
    p.add_argument("--visibility", default="visible",
                   choices=("visible", "hidden", "after_due_date", "after_published"),
                   help="Gradescope visibility of the test results")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(run=_instructor("cvlib.grading.grade"))

    p = sub.add_parser("gradescope", help="build the Gradescope autograder zip",
                       description="Write the zip Gradescope builds an autograder from: setup.sh, "
                                   "run_autograder, the grader, the hidden tests and the "
                                   "assignment file (no solutions).")
    p.add_argument("--out", required=True, metavar="ZIP", help="the zip to write")
    p.add_argument("--config", metavar="ASSIGNMENT.toml", help="the assignment file")
    p.add_argument("--chapters", metavar="N,M", help="without --config: the chapters to grade")
    p.add_argument("--isolation", default="auto", choices=("auto", "full", "userns", "process"),
                   help="the sandbox level run_autograder asks for (default auto, which refuses "
                        "to grade without namespaces; see cvlib/grading/README.md)")
    p.set_defaults(run=_instructor("cvlib.grading.gradescope"))

    p = sub.add_parser("release", help="build and verify the student bundle",
                       description="Copy what students get (book, exercises, cvlib, environment, "
                                   "Makefile, README) into OUT and prove that no solution and no "
                                   "hidden test is inside.")
    p.add_argument("out", metavar="OUT", help="an empty or new folder")
    p.add_argument("--verify", choices=("quick", "full", "none"), default="quick",
                   help="quick: scan, collect the tests, run the exercise notebooks; full: also "
                        "run the bundle's whole test suite (default quick)")
    p.set_defaults(run=_instructor("cvlib.grading.release"))

    p = sub.add_parser("hub", help="the course's JupyterHub (instructors)",
                       description=importlib.import_module("cvlib.classroom").__doc__.split(
                           "\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    importlib.import_module("cvlib.classroom.cli").add_arguments(p)
    p.set_defaults(run=lambda a: importlib.import_module("cvlib.classroom.cli").main(a))


INSTRUCTOR_COMMANDS = ("generate", "grade", "release", "gradescope", "hub")


def main(argv=None) -> int:
    parser = build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    if _student() and argv and argv[0] in INSTRUCTOR_COMMANDS:
        print(f"cvlib: `cvlib {argv[0]}` is an instructor's command; the student release "
              "leaves it out (it has no solutions and no grader). Students: `cvlib --help` "
              "lists your commands; hand in with `cvlib submit` or as your course says.",
              file=sys.stderr)
        return 2
    args = parser.parse_args(argv)
    if not getattr(args, "run", None):
        parser.print_help()
        return 2
    return int(args.run(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
