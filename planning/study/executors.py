"""Where the tasks of a study run: in process, a local process pool, or any executor.

- in process (the default): tasks run one after another in the calling process;
- ``workers=N``: a :class:`concurrent.futures.ProcessPoolExecutor` of ``N`` processes started
  with the ``forkserver`` context where the platform has it, else ``spawn`` (never ``fork``,
  which is unsafe with threads);
- ``executor=``: any :class:`concurrent.futures.Executor`, e.g. a thread pool, or a Dask
  ``distributed.Client`` (its :meth:`get_executor` is used; the extra ``dask`` installs it).

Results do not depend on the backend: every cell is seeded by its own names
(:mod:`planning.study.seeding`) and the writer is always the calling process, which stores
each task's records as they arrive.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from typing import Any

from planning.errors import StudyError

__all__ = ["as_executor", "run_tasks"]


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


def _context() -> Any:
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")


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
        with ProcessPoolExecutor(max_workers=workers, mp_context=_context()) as pool:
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
