"""Marks each test by what it needs, and schedules the longest work first (``make test``, ``make check``).

``make check`` deselects what needs a built book (``browser``), otter (``otter``), a wheel build or an
install (``wheel``) or an executed notebook (``notebook``, nbval's items), by the file a test lives in,
so a new test in one of those files is classed with its neighbours without a decorator.

Under pytest-xdist's ``--dist loadscope`` a module (a notebook's cells, a test file's tests) is one unit
of work, handed to workers in collection order; the run ends when the last unit ends, so the units
that take longest go first: the slow tier, then the assignment grading and the browser, then the
chapters, then the unit tests.  Within a unit the order is unchanged (a notebook's cells run in order).
"""
from __future__ import annotations

from pathlib import Path

import pytest

#: test file -> the marker of what it needs
NEEDS = {
    "test_book_html.py": "browser",
    "test_assignments.py": "otter",
    "test_install.py": "wheel",
}
#: scheduling rank of a unit by what it needs (lower runs first); unit tests last
RANK = {"slow": 0, "otter": 1, "browser": 2, "wheel": 3, "notebook": 4}


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    rank: dict[Path, int] = {}
    for item in items:
        path = Path(item.path)
        need = "notebook" if path.suffix == ".ipynb" else NEEDS.get(path.name)
        if need:
            item.add_marker(need)
        names = {m.name for m in item.iter_markers()}
        unit = min((RANK[n] for n in names if n in RANK), default=len(RANK))
        rank[path] = min(rank.get(path, unit), unit)
    # A stable sort on a key that is constant within a file keeps each file's items in their order.
    items.sort(key=lambda item: rank[Path(item.path)])
