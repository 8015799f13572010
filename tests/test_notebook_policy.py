"""What nbval may ignore, and why: the rules that keep the book's checks strict and portable.

nbval compares every committed output with what re-running prints, after the substitutions in
book/nbval_sanitize.cfg.  A substitution or an ignore marker hides a figure from that comparison,
so each is held to the book's rule: only what truly varies (timings, addresses, random ids), or a
figure about someone else's floating point whose claim the cell asserts first.
"""
from __future__ import annotations

import configparser
import json
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
SANITIZE = BOOK / "nbval_sanitize.cfg"
#: a cell may carry NBVAL_IGNORE_OUTPUT only if it measures time
TIMING = re.compile(r"\bbench\.run\(|%%?timeit|%%?time\b|perf_counter|time\.time\(")


def chapters():
    return sorted(BOOK.glob("[0-9][0-9]_*.ipynb"))


def code_cells(path: Path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    return [c for c in nb["cells"] if c["cell_type"] == "code"]


def output_text(cell) -> str:
    parts = []
    for o in cell.get("outputs", []):
        if "text" in o:
            parts.append("".join(o["text"]))
        for key in ("text/plain", "text/html", "text/latex"):
            if key in o.get("data", {}):
                parts.append("".join(o["data"][key]))
    return "\n".join(parts)


def sections():
    cfg = configparser.ConfigParser(interpolation=None)
    cfg.read(SANITIZE, encoding="utf-8")
    return {name: (cfg[name]["regex"], cfg[name]["replace"]) for name in cfg.sections()}


def test_ignore_markers_only_on_timing_cells():
    offenders = []
    for path in chapters():
        for i, cell in enumerate(code_cells(path)):
            src = "".join(cell["source"])
            if ("NBVAL_IGNORE_OUTPUT" in src or "NBVAL_SKIP" in src) and not TIMING.search(src):
                offenders.append(f"{path.name} code cell {i}")
    assert not offenders, f"NBVAL_IGNORE_OUTPUT/NBVAL_SKIP on cells that measure no time: {offenders}"


def test_every_sanitize_pattern_is_documented():
    text = SANITIZE.read_text(encoding="utf-8").splitlines()
    for i, line in enumerate(text):
        if line.startswith("["):
            assert i > 0 and text[i - 1].startswith("#"), f"{line}: add a comment above it saying what varies and why"


def test_cpu_dependent_masks_are_narrow_and_backed_by_an_assertion():
    """Each chapter-specific mask (sections named ch*) matches committed output, and only in cells that
    assert something: the claim the masked figure supports must still be checked on every run."""
    masks = {n: p for n, p in sections().items() if n.startswith("ch")}
    assert masks, "expected the chapters' CPU-dependent masks"
    for name, (regex, _replace) in masks.items():
        pattern = re.compile(regex)
        matched = []
        for path in chapters():
            for i, cell in enumerate(code_cells(path)):
                if pattern.search(output_text(cell)):
                    matched.append((path.name, i, "".join(cell["source"])))
        assert matched, f"[{name}] matches no committed output: remove it or fix it"
        for nb, i, src in matched:
            assert re.search(r"^\s*assert\b", src, re.M), f"[{name}] masks output of {nb} code cell {i}, which asserts nothing"
        assert len(matched) <= 2, f"[{name}] is not narrow: it masks output in {len(matched)} cells"
