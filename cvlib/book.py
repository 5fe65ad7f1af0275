"""The book registry: every numbered item of chapters 1-6 and where the project covers it.

The 194 numbered items (figures, tables, algorithms, exercises) and 88 sections are listed in
``cvlib/registry/items.csv`` and ``sections.csv`` (copied from the project's specification).
What covers each one is recorded, chapter by chapter, in ``cvlib/registry/chNN.toml``::

    ["fig-3.22"]
    notebook = "book/ch03_3_local_edges.ipynb"
    functions = ["cvlib.edges.operators.relax_edges"]
    tests = ["tests/test_edges.py::test_relaxation_removes_isolated_edges"]

    ["ex-2.1"]
    notebook = "exercises/ch02.ipynb"
    solution = "solutions/ch02.py::stereo_range"
    stub = "exercises/ch02.py::stereo_range"
    tests = ["tests/exercises/test_ch02.py::test_ex2_1_range_formula"]

An entry *claims* coverage; :func:`problems` checks the claim: the notebook exists and has a code
cell tagged with the id that has stored output (an image, for a figure; an exercise's entry may
instead name the student notebook ``exercises/chNN.ipynb``, which has no outputs, and then a
cell tagged with the id suffices), a section's notebook has
a markdown heading that starts with its number, every function exists and its docstring cites
the item, every test exists. ``tests/test_book_registry.py`` runs it on every entry.

Examples
--------
>>> from cvlib import book
>>> book.item("fig-1.1").kind
'fig'
>>> len(book.items())
282
"""
from __future__ import annotations

import csv
import importlib
import importlib.util
import json
import re
import tomllib
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from . import _validate as v

REGISTRY = Path(__file__).parent / "registry"
ROOT = Path(__file__).resolve().parent.parent
KINDS = ("sec", "fig", "table", "alg", "ex")
KIND_NAMES = {"sec": "sections", "fig": "figures", "table": "tables", "alg": "algorithms",
              "ex": "exercises"}
_CITE_WORDS = {"fig": r"Fig(?:ure)?s?\.?", "table": r"Tables?", "alg": r"Algorithms?",
               "ex": r"Exercises?", "sec": r"§+"}


@dataclass(frozen=True)
class Item:
    """A numbered item of the book (``id`` like ``fig-3.22``, ``sec-2.2.4``, ``ex-5.1``)."""
    id: str
    kind: str
    chapter: int
    title: str

    @property
    def number(self) -> str:
        return self.id.split("-", 1)[1]


@dataclass
class Entry:
    """What covers an item: its notebook, cvlib functions, tests and exercise files."""
    id: str
    notebook: str | None = None
    functions: list = field(default_factory=list)
    tests: list = field(default_factory=list)
    solution: str | None = None
    stub: str | None = None
    note: str | None = None


@lru_cache(maxsize=None)
def _items() -> tuple:
    rows = []
    for name in ("sections.csv", "items.csv"):
        with open(REGISTRY / name, newline="", encoding="utf-8") as fh:
            for row in csv.DictReader(fh):
                rows.append(Item(row["id"], row["kind"], int(row["chapter"]), row["title"]))
    return tuple(rows)


def items(chapter: int | None = None, kind: str | None = None) -> list[Item]:
    """The numbered items, optionally of one chapter and/or one kind."""
    if chapter is not None:
        v.integer(chapter, "chapter", min=1, max=6)
    if kind is not None:
        v.choice(kind, "kind", KINDS)
    return [it for it in _items() if (chapter is None or it.chapter == chapter)
            and (kind is None or it.kind == kind)]


def item(item_id: str) -> Item:
    """The item with this id; a ValueError suggests close ids for a typo."""
    for it in _items():
        if it.id == item_id:
            return it
    import difflib
    close = difflib.get_close_matches(str(item_id), [it.id for it in _items()], n=3)
    raise ValueError(f"unknown item {item_id!r}" + (f"; did you mean {', '.join(close)}?"
                                                     if close else ""))


@lru_cache(maxsize=None)
def _entries() -> dict:
    found = {}
    for path in sorted(REGISTRY.glob("ch*.toml")):
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
        for iid, fields in data.items():
            if iid in found:
                raise ValueError(f"{path.name}: item {iid!r} is registered twice")
            unknown = set(fields) - set(Entry.__dataclass_fields__)
            if unknown:
                raise ValueError(f"{path.name}: item {iid!r} has unknown field(s) "
                                 f"{sorted(unknown)}")
            found[iid] = Entry(iid, **fields)
    return found


def entries() -> dict[str, Entry]:
    """All registry entries, by id."""
    return dict(_entries())


KIND_WORDS = {"sec": "Section", "fig": "Figure", "table": "Table", "alg": "Algorithm",
              "ex": "Exercise"}


def student_edition() -> bool:
    """Is this the student release (no solutions, no hidden tests, no grader)?"""
    return not (ROOT / "solutions").is_dir() and importlib.util.find_spec(
        "cvlib.grading") is None


def _short_title(it: Item) -> str:
    """The item's title: its heading in the notebook ("### Figure 3.22 — Edge relaxation
    results"), else the registry's caption up to its first sentence, cut at a word."""
    e = _entries().get(it.id)
    paths = [e.notebook] if e is not None and e.notebook else []
    if it.kind == "ex":
        paths.insert(0, f"exercises/ch{it.chapter:02d}.ipynb")
    word = KIND_WORDS[it.kind]
    pattern = re.compile(rf"^#+\s*(?:§\s*)?{word}?s?\s*[\d.,\s&and–-]*?"
                         rf"{re.escape(it.number)}(?![\d])[\d.,\s&and–-]*\s*[—–:-]?\s*(.+)$")
    for path in paths:
        if not (ROOT / path).is_file():
            continue
        for cell in _notebook(path).get("cells", []):
            if cell.get("cell_type") == "markdown":
                for line in _cell_text(cell).splitlines():
                    m = pattern.match(line) if line.startswith("#") else None
                    if m and m.group(1).strip():
                        return m.group(1).strip()
    title = it.title.split(". ")[0].strip().rstrip(".")
    if len(title) > 90:
        title = title[:90].rsplit(" ", 1)[0] + " …"
    return title


@dataclass(repr=False)
class Where:
    """Where the project covers an item; prints as text and shows as a table in a notebook."""
    id: str
    heading: str
    rows: list = field(default_factory=list)   # (what, value)

    def __str__(self):
        lines = [f"{self.id} ({self.heading})"]
        lines += [f"  {what}: {value}" for what, value in self.rows] or ["  not covered yet"]
        return "\n".join(lines)

    __repr__ = __str__

    def _repr_markdown_(self):
        if not self.rows:
            return f"**{self.heading}** (`{self.id}`): not covered yet"
        body = "\n".join(f"| {what} | `{value}` |" for what, value in self.rows)
        return f"**{self.heading}** (`{self.id}`)\n\n| | |\n|---|---|\n{body}\n"


def where(item_id: str) -> Where:
    """Say where the project covers an item (for readers: "where is Figure 3.22?").

    Returns an object that prints as text and shows as a small table in a notebook. In the
    student release the solutions and hidden tests are not there, and are not named.

    Examples
    --------
    >>> print(where("fig-1.1"))  # doctest: +ELLIPSIS
    fig-1.1 (Figure 1.1 — Finding ships in an aerial photograph)
      notebook: book/ch01_computer_vision.ipynb...
    """
    it = item(item_id)
    heading = f"{KIND_WORDS[it.kind]} {it.number} — {_short_title(it)}"
    found = Where(it.id, heading)
    e = _entries().get(it.id)
    if e is None:
        return found
    student = student_edition()
    notebook = e.notebook
    if it.kind == "ex" and (ROOT / f"exercises/ch{it.chapter:02d}.ipynb").is_file():
        notebook = f"exercises/ch{it.chapter:02d}.ipynb"  # where the reader works it
    if notebook:
        found.rows.append(("notebook", notebook))
    if e.stub:
        found.rows.append(("your answer goes in", e.stub.replace("::", ", function ")))
    for value in e.functions:
        found.rows.append(("function", value))
    for value in e.tests:
        if value.startswith("tests/exercises/"):
            if not student:
                found.rows.append(("hidden test", value))
        else:
            found.rows.append(("test", value))
    if e.solution and not student:
        found.rows.append(("solution", e.solution))
    return found


# --- checking claims ------------------------------------------------------------------------

@lru_cache(maxsize=None)
def _notebook(path: str):
    with open(ROOT / path, encoding="utf-8") as fh:
        return json.load(fh)


def _cell_text(cell) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def _tagged_cells(nb, tag):
    return [c for c in nb.get("cells", []) if tag in (c.get("metadata", {}).get("tags") or [])]


def _resolve_object(dotted: str):
    """Import ``package.module.attr`` (or a file path with ``::name``) and return the object."""
    if "::" in dotted:
        path, name = dotted.split("::", 1)
        spec = importlib.util.spec_from_file_location(Path(path).stem, ROOT / path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return getattr(module, name)
    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        for attr in parts[cut:]:
            obj = getattr(obj, attr)
        return obj
    raise ImportError(dotted)


def cites(text: str, it: Item) -> bool:
    """Does `text` cite item `it` ("Fig. 3.22", "Figures 3.21 and 3.22", "Algorithm 4.1" ...)?"""
    num = re.escape(it.number)
    word = _CITE_WORDS[it.kind]
    # the kind word, then within a short span (e.g. "Figs. 3.21, 3.22") the number itself
    return re.search(rf"{word}\s*(?:[\d.]+[a-z]?(?:\s*(?:,|and|&|-|–|to)\s*)){{0,6}}{num}"
                     rf"(?![\d])", text) is not None


def problems(entry: Entry) -> list[str]:
    """Everything that is wrong with an entry's claim (an empty list means it resolves)."""
    out = []
    try:
        it = item(entry.id)
    except ValueError as exc:
        return [str(exc)]
    if it.kind == "ex" and student_edition():
        return _student_problems(entry, it)
    if entry.notebook is None:
        out.append("no notebook")
    elif not (ROOT / entry.notebook).exists():
        out.append(f"notebook {entry.notebook} does not exist")
    else:
        nb = _notebook(entry.notebook)
        if it.kind == "sec":
            pattern = rf"^#{{1,6}}\s*(?:§\s*)?{re.escape(it.number)}(?![0-9])"
            if not any(c.get("cell_type") == "markdown" and re.search(pattern, _cell_text(c), re.M)
                       for c in nb.get("cells", [])):
                out.append(f"{entry.notebook} has no markdown heading for section {it.number}")
        elif it.kind == "ex" and entry.notebook.startswith("exercises/"):
            # the student's notebook is committed without outputs: the tagged cells suffice
            if not _tagged_cells(nb, entry.id):
                out.append(f"{entry.notebook} has no cell tagged {entry.id}")
        else:
            cells = [c for c in _tagged_cells(nb, entry.id) if c.get("cell_type") == "code"]
            if not cells:
                out.append(f"{entry.notebook} has no code cell tagged {entry.id}")
            elif not any(c.get("outputs") for c in cells):
                out.append(f"the cell tagged {entry.id} has no stored output")
            elif it.kind == "fig" and entry.notebook.startswith("book/") and not any(
                    "image/png" in o.get("data", {}) or "image/svg+xml" in o.get("data", {})
                    for c in cells for o in c.get("outputs", [])):
                out.append(f"the cell tagged {entry.id} has no stored image")
    for dotted in entry.functions:
        try:
            obj = _resolve_object(dotted)
        except Exception as exc:  # noqa: BLE001 - report any import problem as a problem
            out.append(f"function {dotted} does not resolve ({type(exc).__name__}: {exc})")
            continue
        doc = getattr(obj, "__doc__", None) or ""
        if not cites(doc, it):
            out.append(f"the docstring of {dotted} does not cite {it.id}")
    for test in entry.tests:
        path, _, name = test.partition("::")
        if not (ROOT / path).exists():
            out.append(f"test file {path} does not exist")
        elif name and not re.search(rf"^\s*(?:async\s+)?def {re.escape(name)}\(",
                                    (ROOT / path).read_text(encoding="utf-8"), re.M):
            out.append(f"test {name} not found in {path}")
    if it.kind == "ex":
        for role in ("solution", "stub"):
            ref = getattr(entry, role)
            if ref is None:
                out.append(f"exercise has no {role}")
                continue
            path, _, name = ref.partition("::")
            text = (ROOT / path).read_text(encoding="utf-8") if (ROOT / path).exists() else ""
            if not re.search(rf"^def {re.escape(name)}\(", text, re.M):
                out.append(f"{role} {ref} not found")
        if not entry.tests:
            out.append("exercise has no hidden tests")
    return out


def _student_problems(entry: Entry, it: Item) -> list[str]:
    """In the student release an exercise is covered by its notebook and its stub (the
    solution and the hidden tests stay with the instructor)."""
    out = []
    notebook = f"exercises/ch{it.chapter:02d}.ipynb"
    if not (ROOT / notebook).is_file():
        out.append(f"notebook {notebook} does not exist")
    elif not _tagged_cells(_notebook(notebook), entry.id):
        out.append(f"{notebook} has no cell tagged {entry.id}")
    path, _, name = (entry.stub or "").partition("::")
    text = (ROOT / path).read_text(encoding="utf-8") if path and (ROOT / path).is_file() else ""
    if not re.search(rf"^def {re.escape(name)}\(", text, re.M):
        out.append(f"stub {entry.stub} not found")
    return out


def coverage(chapter: int | None = None) -> dict:
    """Per chapter and kind: ``{chapter: {kind: (covered, total)}}``; covered means it resolves."""
    ents = _entries()
    table: dict = {}
    for it in items(chapter):
        covered = it.id in ents and not problems(ents[it.id])
        c, t = table.setdefault(it.chapter, {}).get(it.kind, (0, 0))
        table[it.chapter][it.kind] = (c + covered, t + 1)
    return table


def missing(chapter: int | None = None) -> list[tuple[str, str]]:
    """``(id, reason)`` for every item not covered (unregistered, or a claim that fails)."""
    ents = _entries()
    out = []
    for it in items(chapter):
        if it.id not in ents:
            out.append((it.id, "not registered"))
        else:
            out += [(it.id, p) for p in problems(ents[it.id])]
    return out


def summary():
    """The coverage table as a displayable table (used on the book's front page)."""
    from .plot import table
    cov = coverage()
    rows = []
    for chapter in sorted(cov):
        row = [f"Chapter {chapter}"]
        for k in KINDS:
            c, t = cov[chapter].get(k, (0, 0))
            row.append(f"{c}/{t}" if t else "-")
        rows.append(row)
    return table(rows, ["", *(KIND_NAMES[k] for k in KINDS)],
                 caption="What this edition covers (numbered items reproduced and tested)")
