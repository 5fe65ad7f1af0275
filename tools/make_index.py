"""Write book/index.ipynb, the book's front page, from the chapter notebooks present.

Run after adding or renaming a notebook (then execute it: `make notebooks NB=book/index.ipynb`).
"""
import json
import re
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
TITLES = {1: "Computer Vision", 2: "Image Formation", 3: "Early Processing",
          4: "Boundary Detection", 5: "Region Growing", 6: "Texture"}
PARTS = {1: "", 2: "Part I — Generalized Images", 4: "Part II — Segmented Images"}

INTRO = """# Ballard & Brown, *Computer Vision* (1982) — chapters 1–6, executable

This is an executable edition of the first six chapters of Dana H. Ballard and Christopher M.
Brown's *Computer Vision*: image formation, early processing, boundary detection, region growing
and texture. Every figure, table and algorithm of those chapters is reproduced here by code you
can read and change, and every end-of-chapter exercise can be worked and checked.

**How it is organised.** Each notebook below covers a group of sections, in book order. The
algorithms live in the library `cvlib` (one module per topic, e.g. `cvlib.edges`,
`cvlib.hough`); a notebook calls them, shows the figures, and pins what each figure shows with a
printed number, so that the book is also a test suite. The book's photographs are lost in our
source; where a caption says *synthetic*, a generated scene with known ground truth stands in.

**Reading it.** Run a notebook from the top (*Run → Run All Cells*). Change a parameter and run
the cell again. `cvlib.plot.source(cvlib.edges.sobel)` shows any function's code;
`cvlib.book.where("fig-3.22")` says where any numbered item is reproduced.

**Exercises.** The end-of-chapter exercises are in `exercises/` (one notebook and one Python file
per chapter). Write your answer in `exercises/chNN.py`; `cvlib.check("N.M")` in the exercise
notebook runs self-checks on it, `cvlib.check("N")` shows which exercises of Chapter N pass, and
`cvlib.check("all")` (or `cvlib progress` in a terminal) your progress through the book.
"""

START = """## Where to start

**Set up.** With Python 3.11 and `make`: `make lab` creates the environment on first use (a few
minutes, once), starts JupyterLab and prints the address of this page. The notebooks open with
their results already shown, so you can read before you run anything.

**What you need to know.** Python with numpy arrays (indexing, slicing, broadcasting), linear
algebra (vectors, matrices, least squares), and calculus to partial derivatives; Chapters 2 and 3
use complex numbers and the Fourier transform, Chapter 4 graphs and shortest paths, Chapter 5
some probability. Each notebook explains its mathematics as it goes, so a gap can be filled on
the way.

**Where to begin.** Read Chapter 1 (an overview, half an hour), then the chapters in order:
each builds on the ones before (Chapter 3's edges feed Chapter 4; Chapter 5 uses Chapter 3's
filters; Chapter 6 returns to the Fourier tools of Chapter 2). To sample the book, read the first
notebook of each chapter. Work each exercise after the section it names (the table below):
the exercise notebook states it, your answer goes into `exercises/chNN.py`.

**Your work is kept apart from the book.** What Lab saves of these notebooks goes to
`my-notebooks/`, never into the files of the book, so updating the book never conflicts with
your work; `make reset-book` forgets those copies. After a kernel restart (*Kernel → Restart*),
run a notebook from the top again; in an exercise notebook a self-check cell also runs on its
own.
"""

#: Reading speed behind the time estimates: words of prose a minute, and minutes per code cell.
WORDS_PER_MINUTE, MINUTES_PER_CELL = 120, 0.5


def headings(path):
    nb = json.loads(path.read_text())
    for cell in nb["cells"]:
        if cell["cell_type"] == "markdown":
            for m in re.finditer(r"^##\s+(\d(?:\.\d+)+)\s+(.*)$", "".join(cell["source"]), re.M):
                yield m.group(1), m.group(2).strip()


def reading_minutes(paths) -> float:
    """Minutes to read notebooks: their prose at WORDS_PER_MINUTE, plus each code cell."""
    words = cells = 0
    for path in paths:
        for cell in json.loads(path.read_text())["cells"]:
            if cell["cell_type"] == "markdown":
                words += len("".join(cell["source"]).split())
            else:
                cells += 1
    return words / WORDS_PER_MINUTE + cells * MINUTES_PER_CELL


def _hours(minutes: float) -> str:
    quarters = max(1, round(minutes / 15))
    return f"{quarters * 15} min" if quarters < 4 else f"{quarters / 4:g} h"


def section_owner(notebooks) -> dict:
    """Section number ("2.2.4") -> the book notebook whose heading opens it (the first one)."""
    owner = {}
    for p in notebooks:
        for number, _ in headings(p):
            owner.setdefault(number, p)
    return owner


def exercise_places(chapter: int, owner: dict) -> list[tuple[str, str, str | None]]:
    """(exercise, the part of the book it practises, the notebook of that part) for each exercise
    of the chapter: the first "§N.M" of its statement, else the section of the first figure,
    table, algorithm or equation it names, else the chapter."""
    path = ROOT / "exercises" / f"ch{chapter:02d}.ipynb"
    if not path.exists():
        return []
    out, seen = [], set()
    for cell in json.loads(path.read_text())["cells"]:
        tags = [t for t in cell.get("metadata", {}).get("tags", []) if t.startswith("ex-")]
        if cell["cell_type"] != "markdown" or not tags or tags[0] in seen:
            continue
        seen.add(tags[0])
        text = "".join(cell["source"])
        m = re.search(r"§\s*(\d+(?:\.\d+)+)", text)
        number = m.group(1) if m else None
        while number and number not in owner and "." in number:
            number = number.rsplit(".", 1)[0]  # §2.2.6 -> 2.2 if 2.2.6 has no heading of its own
        if number in owner:
            out.append((tags[0][3:], f"§{number}", owner[number].name))
            continue
        m = re.search(r"(Fig(?:ure)?s?\.?|Algorithm|Table|Eqs?\.?)\s*(\d+)\.(\d+)", text)
        where = None
        if m:
            word = {"F": "fig", "A": "alg", "T": "table"}.get(m.group(1)[0])
            number = f"{m.group(2)}.{m.group(3)}"
            where = (_registered_notebook(f"{word}-{number}") if word else
                     _notebook_with_equation(number, owner.values()))
        ref = f"{m.group(1).rstrip('s.')}. {m.group(2)}.{m.group(3)}" if m else f"Chapter {chapter}"
        out.append((tags[0][3:], ref.replace("Algorithm.", "Algorithm").replace("Table.", "Table"),
                    where))
    return out


def _notebook_with_equation(number: str, notebooks) -> str | None:
    """The first book notebook whose prose numbers equation `number`: "(3.35)" or "Eq. 3.35"."""
    pattern = re.compile(rf"(?:\\tag\{{|\(|Eqs?\.\s*){re.escape(number)}(?![\d])")
    for path in sorted(set(notebooks)):
        for cell in json.loads(path.read_text())["cells"]:
            if cell["cell_type"] == "markdown" and pattern.search("".join(cell["source"])):
                return path.name
    return None


def _registered_notebook(item_id: str) -> str | None:
    import tomllib
    for toml in sorted((ROOT / "cvlib" / "registry").glob("ch*.toml")):
        entry = tomllib.loads(toml.read_text()).get(item_id)
        if entry and entry.get("notebook", "").startswith("book/"):
            return Path(entry["notebook"]).name
    return None


def learning_path(notebooks) -> list[str]:
    owner = section_owner(notebooks)
    lines = [START, "## The path through the book", "",
             f"Reading times are estimates from the notebooks' length ({WORDS_PER_MINUTE} words "
             f"of prose a minute and {MINUTES_PER_CELL:g} min per code cell, for running it and "
             "looking at the result); the exercises take extra time.", "",
             "| Chapter | Notebooks | Reading | Exercises |", "|---|---|---|---|"]
    rows = []
    for chapter in range(1, 7):
        mine = [p for p in notebooks if p.name.startswith(f"ch{chapter:02d}")]
        if not mine:
            continue
        places = exercise_places(chapter, owner)
        ex = (f"[{places[0][0]}–{places[-1][0]}](../exercises/ch{chapter:02d}.ipynb)"
              if places else "none")
        lines.append(f"| {chapter} {TITLES[chapter]} | {len(mine)} | "
                     f"{_hours(reading_minutes(mine))} | {ex} |")
        rows += [f"| [{e}](../exercises/ch{chapter:02d}.ipynb) | {ref} | "
                 + (f"[{nb[:-6]}]({nb})" if nb else "the chapter") + " |"
                 for e, ref, nb in places]
    if rows:
        lines += ["", "Each exercise practises one part of the book; read that part first:", "",
                  "| Exercise | practises | read first |", "|---|---|---|"] + rows
    return lines + [""]


def main():
    notebooks = sorted(p for p in (ROOT / "book").glob("ch*.ipynb"))
    lines = [INTRO] + learning_path(notebooks) + ["## Contents", ""]
    for chapter in range(1, 7):
        mine = [p for p in notebooks if p.name.startswith(f"ch{chapter:02d}")]
        if PARTS.get(chapter):
            lines += [f"### {PARTS[chapter]}", ""]
        if not mine:
            lines += [f"**Chapter {chapter} — {TITLES[chapter]}** (in preparation)", ""]
            continue
        lines += [f"**Chapter {chapter} — {TITLES[chapter]}**", ""]
        for p in mine:
            secs = "; ".join(f"{n} {t}" for n, t in headings(p))
            lines.append(f"- [{p.stem}]({p.name}): {secs}")
        lines.append("")
    nb = nbformat.v4.new_notebook()
    nb.metadata = {"kernelspec": {"name": "python3", "display_name": "Python 3 (ipykernel)",
                                  "language": "python"}, "language_info": {"name": "python"}}
    nb.cells = [nbformat.v4.new_markdown_cell("\n".join(lines)),
                nbformat.v4.new_code_cell("import cvlib\ncvlib.book.summary()")]
    nbformat.write(nb, ROOT / "book" / "index.ipynb")
    print(f"wrote book/index.ipynb ({len(notebooks)} chapter notebooks)")


if __name__ == "__main__":
    main()
