r"""The path classes of a frame and the side of the diagonal they keep to.

**Families.** ``"diagonal"`` (the paper): every node lies weakly on the ``side`` of the straight
line from start to goal, :math:`a Y_x \ge b x` in the frame. For a square frame the climbs are
then exactly the Lukasiewicz words of ``N = a + 1`` nodes (:math:`C_{N-1}` paths); for an
``a x b`` frame they are the rational ballot paths (:math:`\binom{a+b}{a}/(a+b)` of them when
``gcd(a, b) = 1``). ``"monotone"``: every sequence of climbs, i.e. every weak composition of
``b`` into the ``a + 1`` columns (:math:`\binom{a+b}{a}` paths, all monotone lattice paths).
``side`` then only chooses whether columns (``"above"``) or rows (``"below"``) carry the climbs.
"""

from __future__ import annotations

import warnings
from typing import Any

from planning._checks import check_choice
from planning.errors import PathOptionError

__all__ = ["PATH_CLASSES", "SIDES", "path_class_arg"]

SIDES = ("above", "below")
#: The path classes: ``"diagonal"`` (the paper: the nodes stay on one side of the diagonal) and
#: ``"monotone"`` (every monotone lattice path); see the module docstring.
PATH_CLASSES = ("diagonal", "monotone")


def path_class_arg(path_class: str | None = None, family: str | None = None) -> str:
    """The path class given as ``path_class`` or by its old keyword ``family`` (default diagonal).

    Every function that takes ``path_class=`` also takes ``family=``, its old name: deprecated
    (a :class:`DeprecationWarning`; removed in 0.3.0).

    Raises
    ------
    PathOptionError
        For an unknown class, or two different values under both names.

    Examples
    --------
    >>> path_class_arg(), path_class_arg("monotone")
    ('diagonal', 'monotone')
    """
    if path_class is not None and family is not None and path_class != family:
        msg = f"path_class={path_class!r} and its old name family={family!r} disagree; give one"
        raise PathOptionError(msg)
    if family is not None:
        warnings.warn("family= is deprecated: pass path_class= (family= is removed in 0.3.0)",
                      DeprecationWarning, stacklevel=3)
    value = path_class if path_class is not None else family
    return check_choice("path class", "diagonal" if value is None else value, PATH_CLASSES)


def __getattr__(name: str) -> Any:
    if name == "FAMILIES":
        warnings.warn("FAMILIES is deprecated: read PATH_CLASSES (FAMILIES is removed in 0.3.0)",
                      DeprecationWarning, stacklevel=2)
        return PATH_CLASSES
    msg = f"module {__name__!r} has no attribute {name!r}"
    raise AttributeError(msg)
