r"""Routes that turn: chains of Catalan-encoded legs, tuned by the swarm optimizers.

A route from start to goal is a chain of legs (:mod:`planning.routes.legs`) joined at waypoints. The
waypoints come from the map:

1. **Coarse route.** The shortest 8-connected walk without corner cutting
   (:func:`planning.shortest_grid_path`); no walk means the goal is unreachable, reported as a
   normal outcome.
2. **String pulling.** From the start, the next waypoint is the furthest cell of the walk that
   the current waypoint *sees*: the leg between them, drawn at the chord-hugging limit
   (alpha -> inf, rotation 0), is collision free under the chosen model. Consecutive cells of
   the walk always see each other (a unit or diagonal step of a walk without corner cutting
   is a free leg of size 1 under every model), so the pulled route is collision free by
   construction: this is the **guaranteed fallback**, refined at worst to the walk's own steps.
3. **Search.** An optimizer of :data:`planning.OPTIMIZERS` tunes, through the ask/tell
   protocol, every leg's alpha and rotation and a shift of every inner waypoint by up to one
   cell in x and y (:class:`RouteObjective`). Each leg is drawn by Parque's sampler from a
   common, fixed set of uniforms, so the score is a deterministic function of the parameters:
   the route's length when every leg is collision free, else a penalty (above every feasible
   length) plus the number of colliding segments. The pulled route itself is evaluated first,
   so the answer is never worse than the fallback.

``legs`` may instead give the number of legs (waypoints at equal steps along the walk) or the
inner waypoints themselves; then no guarantee holds.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from catalan.checks import checked_rng
from planning._checks import brief_repr, check_free_cell
from planning.errors import PathOptionError
from planning.lattice.objective import OneRun, ScoreBoard, penalised, penalty_above
from planning.lattice.spec import PathSpec
from planning.maps.grid import GridMap
from planning.routes.legs import Leg, draw_leg_climbs, leg_frames, legs_free
from planning.search.grid_paths import shortest_grid_path

__all__ = ["ROUTE_ALPHA_BOUNDS", "RouteObjective", "pull_string", "route_waypoints"]

#: The search box of each leg's alpha exponent ``e``: the leg's alpha is ``10**e - 1``, from 0
#: (L-shaped legs) to 9999 (legs that hug their chord, as the limit alpha -> inf does for legs
#: of up to about 1000 columns). A log scale, since the end of a leg of ``a`` columns still
#: wanders for alphas of order ``a``.
ROUTE_ALPHA_BOUNDS = (0.0, 4.0)

#: The options of :class:`~planning.PathSpec` a route uses (each leg is a monotone path of its
#: own rectangle; side, class, encoding, penalty, offset and the random mode are the route's own).
ROUTE_OPTIONS = ("start", "goal", "collision")


def leg_alpha(exponent: np.ndarray) -> np.ndarray:
    """A leg's alpha for its search parameter: ``10**exponent - 1`` (``inf`` stays ``inf``).

    >>> leg_alpha(np.array([0.0, 1.0, np.inf])).tolist()
    [0.0, 9.0, inf]
    """
    return np.power(10.0, exponent) - 1.0

#: How far (cells, in x and in y) the search may move an inner waypoint.
SHIFT = 1

#: The first number of walk cells string pulling looks ahead (doubled while all are seen).
_WINDOW = 64

Cell = tuple[int, int]


def _walk(grid: GridMap, start: Cell, goal: Cell) -> tuple[Cell, ...] | None:
    """The cells of a shortest 8-connected walk from ``start`` to ``goal``, or None."""
    res = shortest_grid_path(grid, start=start, goal=goal)
    return tuple(res.path) if res.feasible else None


def _hug(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The chord-hugging climbs of legs of sizes ``(a, b)`` (alpha -> inf, rotation 0)."""
    n = int(a.max()) + 1 if a.size else 1
    inf = np.full(a.shape, np.inf)
    return draw_leg_climbs(a, b, inf, np.zeros(a.shape), np.zeros((n, a.size)))


def pull_string(grid: GridMap, cells: Sequence[Cell], collision: str = "segment"
                ) -> list[int]:
    """Indices of the waypoints of ``cells`` (a walk) after string pulling (module docstring).

    From each waypoint ``i`` the next is the largest ``j > i`` whose chord-hugging leg
    ``cells[i] -> cells[j]`` is collision free, looked for among the next 64 cells (twice as
    many while the last of them is still seen); ``j = i + 1`` always qualifies for a walk
    without corner cutting. Returns indices from 0 to ``len(cells) - 1``.

    Notes
    -----
    One vectorised check of all candidate legs per waypoint: O(w L a) for ``w`` waypoints,
    a walk of ``L`` cells and legs of minor size ``a``.

    Examples
    --------
    >>> grid = GridMap.from_text("...\\n.#.\\n...")
    >>> walk = [(0, 0), (1, 0), (2, 0), (2, 1), (2, 2)]  # round the centre
    >>> [walk[i] for i in pull_string(grid, walk)]
    [(0, 0), (2, 0), (2, 2)]
    """
    if isinstance(cells, (str, bytes)) or not isinstance(cells, Sequence) or not cells:
        msg = f"cells must be a non-empty walk, a sequence of (x, y) cells; got {brief_repr(cells)}"
        raise PathOptionError(msg)
    pts = np.array([check_free_cell(f"cell {i}", c, grid.blocked) for i, c in enumerate(cells)],
                   dtype=np.int64).reshape(-1, 2)
    last = len(pts) - 1
    out = [0]
    i = 0
    while i < last:
        window = _WINDOW
        while True:  # widen the window while its last cell is still seen
            goals = pts[i + 1: i + 1 + window]
            starts = np.broadcast_to(pts[i], goals.shape)
            _, a, b, _, _ = leg_frames(starts, goals)
            bad, _ = legs_free(grid, starts, goals, _hug(a, b), collision)
            free = np.flatnonzero(bad == 0)
            if free[-1] < len(goals) - 1 or i + len(goals) >= last:
                break
            window *= 2
        i = i + 1 + int(free[-1])
        out.append(i)
    return out


class RouteObjective(OneRun):
    """Callable ``f(X) -> scores`` for a batch of route parameters (module docstring, step 3).

    Parameters
    ----------
    grid : GridMap
    waypoints : sequence of (int, int)
        The route's start, inner waypoints and goal (``k + 1`` cells for ``k`` legs).
    spec : PathSpec, optional
        What a path is: a route uses only its collision model (and query); any other option
        set in it raises :class:`~planning.errors.OptionNotApplicable`.
    collision : str, optional
        Overrides the spec's collision model (default ``"segment"``).
    rng : numpy.random.Generator or int or None, optional
        The common uniforms of the legs are drawn once from it.

    Attributes
    ----------
    dimension : int
        ``4 k - 2``: ``k`` alphas, ``k`` rotations, then the x and y shifts of the ``k - 1``
        inner waypoints.
    bounds : ndarray, shape (dimension, 2)
    penalty : float
        Above every feasible length (:func:`planning.lattice.objective.penalty_above`).
    board : ScoreBoard
        The evaluations and the best so far, kept as :class:`~planning.PathObjective` keeps
        them (:class:`planning.lattice.objective.ScoreBoard`); read through
        (:class:`planning.lattice.objective.OneRun`):
    best_value : float
    best_x : ndarray, shape (dimension,)
    best_legs : tuple of Leg or None
    n_evaluations : int

    Notes
    -----
    A batch of ``P`` parameter vectors is evaluated in one vectorised pass over its ``P k``
    legs: O(P k a) numpy work for legs of minor size up to ``a``.

    Examples
    --------
    >>> grid = GridMap.from_text("....\\n.##.\\n....")
    >>> f = RouteObjective(grid, [(0, 0), (3, 0), (3, 2)], rng=0)
    >>> f.dimension, round(float(f(f.seed[None, :])[0]), 4)
    (6, 5.0)
    >>> [leg.nodes for leg in f.best_legs]
    [((0, 0), (3, 0)), ((3, 0), (3, 2))]
    """

    def __init__(self, grid: GridMap, waypoints: Sequence[Cell], spec: PathSpec | None = None, *,
                 collision: str | None = None, rng: Any = None) -> None:
        spec = PathSpec.of(spec, collision=collision)
        spec.check_applies(ROUTE_OPTIONS, "a route of legs")
        self.spec = spec
        self.grid = grid
        self.collision = spec.collision
        self.waypoints = np.asarray(waypoints, dtype=np.int64).reshape(-1, 2)
        k = len(self.waypoints) - 1
        if k < 1:
            msg = f"a route needs at least two waypoints; got {len(self.waypoints)}"
            raise PathOptionError(msg)
        self.k = k
        self.dimension = 4 * k - 2
        lo = [ROUTE_ALPHA_BOUNDS[0]] * k + [0.0] * k + [-SHIFT - 0.5] * (2 * k - 2)
        hi = [ROUTE_ALPHA_BOUNDS[1]] * k + [1.0] * k + [SHIFT + 0.5] * (2 * k - 2)
        self.bounds = np.array([lo, hi]).T
        _, a, _b, _, _ = leg_frames(self.waypoints[:-1], self.waypoints[1:])
        self._rows = int(a.max()) + 4 * SHIFT + 1
        self._r = checked_rng(rng).random((self._rows, k))
        self.seed = np.array([np.inf] * k + [0.0] * k + [0.0] * (2 * k - 2))
        # a leg is at most (a + b) <= W + H long: scores, penalty and best as for one path
        self.board = ScoreBoard(penalty_above(k * (grid.width + grid.height)), 1,
                                self.dimension)
        self.best_legs: tuple[Leg, ...] | None = None

    def __call__(self, x: np.ndarray) -> np.ndarray:
        x = np.atleast_2d(np.asarray(x, dtype=np.float64))
        p, k = x.shape[0], self.k
        alphas = leg_alpha(x[:, :k])
        rhos = np.clip(x[:, k:2 * k], 0.0, 1.0)
        shifts = np.clip(np.rint(x[:, 2 * k:]), -SHIFT, SHIFT).astype(np.int64)  # the box's
        shifts = shifts.reshape(p, k - 1, 2)  # ends round to SHIFT + 1: clipped, as documented
        pts = np.broadcast_to(self.waypoints, (p, k + 1, 2)).copy()
        pts[:, 1:-1] += shifts
        height, width = self.grid.shape
        inside = ((pts[..., 0] >= 0) & (pts[..., 0] < width)
                  & (pts[..., 1] >= 0) & (pts[..., 1] < height))
        cx = np.clip(pts[..., 0], 0, width - 1)
        cy = np.clip(pts[..., 1], 0, height - 1)
        invalid = (~inside | self.grid.blocked[cy, cx]).sum(axis=1)
        pts[..., 0], pts[..., 1] = cx, cy
        starts = pts[:, :-1].reshape(-1, 2)
        goals = pts[:, 1:].reshape(-1, 2)
        _, a, b, _, _ = leg_frames(starts, goals)
        rows = int(a.max()) + 1
        r = np.tile(self._r[:rows], (1, p)) if rows <= self._rows else None
        if r is None:  # pragma: no cover - shifts cannot grow a leg past the margin
            msg = "a shifted leg outgrew the common uniforms"
            raise AssertionError(msg)
        climbs = draw_leg_climbs(a, b, alphas.ravel(), rhos.ravel(), r)
        bad, length = legs_free(self.grid, starts, goals, climbs, self.collision)
        bad = bad.reshape(p, k).sum(axis=1) + invalid
        total = length.reshape(p, k).sum(axis=1)
        scores = penalised(total, bad, self.penalty)
        for _, j in self.board.record(np.array([p]), scores, x):
            legs = []
            for i in range(k):
                col = j * k + i
                n = int(a[col]) + 1
                legs.append(Leg(tuple(int(v) for v in starts[col]),
                                tuple(int(v) for v in goals[col]),
                                tuple(int(v) for v in climbs[:n, col]),
                                float(alphas[j, i])))
            self.best_legs = tuple(legs)
        return scores


def check_legs(legs: Any, names: tuple[str, ...] = ("auto",)) -> None:
    """Check the form of ``legs``: one of ``names``, an integer >= 1 or a sequence of waypoints.

    The check that needs no map, made before any query is answered (:func:`~planning.plan`
    also takes ``"any-angle"``).

    Raises
    ------
    PathOptionError
        For any other value (a bool, a float, a str other than ``"auto"``, a dict, ...).

    Examples
    --------
    >>> check_legs(3)
    >>> check_legs("x")
    Traceback (most recent call last):
    ...
    planning.errors.PathOptionError: legs must be 'auto', a number of legs or a list of inner waypoints; got 'x'
    """
    words = " or ".join(repr(n) for n in names)
    if (isinstance(legs, str) and legs not in names) or not isinstance(legs, (str, int, Sequence)):
        msg = f"legs must be {words}, a number of legs or a list of inner waypoints; got {legs!r}"
        raise PathOptionError(msg)
    if isinstance(legs, bool) or (isinstance(legs, int) and legs < 1):
        msg = f"the number of legs must be an integer >= 1; got {legs!r}"
        raise PathOptionError(msg)


def route_waypoints(grid: GridMap, start: Cell, goal: Cell, legs: Any, collision: str
                    ) -> tuple[list[Cell] | None, tuple[Cell, ...] | None, str]:
    """The waypoints for ``legs`` (``"auto"``, a number, or inner cells) and the coarse walk.

    Returns ``(waypoints, walk, reason)``: ``waypoints`` is None when the goal is unreachable
    (``reason`` says so).

    Raises
    ------
    PathOptionError
        For a bad ``legs`` value or an inner waypoint that is not a free cell.
    """
    check_legs(legs)
    if isinstance(legs, Sequence) and not isinstance(legs, str):
        inner = [check_free_cell(f"waypoint {i}", c, grid.blocked) for i, c in enumerate(legs)]
        walk = _walk(grid, start, goal)
        return [start, *inner, goal], walk, "ok"
    walk = _walk(grid, start, goal)
    if walk is None:
        return None, None, (f"the goal {goal} is not reachable from the start {start} by an "
                            f"8-connected walk")
    if legs == "auto":
        return [walk[i] for i in pull_string(grid, walk, collision)], walk, "ok"
    most = max(len(walk) - 1, 1)
    if legs > most:
        msg = (f"legs={legs:,} is more than the {most:,} steps of the coarse route from {start} "
               f"to {goal}; ask for at most {most:,} legs")
        raise PathOptionError(msg)
    steps = np.linspace(0, len(walk) - 1, legs + 1)
    return [walk[round(s)] for s in steps], walk, "ok"
