"""Build the static HTML edition of the book: ``make site`` (Jupyter Book 1.x, offline).

The site is built from the outputs stored in the notebooks; no kernel runs. Everything that
changes as the book grows is generated here at every build, from the notebooks themselves and
the registry (:mod:`cvlib.book`), so a new chapter appears without an edit:

- ``_toc.yml``: one part per chapter (its ``book/chNN_*.ipynb`` in book order), the exercise
  notebooks, and the figure index;
- ``index.md``: the front page, listing every chapter with its sections (linked where a
  notebook covers them, marked "not yet" where none does);
- ``figures.md``: the figure index, every figure, table and algorithm of the registry linked to
  the cell that reproduces it (or listed as not yet covered);
- the notebooks, copied with a MyST target before each section heading and before each tagged
  cell (``(fig-3.22)=``), the alt text of every figure taken from its caption (the markdown cell
  above it: "### Figure N.M — title", then the caption), and explorers' widget outputs replaced
  by a note (a static page cannot run a kernel).

Fixed parts live in ``site/``: ``_config.yml``, ``intro.md`` and ``_static/``. Sources are staged
in ``OUT/_build/src`` (only files whose content changed are rewritten, so Sphinx rebuilds
incrementally) and the HTML goes to ``OUT/_build/html``.

    python tools/build_site.py                 # the whole book into site/_build/html
    python tools/build_site.py --reduced --out test-output/site   # one notebook per chapter
"""
from __future__ import annotations

import argparse
import hashlib
import json
import re
import shutil
import subprocess
import sys
import time
import urllib.parse
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SITE = ROOT / "site"
sys.path.insert(0, str(ROOT))

from cvlib import book  # noqa: E402  (the registry: items, titles, what covers them)
from cvlib.notebooks import _has_image, _tags  # noqa: E402  (cell helpers of the book's lint)
from cvlib.notebooks import _source as _text  # noqa: E402

#: The book's chapter titles (Ballard & Brown 1982); the notebooks supply everything else.
CHAPTERS = {1: "Computer Vision", 2: "Image Formation", 3: "Early Processing",
            4: "Boundary Detection", 5: "Region Growing", 6: "Texture"}
KIND_WORDS = {"fig": "Figure", "table": "Table", "alg": "Algorithm"}
INDEXED_KINDS = ("fig", "table", "alg")
ITEM_TAG = re.compile(r"^(fig|table|alg|ex)-(\d+\.\d+)$")
EXPLORER_MIME = "application/vnd.jupyter.widget-view+json"
EXPLORER_NOTE = ("Interactive explorer: its sliders need a running kernel. Open this notebook "
                 "in JupyterLab (`make lab`) to use it; the static figure above shows the same "
                 "idea.")


# --- reading the notebooks -----------------------------------------------------------------

def plain(markdown: str) -> str:
    """Markdown/LaTeX source as plain text for alt attributes (emphasis, code, links, $ gone)."""
    s = re.sub(r"!\[([^\]]*)\]\([^)]*\)", r"\1", markdown)
    s = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", s)
    s = re.sub(r"^#+\s*", "", s, flags=re.M)
    s = re.sub(r"\$\$?|\\[()\[\]]", "", s)
    s = re.sub(r"\\(?:mathrm|text|mathbf|operatorname)\{([^}]*)\}", r"\1", s)
    s = re.sub(r"(\*\*|__|\*|`)", "", s)
    s = re.sub(r"<[^>]+>", "", s)
    return re.sub(r"\s+", " ", s).strip()


def heading_items(line: str) -> list[str]:
    """Item ids a heading line names: "### Figures 2.3 and 2.4 — ..." -> fig-2.3, fig-2.4."""
    m = re.match(r"^#{1,6}\s*(Figures?|Tables?|Algorithms?)\s+([0-9.,\s&and–-]+)", line)
    if not m:
        return []
    kind = {"F": "fig", "T": "table", "A": "alg"}[m.group(1)[0]]
    return [f"{kind}-{n}" for n in re.findall(r"\d+\.\d+", m.group(2))]


@dataclass
class Notebook:
    """A book notebook as the site sees it."""
    path: Path                      # in the project
    rel: str                        # e.g. "book/ch03_2_filtering.ipynb"
    title: str
    chapter: int | None
    sections: dict = field(default_factory=dict)   # "2.2.1" -> heading text
    items: dict = field(default_factory=dict)      # "fig-2.1" -> code cell index
    captions: dict = field(default_factory=dict)   # "fig-2.1" -> "Figure 2.1 — title. caption"
    titles: dict = field(default_factory=dict)     # "fig-2.1" -> "title" (from the heading)
    images: dict = field(default_factory=dict)     # "fig-2.1" -> base64 PNG of its first image

    @property
    def doc(self) -> str:
        return self.rel[:-len(".ipynb")]


def read_notebook(path: Path) -> Notebook:
    nb = json.loads(path.read_text(encoding="utf-8"))
    rel = path.relative_to(ROOT).as_posix()
    m = re.match(r"ch(\d\d)", path.name)
    info = Notebook(path, rel, path.stem, int(m.group(1)) if m else None)
    cells = nb.get("cells", [])
    for i, cell in enumerate(cells):
        text = _text(cell)
        if cell.get("cell_type") == "markdown":
            for line in text.splitlines():
                h = re.match(r"^(#{1,6})\s*(?:§\s*)?(\d+(?:\.\d+)+)\s+(.*)$", line)
                if h and len(h.group(1)) >= 2:
                    info.sections.setdefault(h.group(2), h.group(3).strip())
                t = re.match(r"^#\s+(.+)$", line)
                if t and info.title == path.stem:
                    info.title = plain(t.group(1))
        elif cell.get("cell_type") == "code":
            for tag in _tags(cell):
                if ITEM_TAG.match(tag) and tag not in info.items:
                    info.items[tag] = i
                    png = next((o["data"]["image/png"] for o in cell.get("outputs", [])
                                if "image/png" in o.get("data", {})), None)
                    if png:
                        info.images[tag] = "".join(png) if isinstance(png, list) else png
                    caption, title = _caption_above(cells, i, tag)
                    if caption:
                        info.captions[tag], info.titles[tag] = caption, title
    return info


def _caption_above(cells, index: int, item_id: str) -> tuple[str | None, str | None]:
    """The caption of the item drawn by cell `index`: the nearest markdown cell above it whose
    heading names the item ("### Figure N.M — title" and the text after it)."""
    for j in range(index - 1, max(index - 6, -1), -1):
        if cells[j].get("cell_type") != "markdown":
            continue
        lines = _text(cells[j]).splitlines()
        for k, line in enumerate(lines):
            if item_id in heading_items(line):
                head = plain(line)
                title = re.split(r"\s+[—–-]\s+", head, maxsplit=1)
                rest = plain("\n".join(lines[k + 1:]))
                return (f"{head}. {rest}" if rest else head), (title[1] if len(title) > 1 else "")
    return None, None


# --- what goes into the site ---------------------------------------------------------------

def book_notebooks(reduced: bool = False) -> list[Path]:
    """book/chNN_*.ipynb in book order; with `reduced`, the first notebook of each chapter."""
    paths = sorted((ROOT / "book").glob("ch[0-9][0-9]_*.ipynb"))
    if reduced:
        first = {}
        for p in paths:
            first.setdefault(p.name[:4], p)
        paths = list(first.values())
    return paths


def exercise_notebooks() -> list[Path]:
    return sorted((ROOT / "exercises").glob("ch[0-9][0-9].ipynb"))


def locate(item_id: str, notebooks: list[Notebook]) -> Notebook | None:
    """The notebook (among those built) whose cell reproduces the item: the registry's claim if
    that notebook holds the tagged cell, else the first notebook that does."""
    entry = book.entries().get(item_id)
    holders = [nb for nb in notebooks if item_id in nb.items]
    for nb in holders:
        if entry is not None and entry.notebook == nb.rel:
            return nb
    return holders[0] if holders else None


def locate_section(number: str, notebooks: list[Notebook]) -> Notebook | None:
    entry = book.entries().get(f"sec-{number}")
    holders = [nb for nb in notebooks if number in nb.sections]
    for nb in holders:
        if entry is not None and entry.notebook == nb.rel:
            return nb
    return holders[0] if holders else None


# --- staging the notebooks ----------------------------------------------------------------

def _unlink_left_out(text: str, where: Path, left_out: set) -> str:
    """Markdown links to notebooks that this (reduced) build leaves out become plain text."""
    def repl(m):
        target = (where.parent / m.group(2).split("#")[0]).resolve()
        return m.group(1) if target in left_out else m.group(0)
    return re.sub(r"\[([^\]]+)\]\(([^)\s]+\.ipynb(?:#[^)]*)?)\)", repl, text)


def staged_notebook(info: Notebook, sec_owner: dict, item_owner: dict,
                    left_out: set = frozenset()) -> str:
    """The notebook's JSON for the site: anchors, alt texts, explorer notes."""
    nb = json.loads(info.path.read_text(encoding="utf-8"))
    cells = nb.get("cells", [])
    if left_out:
        for cell in cells:
            if cell.get("cell_type") == "markdown":
                cell["source"] = _unlink_left_out(_text(cell), info.path, left_out)
    # section anchors: "(sec-2.2.1)=" on the line before the heading
    for cell in cells:
        if cell.get("cell_type") != "markdown":
            continue
        out = []
        for line in _text(cell).splitlines():
            h = re.match(r"^(#{2,6})\s*(?:§\s*)?(\d+(?:\.\d+)+)\s", line)
            if h and sec_owner.get(h.group(2)) == info.rel:
                out.append(f"(sec-{h.group(2)})=")
                sec_owner[h.group(2)] = None  # one anchor per section
            out.append(line)
        cell["source"] = "\n".join(out)
    new_cells = []
    heading = info.title
    for cell in cells:
        if cell.get("cell_type") == "markdown":
            for line in _text(cell).splitlines():
                if line.startswith("#"):
                    heading = plain(line)
        if cell.get("cell_type") == "code":
            ids = [t for t in _tags(cell) if t in item_owner and item_owner[t] == info.rel]
            for i in ids:
                item_owner[i] = None
            above = new_cells[-1] if new_cells else None
            if ids and above is not None and above.get("cell_type") == "markdown":
                ids = _label_heading(above, ids)  # the "### Figure N.M" heading right above
            if ids:  # otherwise an anchor of its own, right before the cell
                new_cells.append({"cell_type": "markdown", "metadata": {},
                                  "source": "".join(f"({i})=\n" for i in ids)
                                  + '<span class="cvlib-anchor"></span>'})
            if any(EXPLORER_MIME in o.get("data", {}) for o in cell.get("outputs", [])):
                cell["outputs"] = [{"output_type": "stream", "name": "stdout",
                                    "text": EXPLORER_NOTE.replace("`", "")}]
            if _has_image(cell):
                fig = next((t for t in _tags(cell) if t.startswith("fig-")), None)
                alt = info.captions.get(fig) if fig else None
                if not alt:
                    alt = f"{KIND_WORDS['fig'] + ' ' + fig[4:] if fig else 'Figure'} ({heading})"
                meta = cell.setdefault("metadata", {})
                meta.setdefault("mystnb", {}).setdefault("image", {})["alt"] = _shorten(alt)
        new_cells.append(cell)
    consecutive_headings(new_cells)
    nb["cells"] = new_cells
    nb.get("metadata", {}).pop("widgets", None)
    return json.dumps(nb, indent=1, ensure_ascii=False) + "\n"


def consecutive_headings(cells: list) -> None:
    """Lift headings that skip a level (an H3 right under the H1) to the next level down, in
    place: Sphinx warns about each skip, and a skipped level is a gap in the page's outline."""
    last = 0
    for cell in cells:
        if cell.get("cell_type") != "markdown":
            continue
        out, fence = [], False
        for line in _text(cell).splitlines():
            if line.lstrip().startswith(("```", "~~~")):
                fence = not fence
            m = None if fence else re.match(r"^(#{1,6})(\s.*)$", line)
            if m:
                level = min(len(m.group(1)), last + 1)
                line, last = "#" * level + m.group(2), level
            out.append(line)
        cell["source"] = "\n".join(out)


def staged_exercises(path: Path) -> str:
    """An exercise notebook for the site: its headings made consecutive."""
    nb = json.loads(path.read_text(encoding="utf-8"))
    consecutive_headings(nb.get("cells", []))
    return json.dumps(nb, indent=1, ensure_ascii=False) + "\n"


def _shorten(text: str, limit: int = 700) -> str:
    """At most `limit` characters, cut at the end of a sentence (alt texts stay readable)."""
    if len(text) <= limit:
        return text
    cut = text.rfind(". ", 0, limit)
    return text[:cut + 1] if cut > 0 else text[:limit].rstrip() + "…"


def _label_heading(cell, ids: list[str]) -> list[str]:
    """Put MyST targets for `ids` before the heading of `cell` that names them; return the ids
    that no heading there names."""
    lines, out, left = _text(cell).splitlines(), [], list(ids)
    for line in lines:
        named = [i for i in left if i in heading_items(line)]
        out += [f"({i})=" for i in named] + [line]
        left = [i for i in left if i not in named]
    cell["source"] = "\n".join(out)
    return left


def linked_files(notebooks: list[Path]) -> list[Path]:
    """Project files (not notebooks) that the notebooks' markdown links to, e.g.
    ``[the code](../cvlib/hough.py)``: staged beside the notebooks, they become downloads."""
    found = set()
    for path in notebooks:
        nb = json.loads(path.read_text(encoding="utf-8"))
        for cell in nb.get("cells", []):
            if cell.get("cell_type") != "markdown":
                continue
            for target in re.findall(r"\]\(([^)\s#]+)(?:#[^)]*)?\)", _text(cell)):
                if re.match(r"^[a-z]+:", target) or target.startswith("/"):
                    continue
                file = (path.parent / urllib.parse.unquote(target)).resolve()
                if (file.is_file() and ROOT in file.parents and file.suffix != ".ipynb"
                        and ".venv" not in file.parts and file.stat().st_size < 1_000_000):
                    found.add(file)
    return sorted(found)


def _write(path: Path, content: str | bytes) -> bool:
    """Write `content` to `path` only if it differs (keeps Sphinx's incremental build)."""
    data = content.encode("utf-8") if isinstance(content, str) else content
    if path.exists() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    return True


# --- the generated pages -------------------------------------------------------------------

def _md(text: str) -> str:
    """Registry titles in a MyST table cell or list item (no pipes, balanced math)."""
    text = text.replace("|", "\\|").strip()
    return text.replace("$", "") if text.count("$") % 2 else text


def toc_yaml(notebooks: list[Notebook], exercises: list[Path], index_nb: Path | None) -> str:
    out = ["# GENERATED by tools/build_site.py from book/ and exercises/; do not edit.",
           "format: jb-book", "root: index", "parts:"]
    if index_nb is not None:
        out += ['- caption: "Start here"', "  chapters:", "  - file: book/index"]
    for ch in sorted({nb.chapter for nb in notebooks}):
        out += [f'- caption: "Chapter {ch}: {CHAPTERS.get(ch, "")}"', "  chapters:"]
        out += [f"  - file: {nb.doc}" for nb in notebooks if nb.chapter == ch]
    if exercises:
        out += ['- caption: "Exercises"', "  chapters:"]
        out += [f"  - file: exercises/{p.stem}" for p in exercises]
    out += ['- caption: "Reference"', "  chapters:", "  - file: figures"]
    return "\n".join(out) + "\n"


def index_md(notebooks: list[Notebook], exercises: list[Path], reduced: bool,
             index_nb_exists: bool = False) -> str:
    intro = (SITE / "intro.md").read_text(encoding="utf-8").strip()
    counts = {k: sum(1 for it in book.items(kind=k)
                     if locate(it.id, notebooks) is not None) for k in INDEXED_KINDS}
    totals = {k: len(book.items(kind=k)) for k in INDEXED_KINDS}
    out = ["# Ballard & Brown, *Computer Vision*: the executable edition", "", intro, ""]
    out += ["This edition reproduces " + ", ".join(
        f"{counts[k]} of the {totals[k]} {book.KIND_NAMES[k]}" for k in INDEXED_KINDS)
        + "; the {doc}`figure index <figures>` links each one to the cell that draws it.", ""]
    if index_nb_exists and not reduced:
        out += ["**Where to start:** {doc}`the book's front page <book/index>` says what you need "
                "to know first, how long each chapter takes to read, which part of the book each "
                "exercise practises, and how to set up the book to run it.", ""]
    if reduced:
        out += ["```{note}", "A reduced build (one notebook per chapter), made by the tests.",
                "```", ""]
    for ch in range(1, 7):
        nbs = [nb for nb in notebooks if nb.chapter == ch]
        out += [f"## Chapter {ch}: {CHAPTERS[ch]}", ""]
        if nbs:
            out += ["Notebooks:", ""] + [f"- {{doc}}`{_md(nb.title)} <{nb.doc}>`" for nb in nbs]
            out += ["", "Sections:", ""]
        else:
            out += ['<p class="cvlib-missing">No notebook yet.</p>', ""]
        for sec in book.items(chapter=ch, kind="sec"):
            depth = sec.number.count(".") - 1
            pad = "  " * depth
            where = locate_section(sec.number, notebooks)
            if where is not None:
                out.append(f"{pad}- {{ref}}`{sec.number} {_md(sec.title)} <{sec.id}>`")
            else:
                out.append(f"{pad}- {sec.number} {_md(sec.title)} "
                           f'<span class="cvlib-missing">(not yet covered)</span>')
        out.append("")
    if exercises:
        out += ["## Exercises", "", "Each chapter's exercises, with self-checks that run in "
                "JupyterLab: " + ", ".join(f"{{doc}}`Chapter {int(p.stem[2:])} <exercises/"
                                           f"{p.stem}>`" for p in exercises) + ".", ""]
    return "\n".join(out)


def _attr(text: str) -> str:
    return text.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;")


def figures_md(notebooks: list[Notebook], thumbs: dict) -> str:
    """The figure index; `thumbs` maps item ids to thumbnail paths (relative to the page)."""
    out = ["# Figure index", "",
           "Every figure, table and algorithm of chapters 1–6, linked to the notebook cell that "
           "reproduces it. Items without a link are not covered yet.", ""]
    for ch in range(1, 7):
        out += [f"## Chapter {ch}: {CHAPTERS[ch]}", ""]
        for kind in INDEXED_KINDS:
            its = book.items(chapter=ch, kind=kind)
            if not its:
                continue
            out += [f"### {book.KIND_NAMES[kind].capitalize()}", "", ":::{table}",
                    ":class: cvlib-index", "", "| Item | | Title | Notebook |",
                    "|---|---|---|---|"]
            for it in its:
                word = f"{KIND_WORDS[kind]} {it.number}"
                nb = locate(it.id, notebooks)
                title = (nb.titles.get(it.id) if nb else None) or it.title.split(". ")[0]
                if nb is None:
                    out.append(f'| <span class="cvlib-missing">{word}</span> | | {_md(title)} '
                               f'| <span class="cvlib-missing">not yet covered</span> |')
                    continue
                thumb = ""
                if it.id in thumbs:
                    alt = _md(f"Thumbnail of {word}: {title}")
                    thumb = f'<img src="{thumbs[it.id]}" alt="{_attr(alt)}" class="cvlib-thumb">'
                out.append(f"| {{ref}}`{word} <{it.id}>` | {thumb} | {_md(title)} | "
                           f"{{doc}}`{_md(nb.title)} <{nb.doc}>` |")
            out += [":::", ""]
    return "\n".join(out)


THUMB_WIDTH = 180  # pixels; the figure index shows every figure at this width


def thumbnail(png_base64: str) -> bytes:
    """A small PNG of a stored figure for the figure index (deterministic bytes)."""
    import base64
    import io

    from PIL import Image
    img = Image.open(io.BytesIO(base64.b64decode(png_base64))).convert("RGB")
    img.thumbnail((THUMB_WIDTH, THUMB_WIDTH * 2), Image.LANCZOS)
    buf = io.BytesIO()
    img.save(buf, format="PNG", optimize=True)
    return buf.getvalue()


# --- building ------------------------------------------------------------------------------

def stage(out: Path, reduced: bool = False) -> dict:
    """Write the book's sources for Jupyter Book into ``out/_build/src``; return a summary."""
    src = out / "_build" / "src"
    infos = [read_notebook(p) for p in book_notebooks(reduced)]
    exercises = [] if reduced else exercise_notebooks()
    index_nb = ROOT / "book" / "index.ipynb"
    index_nb = index_nb if index_nb.exists() and not reduced else None
    sec_owner = {}
    for sec in book.items(kind="sec"):
        nb = locate_section(sec.number, infos)
        if nb is not None:
            sec_owner[sec.number] = nb.rel
    item_owner = {}
    for it in book.items():
        if it.kind in INDEXED_KINDS:
            nb = locate(it.id, infos)
            if nb is not None:
                item_owner[it.id] = nb.rel
    images, thumbs = {}, {}
    # Thumbnails are most of the staging time: made again only when their figure changed.
    keys_file = out / "_build" / "thumbs.json"
    try:
        old_keys = json.loads(keys_file.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        old_keys = {}
    keys = {}
    for it_id, rel in item_owner.items():
        info = next(i for i in infos if i.rel == rel)
        if it_id in info.images:
            thumbs[it_id] = f"_static/thumbs/{it_id}.png"
            key = hashlib.sha1(info.images[it_id].encode()).hexdigest() + f"-{THUMB_WIDTH}"
            staged = src / thumbs[it_id]
            keys[it_id] = key
            images[thumbs[it_id]] = (staged.read_bytes() if old_keys.get(it_id) == key and
                                     staged.is_file() else thumbnail(info.images[it_id]))
    wanted = {"_toc.yml": toc_yaml(infos, exercises, index_nb),
              "index.md": index_md(infos, exercises, reduced, index_nb is not None),
              "figures.md": figures_md(infos, thumbs)}
    left_out = set()
    if reduced:  # the notebooks (and exercises) a reduced build leaves out: no links to them
        left_out = ({p.resolve() for p in book_notebooks()} - {i.path.resolve() for i in infos}
                    | {p.resolve() for p in exercise_notebooks()})
    for info in infos:
        wanted[info.rel] = staged_notebook(info, sec_owner, item_owner, left_out)
    for path in exercises + ([index_nb] if index_nb else []):
        wanted[path.relative_to(ROOT).as_posix()] = staged_exercises(path)
    pages = [i.path for i in infos] + exercises + ([index_nb] if index_nb else [])
    for path in linked_files(pages):
        wanted[path.relative_to(ROOT).as_posix()] = path.read_text(encoding="utf-8")
    for name in ("_config.yml",):
        wanted[name] = (SITE / name).read_text(encoding="utf-8")
    for path in sorted((SITE / "_static").rglob("*")):
        if path.is_file():
            wanted[path.relative_to(SITE).as_posix()] = path.read_text(encoding="utf-8")
    changed = sum(_write(src / name, text) for name, text in wanted.items())
    changed += sum(_write(src / name, data) for name, data in images.items())
    wanted.update(images)
    removed = 0
    for old in src.rglob("*"):  # sources of notebooks that left the book
        if old.is_file() and old.relative_to(src).as_posix() not in wanted:
            old.unlink()
            removed += 1
    keys_file.parent.mkdir(parents=True, exist_ok=True)
    keys_file.write_text(json.dumps(keys, indent=0, sort_keys=True), encoding="utf-8")
    return {"src": src, "notebooks": len(infos), "exercises": len(exercises), "changed": changed,
            "removed": removed}


# Sphinx warnings that mean a broken site: a reference or an image that does not resolve.
FATAL = re.compile(r"undefined label|unknown document|image file not readable|"
                   r"toctree contains reference to nonexisting|duplicate label|"
                   r"Failed to create a cross reference|could not find bibtex")


def build(out: Path, reduced: bool = False, quiet: bool = False) -> Path:
    start = time.perf_counter()
    summary = stage(out, reduced)
    src = summary["src"]
    html = out / "_build" / "html"
    if summary["removed"]:  # a page left the book: rebuild all, so no stale page stays behind
        shutil.rmtree(html, ignore_errors=True)
        shutil.rmtree(out / "_build" / ".doctrees", ignore_errors=True)
    jb = Path(sys.executable).with_name("jupyter-book")
    cmd = [str(jb if jb.exists() else "jupyter-book"), "build", str(src),
           "--path-output", str(out), "--builder", "html", "--keep-going"]
    # A new table of contents changes every page's navigation: then write them all again.
    built_toc = out / "_build" / "toc.built"
    toc = (src / "_toc.yml").read_text(encoding="utf-8")
    if not built_toc.exists() or built_toc.read_text(encoding="utf-8") != toc:
        cmd.append("--all")
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    log = re.sub(r"\x1b\[[0-9;]*m", "", proc.stdout + proc.stderr)
    (out / "_build").mkdir(parents=True, exist_ok=True)
    (out / "_build" / "build.log").write_text(log, encoding="utf-8")
    warnings = [line for line in log.splitlines() if "WARNING" in line or "ERROR" in line]
    fatal = [w for w in warnings if FATAL.search(w)]
    if not quiet or proc.returncode or fatal:
        print(f"site: {summary['notebooks']} notebooks, {summary['exercises']} exercise "
              f"notebooks, {summary['changed']} staged files changed; "
              f"{len(warnings)} warnings; {time.perf_counter() - start:.1f} s")
        for w in warnings[:40]:
            print("  " + w.replace(str(src) + "/", ""))
    if proc.returncode or fatal or not (html / "index.html").exists():
        print(log[-4000:], file=sys.stderr)
        raise SystemExit(f"site: the build failed (see {out / '_build' / 'build.log'})")
    built_toc.write_text(toc, encoding="utf-8")
    copy_mathjax(html)
    # The pages' download button offers _sources/<notebook>: the project's own notebook, not
    # the staged copy with the site's anchors in it.
    extra = [] if reduced else exercise_notebooks() + sorted((ROOT / "book").glob("index.ipynb"))
    for path in book_notebooks(reduced) + extra:
        target = html / "_sources" / path.relative_to(ROOT)
        if target.exists():
            shutil.copyfile(path, target)
    return html


#: What the pages need of MathJax 2.7 (jupyter-server-mathjax's copy, installed from
#: environment.txt): the TeX input, the HTML-CSS output with its STIX web fonts, the extensions
#: its combined configuration loads. Left out: other languages, the SVG output, a11y.
MATHJAX_PARTS = ("MathJax.js", "LICENSE", "config", "jax/input", "jax/element",
                 "jax/output/HTML-CSS", "fonts/HTML-CSS/STIX-Web/woff", "extensions")
MATHJAX_SKIP = ("a11y",)


def mathjax_source() -> Path:
    import jupyter_server_mathjax
    return Path(jupyter_server_mathjax.__file__).parent / "static"


def copy_mathjax(html: Path) -> int:
    """Put MathJax into ``html/_static/mathjax`` (``_config.yml``'s ``mathjax_path`` points
    there), so the pages typeset their mathematics without the network; returns files copied."""
    src, dest, copied = mathjax_source(), html / "_static" / "mathjax", 0
    for part in MATHJAX_PARTS:
        base = src / part
        files = [base] if base.is_file() else sorted(p for p in base.rglob("*") if p.is_file())
        for f in files:
            rel = f.relative_to(src)
            if any(skip in rel.parts for skip in MATHJAX_SKIP):
                continue
            target = dest / rel
            if not target.exists() or target.stat().st_size != f.stat().st_size:
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(f, target)
                copied += 1
    return copied


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=SITE,
                    help="folder that receives _build/src and _build/html (default: site/)")
    ap.add_argument("--reduced", action="store_true",
                    help="one notebook per chapter and no exercises (the tests' quick build)")
    ap.add_argument("--clean", action="store_true", help="remove OUT/_build first")
    args = ap.parse_args(argv)
    out = args.out.resolve()
    if args.clean:
        shutil.rmtree(out / "_build", ignore_errors=True)
    html = build(out, args.reduced)
    print(f"site: open {html / 'index.html'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
