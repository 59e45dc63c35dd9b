"""The objective of many runs at once: one vectorised path-sampling call per generation.

:class:`BatchObjective` holds ``K`` *slots* (one per (method, run) of a study task), each with
its own generator and its own best path, exactly as ``K`` separate
:class:`planning.PathObjective` instances would: slot ``k`` draws the uniforms of its ``m``
alphas from its own generator path by path, ``rows`` consecutive numbers per path in the order
of the alphas (``"fresh"``, the layout of :class:`planning.PathObjective`), or reuses its one
common block, drawn once in the same layout (``"common"``), and all blocks are sampled and
collision-checked in one call of the machinery of :func:`planning.sample_paths`. Every path's climbs depend only on its
own alpha and uniforms, so the scores equal those of the separate objectives bit for bit.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from catalan.biased_sampler import check_alpha
from planning.geometry import COLLISIONS, _choose
from planning.objective import RANDOM_MODES, _path_major
from planning.paths import _frame, sample_and_check

if TYPE_CHECKING:
    from planning.grid import GridMap

__all__ = ["BatchObjective"]


class BatchObjective:
    """``K`` independent :class:`planning.PathObjective` slots evaluated in one batch.

    Parameters
    ----------
    grid : GridMap
    seeds : sequence of SeedSequence
        One per slot: the slot's generator is ``default_rng(seeds[k])``.
    side, collision, family, random, n_samples
        As in :class:`planning.PathObjective`.

    Attributes
    ----------
    penalty : float
    best_value, best_alpha : ndarray, shape (K,)
    best_first : ndarray of int, shape (K,)
        First colliding segment of each slot's best path (-1: feasible).
    best_climbs : list of ndarray or None
        The climbs of each slot's best path (``-1`` after a collision).

    Notes
    -----
    Slot ``k`` draws its chunk path by path (``rows`` consecutive uniforms per path, in alpha
    order), as :class:`planning.PathObjective` does, so its scores equal those of a separate
    objective evaluating the same alphas, in one batch or one at a time. Cost per call: one
    vectorised sample-and-check over all paths, O(total paths x N), plus one generator call
    per slot.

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

    def __init__(
        self,
        grid: GridMap,
        seeds: Sequence[np.random.SeedSequence],
        *,
        side: str = "above",
        collision: str = "segment",
        family: str = "diagonal",
        random: str = "fresh",
        n_samples: int = 1,
    ) -> None:
        self.collision = _choose("collision model", collision, COLLISIONS)
        self.random = _choose("random mode", random, RANDOM_MODES)
        self.frame = _frame(grid, side, family, None, None)
        self.n_samples = int(n_samples)
        self.rows = self.frame.n_entries + (self.frame.family == "monotone")
        self.gens = [np.random.default_rng(s) for s in seeds]
        self.common = ([_path_major(g, self.rows, self.n_samples) for g in self.gens]
                       if self.random == "common" else None)
        k = len(self.gens)
        self.penalty = float(self.frame.a + self.frame.b + 1)
        self.best_value = np.full(k, np.inf)
        self.best_alpha = np.full(k, np.nan)
        self.best_first = np.full(k, -1, dtype=np.int64)
        self.best_climbs: list[np.ndarray | None] = [None] * k

    @property
    def size(self) -> int:
        """Number of slots ``K``."""
        return len(self.gens)

    def evaluate(self, alphas: Sequence[np.ndarray]) -> list[np.ndarray]:
        """Scores of ``alphas[k]`` (a 1-D array, possibly empty) for every slot ``k``."""
        ns = self.n_samples
        try:
            parts = [np.ravel(a) for a in alphas]
            if any(p.dtype.kind not in "fiu" for p in parts):
                raise TypeError
        except (TypeError, ValueError):  # not plain numbers: check_alpha says what is wrong
            parts = [check_alpha(a).ravel() for a in alphas]
        sizes = np.array([p.size for p in parts], dtype=np.int64)
        if sizes.size != self.size:
            msg = f"expected {self.size} arrays of alphas (one per slot), got {sizes.size}"
            raise ValueError(msg)
        total = int(sizes.sum())
        if total == 0:
            return [np.empty(0) for _ in parts]
        alpha_all = np.concatenate(parts)
        try:
            alpha_all = check_alpha(alpha_all)  # once for all slots, before any draw
        except ValueError:
            for k, part in enumerate(parts):  # name the slot of the bad alpha
                check_alpha(part, f"alpha of slot {k}")
            raise
        r = np.empty((self.rows, total * ns))
        col = 0
        for k, m in enumerate(sizes):
            if m == 0:
                continue
            width = int(m) * ns
            if self.common is not None:
                r[:, col:col + width] = np.tile(self.common[k], (1, int(m)))
            else:  # path by path, straight into the slot's columns
                _path_major(self.gens[k], self.rows, width, out=r[:, col:col + width])
            col += width
        per_path = np.repeat(alpha_all, ns)
        climbs, checker = sample_and_check(self.frame, per_path, r, self.collision, stop=True)
        first, lengths = checker.first, checker.length
        scores = np.where(first < 0, lengths, self.penalty + (self.frame.a + 2 - first))
        best = scores.reshape(total, ns).min(axis=1)
        self._track(sizes, scores, per_path, climbs, first)
        bounds = np.cumsum(sizes)[:-1]
        return np.split(best, bounds)

    def _track(self, sizes: np.ndarray, scores: np.ndarray, per_path: np.ndarray,
               climbs: np.ndarray, first: np.ndarray) -> None:
        """Update each slot's best path (strictly better only, first minimum: as PathObjective)."""
        widths = sizes * self.n_samples
        live = np.flatnonzero(widths > 0)
        starts = np.concatenate([[0], np.cumsum(widths)[:-1]])[live]
        minima = np.minimum.reduceat(scores, starts)
        improved = np.flatnonzero(minima < self.best_value[live])
        for i in improved:
            k, lo = int(live[i]), int(starts[i])
            j = lo + int(np.argmin(scores[lo:lo + widths[k]]))
            self.best_value[k] = scores[j]
            self.best_alpha[k] = per_path[j]
            self.best_first[k] = first[j]
            self.best_climbs[k] = climbs[:, j].astype(np.int64)
