"""One optimisation of the paper's curvature preference alpha on one map: :func:`plan`.

An optimizer of :data:`planning.OPTIMIZERS` minimises the one-dimensional objective
:class:`planning.PathObjective` (the length of a path drawn by Parque's sampler for alpha, with
a penalty for colliding paths) over the box :data:`ALPHA_BOUNDS`; the result holds the best
path, its alpha, the convergence history and the gap to the exact optimum
(:func:`planning.optimal_path`).

**Seeding.** ``rng`` becomes one :class:`numpy.random.SeedSequence` ``seq``; the optimizer
draws from ``default_rng(seq)`` and the objective from ``default_rng(objective_seed(seq))``,
the first child of ``seq`` (computed without spawning, so ``seq`` is not changed). A study cell
is exactly ``plan(grid, rng=seq)`` for the cell's sequence (:mod:`planning.study.seeding`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from contextlib import nullcontext
from dataclasses import dataclass, field, replace
from itertools import pairwise
from typing import TYPE_CHECKING, Any

import numpy as np

from catalan.checks import checked_seed
from catalan.progress import Stages, active_stages, stage
from planning._checks import brief_repr, check_count
from planning.errors import InvalidBounds, PathOptionError, PathOptionTypeError, UnknownMethod
from planning.lattice.exact import optimal_path
from planning.lattice.sampler import PathResult
from planning.lattice.spec import PathSpec
from planning.lattice.work import check_planning_work, plan_work
from planning.maps.grid import check_query
from planning.optimizers import Optimizer, get_optimizer, minimize
from planning.routes.few import (
    MAX_FEW_LEGS,
    WAYPOINT_SEARCHES,
    check_waypoint_search,
    few_leg_route,
)
from planning.routes.legs import Leg
from planning.routes.route import ROUTE_OPTIONS, RouteObjective, check_legs, route_waypoints
from planning.search.anyangle import anyangle_reference
from planning.search.backbone import anyangle_path, centre_optimum
from planning.search.cost_search import improve_path
from planning.search.costs import check_cost, path_cost
from planning.search.grid_paths import shortest_grid_path
from planning.tuning import Tuner, tune

if TYPE_CHECKING:
    from planning.maps.grid import GridMap

__all__ = [
    "ALPHA_BOUNDS", "PlanResult", "as_seed_sequence", "check_alpha_bounds", "objective_seed", "plan",
]

#: The default search box of alpha. The paper gives alpha in [0, inf] but not the box its
#: optimizers searched; on the 20 benchmark maps every collision-free alpha region we measured
#: starts below 3, and alpha = 10 already hugs the diagonal (what maps 7 and 18 reward).
ALPHA_BOUNDS = (0.0, 10.0)

#: The keywords of :func:`plan` that are path options (the rest go to the optimizer).
_PATH_OPTIONS = (*PathSpec.fields(), "family")


def check_alpha_bounds(bounds: Any) -> tuple[float, float]:
    """``bounds`` as floats ``(low, high)`` with ``0 <= low < high < inf`` (alpha is >= 0).

    Checked before any run starts: an optimizer searching a box below 0 would otherwise stop
    mid-run at its first negative alpha.

    Raises
    ------
    InvalidBounds
        If ``bounds`` is not two numbers or they do not satisfy ``0 <= low < high < inf``.

    Examples
    --------
    >>> check_alpha_bounds([0, 10])
    (0.0, 10.0)
    >>> check_alpha_bounds((-1, 1))
    Traceback (most recent call last):
    ...
    planning.errors.InvalidBounds: bounds must satisfy 0 <= low < high < inf (alpha ...
    """
    try:
        lo, hi = (float(v) for v in bounds)
    except OverflowError:  # an int beyond the float range
        lo, hi = 0.0, math.inf
    except (TypeError, ValueError):
        msg = f"bounds must be two numbers (low, high); got {brief_repr(bounds)}"
        raise InvalidBounds(msg) from None
    if not (0.0 <= lo < hi < math.inf):
        msg = (f"bounds must satisfy 0 <= low < high < inf (alpha is >= 0); "
               f"got {brief_repr(bounds)}")
        raise InvalidBounds(msg)
    return lo, hi


def as_seed_sequence(rng: Any) -> np.random.SeedSequence:
    """``rng`` as a :class:`numpy.random.SeedSequence` (int, sequence, None or a Generator).

    A :class:`~numpy.random.SeedSequence` is returned as is; a
    :class:`~numpy.random.Generator` gives a new sequence from four 63-bit numbers it draws.

    Examples
    --------
    >>> as_seed_sequence(5).entropy, as_seed_sequence(np.random.SeedSequence(5)).entropy
    (5, 5)
    """
    if isinstance(rng, np.random.SeedSequence):
        return rng
    if isinstance(rng, np.random.Generator):
        return np.random.SeedSequence([int(v) for v in rng.integers(0, 2**63, size=4)])
    return checked_seed(rng)


def objective_seed(seq: np.random.SeedSequence) -> np.random.SeedSequence:
    """The seed of the objective's uniforms: the first child of ``seq``, ``seq`` left unchanged.

    Equal to ``SeedSequence(seq.entropy, spawn_key=seq.spawn_key).spawn(1)[0]``.

    Examples
    --------
    >>> seq = np.random.SeedSequence(7, spawn_key=(1, 2))
    >>> objective_seed(seq).spawn_key, seq.n_children_spawned
    ((1, 2, 0), 0)
    """
    return np.random.SeedSequence(seq.entropy, spawn_key=(*seq.spawn_key, 0),
                                  pool_size=seq.pool_size)


@dataclass(frozen=True, slots=True, eq=False)
class PlanResult:
    """The outcome of :func:`plan`: the best path found, its alpha, history and optimality gap.

    Attributes
    ----------
    path : PathResult
        The best path evaluated (if infeasible, up to its first collision).
    alpha : float
        The alpha that drew it.
    value : float
        Its objective score: the length if feasible, else ``penalty + (a + 2 - x)`` with ``x``
        the first colliding segment (see :class:`planning.PathObjective`).
    penalty : float
        Scores at or above it are infeasible.
    history : ndarray, shape (nfev,)
        ``history[k]``: the best score among the first ``k + 1`` evaluations.
    optimum : PathResult or None
        The exact shortest path of the family (None when not computed); for a route, the
        exact shortest path of each leg's family between the route's waypoints, joined.
    method : str
    nfev : int
    legs : tuple of Leg
        The legs of a route (empty for the paper's single path).
    references : mapping of str to float
        Reference lengths computed on request (``references=`` of :func:`plan`):
        ``"grid"``, the shortest 8-connected walk without corner cutting, and ``"any_angle"``,
        the shortest any-angle curve (``inf`` when the goal is unreachable).
    params : tuple of float
        The best parameter vector (``(alpha,)`` for the paper's encoding; the richer
        encodings' vectors otherwise, :data:`planning.ENCODINGS`).
    grid : GridMap or None
        The map planned on (set by :func:`plan`), so that the result draws itself:
        :meth:`draw`, and its picture in a notebook.
    start, goal : tuple of int or None
        The query's cells (set by :func:`plan`).

    Examples
    --------
    >>> from planning import benchmark_maps
    >>> res = plan(benchmark_maps()["map01"], method="derand", budget=200, rng=1)
    >>> res.feasible, res.nfev, res.history.shape
    (True, 200, (200,))
    >>> bool(0 <= res.gap < 0.05), round(res.length, 2) == round(res.path.length, 2)
    (True, True)
    >>> res
    PlanResult(map01, derand, 200 evaluations: feasible path of length 88.6700, gap 4.14% to the exact optimum)
    """

    path: PathResult
    alpha: float
    value: float
    penalty: float
    history: np.ndarray
    optimum: PathResult | None
    method: str
    nfev: int
    legs: tuple[Leg, ...] = ()
    references: Mapping[str, float] = field(default_factory=dict)
    params: tuple[float, ...] = ()
    cost: float = math.nan
    grid: Any = field(default=None, repr=False, compare=False)
    start: tuple[int, int] | None = field(default=None, repr=False, compare=False)
    goal: tuple[int, int] | None = field(default=None, repr=False, compare=False)

    def __repr__(self) -> str:
        where = f"{self.grid.name or 'map'}, " if self.grid is not None else ""
        head = f"PlanResult({where}{self.method}, {self.nfev} evaluations: "
        if not self.feasible:
            return f"{head}no collision-free path ({self.reason}))"
        gap = self.gap
        tail = "" if math.isnan(gap) else f", gap {max(gap, 0.0):.2%} to the exact optimum"
        legs = f", {len(self.legs)} legs" if self.legs else ""
        return f"{head}feasible path of length {self.length:.4f}{tail}{legs})"

    def draw(self, ax: Any = None, **options: Any) -> Any:
        """Draw the map, the query and the best path (:func:`planning.draw_map`), with the exact
        optimum dashed when it was computed; returns the axes.

        ``options`` go to :func:`planning.draw_map` (``color``, ``linewidth``, ``title``, ...).
        """
        if self.grid is None:
            msg = "this result does not know its map (it was not made by plan): draw_map(grid, result)"
            raise ValueError(msg)
        from planning.maps.drawing import draw_map

        title = options.pop("title", None)
        if title is None:
            title = repr(self)[len("PlanResult("):-1]
            title = title if len(title) <= 70 else title[:67] + "..."
        ax = draw_map(self.grid, self, ax, title=title, **options)
        if self.optimum is not None and self.optimum.feasible and self.optimum.polyline:
            xs, ys = zip(*self.optimum.polyline)
            ax.plot(xs, ys, color="0.35", linestyle=":", linewidth=1.2, zorder=2,
                    label="exact optimum")
        ax.title.set_fontsize(9)
        return ax

    def _repr_png_(self) -> bytes | None:
        """For Jupyter: the picture of :meth:`draw` (None when the map is unknown)."""
        if self.grid is None:
            return None
        import io

        from matplotlib.figure import Figure

        fig = Figure(figsize=(5.0, 5.0))
        self.draw(fig.add_subplot())
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=80, bbox_inches="tight")
        return buffer.getvalue()

    @property
    def feasible(self) -> bool:
        """Whether the best path is collision free."""
        return bool(self.path.feasible)

    @property
    def reason(self) -> str:
        """``"ok"``, or why no collision-free path was found (a bad start or goal, a collision)."""
        return self.path.reason

    @property
    def nodes(self) -> tuple[tuple[int, int], ...]:
        """The lattice points of the best path from start to goal, in map cells (its polyline)."""
        return self.path.polyline

    @property
    def length(self) -> float:
        """The best path's length, i.e. its score (``inf`` when it is not collision free).

        Equal to ``path.length`` up to rounding (the two sum the segments in another order).
        """
        return self.value if self.feasible else float("inf")

    @property
    def gap(self) -> float:
        """``length / optimum - 1``: ``inf`` if infeasible, ``nan`` without a feasible optimum.

        A zero-length optimum (start = goal) has gap 0 for a zero-length path, else ``inf``.
        """
        if self.optimum is None or not self.optimum.feasible:
            return float("nan")
        if self.optimum.length == 0:
            return 0.0 if self.length == 0 else float("inf")
        return self.length / self.optimum.length - 1.0

    def evaluations_to_feasible(self) -> int | None:
        """How many evaluations the run needed to find its first collision-free path (None: never).

        Examples
        --------
        >>> from planning import benchmark_maps
        >>> plan(benchmark_maps()["map02"], budget=100, rng=0).evaluations_to_feasible()
        4
        """
        hits = np.flatnonzero(self.history < self.penalty)
        return int(hits[0]) + 1 if hits.size else None


def _failed(method: str, goal: tuple[int, int], reason: str) -> PlanResult:
    """The result of a query refused before any evaluation (e.g. a blocked start)."""
    path = PathResult((), (), math.inf, False, reason, goal)
    return PlanResult(path, math.nan, math.inf, math.inf, np.empty(0), None, method, 0)


def plan(
    grid: GridMap,
    spec: PathSpec | None = None,
    *,
    method: str | None = None,
    budget: int | None = None,
    rng: Any = None,
    exact: bool | None = None,
    legs: Any = None,
    references: Sequence[str] = (),
    **options: Any,
) -> PlanResult:
    """Optimise alpha on ``grid`` with ``method`` and ``budget`` evaluations; return the best path.

    Runs :func:`planning.tuning.tune` (the wiring the study's runner shares) with one
    optimizer of one run: the same as ``minimize(PathObjective(grid, spec,
    rng=objective_seed(seq)), bounds, method=method, budget=budget, rng=seq, vectorized=True,
    preset=preset)`` with ``seq = as_seed_sequence(rng)``, plus the exact optimum for the gap.
    The result records the map and the query's cells (:attr:`PlanResult.grid`, ``start``,
    ``goal``), so that it draws itself.

    Parameters
    ----------
    grid : GridMap
    spec : PathSpec, optional
        What a path is (:class:`planning.PathSpec`): built once from ``spec`` and the path
        options given as keywords (``start``, ``goal``, ``side``, ``collision``,
        ``path_class``, ``random``, ``n_samples``, ``penalty``, ``offset``, ``encoding``),
        which override its fields, then passed down unchanged.
    start, goal : tuple of int, optional
        The query's cells ``(x, y)`` (y = 0 the bottom row unless ``origin="top"``, any
        relative position); default the map's own query (the paper's set-up: corner to
        corner). A cell outside the map or blocked is bad input
        (:class:`~planning.errors.InvalidCell`); an unreachable goal is an outcome
        (``feasible=False`` and a :attr:`PlanResult.reason`).
    method : str, optional
        A name of :data:`planning.OPTIMIZERS` (default ``"sade"``), or ``"descent"`` for the
        waypoint search of a ``cost`` (its default, :mod:`planning.search.cost_search`).
    budget : int, optional
        Objective evaluations: default 1000 (the paper's) for a single path, 50 for a route
        (whose first evaluation is its collision-free seed, see :mod:`planning.routes.route`).
    rng : int, SeedSequence, Generator or None, optional
        The seed (module docstring: how it is split between optimizer and objective).
    popsize : int, optional
        Population size (default 10, the paper's); a keyword of ``**options``.
    bounds : (float, float), optional
        The search box of alpha (default :data:`ALPHA_BOUNDS`); a keyword of ``**options``.
    preset : str or None, optional
        Optimizer preset (default ``"paper"``, the paper's settings); a keyword of
        ``**options``.
    collision, side, path_class, random, n_samples
        Options of :class:`planning.PathObjective` (defaults: the paper's set-up with the
        ``"segment"`` collision model); ``family`` is the deprecated old name of
        ``path_class``. A route of legs uses ``collision`` only: any other of these options,
        and ``penalty``, ``offset`` and ``encoding``, given with ``legs`` other than 1 raise
        :class:`~planning.errors.OptionNotApplicable` naming them.
    penalty, offset
        Options of :class:`planning.PathObjective` (defaults ``"progress"`` and 1).
    encoding : str, optional
        What the optimizer searches (:data:`planning.ENCODINGS`): ``"paper"`` (alpha in
        ``bounds``, default) or a richer parameter vector of the same sampler, searched in
        :meth:`planning.Encoding.bounds` (alphas in ``bounds``, knots in [0, 1]).
    exact : bool, optional
        Compute the exact optimum for :attr:`PlanResult.gap` (a few milliseconds on 50 x 50);
        for a route, that of each leg's family between the route's waypoints. Default: true
        for the paper's single path, false for a route (a reference on request).
    legs : None, 1, "any-angle", "auto", int or sequence of (int, int), optional
        ``1``: the paper's single path of the ``path_class`` on the ``side`` of the diagonal from
        start to goal, alpha tuned (default when neither ``start`` nor ``goal`` is given, so
        the paper's set-up is unchanged). ``"any-angle"`` (default when a start or goal is
        given and ``collision="segment"``): the any-angle backbone,
        :func:`planning.search.backbone.anyangle_path` (Lazy Theta* and a taut pass; straight free
        segments between cell centres, no optimizer run). ``"auto"`` (the default for the
        other collision models): a route of legs from the string-pulled coarse route, every leg's alpha, rotation and
        inner waypoints tuned (:mod:`planning.routes.route`); collision free whenever an
        8-connected walk reaches the goal. ``2, 3`` or ``4``: a *few-leg route*
        (:mod:`planning.routes.few`), at most that many legs joined at waypoints taken from
        the backbone (or off it when it zigzags more), every leg drawn through the reachable
        set of its rectangle (the feasibility-preserving sampler: it goes round the obstacles
        inside the rectangle), the legs' knots and the waypoints searched by ``method``;
        reported feasible only after an independent re-check, else ``feasible=False``. A
        larger number of legs (waypoints at equal steps along the walk), or the inner
        waypoints themselves, give a route of the paper's legs without a guarantee.
    waypoints : {"descent", "swarm"}, optional
        The waypoint search of a few-leg route (:mod:`planning.routes.few`, step 3; default
        ``"descent"``, which measured better in ``benchmarks/bench_few_legs.py``). A keyword
        of ``**options``.
    references : sequence of str, optional
        Reference lengths for :attr:`PlanResult.references`: ``"grid"``, the shortest
        8-connected walk without corner cutting (:func:`planning.shortest_grid_path`), and
        ``"any_angle"``, the shortest curve meeting no blocked cell
        (:func:`planning.search.anyangle.anyangle_reference`, a visibility graph; a lower bound of
        every path collision free under the ``"segment"`` model), and ``"centre"``, the
        shortest path through cell centres (:func:`planning.search.backbone.centre_optimum`, brute
        force, small maps only).
    origin : {"bottom", "top"}, optional
        Which row ``y = 0`` of ``start`` and ``goal`` is: ``"bottom"`` (default, the maps'
        convention) or ``"top"`` (Moving AI's files). Results are always in the maps'
        convention. A keyword of ``**options``.
    cost : {"length", "clearance", "turns"} or callable, optional
        What the returned route minimises (:mod:`planning.search.costs`; a callable takes the
        ``(n, 2)`` array of vertices). ``"length"`` (default): the backbone's path. Otherwise
        the backbone's path is bent by a waypoint search (``method``, default ``"descent"``;
        ``budget`` default 300), never ending worse than the backbone's path for that cost;
        :attr:`PlanResult.cost` holds the cost. Only with ``legs="any-angle"``. A keyword of
        ``**options``.
    progress : bool or None, optional
        Report the run's stages on stderr (:class:`catalan.progress.Stages`: the backbone or
        the waypoints, the search's evaluations out of ``budget``, the exact optimum, the
        references): ``None`` a bar on a terminal and otherwise a line every few seconds,
        ``True`` a bar, ``False`` (default) nothing. Inside an active ``Stages`` (as in
        ``catalan-plan solve``) the stages are reported there. A keyword of ``**options``.
    **options
        The path options above (``start``, ``goal``, ``side``, ...), ``popsize``, ``bounds``,
        ``preset``, ``origin`` and ``progress``, and the options of the optimizer (its class's
        ``all_defaults()``).

    Returns
    -------
    PlanResult

    Raises
    ------
    UnknownMethod, InvalidOption
        For an unknown method or a bad optimizer option.
    InvalidBounds
        For ``bounds`` that are not two numbers with ``0 <= low < high < inf``.
    PathOptionError
        For a bad objective option.
    OptionNotApplicable
        For a path option that the mode asked for does not use (a route's ``encoding``, ...).
    PlanTooMuchWork
        For ``legs=1``, when the estimated work is over :func:`catalan.get_work_limit`.

    Notes
    -----
    Each generation of ``popsize`` alphas is evaluated in one vectorised call, its uniforms
    drawn as one ``(a + 1, popsize)`` block (``vectorized=True``; drawing them point by point
    would give another stream). Cost: ``budget`` path samples, O(budget N) numpy work for an
    ``N x N`` map, plus the optimizer's bookkeeping, plus the exact optimum's O(N**3) when
    ``exact``. With ``legs=1`` the work is estimated from the query before anything runs
    (:func:`planning.lattice.work.plan_work`) and refused over :func:`catalan.get_work_limit`
    with :class:`~planning.errors.PlanTooMuchWork`: corner to corner, the default limit admits
    about N = 790 with the exact optimum, and 4096 x 4096 without it. Reference: V. Parque, "Learning
    Obstacle-Avoiding Lattice Paths using Swarm Heuristics: Exploring the Bijection to
    Ordered Trees" (the study's single run).

    Examples
    --------
    >>> from planning import benchmark_maps
    >>> res = plan(benchmark_maps()["map07"], method="pso", budget=300, rng=3)
    >>> res.method, res.feasible, res.path.nodes[0], res.path.polyline[-1]
    ('pso', True, (0, 0), (49, 49))
    >>> again = plan(benchmark_maps()["map07"], method="pso", budget=300, rng=3)
    >>> again.alpha == res.alpha and bool((again.history == res.history).all())
    True
    """
    cost = check_cost(options.pop("cost", "length"))
    origin = options.pop("origin", "bottom")
    waypoints = options.pop("waypoints", None)
    progress = options.pop("progress", False)
    if method == "descent" and cost == "length":
        msg = "method='descent' is the waypoint search of a cost; give cost='clearance', ..."
        raise PathOptionError(msg)
    local = cost != "length" and method in (None, "descent")
    cls = get_optimizer("sade" if method in (None, "descent") else method)
    if getattr(cls, "samples_paths", False):
        msg = (f"method {cls.name!r} is a study baseline that samples paths (no parameters "
               f"to optimise); use it in planning.Study")
        raise UnknownMethod(msg)
    path_options = {k: options.pop(k) for k in list(options) if k in _PATH_OPTIONS}
    given = [k for k, v in path_options.items() if v is not None and k not in ("start", "goal")]
    spec = PathSpec.of(spec, **path_options)
    popsize = options.pop("popsize", 10)
    preset = options.pop("preset", "paper")
    box = check_alpha_bounds(options.pop("bounds", ALPHA_BOUNDS))
    seq = as_seed_sequence(rng)
    if legs is None:
        if spec.start is None and spec.goal is None:
            legs = 1
        else:
            legs = "any-angle" if spec.collision == "segment" else "auto"
    paper = type(legs) is int and legs == 1
    if cost != "length" and legs != "any-angle":
        msg = (f"cost={cost!r} is searched around the any-angle backbone (legs='any-angle'); "
               f"got legs={legs!r}")
        raise PathOptionError(msg)
    if not paper:
        spec.check_applies(ROUTE_OPTIONS, "a route of legs",
                           given=["path_class" if k == "family" else k for k in given])
    if budget is None:
        budget = 1000 if paper else (300 if cost != "length" else 50)
    # every option is checked before the query, which may end the call early (issue 23)
    check_count("budget", budget, 1, PathOptionError, PathOptionTypeError)
    check_count("popsize", popsize, cls.min_popsize, PathOptionError, PathOptionTypeError)
    check_legs(legs, ("auto", "any-angle"))
    if waypoints is not None:
        if not (type(legs) is int and 2 <= legs <= MAX_FEW_LEGS):
            msg = (f"waypoints= is the waypoint search of a few-leg route (legs=2..{MAX_FEW_LEGS}); "
                   f"got legs={legs!r}")
            raise PathOptionError(msg)
        check_waypoint_search(waypoints)
    else:
        waypoints = WAYPOINT_SEARCHES[0]
    reserved = sorted(set(options) & {"x0", "args", "bounds", "callback", "options", "seed",
                                      "vectorized", "fun", "tol"})
    if reserved:  # minimize's own arguments: plan sets them, they are not method options
        msg = f"{reserved[0]!r} is not an option of plan (plan chooses it for minimize)"
        raise PathOptionError(msg)
    # the method's options and preset, checked by building the optimizer once (cheap: no
    # evaluation) on the alpha box, so a bad one is refused even when the query ends early
    if method == "descent" and options:
        msg = f"method='descent' takes no method options; got {sorted(options)[0]!r}"
        raise PathOptionError(msg)
    _check_method_options(cls, box, popsize, preset, options)
    if exact is None:
        exact = paper
    wanted = _check_references(references)
    start, goal, _ = check_query(grid, spec.start, spec.goal, origin=origin)
    spec = spec.replace(start=start, goal=goal)
    run = {"budget": budget, "popsize": popsize, "seq": seq, "preset": preset, "box": box,
           "exact": exact, "references": wanted, "options": options}
    if paper:  # the paper's sampler: its work, and the exact optimum's, bounded before it starts
        units = plan_work(grid.blocked.shape, start, goal, budget=budget * spec.n_samples,
                          exact=exact, encoding=spec.encoding)
        optimum = " and the exact optimum (exact=False skips it)" if exact else ""
        check_planning_work(units, f"plan(legs=1) on a {grid.width:,} x {grid.height:,} map "
                                   f"from {start} to {goal} with budget={budget:,}{optimum}")
    own = progress is not False and active_stages() is None  # False: no stages (no cost)
    with Stages("plan", enabled=progress) if own else nullcontext():
        if isinstance(legs, str) and legs == "any-angle":
            search = None if cost == "length" else ("descent" if local else cls.name)
            result = _plan_backbone(grid, spec, exact=exact, references=wanted, cost=cost,
                                    search=search, budget=budget, seq=seq)
        elif not paper and type(legs) is int and legs <= MAX_FEW_LEGS:
            result = _plan_few(grid, spec, legs, cls, {**run, "waypoints": waypoints})
        elif not paper:
            result = _plan_route(grid, spec, legs, cls, run)
        else:
            result = _plan_path(grid, spec, cls, run)
    return replace(result, grid=grid, start=start, goal=goal)  # the result draws itself


def _check_method_options(cls: Any, box: tuple[float, float], popsize: int, preset: Any,
                          options: Mapping[str, Any]) -> None:
    """Check ``cls``'s options and preset at class level (:meth:`~planning.Optimizer.check_options`:
    no optimizer is built, no generator drawn), so a bad one raises even when the query ends
    before any search. A subclass with a constructor of its own is built once on the alpha box
    instead: its constructor may check more."""
    if cls.__init__ is Optimizer.__init__:
        cls.check_options(popsize=popsize, preset=preset, **options)
    else:
        cls([box], popsize=popsize, rng=0, preset=preset, **options)


def _plan_path(grid: GridMap, spec: PathSpec, cls: Any, run: Mapping[str, Any]) -> PlanResult:
    """:func:`plan` for the paper's single path: :func:`planning.tuning.tune` with one run.

    ``run``: the call's budget, popsize, seed sequence, preset, alpha box, exact flag,
    references and optimizer options (``spec`` has the query's cells)."""
    seq = run["seq"]
    stage("search", total=run["budget"], unit="evaluations")
    tuning = tune(grid, spec, [Tuner(cls, seq, (objective_seed(seq),), options=run["options"])],
                  box=run["box"], budget=run["budget"], popsize=run["popsize"],
                  preset=run["preset"])
    objective, (res,) = tuning.objective, tuning.results(0)
    best = objective.best_path(0)
    if best is None:  # pragma: no cover - a run evaluates at least once
        msg = "no evaluation was made"
        raise RuntimeError(msg)
    if run["exact"]:
        stage("exact optimum")
    optimum = optimal_path(grid, spec) if run["exact"] else None
    refs = _references(grid, spec.start, spec.goal, run["references"])
    return PlanResult(best, float(objective.best_alpha[0]), float(res.fun), objective.penalty,
                      res.history, optimum, cls.name, int(res.nfev), references=refs,
                      params=tuple(float(v) for v in objective.best_x[0]))


REFERENCES = ("grid", "any_angle", "centre")


def _references(grid: GridMap, start: tuple[int, int], goal: tuple[int, int],
                wanted: Sequence[str], walk: Sequence[tuple[int, int]] | None = None,
                ) -> dict[str, float]:
    """The reference lengths named in ``wanted`` (``walk``: a shortest grid walk, if known)."""
    refs: dict[str, float] = {}
    if wanted:
        stage("references")
    if "grid" in wanted:
        refs["grid"] = (shortest_grid_path(grid, start=start, goal=goal).length if walk is None
                        else float(sum(math.dist(p, q) for p, q in pairwise(walk))))
    if "any_angle" in wanted:
        refs["any_angle"] = anyangle_reference(grid, start=start, goal=goal).length
    if "centre" in wanted:
        refs["centre"] = centre_optimum(grid, start=start, goal=goal).length
    return refs


def _plan_backbone(grid: GridMap, spec: PathSpec, *, exact: bool, references: Sequence[str],
                   cost: Any = "length", search: str | None = None, budget: int = 0,
                   seq: np.random.SeedSequence | None = None) -> PlanResult:
    """:func:`plan` with ``legs="any-angle"``: the backbone's path (:mod:`planning.search.backbone`).

    ``spec`` holds the checked query (its ``start`` and ``goal`` are set) and the collision model.
    """
    start, goal, collision = spec.start, spec.goal, spec.collision
    if collision != "segment":
        msg = (f"legs='any-angle' plans under the 'segment' collision model; got collision="
               f"{collision!r} (use legs='auto' for a route of lattice legs under it)")
        raise PathOptionError(msg)
    stage("backbone")
    found = anyangle_path(grid, start=start, goal=goal)
    refs = _references(grid, start, goal, references)
    reason = "ok" if found.feasible else f"no path: {found.reason}"
    points, length, nfev, method = found.points, found.length, 0, "backbone"
    value = path_cost(grid, points, cost) if found.feasible else math.inf
    if search is not None and found.feasible and len(points) > 1:
        stage("search", total=budget, unit="evaluations")
        best, value, nfev = improve_path(grid, points, cost, method=search, budget=budget,
                                         rng=seq)
        points = tuple(map(tuple, best.tolist()))
        length = float(sum(math.dist(p, q) for p, q in pairwise(points)))
        method = f"backbone+{search}"
    path = PathResult((), points, length, found.feasible, reason, goal)
    optimum = None
    if exact:
        stage("exact optimum")
        best = centre_optimum(grid, start=start, goal=goal)
        optimum = PathResult((), best.points, best.length, best.feasible,
                             "ok" if best.feasible else f"no path: {best.reason}", goal)
    return PlanResult(path, math.nan, length, math.inf, np.array([length]), optimum, method,
                      nfev, references=refs, cost=value)


def _check_references(references: Any) -> tuple[str, ...]:
    if isinstance(references, str):
        references = (references,)
    names = tuple(references)
    for name in names:
        if name not in REFERENCES:
            msg = (f"unknown reference {name!r}; choose among "
                   f"{', '.join(repr(r) for r in REFERENCES)}")
            raise PathOptionError(msg)
    return names


def _join(pieces: Sequence[Sequence[tuple[int, int]]]) -> tuple[tuple[int, int], ...]:
    """The polylines ``pieces`` joined end to start (the shared waypoints once)."""
    out: list[tuple[int, int]] = []
    for nodes in pieces:
        out.extend(nodes if not out else nodes[1:])
    return tuple(out)


def _plan_route(grid: GridMap, spec: PathSpec, legs: Any, cls: Any,
                run: Mapping[str, Any]) -> PlanResult:
    """:func:`plan` for a route of legs (:mod:`planning.routes.route`); ``spec`` has its cells.

    ``run``: the budget, popsize, seed sequence, preset, exact flag, references and optimizer
    options of the call."""
    start, goal, collision = spec.start, spec.goal, spec.collision
    budget, popsize, seq, preset = run["budget"], run["popsize"], run["seq"], run["preset"]
    exact, references, options = run["exact"], run["references"], run["options"]
    stage("waypoints")
    waypoints, walk, reason = route_waypoints(grid, start, goal, legs, collision)
    if waypoints is None:
        refs = {name: math.inf for name in references}
        failed = _failed(cls.name, goal, f"no path: {reason}")
        return PlanResult(failed.path, math.nan, math.inf, math.inf, np.empty(0), None,
                          cls.name, 0, references=refs)
    refs = _references(grid, start, goal, references, walk)
    if start == goal:
        leg = Leg(start, goal, (0,))
        path = PathResult((), (start,), 0.0, True, "ok", goal)
        return PlanResult(path, math.nan, 0.0, 1.0, np.zeros(1), path if exact else None,
                          cls.name, 1, (leg,), refs)
    stage("search", total=budget, unit="evaluations")
    objective = RouteObjective(grid, waypoints, PathSpec(collision=collision),
                               rng=objective_seed(seq))
    history = objective(objective.seed[None, :])
    if budget > 1:
        res = minimize(objective, objective.bounds, method=cls, budget=budget - 1,
                       popsize=popsize, rng=seq, vectorized=True, preset=preset, **options)
        history = np.minimum.accumulate(np.concatenate([history, res.history]))
    best = objective.best_legs
    if exact:
        stage("exact optimum")
    feasible = objective.best_value < objective.penalty
    value = objective.best_value
    why = "ok" if feasible else (f"collides: {int(value - objective.penalty)} colliding "
                                 f"segments or blocked waypoints")
    path = PathResult((), _join([leg.nodes for leg in best]),
                      float(sum(leg.length for leg in best)), feasible, why, goal)
    optimum = _legs_optimum(grid, best, collision, goal) if exact else None
    return PlanResult(path, math.nan, value, objective.penalty, history, optimum, cls.name,
                      int(history.size), best, refs)


def _legs_optimum(grid: GridMap, legs: Sequence[Leg], collision: str,
                  goal: tuple[int, int]) -> PathResult:
    """The exact optimum of each leg's monotone class between the route's waypoints, joined."""
    parts = [optimal_path(grid, side=leg.side, path_class="monotone", collision=collision,
                          start=leg.start, goal=leg.goal) for leg in legs]
    ok = all(p.feasible for p in parts)
    return PathResult((), _join([p.polyline for p in parts]) if ok else (),
                      float(sum(p.length for p in parts)) if ok else math.inf, ok,
                      "ok" if ok else next(p.reason for p in parts if not p.feasible), goal)


def _plan_few(grid: GridMap, spec: PathSpec, legs: int, cls: Any,
              run: Mapping[str, Any]) -> PlanResult:
    """:func:`plan` for a few-leg route (:mod:`planning.routes.few`); ``spec`` has its cells.

    ``run``: as for :func:`_plan_route`, plus the waypoint search."""
    start, goal, collision = spec.start, spec.goal, spec.collision
    refs = _references(grid, start, goal, run["references"])
    route = few_leg_route(grid, start, goal, legs, collision=collision,
                          waypoints=run["waypoints"], method=cls, budget=run["budget"],
                          popsize=run["popsize"], rng=run["seq"], preset=run["preset"],
                          **run["options"])
    penalty = float(len(route.legs) * (grid.width + grid.height) * 2 + 1)
    if not route.feasible:
        failed = _failed(cls.name, goal, route.reason if route.reason.startswith("no path")
                         else f"no route: {route.reason}")
        return PlanResult(failed.path, math.nan, math.inf, penalty, route.history, None,
                          cls.name, int(route.history.size), route.legs, refs)
    path = PathResult((), route.nodes, route.length, True, "ok", goal)
    if run["exact"]:
        stage("exact optimum")
    optimum = _legs_optimum(grid, route.legs, collision, goal) if run["exact"] else None
    return PlanResult(path, math.nan, route.length, penalty, route.history, optimum, cls.name,
                      int(route.history.size), route.legs, refs)
