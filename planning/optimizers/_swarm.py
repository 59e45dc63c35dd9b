"""Machinery shared by the particle swarms: velocities, clamping, bounds, personal bests.

State per run: positions ``x`` (S, D), velocities ``v`` (S, D), personal bests ``p`` (S, D) with
their values ``pf`` (S,). A step computes the new velocities of the targets from the state at
the start of the generation (synchronous updates), clamps them to ``|v| <= Vmax``
(``Vmax = vmax * (high - low)`` per dimension; ``vmax=None`` disables the clamp), moves,
repairs positions that leave the box (default ``"clip"``) and, with
``bound_velocity="zero"`` (default), sets the velocity components that left the box to 0.
After the evaluation a personal best is replaced when the new value is strictly better
(``acceptance="<"``, default) or not worse (``"<="``).
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from planning.optimizers._base import Optimizer
from planning.optimizers._bounds import repair

__all__ = ["ConstrictedSwarm", "SwarmBase"]

BOUND_VELOCITY = ("zero", "keep")


class SwarmBase(Optimizer):
    """Common base of the particle swarms (not registered; see :class:`PSO`).

    Initial velocities are U(-Vmax, Vmax) per component (U(-range, range) without clamp).
    """

    defaults = MappingProxyType(
        {"vmax": 1.0, "bound_handling": "clip", "bound_velocity": "zero", "acceptance": "<"}
    )

    def configure(self) -> None:
        opts = self._options
        if opts["vmax"] is None:
            self._vmax = None
        else:
            self._vmax = self._number(opts, "vmax", 0.0, np.inf, open_low=True, allow_inf=True) * self._width
        self._choice(opts, "bound_velocity", BOUND_VELOCITY)
        self._bound_rule = opts["bound_handling"]
        self._strict = opts["acceptance"] == "<"

    def _initial_velocities(self) -> np.ndarray:
        span = self._width if self._vmax is None else self._vmax
        return (2 * self.random(self._popsize, self._dim) - 1) * span

    def initial_positions(self) -> np.ndarray:
        x = super().initial_positions()
        self._v0 = self._initial_velocities()
        return x

    def init_state(self, x: np.ndarray, f: np.ndarray) -> None:
        self._x = x.copy()
        self._v = self._v0
        del self._v0
        self._p = x.copy()
        self._pf = f.copy()

    def memory(self) -> tuple[np.ndarray, np.ndarray]:
        return self._p, self._pf

    def _rows(self) -> np.ndarray:
        return np.arange(self._runs)[:, None]

    def _global_best(self) -> np.ndarray:
        """The best personal best of each run, shape (R, 1, D)."""
        return self._p[np.arange(self._runs), np.argmin(self._pf, axis=1)][:, None]

    def _move(self, idx: np.ndarray, velocity: np.ndarray) -> np.ndarray:
        """Clamp ``velocity``, move the particles ``idx``, repair, store; return the positions."""
        if self._vmax is not None:
            velocity = np.clip(velocity, -self._vmax, self._vmax)
        old = self._x[:, idx]
        moved = old + velocity
        uniform = self.random(*moved.shape[1:]) if self._bound_rule == "resample" else None
        x, outside = repair(moved, old, self._low, self._high, self._bound_rule, uniform)
        if self._options["bound_velocity"] == "zero":
            velocity = np.where(outside, 0.0, velocity)
        self._x[:, idx] = x
        self._v[:, idx] = velocity
        return x

    def accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> None:
        old = self._pf[:, idx]
        better = f < old if self._strict else f <= old
        self._p[:, idx] = np.where(better[..., None], x, self._p[:, idx])
        self._pf[:, idx] = np.where(better, f, old)


class ConstrictedSwarm(SwarmBase):
    r"""Common base of the constriction-form swarms with a neighbourhood best (PSOSP, PSOFER).

    :math:`v_i \leftarrow \chi [v_i + \phi_1 r_1 (p_i - x_i) + \phi_2 r_2 (l_i - x_i)]` with the
    neighbourhood best :math:`l_i` chosen by the subclass; defaults :math:`\chi = 0.7298`,
    :math:`\phi_1 = \phi_2 = 2.05` (Clerc & Kennedy 2002).
    """

    defaults = MappingProxyType({"chi": 0.7298, "phi1": 2.05, "phi2": 2.05, **SwarmBase.defaults})

    def configure(self) -> None:
        super().configure()
        opts = self._options
        self._chi = self._number(opts, "chi", 0.0, 1.0, open_low=True)
        self._phi1 = self._number(opts, "phi1", 0.0, 10.0)
        self._phi2 = self._number(opts, "phi2", 0.0, 10.0)

    def _constricted_velocity(self, idx: np.ndarray, lbest: np.ndarray) -> np.ndarray:
        n = len(idx)
        r1 = self.random(n, self._dim)
        r2 = self.random(n, self._dim)
        x = self._x[:, idx]
        return self._chi * (
            self._v[:, idx]
            + self._phi1 * r1 * (self._p[:, idx] - x)
            + self._phi2 * r2 * (lbest - x)
        )
