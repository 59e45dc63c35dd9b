"""Many queries on one map at once: :func:`plan_many`, on the study's backends.

Every query is answered by :func:`planning.plan` with the same options; query ``i`` gets its
own seed, ``SeedSequence(entropy, spawn_key=(*key, i))`` of the call's ``rng`` (what
``SeedSequence.spawn`` would give, computed without changing the caller's sequence), so a
result depends on the query and the seed only, never on the backend, the number of workers or
the order in which chunks finish. The backends are those of :class:`planning.Study`
(:mod:`planning.study.executors`): in process, ``workers=N`` spawned processes, or any
:class:`concurrent.futures.Executor` or Dask ``distributed.Client`` (``executor=``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from catalan.progress import progress as reporter
from planning.maps.grid import GridMap, check_grid, check_query
from planning.planner import PlanResult, as_seed_sequence, plan
from planning.study.executors import run_tasks

__all__ = ["plan_many"]

Cell = tuple[int, int]


def _run_chunk(grid: GridMap, chunk: Sequence[tuple[int, Cell, Cell, np.random.SeedSequence]],
               options: dict[str, Any]) -> list[tuple[int, PlanResult]]:
    """Answer the queries of one chunk: ``(index, result)`` pairs (module-level: picklable)."""
    return [(i, plan(grid, start=s, goal=t, rng=seed, **options)) for i, s, t, seed in chunk]


def _as_pair(i: int, query: Any) -> tuple[Any, Any]:
    start = getattr(query, "start", None)
    goal = getattr(query, "goal", None)
    if start is not None and goal is not None:  # a Scenario
        return start, goal
    try:
        start, goal = query
    except (TypeError, ValueError):
        from planning.errors import PathOptionError

        msg = f"query {i} must be a (start, goal) pair or a Scenario; got {query!r}"
        raise PathOptionError(msg) from None
    return start, goal


def plan_many(grid: GridMap, queries: Sequence[Any], *, rng: Any = None,
              workers: int | None = None, executor: Any = None, chunk_size: int | None = None,
              progress: bool | None = False, **options: Any) -> list[PlanResult]:
    """Answer every query with :func:`planning.plan`; the results in the queries' order.

    Equivalent to ``[plan(grid, start=s, goal=t, rng=seeds[i], **options) for i, (s, t) in
    enumerate(queries)]`` with ``seeds = as_seed_sequence(rng).spawn(len(queries))`` (module
    docstring), whichever backend runs it.

    Parameters
    ----------
    grid : GridMap
    queries : sequence of (start, goal) pairs or :class:`~planning.Scenario`
        Cells in the convention of ``origin=`` (an option of :func:`plan`; a scenario's cells
        are already converted, so use the default ``"bottom"`` with scenarios).
    rng : int, SeedSequence, Generator or None, optional
        The call's seed.
    workers : int, optional
        Local worker processes (spawned, as for :meth:`planning.Study.run`).
    executor : Executor or distributed.Client, optional
        Any other backend (not with ``workers``).
    chunk_size : int, optional
        Queries per task (default: about four tasks per worker; sixteen with ``progress``).
    progress : bool or None, optional
        Report the queries answered on stderr (:mod:`catalan.progress`): ``None`` a bar on a
        terminal and a line every few seconds otherwise, ``True`` a bar, ``False`` (default)
        nothing.
    **options
        Options of :func:`plan` (``method``, ``legs``, ``references``, ``origin``, ...).

    Returns
    -------
    list of PlanResult

    Raises
    ------
    InvalidCell
        If a query's start or goal is outside the map or blocked, naming the query, before any
        query is planned.

    Notes
    -----
    Each task ships the map once with its chunk of queries; per-map caches (the backbone's
    work arrays, the grid graph) are built once per worker process.

    Examples
    --------
    >>> grid = GridMap.from_text("....\\n.##.\\n....")
    >>> results = plan_many(grid, [((0, 0), (3, 2)), ((3, 0), (0, 2))])
    >>> [round(r.length, 3) for r in results]
    [5.0, 5.0]
    """
    from planning.errors import InvalidCell, PathOptionTypeError

    check_grid(grid)
    origin = options.get("origin", "bottom")
    pairs = []
    if isinstance(queries, (str, bytes)) or not isinstance(queries, Sequence):
        msg = (f"queries must be a sequence of (start, goal) pairs or Scenarios, got "
               f"{type(queries).__name__}")
        raise PathOptionTypeError(msg)
    for i, query in enumerate(queries):
        start, goal = _as_pair(i, query)
        try:
            check_query(grid, start, goal, origin=origin)
        except InvalidCell as exc:
            msg = f"query {i}: {exc}"
            raise InvalidCell(msg) from None
        pairs.append((start, goal))
    seq = as_seed_sequence(rng)
    seeds = [np.random.SeedSequence(seq.entropy, spawn_key=(*seq.spawn_key, i))
             for i in range(len(pairs))]
    items = [(i, s, t, seeds[i]) for i, (s, t) in enumerate(pairs)]
    if chunk_size is None:
        parallel = max(workers or 1, 1 if executor is None else 4)
        per_worker = 4 if progress is False else 16  # smaller chunks: more frequent reports
        chunk_size = max(1, math.ceil(len(items) / (per_worker * parallel)))
    tasks = [(grid, items[k:k + chunk_size], options) for k in range(0, len(items), chunk_size)]
    out: list[PlanResult | None] = [None] * len(items)
    bar = reporter(len(items), "solve", "queries", progress)

    def store(results: list[tuple[int, PlanResult]]) -> None:
        for i, result in results:
            out[i] = result
        bar.update(len(results))

    run_tasks(_run_chunk, tasks, workers=workers, executor=executor, on_result=store)
    bar.close()
    return out  # type: ignore[return-value]
