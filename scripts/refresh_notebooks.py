"""Re-execute the book's chapters in place against the committed kernels.

Run after ``make regen`` or any change to a derivation, a kernel or a chapter's code
(``make refresh-notebooks``, or ``make refresh-notebooks NB="book/04_rodrigues.ipynb"`` for some;
directly: ``python scripts/refresh_notebooks.py book/04_rodrigues.ipynb book/06_euler_angles.ipynb``).
Each notebook's execution time is printed (the book asks at most 30 s a chapter), then a total.

Each notebook is executed as a copy, in ``book/`` (the directory the book build and nbval run it
from); its outputs are then merged back into the notebook as it is on disk *now*, cell by cell
(matched by cell id and source), so that edits made to other cells meanwhile are kept.  Timing
metadata is not recorded: a committed notebook changes only where an output changed.

The outputs must pass ``make test-portable``: a cell that prints a machine-dependent figure
asserts its claim first and its figure is masked by a pattern in ``book/nbval_sanitize.cfg``.
"""
from __future__ import annotations

import argparse
import copy
import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"


def chapters() -> list[Path]:
    """Every notebook of the book, chapters (NN_) then appendices (aN_), in file order (assignments
    are built by otter, not here)."""
    return sorted(BOOK.glob("[0-9][0-9]_*.ipynb")) + sorted(BOOK.glob("a[0-9]_*.ipynb"))


def _name(path: Path) -> str:
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


def _strip_timing(cell) -> None:
    cell.get("metadata", {}).pop("execution", None)


def execute(path: Path, timeout: int) -> nbformat.NotebookNode:
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(
        copy.deepcopy(nb),
        timeout=timeout,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent)}},
        record_timing=False,
        allow_errors=False,
    )
    return client.execute()


def merge(path: Path, executed: nbformat.NotebookNode) -> tuple[int, int]:
    """Copy the executed outputs into the on-disk notebook; return (cells updated, cells skipped)."""
    current = nbformat.read(path, as_version=4)
    done = {c.get("id"): c for c in executed.cells if c.cell_type == "code"}
    updated = skipped = 0
    for cell in current.cells:
        if cell.cell_type != "code":
            continue
        new = done.get(cell.get("id"))
        if new is None or new.source != cell.source:
            skipped += 1  # edited while we ran: leave it for the next refresh
            continue
        if cell.outputs != new.outputs or cell.execution_count != new.execution_count:
            updated += 1
        cell.outputs = new.outputs
        cell.execution_count = new.execution_count
        _strip_timing(cell)
    nbformat.validate(current)
    nbformat.write(current, path)
    return updated, skipped


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="*", type=Path, help="default: every chapter in book/")
    parser.add_argument("--timeout", type=int, default=900, help="seconds per cell")
    args = parser.parse_args(argv)
    paths = [p.resolve() for p in args.notebooks] or chapters()
    missing = [p for p in paths if not p.is_file()]
    if missing:
        parser.error("no such notebook: " + ", ".join(map(str, missing)))
    status = 0
    total = 0.0
    for path in paths:
        start = time.perf_counter()
        try:
            executed = execute(path, args.timeout)
        except Exception as exc:  # report every failing chapter, not only the first
            seconds = time.perf_counter() - start
            total += seconds
            print(f"FAILED {_name(path)} after {seconds:.1f} s: {type(exc).__name__}: {str(exc)[-2000:]}",
                  file=sys.stderr, flush=True)
            status = 1
            continue
        seconds = time.perf_counter() - start  # kernel start, every cell, kernel shutdown
        total += seconds
        updated, skipped = merge(path, executed)
        note = f", {skipped} cells edited meanwhile (not updated)" if skipped else ""
        print(f"{_name(path)}: executed in {seconds:.1f} s, {updated} cells changed{note}", flush=True)
    if len(paths) > 1:
        print(f"{len(paths)} notebooks in {total:.1f} s" + (" (some FAILED)" if status else ""), flush=True)
    return status


if __name__ == "__main__":
    sys.exit(main())
