"""The registry of statistics: :class:`Statistic`, :data:`STATISTICS`, :func:`statistic`.

A *statistic* maps each object of a family to a non-negative integer. The modules of
:mod:`catalan.statistics` register theirs here with :func:`register_statistic`; everything
else (distributions, generating functions, :func:`~catalan.statistics.identify`, the command
line, the tests and the docs) derives its list of statistics from :data:`STATISTICS`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from catalan.errors import WrongFamily
from catalan.families import CatalanObject, family_class
from catalan.families._base import set_service

__all__ = [
    "STATISTICS",
    "InvalidStatisticValue",
    "Statistic",
    "UnknownStatistic",
    "register_statistic",
    "statistic",
]


class UnknownStatistic(ValueError):
    """A statistic name that the family does not have, or a statistic of another family."""


class InvalidStatisticValue(ValueError):
    """A user's statistic that returned something other than an integer (see ``identify``)."""


@dataclass(frozen=True, slots=True)
class Statistic:
    """A named integer statistic of one family; calling it evaluates it on an object.

    Attributes
    ----------
    family : str
        The family name (a key of :data:`catalan.FAMILIES`).
    name : str
        The statistic's name, unique within the family.
    func : callable
        ``func(obj) -> int`` on a trusted object of the family (no check).
    description : str
        One line; the function's docstring holds the full definition and its reference.

    Examples
    --------
    >>> from catalan import DyckPath
    >>> s = STATISTICS["dyck_path"]["peaks"]
    >>> s(DyckPath.parse("110100")), s.family
    (2, 'dyck_path')
    """

    family: str
    name: str
    func: Callable[[Any], int]
    description: str

    def __call__(self, obj: CatalanObject) -> int:
        """Evaluate on ``obj``, an object of :attr:`family`.

        Raises
        ------
        catalan.WrongFamily
            If ``obj`` is not an object of the statistic's family (a :class:`TypeError`).
        """
        if getattr(obj, "family", None) != self.family or not isinstance(obj, CatalanObject):
            shown = repr(obj) if len(repr(obj)) <= 80 else f"{repr(obj)[:77]}..."
            msg = (f"the statistic {self.name!r} of {self.family} takes a "
                   f"{family_class(self.family).__name__}, got {shown} of type "
                   f"{type(obj).__name__}")
            raise WrongFamily(msg)
        return self.func(obj)

    @property
    def qualname(self) -> str:
        """``"family.name"``, the form the command line and the reports use."""
        return f"{self.family}.{self.name}"

    @property
    def definition(self) -> str:
        """The full definition: the docstring of :attr:`func` (or the description)."""
        return (self.func.__doc__ or self.description).strip()


_TABLE: dict[str, dict[str, Statistic]] = {}

#: Read-only mapping ``family name -> statistic name -> Statistic``, in registration order.
STATISTICS: Mapping[str, Mapping[str, Statistic]] = MappingProxyType(_TABLE)


def register_statistic(family: str | type[CatalanObject], name: str, func: Callable[[Any], int],
                       description: str) -> Statistic:
    """Add a statistic to :data:`STATISTICS` and return it.

    Raises
    ------
    catalan.UnknownFamily
        If the family is not registered.
    ValueError
        If the family already has a statistic of that name, or the name is not an identifier.
    """
    fam = family_class(family).family
    if not (isinstance(name, str) and name.isidentifier()):
        msg = f"a statistic name must be an identifier, got {name!r}"
        raise ValueError(msg)
    table = _TABLE.setdefault(fam, {})
    if name in table:
        msg = f"{fam} already has a statistic named {name!r}"
        raise ValueError(msg)
    stat = Statistic(fam, name, func, description)
    table[name] = stat
    return stat


def statistic(family: str | type[CatalanObject], name: str | Statistic) -> Statistic:
    """Return the :class:`Statistic` called ``name`` of ``family``.

    Raises
    ------
    catalan.UnknownFamily
        If the family is not registered.
    UnknownStatistic
        If the family has no such statistic (the message lists those it has), or ``name`` is a
        :class:`Statistic` of another family.

    Examples
    --------
    >>> statistic("ordered_tree", "leaves").description
    'nodes without children (the single node counts)'
    >>> statistic("ordered_tree", "peaks")
    Traceback (most recent call last):
    ...
    catalan.statistics.base.UnknownStatistic: ordered_tree has no statistic 'peaks'; choose one of ...
    """
    fam = family_class(family).family
    if isinstance(name, Statistic):
        if name.family != fam:
            msg = (f"the statistic {name.name!r} is one of {name.family}, not of {fam}; "
                   f"{fam} has: {', '.join(sorted(_TABLE.get(fam, {}))) or 'none'}")
            raise UnknownStatistic(msg)
        return name
    stats = _TABLE.get(fam, {})
    try:
        return stats[name]
    except (KeyError, TypeError):
        names = ", ".join(sorted(stats)) or "none registered"
        msg = f"{fam} has no statistic {name!r}; choose one of {names}"
        raise UnknownStatistic(msg) from None


set_service("statistics", lambda family: _TABLE.get(family, {}))
set_service("unknown_statistic", UnknownStatistic)
