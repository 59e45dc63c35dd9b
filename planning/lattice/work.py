r"""Work estimates of the lattice solvers, checked against catalan's work limit before they start.

:func:`planning.plan` with ``legs=1`` (the paper's sampler), :func:`planning.optimal_path`,
:func:`planning.count_paths` and :func:`planning.sample_feasible` estimate their work from the
map's frame (``a`` columns of height ``b`` between start and goal) and the number of paths,
in the work units of :func:`catalan.get_work_limit` (about a nanosecond of CPU each), and raise
:class:`~planning.errors.PlanTooMuchWork` (a :class:`~planning.errors.PlanningError` and a
:class:`catalan.TooMuchWork`) before any work when the estimate is over the limit.

The cost model (constants measured with ``benchmarks/bench_work_limits.py`` on a shared
machine, then rounded up; they are upper bounds of the measured CPU there):

=========================================  ===============================================
work                                       units
=========================================  ===============================================
the frame's free-run tables                :data:`CELL_WORK` a map cell
the cached transition table                :data:`ENTRY_WORK` an entry ``a (b + 1)**2``,
                                           when it is cached (at most 2**25 entries)
one sampled path (draw and check)          :data:`SEGMENT_WORK` a segment ``a + 1``, plus
                                           :data:`PATH_WORK`
the exact shortest path (float DP)         :data:`ENTRY_WORK` an entry ``a (b + 1)**2``
the exact cheapest path for ``cost=``      the same, plus :data:`NUMBA_WORK` (its compiled
                                           kernels) and, for ``"clearance"``,
                                           :data:`CLEARANCE_WORK` a point ``a (b + 1)**3``
                                           (each segment sums its own points)
the reachable table (``reachable-*``)      :data:`REACH_WORK` an entry, plus
                                           :data:`NUMBA_WORK` (loading its kernels)
the exact counts (big-integer DP)          ``200 + (a + b) / 2`` an entry (the counts
                                           have up to ``a + b`` bits)
a call                                     :data:`CALL_WORK` (an exact solver),
                                           :data:`PLAN_WORK` (``plan``: its first call
                                           imports the optimizers)
=========================================  ===============================================

The exact programmes are O(a b**2): on an ``N x N`` map corner to corner about ``60 N**3``
units, so the default limit (about 30 s) admits ``optimal_path`` up to about N = 790 and
``plan(legs=1)`` (which computes the exact optimum for its gap) likewise; with ``exact=False``
the sampler alone is O(budget N) and runs on 4096 x 4096. The clearance programme is
O(a b**3), so ``optimal_path(cost="clearance")`` is admitted up to about N = 285.

>>> exact_work(49, 49)  # the paper's 50 x 50 maps: a few milliseconds
17350000
>>> plan_work((4096, 4096), (0, 0), (4095, 4095), budget=1000, exact=True) > 10**12
True
"""

from __future__ import annotations

from catalan.limits import check_work
from planning.errors import PlanTooMuchWork

__all__ = [
    "CALL_WORK",
    "CELL_WORK",
    "CLEARANCE_WORK",
    "ENTRY_WORK",
    "NUMBA_WORK",
    "PATH_WORK",
    "PLAN_WORK",
    "REACH_WORK",
    "SEGMENT_WORK",
    "check_planning_work",
    "count_work",
    "exact_work",
    "plan_work",
    "sampling_work",
]

#: Units a map cell for the frame's free-run tables (measured: 47 ns).
CELL_WORK = 100
#: Units an entry ``(x, y0, y1)`` of a transition table or of the exact DP (measured: 17-43 ns).
ENTRY_WORK = 60
#: Units a point ``(x, y0, y1, k)`` of the clearance programme, ``a (b + 1)**3`` in all
#: (measured: 1.2-1.3 ns on 100 x 100 and 140 x 140 empty maps, corner to corner).
CLEARANCE_WORK = 4
#: Units a segment of one sampled path, drawn and checked (measured: 1.1-1.7 us in the plain
#: loop of small batches, less in the vectorised one).
SEGMENT_WORK = 2_500
#: Units a sampled path besides its segments (the factor table, the score, the optimizer).
PATH_WORK = 100_000
#: Units an entry of the reachable table of the ``reachable-*`` encodings (measured: 44-70 ns).
REACH_WORK = 150
#: Units for loading the numba kernels of the reachable table once (about a second).
NUMBA_WORK = 2 * 10**9
#: Units of one call of an exact solver besides its programme (its checks, the frame's set-up).
CALL_WORK = 10**7
#: Units of one call of ``plan`` besides its paths: the first call imports the optimizers and
#: loads numba's cached kernels (about a second; later calls take milliseconds).
PLAN_WORK = 10**9
#: The largest transition table a frame caches (:meth:`planning.lattice.frame.Frame.transition_matrix`).
_CACHED_ENTRIES = 2**25


def _entries(a: int, b: int) -> int:
    return a * (b + 1) ** 2


def exact_work(a: int, b: int, cost: str = "length") -> int:
    """Units of :func:`planning.optimal_path` on a frame of ``a`` columns and height ``b``.

    ``cost`` is the call's cost (``"length"``, ``"clearance"`` or ``"turns"``): the other two
    run compiled kernels, and the clearance programme sums every segment's points.

    >>> exact_work(1, 1)
    10000240
    >>> exact_work(139, 139, "clearance") > 4 * 139 * 140**3
    True
    """
    units = ENTRY_WORK * _entries(a, b) + CALL_WORK
    if cost != "length":
        units += NUMBA_WORK
    if cost == "clearance":
        units += CLEARANCE_WORK * a * (b + 1) ** 3
    return units


def count_work(a: int, b: int, paths: int = 0) -> int:
    """Units of :func:`planning.count_paths` (and, with ``paths`` drawn, ``sample_feasible``).

    >>> count_work(49, 49)
    40502500
    """
    return ((200 + (a + b) // 2) * _entries(a, b) + paths * (SEGMENT_WORK * (a + 1) + PATH_WORK)
            + CALL_WORK)


def sampling_work(a: int, b: int, paths: int) -> int:
    """Units of drawing and checking ``paths`` paths of the paper's sampler on the frame.

    >>> sampling_work(49, 49, 1000)
    232350000
    """
    table = ENTRY_WORK * _entries(a, b) if _entries(a, b) <= _CACHED_ENTRIES else 0
    return table + paths * (SEGMENT_WORK * (a + 1) + PATH_WORK)


def plan_work(shape: tuple[int, int], start: tuple[int, int], goal: tuple[int, int], *,
              budget: int, exact: bool, encoding: str = "paper") -> int:
    """Units of :func:`planning.plan` with ``legs=1``: frame, ``budget`` paths, the optimum.

    ``shape`` is the map's ``(height, width)``; the frame's columns and height are the query's
    extents in either order (the side of the diagonal decides), so the larger estimate is taken.
    An encoding other than ``"paper"`` may tighten through the reachable table: counted too.
    """
    dx, dy = abs(goal[0] - start[0]), abs(goal[1] - start[1])
    height, width = shape
    units = CELL_WORK * height * width
    worst = 0
    for a, b in ((dx, dy), (dy, dx)):
        part = sampling_work(a, b, budget) + (exact_work(a, b) if exact else 0)
        if encoding != "paper":
            part += REACH_WORK * _entries(a, b) + NUMBA_WORK
        worst = max(worst, part)
    return PLAN_WORK + units + worst


def check_planning_work(units: int, what: str) -> None:
    """Raise :class:`~planning.errors.PlanTooMuchWork` when ``units`` are over the work limit.

    The message names the estimate, the limit and :func:`catalan.set_work_limit`.
    """
    check_work(units, what, PlanTooMuchWork)
