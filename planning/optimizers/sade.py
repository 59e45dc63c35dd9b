"""Self-adaptive differential evolution, SaDE (Qin, Huang & Suganthan, IEEE TEC 2009)."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning._checks import check_count
from planning.errors import InvalidOption
from planning.optimizers._de import DEBase
from planning.optimizers._sampling import distinct_indices, roulette, truncated_normal

__all__ = ["SaDE", "masked_median"]

#: The four strategies of the journal version, in its order.
STRATEGIES = ("rand/1/bin", "rand-to-best/2/bin", "rand/2/bin", "current-to-rand/1")


def masked_median(values: np.ndarray, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return the median of each row's masked values and whether the row had any.

    Examples
    --------
    >>> med, ok = masked_median(np.array([[3.0, 1.0, 2.0, 9.0]]), np.array([[1, 1, 0, 1]], bool))
    >>> med.tolist(), ok.tolist()
    ([3.0], [True])
    """
    v = np.sort(np.where(mask, values, np.inf), axis=-1)
    count = mask.sum(axis=-1)
    lo = np.maximum((count - 1) // 2, 0)
    hi = np.maximum(count // 2, 0)
    lo_v = np.take_along_axis(v, lo[..., None], axis=-1)[..., 0]
    hi_v = np.take_along_axis(v, np.minimum(hi, v.shape[-1] - 1)[..., None], axis=-1)[..., 0]
    return (lo_v + hi_v) / 2, count > 0


class SaDE(DEBase):
    r"""SaDE: DE that learns which of four strategies to use, and their crossover rates.

    Each target :math:`x_i` picks strategy :math:`k` by roulette with probabilities
    :math:`p_k` (start 1/4); :math:`F_i \sim N(0.5, 0.3)`; distinct random indices
    :math:`r_1..r_5 \ne i`:

    1. rand/1/bin: :math:`x_{r_1} + F (x_{r_2} - x_{r_3})`
    2. rand-to-best/2/bin: :math:`x_i + F (x_\mathrm{best} - x_i) + F (x_{r_1} - x_{r_2})
       + F (x_{r_3} - x_{r_4})`
    3. rand/2/bin: :math:`x_{r_1} + F (x_{r_2} - x_{r_3}) + F (x_{r_4} - x_{r_5})`
    4. current-to-rand/1 (no crossover): :math:`x_i + K (x_{r_1} - x_i) + F (x_{r_2} - x_{r_3})`,
       :math:`K \sim U(0, 1)`

    Binomial crossover with :math:`CR_{k,i} \sim N(CRm_k, 0.1)` redrawn into [0, 1] (sampled
    exactly as the truncated normal). During the learning period (the first ``LP``
    generations) :math:`CRm_k = 0.5` and :math:`p_k = 1/4`; afterwards, every generation,
    :math:`CRm_k` is the median of strategy :math:`k`'s successful CRs over the last LP
    generations (unchanged if it had none) and

    .. math::

        p_k = S_k / \textstyle\sum_j S_j, \qquad
        S_k = \frac{ns_k}{ns_k + nf_k} + \epsilon

    over the last LP generations (:math:`ns_k + nf_k = 0` counts as a rate of 0). A trial
    succeeds when it is accepted (``acceptance``). This is the 2009 journal version, not the 2005
    conference one (two strategies, periodic local search).

    Options and defaults (the reference's): ``learning_period = 50``, ``f_mean = 0.5``,
    ``f_sd = 0.3`` (F is not truncated, as in the reference), ``cr_init = 0.5``,
    ``cr_sd = 0.1``, ``epsilon = 0.01``, ``bound_handling = "midpoint"``,
    ``acceptance = "<="``, ``synchronous = True``. Needs ``popsize >= 6``.

    References
    ----------
    A. K. Qin, V. L. Huang and P. N. Suganthan, "Differential evolution algorithm with strategy
    adaptation for global numerical optimization", IEEE TEC 13(2):398-417, 2009.

    Examples
    --------
    >>> from planning.optimizers import minimize
    >>> res = minimize(lambda x: float((x**2).sum()), [(-5, 5)], method="sade", budget=1000,
    ...                rng=0)
    >>> res.fun < 1e-6
    True
    """

    name = "sade"
    #: SaDE adapts F and CR itself: the paper's preset leaves the reference's defaults.
    presets = MappingProxyType({"paper": MappingProxyType({})})
    min_popsize = 6
    defaults = MappingProxyType(
        {
            "learning_period": 50,
            "f_mean": 0.5,
            "f_sd": 0.3,
            "cr_init": 0.5,
            "cr_sd": 0.1,
            "epsilon": 0.01,
            "bound_handling": "midpoint",
            "acceptance": "<=",
        }
    )

    def configure(self) -> None:
        super().configure()
        opts = self._options
        self._lp = check_count("learning_period", opts["learning_period"], 1, InvalidOption)
        self._f_mean = self._number(opts, "f_mean")
        self._f_sd = self._number(opts, "f_sd", 0.0)
        self._cr_init = self._number(opts, "cr_init", 0.0, 1.0)
        self._cr_sd = self._number(opts, "cr_sd", 0.0, np.inf, open_low=True)
        self._eps = self._number(opts, "epsilon", 0.0, np.inf, open_low=True)

    def allocate_state(self) -> None:
        super().allocate_state()
        runs, size, lp = self._runs, self._popsize, self._lp
        self._probs = np.full((runs, 4), 0.25)
        self._crm = np.full((runs, 4), self._cr_init)
        self._gen = 0
        self._ns_mem = np.zeros((runs, lp, 4), dtype=np.intp)
        self._nf_mem = np.zeros((runs, lp, 4), dtype=np.intp)
        self._cr_mem = np.zeros((runs, lp, size))
        self._ok_mem = np.zeros((runs, lp, size, 4), dtype=bool)
        self._new_generation_record()

    def _new_generation_record(self) -> None:
        self._cur_k = np.full((self._runs, self._popsize), -1, dtype=np.intp)
        self._cur_cr = np.zeros((self._runs, self._popsize))
        self._cur_ok = np.zeros((self._runs, self._popsize), dtype=bool)

    @property
    def strategy_probabilities(self) -> np.ndarray:
        """The current :math:`p_k` of the four strategies, shape (4,) (``(R, 4)`` batched)."""
        return self._probs.copy() if self._batched else self._probs[0].copy()

    @property
    def crossover_means(self) -> np.ndarray:
        """The current :math:`CRm_k`, shape (4,) (``(R, 4)`` batched; the 4th is unused)."""
        return self._crm.copy() if self._batched else self._crm[0].copy()

    def _draw_parameters(self, n: int, shape: tuple[int, ...]) -> tuple[np.ndarray, ...]:
        """F (R, n), CR uniforms (R, n, *shape) and K (R, n), drawn in this order."""
        f = self._f_mean + self._f_sd * self.normal(n)
        u_cr = self.random(n, *shape)
        k_rand = self.random(n)
        return f, u_cr, k_rand

    def _mutants(
        self, idx: np.ndarray, f: np.ndarray, k_rand: np.ndarray, r: np.ndarray
    ) -> np.ndarray:
        """The four strategies' mutants of the targets ``idx``, shape (R, n, 4, D)."""
        x = [self._members(r[..., j]) for j in range(5)]
        xi = self._pop[:, idx]
        best = self._pop[np.arange(self._runs), np.argmin(self._fit, axis=1)][:, None]
        F = f[..., None]
        K = k_rand[..., None]
        return np.stack(
            [
                x[0] + F * (x[1] - x[2]),
                xi + F * (best - xi) + F * (x[0] - x[1]) + F * (x[2] - x[3]),
                x[0] + F * (x[1] - x[2]) + F * (x[3] - x[4]),
                xi + K * (x[0] - xi) + F * (x[1] - x[2]),
            ],
            axis=2,
        )

    def propose(self, idx: np.ndarray) -> np.ndarray:
        n = len(idx)
        rows = np.arange(self._runs)[:, None]
        k = roulette(np.repeat(self._probs[:, None, :], n, axis=1), self.random(n))
        f, u_cr, k_rand = self._draw_parameters(n, ())
        cr = truncated_normal(self._crm[rows, k], self._cr_sd, 0.0, 1.0, u_cr)
        r = distinct_indices(self.random(n, self._popsize), idx, 5)
        mutant = np.take_along_axis(
            self._mutants(idx, f, k_rand, r), k[..., None, None], axis=2
        )[:, :, 0]
        target = self._pop[:, idx]
        crossed = self._crossover(target, mutant, cr)
        trial = np.where((k == 3)[..., None], mutant, crossed)
        self._pending_k, self._pending_cr = k, cr
        return self._repair(trial, target)

    def accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> np.ndarray:
        ok = super().accept(idx, x, f)
        self._cur_k[:, idx] = self._pending_k
        self._cur_cr[:, idx] = self._pending_cr
        self._cur_ok[:, idx] = ok
        return ok

    def end_generation(self) -> None:
        slot = self._gen % self._lp
        onehot = self._cur_k[..., None] == np.arange(4)
        ok = onehot & self._cur_ok[..., None]
        self._ns_mem[:, slot] = ok.sum(axis=1)
        self._nf_mem[:, slot] = (onehot & ~self._cur_ok[..., None]).sum(axis=1)
        self._cr_mem[:, slot] = self._cur_cr
        self._ok_mem[:, slot] = ok
        self._gen += 1
        self._new_generation_record()
        if self._gen < self._lp:
            return
        ns = self._ns_mem.sum(axis=1)
        tried = ns + self._nf_mem.sum(axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            rate = np.where(tried > 0, ns / tried, 0.0)
        score = rate + self._eps
        self._probs = score / score.sum(axis=1, keepdims=True)
        values = self._cr_mem.reshape(self._runs, -1)
        for s in range(3):
            mask = self._ok_mem[..., s].reshape(self._runs, -1)
            med, has = masked_median(values, mask)
            self._crm[:, s] = np.where(has, med, self._crm[:, s])
