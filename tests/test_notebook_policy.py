"""The book's editorial rules, checked mechanically over every document of _toc.yml.

Two groups of rules:

* **What nbval may ignore.** nbval compares every committed output with what re-running prints, after
  the substitutions in book/nbval_sanitize.cfg. A substitution or an ignore marker hides a figure from
  that comparison, so each is held to the book's rule: only what truly varies (timings, addresses,
  random ids), or a figure about someone else's floating point whose claim the cell asserts first.
* **A textbook, not a log of its making.** No "slides" or "lecture", no issue numbers, no PASS/FAIL or
  OVERALL lines, no nbval markers in code a reader sees, no visible output over 40 lines, learning
  objectives at the top and key formulas at the end of every numbered chapter, a caption and alt text
  on every figure, make targets only in the operations appendices, file numbers that follow the
  reading order.

Each rule is a function from a document's cells to a list of problems, so the last tests can feed it a
document that breaks the rule and check that it complains.
"""
from __future__ import annotations

import configparser
import json
import re
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
SANITIZE = BOOK / "nbval_sanitize.cfg"
#: a cell may ignore its output only if it measures time
TIMING = re.compile(r"\bbench\.(run|time\w*)\(|%%?timeit|%%?time\b|perf_counter|time\.time\(|\btimeit\.")
IGNORE_MARKERS = re.compile(r"NBVAL_(IGNORE_OUTPUT|SKIP|CHECK_OUTPUT|RAISES_EXCEPTION)")
IGNORE_TAGS = {"nbval-ignore-output", "nbval-skip"}
MAX_OUTPUT_LINES = 40
#: the appendices where the repository's commands (make targets, CI) may be named
# (a1 and a2 end with how to reproduce their data: the command that writes it)
OPERATIONS_DOCS = {"book/a1_verified_numerics", "book/a2_speed", "book/a5_instructors", "book/a6_grading"}


# --------------------------------------------------------------------------------------------------
# The table of contents and the documents' cells


def toc_parts() -> list[dict]:
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    return toc.get("parts", [])


def toc_documents() -> list[str]:
    """Every document of the book, root first, in reading order (``book/04_rodrigues``)."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    docs = [toc["root"]]
    for part in toc_parts():
        for chapter in part.get("chapters", []):
            docs.append(chapter["file"])
            docs.extend(s["file"] for s in chapter.get("sections", []))
    return docs


def numbered_chapters() -> list[str]:
    return [c["file"] for p in toc_parts() if p.get("numbered") for c in p.get("chapters", [])]


def source(doc: str) -> Path:
    for suffix in (".ipynb", ".md"):
        path = ROOT / (doc + suffix)
        if path.exists():
            return path
    raise FileNotFoundError(f"{doc} from _toc.yml has no .ipynb or .md source")


def cells_of(doc: str) -> list[dict]:
    """A document as notebook cells (a .md file is one markdown cell)."""
    path = source(doc)
    if path.suffix == ".md":
        return [{"cell_type": "markdown", "source": path.read_text(encoding="utf-8"), "metadata": {}}]
    return json.loads(path.read_text(encoding="utf-8"))["cells"]


def text(cell) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def tags(cell) -> set[str]:
    return set(cell.get("metadata", {}).get("tags", []))


def source_visible(cell) -> bool:
    return not tags(cell) & {"remove-input", "remove-cell"}


def output_visible(cell) -> bool:
    return not tags(cell) & {"remove-output", "remove-cell"}


def joined(value) -> str:
    return "".join(value) if isinstance(value, list) else str(value)


def output_text(cell) -> str:
    """Every text an output holds (stream, plain, HTML, LaTeX, Markdown), for what nbval compares."""
    parts = []
    for o in cell.get("outputs", []):
        if "text" in o:
            parts.append(joined(o["text"]))
        for key in ("text/plain", "text/html", "text/latex", "text/markdown"):
            if key in o.get("data", {}):
                parts.append(joined(o["data"][key]))
        if o.get("output_type") == "error":
            parts.append(f"{o.get('ename')}: {o.get('evalue')}")
    return "\n".join(parts)


def rendered_output_lines(cell) -> int:
    """Lines of output the page shows for a cell: consecutive streams form one block; a rich output
    shows its richest text form (an image or an embedded widget counts as one block, not as lines)."""
    lines = 0
    for o in cell.get("outputs", []):
        if "text" in o:
            lines += joined(o["text"]).rstrip("\n").count("\n") + 1
            continue
        data = o.get("data", {})
        if any(k.startswith("image/") for k in data) or "application/javascript" in data:
            continue
        if "text/html" in data:
            body = joined(data["text/html"])
            if "<script" in body:
                continue  # a widget (an animation): one block whatever its source length
            rows = len(re.findall(r"<tr\b", body))
            lines += rows if rows else body.rstrip("\n").count("\n") + 1
        elif "text/markdown" in data:
            lines += joined(data["text/markdown"]).rstrip("\n").count("\n") + 1
        elif "text/latex" in data:
            continue
        elif "text/plain" in data:
            lines += joined(data["text/plain"]).rstrip("\n").count("\n") + 1
        if o.get("output_type") == "error":
            lines += len(o.get("traceback", []))
    return lines


def reader_text(cells) -> list[tuple[str, str]]:
    """(where, text) for everything a reader sees: prose, visible code, visible output."""
    found = []
    for i, cell in enumerate(cells):
        if cell["cell_type"] == "markdown":
            found.append((f"markdown cell {i}", text(cell)))
        elif cell["cell_type"] == "code":
            if source_visible(cell):
                found.append((f"code cell {i}", text(cell)))
            if output_visible(cell):
                found.append((f"output of cell {i}", output_text(cell)))
    return found


# --------------------------------------------------------------------------------------------------
# The rules: each takes a document's cells and returns its problems

PROCESS_WORDS = re.compile(r"\b(slides?|lectures?)\b", re.I)
ISSUE_NUMBER = re.compile(r"\b(issues?|PR|pull request)\s+#?\d+", re.I)
#: "#12" in prose or a code comment names an issue; in an output it is a sample's index ("random q #57")
HASH_NUMBER = re.compile(r"(?<![\w&/#])#\d+\b")
BENCH_VERDICT = re.compile(r"\b(PASS|PASSED|FAIL|FAILED|OVERALL)\b")
MAKE_TARGET = re.compile(r"\bmake\s+(venv|mathjax|book|book-student|test|test-portable|lint|check|"
                         r"refresh-notebooks|regen|check-regen|assignments|grade|bench|accuracy|serve|clean)\b|"
                         r"\.ci/run\b")
LEARNING_OBJECTIVES = re.compile(r"^(`{3,}|:{3,})\{admonition\}\s*Learning objectives\s*$", re.M)
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*$", re.M)


def no_process_words(cells) -> list[str]:
    return [f"{where}: {m.group(0)!r}" for where, t in reader_text(cells) for m in PROCESS_WORDS.finditer(t)]


def no_issue_numbers(cells) -> list[str]:
    problems = [f"{where}: {m.group(0)!r}" for where, t in reader_text(cells) for m in ISSUE_NUMBER.finditer(t)]
    problems += [f"{where}: {m.group(0)!r}" for where, t in reader_text(cells)
                 if not where.startswith("output") for m in HASH_NUMBER.finditer(t)]
    return problems


def no_bench_verdicts(cells) -> list[str]:
    problems = []
    for i, cell in enumerate(cells):
        if cell["cell_type"] == "code" and output_visible(cell):
            problems += [f"output of cell {i}: {m.group(0)!r}" for m in BENCH_VERDICT.finditer(output_text(cell))]
    return problems


def no_visible_nbval_markers(cells) -> list[str]:
    return [f"code cell {i}: {IGNORE_MARKERS.search(text(c)).group(0)} in visible code (use the cell tag)"
            for i, c in enumerate(cells)
            if c["cell_type"] == "code" and source_visible(c) and IGNORE_MARKERS.search(text(c))]


def ignored_outputs_measure_time(cells) -> list[str]:
    problems = []
    for i, cell in enumerate(cells):
        if cell["cell_type"] != "code":
            continue
        ignores = tags(cell) & IGNORE_TAGS or IGNORE_MARKERS.search(text(cell))
        if ignores and not TIMING.search(text(cell)):
            problems.append(f"code cell {i}: its output is ignored by nbval but it measures no time")
    return problems


def no_long_outputs(cells) -> list[str]:
    problems = []
    for i, cell in enumerate(cells):
        if cell["cell_type"] != "code" or not output_visible(cell) or "hide-output" in tags(cell):
            continue
        n = rendered_output_lines(cell)
        if n > MAX_OUTPUT_LINES:
            problems.append(f"code cell {i}: {n} lines of visible output (> {MAX_OUTPUT_LINES}; fold it: hide-output)")
    return problems


def headings(cells) -> list[tuple[int, int, str]]:
    """(cell index, level, title) of every Markdown heading, in order (fenced code skipped)."""
    found = []
    for i, cell in enumerate(cells):
        if cell["cell_type"] != "markdown":
            continue
        body = re.sub(r"^(`{3,}).*?^\1\s*$", "", text(cell), flags=re.M | re.S)
        found += [(i, len(m.group(1)), m.group(2)) for m in HEADING.finditer(body)]
    return found


def objectives_and_key_formulas(cells) -> list[str]:
    problems = []
    heads = headings(cells)
    if not heads or heads[0][1] != 1:
        return ["no title (a '# ' heading) at the top"]
    second = [i for i, level, _ in heads if level == 2]
    top = cells[: (second[0] if second else len(cells))]
    found = [(i, m) for i, c in enumerate(top) if c["cell_type"] == "markdown"
             for m in [LEARNING_OBJECTIVES.search(text(c))] if m]
    if not found:
        problems.append("no ```{admonition} Learning objectives``` between the title and the first section")
    else:
        i, m = found[0]
        body = text(cells[i])[m.end():]
        fence = m.group(1)
        body = body.split("\n" + fence, 1)[0]
        bullets = len(re.findall(r"^\s*(?:[*+-]|\d+\.)\s+", body, re.M))
        if not 3 <= bullets <= 5:
            problems.append(f"the learning objectives have {bullets} bullets (3 to 5)")
        if any(c["cell_type"] == "code" for c in cells[:i]):
            problems.append("code runs before the learning objectives: they belong right after the title")
    sections = [title for _, level, title in heads if level == 2]
    tail = [t for t in sections if not re.match(r"(Exercises|Solutions|References|Further reading)\b", t)]
    if not tail or not re.match(r"Key formulas\b", tail[-1]):
        problems.append(f"the last section before the exercises is {tail[-1] if tail else None!r}, not 'Key formulas'")
    return problems


def figures_captioned(cells) -> list[str]:
    problems = []
    for i, cell in enumerate(cells):
        if cell["cell_type"] != "code" or not output_visible(cell):
            continue
        for o in cell.get("outputs", []):  # an HTML figure (an animation) carries its own <img> tags
            html = o.get("data", {}).get("text/html", "")
            for tag in re.findall(r"<img\b[^>]*>", "".join(html) if isinstance(html, list) else html):
                alt = re.search(r'\balt="([^"]*)"', tag)
                if alt is None or len(alt.group(1).split()) < 5:
                    problems.append(f"code cell {i}: an HTML image without alt text that describes it: {tag[:60]!r}")
        images = [o for o in cell.get("outputs", []) if any(k.startswith("image/") for k in o.get("data", {}))]
        if not images:
            continue
        mystnb = cell.get("metadata", {}).get("mystnb", {})
        figure, image = mystnb.get("figure", {}), mystnb.get("image", {})
        caption, name, alt = figure.get("caption") or "", figure.get("name") or "", image.get("alt") or ""
        if not caption.strip():
            problems.append(f"code cell {i}: a figure without metadata.mystnb.figure.caption")
        if not name.strip():
            problems.append(f"code cell {i}: a figure without metadata.mystnb.figure.name")
        if len(alt.split()) < 5:
            problems.append(f"code cell {i}: a figure without alt text that describes it (metadata.mystnb.image.alt: {alt!r})")
    return problems


def make_targets_only_in_operations(cells) -> list[str]:
    return [f"{where}: {m.group(0)!r}" for where, t in reader_text(cells)
            if not where.startswith("output") for m in MAKE_TARGET.finditer(t)]


def file_numbers_follow_the_toc(parts: list[dict]) -> list[str]:
    """NN_ names chapter NN of the numbered parts, counted across parts; 00_ is front matter; aN_ is the
    N-th appendix (the unnumbered part after the numbered ones)."""
    problems = []
    chapter = appendix = 0
    seen_numbered = False
    for part in parts:
        for entry in part.get("chapters", []):
            name = Path(entry["file"]).name
            m = re.match(r"(\d\d)_|a(\d+)_", name)
            if part.get("numbered"):
                seen_numbered = True
                chapter += 1
                if not (m and m.group(1) and int(m.group(1)) == chapter):
                    problems.append(f"{entry['file']} is chapter {chapter}: its file should start with {chapter:02d}_")
            elif not seen_numbered:
                if not (m and m.group(1) == "00"):
                    problems.append(f"{entry['file']} is front matter: its file should start with 00_")
            else:
                appendix += 1
                if not (m and m.group(2) and int(m.group(2)) == appendix):
                    problems.append(f"{entry['file']} is appendix {appendix}: its file should start with a{appendix}_")
    return problems


# --------------------------------------------------------------------------------------------------
# The rules over the book, one test per rule and document

DOCS = toc_documents()
NOTEBOOKS = [d for d in DOCS if source(d).suffix == ".ipynb"]
TEXT_RULES = {
    "no_process_words": no_process_words,
    "no_issue_numbers": no_issue_numbers,
}
NOTEBOOK_RULES = {
    "no_bench_verdicts": no_bench_verdicts,
    "no_visible_nbval_markers": no_visible_nbval_markers,
    "ignored_outputs_measure_time": ignored_outputs_measure_time,
    "no_long_outputs": no_long_outputs,
    "figures_captioned": figures_captioned,
}


@pytest.mark.parametrize("rule", sorted(TEXT_RULES))
@pytest.mark.parametrize("doc", DOCS)
def test_text_rules(doc, rule):
    problems = TEXT_RULES[rule](cells_of(doc))
    assert not problems, f"{doc}: " + "; ".join(problems)


@pytest.mark.parametrize("rule", sorted(NOTEBOOK_RULES))
@pytest.mark.parametrize("doc", NOTEBOOKS)
def test_notebook_rules(doc, rule):
    problems = NOTEBOOK_RULES[rule](cells_of(doc))
    assert not problems, f"{doc}: " + "; ".join(problems)


@pytest.mark.parametrize("doc", numbered_chapters())
def test_chapter_opens_with_objectives_and_closes_with_key_formulas(doc):
    problems = objectives_and_key_formulas(cells_of(doc))
    assert not problems, f"{doc}: " + "; ".join(problems)


@pytest.mark.parametrize("doc", [d for d in DOCS if d not in OPERATIONS_DOCS])
def test_make_targets_only_in_operations_appendices(doc):
    problems = make_targets_only_in_operations(cells_of(doc))
    assert not problems, f"{doc}: the repository's commands belong in {sorted(OPERATIONS_DOCS)}: " + "; ".join(problems)


def test_file_numbers_follow_the_reading_order():
    problems = file_numbers_follow_the_toc(toc_parts())
    assert not problems, "\n".join(problems)


def test_every_book_file_is_in_the_toc():
    """A chapter file left out of _toc.yml is not built, and its number then lies about the order."""
    listed = {source(d).resolve() for d in DOCS}
    stray = [p.name for p in sorted(BOOK.glob("*.ipynb")) + sorted(BOOK.glob("*.md")) if p.resolve() not in listed]
    assert not stray, f"book/ files that _toc.yml does not list: {stray}"


# --------------------------------------------------------------------------------------------------
# nbval's substitutions


def sections():
    cfg = configparser.ConfigParser(interpolation=None)
    cfg.read(SANITIZE, encoding="utf-8")
    return {name: (cfg[name]["regex"], cfg[name]["replace"]) for name in cfg.sections()}


def test_every_sanitize_pattern_is_documented():
    lines = SANITIZE.read_text(encoding="utf-8").splitlines()
    for i, line in enumerate(lines):
        if line.startswith("["):
            assert i > 0 and lines[i - 1].startswith("#"), f"{line}: add a comment above it saying what varies and why"


def test_cpu_dependent_masks_are_narrow_and_backed_by_an_assertion():
    """Each chapter-specific mask (sections named ch*) matches committed output, and only in cells that
    assert something: the claim the masked figure supports must still be checked on every run."""
    masks = {n: p for n, p in sections().items() if n.startswith("ch")}
    assert masks, "expected the chapters' CPU-dependent masks"
    problems = []
    for name, (regex, _replace) in masks.items():
        pattern = re.compile(regex)
        matched = [(doc, i, text(cell)) for doc in NOTEBOOKS for i, cell in enumerate(cells_of(doc))
                   if cell["cell_type"] == "code" and pattern.search(output_text(cell))]
        if not matched:
            problems.append(f"[{name}] matches no committed output: remove it or fix it")
        for doc, i, src in matched:
            if not re.search(r"^\s*assert\b", src, re.M):
                problems.append(f"[{name}] masks output of {doc} code cell {i}, which asserts nothing")
        if len(matched) > 2:
            problems.append(f"[{name}] is not narrow: it masks output in {len(matched)} cells")
    assert not problems, "\n".join(problems)


# --------------------------------------------------------------------------------------------------
# Each rule can fail: a document that breaks it is caught


def _md(src):
    return {"cell_type": "markdown", "source": src, "metadata": {}}


def _code(src, outputs=(), **metadata):
    return {"cell_type": "code", "source": src, "metadata": metadata, "outputs": list(outputs)}


def _stream(s):
    return {"output_type": "stream", "name": "stdout", "text": s}


PNG = {"output_type": "display_data", "data": {"image/png": "iVBORw0KGgo=", "text/plain": "<Figure>"}, "metadata": {}}
GOOD_CHAPTER = [
    _md("# A chapter\n\n```{admonition} Learning objectives\n* one\n* two\n* three\n```\n"),
    _code("x = 1"),
    _md("## A section\n\nText."),
    _code("plot()", [PNG], mystnb={"figure": {"caption": "What it shows.", "name": "fig-x"},
                                    "image": {"alt": "A line rising from left to right."}}),
    _md("## Key formulas\n\n$x = 1$"),
    _md("## Exercises\n\n```{exercise} E\n:label: ex-x\n\n# not a heading\n```"),
]


def test_a_good_chapter_passes_every_rule():
    rules = [*TEXT_RULES.values(), *NOTEBOOK_RULES.values(), objectives_and_key_formulas, make_targets_only_in_operations]
    assert [(r.__name__, r(GOOD_CHAPTER)) for r in rules if r(GOOD_CHAPTER)] == []


@pytest.mark.parametrize(
    "rule, bad",
    [
        (no_process_words, [_md("As the slides show, ...")]),
        (no_process_words, [_code("print(1)  # from the lecture")]),
        (no_issue_numbers, [_md("Fixed in issue 12.")]),
        (no_issue_numbers, [_code("x", [_stream("as issue 12 asked\n")])]),
        (no_issue_numbers, [_code("x = 1  # see #12")]),
        (no_bench_verdicts, [_code("bench()", [_stream("OVERALL PASS\n")])]),
        (no_visible_nbval_markers, [_code("# NBVAL_IGNORE_OUTPUT\nt = perf_counter()")]),
        (ignored_outputs_measure_time, [_code("print(np.pi)", tags=["nbval-ignore-output"])]),
        (no_long_outputs, [_code("x", [_stream("line\n" * 41)])]),
        (figures_captioned, [_code("plot()", [PNG])]),
        (figures_captioned, [_code("plot()", [PNG], mystnb={"figure": {"caption": "c", "name": "n"},
                                                             "image": {"alt": "a3f9c2"}})]),
        (figures_captioned, [_code("HTML(movie)", [{"output_type": "display_data", "metadata": {},
                                                     "data": {"text/html": ['<img id="_anim_img1">']}}])]),
        (make_targets_only_in_operations, [_md("Run `make test` first.")]),
        (objectives_and_key_formulas, GOOD_CHAPTER[2:]),
        (objectives_and_key_formulas, [GOOD_CHAPTER[1], *GOOD_CHAPTER[:1], *GOOD_CHAPTER[2:]]),
        (objectives_and_key_formulas, GOOD_CHAPTER[:4] + GOOD_CHAPTER[5:]),
        (objectives_and_key_formulas, [_md("# T\n\n```{admonition} Learning objectives\n* one\n```\n"), *GOOD_CHAPTER[1:]]),
    ],
)
def test_each_rule_catches_a_breach(rule, bad):
    assert rule(bad), f"{rule.__name__} let a breach through"


def test_allowed_forms_pass():
    """Words that only look like a breach: a slider, a function named slide_matrix, a LaTeX #, hidden
    plumbing, a long output that is folded."""
    ok = [
        _md("Move the sliders; `axis_angle.slide_matrix` is the formula; &#35;1 is an entity."),
        _code("# NBVAL_IGNORE_OUTPUT\nt = perf_counter()", tags=["remove-input"]),
        _code("x", [_stream("line\n" * 60)], tags=["hide-output"]),
        _code("x", [_stream("worst case: random q #57\n")]),
    ]
    for rule in (no_process_words, no_issue_numbers, no_visible_nbval_markers, no_long_outputs):
        assert rule(ok) == [], rule.__name__


def test_file_numbers_rule_catches_a_misnumbered_chapter():
    good = [{"chapters": [{"file": "book/00_how_to_use"}]},
            {"numbered": True, "chapters": [{"file": "book/01_frames"}, {"file": "book/02_x"}]},
            {"numbered": True, "chapters": [{"file": "book/03_y"}]},
            {"chapters": [{"file": "book/a1_z"}, {"file": "book/a2_w"}]}]
    assert file_numbers_follow_the_toc(good) == []
    bad = json.loads(json.dumps(good))
    bad[2]["chapters"][0]["file"] = "book/15_y"
    bad[3]["chapters"].reverse()
    assert len(file_numbers_follow_the_toc(bad)) == 3
