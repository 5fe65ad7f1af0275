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
notebook runs self-checks on it.
"""


def headings(path):
    nb = json.loads(path.read_text())
    for cell in nb["cells"]:
        if cell["cell_type"] == "markdown":
            for m in re.finditer(r"^##\s+(\d(?:\.\d+)+)\s+(.*)$", "".join(cell["source"]), re.M):
                yield m.group(1), m.group(2).strip()


def main():
    notebooks = sorted(p for p in (ROOT / "book").glob("ch*.ipynb"))
    lines = [INTRO, "## Contents", ""]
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
