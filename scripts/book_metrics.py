"""Per-page reading metrics of a built book, as a reader's browser shows them at 1280 px.

    python scripts/book_metrics.py [_build/html]        # a Markdown table on stdout

For each page of the table of contents' chapters (``book/*.html`` that are not redirects): the page
height, the tallest code or output block a reader sees without unfolding anything (its height in px
and its lines), the number of
figures and how many of them carry a caption.  Debian's chromium through Playwright, as
tests/test_book_html.py drives it; the pages are opened as files (the book reads offline).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

from playwright.sync_api import sync_playwright

CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")

MEASURE = """() => {
  const blocks = [...document.querySelectorAll('article div.highlight pre, article div.cell_output pre, article div.output pre')];
  let tall = 0, lines = 0;
  for (const b of blocks) {
    if (!b.checkVisibility({checkVisibilityCSS: true})) continue;  // folded away (a closed <details>)
    const h = b.getBoundingClientRect().height;
    if (h > tall) { tall = h; lines = b.innerText.split('\\n').length; }
  }
  const figs = [...document.querySelectorAll('article figure, article div.cell_output img, article div.output img')];
  const seen = new Set(); let n = 0, captioned = 0;
  for (const f of figs) {
    const fig = f.closest('figure') || f;
    if (seen.has(fig)) continue;
    seen.add(fig); n += 1;
    if (fig.tagName === 'FIGURE' && fig.querySelector('figcaption')) captioned += 1;
  }
  return {height: document.documentElement.scrollHeight, tall: Math.round(tall), lines, figures: n, captioned};
}"""


def pages(html: Path) -> list[Path]:
    out = []
    for page in sorted((html / "book").glob("*.html")):
        text = page.read_text(errors="replace")
        if 'http-equiv="refresh"' in text and len(text) < 4000:  # a redirect from an old name
            continue
        out.append(page)
    return out


def main(argv: list[str]) -> int:
    html = Path(argv[0] if argv else "_build/html").resolve()
    print("| page | height at 1280 px | tallest code/output block (px, lines) | figures (captioned) |")
    print("|---|---:|---:|---:|")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        for path in pages(html):
            page.goto(path.as_uri())
            page.wait_for_load_state("load")
            m = page.evaluate(MEASURE)
            print(f"| {path.stem} | {m['height']:,} | {m['tall']:,} ({m['lines']}) | {m['figures']} ({m['captioned']}) |")
        browser.close()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
