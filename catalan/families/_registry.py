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

from catalan.errors import InvalidArgument, UnknownFamily
from catalan.families._base import CatalanObject, set_service
from catalan.plugins import Registry, named_adopter

__all__ = ["FAMILIES", "add_unregister_guard", "family_class", "freeze_builtin_families",
           "register_family", "unregister_family"]


#: Read-only mapping from each family name to its class, in registration order; it includes the
#: families that installed plug-ins declare in the entry-point group ``catalan.families``.
FAMILIES: Registry[type[CatalanObject]] = Registry(
    "family", unknown=UnknownFamily, group="catalan.families",
    adopt=named_adopter("family", "family", lambda cls: register_family(cls), InvalidArgument))


def register_family(cls: type[CatalanObject]) -> type[CatalanObject]:
    """Add a family class to :data:`FAMILIES` under its ``family`` name (usable as a decorator).

    An installed distribution can declare its families in the entry-point group
    ``catalan.families`` (``my_family = my_package.module:MyFamily``); they are registered the
    first time the families are listed or a name is not found.

    Raises
    ------
    ValueError
        If the class is not a :class:`~catalan.families.CatalanObject` subclass with a ``family``
        name, or the name is taken by another class.
    """
    name = getattr(cls, "family", None)
    if not (isinstance(cls, type) and issubclass(cls, CatalanObject) and isinstance(name, str)):
        msg = f"{cls!r} is not a CatalanObject subclass with a 'family' name"
        raise InvalidArgument(msg)
    other = FAMILIES.entries.get(name, cls)
    if other is not cls:
        msg = f"the family name {name!r} is already registered for {other.__name__}"
        raise InvalidArgument(msg)
    return FAMILIES.register(name, cls)


def freeze_builtin_families() -> None:
    """Record the families registered so far as built in (called once, by :mod:`catalan.families`)."""
    FAMILIES.freeze_builtins()


def add_unregister_guard(guard: Callable[[str], str | None]) -> None:
    """Make :func:`unregister_family` ask ``guard(name)`` first: a sentence refuses, None allows."""
    FAMILIES.add_unregister_guard(guard)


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
    return FAMILIES.unregister(family_class(family).family)


def family_class(family: str | type[CatalanObject]) -> type[CatalanObject]:
    """Return the class of a family given by name or class.

    >>> family_class("dyck_path").__name__
    'DyckPath'
    >>> family_class("dyck")
    Traceback (most recent call last):
    ...
    catalan.errors.UnknownFamily: unknown family 'dyck'; choose one of area_sequence, ..., young_tableau
    """
    if isinstance(family, str):
        return FAMILIES.lookup(family)
    if isinstance(family, type) and family in FAMILIES.entries.values():
        return family
    raise UnknownFamily(FAMILIES.unknown_message(family))


set_service("families", lambda: FAMILIES)
