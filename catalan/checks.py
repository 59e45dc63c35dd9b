"""The argument checks of :mod:`catalan`, public for the layers built on it (:mod:`planning`).

A size, an index or an optional count is checked the same way everywhere, with the same message
naming the argument; a package built on :mod:`catalan` uses these rather than its own.

>>> from catalan.checks import check_size
>>> check_size(4, "n_nodes")
4
>>> check_size(True, "n_nodes")
Traceback (most recent call last):
...
catalan.errors.ArgumentTypeError: n_nodes must be an integer, got True of type bool
"""

from catalan._checks import (
    check_index_arg,
    check_optional_size,
    check_size,
    checked_rng,
    checked_seed,
    is_integer,
)

__all__ = ["check_index_arg", "check_optional_size", "check_size", "checked_rng", "checked_seed",
           "is_integer"]
