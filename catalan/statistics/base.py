"""The registry of statistics: :class:`Statistic`, :data:`STATISTICS`, :func:`statistic`.

A *statistic* maps each object of a family to a non-negative integer. The modules of
:mod:`catalan.statistics` register theirs here with :func:`register_statistic`; everything
else (distributions, generating functions, :func:`~catalan.statistics.identify`, the command
line, the tests and the docs) derives its list of statistics from :data:`STATISTICS`.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from catalan.errors import CatalanError, InvalidArgument, WrongFamily
from catalan.families import CatalanObject, family_class
from catalan.families._base import set_service
from catalan.families._registry import add_unregister_guard
from catalan.plugins import Registry

__all__ = [
    "STATISTICS",
    "InvalidStatisticValue",
    "Statistic",
    "UnknownStatistic",
    "freeze_builtin_statistics",
    "register_statistic",
    "statistic",
    "unregister_statistic",
]


class UnknownStatistic(CatalanError, ValueError):
    """A statistic name that the family does not have, or a statistic of another family."""


class InvalidStatisticValue(CatalanError, ValueError):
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


# family name -> the registry of its statistics (a catalan.plugins.Registry each)
_TABLE: dict[str, Registry[Statistic]] = {}

#: Read-only mapping ``family name -> statistic name -> Statistic``, in registration order.
STATISTICS: Mapping[str, Mapping[str, Statistic]] = MappingProxyType(_TABLE)


def _table(family: str, *, create: bool = False) -> Registry[Statistic]:
    """The registry of ``family``'s statistics (an empty one, not stored, unless ``create``)."""
    table = _TABLE.get(family)
    if table is None:
        table = Registry(
            f"statistic of {family}", unknown=UnknownStatistic,
            unknown_message=lambda name, choices: (f"{family} has no statistic {name!r}; choose "
                                                   f"one of {', '.join(choices) or 'none registered'}"))
        if create:
            _TABLE[family] = table
    return table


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
        raise InvalidArgument(msg)
    table = _table(fam, create=True)
    if name in table.entries:
        msg = f"{fam} already has a statistic named {name!r}"
        raise InvalidArgument(msg)
    # the family is checked by Statistic.__call__; the hot loops call the bare function
    return table.register(name, Statistic(fam, name, inspect.unwrap(func), description))


def unregister_statistic(family: str | type[CatalanObject], name: str) -> Statistic:
    """Remove a statistic added by :func:`register_statistic` and return it (built-ins stay).

    Raises
    ------
    catalan.UnknownFamily
        If the family is not registered.
    UnknownStatistic
        If the family has no such statistic (the message lists those it has).
    ValueError
        For a statistic that ships with :mod:`catalan`.

    Examples
    --------
    >>> import catalan
    >>> s = catalan.register_statistic("dyck_path", "first_up_run", lambda p: p.steps.index(0),
    ...                                "up steps before the first down step")
    >>> catalan.unregister_statistic("dyck_path", "first_up_run") is s
    True
    >>> "first_up_run" in catalan.STATISTICS["dyck_path"]
    False
    """
    fam = family_class(family).family
    table = _table(fam)
    try:
        return table.unregister(name)
    finally:
        if not table.entries:  # STATISTICS lists the families that have statistics
            _TABLE.pop(fam, None)


def freeze_builtin_statistics() -> None:
    """Record the statistics registered so far as built in (called once by the package)."""
    for table in _TABLE.values():
        table.freeze_builtins()


def _users(family: str) -> str | None:
    """Why ``family`` cannot be unregistered: the statistics registered on it (or None)."""
    names = list(_TABLE.get(family, {}))
    if not names:
        return None
    return (f"the family {family!r} still has the statistic(s) {', '.join(names)}; unregister "
            "them first (catalan.unregister_statistic)")


add_unregister_guard(_users)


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
    return _table(fam).lookup(name)


set_service("statistics", lambda family: _TABLE.get(family, {}))
set_service("unknown_statistic", UnknownStatistic)
