"""Check what a reader of the built book sees, in the HTML and in headless Chromium.

`make test` builds the book into ``_build/html`` first; if it is missing the tests FAIL (they never
skip), so a run without the book cannot pass silently. The student edition (``_build/student/html``)
is built here by `make book-student` when it is missing or older than a source: it reuses the
notebooks' committed outputs, so that takes seconds.

Static checks of the HTML (BeautifulSoup; fast):
  * every ``{solution}`` of the sources (its text, paragraph by paragraph, and its code) is inside a
    folded ``div.solution`` of the full edition and absent from the student edition (a solution
    opened with three backticks around a fenced code block is closed early and leaks);
  * every ``<img>`` of a figure is vector (SVG) or a PNG of at least 150 dpi (its pHYs chunk);
  * every name in ``rotations.__all__`` is documented in the API reference, which names no file
    that is not in the repository;
  * every internal link resolves to an element on the page that holds it; an "Exercise N.M" link
    goes to chapter N; chapters are numbered in the sidebar, each exercise of chapter N is numbered
    "N.M", and every "chapter N, exercise M" in the prose exists;
  * no ``$`` is left in the prose of a source once MyST has parsed its math: ``$$`` right after a
    line of prose (no blank line) is read as ``$`` + inline math and a paragraph is typeset as math;
  * no source holds a control character (but newline): a TeX command written by a script in a
    non-raw Python string (``"\\approx"`` is BEL + "pprox") makes MathJax throw on the page;
  * SymPy labels that are LaTeX (``sp.Symbol(r"S^3 + \\theta^2 S")``) print as written: SymPy splits
    ``^``/``_`` of a name without braces into super/subscripts and garbles the label.

In Chromium, for each book page (not genindex/search/_static/...):
  * MathJax typeset the page's math, with no error node (``mjx-merror``), and no raw ``$$``,
    ``\\begin{`` or ``\\left`` is left in the visible text outside code blocks;
  * every ``<img>`` loaded; folded solutions start folded;
  * clicking every link in an exercise or solution (and every link to one) logs no console error;
  * with every fold opened, at 1280 px and at 420 px the page does not scroll sideways and every
    display-math, admonition, output and code block, table and image either fits inside the content
    column or scrolls inside its own box; nothing is clipped;
  * no console error, no uncaught exception, no failed request, no HTTP error, and no request to
    anything but the local server (MathJax and its fonts must come from the build).
The search page, served over HTTP, shows snippets with no raw TeX and no console error.

The browser is Debian's ``/usr/bin/chromium`` driven by Playwright's Python package through
``executable_path`` (Playwright's own browser downloads are never used). The HTML is served by
``http.server`` on 127.0.0.1. Every page's screenshot goes to ``_build/screenshots/``.
"""

from __future__ import annotations

import contextlib
import functools
import http.server
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import threading
from pathlib import Path
from urllib.parse import unquote, urlparse

import nbformat
import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
# BOOK_HTML points the tests at another build (e.g. `jupyter-book build . --path-output /tmp/x`:
# BOOK_HTML=/tmp/x/_build/html); BOOK_STUDENT_HTML likewise for the student edition, which is then
# used as it is (not rebuilt by `make book-student`, which writes into _build/).
HTML = Path(os.environ["BOOK_HTML"]).resolve() if os.environ.get("BOOK_HTML") else ROOT / "_build" / "html"
STUDENT_HTML = (Path(os.environ["BOOK_STUDENT_HTML"]).resolve() if os.environ.get("BOOK_STUDENT_HTML")
                else ROOT / "_build" / "student" / "html")
SCREENSHOTS = HTML.parent / "screenshots"
#: BOOK_SCREENSHOTS=1 keeps a full-page screenshot of every page the tests open (in SCREENSHOTS, for a
#: person to look at): nothing asserts on them, and the fifty of a run cost about a minute of a worker.
KEEP_SCREENSHOTS = bool(os.environ.get("BOOK_SCREENSHOTS"))
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
    "--disable-sync",
    "--disable-quic",
]
# Top-level pages and folders of a Sphinx build that are not book pages.
NOT_BOOK_PAGES = {"genindex.html", "search.html", "py-modindex.html", "index.html"}
NOT_BOOK_DIRS = {"_static", "_sources", "_images", "_downloads", "_sphinx_design_static"}
MISSING = f"<{HTML} is missing: run `make book` (make test does) before this test>"
MISSING_STUDENT = "_build/student/html is missing (`make book-student` builds it)"
WIDTHS = (1280, 420)
MIN_DPI = 150


def built_pages() -> list[str]:
    """Every book page the build holds (not genindex, search, _static, ...)."""
    if not HTML.is_dir():
        return []
    pages = []
    for path in sorted(HTML.rglob("*.html")):
        rel = path.relative_to(HTML)
        if rel.parts[0] in NOT_BOOK_DIRS or rel.as_posix() in NOT_BOOK_PAGES:
            continue
        pages.append(rel.as_posix())
    return pages



# --------------------------------------------------------------------------------------------------
# Sources: the documents of _toc.yml and the solutions they hold


def toc_documents() -> list[str]:
    """Document names (``book/04_rodrigues``) in table-of-contents order, root first."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf8"))
    docs = [toc["root"]]

    def walk(node):
        if isinstance(node, dict):
            if "file" in node:
                docs.append(node["file"])
            for value in node.values():
                walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    walk({k: v for k, v in toc.items() if k != "root"})
    return docs


def numbered_documents() -> list[str]:
    """The documents of the numbered parts of _toc.yml (the chapters), in order."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf8"))
    return [c["file"] for part in toc.get("parts", []) if part.get("numbered")
            for c in part.get("chapters", [])]


# The pages the tests go over come from _toc.yml, not from the build: a chapter that is listed but
# was not built (or not yet written) fails test_every_toc_page_is_built and its own page tests,
# instead of being left out of every check.
PAGES = [doc + ".html" for doc in toc_documents()]


def is_redirect(path: Path) -> bool:
    """A page left at an old file name that sends the reader on (scripts/book_html_fixes.py writes one
    per renamed chapter, so old links and bookmarks still work)."""
    head = path.read_text(encoding="utf8", errors="replace")[:2000]
    return 'http-equiv="refresh"' in head


def _built(rel: str) -> bool:
    return (HTML / rel).is_file()


def _built_pages() -> list[str]:
    return [rel for rel in PAGES if _built(rel)]


def test_every_toc_page_is_built():
    """Every document of _toc.yml is a page of the build, and the build holds no book page that
    _toc.yml does not list (a stale page from an earlier file name)."""
    _require(HTML, MISSING)
    missing = [rel for rel in PAGES if not _built(rel)]
    extra = sorted(rel for rel in set(built_pages()) - set(PAGES) if not is_redirect(HTML / rel))
    assert not missing, f"listed in _toc.yml but not in {HTML}: {missing}"
    assert not extra, f"pages in {HTML} that _toc.yml does not list: {extra}"


def source_path(doc: str) -> Path:
    for suffix in (".ipynb", ".md"):
        path = ROOT / (doc + suffix)
        if path.exists():
            return path
    raise FileNotFoundError(f"{doc} from _toc.yml has no .ipynb or .md source")


def markdown_blocks(path: Path) -> list[str]:
    """The Markdown of a source: each Markdown cell of a notebook, or the whole .md file."""
    if path.suffix == ".ipynb":
        nb = nbformat.read(path, as_version=4)
        return [c.source for c in nb.cells if c.cell_type == "markdown"]
    return [path.read_text(encoding="utf8")]


def code_cells(path: Path) -> list[str]:
    if path.suffix != ".ipynb":
        return []
    nb = nbformat.read(path, as_version=4)
    return [c.source for c in nb.cells if c.cell_type == "code"]


_DIRECTIVE = re.compile(r"^(`{3,}|:{3,})\{([\w-]+)\}\s*(.*)$")
_FENCE_ONLY = re.compile(r"^(`{3,}|:{3,})\s*$")
_HEADING = re.compile(r"^#{1,6} ")


def solution_regions(markdown: str) -> list[tuple[str, list[str]]]:
    """``(label, body lines)`` of each ``{solution}`` as its author meant it, independent of how the
    parser closes it: the body runs to the LAST bare fence (of the opening's character) before the
    next directive, heading or the end of the block. A solution that a parser closes early at an
    inner code fence is therefore still read whole, and its leaked part is found in the HTML."""
    lines = markdown.split("\n")
    regions = []
    for i, line in enumerate(lines):
        m = _DIRECTIVE.match(line)
        if not m or m.group(2) != "solution":
            continue
        char = m.group(1)[0]
        end = i + 1
        while end < len(lines) and not (_DIRECTIVE.match(lines[end]) or _HEADING.match(lines[end])):
            end += 1
        closes = [k for k in range(i + 1, end) if _FENCE_ONLY.match(lines[k]) and lines[k][0] == char]
        assert closes, f"solution {m.group(3)!r} is never closed"
        body = lines[i + 1 : closes[-1]]
        while body and re.match(r"^:[\w-]+:", body[0]):
            body = body[1:]
        regions.append((m.group(3).strip(), body))
    return regions


def outside_solutions(markdown: str) -> str:
    lines = markdown.split("\n")
    keep = []
    skip_until = -1
    for i, line in enumerate(lines):
        if i <= skip_until:
            continue
        m = _DIRECTIVE.match(line)
        if m and m.group(2) == "solution":
            char = m.group(1)[0]
            end = i + 1
            while end < len(lines) and not (_DIRECTIVE.match(lines[end]) or _HEADING.match(lines[end])):
                end += 1
            closes = [k for k in range(i + 1, end) if _FENCE_ONLY.match(lines[k]) and lines[k][0] == char]
            skip_until = closes[-1] if closes else i
            continue
        keep.append(line)
    return "\n".join(keep)


@functools.cache
def _md_parser():
    from markdown_it.renderer import RendererHTML
    from myst_parser.config.main import MdParserConfig
    from myst_parser.parsers.mdit import create_md_parser

    return create_md_parser(
        MdParserConfig(enable_extensions={"colon_fence", "dollarmath", "amsmath"}), RendererHTML
    )


def normalize(text: str) -> str:
    """Text as Sphinx's smart quotes and HTML whitespace leave it, for comparing source and page."""
    for a, b in (("’", "'"), ("‘", "'"), ("“", '"'), ("”", '"'), ("—", "-"), ("–", "-"), ("…", "...")):
        text = text.replace(a, b)
    text = text.replace("---", "-").replace("--", "-").replace("\xa0", " ")
    return re.sub(r"\s+", " ", text).strip()


def text_segments(body: str) -> list[str]:
    """Runs of plain prose (at least three words) and code lines of a Markdown body, as they appear in
    the page's text. Math and inline code end a run (MathJax and Sphinx render them differently)."""
    segments: list[str] = []
    for token in _md_parser().parse(body):
        if token.type == "fence" and not token.info.startswith("{"):
            segments += [ln.strip() for ln in token.content.splitlines() if len(ln.strip()) >= 12]
        if token.type != "inline":
            continue
        run = ""
        for child in token.children or []:
            if child.type == "text":
                run += child.content
            elif child.type in ("softbreak", "hardbreak"):
                run += " "
            elif child.type.endswith(("_open", "_close")):
                continue
            else:
                segments.append(run)
                run = ""
        segments.append(run)
    out = []
    for seg in segments:
        seg = normalize(seg)
        if len(seg) >= 16 and len(seg.split()) >= 3:
            out.append(seg)
    return out


def all_solutions() -> list[tuple[str, str, str, list[str], str]]:
    """(document, label, html page, segments, outside text) for every solution in the book."""
    found = []
    for doc in toc_documents():
        path = source_path(doc)
        blocks = markdown_blocks(path)
        # Words that also stand outside every solution (prose, code cells) prove nothing either way.
        outside = normalize(" ".join([outside_solutions(b) for b in blocks] + code_cells(path)))
        for block in blocks:
            for label, body in solution_regions(block):
                found.append((doc, label, doc + ".html", text_segments("\n".join(body)), outside))
    return found


@functools.cache
def _soup(path: Path):
    from bs4 import BeautifulSoup

    return BeautifulSoup(path.read_text(encoding="utf8"), "html.parser")


def _article(soup):
    article = soup.select_one("article.bd-article") or soup.select_one('[role="main"]') or soup.body
    return article


def _require(folder: Path, message: str):
    if not folder.is_dir():
        pytest.fail(message)


# --------------------------------------------------------------------------------------------------
# Static checks


def test_sources_have_solutions():
    """The solution scanner finds the book's solutions (a scanner that finds none checks nothing)."""
    solutions = all_solutions()
    assert len(solutions) >= 20, f"only {len(solutions)} solutions found in the sources"
    empty = [(doc, label) for doc, label, _, segs, _ in solutions if not segs]
    assert len(empty) < len(solutions) / 4, f"solutions with no checkable text: {empty}"


def test_solutions_inside_their_fold():
    """Full edition: each solution's text is inside a folded ``div.solution`` (dropdown)."""
    _require(HTML, MISSING)
    problems = []
    for doc, label, page, segments, outside in all_solutions():
        article = _article(_soup(HTML / page))
        folds = article.select("div.solution")
        unfolded = [f.get("id") for f in folds if "dropdown" not in (f.get("class") or [])]
        if unfolded:
            problems.append(f"{page}: solutions not folded (no :class: dropdown): {unfolded}")
        inside = normalize(" ".join(f.get_text() for f in folds))
        for seg in segments:
            if seg in outside:  # the same words also stand in the prose: no evidence either way
                continue
            if seg not in inside:
                problems.append(f"{page}: solution {label}: {seg[:70]!r} is not inside a solution fold")
    assert not problems, "\n".join(sorted(set(problems)))


def _student_edition_current() -> bool:
    index = STUDENT_HTML / "index.html"
    if not index.exists():
        return False
    sources = [ROOT / "_config.yml", ROOT / "_toc.yml"] + [source_path(d) for d in toc_documents()]
    return all(p.stat().st_mtime <= index.stat().st_mtime for p in sources)


@pytest.fixture(scope="module")
def student_html() -> Path:
    """The student edition, built by `make book-student` when missing or older than a source. It reuses
    the notebooks' committed outputs (no execution), so the build takes seconds, not minutes."""
    if not os.environ.get("BOOK_STUDENT_HTML") and not _student_edition_current():
        done = subprocess.run(["make", "--no-print-directory", "book-student"], cwd=ROOT,
                              capture_output=True, text=True, timeout=900)
        if done.returncode != 0:
            pytest.fail(f"{MISSING_STUDENT}; building it failed:\n{(done.stdout + done.stderr)[-3000:]}")
    _require(STUDENT_HTML, MISSING_STUDENT)
    return STUDENT_HTML


def test_student_edition_has_no_solutions(student_html):
    """Student edition: no solution text at all (checked against the text of every source solution)."""
    problems = []
    for doc, label, page, segments, outside in all_solutions():
        path = student_html / page
        if not path.exists():
            problems.append(f"student edition has no page {page}")
            continue
        article = _article(_soup(path))
        if article.select("div.solution"):
            problems.append(f"{page}: a div.solution in the student edition")
        text = normalize(article.get_text())
        for seg in segments:
            if seg not in outside and seg in text:
                problems.append(f"{page}: solution {label} leaks into the student edition: {seg[:70]!r}")
    assert not problems, "\n".join(sorted(set(problems)))


def _png_dpi(data: bytes) -> float | None:
    """Horizontal density of a PNG from its pHYs chunk (None when it has none or no metre unit)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos = 8
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        if kind == b"pHYs":
            x, _, unit = struct.unpack(">IIB", data[pos + 8 : pos + 17])
            return x * 0.0254 if unit == 1 else None
        if kind in (b"IDAT", b"IEND"):
            return None
        pos += 12 + length
    return None


def _page_images(rel: str) -> list[Path]:
    article = _article(_soup(HTML / rel))
    images = []
    for img in article.select("img"):
        src = img.get("src") or ""
        if not src or src.startswith(("data:", "http:", "https:")):
            continue
        images.append(((HTML / rel).parent / unquote(src.split("?")[0])).resolve())
    return images


def test_figures_are_high_density():
    """Every figure is SVG or a PNG of at least 150 dpi (matplotlib's 100 dpi makes text small and soft)."""
    _require(HTML, MISSING)
    problems = []
    n = 0
    for rel in _built_pages():
        for path in _page_images(rel):
            n += 1
            if path.suffix.lower() == ".svg":
                continue
            if path.suffix.lower() != ".png":
                problems.append(f"{rel}: {path.name} is neither SVG nor PNG")
                continue
            dpi = _png_dpi(path.read_bytes())
            if dpi is None or dpi < MIN_DPI - 0.5:
                problems.append(f"{rel}: {path.name} is {dpi and round(dpi)} dpi (< {MIN_DPI})")
    assert n > 0, "no figures found in the book"
    assert not problems, "\n".join(problems)


# An alt text that is only a file name or a content hash (what MyST-NB writes when a cell's metadata
# gives none) describes nothing to a reader who cannot see the figure.
_HASH_ALT = re.compile(r"^(?:\.\./)*(?:_images/)?[0-9a-f]{16,}(?:\.\w+)?$")


def figure_problems(rel: str) -> tuple[int, list[str]]:
    """(figures on the page, problems): every figure image has an alt text that describes it and sits
    in a ``<figure>`` whose caption is numbered ("Fig. 3.2") and says something."""
    problems = []
    n = 0
    for img in _article(_soup(HTML / rel)).select("img"):
        src = img.get("src") or ""
        if not src or src.startswith("data:") or img.find_parent(class_="animation"):
            continue  # the frames of a matplotlib animation (embedded, captioned by its cell)
        n += 1
        name = src.rsplit("/", 1)[-1][:24]
        alt = (img.get("alt") or "").strip()
        if not alt or alt == src or _HASH_ALT.match(alt) or len(alt.split()) < 4:
            problems.append(f"{rel}: figure {name}: alt text {alt[:40]!r} does not describe it")
        figure = img.find_parent("figure")
        caption = figure.select_one("figcaption") if figure else None
        number = caption.select_one(".caption-number") if caption else None
        if number is None:
            problems.append(f"{rel}: figure {name}: no numbered caption")
            continue
        words = normalize(caption.get_text().replace(number.get_text(), "")).strip(" #")
        if len(words.split()) < 3:
            problems.append(f"{rel}: figure {name}: caption {words!r} says nothing")
    return n, problems


def test_figures_have_alt_text_and_numbered_captions():
    """Every figure image: alt text that describes it (not its hash) and a numbered caption."""
    _require(HTML, MISSING)
    problems, counts = [], []
    for rel in _built_pages():
        n, found = figure_problems(rel)
        problems += found
        if found:
            counts.append(f"{rel}: {len(found)} problems in {n} figures")
    assert not problems, "\n".join(counts + problems)


def test_figure_check_catches_a_hash_alt(tmp_path, monkeypatch):
    """The figure check rejects a hash alt text and a figure with no caption, and accepts a described,
    numbered one."""
    good = ('<figure><img src="../_images/a.png" alt="The error of the series against theta, flat near 1e-16">'
            '<figcaption><p><span class="caption-number">Fig. 2.1 </span><span>The series is exact to rounding.</span></p>'
            '</figcaption></figure>')
    bad = '<img alt="../_images/eace764c339a012e2e9e39b3725fe723.png" src="../_images/eace764c339a012e2e9e39b3725fe723.png">'
    (tmp_path / "p.html").write_text(f'<article class="bd-article">{good}{bad}</article>', encoding="utf8")
    monkeypatch.setattr(sys.modules[__name__], "HTML", tmp_path)
    n, found = figure_problems("p.html")
    assert n == 2 and len(found) == 2, found
    assert "alt text" in found[0] and "no numbered caption" in found[1]


_HEADINGS = {"h1", "h2", "h3", "h4", "h5", "h6"}


def label_target_problem(el) -> str | None:
    """Why a link to ``el`` (found by its id) does not land where the label's author meant, or None.
    MyST puts a label written before a heading on an empty span just before the ``<h2>``; written
    after the heading, it goes on the paragraph below it, and the link scrolls the heading away."""
    if el.name in _HEADINGS or el.name == "section":
        return None
    if el.name == "span" and not el.get_text(strip=True):
        nxt = el.find_next_sibling()
        if nxt is not None and nxt.name in _HEADINGS:
            return None
        if nxt is not None and nxt.name == "span" and not nxt.get_text(strip=True):
            return label_target_problem(nxt)  # two labels before one heading
        return f"an empty label before a <{nxt.name if nxt else 'nothing'}>, not before a heading"
    if el.name == "p":
        prev = el.find_previous_sibling()
        if prev is not None and prev.name in _HEADINGS:
            return f"the label is on the paragraph after the heading {prev.get_text(strip=True).rstrip('#')!r}: put it before the heading"
    return None


def test_reference_labels_land_on_headings():
    """A ``{ref}`` link to a section lands on the heading: its label stands before the heading, not on
    the paragraph after it."""
    _require(HTML, MISSING)
    problems = []
    for rel in _built_pages():
        page_path = HTML / rel
        for a in _article(_soup(page_path)).select("a.reference.internal[href]"):
            parsed = urlparse(a["href"])
            if not parsed.fragment:
                continue
            target = (page_path.parent / unquote(parsed.path)).resolve() if parsed.path else page_path
            if not target.exists():
                continue  # test_cross_references_resolve reports it
            el = _soup(target).find(id=parsed.fragment)
            why = el is not None and label_target_problem(el)
            if why:
                problems.append(f"{rel}: link to {a['href']!r}: {why}")
    assert not problems, "\n".join(sorted(set(problems)))


def test_label_check_catches_a_label_after_its_heading():
    from bs4 import BeautifulSoup

    html = ('<section><span id="a"></span><h2>A</h2><p id="b">text</p></section>'
            '<section><h2>C</h2><p id="c">after</p><span id="d"></span><p>x</p></section>')
    soup = BeautifulSoup(html, "html.parser")
    assert label_target_problem(soup.find(id="a")) is None
    assert label_target_problem(soup.find(id="b")) is not None  # a paragraph right after a heading
    assert label_target_problem(soup.find(id="c")) is not None
    assert label_target_problem(soup.find(id="d")) is not None


def _api_page() -> Path:
    matches = [HTML / rel for rel in PAGES if rel.endswith("api_reference.html") and _built(rel)]
    assert matches, "no API reference page (book/*api_reference.html) among the built pages of _toc.yml"
    return matches[0]


def test_api_reference_documents_all():
    """Every public name of the package has an entry in the API reference."""
    _require(HTML, MISSING)
    import rotations

    soup = _soup(_api_page())
    ids = {el.get("id") for el in soup.select("[id]")}
    missing = [name for name in rotations.__all__ if f"rotations.{name}" not in ids]
    assert not missing, f"not documented in {_api_page().name}: {missing}"


def _repo_files() -> set[str]:
    skip = {".git", ".venv", "node_modules", "_build", ".coord", "__pycache__"}
    names = set()
    for dirpath, dirnames, filenames in os.walk(ROOT):
        dirnames[:] = [d for d in dirnames if d not in skip]
        rel = Path(dirpath).relative_to(ROOT)
        for f in filenames:
            names.add((rel / f).as_posix())
    return names


_FILE_NAME = re.compile(r"(?<![\w/.-])((?:[\w-]+/)*[\w-]+\.(?:md|ipynb|yml|yaml|toml|cfg|txt|json|py))\b")


def test_api_reference_names_no_missing_file():
    """The API reference (the package docstring) only points to files that are in the repository."""
    _require(HTML, MISSING)
    text = _article(_soup(_api_page())).get_text()
    files = _repo_files()
    problems = []
    for name in sorted(set(_FILE_NAME.findall(text))):
        if name in files or any(f.endswith("/" + name) for f in files):
            continue
        problems.append(name)
    assert not problems, f"{_api_page().name} mentions files not in the repository: {problems}"


def _chapter_numbers() -> dict[str, str]:
    """page (``book/04_rodrigues.html``) -> its number in the sidebar (``4``)."""
    soup = _soup(HTML / "book" / "intro.html") if (HTML / "book" / "intro.html").exists() else None
    if soup is None:
        soup = _soup(HTML / _built_pages()[0])
    numbers = {}
    for a in soup.select("nav.bd-docs-nav a.reference.internal"):
        m = re.match(r"\s*(\d+)\.\s", a.get_text())
        href = (a.get("href") or "").split("#")[0]
        if m and href:
            numbers["book/" + href] = m.group(1)
    return numbers


def test_chapters_and_exercises_are_numbered():
    """Chapters carry numbers in the sidebar, and exercise M of chapter N is "Exercise N.M"."""
    _require(HTML, MISSING)
    numbers = _chapter_numbers()
    chapters = [d + ".html" for d in numbered_documents()]
    assert chapters, "_toc.yml has no numbered part"
    assert [c for c in chapters if c not in numbers] == [], f"chapters without a number: {numbers}"
    problems = []
    # File names follow the reading order: book/04_rodrigues is chapter 4 (the download button and
    # every link carry the file name, so a file named after another number misleads the reader).
    for page in chapters:
        m = re.match(r"book/(\d+)_", page)
        if m and int(m.group(1)) != int(numbers[page]):
            problems.append(f"{page} is chapter {numbers[page]} in the sidebar")
    for page in chapters:
        for title in _article(_soup(HTML / page)).select("div.exercise p.admonition-title"):
            number = title.select_one(".caption-number")
            got = number.get_text().strip() if number else title.get_text()
            if not re.fullmatch(rf"Exercise {numbers[page]}\.\d+", got):
                problems.append(f"{page}: {got!r} is not numbered in chapter {numbers[page]}")
    assert not problems, "\n".join(problems)


def _exercise_numbers() -> dict[str, tuple[str, str]]:
    """ "N.M" -> (page, id) for every exercise of the book."""
    found = {}
    for page in _built_pages():
        for div in _article(_soup(HTML / page)).select("div.exercise"):
            number = div.select_one("p.admonition-title .caption-number")
            if number:
                found[number.get_text().replace("Exercise", "").strip()] = (page, div.get("id"))
    return found


def test_cross_references_resolve():
    """Every internal link lands on an element of the page that holds it; an "Exercise N.M" link lands
    on exercise N.M; every "chapter N, exercise M" and "Exercise N.M" named in the prose exists."""
    _require(HTML, MISSING)
    exercises = _exercise_numbers()
    numbers = _chapter_numbers()
    problems = []
    for rel in _built_pages():
        page_path = HTML / rel
        article = _article(_soup(page_path))
        for a in article.select("a.reference.internal[href]"):
            href = a["href"]
            parsed = urlparse(href)
            target = (page_path.parent / unquote(parsed.path)).resolve() if parsed.path else page_path
            if not target.exists():
                problems.append(f"{rel}: link {href!r} to a missing page")
                continue
            target_rel = target.relative_to(HTML.resolve()).as_posix()
            if parsed.fragment:
                if _soup(target).find(id=parsed.fragment) is None:
                    problems.append(f"{rel}: link {href!r}: no #{parsed.fragment} on {target_rel}")
                    continue
            m = re.match(r"\s*Exercise (\d+\.\d+)", a.get_text())
            if m:
                held = exercises.get(m.group(1))
                if held != (target_rel, parsed.fragment):
                    problems.append(f"{rel}: {a.get_text().strip()!r} links to {href}, exercise is at {held}")
        text = normalize(article.get_text())
        for chapter, exercise in re.findall(r"[Cc]hapter (\d+), [Ee]xercise (\d+)", text):
            if f"{chapter}.{exercise}" not in exercises:
                problems.append(f"{rel}: the text names chapter {chapter}, exercise {exercise}: none such")
        for ref in re.findall(r"Exercise (\d+\.\d+)", text):
            if ref not in exercises:
                problems.append(f"{rel}: the text names Exercise {ref}: none such")
        for chapter in re.findall(r"[Cc]hapter (\d+)\b", text):
            if chapter not in numbers.values():
                problems.append(f"{rel}: the text names chapter {chapter}: none such")
    assert not problems, "\n".join(sorted(set(problems)))


_SYMBOL_NAME = re.compile(r"""Symbol\(\s*r?(["'])(.*?)\1""")


def _unbrace(tex: str) -> str:
    return re.sub(r"([_^])\{(\\[a-zA-Z]+|[^{}\\])\}", r"\1\2", tex)


def test_sympy_labels_print_as_written():
    """A ``sp.Symbol`` used as a LaTeX label must print as written. SymPy reads ``^`` and ``_`` in a
    name without ``{`` as super/subscripts: ``S^3 + \\theta^2 S`` prints as ``S^{3 + \\theta2 S}``."""
    import sympy as sp

    problems = []
    for doc in toc_documents():
        for cell in code_cells(source_path(doc)):
            for _, name in _SYMBOL_NAME.findall(cell):
                name = name.encode().decode("unicode_escape") if "\\\\" in name else name
                if not re.search(r"[\\ +()\[\]/]", name):
                    continue  # a plain symbol name such as "v0" or "S"
                # `_{\times}` and `_\times` typeset alike: compare with one-token scripts unbraced.
                printed = _unbrace(sp.latex(sp.Symbol(name)))
                if printed != _unbrace(name):
                    problems.append(f"{doc}: Symbol({name!r}) prints as {printed!r}")
    assert not problems, "\n".join(problems)


# A character below U+0020 in a source is never meant: it is a TeX command written in a Python string
# without r"" (the notebook was edited by a script), whose backslash escape became a control character:
# \a of \approx is BEL, \b of \beta/\begin BS, \f of \frac FF, \v of \vec/\varphi VT, \t of \theta/\tau/
# \times/\top TAB. In math, MathJax 3.2.2 (book/_static/mathjax) then throws inside its TeX parser: a
# character no TeX map knows goes to BaseConfiguration's Other(), which reads getRange(c)[4], and
# getRange is null below U+0020 (its RANGES start there), so the page shows "Cannot read properties of
# null (reading '4')" in an mjx-merror (chapter 14's "\sin 5° \approx 0.09" did). Outside math the
# character is lost silently. Only newline is allowed in sources and in outputs the page typesets
# (LaTeX, Markdown, HTML); printed text (stream, text/plain) may also hold a tab.
_CONTROL = re.compile(r"[\x00-\x09\x0b-\x1f\x7f]")
_CONTROL_IN_TEXT = re.compile(r"[\x00-\x08\x0b-\x1f\x7f]")
_ESCAPES = {"\a": r"\a (\approx?)", "\b": r"\b (\beta, \begin?)", "\f": r"\f (\frac?)",
            "\v": r"\v (\vec, \varphi?)", "\t": r"\t (\theta, \tau, \times, \top?)", "\r": r"\r (\rho, \right?)"}


def control_characters(path: Path) -> list[str]:
    """Each control character in the Markdown, code and text outputs of a source, with where it is."""
    found = []

    def scan(text: str, where: str, pattern: re.Pattern) -> None:
        for m in pattern.finditer(text):
            context = text[max(0, m.start() - 25) : m.end() + 25]
            hint = _ESCAPES.get(m.group(), "")
            found.append(f"{path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}: {where}: "
                         f"U+{ord(m.group()):04X} in {context!r}" + (f": a Python escape {hint}" if hint else ""))

    if path.suffix != ".ipynb":
        scan(path.read_text(encoding="utf8"), "text", _CONTROL)
        return found
    nb = nbformat.read(path, as_version=4)
    for i, cell in enumerate(nb.cells):
        scan(cell.source, f"cell {i} ({cell.cell_type})", _CONTROL)
        for output in cell.get("outputs", []):
            scan(output.get("text", ""), f"cell {i} output", _CONTROL_IN_TEXT)
            for kind, value in output.get("data", {}).items():
                if kind.startswith("image/") or not isinstance(value, str):
                    continue
                scan(value, f"cell {i} output {kind}", _CONTROL_IN_TEXT if kind == "text/plain" else _CONTROL)
    return found


def test_sources_have_no_control_characters():
    """No control character (but newline) in any source of the book: MathJax fails on one in math."""
    docs = toc_documents()
    assert len(docs) > 10, f"only {len(docs)} documents in _toc.yml"
    problems = [p for doc in docs for p in control_characters(source_path(doc))]
    assert not problems, "\n".join(problems)


def test_control_character_check_catches_an_escape(tmp_path):
    """The check finds the BEL that a non-raw "\\approx" leaves, in Markdown and in a LaTeX output."""
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("only about $\\sin 5° \approx 0.09$ times"),
                nbformat.v4.new_code_cell("x = 1", outputs=[nbformat.v4.new_output(
                    "execute_result", data={"text/latex": "$\theta$", "text/plain": "ok\tok"}, execution_count=1)])]
    path = tmp_path / "nb.ipynb"
    nbformat.write(nb, path)
    found = control_characters(path)
    assert len(found) == 2, found
    assert "U+0007" in found[0] and r"\approx" in found[0] and "cell 0 (markdown)" in found[0]
    assert "U+0009" in found[1] and "cell 1 output text/latex" in found[1]  # the tab of text/plain is fine


def stray_dollars(markdown: str) -> list[str]:
    """Prose that holds a ``$`` after the book's parser (MyST's dollarmath) has taken the math out.

    Display math that starts on the line after prose (no blank line before ``$$``) cannot interrupt a
    paragraph: dollarmath reads it as a lone ``$`` and inline math, pairs the closing ``$$`` with the
    next ``$``, and a whole paragraph is typeset as math while a ``$`` shows in the text. MathJax
    reports no error, so the browser checks cannot see it. An unpaired ``$`` is caught the same way."""
    found = []
    for token in _md_parser().parse(markdown):
        for child in token.children or []:
            if child.type == "text" and "$" in child.content:
                line = token.map[0] + 1 if token.map else "?"
                found.append(f"line {line} of the block: a $ left in the text {child.content[:60]!r}")
    return found


def test_display_math_stands_alone():
    """No ``$`` is left in the prose: each ``$$`` block is its own paragraph, every ``$`` is paired."""
    problems = []
    for doc in toc_documents():
        for i, block in enumerate(markdown_blocks(source_path(doc))):
            problems += [f"{doc}, Markdown block {i}: {p}" for p in stray_dollars(block)]
    assert not problems, ("put a blank line before and after each $$ ... $$ block:\n" + "\n".join(problems))


def test_stray_dollar_check_catches_display_math_in_a_paragraph():
    """The check finds ``$$`` that follows prose directly, and accepts it with a blank line around it."""
    assert stray_dollars("the path is\n$$\nx = 1\n$$\nwith more.")
    assert stray_dollars("costs $5 and more")
    assert not stray_dollars("the path is\n\n$$\nx = 1\n$$\n\nwith $y$ more.")


# --------------------------------------------------------------------------------------------------
# Browser checks


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - signature fixed by http.server
        pass


@contextlib.contextmanager
def _serve(directory: Path):
    handler = functools.partial(_QuietHandler, directory=str(directory))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}"
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=10)


@pytest.fixture(scope="module")
def server():
    if not HTML.is_dir():
        pytest.fail(MISSING)
    with _serve(HTML) as url:
        yield url


@pytest.fixture(scope="module")
def browser_context():
    if not HTML.is_dir():
        pytest.fail(MISSING)
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} not found: install Debian's chromium (apt-get install -y chromium)")
    from playwright.sync_api import sync_playwright

    profile = tempfile.mkdtemp(prefix="book-chromium-")
    try:
        with sync_playwright() as p:
            context = p.chromium.launch_persistent_context(
                profile,
                executable_path=CHROMIUM,
                headless=True,
                args=CHROMIUM_ARGS,
                viewport={"width": 1280, "height": 900},
                service_workers="block",
            )
            context.set_default_timeout(60_000)
            try:
                yield context
            finally:
                context.close()
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def _is_local(url: str) -> bool:
    parsed = urlparse(url)
    if parsed.scheme in ("data", "blob", "about", "file"):
        return True
    return parsed.hostname == "127.0.0.1"


def _open(context, url: str, width: int = 1280):
    """Load ``url`` at ``width`` px and return (page, problems) once MathJax and every image are done."""
    problems: list[str] = []
    page = context.new_page()
    page.set_viewport_size({"width": width, "height": 900})

    def on_route(route):
        if _is_local(route.request.url):
            route.continue_()
        else:
            problems.append(f"request to a non-local address: {route.request.url}")
            route.abort()

    page.route("**/*", on_route)
    page.on(
        "console",
        lambda msg: problems.append(f"console {msg.type}: {msg.text} @ {msg.location}")
        if msg.type == "error"
        else None,
    )
    page.on("pageerror", lambda exc: problems.append(f"uncaught exception: {exc}"))
    page.on(
        "requestfailed",
        lambda req: problems.append(f"request failed: {req.url} ({req.failure})"),
    )
    page.on(
        "response",
        lambda resp: problems.append(f"HTTP {resp.status}: {resp.url}") if resp.status >= 400 else None,
    )
    pending: dict[str, int] = {}

    def started(req):
        pending[req.url] = pending.get(req.url, 0) + 1

    def ended(req):
        pending[req.url] = pending.get(req.url, 1) - 1

    page.on("request", started)
    page.on("requestfinished", ended)
    page.on("requestfailed", ended)
    page.goto(url, wait_until="load")
    # MathJax 3: startup.promise resolves after the initial typeset (fonts included, CHTML output).
    page.evaluate(
        """async () => {
            if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
                await MathJax.startup.promise;
            }
            await document.fonts.ready;
        }"""
    )
    # Load every image, including lazy ones below the fold, and wait for each to finish.
    page.evaluate(
        """async () => {
            await Promise.all([...document.images].map(img => {
                img.loading = 'eager';
                if (img.complete) return null;
                return new Promise(resolve => { img.onload = img.onerror = resolve; });
            }));
        }"""
    )
    # Wait for the network to go quiet. Under a loaded machine Playwright's networkidle event can come
    # late; what matters is whether a request is still open, so only that is reported.
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    try:
        page.wait_for_load_state("networkidle", timeout=20_000)
    except PlaywrightTimeout:
        page.wait_for_timeout(2_000)
        still_open = sorted(u for u, n in pending.items() if n > 0)
        if still_open:
            problems.append(f"requests still open 22 s after load: {still_open[:5]}")
    return page, problems


def _keep_screenshot(page, name: str) -> None:
    if KEEP_SCREENSHOTS:
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOTS / name), full_page=True)


def _screenshot_name(rel: str, width: int = 1280) -> str:
    suffix = "" if width == 1280 else f"@{width}"
    return rel.removesuffix(".html").replace("/", "__") + suffix + ".png"


_VISIBLE_TEXT = """() => {
    const body = document.body.cloneNode(true);
    body.querySelectorAll('pre, code, script, style, mjx-assistive-mml').forEach(el => el.remove());
    const holder = document.createElement('div');
    holder.style.position = 'absolute';
    holder.style.left = '-99999px';
    holder.appendChild(body);
    document.documentElement.appendChild(holder);
    const t = holder.innerText;
    holder.remove();
    return t;
}"""

# Every link in an exercise or solution box, and every link that points at one. Links to another page
# are clicked with their navigation prevented (the handlers still run), so the page stays put.
_CLICK_LINKS = """async () => {
    const boxes = '.exercise, .solution';
    const links = [...document.querySelectorAll('article a[href]')].filter(a => {
        if (a.closest(boxes)) return true;
        const hash = a.getAttribute('href').split('#')[1];
        const target = hash && document.getElementById(decodeURIComponent(hash));
        return !!(target && target.closest(boxes));
    });
    const stay = e => {
        const a = e.target.closest && e.target.closest('a[href]');
        if (a && !a.getAttribute('href').startsWith('#')) e.preventDefault();
    };
    window.addEventListener('click', stay, true);
    for (const a of links) {
        a.click();
        const inner = a.querySelector('span');
        if (inner) inner.click();
        await new Promise(r => setTimeout(r, 0));
    }
    window.removeEventListener('click', stay, true);
    return links.length;
}"""

_FOLDED = """() => [...document.querySelectorAll('.solution.dropdown')].filter(sol =>
    [...sol.children].some(el => !el.classList.contains('admonition-title')
        && getComputedStyle(el).visibility !== 'hidden' && el.getBoundingClientRect().height > 0)
).map(sol => sol.id)"""

_OPEN_FOLDS = """async () => {
    document.querySelectorAll('.toggle-hidden').forEach(el => el.classList.remove('toggle-hidden'));
    document.querySelectorAll('details').forEach(d => { d.open = true; });
    await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
}"""

# Horizontal overflow: the page must not scroll sideways, and each block either fits inside the content
# column or scrolls inside its own box (overflow-x auto/scroll). Content wider than a box that neither
# shows nor scrolls it (overflow hidden/clip) is clipped; wider content with overflow visible spills.
_OVERFLOW = """() => {
    const problems = [];
    const root = document.documentElement;
    if (root.scrollWidth > root.clientWidth + 1)
        problems.push(`the page scrolls sideways: ${root.scrollWidth} px of content in ${root.clientWidth} px`);
    const article = document.querySelector('article.bd-article') || document.querySelector('[role="main"]');
    const col = article.getBoundingClientRect();
    const sel = 'mjx-container[display="true"], div.math, .admonition, .cell_output, .output, '
        + 'div.highlight, pre, table, img, .animation, div.rot3d';
    const describe = el => {
        const text = (el.innerText || el.getAttribute('src') || '').replace(/\\s+/g, ' ').slice(0, 60);
        return `${el.tagName.toLowerCase()}.${[...el.classList].join('.')} "${text}"`;
    };
    for (const el of article.querySelectorAll(sel)) {
        const r = el.getBoundingClientRect();
        if (r.width === 0 && r.height === 0) continue;
        const style = getComputedStyle(el);
        const scrolls = ['auto', 'scroll'].includes(style.overflowX);
        const inScroller = (() => {
            for (let p = el.parentElement; p && p !== article; p = p.parentElement) {
                if (['auto', 'scroll'].includes(getComputedStyle(p).overflowX)) return p;
            }
            return null;
        })();
        if (!inScroller && (r.left < col.left - 1 || r.right > col.right + 1))
            problems.push(`${describe(el)}: box [${Math.round(r.left)}, ${Math.round(r.right)}] outside the column `
                + `[${Math.round(col.left)}, ${Math.round(col.right)}]`);
        if (el.scrollWidth > el.clientWidth + 1 && !scrolls && el.tagName !== 'IMG')
            problems.push(`${describe(el)}: ${el.scrollWidth} px of content in a ${el.clientWidth} px box `
                + `with overflow-x ${style.overflowX}`);
        if (['hidden', 'clip'].includes(style.overflowY) && el.scrollHeight > el.clientHeight + 2)
            problems.push(`${describe(el)}: clipped vertically (${el.scrollHeight} px in ${el.clientHeight} px)`);
    }
    return problems;
}"""


def _check_page(page, source: str) -> list[str]:
    problems = []
    has_math = 'class="math' in source
    if has_math and page.evaluate("document.querySelectorAll('mjx-container').length") == 0:
        problems.append("the page has math but MathJax typeset nothing (no mjx-container)")
    errors = page.evaluate(
        "[...document.querySelectorAll('mjx-merror')].map(e => e.getAttribute('data-mjx-error') || e.textContent)"
    )
    if errors:
        problems.append(f"MathJax errors: {errors}")
    text = page.evaluate(_VISIBLE_TEXT)
    for raw in ("$$", "\\begin{", "\\left", "\\right"):
        if raw in text:
            i = text.index(raw)
            problems.append(f"raw {raw!r} left untypeset in the page text: ...{text[max(0, i - 40) : i + 40]!r}")
    broken = page.evaluate(
        """() => [...document.images]
            .filter(img => !(img.complete && img.naturalWidth > 0))
            .map(img => img.currentSrc || img.src)"""
    )
    if broken:
        problems.append(f"images did not load: {broken}")
    soft = page.evaluate(
        """() => [...document.querySelectorAll('article img')]
            .filter(img => img.src.includes('/_images/') && img.src.endsWith('.png'))
            .filter(img => img.clientWidth > 0 && img.naturalWidth < 1.5 * img.clientWidth)
            .map(img => `${img.src.split('/').pop()}: ${img.naturalWidth} px shown at ${img.clientWidth} px`)"""
    )
    if soft:
        problems.append(f"figures shown at less than 1.5 image pixels per CSS pixel: {soft}")
    return problems


# --------------------------------------------------------------------------------------------------
# Display math at 1280 px, folded solutions, interactive figures


# Display math (and printed output) that needs a sideways scroll at 1280 px: a key formula must fit
# the column there (it may scroll at 420 px). The TeX comes from MathJax's own list of typeset items, the place from the
# closest heading, so that a chapter's author can find the equation.
_SCROLLS_AT_1280 = """([math, outputs]) => {
    const article = document.querySelector('article.bd-article') || document.querySelector('[role="main"]');
    const tex = new Map();
    if (window.MathJax && MathJax.startup && MathJax.startup.document) {
        for (const item of MathJax.startup.document.math) {
            if (item.typesetRoot) tex.set(item.typesetRoot, item.math);
        }
    }
    const heading = el => {
        for (let s = el.closest('section'); s; s = s.parentElement && s.parentElement.closest('section')) {
            const h = s.querySelector(':scope > h1, :scope > h2, :scope > h3, :scope > h4');
            if (h) return h.textContent.replace('#', '').trim();
        }
        return '?';
    };
    const out = [];
    for (const el of math ? article.querySelectorAll('mjx-container[display="true"]') : []) {
        if (el.getBoundingClientRect().width === 0) continue;
        if (el.scrollWidth > el.clientWidth + 1) {
            const where = el.closest('.cell_output') ? 'an output' : 'the text';
            out.push(`display math in ${where} needs a sideways scroll at 1280 px (${el.scrollWidth} px in `
                + `${el.clientWidth} px) under "${heading(el)}": ${(tex.get(el) || el.textContent).replace(/\\s+/g, ' ').trim().slice(0, 90)}`);
        }
    }
    // Printed text outputs too (those shown, not folded ones): a table or a result that needs a
    // sideways scroll at 1280 px is cut off for a reader who does not notice the scroll bar (render
    // it as HTML, or print less per line).
    for (const el of outputs ? article.querySelectorAll('.cell_output pre') : []) {
        if (el.getBoundingClientRect().width === 0) continue;
        if (el.scrollWidth > el.clientWidth + 1) {
            const line = el.textContent.split('\\n').reduce((a, b) => (b.length > a.length ? b : a), '');
            out.push(`a text output needs a sideways scroll at 1280 px (${el.scrollWidth} px in ${el.clientWidth} px) `
                + `under "${heading(el)}": its longest line is ${line.length} characters: ${line.trim().slice(0, 70)}`);
        }
    }
    return out;
}"""

_SOLUTION_OPEN = """(id) => {
    const sol = document.getElementById(id);
    return [...sol.children].some(el => !el.classList.contains('admonition-title')
        && getComputedStyle(el).visibility !== 'hidden' && el.getBoundingClientRect().height > 0);
}"""


def _check_solution_titles(page) -> list[str]:
    """A click on a solution's title unfolds it, wherever it lands: on the link to the exercise that
    makes up most of the title, or on the words before it; a second click folds it again. The click
    is a real one (Playwright moves the mouse there), so a handler that throws or a link that jumps
    away shows up as a problem."""
    problems = []
    ids = page.evaluate("[...document.querySelectorAll('article .solution.dropdown')].map(s => s.id)")
    for sid in ids:
        title = page.locator(f'[id="{sid}"] > .admonition-title')
        link = title.locator("a[href]")
        where = link.first if link.count() else title
        url = page.url
        where.click()
        page.wait_for_timeout(30)
        if not page.evaluate(_SOLUTION_OPEN, sid):
            problems.append(f"{sid}: clicking its title ({title.inner_text().strip()[:50]!r}) does not unfold it")
        if page.url != url:
            problems.append(f"{sid}: clicking its title went to {page.url} instead of unfolding it")
        title.click(position={"x": 3, "y": 3})
        page.wait_for_timeout(30)
        if page.evaluate(_SOLUTION_OPEN, sid):
            problems.append(f"{sid}: a second click on its title does not fold it again")
    return problems


ROT3D_KINDS = {"euler", "slerp", "frames"}
# Where the chapters embed each figure (the book's conventions): named in a failure message.
ROT3D_WHERE = {"frames": "book/01_frames", "euler": "book/06_euler_angles",
               "slerp": "book/07_axis_angle or book/08_quaternions"}

# The geometry of a figure's drawing: every coordinate attribute of every shape, in order (text and
# descriptions excluded, so a changed readout alone does not count as a changed drawing).
_ROT3D_GEOMETRY = """(root) => [...root.querySelectorAll('svg g *')].map(e =>
    ['x1', 'y1', 'x2', 'y2', 'd', 'points', 'cx', 'cy', 'x', 'y'].map(a => e.getAttribute(a) || '').join(',')
).join(';')"""

_ROT3D_A11Y = """(root) => {
    const problems = [];
    const svgs = [...root.querySelectorAll('svg')];
    if (!svgs.length) problems.push('no drawing (svg)');
    for (const svg of svgs) {
        if (svg.getAttribute('role') !== 'img') problems.push('an svg without role="img"');
        const ids = (svg.getAttribute('aria-labelledby') || '').split(/\\s+/).filter(Boolean);
        const text = ids.map(id => (document.getElementById(id) || {}).textContent || '').join(' ').trim();
        if (text.split(/\\s+/).length < 8) problems.push(`an svg whose accessible description is too short: "${text}"`);
    }
    for (const input of root.querySelectorAll('input, select')) {
        if (!(input.getAttribute('aria-label') || '').trim()) problems.push(`control #${input.id} has no aria-label`);
        if (!root.querySelector(`label[for="${input.id}"]`)) problems.push(`control #${input.id} has no visible label`);
    }
    for (const input of root.querySelectorAll('input[type=range]')) {
        if (!root.querySelector(`output[for="${input.id}"]`)) problems.push(`slider #${input.id} has no numeric readout`);
    }
    if (root.scrollWidth > root.clientWidth + 1) problems.push(`the figure is wider than its box (${root.scrollWidth} px in ${root.clientWidth} px)`);
    return problems;
}"""


def _rot3d_matrix(widget) -> list[list[float]]:
    cells = [float(c.replace("\u2212", "-")) for c in widget.locator(".rot3d-matrix span").all_inner_texts()]
    assert len(cells) == 9, f"the matrix readout has {len(cells)} entries"
    return [cells[0:3], cells[3:6], cells[6:9]]


def _rot3d_vector(widget, name: str) -> list[float]:
    text = widget.locator(f'[data-readout="{name}"]').inner_text(timeout=5_000)
    inside = text.split("(")[-1].split(")")[0]
    return [float(x) for x in inside.split(",")]


def _exercise_rot3d(page, where: str) -> tuple[list[str], set[str]]:
    """Move every slider of every interactive figure on the page (by filling a new value, then by the
    arrow key) and check that the drawing and the readout change each time; check each figure's
    accessibility; for each kind, check that what it shows is right (gimbal lock at beta = 90 degrees,
    p_s = R_sb p_b). Returns the problems and the kinds found."""
    problems: list[str] = []
    kinds: set[str] = set()
    widgets = page.locator("div.rot3d")
    for i in range(widgets.count()):
        w = widgets.nth(i)
        kind = w.get_attribute("data-figure") or "?"
        kinds.add(kind)
        name = f"{where}: figure {i + 1} ({kind})"
        if "rot3d-ready" not in (w.get_attribute("class") or ""):
            problems.append(f"{name}: rot3d.js did not turn it into a figure")
            continue
        w.scroll_into_view_if_needed()
        problems += [f"{name}: {p}" for p in w.evaluate(_ROT3D_A11Y)]
        sliders = w.locator("input[type=range]")
        if sliders.count() == 0:
            problems.append(f"{name}: no slider")
        for j in range(sliders.count()):
            s = sliders.nth(j)
            lo, hi, step, value = (float(s.get_attribute(a) or 0) for a in ("min", "max", "step", "value"))
            value = float(s.input_value())
            target = lo + round((hi - lo) * 0.77 / step) * step
            if abs(target - value) < step / 2:
                target = lo + round((hi - lo) * 0.21 / step) * step
            out = w.locator(f'output[for="{s.get_attribute("id")}"]')
            label = s.get_attribute("aria-label")
            before, shown = w.evaluate(_ROT3D_GEOMETRY), out.inner_text()
            s.fill(f"{target:g}")
            after, shown_after = w.evaluate(_ROT3D_GEOMETRY), out.inner_text()
            if after == before:
                problems.append(f"{name}: moving the slider {label!r} to {target:g} does not change the drawing")
            if shown_after == shown:
                problems.append(f"{name}: moving the slider {label!r} does not change its readout ({shown!r})")
            s.focus()
            s.press("ArrowLeft")
            if w.evaluate(_ROT3D_GEOMETRY) == after:
                problems.append(f"{name}: the arrow key on the slider {label!r} does not change the drawing")
        for sel in w.locator("select").all():
            before = w.evaluate(_ROT3D_GEOMETRY)
            options = sel.locator("option").all()
            sel.select_option(options[-1].get_attribute("value"))
            if w.evaluate(_ROT3D_GEOMETRY) == before:
                problems.append(f"{name}: choosing {options[-1].inner_text()!r} does not change the drawing")
        problems += [f"{name}: {p}" for p in _check_rot3d_meaning(w, kind)]
    return problems, kinds


def _set(widget, name: str, value: float) -> None:
    widget.locator(f'input[data-name="{name}"]').fill(f"{value:g}", timeout=5_000)


def _check_rot3d_meaning(w, kind: str) -> list[str]:
    problems = []
    if kind == "euler":
        _set(w, "beta", 45)
        if "rot3d-locked" in (w.get_attribute("class") or ""):
            problems.append("marked as gimbal lock at beta = 45 degrees")
        _set(w, "beta", 90)
        _set(w, "alpha", 30)
        _set(w, "gamma", 40)
        note = w.locator(".rot3d-note").inner_text()
        if "rot3d-locked" not in (w.get_attribute("class") or "") or "lock" not in note.lower():
            problems.append(f"no gimbal-lock note at beta = 90 degrees (note: {note!r})")
        R = _rot3d_matrix(w)
        # At beta = +90 degrees the body x axis R e_x is -z_s: the alpha axis lies on the gamma axis...
        if max(abs(R[0][0]), abs(R[1][0]), abs(R[2][0] + 1)) > 1e-3:
            problems.append(f"at beta = 90 degrees the first column of R is {[r[0] for r in R]}, not (0, 0, -1)")
        # ... and R depends on alpha - gamma only: turning both by 25 degrees leaves it unchanged,
        # while the gimbal rings move.
        geometry = w.evaluate(_ROT3D_GEOMETRY)
        _set(w, "alpha", 55)
        _set(w, "gamma", 65)
        R2 = _rot3d_matrix(w)
        if max(abs(a - b) for ra, rb in zip(R, R2) for a, b in zip(ra, rb)) > 2e-3:
            problems.append(f"at gimbal lock R changed when alpha and gamma both grew by 25 degrees: {R} -> {R2}")
        if w.evaluate(_ROT3D_GEOMETRY) == geometry:
            problems.append("at gimbal lock the gimbal rings did not move with alpha and gamma")
        _set(w, "beta", 30)
        if "rot3d-locked" in (w.get_attribute("class") or ""):
            problems.append("still marked as gimbal lock at beta = 30 degrees")
    elif kind == "frames":
        _set(w, "theta", 70)
        R, pb, ps = _rot3d_matrix(w), _rot3d_vector(w, "p_b"), _rot3d_vector(w, "p_s")
        want = [sum(R[i][k] * pb[k] for k in range(3)) for i in range(3)]
        if max(abs(a - b) for a, b in zip(want, ps)) > 0.011:
            problems.append(f"p_s = {ps} is not R_sb p_b = {want}")
        _set(w, "theta", -40)
        if _rot3d_vector(w, "p_b") != pb:
            problems.append("p_b changed with the rotation of frame b (it is fixed in b)")
    elif kind == "slerp":
        _set(w, "theta", 120)
        qs = {}
        for t in (0, 0.5, 1):
            _set(w, "t", t)
            qs[t] = _rot3d_vector(w, "q")
        for t, q in qs.items():
            if abs(sum(x * x for x in q) - 1) > 0.005:
                problems.append(f"q({t}) = {q} is not a unit quaternion")
        # slerp at t = 1/2 lies halfway along the great arc: the angle from q(0) to q(1/2) is half
        # the angle from q(0) to q(1) (here theta/4 and theta/2 = 30 and 60 degrees).
        import math
        dot = lambda a, b: abs(sum(x * y for x, y in zip(a, b)))  # noqa: E731
        half = math.degrees(math.acos(min(1.0, dot(qs[0], qs[0.5]))))
        full = math.degrees(math.acos(min(1.0, dot(qs[0], qs[1]))))
        if abs(full - 60) > 0.5 or abs(half - 30) > 0.5:
            problems.append(f"the arc from q(0) to q(1/2) is {half:.1f} degrees and to q(1) {full:.1f} (want 30 and 60)")
    return problems


def test_rot3d_kinds_in_book():
    """The book embeds each interactive figure (euler, slerp, frames), and no other name: a misspelt
    ``data-figure`` would leave an empty box. The browser tests then move their sliders."""
    _require(HTML, MISSING)
    found: dict[str, list[str]] = {}
    for rel in _built_pages():
        for div in _article(_soup(HTML / rel)).select("div.rot3d"):
            found.setdefault(div.get("data-figure") or "", []).append(rel)
    unknown = {k: v for k, v in found.items() if k not in ROT3D_KINDS}
    missing = sorted(ROT3D_KINDS - set(found))
    assert not unknown, f"unknown data-figure names: {unknown}"
    assert not missing, ("interactive figures missing from the book: "
                         + ", ".join(f"{k} (expected in {ROT3D_WHERE[k]})" for k in missing)
                         + f"; found: {found}")


_ROT3D_PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>rot3d test page</title><link rel="stylesheet" href="rot3d.css"><script src="rot3d.js"></script></head>
<body><article class="bd-article" role="main" style="max-width: 46rem; margin: 0 auto; padding: 0 0.5rem">
<div class="rot3d" data-figure="euler"></div><p>Euler angles.</p>
<div class="rot3d" data-figure="slerp"></div><p>Slerp.</p>
<div class="rot3d" data-figure="frames"></div><p>Frames.</p>
</article></body></html>
"""


@pytest.mark.parametrize("width", WIDTHS)
def test_rot3d_widgets_standalone(width, browser_context, tmp_path):
    """book/_static/rot3d.js on a page of its own (so it is tested before any chapter embeds it): at
    1280 and 420 px, each of the three figures draws, every slider changes the drawing and its readout,
    what it shows is right, it fits its box, and nothing is logged to the console."""
    for name in ("rot3d.js", "rot3d.css"):
        shutil.copy(ROOT / "book" / "_static" / name, tmp_path / name)
    (tmp_path / "index.html").write_text(_ROT3D_PAGE, encoding="utf8")
    with _serve(tmp_path) as url:
        page, problems = _open(browser_context, f"{url}/index.html", width=width)
        try:
            found, kinds = _exercise_rot3d(page, f"test page at {width} px")
            problems += found
            assert kinds == ROT3D_KINDS, kinds
            problems += [f"at {width} px: {p}" for p in page.evaluate(_OVERFLOW)]
            # The figure's slerp against the axis-angle path it claims to follow, R0 exp(t theta [v]x).
            err = page.evaluate("""() => {
                const r = window.rot3d; let worst = 0;
                const q0 = [0.8, 0.2, -0.4, 0.4], n = Math.hypot(...q0), a = q0.map(x => x / n);
                const v = [2, -1, 2].map(x => x / 3);
                for (const th of [0.3, 1.7, 3.0]) {
                    const q1 = [Math.cos(th / 2), ...v.map(x => x * Math.sin(th / 2))];
                    const b = [a[0]*q1[0] - a[1]*q1[1] - a[2]*q1[2] - a[3]*q1[3], a[0]*q1[1] + a[1]*q1[0] + a[2]*q1[3] - a[3]*q1[2],
                               a[0]*q1[2] - a[1]*q1[3] + a[2]*q1[0] + a[3]*q1[1], a[0]*q1[3] + a[1]*q1[2] - a[2]*q1[1] + a[3]*q1[0]];
                    for (const t of [0, 0.25, 0.6, 1]) {
                        const R = r.quatToMat(r.slerp(a, b, t)), S = r.mul(r.quatToMat(a), r.axisAngle(v, t * th));
                        for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) worst = Math.max(worst, Math.abs(R[i][j] - S[i][j]));
                    }
                }
                return worst;
            }""")
            if err > 1e-12:
                problems.append(f"slerp differs from R0 exp(t theta [v]x) by {err:.2e}")
            _keep_screenshot(page, f"rot3d@{width}.png")
            assert not problems, "\n  ".join(problems)
        finally:
            page.close()


def test_rot3d_checks_catch_a_dead_figure(browser_context, tmp_path):
    """The figure checks can fail: a figure whose sliders draw nothing new, and one with no labels,
    are reported (a check that passes on a broken figure proves nothing)."""
    (tmp_path / "index.html").write_text(
        """<!doctype html><html><head><meta charset="utf-8"></head><body><article class="bd-article">
        <div class="rot3d rot3d-ready" data-figure="dead"><svg><g><line x1="0" y1="0" x2="1" y2="1"/></g></svg>
        <input type="range" id="a" min="0" max="10" step="1" value="5" aria-label="a"><output for="a">5</output></div>
        </article></body></html>""", encoding="utf8")
    with _serve(tmp_path) as url:
        page, _ = _open(browser_context, f"{url}/index.html")
        try:
            found, kinds = _exercise_rot3d(page, "dead")
        finally:
            page.close()
    text = "\n".join(found)
    assert kinds == {"dead"}
    assert "does not change the drawing" in text and "does not change its readout" in text, text
    assert 'role="img"' in text and "no visible label" in text, text


def _require_page(rel: str) -> None:
    if rel == MISSING:
        pytest.fail(MISSING)
    if not _built(rel):
        pytest.fail(f"{rel} is listed in _toc.yml but is not in {HTML}")


@pytest.mark.parametrize("rel", PAGES or [MISSING])
def test_page_renders(rel, server, browser_context):
    """At 1280 px: typeset math, no raw TeX, images loaded, folds folded, a solution's title unfolds it,
    links clickable, interactive figures respond, display math fits without a scroll, nothing overflows."""
    _require_page(rel)
    source = (HTML / rel).read_text(encoding="utf8")
    page, problems = _open(browser_context, f"{server}/{rel}")
    try:
        problems += _check_page(page, source)
        unfolded = page.evaluate(_FOLDED)
        if unfolded:
            problems.append(f"solutions shown unfolded on load: {unfolded}")
        problems += _check_solution_titles(page)
        if 'class="rot3d' in source:
            problems += _exercise_rot3d(page, rel)[0]
        problems += page.evaluate(_SCROLLS_AT_1280, [False, True])  # before the folds are opened
        n_links = page.evaluate(_CLICK_LINKS)
        if "exercise admonition" in source:
            assert n_links > 0, f"{rel}: no exercise/solution links found to click"
        page.wait_for_timeout(100)
        page.evaluate(_OPEN_FOLDS)
        problems += [f"at 1280 px: {p}" for p in page.evaluate(_OVERFLOW)]
        problems += page.evaluate(_SCROLLS_AT_1280, [True, False])  # solutions' math included
        _keep_screenshot(page, _screenshot_name(rel))
        assert not problems, f"{rel}:\n  " + "\n  ".join(problems)
    finally:
        page.close()


@pytest.mark.parametrize("rel", PAGES or [MISSING])
def test_page_fits_narrow(rel, server, browser_context):
    """At 420 px (a phone), with every fold open, every block fits or scrolls inside its own box."""
    _require_page(rel)
    page, problems = _open(browser_context, f"{server}/{rel}", width=420)
    try:
        page.evaluate(_OPEN_FOLDS)
        problems += [f"at 420 px: {p}" for p in page.evaluate(_OVERFLOW)]
        _keep_screenshot(page, _screenshot_name(rel, 420))
        assert not problems, f"{rel}:\n  " + "\n  ".join(problems)
    finally:
        page.close()


def test_search_snippets_readable(server, browser_context):
    """Over HTTP (`make serve`), a search lists results whose snippets carry no raw TeX, without errors."""
    page, problems = _open(browser_context, f"{server}/search.html?q=rodrigues")
    try:
        page.wait_for_function(
            "document.querySelectorAll('#search-results li p.context').length > 0", timeout=30_000
        )
        page.wait_for_load_state("networkidle")
        snippets = page.evaluate(
            "[...document.querySelectorAll('#search-results li p.context')].map(p => p.textContent)"
        )
        assert snippets, "the search for 'rodrigues' shows no snippet"
        raw = [s for s in snippets if re.search(r"\\[a-zA-Z]+|\\[()\[\]]|\$", s)]
        assert not raw, f"raw TeX in search snippets: {raw[:3]}"
        assert not problems, "search.html:\n  " + "\n  ".join(problems)
    finally:
        page.close()


def test_search_over_file_url(browser_context):
    """Opened from disk (file://), the search page still lists results and logs no error (no snippet
    fetch, which Chromium blocks across file:// origins)."""
    _require(HTML, MISSING)
    page, problems = _open(browser_context, (HTML / "search.html").as_uri() + "?q=rodrigues")
    try:
        page.wait_for_function("document.querySelectorAll('#search-results li').length > 0", timeout=30_000)
        page.wait_for_timeout(500)
        assert not problems, "search.html over file://:\n  " + "\n  ".join(problems)
    finally:
        page.close()


def test_rodrigues_screenshot(server, browser_context):
    """Screenshot of the Rodrigues chapter (book/04_rodrigues) for a person to look at."""
    matches = [rel for rel in PAGES if "rodrigues" in rel.lower()]
    if not matches:
        pytest.fail("no page whose name contains 'rodrigues' (chapter book/04_rodrigues not in the book)")
    rel = matches[0]
    page, problems = _open(browser_context, f"{server}/{rel}")
    try:
        assert page.evaluate("document.querySelectorAll('mjx-container').length") > 0, (
            f"{rel}: no typeset math on the Rodrigues page"
        )
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        out = SCREENSHOTS / "rodrigues.png"
        page.screenshot(path=str(out), full_page=True)
        assert out.stat().st_size > 0
        assert not problems, f"{rel}:\n" + "\n".join(problems)
    finally:
        page.close()


def test_helpers_catch_a_leaked_solution():
    """The scanner reads a three-backtick solution around a code fence whole (as its author meant)."""
    block = "```{solution} ex-x\n:class: dropdown\n\nFirst words of it here.\n```python\nx = 1 + 2 + 3 + 4\n```\nLast words after code.\n```\n"
    (label, body), = solution_regions(block)
    assert label == "ex-x"
    segs = text_segments("\n".join(body))
    assert "First words of it here." in segs and "Last words after code." in segs and "x = 1 + 2 + 3 + 4" in segs
    assert _png_dpi(b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 9) + b"pHYs" + struct.pack(">IIB", 7874, 7874, 1) + b"crc!") == pytest.approx(200, abs=0.1)
