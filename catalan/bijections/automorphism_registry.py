"""The registry of named bijections of a family onto itself (involutions, the zeta map, ...).

A bijection between two families is an edge of the bijection graph (:mod:`._graph`); a bijection
of one family onto itself is not, since it would be a loop. Those maps are registered here as
:class:`Automorphism` objects (the word is used in its combinatorial sense: a permutation of the
objects of each size, not a map that preserves some structure), and :func:`catalan.verify`
checks them exactly like the bijections, plus their order when one is declared (``order=2`` for
an involution).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from catalan.bijections._graph import BIJECTIONS
from catalan.errors import ArgumentTypeError, CatalanError, InvalidArgument
from catalan.families import family_class
from catalan.families._registry import add_unregister_guard
from catalan.plugins import Registry

__all__ = [
    "AUTOMORPHISMS",
    "Automorphism",
    "UnknownAutomorphism",
    "freeze_builtin_automorphisms",
    "get_automorphism",
    "register_automorphism",
    "unregister_automorphism",
]


class UnknownAutomorphism(CatalanError, ValueError):
    """A map name that is not registered in :data:`AUTOMORPHISMS`."""


@dataclass(frozen=True, slots=True)
class Automorphism:
    """A named bijection ``forward`` of the objects of one family onto themselves, size by size.

    Attributes
    ----------
    name : str
        Unique name (among the bijections too, so that :func:`catalan.verify` can take either).
    family : str
        The family name (a key of :data:`catalan.FAMILIES`).
    forward, inverse : callable
        The map and its inverse (the same function for an involution).
    order : int or None
        ``k`` when applying ``forward`` k times is the identity on every object (2 for an
        involution); ``None`` when no such k is claimed for all sizes.
    convention : str
        One sentence stating the map (its function's docstring gives the details).
    reference : str
        Where the map is described in the literature.

    Examples
    --------
    >>> import catalan
    >>> m = catalan.AUTOMORPHISMS["dyck_reverse"]
    >>> m.family, m.order, str(m(catalan.DyckPath.parse("110100")))
    ('dyck_path', 2, '110100')
    >>> str(m(catalan.DyckPath.parse("111000"))), str(m(catalan.DyckPath.parse("101100")))
    ('111000', '110010')
    """

    name: str
    family: str
    forward: Callable[[Any], Any]
    inverse: Callable[[Any], Any]
    order: int | None = None
    convention: str = ""
    reference: str = ""

    def __call__(self, obj: Any) -> Any:
        """Apply the forward map."""
        return self.forward(obj)

    @property
    def source(self) -> str:
        """The family (the map's source and target), for code written for bijections."""
        return self.family

    @property
    def target(self) -> str:
        """The family (the map's source and target)."""
        return self.family


#: Read-only mapping from each map name to its :class:`Automorphism`, in registration order.
AUTOMORPHISMS: Registry[Automorphism] = Registry("map", unknown=UnknownAutomorphism)
_AUTOMORPHISMS = AUTOMORPHISMS.entries  # the live table


def register_automorphism(automorphism: Automorphism) -> Automorphism:
    """Add a map of a family onto itself to :data:`AUTOMORPHISMS`.

    Raises
    ------
    TypeError
        If the argument is not an :class:`Automorphism`.
    ValueError
        If the name is taken (by a map or a bijection), the family is unknown, or ``order`` is
        not an integer >= 1 or ``None``.
    """
    if not isinstance(automorphism, Automorphism):
        msg = f"register_automorphism expects an Automorphism, got {type(automorphism).__name__}"
        raise ArgumentTypeError(msg)
    if automorphism.name in _AUTOMORPHISMS or automorphism.name in BIJECTIONS:
        msg = f"the name {automorphism.name!r} is already registered"
        raise InvalidArgument(msg)
    family_class(automorphism.family)  # raises UnknownFamily, listing the families
    order = automorphism.order
    if order is not None and (not isinstance(order, int) or isinstance(order, bool) or order < 1):
        msg = f"order must be an integer >= 1 or None, got {order!r}"
        raise InvalidArgument(msg)
    return AUTOMORPHISMS.register(automorphism.name, automorphism)


def unregister_automorphism(name: str) -> Automorphism:
    """Remove a map added by :func:`register_automorphism` and return it (built-ins stay).

    Raises
    ------
    UnknownAutomorphism
        If no map has that name (the message lists them).
    ValueError
        For a map that ships with :mod:`catalan`.
    """
    return AUTOMORPHISMS.unregister(name)


def get_automorphism(name: str) -> Automorphism:
    """The registered map called ``name``.

    >>> get_automorphism("zeta").family
    'dyck_path'
    >>> get_automorphism("zeta_map")
    Traceback (most recent call last):
    ...
    catalan.bijections.automorphism_registry.UnknownAutomorphism: unknown map 'zeta_map'; choose one of ...
    """
    return AUTOMORPHISMS.lookup(name)


def _users(family: str) -> str | None:
    """Why ``family`` cannot be unregistered: the maps that still act on it (or None)."""
    users = [a.name for a in _AUTOMORPHISMS.values() if a.family == family]
    if not users:
        return None
    return (f"the family {family!r} is still used by the map(s) {', '.join(users)}; "
            "unregister them first")


add_unregister_guard(_users)


def freeze_builtin_automorphisms() -> None:
    """Record the maps registered at import time as built in (called once by the package)."""
    AUTOMORPHISMS.freeze_builtins()
