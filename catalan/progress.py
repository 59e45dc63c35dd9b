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

Work in *stages* (``catalan-plan solve``: the map's loading, the backbone search, the swarm's
evaluations, the exact optimum) reports through :class:`Stages`: the stage under way, its steps
done out of its total when it counts them, and the time left in it, also while a stage that
counts nothing runs (a timer thread writes the line)::

    solve map05: search, 400/1,000 evaluations (40%), 6 s elapsed, about 9 s left in this stage

The code doing the work names its stages with :func:`stage` and counts steps with
:func:`advance`; both do nothing unless a :class:`Stages` is active (``with Stages(...)``), so a
library function calls them unconditionally at the cost of one context-variable read.
"""

from __future__ import annotations

import contextvars
import os
import sys
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from typing import Any, TextIO, TypeVar

__all__ = ["BAR_DELAY", "LINE_INTERVAL", "LineProgress", "Stages", "active_stages", "advance", "line_interval",
           "progress", "stage", "tracked"]

#: Seconds between two progress lines when stderr is not a terminal (by default).
LINE_INTERVAL = 5.0

#: On a terminal, seconds before a :class:`Stages` bar appears (quicker work shows none), and
#: between two refreshes of it.
BAR_DELAY = 1.0
BAR_REFRESH = 0.2

#: The clock of every report (a test replaces it with a fake one).
_clock: Callable[[], float] = time.monotonic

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
                 interval: float | None = None, clock: Callable[[], float] | None = None) -> None:
        self.total = int(total)
        self.desc = desc
        self.unit = unit
        self.file = file
        self.interval = line_interval() if interval is None else interval
        self.clock = clock if clock is not None else _clock
        self.done = 0
        self.start = self.clock()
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
        now = self.clock()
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
                        f"{_duration(self.clock() - self.start)}")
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

    ``enabled``: ``None`` (default) for a tqdm bar when stderr is a terminal (shown once the
    work has run :data:`BAR_DELAY` seconds) and :class:`LineProgress` lines otherwise;
    ``True`` for a tqdm bar at once; ``False`` for nothing.
    """
    if enabled is False:
        return _Silent()
    if enabled or sys.stderr.isatty():
        from tqdm import tqdm

        return tqdm(total=total, unit=unit.rstrip("s") or unit, desc=desc, file=sys.stderr,
                    delay=0 if enabled else BAR_DELAY)  # unasked, quicker work draws no bar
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


_ACTIVE: contextvars.ContextVar[Stages | None] = contextvars.ContextVar("catalan_stages",
                                                                         default=None)


class Stages:
    """The progress of work in stages, as a context manager (see the module).

    Inside ``with Stages(desc):``, :func:`stage` starts the next stage (a name, and the number
    of steps it will count, if known) and :func:`advance` counts its steps. On a terminal it is
    one tqdm bar whose description names the stage, shown once the work has run
    :data:`BAR_DELAY` seconds (at once with ``enabled=True``) and cleared at the end; otherwise a plain line at most every
    :func:`line_interval` seconds, written on a step or, while nothing is counted, by a timer
    thread. Nothing is written when the work ends within the first interval; a last line says it
    is done when a line was written. ``enabled`` as in :func:`progress`; ``False``: nothing is
    reported and the stages still nest (an inner ``with`` of the same work finds this one active
    through :func:`active_stages`).

    >>> import io
    >>> out = io.StringIO()
    >>> with Stages("solve map05", file=out, interval=0.0, enabled=None) as work:
    ...     stage("load")
    ...     stage("search", total=4, unit="evaluations")
    ...     advance(3)
    >>> print(out.getvalue().replace("\\r", ""), end="")  # doctest: +ELLIPSIS
    solve map05: load, 0 s elapsed
    solve map05: search, 0/4 evaluations (0%), 0 s elapsed
    solve map05: search, 3/4 evaluations (75%), 0 s elapsed, about 0 s left in this stage
    solve map05: done in 0 s
    """

    def __init__(self, desc: str, *, enabled: bool | None = None, file: TextIO | None = None,
                 interval: float | None = None, clock: Callable[[], float] | None = None) -> None:
        self.desc = desc
        self.enabled = enabled is not False
        self.file = file
        self.tty = enabled is True or (self.enabled and file is None and sys.stderr.isatty())
        self.delay = 0.0 if enabled is True else BAR_DELAY  # asked for: the bar at once
        self.interval = line_interval() if interval is None else interval
        self.clock = clock if clock is not None else _clock
        self.name = ""
        self.total: int | None = None
        self.unit = ""
        self.done = 0
        self.start = self.stage_start = self.last = self.clock()
        self.printed = False
        self._bar: Any = None
        self._serial = self._bar_serial = 0  # the stage under way, and the one on the bar
        self._finished = False
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._timer: threading.Thread | None = None
        self._token: contextvars.Token[Stages | None] | None = None

    def __enter__(self) -> Stages:
        self._token = _ACTIVE.set(self)
        if self.enabled and self.interval > 0:
            self._timer = threading.Thread(target=self._tick, daemon=True,
                                           name="catalan-progress")
            self._timer.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.finish(ok=exc[0] is None)
        if self._token is not None:
            _ACTIVE.reset(self._token)
            self._token = None

    def finish(self, *, ok: bool = True) -> None:
        """End the report now (before the answer is printed): the bar is cleared, or the last
        line says it is done (when a line was written and ``ok``). Later calls do nothing."""
        self._stop.set()
        if self._timer is not None and self._timer is not threading.current_thread():
            self._timer.join()
        with self._lock:
            if self._finished:
                return
            self._finished = True
            if self._bar is not None:
                self._bar.close()
                self._bar = None
            elif self.printed and ok:
                self._write(f"{self.desc}: done in {_duration(self.clock() - self.start)}")
            self.enabled = False

    def stage(self, name: str, total: int | None = None, unit: str = "steps") -> None:
        """Start stage ``name``, which will count ``total`` ``unit`` (None: it counts nothing)."""
        if not self.enabled:
            return
        with self._lock:
            self.name, self.total, self.unit, self.done = name, total, unit, 0
            self.stage_start = self.clock()
            self._serial += 1
            if self.tty:
                self._sync_bar()
            elif self.interval == 0 or self.printed:
                self._line()

    def advance(self, n: int = 1) -> None:
        """``n`` more steps of the current stage done."""
        if not self.enabled:
            return
        with self._lock:
            self.done += n
            if self.tty:
                if self.clock() - self.last >= BAR_REFRESH:
                    self._sync_bar()
            elif self.clock() - self.last >= self.interval:
                self._line()

    def _sync_bar(self) -> None:
        """Show the current stage on the bar (made once the work has run :data:`BAR_DELAY` s)."""
        now = self.last = self.clock()
        if self._bar is None and now - self.start < self.delay:
            return
        from tqdm import tqdm

        # a stage that counts nothing shows its name and the time elapsed, not "0 steps"
        shape = "{desc}, {elapsed} elapsed" if self.total is None else None
        unit = self.unit.rstrip("s") or self.unit
        if self._bar is None or self._bar_serial != self._serial:
            if self._bar is None:
                self._bar = tqdm(total=self.total, desc=f"{self.desc}: {self.name}",
                                 file=sys.stderr, unit=unit, bar_format=shape, leave=False)
            else:  # a new stage
                self._bar.bar_format = shape
                self._bar.unit = unit
                self._bar.set_description_str(f"{self.desc}: {self.name}", refresh=False)
                self._bar.reset(total=self.total)
            self._bar.start_t -= now - self.stage_start  # the stage's time, not the bar's
            self._bar.n = self.done
            self._bar.refresh()
        else:
            self._bar.n = self.done
            self._bar.refresh()
        self._bar_serial = self._serial

    def _tick(self) -> None:
        """The timer thread: a line (or a refreshed bar) when a stage counts nothing for long."""
        wait = BAR_REFRESH if self.tty else self.interval
        while not self._stop.wait(wait):
            with self._lock:
                if not self.enabled:
                    return
                if self.tty:
                    self._sync_bar()
                elif self.clock() - self.last >= self.interval:
                    self._line()

    def _line(self) -> None:
        now = self.last = self.clock()
        text = f"{self.desc}: {self.name or 'starting'}"
        if self.total is not None:
            share = self.done / self.total if self.total else 1.0
            text += f", {self.done:,}/{self.total:,} {self.unit} ({min(share, 1.0):.0%})"
        text += f", {_duration(now - self.start)} elapsed"
        if self.total is not None and 0 < self.done < self.total:
            spent = now - self.stage_start
            left = spent * (self.total - self.done) / self.done
            text += f", about {_duration(left)} left in this stage"
        self._write(text)

    def _write(self, text: str) -> None:
        out = self.file if self.file is not None else sys.stderr
        print(text, file=out, flush=True)
        self.printed = True


def active_stages() -> Stages | None:
    """The :class:`Stages` of the work under way in this context, or None."""
    return _ACTIVE.get()


def stage(name: str, total: int | None = None, unit: str = "steps") -> None:
    """Start stage ``name`` of the active :class:`Stages` (nothing when none is active)."""
    work = _ACTIVE.get()
    if work is not None:
        work.stage(name, total, unit)


def advance(n: int = 1) -> None:
    """Count ``n`` steps of the active :class:`Stages`' stage (nothing when none is active)."""
    work = _ACTIVE.get()
    if work is not None:
        work.advance(n)
