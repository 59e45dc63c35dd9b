"""The registry of families: :data:`FAMILIES`, :func:`register_family` and :func:`family_class`.

This is the bottom floor of :mod:`catalan` above the family base class: every module that accepts
a family by name (bijections, ranking, Gray orders, sampling, statistics, strategies, drawing and
the facade :mod:`catalan.facade`) looks it up here, and nothing here imports them. A layer
above that holds references to families (the bijection registry) declares it with
:func:`add_unregister_guard`, so that :func:`unregister_family` can refuse to remove a family
still in use without importing that layer.
"""

from __future__ import annotations

from collections.abc import Callable
from types import MappingProxyType

from catalan.errors import UnknownFamily
from catalan.families._base import CatalanObject, set_service

__all__ = ["FAMILIES", "add_unregister_guard", "family_class", "freeze_builtin_families",
           "register_family", "unregister_family"]

_FAMILIES: dict[str, type[CatalanObject]] = {}

#: Read-only mapping from each family name to its class, in registration order.
FAMILIES = MappingProxyType(_FAMILIES)

_BUILTIN: frozenset[str] = frozenset()

# Each guard returns why a family cannot be unregistered (a sentence), or None.
_GUARDS: list[Callable[[str], str | None]] = []


def register_family(cls: type[CatalanObject]) -> type[CatalanObject]:
    """Add a family class to :data:`FAMILIES` under its ``family`` name (usable as a decorator).

    Raises
    ------
    ValueError
        If the class is not a :class:`~catalan.families.CatalanObject` subclass with a ``family``
        name, or the name is taken by another class.
    """
    name = getattr(cls, "family", None)
    if not (isinstance(cls, type) and issubclass(cls, CatalanObject) and isinstance(name, str)):
        msg = f"{cls!r} is not a CatalanObject subclass with a 'family' name"
        raise ValueError(msg)
    if _FAMILIES.get(name, cls) is not cls:
        msg = f"the family name {name!r} is already registered for {_FAMILIES[name].__name__}"
        raise ValueError(msg)
    _FAMILIES[name] = cls
    return cls


def freeze_builtin_families() -> None:
    """Record the families registered so far as built in (called once, by :mod:`catalan.families`)."""
    global _BUILTIN
    _BUILTIN = frozenset(_FAMILIES)


def add_unregister_guard(guard: Callable[[str], str | None]) -> None:
    """Make :func:`unregister_family` ask ``guard(name)`` first: a sentence refuses, None allows."""
    _GUARDS.append(guard)


def unregister_family(family: str | type[CatalanObject]) -> type[CatalanObject]:
    """Remove a family added by :func:`register_family` and return its class.

    The built-in families cannot be removed, nor a family that a registered bijection still
    uses (remove those first with :func:`catalan.unregister_bijection`).

    Raises
    ------
    UnknownFamily
        If the family is not registered.
    ValueError
        For a built-in family or one still used by a bijection.
    """
    cls = family_class(family)
    if cls.family in _BUILTIN:
        msg = f"{cls.family!r} is a built-in family and cannot be unregistered"
        raise ValueError(msg)
    for guard in _GUARDS:
        reason = guard(cls.family)
        if reason is not None:
            raise ValueError(reason)
    del _FAMILIES[cls.family]
    return cls


def family_class(family: str | type[CatalanObject]) -> type[CatalanObject]:
    """Return the class of a family given by name or class.

    >>> family_class("dyck_path").__name__
    'DyckPath'
    >>> family_class("dyck")
    Traceback (most recent call last):
    ...
    catalan.errors.UnknownFamily: unknown family 'dyck'; choose one of avoiding_permutation, binary_tree, dyck_path, lattice_path, lukasiewicz_word, noncrossing_matching, noncrossing_partition, ordered_tree, parentheses, triangulation, young_tableau
    """
    if isinstance(family, str):
        try:
            return _FAMILIES[family]
        except KeyError:
            msg = f"unknown family {family!r}; choose one of {', '.join(sorted(_FAMILIES))}"
            raise UnknownFamily(msg) from None
    if isinstance(family, type) and family in _FAMILIES.values():
        return family
    shown = repr(family) if len(repr(family)) <= 80 else f"{repr(family)[:77]}..."
    msg = f"unknown family {shown}; choose one of {', '.join(sorted(_FAMILIES))}"
    raise UnknownFamily(msg)


set_service("families", lambda: FAMILIES)
