"""Open every page of the built book in headless Chromium and check what a reader sees.

`make test` builds the book into ``_build/html`` first; if that folder is missing this test FAILS (it
never skips), so a run without the book cannot pass silently.

For each book page (not genindex/search/_static/...):
  * MathJax typeset the page's math (``mjx-container`` present wherever Sphinx emitted a ``math``
    element), and no raw ``$$`` or ``\\begin{`` is left in the visible text outside code blocks;
  * every ``<img>`` loaded (``complete && naturalWidth > 0``);
  * no console error, no uncaught exception, no failed request, no HTTP error, and no request to
    anything but the local server (MathJax and its fonts must come from the build).

The browser is Debian's ``/usr/bin/chromium`` driven by Playwright's Python package through
``executable_path`` (Playwright's own browser downloads are never used). The HTML is served by
``http.server`` on 127.0.0.1. A screenshot of the Rodrigues chapter goes to
``_build/screenshots/rodrigues.png``; every page's screenshot is kept beside it.
"""

from __future__ import annotations

import functools
import http.server
import os
import shutil
import tempfile
import threading
from pathlib import Path
from urllib.parse import urlparse

import pytest

ROOT = Path(__file__).resolve().parent.parent
HTML = ROOT / "_build" / "html"
SCREENSHOTS = ROOT / "_build" / "screenshots"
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
MISSING = "<_build/html is missing: run `make book` (make test does) before this test>"


def book_pages() -> list[str]:
    if not HTML.is_dir():
        return []
    pages = []
    for path in sorted(HTML.rglob("*.html")):
        rel = path.relative_to(HTML)
        if rel.parts[0] in NOT_BOOK_DIRS or rel.as_posix() in NOT_BOOK_PAGES:
            continue
        pages.append(rel.as_posix())
    return pages


PAGES = book_pages()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - signature fixed by http.server
        pass


@pytest.fixture(scope="module")
def server():
    if not HTML.is_dir():
        pytest.fail(MISSING)
    handler = functools.partial(_QuietHandler, directory=str(HTML))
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


def _open(context, url: str):
    """Load ``url`` and return (page, problems) once MathJax and every image are done."""
    problems: list[str] = []
    page = context.new_page()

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
    page.wait_for_load_state("networkidle")
    return page, problems


def _screenshot_name(rel: str) -> str:
    return rel.removesuffix(".html").replace("/", "__") + ".png"


@pytest.mark.parametrize("rel", PAGES or [MISSING])
def test_page_renders(rel, server, browser_context):
    if rel == MISSING:
        pytest.fail(MISSING)
    source = (HTML / rel).read_text(encoding="utf8")
    page, problems = _open(browser_context, f"{server}/{rel}")
    try:
        has_math = 'class="math' in source
        n_math = page.evaluate("document.querySelectorAll('mjx-container').length")
        if has_math and n_math == 0:
            problems.append("the page has math but MathJax typeset nothing (no mjx-container)")
        # Visible prose, with code blocks (which may legitimately print LaTeX source) left out.
        text = page.evaluate(
            """() => {
                const body = document.body.cloneNode(true);
                body.querySelectorAll('pre, code, script, style, mjx-assistive-mml')
                    .forEach(el => el.remove());
                const holder = document.createElement('div');
                holder.style.position = 'absolute';
                holder.style.left = '-99999px';
                holder.appendChild(body);
                document.documentElement.appendChild(holder);
                const t = holder.innerText;
                holder.remove();
                return t;
            }"""
        )
        for raw in ("$$", "\\begin{"):
            if raw in text:
                problems.append(f"raw {raw!r} left untypeset in the page text")
        broken = page.evaluate(
            """() => [...document.images]
                .filter(img => !(img.complete && img.naturalWidth > 0))
                .map(img => img.currentSrc || img.src)"""
        )
        if broken:
            problems.append(f"images did not load: {broken}")
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOTS / _screenshot_name(rel)), full_page=True)
        assert not problems, f"{rel}:\n  " + "\n  ".join(problems)
    finally:
        page.close()


def test_rodrigues_screenshot(server, browser_context):
    """Screenshot of the Rodrigues chapter (book/04_rodrigues) for a person to look at."""
    matches = [rel for rel in PAGES if "rodrigues" in rel.lower()]
    if not matches:
        pytest.skip("no page whose name contains 'rodrigues' yet (chapter book/04_rodrigues not in the book)")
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
