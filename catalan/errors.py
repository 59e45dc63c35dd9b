"""The exception hierarchy of :mod:`catalan`.

Every error about bad data is a :class:`ValueError`, so ``except ValueError`` catches them all;
each concern has its own subclass so that callers can be precise.
"""

from __future__ import annotations

__all__ = ["ArgumentTypeError", "InvalidObject", "InvalidSeed", "TooLarge", "UnknownFamily", "WrongFamily"]


class InvalidObject(ValueError):
    """Data that does not describe an object of the family it was given to.

    Each family has its own subclass (:class:`~catalan.InvalidDyckPath`, ...), raised by its
    constructor and its ``parse``; the message says what is wrong and where.
    """


class UnknownFamily(ValueError):
    """A family name (or class) that is not registered in :data:`catalan.FAMILIES`."""


class WrongFamily(TypeError):
    """An object of another family than the one the function or statistic was made for."""


class ArgumentTypeError(TypeError):
    """An argument of the wrong type (``None``, a number or a dict where a sequence belongs, ...).

    The message names the argument, what was given and what is accepted.
    """


class InvalidSeed(ValueError, TypeError):
    """An ``rng`` that :func:`numpy.random.default_rng` does not take (a str, a float, -1, ...).

    Both a :class:`ValueError` and a :class:`TypeError`, as numpy raises either.
    """


class TooLarge(ValueError):
    """A size or count whose result cannot fit in the memory limit (:func:`catalan.set_memory_limit`).

    Raised before any work starts; the message quotes the estimate and the limit.
    """
