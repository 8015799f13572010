"""Local Sphinx extension for the book (loaded via ``sphinx.local_extensions`` in _config.yml).

sphinx-thebe (always loaded by Jupyter Book 1) registers an inline ``<script>`` whose filename is
``None``; Sphinx 7.4 re-adds registry scripts as ``''`` when it re-initialises the builder's script
list, so the inline script ends up twice on every page and the second copy throws
"Identifier 'THEBE_JS_URL' has already been declared" in the browser. This drops exact duplicates
(same file or inline body, same attributes) from each page's script list.
"""

from __future__ import annotations

from typing import Any


def _dedupe_scripts(app, pagename, templatename, context, doctree) -> None:
    scripts = context.get("script_files")
    if not scripts:
        return
    seen: set[tuple[Any, ...]] = set()
    unique = []
    for js in scripts:
        filename = getattr(js, "filename", js) or ""
        attributes = getattr(js, "attributes", {}) or {}
        key = (filename, tuple(sorted((k, str(v)) for k, v in attributes.items())))
        if key in seen:
            continue
        seen.add(key)
        unique.append(js)
    context["script_files"] = unique


def setup(app):
    app.connect("html-page-context", _dedupe_scripts, priority=900)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}
