"""The text forms shared by several families: integers ``"2,1,3"``, pairs ``"1-4 2-3"``."""

from __future__ import annotations

import re

from catalan._checks import MAX_TOKEN_DIGITS, natural_token_value

__all__ = ["parse_arcs", "parse_integers"]

_PAIR = re.compile(r"([0-9]+)-([0-9]+)\Z")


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


def parse_arcs(body: str, error: type[ValueError], noun: str = "arc", text: str | None = None
               ) -> list[tuple[int, int]]:
    """The pairs of ``"1-4 2-3 5-6"`` (separated by spaces and/or commas), or ``error``.

    The message names the pair's position, calling it ``noun`` (``"arc"``, ``"diagonal"``), and
    quotes ``text`` (the whole input, of which ``body`` is the part that holds the pairs; by
    default ``body`` itself). The caller checks the values themselves.

    >>> parse_arcs("1-2, 3-4", ValueError)
    [(1, 2), (3, 4)]
    >>> parse_arcs("0-2 0_3", ValueError, "diagonal", "5-gon: 0-2 0_3")
    Traceback (most recent call last):
    ...
    ValueError: diagonal 1 of '5-gon: 0-2 0_3' is '0_3'; write diagonals as i-j
    """
    whole = body if text is None else text
    pairs = []
    for k, token in enumerate(body.replace(",", " ").split()):
        match = _PAIR.match(token)
        if match is None:
            msg = f"{noun} {k} of {whole!r} is {token!r}; write {noun}s as i-j"
            raise error(msg)
        i, j = natural_token_value(match.group(1)), natural_token_value(match.group(2))
        if i is None or j is None:
            msg = f"{noun} {k} of {whole!r} has an end of more than {MAX_TOKEN_DIGITS} digits"
            raise error(msg)
        pairs.append((i, j))
    return pairs
