"""Local Sphinx extension for the book (loaded via ``sphinx.local_extensions`` in _config.yml).

Three fixes:

* **Duplicate inline script.** sphinx-thebe (always loaded by Jupyter Book 1) registers an inline
  ``<script>`` whose filename is ``None``; Sphinx 7.4 re-adds registry scripts as ``''`` when it
  re-initialises the builder's script list, so the inline script ends up twice on every page and the
  second copy throws "Identifier 'THEBE_JS_URL' has already been declared" in the browser. Exact
  duplicates (same file or inline body, same attributes) are dropped from each page's script list.
* **Labels written under their heading.** A MyST label ``(name)=`` placed right after a heading
  (before the section's first paragraph) names the section, but docutils attaches it to the paragraph
  below, so a link to it lands under the heading and ``{ref}`` finds no title. Such a label is moved
  onto its section before docutils propagates targets: the link lands on the heading.
* **Redirects for renamed pages.** The chapters' file names follow the reading order; a reader's
  bookmark or an old link to a page under its earlier name gets a small page that forwards to the new
  one (``<meta http-equiv="refresh">`` plus a plain link), written when the HTML build ends.
"""

from __future__ import annotations

import html
import os
from pathlib import Path
from typing import Any

from docutils import nodes
from sphinx.transforms import SphinxTransform

#: old document name -> new document name (both relative to the source root, without suffix)
REDIRECTS: dict[str, str] = {
    "book/01_how_to_use": "book/00_how_to_use",
    "book/09_verified_numerics": "book/a1_verified_numerics",
    "book/10_errata": "book/a4_errata",
    "book/11_api_reference": "book/a3_api_reference",
    "book/12_speed": "book/a2_speed",
    "book/13_instructors": "book/a5_instructors",
    "book/14_rotation_object": "book/09_rotation_object",
    "book/15_calculus_so3": "book/10_calculus_so3",
}

#: marks a page this extension wrote (tests tell redirects from book pages by it)
REDIRECT_META = "rotations-redirect"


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


class LabelsOntoSections(SphinxTransform):
    """Move an empty target that directly follows a section's title onto the section itself."""

    # before docutils' PropagateTargets (260), which would hand the label to the next paragraph
    default_priority = 250

    def apply(self, **kwargs: Any) -> None:
        for section in list(self.document.findall(nodes.section)):
            children = section.children
            if len(children) < 2 or not isinstance(children[0], nodes.title):
                continue
            i = 1
            while i < len(children) and _is_bare_target(children[i]):
                target = children[i]
                for name in target["names"]:
                    if name not in section["names"]:
                        section["names"].append(name)
                for node_id in target["ids"]:
                    if node_id not in section["ids"]:
                        section["ids"].append(node_id)
                    self.document.ids[node_id] = section
                for name in target["names"]:
                    self.document.nameids[name] = section["ids"][0] if not target["ids"] else target["ids"][0]
                    self.document.nametypes[name] = True
                section.remove(target)
            # stop at the first child that is not a bare target: labels further down name what follows them


def _is_bare_target(node: nodes.Node) -> bool:
    return (
        isinstance(node, nodes.target)
        and not node.children
        and not node.get("refuri")
        and not node.get("refid")
        and not node.get("refname")
        and bool(node.get("names"))
    )


def _redirect_page(target_href: str, title: str) -> str:
    href = html.escape(target_href, quote=True)
    return (
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        f"<meta name=\"{REDIRECT_META}\" content=\"{href}\">\n"
        f"<meta http-equiv=\"refresh\" content=\"0; url={href}\">\n"
        f"<link rel=\"canonical\" href=\"{href}\">\n"
        f"<title>Moved: {html.escape(title)}</title>\n</head>\n<body>\n"
        f"<p>This page has moved to <a href=\"{href}\">{html.escape(title)}</a>.</p>\n"
        "</body>\n</html>\n"
    )


def write_redirects(app, exception) -> None:
    if exception is not None or app.builder.format != "html":
        return
    outdir = Path(app.outdir)
    for old, new in REDIRECTS.items():
        if new not in app.env.found_docs:
            continue  # the target is not part of this build (a partial build, or renamed again)
        old_path = outdir / (old + app.builder.out_suffix)
        if old_path.exists() and REDIRECT_META not in old_path.read_text(encoding="utf-8", errors="replace"):
            continue  # a real page has taken the old name: never overwrite it
        new_path = outdir / (new + app.builder.out_suffix)
        href = os.path.relpath(new_path, old_path.parent).replace(os.sep, "/")
        title = app.env.titles[new].astext() if new in app.env.titles else new
        old_path.parent.mkdir(parents=True, exist_ok=True)
        old_path.write_text(_redirect_page(href, title), encoding="utf-8")


def setup(app):
    app.connect("html-page-context", _dedupe_scripts, priority=900)
    app.add_transform(LabelsOntoSections)
    app.connect("build-finished", write_redirects)
    return {"version": "0.2", "parallel_read_safe": True, "parallel_write_safe": True}
