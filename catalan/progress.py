"""Progress of long work on stderr: a tqdm bar on a terminal, otherwise a line every few seconds.

:func:`progress` (and :func:`tracked`, for a loop) is what long work reports through: in
catalan, :func:`~catalan.verify`, :func:`~catalan.identify` and the enumerated
:func:`~catalan.distribution` (``progress=True`` or ``None``; the ``catalan`` command line
turns it on), in planning the study, its figures and ``catalan-plan solve --all``. On a
terminal it is a :mod:`tqdm` bar. When stderr is not a terminal (output
redirected to a file, a CI log, a notebook) a bar's carriage returns would be noise or nothing,
so it writes one plain line at most every :data:`LINE_INTERVAL` seconds, with the work done,
the total and the time left::

    study: 1,200/4,000 cells (30%), 21 s elapsed, about 49 s left

Work that ends within the first interval prints nothing; work that printed a line ends with a
last line saying it is done. The interval is :data:`LINE_INTERVAL` seconds, or the number of
seconds in the environment variable ``CATALAN_PROGRESS_INTERVAL`` (``0``: a line per update).
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Iterable, Iterator
from typing import Any, TextIO, TypeVar

__all__ = ["LINE_INTERVAL", "LineProgress", "line_interval", "progress", "tracked"]

#: Seconds between two progress lines when stderr is not a terminal (by default).
LINE_INTERVAL = 5.0

_T = TypeVar("_T")


def line_interval() -> float:
    """Seconds between two lines: ``CATALAN_PROGRESS_INTERVAL`` if set, else :data:`LINE_INTERVAL`."""
    text = os.environ.get("CATALAN_PROGRESS_INTERVAL", "").strip()
    try:
        value = float(text) if text else LINE_INTERVAL
    except ValueError:
        return LINE_INTERVAL
    return value if value >= 0 else LINE_INTERVAL


def _duration(seconds: float) -> str:
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


class LineProgress:
    """A progress report as plain lines, at most one per ``interval`` seconds (see the module).

    >>> import io
    >>> out = io.StringIO()
    >>> bar = LineProgress(10, "study", "cells", file=out, interval=0.0)
    >>> bar.update(5)
    >>> bar.close()
    >>> print(out.getvalue(), end="")  # doctest: +ELLIPSIS
    study: 5/10 cells (50%), 0 s elapsed, about 0 s left
    study: done, 5/10 cells in 0 s
    """

    def __init__(self, total: int, desc: str, unit: str, *, file: TextIO | None = None,
                 interval: float | None = None) -> None:
        self.total = int(total)
        self.desc = desc
        self.unit = unit
        self.file = file
        self.interval = line_interval() if interval is None else interval
        self.done = 0
        self.start = time.monotonic()
        self.last = self.start
        self.printed = False
        self.note = ""

    def _write(self, text: str) -> None:
        out = self.file if self.file is not None else sys.stderr
        print(text, file=out, flush=True)
        self.printed = True

    def set_postfix_str(self, text: str) -> None:
        """What is being worked on (shown on the next line)."""
        self.note = text

    def update(self, n: int = 1) -> None:
        """``n`` more units done; a line when the interval has passed."""
        self.done += n
        now = time.monotonic()
        if now - self.last < self.interval:
            return
        self.last = now
        elapsed = now - self.start
        share = self.done / self.total if self.total else 1.0
        left = (f"about {_duration(elapsed * (1 - share) / share)} left" if share > 0
                else "time left unknown")
        note = f" ({self.note})" if self.note else ""
        self._write(f"{self.desc}: {self.done:,}/{self.total:,} {self.unit} ({share:.0%}), "
                    f"{_duration(elapsed)} elapsed, {left}{note}")

    def close(self) -> None:
        """A last line, if any line was written."""
        if self.printed:
            self._write(f"{self.desc}: done, {self.done:,}/{self.total:,} {self.unit} in "
                        f"{_duration(time.monotonic() - self.start)}")
            self.printed = False


class _Silent:
    def update(self, n: int = 1) -> None:
        pass

    def set_postfix_str(self, text: str) -> None:
        pass

    def close(self) -> None:
        pass


def progress(total: int, desc: str, unit: str, enabled: bool | None = None) -> Any:
    """A progress reporter with ``update(n)``, ``set_postfix_str(text)`` and ``close()``.

    ``enabled``: ``None`` (default) for a tqdm bar when stderr is a terminal and
    :class:`LineProgress` lines otherwise; ``True`` for a tqdm bar; ``False`` for nothing.
    """
    if enabled is False:
        return _Silent()
    if enabled or sys.stderr.isatty():
        from tqdm import tqdm

        return tqdm(total=total, unit=unit.rstrip("s") or unit, desc=desc, file=sys.stderr)
    return LineProgress(total, desc, unit)


def tracked(items: Iterable[_T], total: int, desc: str, unit: str, *,
            enabled: bool | None = False, step: int = 1) -> Iterator[_T]:
    """Yield ``items`` while :func:`progress` counts them (``total`` expected).

    ``step``: how many items make one update (a large step keeps the cost per item to a
    counter increment in loops over millions of small items). ``enabled`` as in
    :func:`progress`; ``False`` (default) yields the items untouched. The report is closed when
    the loop ends, is broken off or raises.

    >>> list(tracked(range(3), 3, "demo", "items"))
    [0, 1, 2]
    """
    if enabled is False:
        yield from items
        return
    bar = progress(total, desc, unit, enabled)
    count = 0
    try:
        for item in items:
            yield item
            count += 1
            if count >= step:
                bar.update(count)
                count = 0
        if count:
            bar.update(count)
    finally:
        bar.close()
