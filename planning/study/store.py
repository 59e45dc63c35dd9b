"""The study's output folder: ``manifest.json``, ``maps/``, and ``cells.jsonl``, one line a cell.

Format (version 2), all plain text:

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
  are written by :func:`json.dumps` (shortest repr, exact round trip). Last, ``checksum``:
  the first 32 hex digits of the SHA-256 of the record without it in canonical form
  (:func:`cell_checksum`), covering every key the record holds, so an edited, truncated or
  bit-flipped line is detected.
- ``.lock``: the writer's lock (:mod:`planning.study.lock`).

Version 1 stores (before checksums) are still read, with a
:class:`~planning.errors.StoreWarning`; their cells are validated all the same
(:mod:`planning.study.records`), but a run does not resume them (it would mix lines with and
without checksums): run the study into a new folder.

Lines are appended in one ``write`` per finished group of cells, then flushed and fsynced, so a
kill leaves at most one incomplete last line. :func:`read_lines` ignores such a line (no final
newline) and :func:`repair` cuts it off before appending again. Every complete line is returned
with its number and, when it is not a checksummed cell record, the reason; what to do with a bad
line (refuse, or set it aside and recompute) is the caller's decision (:mod:`.study`).
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import os
import tempfile
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from planning.errors import StoreError, StoreWarning

__all__ = [
    "CELLS",
    "CELL_KEYS",
    "MANIFEST",
    "append_cells",
    "cell_checksum",
    "read_cells",
    "read_lines",
    "read_manifest",
    "repair",
    "rewrite_cells",
    "write_atomic",
    "write_csv",
]

MANIFEST = "manifest.json"
CELLS = "cells.jsonl"
FORMAT = "catalan-plan-study"
FORMAT_VERSION = 2
#: The older format versions that are still read (no checksums).
READ_VERSIONS = (1, 2)
CELL_KEYS = ("map", "method", "run", "seed", "alpha", "value", "feasible", "length", "gap",
             "optimum", "first_collision", "climbs", "nfev", "history")


def rewrite_cells(folder: Path, records: Iterable[Mapping[str, Any]]) -> None:
    """Replace ``cells.jsonl`` by ``records`` (checksummed) atomically (:func:`write_atomic`).

    Examples
    --------
    >>> folder = Path(tempfile.mkdtemp())
    >>> append_cells(folder, [dict.fromkeys(CELL_KEYS, 0), dict.fromkeys(CELL_KEYS, 1)])
    >>> rewrite_cells(folder, read_cells(folder)[1:])
    >>> [r["run"] for r in read_cells(folder)]
    [1]
    """
    text = "".join(_line(r) + "\n" for r in records)
    write_atomic(folder / CELLS, text)


def _line(record: Mapping[str, Any]) -> str:
    body = {k: v for k, v in record.items() if k != "checksum"}
    return json.dumps({**body, "checksum": cell_checksum(body)}, separators=(",", ":"))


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
    version = doc.get("format_version")
    if isinstance(version, bool) or version not in READ_VERSIONS:
        msg = (f"{path} has format version {version!r}; this version reads "
               f"{' and '.join(map(str, READ_VERSIONS))}")
        raise StoreError(msg)
    if not isinstance(doc.get("config"), dict):
        msg = f"{path} has no configuration object (\"config\")"
        raise StoreError(msg)
    return doc


def _complete_prefix(data: bytes) -> int:
    """Length of the part of ``data`` made of complete (newline-terminated) lines."""
    return data.rfind(b"\n") + 1


def cell_checksum(record: Mapping[str, Any]) -> str:
    """The checksum of a cell record: SHA-256 of its canonical JSON (sorted keys, no spaces), 32 hex digits.

    The key ``checksum`` itself is left out, so ``cell_checksum`` of a stored record is the
    value stored with it.

    Examples
    --------
    >>> a = cell_checksum({"run": 0, "alpha": 1.5})
    >>> a == cell_checksum({"alpha": 1.5, "run": 0, "checksum": "x"}), len(a)
    (True, 32)
    >>> a == cell_checksum({"run": 0, "alpha": 2.5})
    False
    """
    body = {k: v for k, v in record.items() if k != "checksum"}
    text = json.dumps(body, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:32]


def _parse_line(line: bytes, checksums: bool) -> tuple[dict[str, Any] | None, str | None]:
    """``(record, None)`` for a good line, ``(record or None, reason)`` for a bad one."""
    try:
        record = json.loads(line)
    except (ValueError, RecursionError):
        return None, "not valid JSON"
    if not isinstance(record, dict):
        return None, f"not a JSON object but {type(record).__name__}"
    missing = [key for key in CELL_KEYS if key not in record]
    if missing:
        return record, f"missing key(s) {', '.join(missing)}"
    if checksums:
        stored = record.get("checksum")
        if not isinstance(stored, str):
            return record, "no checksum"
        if stored != cell_checksum(record):
            return record, "checksum mismatch: the line was changed after it was written"
    return record, None


def read_lines(folder: Path, checksums: bool = True) -> list[tuple[int, dict[str, Any] | None, str | None]]:
    """Every complete line of ``cells.jsonl`` as ``(line number, record, reason)``.

    ``reason`` is ``None`` for a well-formed cell record (with a matching checksum when
    ``checksums``), else what is wrong; ``record`` is the parsed JSON object, or ``None`` when
    the line is not one. Blank lines and an incomplete last line (a kill during a write) are
    skipped.

    Examples
    --------
    >>> folder = Path(tempfile.mkdtemp())
    >>> append_cells(folder, [dict.fromkeys(CELL_KEYS, 0)])
    >>> with open(folder / CELLS, "a") as f:
    ...     _ = f.write('{"map": 1}\\n{"map": "ma')   # a foreign line, then a kill
    >>> [(n, reason) for n, _, reason in read_lines(folder)]
    [(1, None), (2, 'missing key(s) method, run, seed, alpha, value, feasible, length, gap, optimum, first_collision, climbs, nfev, history')]
    """
    path = folder / CELLS
    if not path.exists():
        return []
    data = path.read_bytes()
    keep = _complete_prefix(data)
    out = []
    for number, line in enumerate(data[:keep].split(b"\n")[:-1], start=1):
        if not line.strip():
            continue
        record, reason = _parse_line(line, checksums)
        out.append((number, record, reason))
    return out


def read_cells(folder: Path) -> list[dict[str, Any]]:
    """The cell records of ``folder``, in file order; an incomplete last line is ignored.

    Raises
    ------
    StoreError
        For a line that is not a checksummed cell record, naming the file, the line and why.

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
    records = []
    for number, record, reason in read_lines(folder):
        if reason is not None:
            msg = f"{folder / CELLS}, line {number}: {reason}"
            raise StoreError(msg)
        records.append(record)
    return records


def old_format_warning(folder: Path) -> StoreWarning:
    """The warning for a version 1 store (cells without checksums)."""
    return StoreWarning(f"{folder} is a study store of format version 1: its cells carry no "
                        "checksums, so edits are detected only where they break the cells' "
                        "types, budget or seeds")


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
    """Append records to ``cells.jsonl``, each with its checksum, in one write; then flush and fsync.

    Examples
    --------
    >>> folder = Path(tempfile.mkdtemp())
    >>> append_cells(folder, [dict.fromkeys(CELL_KEYS, 0), dict.fromkeys(CELL_KEYS, 1)])
    >>> [r["run"] for r in read_cells(folder)]
    [0, 1]
    """
    text = "".join(_line(r) + "\n" for r in records)
    if not text:
        return
    with open(folder / CELLS, "ab") as handle:
        handle.write(text.encode("utf-8"))
        handle.flush()
        os.fsync(handle.fileno())


def write_csv(path: str | Path, header: list[str], rows: list[list[str]]) -> None:
    """Write ``header`` and ``rows`` to the CSV file ``path`` (ASCII), atomically."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    write_atomic(Path(path), buffer.getvalue())
