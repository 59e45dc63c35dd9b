"""Machinery shared by the differential-evolution family: state, crossover, repair, selection.

State per run: the population ``x`` (S, D) and its values ``f`` (S,). A generation builds one
trial per target from the population at its start (synchronous updates), evaluates the trials
as one batch, then keeps each trial that is not worse than its target (``acceptance="<="``,
scipy's and the classic C code's rule) or strictly better (``"<"``).
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning.optimizers._base import Optimizer
from planning.optimizers._bounds import repair

__all__ = ["DEBase"]


class DEBase(Optimizer):
    """Common base of the DE variants (not registered; see :class:`DERand`).

    Options shared by the family: ``bound_handling`` (default ``"midpoint"``:
    ``u = (bound + parent) / 2``) and ``acceptance`` (default ``"<="``).
    """

    defaults = MappingProxyType(
        {"F": 0.5, "CR": 0.9, "bound_handling": "midpoint", "acceptance": "<="}
    )
    min_popsize = 4

    def configure(self) -> None:
        opts = self._options
        if "F" in opts:
            self._F = self._number(opts, "F", 0.0, 2.0, open_low=True)
        if "CR" in opts:
            self._CR = self._number(opts, "CR", 0.0, 1.0)
        self._bound_rule = opts["bound_handling"]
        self._strict = opts["acceptance"] == "<"

    def init_state(self, x: np.ndarray, f: np.ndarray) -> None:
        self._pop = x.copy()
        self._fit = f.copy()

    def memory(self) -> tuple[np.ndarray, np.ndarray]:
        return self._pop, self._fit

    def _rows(self) -> np.ndarray:
        return np.arange(self._runs)[:, None]

    def _members(self, index: np.ndarray) -> np.ndarray:
        """The population members at ``index`` (R, n): shape (R, n, D)."""
        return self._pop[self._rows(), index]

    def _crossover(self, target: np.ndarray, mutant: np.ndarray, cr: float | np.ndarray) -> np.ndarray:
        """Binomial crossover: mutant component where U < CR or at the forced index j_rand."""
        n = target.shape[1]
        take = self.random(n, self._dim) < np.asarray(cr)[..., None]
        jrand = self.integers(self._dim, n)
        np.put_along_axis(take, jrand[..., None], True, axis=-1)
        return np.where(take, mutant, target)

    def _repair(self, trial: np.ndarray, parent: np.ndarray) -> np.ndarray:
        uniform = self.random(*trial.shape[1:]) if self._bound_rule == "resample" else None
        return repair(trial, parent, self._low, self._high, self._bound_rule, uniform)[0]

    def accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> np.ndarray:
        old = self._fit[:, idx]
        ok = f < old if self._strict else f <= old
        self._pop[:, idx] = np.where(ok[..., None], x, self._pop[:, idx])
        self._fit[:, idx] = np.where(ok, f, old)
        return ok
