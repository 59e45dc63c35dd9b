"""The one-dimensional objective f(alpha) the optimizers minimise: the length of a sampled path.

Each evaluation draws path(s) with :func:`planning.sample_paths`'s machinery for the given alpha
and scores them (:func:`path_scores`): a feasible path scores its length; an infeasible one
scores ``penalty + (a + 2 - x)`` where ``x`` is its first colliding segment and
``penalty = a + b + 1`` (:func:`penalty_of`) exceeds every feasible length (a path of ``a``
unit columns and total climb ``b`` is at most ``a + b`` long). So every infeasible path is
worse than every feasible one, and better the further it got. With ``n_samples > 1`` the score
is the best of ``n_samples`` paths.

**Penalties** (``penalty=``, :data:`PENALTIES`; the paper does not say how a colliding path
scores). ``"progress"`` (the default) is the score above, which rewards colliding late.
``"flat"`` scores every colliding path the same, ``penalty + a + 1`` (the ``"progress"``
score of a path colliding at its first segment, so both penalties agree on the worst case and
every score ``>= penalty`` is still infeasible): the landscape is then flat outside the
collision-free alphas and gives the optimizers no direction.

**Sampler options.** ``offset=`` chooses the reading of the sampler's index (1: Algorithm 1,
``(x-1)/(a+1)``, the default; 0: equation 13, ``x/(a+1)``; :mod:`catalan.samplers.biased`),
and ``encoding=`` what a candidate is (:data:`planning.ENCODINGS`: one alpha, the default,
or a richer parameter vector of the same sampler, :mod:`planning.lattice.encodings`).

One engine, :class:`BatchObjective`, evaluates ``K`` independent *slots* (one per optimizer
run of a study) in one vectorised call; :class:`PathObjective`, the objective of a single run,
is its one-slot case.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from catalan.progress import advance
from catalan.samplers.biased import check_alpha, factor_table
from planning.errors import PathOptionError
from planning.lattice.encodings import Encoding
from planning.lattice.frame import Frame
from planning.lattice.reachable import check_climbs, lambdas_of, reachable_table
from planning.lattice.sampler import PathResult, cached_frame, sample_and_check
from planning.lattice.spec import PENALTIES, RANDOM_MODES, PathSpec

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from planning.maps.grid import GridMap

__all__ = ["PENALTIES", "RANDOM_MODES", "BatchObjective", "OneRun", "PathObjective", "ScoreBoard",
           "path_scores", "penalised", "penalty_above", "penalty_of"]

# RANDOM_MODES and PENALTIES are defined with the specification (planning.lattice.spec).


def penalty_of(frame: Frame) -> float:
    """The penalty ``a + b + 1`` of ``frame``: above every feasible length, below every infeasible score.

    Examples
    --------
    >>> from planning import Frame, GridMap
    >>> penalty_of(Frame.of(GridMap.from_array(np.zeros((3, 5), dtype=bool))))
    7.0
    """
    return penalty_above(frame.a + frame.b)


def penalty_above(longest: float) -> float:
    """The penalty of an objective whose feasible lengths are at most ``longest``: ``longest + 1``.

    A path of ``a`` unit columns and total climb ``b`` is at most ``a + b`` long
    (:func:`penalty_of`); a route of ``k`` legs on a ``W x H`` map at most ``k (W + H)``.

    >>> penalty_above(10)
    11.0
    """
    return float(longest + 1)


def penalised(lengths: np.ndarray, excess: np.ndarray, penalty: float) -> np.ndarray:
    """The score of every objective: ``lengths`` where ``excess == 0``, else ``penalty + excess``.

    ``excess`` (integers, 0 for a collision-free candidate, else at least 1) says how far a
    colliding candidate is from being free: for a path :func:`path_scores`' penalty term, for
    a route its colliding segments (:class:`planning.RouteObjective`). Every colliding
    candidate thus scores above every free one.

    >>> penalised(np.array([2.5, 9.0]), np.array([0, 3]), 7.0).tolist()
    [2.5, 10.0]
    """
    return np.where(excess == 0, lengths, penalty + excess)


def path_scores(frame: Frame, first: np.ndarray, lengths: np.ndarray,
                penalty: str = "progress") -> np.ndarray:
    """The objective's score per path: its length if feasible, else the penalised score.

    ``first`` is the 1-based first colliding segment (``-1``: feasible), as in
    :attr:`planning.PathBatch.first_collision`. A colliding path scores
    ``penalty_of(frame) + (a + 2 - first)`` under ``"progress"`` and
    ``penalty_of(frame) + a + 1`` under ``"flat"`` (module docstring; :func:`penalised`).
    Reference: V. Parque, "Learning Obstacle-Avoiding Lattice Paths using Swarm Heuristics"
    (the penalised path length; both penalty terms are ours: the paper does not say how
    colliding paths score).

    Examples
    --------
    >>> from planning import Frame, GridMap
    >>> frame = Frame.of(GridMap.from_array(np.zeros((3, 3), dtype=bool)))
    >>> path_scores(frame, np.array([-1, 1, 3]), np.array([2.8, 0.0, 2.0])).tolist()
    [2.8, 8.0, 6.0]
    >>> path_scores(frame, np.array([-1, 1, 3]), np.array([2.8, 0.0, 2.0]), "flat").tolist()
    [2.8, 8.0, 8.0]
    """
    term = frame.a + 1 if penalty == "flat" else frame.a + 2 - first
    return penalised(lengths, np.where(first < 0, 0, term), penalty_of(frame))


class ScoreBoard:
    """The evaluations and each slot's best so far: the book-keeping every objective shares.

    :class:`BatchObjective` (paths) and :class:`planning.RouteObjective` (routes) score their
    candidates with :func:`penalised` and keep their bests here; a *slot* is one optimizer
    run.

    Parameters
    ----------
    penalty : float
        Scores at or above it are infeasible (:func:`penalty_above`).
    slots : int
    dim : int
        The dimension of a candidate.

    Attributes
    ----------
    penalty : float
    n_evaluations : ndarray of int, shape (slots,)
        Candidates evaluated so far per slot.
    best_value : ndarray, shape (slots,)
        Each slot's best score (``inf`` before any evaluation).
    best_x : ndarray, shape (slots, dim)
        The candidate that scored it (NaN before any).

    Examples
    --------
    >>> board = ScoreBoard(7.0, slots=2, dim=1)
    >>> board.record(np.array([2, 1]), np.array([9.0, 3.0, 8.0]), np.array([[0.1], [0.2], [0.3]]))
    [(0, 1), (1, 2)]
    >>> board.best_value.tolist(), board.best_x[:, 0].tolist(), board.n_evaluations.tolist()
    ([3.0, 8.0], [0.2, 0.3], [2, 1])
    """

    def __init__(self, penalty: float, slots: int, dim: int) -> None:
        self.penalty = float(penalty)
        self.n_evaluations = np.zeros(slots, dtype=np.int64)
        self.best_value = np.full(slots, np.inf)
        self.best_x = np.full((slots, dim), np.nan)

    def record(self, sizes: np.ndarray, scores: np.ndarray, xs: np.ndarray,
               per: int = 1) -> list[tuple[int, int]]:
        """Count ``sizes[k]`` candidates of each slot and keep each slot's best (strictly better
        only, the first minimum).

        ``scores`` holds ``per`` consecutive scores per candidate (the paths of one candidate),
        slot after slot; ``xs[j]`` is the candidate of score ``j``. Returns ``(slot, j)`` for
        every slot whose best improved, ``j`` the index of its new best score.
        """
        self.n_evaluations += sizes
        advance(int(sizes.sum()))  # the evaluations of a reported stage (catalan.progress)
        widths = sizes * per
        live = np.flatnonzero(widths > 0)
        if live.size == 0:
            return []
        starts = np.concatenate([[0], np.cumsum(widths)[:-1]])[live]
        minima = np.minimum.reduceat(scores, starts)
        out = []
        for i in np.flatnonzero(minima < self.best_value[live]):
            k, lo = int(live[i]), int(starts[i])
            j = lo + int(np.argmin(scores[lo:lo + widths[k]]))
            self.best_value[k] = scores[j]
            self.best_x[k] = xs[j]
            out.append((k, j))
        return out


def _path_major(gen: np.random.Generator, rows: int, paths: int,
                out: np.ndarray | None = None) -> np.ndarray:
    """Uniforms ``(rows, paths)`` drawn path by path: path ``j`` gets the ``rows`` consecutive
    numbers ``j * rows, ..., (j + 1) * rows - 1`` of the stream.

    So the numbers a path gets do not depend on how many paths are drawn in the same call:
    drawing ``p + q`` paths at once gives the same columns as drawing ``p`` and then ``q``.
    Returned C-contiguous (the sampler reads it row by row), or written into ``out`` (shape
    ``(rows, paths)``, e.g. a slice of a larger block) and ``out`` returned.
    """
    block = gen.random((paths, rows)).T
    if out is None:
        return np.ascontiguousarray(block)
    out[...] = block
    return out


class BatchObjective:
    """``K`` independent objective slots evaluated in one batch: the engine of the objective.

    Slot ``k`` is exactly what a separate :class:`PathObjective` with ``rng=rngs[k]`` is: it
    draws the uniforms of its ``m`` alphas from its own generator path by path, ``rows``
    consecutive numbers per path in the order of the alphas (``"fresh"``), or reuses its one
    common block, drawn once in the same layout (``"common"``), and keeps its own best path.
    All blocks are sampled and collision-checked in one call of the machinery of
    :func:`planning.sample_paths`; every path's climbs depend only on its own alpha and
    uniforms, so the scores equal those of separate objectives bit for bit.

    Parameters
    ----------
    grid : GridMap
    rngs : sequence of SeedSequence, Generator, int or None
        One per slot: the slot's generator is ``default_rng(rngs[k])``.
    spec : PathSpec, optional
        What a path is (:class:`planning.PathSpec`); default the paper's set-up.
    **options
        Options of :class:`~planning.PathSpec` (side, collision, path_class, random,
        n_samples, start, goal, penalty, offset, encoding), overriding ``spec``'s.

    Attributes
    ----------
    frame : Frame
    rows : int
        Uniforms per path (:attr:`Frame.uniforms_per_path`).
    penalty : float
        :func:`penalty_of` the frame.
    n_evaluations : ndarray of int, shape (K,)
        Alphas evaluated so far per slot.
    best_value, best_alpha : ndarray, shape (K,)
        Each slot's best score and the alpha that drew it (``inf`` and ``nan`` before any);
        with a richer encoding ``best_alpha`` is the first parameter.
    best_x : ndarray, shape (K, D)
        Each slot's best parameter vector (``D`` = the encoding's dimension).
    best_first : ndarray of int, shape (K,)
        First colliding segment of each slot's best path (-1: feasible).
    best_climbs : list of ndarray or None
        The climbs of each slot's best path (``-1`` after a collision).

    Notes
    -----
    Slot ``k`` draws its chunk path by path (``rows`` consecutive uniforms per path, in alpha
    order), so its scores equal those of a separate objective evaluating the same alphas, in
    one batch or one at a time. Cost per call: one vectorised sample-and-check over all paths,
    O(total paths x N), plus one generator call per slot.

    Examples
    --------
    >>> from planning import GridMap, PathObjective
    >>> grid = GridMap.from_array(np.zeros((12, 12), dtype=bool))
    >>> seeds = np.random.SeedSequence(3).spawn(2)
    >>> batch = BatchObjective(grid, seeds)
    >>> alphas = [np.array([0.5, 2.0]), np.array([1.0, 5.0, 9.0])]
    >>> scores = batch.evaluate(alphas)
    >>> single = PathObjective(grid, rng=seeds[1]).evaluate(alphas[1])
    >>> bool(np.array_equal(scores[1], single))
    True
    """

    def __init__(self, grid: GridMap, rngs: Sequence[Any], spec: PathSpec | None = None,
                 **options: Any) -> None:
        spec = self.spec = PathSpec.of(spec, **options)
        self.collision = spec.collision
        self.penalty_mode = spec.penalty
        self.offset = spec.offset
        self.encoding = spec.encoder
        self.random = spec.random
        self.frame = cached_frame(grid, spec.side, spec.path_class, spec.start, spec.goal)
        self.n_samples = spec.n_samples
        self.rows = self.frame.uniforms_per_path
        self.gens = [np.random.default_rng(r) for r in rngs]
        self.common = ([_path_major(g, self.rows, self.n_samples) for g in self.gens]
                       if self.random == "common" else None)
        k = len(self.gens)
        self.board = ScoreBoard(penalty_of(self.frame), k, self.encoding.dim)
        self.best_first = np.full(k, -1, dtype=np.int64)
        self.best_climbs: list[np.ndarray | None] = [None] * k

    # The scores' book-keeping, read from the board (the same arrays).
    penalty = property(lambda self: self.board.penalty)
    n_evaluations = property(lambda self: self.board.n_evaluations)
    best_value = property(lambda self: self.board.best_value)
    best_x = property(lambda self: self.board.best_x)

    @property
    def size(self) -> int:
        """Number of slots ``K``."""
        return len(self.gens)

    @property
    def best_alpha(self) -> np.ndarray:
        """Each slot's best alpha (the first parameter of :attr:`best_x`)."""
        return self.best_x[:, 0]

    def evaluate(self, alphas: Sequence[ArrayLike]) -> list[np.ndarray]:
        """Scores of ``alphas[k]`` (a 1-D array, possibly empty) for every slot ``k``.

        Raises
        ------
        ValueError
            For a bad alpha (naming its slot) or not one array per slot.
        """
        if self.encoding.dim > 1:
            return self._evaluate_vectors(alphas)
        try:
            parts = [np.ravel(a) for a in alphas]
            if any(p.dtype.kind not in "fiu" for p in parts):
                raise TypeError
        except (TypeError, ValueError):  # not plain numbers: check_alpha says what is wrong
            parts = [check_alpha(a).ravel() for a in alphas]
        if len(parts) != self.size:
            msg = f"expected {self.size} arrays of alphas (one per slot), got {len(parts)}"
            raise ValueError(msg)
        if sum(p.size for p in parts) == 0:
            return [np.empty(0) for _ in parts]
        alpha_all = np.concatenate(parts)
        try:
            alpha_all = check_alpha(alpha_all)  # once for all slots, before any draw
        except ValueError:
            for k, part in enumerate(parts):  # name the slot of the bad alpha
                check_alpha(part, f"alpha of slot {k}")
            raise
        return self._evaluate_checked(parts, alpha_all)

    def _evaluate_vectors(self, xs: Sequence[ArrayLike]) -> list[np.ndarray]:
        """:meth:`evaluate` for an encoding of dimension ``D > 1``: ``xs[k]`` is ``(m_k, D)``."""
        d = self.encoding.dim
        arrs = [np.asarray(x, dtype=np.float64) for x in xs]
        arrs = [arr.reshape(0, d) if arr.size == 0 else arr for arr in arrs]
        if (len(arrs) == self.size and type(self.encoding).check is Encoding.check
                and all(arr.ndim == 2 and arr.shape[1] == d for arr in arrs)):
            joined = np.concatenate(arrs) if arrs else np.empty((0, d))
            try:  # every slot's vectors checked in one call (the built-in check is row-wise)
                joined = self.encoding.check(joined)
            except PathOptionError:
                pass  # the loop below names the slot
            else:
                return self._evaluate_checked(arrs, joined)
        parts = []
        for k, arr in enumerate(arrs):
            try:
                parts.append(self.encoding.check(arr))
            except PathOptionError as exc:
                msg = f"slot {k}: {exc}"
                raise PathOptionError(msg) from None
        if len(parts) != self.size:
            msg = f"expected {self.size} arrays of parameters (one per slot), got {len(parts)}"
            raise ValueError(msg)
        return self._evaluate_checked(parts, np.concatenate(parts) if parts else
                                      np.empty((0, d)))

    def _evaluate_checked(self, parts: list[np.ndarray],
                          alpha_all: np.ndarray) -> list[np.ndarray]:
        """:meth:`evaluate` for candidates already checked: ``parts`` per slot, joined in
        ``alpha_all`` (alphas ``(m,)`` for the paper's encoding, else vectors ``(m, D)``)."""
        ns = self.n_samples
        sizes = np.array([p.shape[0] for p in parts], dtype=np.int64)
        total = int(sizes.sum())
        if total == 0:
            return [np.empty(0) for _ in parts]
        r = np.empty((self.rows, total * ns))
        col = 0
        for k, m in enumerate(sizes):
            if m == 0 or not self.encoding.uses_uniforms:  # a deterministic decoder reads none
                continue
            width = int(m) * ns
            if self.common is not None:
                r[:, col:col + width] = np.tile(self.common[k], (1, int(m)))
            else:  # path by path, straight into the slot's columns
                _path_major(self.gens[k], self.rows, width, out=r[:, col:col + width])
            col += width
        per_path = np.repeat(alpha_all, ns, axis=0)
        climbs, checker = self._sample(per_path, r)
        scores = path_scores(self.frame, checker.first, checker.length, self.penalty_mode)
        best = scores.reshape(total, ns).min(axis=1)
        for k, j in self.board.record(sizes, scores, per_path, ns):
            self.best_first[k] = checker.first[j]
            self.best_climbs[k] = climbs[:, j].astype(np.int64)
        return np.split(best, np.cumsum(sizes)[:-1])

    def _sample(self, per_path: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, Any]:
        """Sample and check the paths of the candidates ``per_path`` (one per path) from ``r``."""
        if self.encoding.reachable:
            return self._sample_reachable(per_path, r)
        if self.encoding.kind == "alpha":
            alphas = per_path if per_path.ndim == 1 else per_path[:, 0]
            return sample_and_check(self.frame, alphas, r, self.collision, stop=True,
                                    offset=self.offset)
        n = self.frame.n_entries
        values, table, index = self.encoding.lambdas(per_path, r, n, offset=self.offset)
        if self.encoding.sets_uniforms:  # the optimised numbers replace the uniforms
            r[:n] = values
        return sample_and_check(self.frame, np.zeros(per_path.shape[0]), r, self.collision,
                                stop=True, factors=(table, index))

    def _sample_reachable(self, per_path: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, Any]:
        """:meth:`_sample` for a feasibility-preserving encoding (:mod:`planning.lattice.reachable`).

        The climbs are decoded through the reachable table and checked independently; as with
        the other encodings a colliding path (only on a map without a feasible path) keeps
        ``-1`` from its first colliding climb on.
        """
        n = self.frame.n_entries
        table = reachable_table(self.frame, self.collision)
        if self.encoding.kind == "alpha":
            alphas = per_path if per_path.ndim == 1 else per_path[:, 0]
            climbs = table.climbs(lambdas_of(r[:n], factor_table(n, n, alphas, self.offset)))
        else:  # knots: target heights, the share of the room above the class's lowest height
            low = self.frame.min_heights()[1:].astype(np.float64)[:, None]
            share = self.encoding.targets(per_path, n)[1:]
            climbs = table.follow(low + share * (self.frame.b - low))
            if self.encoding.width:
                climbs = table.tighten(climbs, self.encoding.width)
        first, length, count = check_climbs(self.frame, climbs, self.collision)
        bad = np.flatnonzero(first > 0)
        if bad.size:
            rows = np.arange(n)[:, None]
            climbs[:, bad] = np.where(rows >= first[bad][None, :] - 1, -1, climbs[:, bad])
        return climbs, _Checked(first, length, count)

    def best_path(self, k: int = 0) -> PathResult | None:
        """Slot ``k``'s best path so far (up to its first collision), None before any evaluation."""
        climbs = self.best_climbs[k]
        if climbs is None:
            return None
        return PathResult.from_climbs(self.frame, climbs, int(self.best_first[k]))

    def common_path(self, alpha: float, k: int = 0) -> PathResult:
        """The best of slot ``k``'s ``n_samples`` common-stream paths for ``alpha``.

        Rebuilds exactly the path an evaluation scored; not counted as an evaluation.

        Raises
        ------
        PathOptionError
            With ``random="fresh"`` (its paths are not reproducible one by one).
        """
        if self.common is None:
            msg = "path(alpha) needs random='common'; with 'fresh' use best_path"
            raise PathOptionError(msg)
        if self.encoding.dim > 1:
            x = self.encoding.check(np.asarray(alpha, dtype=float).reshape(1, -1))
            per_path = np.repeat(x, self.n_samples, axis=0)
        else:
            per_path = np.full(self.n_samples, float(check_alpha(alpha)))
        climbs, checker = self._sample(per_path, self.common[k].copy())
        j = int(np.argmin(path_scores(self.frame, checker.first, checker.length,
                                      self.penalty_mode)))
        return PathResult.from_climbs(self.frame, climbs[:, j], int(checker.first[j]))


class _Checked:
    """The outcome of a reachable draw, read like the sampler's checker."""

    def __init__(self, first: np.ndarray, length: np.ndarray, count: np.ndarray) -> None:
        self.first, self.length, self.count = first, length, count


class OneRun:
    """The score book-keeping of an objective of one run, read from slot 0 of its ``board``.

    :class:`PathObjective` and :class:`planning.RouteObjective` expose their
    :class:`ScoreBoard` this way.
    """

    board: ScoreBoard

    @property
    def penalty(self) -> float:
        """Scores at or above it are infeasible."""
        return self.board.penalty

    @property
    def n_evaluations(self) -> int:
        """Number of candidates evaluated so far."""
        return int(self.board.n_evaluations[0])

    @property
    def best_value(self) -> float:
        """The best score so far (``inf`` before any evaluation)."""
        return float(self.board.best_value[0])

    @property
    def best_x(self) -> np.ndarray:
        """The best candidate so far (``(D,)``; NaN before any evaluation)."""
        return self.board.best_x[0].copy()


class PathObjective(OneRun):
    """Callable ``f(alpha) -> float``: the score of the path(s) Parque's sampler draws for alpha.

    Parameters
    ----------
    grid : GridMap
    spec : PathSpec, optional
        What a path is (:class:`planning.PathSpec`); the options below, given as keywords,
        override its fields (default: the paper's set-up).
    side, collision, path_class, start, goal
        As in :func:`planning.sample_paths` (defaults ``"above"``, ``"segment"``,
        ``"diagonal"``, the grid's cells).
    random : {"fresh", "common"}, optional
        ``"fresh"`` (the paper): every evaluation draws new uniforms from the generator made
        from ``rng``, so repeated evaluations of one alpha differ. ``"common"``: common random
        numbers, one fixed stream drawn once from ``rng`` and reused by every evaluation, so
        ``f`` is a deterministic (piecewise constant) function of alpha. Both are reproducible
        from the seed.
    rng : numpy.random.Generator or int or None, optional
        Passed to :func:`numpy.random.default_rng`.
    n_samples : int, optional
        Paths per evaluation; the score is their best (default 1, the paper).
    penalty : {"progress", "flat"}, optional
        How a colliding path scores (module docstring); default ``"progress"``.
    offset : {1, 0}, optional
        The reading of the sampler's index (module docstring); default 1.
    encoding : str, optional
        A name of :data:`planning.ENCODINGS` (default ``"paper"``, one alpha). With a richer
        encoding ``f`` takes parameter vectors of its dimension ``D``: ``(D,)`` gives a
        float, ``(S, D)`` gives ``(S,)``.

    Attributes
    ----------
    penalty : float
        ``a + b + 1``; feasible scores are below it, infeasible ones at or above.
    n_evaluations : int
        Number of alphas evaluated so far.
    best_alpha, best_value : float
        The best alpha seen and its score (``nan`` and ``inf`` before any evaluation).
    best_path : PathResult or None
        The path that scored ``best_value``.

    Raises
    ------
    PathOptionError
        For an unknown option.

    Notes
    -----
    ``f`` accepts a scalar, or an array whose last axis of length 1 (an optimizer's
    dimension axis) is dropped: ``(1,)`` gives a float, ``(S, 1)`` gives ``(S,)``,
    ``(R, S, 1)`` gives ``(R, S)``; any other array shape is a batch of alphas and keeps its
    shape. A batch is evaluated in one vectorised call. The random stream: a path consumes
    ``rows = a + 1`` uniforms, one per climb (``a + 2`` for the monotone family, the last
    giving its rotation), and in ``"fresh"`` mode the uniforms are drawn path by path, so a batch gives
    exactly the values of evaluating its alphas one at a time: the paths take consecutive
    blocks of ``rows`` numbers from the generator in the order of the alphas, ``n_samples``
    consecutive paths per alpha. Hence an optimizer gets the same trajectory for a seed
    whether it evaluates its candidates in batches, one by one, or in a budget-cut last
    batch. In ``"common"`` mode the fixed stream is the first ``n_samples * rows`` numbers of
    the generator, drawn once in the same path-by-path layout (sample ``s`` uses numbers
    ``s * rows`` to ``(s + 1) * rows - 1``): exactly the uniforms ``"fresh"`` mode would give
    the first alpha evaluated. Cost per alpha: O(a) vectorised work.

    Examples
    --------
    >>> from planning.maps.grid import GridMap
    >>> import numpy as np
    >>> grid = GridMap.from_array(np.zeros((20, 20), dtype=bool))
    >>> f = PathObjective(grid, random="common", rng=5)
    >>> f(100.0) == f(100.0), round(f(100.0), 4)  # hugs the diagonal: 19 * sqrt(2)
    (True, 26.8701)
    >>> f(np.array([[0.1], [100.0]])).shape
    (2,)
    >>> f.n_evaluations, round(f.best_value, 4), f.best_path.feasible
    (5, 26.8701, True)
    """

    def __init__(self, grid: GridMap, spec: PathSpec | None = None, *,
                 rng: np.random.Generator | int | None = None, **options: Any) -> None:
        self.engine = BatchObjective(grid, [rng], PathSpec.of(spec, **options))

    # The one slot's state, read from the engine.
    spec = property(lambda self: self.engine.spec)
    collision = property(lambda self: self.engine.collision)
    random = property(lambda self: self.engine.random)
    frame = property(lambda self: self.engine.frame)
    n_samples = property(lambda self: self.engine.n_samples)
    penalty_mode = property(lambda self: self.engine.penalty_mode)
    offset = property(lambda self: self.engine.offset)
    encoding = property(lambda self: self.engine.encoding)
    board = property(lambda self: self.engine.board)

    @property
    def best_alpha(self) -> float:
        """The alpha of :attr:`best_value` (``nan`` before any evaluation)."""
        return float(self.engine.best_alpha[0])

    @property
    def best_path(self) -> PathResult | None:
        """The path that scored :attr:`best_value` (None before any evaluation)."""
        return self.engine.best_path(0)

    def __repr__(self) -> str:
        f = self.frame
        return (f"PathObjective(a={f.a}, b={f.b}, side={f.side!r}, path_class={f.path_class!r}, "
                f"collision={self.collision!r}, random={self.random!r}, "
                f"n_samples={self.n_samples}, n_evaluations={self.n_evaluations})")

    def __call__(self, alpha: float | ArrayLike) -> Any:
        if self.engine.encoding.dim > 1:
            arr = np.asarray(alpha, dtype=np.float64)
            lead = arr.shape[:-1]
            scores = self.engine._evaluate_vectors([arr.reshape(-1, arr.shape[-1])
                                                    if arr.ndim else arr])[0]
            return float(scores[0]) if not lead else scores.reshape(lead)
        arr = check_alpha(alpha)
        if arr.ndim >= 1 and arr.shape[-1] == 1:
            arr = arr[..., 0]
        flat = arr.ravel()
        scores = self.engine._evaluate_checked([flat], flat)[0].reshape(arr.shape)
        return float(scores) if scores.ndim == 0 else scores

    def evaluate(self, alphas: ArrayLike) -> np.ndarray:
        """Scores of a 1-D array of alphas, or ``(m, D)`` vectors (see the class Notes)."""
        if self.engine.encoding.dim > 1:
            return self.engine._evaluate_vectors([alphas])[0]
        flat = check_alpha(alphas).ravel()
        return self.engine._evaluate_checked([flat], flat)[0]

    def path(self, alpha: float) -> PathResult:
        """The best of the ``n_samples`` common-stream paths for ``alpha`` (``"common"`` only).

        Rebuilds exactly the path that :meth:`__call__` scored; does not count as an
        evaluation.

        Raises
        ------
        PathOptionError
            With ``random="fresh"`` (its paths are not reproducible one by one).
        """
        return self.engine.common_path(alpha, 0)
