"""The facade functions that accept a family name or class: :func:`count`, :func:`iterate`, :func:`parse`.

This module is the top floor of the family layers: it dispatches to the family classes, the Gray
orders (:mod:`catalan.orders.gray`) and the rank ranges (:mod:`catalan.orders.ranking`). The registry itself
(:data:`FAMILIES`, :func:`register_family`, :func:`unregister_family`, :func:`family_class`) lives
at the bottom, in :mod:`catalan.families`, and is re-exported here and from :mod:`catalan`.
"""

from __future__ import annotations

from collections.abc import Iterator

from catalan.errors import InvalidArgument
from catalan.families import (
    FAMILIES,
    CatalanObject,
    family_class,
    register_family,
    unregister_family,
)
from catalan.orders.gray import check_order, iterate_gray
from catalan.orders.ranking import SUCCESSOR_MIN_SIZE, iterate_range

__all__ = ["FAMILIES", "count", "family_class", "iterate", "parse", "register_family",
           "unregister_family"]


def count(family: str | type[CatalanObject], n: int) -> int:
    """Return the number of objects of size ``n`` in ``family``: the Catalan number C_n.

    Equivalent to ``sum(1 for _ in iterate(family, n))``, in O(n log n) arithmetic.

    >>> count("binary_tree", 10)
    16796
    """
    return family_class(family).count(n)


def iterate(family: str | type[CatalanObject], n: int, *, order: str = "lex",
            start: int | None = None, stop: int | None = None) -> Iterator[CatalanObject]:
    """Yield every object of size ``n`` of ``family`` lazily, in the family's canonical order.

    Each family documents its order (see its class); objects come strictly increasing.

    Parameters
    ----------
    family : str or type
        A registered family name (or class).
    n : int
        The size.
    order : {"lex", "gray"}
        ``"lex"``: the canonical order. ``"gray"``: a minimal-change order, documented per
        family in :mod:`catalan.orders.gray` (a prefix shift of the Dyck word for the word families,
        one rotation per step for binary trees, one diagonal flip for triangulations).
    start, stop : int, optional
        Only with ``order="lex"``: yield the objects of ranks ``start <= r < stop`` (slice
        semantics, ``list(iterate(family, n))[start:stop]``) without generating the earlier
        ones (:func:`catalan.orders.ranking.iterate_range`), so an enumeration can be split across
        workers.

    Raises
    ------
    catalan.orders.gray.UnknownOrder
        If ``order`` is not one of the orders above.
    ValueError
        If ``start`` or ``stop`` is given with ``order="gray"``.

    >>> [str(p) for p in iterate("parentheses", 2)]
    ['(())', '()()']
    >>> sum(1 for _ in iterate("ordered_tree", 6)) == count("ordered_tree", 6)
    True
    >>> [str(p) for p in iterate("dyck_path", 3, start=3)]
    ['110100', '111000']
    >>> [str(p) for p in iterate("dyck_path", 3, order="gray")]
    ['111000', '101100', '110100', '101010', '110010']
    """
    cls = family_class(family)
    check_order(order)
    if order == "gray":
        if start is not None or stop is not None:
            msg = (f"start/stop address ranks of the canonical order; they cannot be combined "
                   f"with order={order!r} (got start={start!r}, stop={stop!r})")
            raise InvalidArgument(msg)
        return iterate_gray(cls, n)
    if start is None and stop is None and not (
            isinstance(n, int) and not isinstance(n, bool) and n >= SUCCESSOR_MIN_SIZE):
        return cls.iterate(n)
    # from SUCCESSOR_MIN_SIZE on, the rank engine starts at once and steps by successors, where
    # the families' own enumerations spend seconds before their first object at 10^5
    return iterate_range(cls, n, start, stop)


def parse(family: str | type[CatalanObject], text: str) -> CatalanObject:
    """Build an object of ``family`` from its text form; ``parse(f, str(obj)) == obj``.

    >>> parse("binary_tree", "[.,[.,.]]").size
    2
    """
    return family_class(family).parse(text)
