"""A collision model and an encoding written outside the package, as a user would (one module).

``register()`` adds ``"strict"`` (the union of the staircase and segment models: a segment is
free when both call it free) and ``"halves"`` (one alpha for each half of the columns).
"""

from __future__ import annotations

import numpy as np

import planning
from planning.lattice.collision import CollisionModel, register_collision, unregister_collision
from planning.lattice.encodings import Encoding, register_encoding, unregister_encoding


def strict_extents(rise: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows swept in columns x - 1 and x: the whole rise before the step, half of it after."""
    return rise.copy(), (rise + 1) // 2


class Halves(Encoding):
    """Two alphas: the first half of the columns uses ``x[0]``, the second ``x[1]``."""

    def lambdas(self, x: np.ndarray, r: np.ndarray, n: int, *, offset: int = 1):
        half = np.arange(n) >= n // 2
        base = (np.arange(n, dtype=np.float64) + (1 - offset)) / n
        table = np.power(base[:, None], np.where(half[:, None], x[:, 1], x[:, 0]))
        return r[:n], table, np.arange(x.shape[0])


STRICT = CollisionModel("strict", strict_extents, final_climb=True,
                        description="free under both the staircase and the segment model")
HALVES = Halves("halves", 2, "halves")


def register() -> None:
    register_collision(STRICT)
    register_encoding(HALVES)


def unregister() -> None:
    unregister_collision("strict")
    unregister_encoding("halves")


__all__ = ["HALVES", "STRICT", "planning", "register", "unregister"]
