"""The registry: complete item lists, and every claim of coverage resolves."""
import json
import re
from pathlib import Path

import pytest

from cvlib import book

ROOT = Path(__file__).resolve().parent.parent
ENTRIES = book.entries()


def test_item_lists_are_complete():
    kinds = [it.kind for it in book.items()]
    assert kinds.count("sec") == 88
    assert (kinds.count("fig"), kinds.count("table"), kinds.count("alg"),
            kinds.count("ex")) == (131, 8, 18, 37)
    assert len({it.id for it in book.items()}) == len(kinds) == 282


def test_unknown_item_suggests():
    with pytest.raises(ValueError, match="did you mean fig-3.22"):
        book.item("fig-3.222")
    with pytest.raises(ValueError, match="`chapter` must be <= 6"):
        book.items(chapter=7)
    with pytest.raises(ValueError, match="`kind` must be one of"):
        book.items(kind="figure")


@pytest.mark.parametrize("item_id", sorted(ENTRIES))
def test_every_registered_entry_resolves(item_id):
    assert book.problems(ENTRIES[item_id]) == []


def test_every_tagged_cell_in_the_book_is_registered():
    """A cell tagged with an item id that the registry does not know is coverage nobody sees."""
    ids = {it.id for it in book.items()}
    unregistered = []
    for path in sorted((ROOT / "book").glob("*.ipynb")):
        for cell in json.loads(path.read_text())["cells"]:
            for tag in cell.get("metadata", {}).get("tags", []):
                if tag in ids and tag not in ENTRIES:
                    unregistered.append(f"{path.name}: {tag}")
                elif re.fullmatch(r"(fig|table|alg)-\d+\.\d+", tag) and tag not in ids:
                    unregistered.append(f"{path.name}: {tag} is not an item of the book")
    assert unregistered == []


def test_section_entries_point_at_their_chapter_notebooks():
    for iid, e in ENTRIES.items():
        it = book.item(iid)
        if e.notebook and e.notebook.startswith("book/"):
            assert Path(e.notebook).name.startswith(f"ch{it.chapter:02d}") or \
                Path(e.notebook).name == "index.ipynb", iid


@pytest.mark.parametrize("text, iid, expected", [
    ("Ballard & Brown §4.3, Algorithm 4.1.", "alg-4.1", True),
    ("Algorithm 4.10", "alg-4.1", False),
    ("reproduces Fig. 3.22 (edge relaxation)", "fig-3.22", True),
    ("Figs. 3.21 and 3.22", "fig-3.22", True),
    ("Figures 5.10-5.11", "fig-5.11", True),
    ("Figure 3.2", "fig-3.22", False),
    ("Table 2.1", "table-2.1", True),
    ("Exercise 2.7: convolve", "ex-2.7", True),
    ("Ballard & Brown §2.2.4", "sec-2.2.4", True),
])
def test_cites(text, iid, expected):
    assert book.cites(text, book.item(iid)) is expected


def test_problems_reports_broken_claims(tmp_path):
    bad = book.Entry("fig-1.1", notebook="book/nope.ipynb", functions=["cvlib.nope.f"],
                     tests=["tests/nope.py::test_x"])
    found = book.problems(bad)
    assert any("does not exist" in p for p in found)
    assert any("cvlib.nope.f does not resolve" in p for p in found)
    assert any("tests/nope.py does not exist" in p for p in found)
    uncited = book.Entry("fig-1.1", functions=["cvlib.book.items"])
    assert any("does not cite fig-1.1" in p for p in book.problems(uncited))


def test_where_and_coverage():
    text = str(book.where("table-1.1"))
    assert text.startswith("table-1.1 (Table 1.1 — ")
    cov = book.coverage()
    assert set(cov) == {1, 2, 3, 4, 5, 6}
    assert cov[1]["sec"][1] == 5
