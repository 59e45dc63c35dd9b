"""The one-dimensional objective f(alpha) the optimizers minimise: the length of a sampled path.

Each evaluation draws path(s) with :func:`planning.sample_paths`'s machinery for the given alpha
and scores them: a feasible path scores its length; an infeasible one scores
``penalty + (a + 2 - x)`` where ``x`` is its first colliding segment and ``penalty = a + b + 1``
exceeds every feasible length (a path of ``a`` unit columns and total climb ``b`` is at most
``a + b`` long). So every infeasible path is worse than every feasible one, and better the
further it got. With ``n_samples > 1`` the score is the best of ``n_samples`` paths.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from catalan._checks import check_size
from catalan.biased_sampler import check_alpha
from planning.geometry import COLLISIONS, PathOptionError, _choose
from planning.paths import PathResult, _frame, sample_and_check

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

    from planning.grid import GridMap

__all__ = ["PathObjective"]

RANDOM_MODES = ("fresh", "common")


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


class PathObjective:
    """Callable ``f(alpha) -> float``: the score of the path(s) Parque's sampler draws for alpha.

    Parameters
    ----------
    grid : GridMap
    side, collision, family, start, goal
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

    Attributes
    ----------
    penalty : float
        ``a + b + 1``; feasible scores are below it, infeasible ones above.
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
    >>> from planning.grid import GridMap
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

    def __init__(
        self,
        grid: GridMap,
        *,
        side: str = "above",
        collision: str = "segment",
        family: str = "diagonal",
        random: str = "fresh",
        rng: np.random.Generator | int | None = None,
        n_samples: int = 1,
        start: tuple[int, int] | None = None,
        goal: tuple[int, int] | None = None,
    ) -> None:
        self.collision = _choose("collision model", collision, COLLISIONS)
        self.random = _choose("random mode", random, RANDOM_MODES)
        self.frame = _frame(grid, side, family, start, goal)
        self.n_samples = check_size(n_samples, "n_samples")
        if self.n_samples < 1:
            msg = f"n_samples must be at least 1; got {n_samples}"
            raise PathOptionError(msg)
        self._rows = self.frame.n_entries + (self.frame.family == "monotone")
        self._gen = np.random.default_rng(rng)
        self._common = (_path_major(self._gen, self._rows, self.n_samples)
                        if self.random == "common" else None)
        self.penalty = float(self.frame.a + self.frame.b + 1)
        self.n_evaluations = 0
        self.best_alpha = float("nan")
        self.best_value = float("inf")
        self.best_path: PathResult | None = None

    def __repr__(self) -> str:
        f = self.frame
        return (f"PathObjective(a={f.a}, b={f.b}, side={f.side!r}, family={f.family!r}, "
                f"collision={self.collision!r}, random={self.random!r}, "
                f"n_samples={self.n_samples}, n_evaluations={self.n_evaluations})")

    def __call__(self, alpha: float | ArrayLike) -> Any:
        arr = check_alpha(alpha)
        if arr.ndim >= 1 and arr.shape[-1] == 1:
            arr = arr[..., 0]
        scores = self._scores(arr.ravel()).reshape(arr.shape)
        return float(scores) if scores.ndim == 0 else scores

    def evaluate(self, alphas: np.ndarray) -> np.ndarray:
        """Scores of a 1-D array of alphas (no shape handling; see the class Notes)."""
        return self._scores(check_alpha(alphas).ravel())

    def _scores(self, alphas: np.ndarray) -> np.ndarray:
        """:meth:`evaluate` for alphas already checked and flattened (checked once per call)."""
        m = alphas.size
        if m == 0:
            return np.empty(0)
        per_path = np.repeat(alphas, self.n_samples)
        if self._common is not None:
            r = np.tile(self._common, (1, m))
        else:
            r = _path_major(self._gen, self._rows, m * self.n_samples)
        climbs, checker = sample_and_check(self.frame, per_path, r, self.collision, stop=True)
        first, lengths = checker.first, checker.length
        scores = np.where(first < 0, lengths, self.penalty + (self.frame.a + 2 - first))
        best = scores.reshape(m, self.n_samples).min(axis=1)
        self.n_evaluations += m
        j = int(np.argmin(scores))
        if scores[j] < self.best_value:
            self.best_value = float(scores[j])
            self.best_alpha = float(per_path[j])
            self.best_path = PathResult.from_climbs(self.frame, climbs[:, j], int(first[j]))
        return best

    def path(self, alpha: float) -> PathResult:
        """The best of the ``n_samples`` common-stream paths for ``alpha`` (``"common"`` only).

        Rebuilds exactly the path that :meth:`__call__` scored; does not count as an
        evaluation.

        Raises
        ------
        PathOptionError
            With ``random="fresh"`` (its paths are not reproducible one by one).
        """
        if self._common is None:
            msg = "path(alpha) needs random='common'; with 'fresh' use best_path"
            raise PathOptionError(msg)
        a = float(check_alpha(alpha))
        r = self._common.copy()
        climbs, checker = sample_and_check(self.frame, np.full(self.n_samples, a), r,
                                           self.collision, stop=True)
        first, lengths = checker.first, checker.length
        scores = np.where(first < 0, lengths, self.penalty + (self.frame.a + 2 - first))
        j = int(np.argmin(scores))
        return PathResult.from_climbs(self.frame, climbs[:, j], int(first[j]))
