"""The study's output folder: ``manifest.json``, ``maps/``, and ``cells.jsonl``, one line a cell.

Format (version 1), all plain text:

- ``manifest.json``: ``{"format": "catalan-plan-study", "format_version": 1,
  "package_version": ..., "config": {...}}``, the full configuration of
  :meth:`planning.study.Study.config`; written atomically (a temporary file in the folder,
  flushed, fsynced, then :func:`os.replace`).
- ``maps/<name>.txt``: each map as text (``#`` blocked, first line the top row,
  :meth:`planning.GridMap.to_text`); start and goal are in the configuration.
- ``cells.jsonl``: one JSON object per finished cell, one line each (keys in
  :data:`CELL_KEYS`): ``map``, ``method``, ``run``; ``seed`` (the cell's ``SeedSequence``:
  ``entropy`` and ``spawn_key``); ``alpha`` and ``value`` (best score); ``feasible``;
  ``length`` and ``gap`` (``length / optimum - 1``; ``null`` when infeasible);
  ``optimum`` (the exact optimum's length, ``null`` if none); ``first_collision`` (-1 when
  feasible); ``climbs`` (the best path, ``-1`` after a collision); ``nfev``; ``history``, the
  best-so-far score compressed to its change points, ``[[k, v], ...]``: after ``k``
  evaluations (1-based) the best score became ``v`` and stays so until the next pair. Floats
  are written by :func:`json.dumps` (shortest repr, exact round trip).

Lines are appended in one ``write`` per finished group of cells, then flushed and fsynced, so a
kill leaves at most one incomplete last line. :func:`read_cells` ignores such a line (no final
newline or not valid JSON) and :func:`repair` cuts it off before appending again; a bad line
elsewhere is a :class:`~planning.study.errors.StoreError`.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from planning.errors import StoreError

__all__ = [
    "CELLS",
    "CELL_KEYS",
    "MANIFEST",
    "append_cells",
    "read_cells",
    "read_manifest",
    "repair",
    "write_atomic",
]

MANIFEST = "manifest.json"
CELLS = "cells.jsonl"
FORMAT = "catalan-plan-study"
FORMAT_VERSION = 1
CELL_KEYS = ("map", "method", "run", "seed", "alpha", "value", "feasible", "length", "gap",
             "optimum", "first_collision", "climbs", "nfev", "history")


def write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically: temporary file, flush, fsync, :func:`os.replace`.

    Examples
    --------
    >>> folder = Path(tempfile.mkdtemp())
    >>> write_atomic(folder / "a.txt", "hello")
    >>> (folder / "a.txt").read_text(), sorted(p.name for p in folder.iterdir())
    ('hello', ['a.txt'])
    """
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes the file private; use the usual mode
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def manifest_text(config: Mapping[str, Any], version: str) -> str:
    """The manifest's JSON text for ``config``.

    Examples
    --------
    >>> json.loads(manifest_text({"runs": 2}, "1.0"))["config"]
    {'runs': 2}
    """
    doc = {"format": FORMAT, "format_version": FORMAT_VERSION, "package_version": version,
           "config": config}
    return json.dumps(doc, indent=2, sort_keys=False) + "\n"


def read_manifest(folder: Path) -> dict[str, Any] | None:
    """The manifest of ``folder`` (None when there is none).

    Raises
    ------
    StoreError
        If the file is not a study manifest of a known format version.

    Examples
    --------
    >>> folder = Path(tempfile.mkdtemp())
    >>> read_manifest(folder) is None
    True
    >>> write_atomic(folder / MANIFEST, manifest_text({"runs": 1}, "1.0"))
    >>> read_manifest(folder)["package_version"]
    '1.0'
    """
    path = folder / MANIFEST
    if not path.exists():
        return None
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        msg = f"{path} is not a readable study manifest: {exc}"
        raise StoreError(msg) from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        msg = f"{path} is not a study manifest (no \"format\": {FORMAT!r})"
        raise StoreError(msg)
    if doc.get("format_version") != FORMAT_VERSION:
        msg = (f"{path} has format version {doc.get('format_version')!r}; this version reads "
               f"{FORMAT_VERSION}")
        raise StoreError(msg)
    return doc


def _complete_prefix(data: bytes) -> int:
    """Length of the part of ``data`` made of complete (newline-terminated) lines."""
    return data.rfind(b"\n") + 1


def _valid(line: bytes) -> bool:
    try:
        record = json.loads(line)
    except ValueError:
        return False
    return isinstance(record, dict) and all(key in record for key in CELL_KEYS)


def read_cells(folder: Path) -> list[dict[str, Any]]:
    """The cell records of ``folder``, in file order; an incomplete last line is ignored.

    Raises
    ------
    StoreError
        For an invalid line that is not the last one, naming the file and line.

    Examples
    --------
    >>> folder = Path(tempfile.mkdtemp())
    >>> record = dict.fromkeys(CELL_KEYS, 0)
    >>> append_cells(folder, [record])
    >>> with open(folder / CELLS, "a") as f:
    ...     _ = f.write('{"map": "map0')     # a kill in the middle of a write
    >>> len(read_cells(folder))
    1
    """
    path = folder / CELLS
    if not path.exists():
        return []
    data = path.read_bytes()
    keep = _complete_prefix(data)
    records = []
    for number, line in enumerate(data[:keep].splitlines(), start=1):
        if not line.strip():
            continue
        if not _valid(line):
            msg = (f"{path}, line {number}: not a cell record (a JSON object with the keys "
                   f"{', '.join(CELL_KEYS)})")
            raise StoreError(msg)
        records.append(json.loads(line))
    return records


def repair(folder: Path) -> int:
    """Cut an incomplete last line off ``cells.jsonl``; return the number of bytes removed.

    Examples
    --------
    >>> folder = Path(tempfile.mkdtemp())
    >>> append_cells(folder, [dict.fromkeys(CELL_KEYS, 1)])
    >>> with open(folder / CELLS, "a") as f:
    ...     _ = f.write('{"map": "ma')
    >>> repair(folder), len(read_cells(folder)), (folder / CELLS).read_text().endswith("}\\n")
    (11, 1, True)
    """
    path = folder / CELLS
    if not path.exists():
        return 0
    data = path.read_bytes()
    keep = _complete_prefix(data)
    if keep < len(data):
        with open(path, "r+b") as handle:
            handle.truncate(keep)
            handle.flush()
            os.fsync(handle.fileno())
    return len(data) - keep


def append_cells(folder: Path, records: Iterable[Mapping[str, Any]]) -> None:
    """Append records to ``cells.jsonl`` in one write, then flush and fsync.

    Examples
    --------
    >>> folder = Path(tempfile.mkdtemp())
    >>> append_cells(folder, [dict.fromkeys(CELL_KEYS, 0), dict.fromkeys(CELL_KEYS, 1)])
    >>> [r["run"] for r in read_cells(folder)]
    [0, 1]
    """
    text = "".join(json.dumps(dict(r), separators=(",", ":")) + "\n" for r in records)
    if not text:
        return
    with open(folder / CELLS, "ab") as handle:
        handle.write(text.encode("utf-8"))
        handle.flush()
        os.fsync(handle.fileno())
