"""Argument checks shared by the public functions."""

from __future__ import annotations

import functools
import numbers
import operator
from collections.abc import Callable, Iterable, Mapping
from collections.abc import Set as AbstractSet
from typing import Any, TypeVar

from catalan.errors import ArgumentTypeError, InvalidArgument, InvalidSeed, TooLarge, WrongFamily

__all__ = [
    "MAX_TOKEN_DIGITS",
    "check_index_arg",
    "check_optional_size",
    "check_size",
    "checked_rng",
    "checked_seed",
    "expects",
    "is_integer",
    "is_natural_token",
    "natural_token_value",
    "sequence_arg",
    "wrong_family",
]

_F = TypeVar("_F", bound=Callable[..., Any])


def checked_rng(rng: Any) -> Any:
    """``numpy.random.default_rng(rng)``, numpy's errors about a bad seed as :class:`~catalan.InvalidSeed`.

    >>> checked_rng("x")
    Traceback (most recent call last):
    ...
    catalan.errors.InvalidSeed: rng must be None, an int >= 0, a sequence of them, a SeedSequence or a Generator; got 'x'
    """
    import numpy as np

    try:
        return np.random.default_rng(rng)
    except (TypeError, ValueError, OverflowError):
        raise _bad_seed(rng) from None


def checked_seed(rng: Any) -> Any:
    """``numpy.random.SeedSequence(rng)`` (a SeedSequence as is), errors as :class:`~catalan.InvalidSeed`."""
    import numpy as np

    if isinstance(rng, np.random.SeedSequence):
        return rng
    try:
        return np.random.SeedSequence(rng)
    except (TypeError, ValueError, OverflowError):
        raise _bad_seed(rng) from None


def _bad_seed(rng: Any) -> InvalidSeed:
    shown = repr(rng) if len(repr(rng)) <= 60 else repr(rng)[:57] + "..."
    return InvalidSeed("rng must be None, an int >= 0, a sequence of them, a SeedSequence or a "
                       f"Generator; got {shown}")


def sequence_arg(value: object, what: str) -> tuple[Any, ...]:
    """``value`` as a tuple, refusing what is not an ordered collection.

    A mapping or a set is refused too: its iteration order is not the caller's sequence.

    >>> sequence_arg([1, 0], "steps")
    (1, 0)
    >>> sequence_arg(None, "steps")
    Traceback (most recent call last):
    ...
    catalan.errors.ArgumentTypeError: steps must be a sequence, got None of type NoneType
    """
    if isinstance(value, (Mapping, AbstractSet)) or not isinstance(value, Iterable):
        shown = repr(value)
        if len(shown) > 60:
            shown = shown[:57] + "..."
        msg = f"{what} must be a sequence, got {shown} of type {type(value).__name__}"
        raise ArgumentTypeError(msg)
    return tuple(value)


def wrong_family(what: str, cls: type, obj: object, position: int = 0) -> WrongFamily:
    """The :class:`~catalan.WrongFamily` error of ``what`` given ``obj`` instead of a ``cls``."""
    shown = repr(obj)
    if len(shown) > 60:
        shown = shown[:57] + "..."
    where = f"argument {position} of " if position else ""
    return WrongFamily(f"{where}{what} takes a {cls.__name__}, got {shown} of type "
                       f"{type(obj).__name__}")


def expects(*classes: type) -> Callable[[_F], _F]:
    """Decorate a map or statistic so that its first positional arguments must be ``classes``.

    An object of another family (which may share attributes with the right one, as a
    :class:`~catalan.LatticePath` shares ``steps`` with a :class:`~catalan.DyckPath`) is
    refused with :class:`~catalan.WrongFamily` instead of being read as if it were one. The
    wrapped function stays reachable as ``__wrapped__``.

    >>> from catalan.families import DyckPath
    >>> @expects(DyckPath)
    ... def length(path):
    ...     return len(path.steps)
    >>> length("1100")
    Traceback (most recent call last):
    ...
    catalan.errors.WrongFamily: length takes a DyckPath, got '1100' of type str
    """
    def decorate(func: _F) -> _F:
        name = func.__name__
        if len(classes) == 1:
            (cls,) = classes

            @functools.wraps(func)
            def one(obj: Any, *args: Any, **kwargs: Any) -> Any:
                if not isinstance(obj, cls):
                    raise wrong_family(name, cls, obj)
                return func(obj, *args, **kwargs)
            return one  # type: ignore[return-value]

        @functools.wraps(func)
        def many(*args: Any, **kwargs: Any) -> Any:
            for i, (cls, obj) in enumerate(zip(classes, args)):
                if not isinstance(obj, cls):
                    raise wrong_family(name, cls, obj, i)
            return func(*args, **kwargs)
        return many  # type: ignore[return-value]
    return decorate

#: The most significant digits an entry of a parsed object may have. Entries are bounded by a
#: small multiple of the size and every size that fits in memory is far below 10**20, so a
#: longer entry is refused before it is converted (CPython refuses to convert strings of more
#: than 4300 digits, with a message that is not about the object).
MAX_TOKEN_DIGITS = 20


def is_integer(value: object) -> bool:
    """Whether ``value`` is an integer (Python or numpy), booleans excluded.

    >>> import numpy as np
    >>> is_integer(3), is_integer(np.int64(3)), is_integer(True), is_integer(3.0)
    (True, True, False, False)
    """
    # a plain int first: most values are, and the ABC check costs several times as much
    return type(value) is int or (isinstance(value, numbers.Integral)
                                  and not isinstance(value, bool))


def is_natural_token(token: str) -> bool:
    """Whether ``token`` is a non-empty string of ASCII digits (no sign, no other digits).

    >>> is_natural_token("042"), is_natural_token("²"), is_natural_token("١"), is_natural_token("")
    (True, False, False, False)
    """
    return token.isascii() and token.isdigit()


def natural_token_value(token: str) -> int | None:
    """The value of a token of ASCII digits with at most :data:`MAX_TOKEN_DIGITS` significant digits, else ``None``.

    Leading zeros are ignored, however many there are.

    >>> natural_token_value("042"), natural_token_value("+2"), natural_token_value("1_0")
    (42, None, None)
    >>> natural_token_value("9" * 4301) is None, natural_token_value("0" * 5000 + "7")
    (True, 7)
    """
    if not is_natural_token(token):
        return None
    digits = token.lstrip("0") or "0"
    return int(digits) if len(digits) <= MAX_TOKEN_DIGITS else None


def check_size(value: object, name: str = "n") -> int:
    """Return ``value`` as a non-negative ``int``, or raise naming the argument.

    Booleans, floats and strings are refused with :class:`TypeError` even when they would convert
    exactly; negative integers raise :class:`ValueError`.

    >>> check_size(3)
    3
    >>> check_size(-1)
    Traceback (most recent call last):
    ...
    catalan.errors.InvalidArgument: n must be a non-negative integer, got -1
    >>> check_size(2.0, "k")
    Traceback (most recent call last):
    ...
    catalan.errors.ArgumentTypeError: k must be an integer, got 2.0 of type float
    """
    result = check_index_arg(value, name)
    if result.bit_length() > _HUGE_BITS:  # no limit admits it; str() of it would fail
        digits = round(result.bit_length() * 0.30103)
        if result < 0:
            msg = f"{name} must be a non-negative integer, got -<an integer of about {digits} digits>"
            raise InvalidArgument(msg)
        msg = (f"{name} = <an integer of about {digits} digits> is beyond every memory and work "
               f"limit")
        raise TooLarge(msg)
    if result < 0:
        msg = f"{name} must be a non-negative integer, got {result}"
        raise InvalidArgument(msg)
    return result


#: Sizes of more bits than this (about 3,600 digits) are refused by :func:`check_size` with
#: :class:`~catalan.TooLarge` at once: no limit admits them, and CPython refuses to write
#: integers of over 4,300 digits as text.
_HUGE_BITS = 12_000


def check_index_arg(value: object, name: str) -> int:
    """Return ``value`` as an ``int`` (any sign), refusing booleans and non-integers."""
    if isinstance(value, bool):
        msg = f"{name} must be an integer, got {value!r} of type bool"
        raise ArgumentTypeError(msg)
    try:
        return operator.index(value)  # type: ignore[arg-type]
    except TypeError:
        msg = f"{name} must be an integer, got {value!r} of type {type(value).__name__}"
        raise ArgumentTypeError(msg) from None


def check_optional_size(value: object, name: str = "size") -> int | None:
    """``None``, or ``value`` checked by :func:`check_size` (the ``size=`` of the samplers).

    >>> check_optional_size(None), check_optional_size(3)
    (None, 3)
    """
    return None if value is None else check_size(value, name)
