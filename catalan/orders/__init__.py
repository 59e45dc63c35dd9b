"""The documented orders of the Catalan families: ranking, Gray codes, arrays of Dyck words.

- :mod:`~catalan.orders.ranking`: the canonical (lexicographic) order as numbers: O(n)
  :func:`~catalan.rank` and :func:`~catalan.unrank`, one object at a time or in numpy batches.
- :mod:`~catalan.orders.gray`: minimal-change orders (``catalan.iterate(family, n, order="gray")``).
- :mod:`~catalan.orders.arrays`: every Dyck word of one size as a numpy array, under the memory
  limit.
- ``catalan.orders._lexwords`` (private): the lazy lexicographic enumeration of the words an
  automaton accepts, on which the families' ``iterate`` is built.

>>> from catalan.orders import rank, unrank
>>> str(unrank("dyck_path", 3, 4)), rank(unrank("dyck_path", 3, 4))
('111000', 4)
"""

from __future__ import annotations

import importlib
from typing import Any

# The families (the bottom floor) enumerate through ``catalan.orders._lexwords``, and importing
# that module runs this ``__init__`` first; ranking, Gray codes and arrays build on the families,
# so they are re-exported lazily (PEP 562) rather than imported here.
_EXPORTS = {
    "ArrayTooLarge": "catalan.orders.arrays",
    "enumerate_array": "catalan.orders.arrays",
    "ORDERS": "catalan.orders.gray",
    "UnknownOrder": "catalan.orders.gray",
    "iter_binary_tree_rotations": "catalan.orders.gray",
    "iter_dyck_gray": "catalan.orders.gray",
    "rank": "catalan.orders.ranking",
    "rank_array": "catalan.orders.ranking",
    "unrank": "catalan.orders.ranking",
    "unrank_array": "catalan.orders.ranking",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    msg = f"module 'catalan.orders' has no attribute {name!r}"
    raise AttributeError(msg)


def __dir__() -> list[str]:
    return sorted([*globals(), *_EXPORTS])
