"""Where the tasks of a study run: in process, a local process pool, or any executor.

- in process (the default): tasks run one after another in the calling process;
- ``workers=N``: a :class:`concurrent.futures.ProcessPoolExecutor` of ``N`` processes started
  with the ``spawn`` context (never ``fork``, which is unsafe with threads; not ``forkserver``,
  whose server would outlive a killed study). A spawned worker re-runs the main script, so a
  study started from a script's top level outside ``if __name__ == "__main__":`` would start
  itself again in every worker: :func:`check_main_guard` refuses that case before any worker
  starts, in one line that says the fix. The workers are children of the study process
  and die with it: each runs a thread (:func:`watch_parent`, the pool's initializer) that ends
  the worker within :data:`WATCH_INTERVAL` seconds of its parent's death, so a study killed
  with ``kill -9`` leaves no process behind;
- ``executor=``: any :class:`concurrent.futures.Executor`, e.g. a thread pool, or a Dask
  ``distributed.Client`` (its :meth:`get_executor` is used; the extra ``dask`` installs it).

Results do not depend on the backend: every cell is seeded by its own names
(:mod:`planning.study.seeding`) and the writer is always the calling process, which stores
each task's records as they arrive.
"""

from __future__ import annotations

import ast
import multiprocessing
import os
import sys
import threading
import time
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from typing import Any

from planning.errors import StudyError

__all__ = ["WATCH_INTERVAL", "as_executor", "check_main_guard", "run_tasks", "unguarded_main_line",
           "watch_parent"]

#: Seconds between two checks of a worker that its parent is alive.
WATCH_INTERVAL = 0.2


def as_executor(executor: Any) -> Executor:
    """``executor`` as a :class:`concurrent.futures.Executor` (a Dask client gives its executor).

    Raises
    ------
    StudyError
        For an object that is neither an executor nor has ``get_executor()``.

    Examples
    --------
    >>> from concurrent.futures import ThreadPoolExecutor
    >>> with ThreadPoolExecutor(1) as pool:
    ...     as_executor(pool) is pool
    True
    """
    if isinstance(executor, Executor):
        return executor
    get = getattr(executor, "get_executor", None)
    if callable(get):  # distributed.Client
        return get()
    msg = (f"executor must be a concurrent.futures.Executor or a dask distributed.Client; "
           f"got {type(executor).__name__}")
    raise StudyError(msg)


def _is_main_test(test: ast.expr) -> bool:
    """``__name__ == "__main__"`` (either way round)."""
    if not (isinstance(test, ast.Compare) and len(test.ops) == 1
            and isinstance(test.ops[0], ast.Eq)):
        return False
    sides = [test.left, *test.comparators]
    return (any(isinstance(s, ast.Name) and s.id == "__name__" for s in sides)
            and any(isinstance(s, ast.Constant) and s.value == "__main__" for s in sides))


def unguarded_main_line() -> tuple[str, int] | None:
    """``(file, line)`` when the caller runs at the top level of the main script outside an
    ``if __name__ == "__main__":`` block, else None.

    The main script's module-level frame on the call stack gives the statement being run; the
    script's syntax tree says whether that line lies inside such a block. An interactive
    session, ``python -c``, a notebook or a test runner has no such frame: None.

    >>> unguarded_main_line() is None  # doctests do not run in a script's top level
    True
    """
    main = sys.modules.get("__main__")
    path = getattr(main, "__file__", None)
    if not path or not os.path.isfile(path):
        return None
    top = None
    frame = sys._getframe(1)
    while frame is not None:
        if frame.f_code.co_name == "<module>" and os.path.abspath(frame.f_code.co_filename) == \
                os.path.abspath(path):
            top = frame
        frame = frame.f_back
    if top is None:
        return None
    line = top.f_lineno
    try:
        with open(path, encoding="utf-8") as handle:
            tree = ast.parse(handle.read())
    except (OSError, SyntaxError, UnicodeDecodeError):
        return None
    for node in tree.body:
        if (isinstance(node, ast.If) and _is_main_test(node.test)
                and node.lineno <= line <= (node.end_lineno or node.lineno)):
            return None
    return (path, line)


def check_main_guard(what: str = "the study") -> None:
    """Refuse to start spawned workers from a script's unguarded top level (see the module
    docstring): a :class:`~planning.errors.StudyError` in one line, naming the file and line.
    """
    place = unguarded_main_line()
    if place is not None:
        path, line = place
        msg = (f"{what} starts worker processes with 'spawn', which re-run {os.path.basename(path)}; "
               f"put the call at line {line} under 'if __name__ == \"__main__\":' (or run with "
               f"workers=1)")
        raise StudyError(msg)


def watch_parent(parent: int, interval: float = WATCH_INTERVAL) -> None:
    """Start a daemon thread that ends this process once its parent ``parent`` is gone.

    The initializer of the study's process pool. A process whose parent dies is adopted by
    another (init or a subreaper), so :func:`os.getppid` changes; the thread then calls
    :func:`os._exit` at once: a worker of a killed study does not finish its task or write
    anything (the study process is the only writer).

    Examples
    --------
    >>> watch_parent(os.getppid())  # the parent is alive: nothing happens
    >>> any(t.name == "watch-parent" for t in threading.enumerate())
    True
    """

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(interval)
        os._exit(1)

    threading.Thread(target=watch, name="watch-parent", daemon=True).start()


def run_tasks(
    func: Callable[..., Any],
    tasks: Sequence[tuple[Any, ...]],
    *,
    workers: int | None = None,
    executor: Any = None,
    on_result: Callable[[Any], None],
) -> None:
    """Call ``func(*task)`` for every task on the chosen backend; pass each result to ``on_result``.

    Results are handed over in completion order (the caller orders them); ``on_result`` runs
    in the calling process.

    Examples
    --------
    >>> out = []
    >>> run_tasks(pow, [(2, 3), (3, 2)], on_result=out.append)
    >>> out
    [8, 9]
    """
    if executor is not None and workers not in (None, 1):
        msg = f"give workers or executor, not both (workers={workers!r})"
        raise StudyError(msg)
    if executor is not None:
        _submit_all(as_executor(executor), func, tasks, on_result)
    elif workers is not None and workers > 1:
        check_main_guard()
        context = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(max_workers=workers, mp_context=context,
                                 initializer=watch_parent, initargs=(os.getpid(),)) as pool:
            _submit_all(pool, func, tasks, on_result)
    else:
        for task in tasks:
            on_result(func(*task))


def _submit_all(pool: Executor, func: Callable[..., Any], tasks: Iterable[tuple[Any, ...]],
                on_result: Callable[[Any], None]) -> None:
    futures = [pool.submit(func, *task) for task in tasks]
    try:
        for future in as_completed(futures):
            on_result(future.result())
    finally:
        for future in futures:
            future.cancel()
