"""The exception hierarchy of :mod:`catalan`.

Every exception :mod:`catalan` defines subclasses :class:`CatalanError` (so that
``except catalan.CatalanError`` catches them all) *and* the builtin that matches its concern, so
code written against the builtins keeps working:

- bad data is a :class:`ValueError` (:class:`InvalidObject`, :class:`UnknownFamily`,
  :class:`InvalidArgument`, ...);
- an argument of the wrong type is a :class:`TypeError` (:class:`ArgumentTypeError`, and
  :class:`WrongFamily` for an object of another family);
- a rank out of range is an :class:`IndexError` (:class:`IndexOutOfRange`);
- a size or count over a limit is a :class:`TooLarge`, both a :class:`ValueError` and a
  :class:`MemoryError`, raised before any work starts (:class:`~catalan.ArrayTooLarge`,
  :class:`~catalan.LatticeTooLarge`, :class:`~catalan.DistributionTooCostly`; the planning
  layer's limits too);
- a failed verification is an :class:`AssertionError` (:class:`~catalan.VerificationError`).

>>> import catalan
>>> try:
...     catalan.family_class("dyck")
... except catalan.CatalanError as err:
...     print(type(err).__name__, isinstance(err, ValueError))
UnknownFamily True
>>> issubclass(catalan.LatticeTooLarge, catalan.TooLarge) and issubclass(catalan.TooLarge, MemoryError)
True
"""

from __future__ import annotations

__all__ = ["ArgumentTypeError", "CatalanError", "IndexOutOfRange", "InvalidArgument", "InvalidObject", "InvalidSeed",
           "TooLarge", "TooMuchWork", "UnknownFamily", "WrongFamily"]


class CatalanError(Exception):
    """The root of every exception :mod:`catalan` defines (each also subclasses a builtin)."""


class InvalidArgument(CatalanError, ValueError):
    """An argument value a function does not accept (a negative size, an option outside its
    choices, start/stop with the Gray order...); the message names the argument and the value."""


class ArgumentTypeError(CatalanError, TypeError):
    """An argument of a type a function does not accept (a float or a bool for a size, ...)."""


class IndexOutOfRange(CatalanError, IndexError):
    """A rank outside ``0 <= index < count`` (:func:`catalan.unrank` and its relatives)."""


class InvalidObject(CatalanError, ValueError):
    """Data that does not describe an object of the family it was given to.

    Each family has its own subclass (:class:`~catalan.InvalidDyckPath`, ...), raised by its
    constructor and its ``parse``; the message says what is wrong and where.
    """


class UnknownFamily(CatalanError, ValueError):
    """A family name (or class) that is not registered in :data:`catalan.FAMILIES`."""


class WrongFamily(CatalanError, TypeError):
    """An object of another family than the one the function or statistic was made for."""


class InvalidSeed(CatalanError, ValueError, TypeError):
    """An ``rng`` that :func:`numpy.random.default_rng` does not take (a str, a float, -1, ...).

    Both a :class:`ValueError` and a :class:`TypeError`, as numpy raises either.
    """


class TooLarge(CatalanError, ValueError, MemoryError):
    """A size or count whose work or result cannot fit a limit (:func:`catalan.set_memory_limit`).

    The one root of the limits, in :mod:`catalan` and in the layers built on it: a
    :class:`ValueError` (the argument is too large) and a :class:`MemoryError` (what it asks for
    would not fit). Raised before any work starts; the message quotes the estimate and the limit.
    """


class TooMuchWork(TooLarge):
    """Work that would run past the work limit (:func:`catalan.set_work_limit`), refused up front.

    A :class:`TooLarge` (so ``except TooLarge`` sees both limits). The message gives the
    estimate in work units (about a nanosecond of CPU each), the limit and how to raise it.
    """
