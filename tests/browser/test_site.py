"""The static HTML edition (``make site``), read in the browser the way a visitor reads it.

The site is built once per session (conftest.py's ``site`` fixture) and served on a loopback
port; every page reachable from the front page is visited once. The tests check that:

- the front page loads and lists the six chapters, every built notebook and the sections;
- every link of the figure index lands on an anchor that exists, right before (or around) the
  notebook cell tagged with that item, and the index has a row for every figure, table and
  algorithm of the registry (items not covered yet are listed as such);
- no link on any page points to a missing page or anchor, and no image is broken;
- every page's sidebar lists every notebook (no page is left with an old table of contents);
- every image a notebook cell outputs has alt text, and a figure's alt text is its caption
  ("Figure N.M — title. caption");
- the pages ask the network for nothing (the browser refuses every other host): MathJax is
  part of the site, and with the network off the mathematics of the pages richest in it is
  typeset (no ``\\(...\\)`` left as text).

Screenshots of the front page, the figure index and a notebook go to ``test-output/site-*.png``.
"""
from __future__ import annotations

import json
import os
import re
import sys
import urllib.parse
from pathlib import Path

import pytest

from .browser_env import OUTPUT, ROOT
from cvlib import book

sys.path.insert(0, str(ROOT / "tools"))
import build_site  # noqa: E402  (tools/build_site.py: what the site is built from)

MATH_PAGES = 6  # the pages with the most mathematics, checked for typesetting
ITEM_ANCHOR = re.compile(r"^(fig|table|alg)-\d+-\d+$")

# What a visitor would see of one page: its ids, links, images, and for each item anchor the
# classes of the notebook cell it announces (the first cell at or after the anchor).
_PAGE_JS = """() => {
    const ids = [...document.querySelectorAll('[id]')].map(e => e.id);
    const links = [...document.querySelectorAll('a[href]')].map(a => a.href);
    const images = [...document.images].map(i => ({
        src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0,
        alt: i.getAttribute('alt'), output: !!i.closest('.cell_output'),
        cell: (i.closest('div.cell') || {className: ''}).className}));
    const cells = [...document.querySelectorAll('div.cell')];
    const anchors = {};
    for (const id of ids) {
        if (!/^(fig|table|alg)-\\d+-\\d+$/.test(id)) continue;
        const el = document.getElementById(id);
        const next = cells.find(c => el.contains(c) ||
            (el.compareDocumentPosition(c) & Node.DOCUMENT_POSITION_FOLLOWING));
        anchors[id] = next ? next.className : null;
    }
    const nav = [...document.querySelectorAll('.bd-sidenav a[href]')]
        .map(a => a.href.split('#')[0]).sort();
    return {ids, links, images, anchors, nav, title: document.title};
}"""


def _split(url: str) -> tuple[str, str]:
    parts = urllib.parse.urlsplit(url)
    return urllib.parse.urlunsplit(parts._replace(fragment="", query="")), parts.fragment


@pytest.fixture(scope="module")
def crawl(site, browser):
    """Visit every page reachable from the front page once: {page url: what it shows}."""
    pg = browser.new_page()
    seen_external = len(browser.external)
    pages, todo, other = {}, [site.url("index.html")], {}
    try:
        while todo:
            url = todo.pop(0)
            if url in pages:
                continue
            resp = pg.goto(url, wait_until="load")
            info = pg.evaluate(_PAGE_JS)
            info["status"] = resp.status if resp else None
            pages[url] = info
            for link in info["links"]:
                target, _ = _split(link)
                if not target.startswith(site.base):
                    continue
                if target.endswith(".html") or target.endswith("/"):
                    if target not in pages and target not in todo:
                        todo.append(target)
                elif target not in other:  # downloads, sources, static files
                    other[target] = pg.request.head(target).status
        yield {"pages": pages, "other": other,
               "external": browser.external[seen_external:]}
    finally:
        pg.close()


def _notebook_pages(crawl, site):
    return {u: p for u, p in crawl["pages"].items()
            if re.search(r"/(book|exercises)/[^/]+\.html$", u)}


def _stored_items() -> dict[str, str]:
    """Tagged items in the notebooks the site is built from: {"fig-2.1": "book/ch02_...html"}."""
    out, known = {}, {it.id for it in book.items()}
    for path in build_site.book_notebooks(reduced=False):
        nb = json.loads(path.read_text(encoding="utf-8"))
        for cell in nb["cells"]:
            for tag in cell.get("metadata", {}).get("tags") or []:
                if tag in known and tag[:3] != "ex-" and cell["cell_type"] == "code":
                    out.setdefault(tag, path.relative_to(ROOT).with_suffix(".html").as_posix())
    return out


def _item_of(link_text: str) -> str:
    """"Figure 1.1" -> "fig-1.1" (the cell tag)."""
    word, number = link_text.split()[:2]
    return {"Figure": "fig", "Table": "table", "Algorithm": "alg"}[word] + "-" + number


def test_the_front_page_lists_the_chapters_notebooks_and_sections(site, page):
    # (the session's first page: a cold browser on a loaded machine, MathJax's fonts loading)
    resp = page.goto(site.url("index.html"), wait_until="domcontentloaded", timeout=90_000)
    assert resp.status == 200
    main = page.locator("main#main-content, article").first
    headings = main.locator("h2").all_inner_texts()
    for ch, title in build_site.CHAPTERS.items():
        assert any(h.startswith(f"Chapter {ch}: {title}") for h in headings), headings
    hrefs = main.locator("a[href]").evaluate_all("els => els.map(a => a.href)")
    built = build_site.book_notebooks(reduced=site.reduced)
    assert built, "no chapter notebook in book/"
    for path in built:
        want = site.url(path.relative_to(ROOT).with_suffix(".html").as_posix())
        assert any(h.split("#")[0] == want for h in hrefs), f"no link to {path.name}"
    text = main.inner_text()
    for sec in book.items(kind="sec"):
        assert f"{sec.number} " in text, f"section {sec.number} is not listed"
    OUTPUT.mkdir(exist_ok=True)
    page.screenshot(path=str(OUTPUT / "site-front-page.png"), full_page=True)


def test_the_figure_index_links_every_item_to_the_cell_that_reproduces_it(site, page, crawl):
    resp = page.goto(site.url("figures.html"))
    assert resp.status == 200
    main = page.locator("main#main-content, article").first
    rows = main.locator("table tbody tr").count()
    indexed = [it for it in book.items() if it.kind in ("fig", "table", "alg")]
    assert rows == len(indexed), f"the index has {rows} rows for {len(indexed)} items"
    links = main.locator("table a[href*='#']").evaluate_all(
        "els => els.map(a => [a.textContent.trim(), a.href])")
    stored = _stored_items()
    if site.reduced:
        built = {p.relative_to(ROOT).with_suffix(".html").as_posix()
                 for p in build_site.book_notebooks(reduced=True)}
        stored = {k: v for k, v in stored.items() if v in built}
    assert len(links) == len(stored), (len(links), sorted(stored))
    missing = main.locator("table .cvlib-missing").all_inner_texts()
    assert sum("not yet covered" in m for m in missing) == len(indexed) - len(stored)
    pages = crawl["pages"]
    for text, href in links:
        target, fragment = _split(href)
        item = _item_of(text)
        assert target in pages and pages[target]["status"] == 200, f"{text}: {href} is missing"
        assert fragment in pages[target]["ids"], f"{text}: no anchor #{fragment} in {target}"
        cell = pages[target]["anchors"].get(fragment)
        assert cell and f"tag_{item}" in cell.split(), \
            f"{text}: the cell after #{fragment} is not the one tagged {item} ({cell!r})"
        assert target.endswith(stored[item]), f"{text} links {target}, not {stored[item]}"
    page.screenshot(path=str(OUTPUT / "site-figure-index.png"))


def test_no_link_or_image_of_the_site_is_broken(crawl):
    pages, broken = crawl["pages"], []
    for url, info in pages.items():
        if info["status"] != 200:
            broken.append(f"{url}: HTTP {info['status']}")
        for link in info["links"]:
            target, fragment = _split(link)
            if target in pages:
                if fragment and fragment not in pages[target]["ids"]:
                    broken.append(f"{url} links {link}: no such anchor")
            elif target in crawl["other"] and crawl["other"][target] != 200:
                broken.append(f"{url} links {link}: HTTP {crawl['other'][target]}")
        for img in info["images"]:
            if not img["ok"]:
                broken.append(f"{url}: image {img['src']} does not load")
    assert len(pages) > 2
    assert broken == [], "\n".join(broken[:50])


def test_every_page_navigation_lists_every_chapter_notebook(site, crawl):
    """The sidebar is the same on every page (an incremental build can leave old pages with
    an old table of contents) and lists every notebook built."""
    pages = crawl["pages"]
    front = pages[site.url("index.html")]["nav"]
    for path in build_site.book_notebooks(reduced=site.reduced):
        assert site.url(path.relative_to(ROOT).with_suffix(".html").as_posix()) in front
    stale = [u for u, p in pages.items() if p["nav"] and p["nav"] != front]
    assert stale == [], f"pages with another navigation than the front page's: {stale[:10]}"


def test_every_figure_image_has_its_caption_as_alt_text(site, crawl, page):
    notebook_pages = _notebook_pages(crawl, site)
    assert notebook_pages
    figures, bad = 0, []
    for url, info in notebook_pages.items():
        for img in info["images"]:
            if not img["output"]:
                continue
            alt = (img["alt"] or "").strip()
            tags = [c[4:] for c in img["cell"].split() if c.startswith("tag_fig-")]
            if not alt:
                bad.append(f"{url}: {img['src']} has no alt text")
            elif tags:
                figures += 1
                if not alt.startswith(f"Figure {tags[0][4:]}"):
                    bad.append(f"{url}: the alt text of {tags[0]} is {alt[:80]!r}")
    assert bad == [], "\n".join(bad[:50])
    assert figures > 0, "no figure image found on the notebook pages"
    first = sorted(notebook_pages)[0]
    page.goto(first)
    shot = page.locator("div.cell[class*='tag_fig-'] img").first
    if shot.count():
        shot.evaluate("e => e.closest('section').scrollIntoView()")
    page.screenshot(path=str(OUTPUT / "site-notebook.png"))


def test_the_pages_need_no_network(crawl):
    asked = sorted(set(crawl["external"]))
    assert asked == [], f"the pages asked other hosts for: {asked}"


# After MathJax has finished: every math element of the page (Sphinx's span.math/div.math,
# counted in the HTML as served) must hold typeset output and no TeX delimiter left as text.
_MATH_JS = r"""() => {
    const math = [...document.querySelectorAll('.math.notranslate')];
    const raw = math.filter(e => [...e.childNodes].some(n => n.nodeType === 3 &&
        /\\[([]|\\begin\{/.test(n.textContent)));
    const typeset = math.filter(e => e.querySelector('.MathJax, .MathJax_Display, .MathJax_SVG'));
    return {math: math.length, typeset: typeset.length,
            raw: raw.slice(0, 5).map(e => e.textContent.slice(0, 60))};
}"""


def test_the_mathematics_is_typeset_without_the_network(site, page):
    counts = {}
    for html in list(site.html.glob("book/*.html")) + list(site.html.glob("exercises/*.html")):
        counts[html] = html.read_text(encoding="utf-8").count('class="math notranslate')
    richest = sorted((p for p in counts if counts[p]), key=lambda p: -counts[p])[:MATH_PAGES]
    assert richest, "no page of the site has mathematics"
    for html in richest:
        page.goto(site.url(html.relative_to(site.html).as_posix()), wait_until="load")
        page.wait_for_function("() => window.MathJax && MathJax.Hub && MathJax.Hub.queue && "
                               "MathJax.Hub.queue.pending === 0 && !MathJax.Hub.queue.running "
                               "&& document.querySelector('.MathJax, .MathJax_Display')",
                               timeout=120_000)
        seen = page.evaluate(_MATH_JS)
        assert seen["math"] == counts[html], (html.name, seen, counts[html])
        assert seen["raw"] == [] and seen["typeset"] == seen["math"], (html.name, seen)
    assert page.external() == [], f"asked other hosts for: {page.external()}"
    page.screenshot(path=str(OUTPUT / "site-mathematics.png"))


def test_a_linked_caption_is_not_hidden_under_the_header(site, page, crawl):
    """Following a figure index link, the caption heading lands below the sticky header."""
    page.goto(site.url("figures.html"))
    link = page.locator("table a[href*='#fig-']").first
    href = link.get_attribute("href")
    page.goto(urllib.parse.urljoin(site.url("figures.html"), href))
    page.wait_for_timeout(500)
    fragment = _split(urllib.parse.urljoin(site.url("figures.html"), href))[1]
    top, header = page.evaluate("""id => [document.getElementById(id).getBoundingClientRect().top,
        Math.max(0, ...[...document.querySelectorAll('.bd-header, .bd-header-article, header')]
            .filter(e => ['sticky', 'fixed'].includes(getComputedStyle(e).position))
            .map(e => e.getBoundingClientRect().bottom))]""", fragment)
    assert header > 0, "no sticky header found: the check would check nothing"
    assert top >= header - 1, f"#{fragment} is at {top:.0f} px, under the header ({header:.0f})"


def test_an_explorer_shows_its_stored_figure_on_the_site(site):
    # Explorers store their figure at the default values (image/png beside the widget view);
    # the site has no kernel, so it must show that figure, then the note about the controls.
    import urllib.request

    reduced = os.environ.get("CVLIB_SITE", "full") == "reduced"
    for path in build_site.book_notebooks(reduced=reduced):
        nb = json.loads(path.read_text(encoding="utf-8"))
        if any(build_site.EXPLORER_MIME in o.get("data", {}) and "image/png" in o["data"]
               for c in nb["cells"] for o in c.get("outputs", [])):
            break
    else:
        pytest.fail("no notebook stores an explorer with its default figure")
    url = site.url(path.relative_to(ROOT).with_suffix(".html").as_posix())
    html = urllib.request.urlopen(url, timeout=30).read().decode("utf-8")
    note = html.find("Interactive explorer, shown at its default values")
    assert note > 0, f"{url}: no explorer note"
    assert "<img" in html[max(0, note - 4000):note], f"{url}: the explorer's figure is missing"
    assert "VBox(" not in html
