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

**More models.** A model is a :class:`CollisionModel`: its ``extents`` function and whether it
checks the final climb. :func:`register_collision` adds one to :data:`COLLISIONS`; the sampler,
the objective, the exact solvers, the legs of a route, :func:`~planning.plan` and
:class:`~planning.Study` then accept its name (docs/tutorials/extending.rst shows one).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from catalan.plugins import Registry, named_adopter
from planning._checks import check_choice
from planning.errors import PathOptionError

__all__ = ["COLLISIONS", "CollisionModel", "check_collision", "collision_model",
           "register_collision", "swept_extents", "unregister_collision"]

Extents = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class CollisionModel:
    """A collision model: the row runs a segment of rise ``h`` sweeps (module docstring).

    Parameters
    ----------
    name : str
        Its name in :data:`COLLISIONS` (letters, digits, ``_``, ``-``, ``.``).
    extents : callable
        ``extents(rise) -> (e0, e1)``: for an integer array of rises ``h >= 0``, two integer
        arrays of its shape; the segment ``(x-1, y0) -> (x, y0 + h)`` is free when rows
        ``[y0, y0 + e0]`` of column ``x - 1`` and ``[y1 - e1, y1]`` of column ``x`` are free
        (``e0 >= -1``: -1 checks nothing in column ``x - 1``; ``e1 >= 0``).
    final_climb : bool, optional
        Whether the final vertical climb to the goal is checked (default True).
    description : str, optional

    Examples
    --------
    >>> wide = CollisionModel("wide", lambda h: ((h + 1) // 2 + 1, (h + 1) // 2 + 1))
    >>> [e.tolist() for e in wide.extents(np.arange(3))]
    [[1, 2, 2], [1, 2, 2]]
    """

    name: str
    extents: Extents
    final_climb: bool = True
    description: str = ""


def _node(rise: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    zero = np.zeros_like(rise)
    return zero - 1, zero  # -1: nothing to check in column x - 1


def _staircase(rise: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return rise, np.zeros_like(rise)


def _segment(rise: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    e = (rise + 1) // 2
    return e, e


_BUILT_IN = (
    CollisionModel("node", _node, final_climb=False,
                   description="the node only (Algorithm 1 of the paper)"),
    CollisionModel("staircase", _staircase, description="the lattice path, up first"),
    CollisionModel("segment", _segment, description="every cell the straight segment meets"),
)


#: The collision models by name (a read-only :class:`catalan.plugins.Registry`: add one with
#: :func:`register_collision`, or from an installed distribution through the entry-point group
#: ``planning.collisions``, a :class:`CollisionModel` per entry point, named as the model);
#: iterating gives the names, the paper's three first.
COLLISIONS: Registry[CollisionModel] = Registry(
    "collision model", unknown=PathOptionError, group="planning.collisions",
    adopt=named_adopter("collision model", "name", lambda obj: register_collision(obj),
                        PathOptionError))
for _model in _BUILT_IN:
    COLLISIONS.register(_model.name, _model)
COLLISIONS.freeze_builtins()

_NAME = re.compile(r"^[A-Za-z0-9_.-]+$")


def register_collision(model: CollisionModel) -> CollisionModel:
    """Add ``model`` to :data:`COLLISIONS`; every function taking ``collision=`` then accepts it.

    The model's extents are tried on the rises 0..7 first.

    Raises
    ------
    PathOptionError
        For a name already registered or not made of letters, digits, ``_``, ``-``, ``.``,
        or extents that do not return two integer arrays of the rises' shape with
        ``e0 >= -1`` and ``e1 >= 0``.

    Examples
    --------
    >>> wide = CollisionModel("wide", lambda h: ((h + 1) // 2 + 1, (h + 1) // 2 + 1))
    >>> register_collision(wide) is wide, "wide" in COLLISIONS
    (True, True)
    >>> unregister_collision("wide") is wide, "wide" in COLLISIONS
    (True, False)
    """
    if not isinstance(model, CollisionModel):
        msg = f"register_collision takes a CollisionModel, not {type(model).__name__}"
        raise PathOptionError(msg)
    if not isinstance(model.name, str) or not _NAME.match(model.name):
        msg = f"collision model name {model.name!r} must be letters, digits, '_', '.' or '-'"
        raise PathOptionError(msg)
    if model.name in COLLISIONS.entries:
        msg = f"collision model {model.name!r} is already registered"
        raise PathOptionError(msg)
    rise = np.arange(8, dtype=np.int64)
    try:
        e0, e1 = (np.asarray(e) for e in model.extents(rise))
        ok = (e0.shape == e1.shape == rise.shape and e0.dtype.kind in "iu"
              and e1.dtype.kind in "iu" and bool((e0 >= -1).all()) and bool((e1 >= 0).all()))
    except Exception:  # any failure of user code is a bad model
        ok = False
    if not ok:
        msg = (f"collision model {model.name!r}: extents(rise) must return two integer arrays "
               f"(e0 >= -1, e1 >= 0) of the rises' shape")
        raise PathOptionError(msg)
    return COLLISIONS.register(model.name, model)


def unregister_collision(name: str) -> CollisionModel:
    """Remove the registered model ``name`` (not a built-in one) and return it.

    Raises
    ------
    PathOptionError
        For an unknown name or one of the paper's three models.
    """
    check_collision(name)
    if COLLISIONS.is_builtin(name):
        msg = f"collision model {name!r} is built in and cannot be unregistered"
        raise PathOptionError(msg)
    return COLLISIONS.unregister(name)  # frames key their cached tables by the model object


def collision_model(name: object) -> CollisionModel:
    """The registered :class:`CollisionModel` called ``name`` (:func:`check_collision`)."""
    return COLLISIONS.entries[check_collision(name)]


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
    return collision_model(collision).extents(np.asarray(rise))


def check_collision(name: object) -> str:
    """The collision model ``name`` if it is registered in :data:`COLLISIONS`; the one check.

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

# The plug-ins that installed distributions declare (entry-point group "planning.collisions") load on
# first listing or on a missed name; enabled here, planning's own names being imported on first use.
COLLISIONS.enable_entry_points()
