r"""The collision models: which cells a segment between two nodes of a frame sweeps.

The models, for the segment from :math:`P_{x-1} = (x-1, y_0)` to :math:`P_x = (x, y_1)`,
rise :math:`h = y_1 - y_0`; each model checks the run of rows :math:`[y_0, y_0 + e_0]` in column
``x - 1`` and :math:`[y_1 - e_1, y_1]` in column ``x`` (:func:`swept_extents`):

- ``"node"`` (Algorithm 1 of the paper): only the node :math:`P_x` (:math:`e_1 = 0`, and
  :math:`e_0 = -1`: nothing in column ``x - 1``);
- ``"staircase"`` (the lattice path, up first): :math:`e_0 = h`, :math:`e_1 = 0`;
- ``"segment"`` (every cell whose *closed* unit square, centred on the cell's integer
  coordinates, meets the segment; no corner cutting): :math:`e_0 = e_1 = \lfloor (h+1)/2 \rfloor`.
  The segment is in column ``x - 1`` for the first half of its run, where it rises
  :math:`h/2`, touching rows up to :math:`\lfloor y_0 + h/2 + 1/2 \rfloor`; symmetrically in
  column ``x``. A diagonal step thus also needs its two side neighbours free.

The final vertical climb checks column ``a`` rows :math:`[Y_a, b]` under ``"staircase"`` and
``"segment"``; under ``"node"`` only the goal, which is free by construction.
"""

from __future__ import annotations

import numpy as np

from planning._checks import check_choice

__all__ = ["COLLISIONS", "check_collision", "swept_extents"]

COLLISIONS = ("node", "staircase", "segment")


def swept_extents(rise: np.ndarray, collision: str) -> tuple[np.ndarray, np.ndarray]:
    """The extents ``(e0, e1)`` of the row runs a segment of rise ``h`` sweeps (module docstring).

    Examples
    --------
    >>> h = np.arange(5)
    >>> [e.tolist() for e in swept_extents(h, "segment")]
    [[0, 1, 1, 2, 2], [0, 1, 1, 2, 2]]
    >>> [e.tolist() for e in swept_extents(h, "staircase")]
    [[0, 1, 2, 3, 4], [0, 0, 0, 0, 0]]
    >>> [e.tolist() for e in swept_extents(h, "node")]
    [[-1, -1, -1, -1, -1], [0, 0, 0, 0, 0]]
    """
    rise = np.asarray(rise)
    if collision == "segment":
        e = (rise + 1) // 2
        return e, e
    zero = np.zeros_like(rise)
    if collision == "staircase":
        return rise, zero
    if collision == "node":
        return zero - 1, zero  # -1: nothing to check in column x - 1
    check_collision(collision)
    raise AssertionError  # pragma: no cover


def check_collision(name: object) -> str:
    """The collision model ``name`` if it is one of :data:`COLLISIONS`; the one check of it.

    Raises
    ------
    PathOptionError
        For an unknown model, listing the choices.

    Examples
    --------
    >>> check_collision("node")
    'node'
    >>> check_collision("fuzzy")
    Traceback (most recent call last):
    ...
    planning.errors.PathOptionError: unknown collision model 'fuzzy'; choose one of 'node', 'staircase', 'segment'
    """
    return check_choice("collision model", name, COLLISIONS)
