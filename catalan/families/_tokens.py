"""The text form shared by the families written as integers: ``"2,1,3"`` or ``"2 1 3"``."""

from __future__ import annotations

from catalan._checks import MAX_TOKEN_DIGITS, natural_token_value

__all__ = ["parse_integers"]


def parse_integers(text: str, error: type[ValueError], kind: str) -> list[int]:
    """The entries of ``text`` (commas and/or ASCII spaces between them; ``""`` has none).

    Each entry is written in ASCII digits, at most ``MAX_TOKEN_DIGITS`` of them; the first
    that is not raises ``error`` naming its position and saying the entries are ``kind``
    (``"positive"``, ``"non-negative"``) integers. The caller checks the values themselves.

    >>> parse_integers("2, 1 3", ValueError, "positive")
    [2, 1, 3]
    >>> parse_integers("2,x", ValueError, "positive")
    Traceback (most recent call last):
    ...
    ValueError: entry 1 of '2,x' is 'x'; entries are positive integers (ASCII digits, at most 20 of them)
    """
    values = []
    for i, token in enumerate(text.replace(",", " ").split()):
        value = natural_token_value(token)
        if value is None:
            msg = (f"entry {i} of {text!r} is {token!r}; entries are {kind} integers "
                   f"(ASCII digits, at most {MAX_TOKEN_DIGITS} of them)")
            raise error(msg)
        values.append(value)
    return values
