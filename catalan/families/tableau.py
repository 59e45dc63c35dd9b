"""Standard Young tableaux of the two-row rectangular shape (n, n)."""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator, Sequence

from catalan._checks import MAX_TOKEN_DIGITS, is_integer, natural_token_value
from catalan.errors import InvalidObject
from catalan.families._base import CatalanObject
from catalan.families.words import balanced_words

__all__ = ["InvalidYoungTableau", "YoungTableau"]

_ROWS = re.compile(r"([^/]*)/([^/]*)\Z")


class InvalidYoungTableau(InvalidObject):
    """Data that is not a standard Young tableau of shape (n, n)."""


def _rows_from_word(steps: Sequence[int]) -> tuple[tuple[int, ...], tuple[int, ...]]:
    top = []
    bottom = []
    for i, s in enumerate(steps, start=1):
        (top if s else bottom).append(i)
    return tuple(top), tuple(bottom)


class YoungTableau(CatalanObject):
    """A standard Young tableau of shape (n, n): 1..2n in two rows of n, rows and columns increasing.

    Parameters
    ----------
    rows : pair of iterables of int
        The top row and the bottom row (English notation: the top row holds 1).

    Raises
    ------
    InvalidYoungTableau
        Naming the row and column of the offending entry: not an integer, outside 1..2n, repeated,
        not larger than its left neighbour, or not larger than the entry above it; or rows of
        different lengths, or not exactly two rows.

    Notes
    -----
    Canonical order: lexicographic on :attr:`rows` (the top row decides, since it determines the
    bottom one). The ``_dyck_word`` hook writes an up step for each entry of the top row and a
    down step for each entry of the bottom row, reading 1..2n; it *reverses* the order
    (``_dyck_order = -1``): at the first difference of two top rows, the smaller entry is an up
    step in the first word where the second has a down step. Validation is O(n).

    Text form: the rows separated by ``/``, entries by spaces, e.g. ``"1 2 4 / 3 5 6"``; n = 0 is
    ``"/"``. :meth:`parse` also accepts commas.

    Examples
    --------
    >>> t = YoungTableau([(1, 2, 4), (3, 5, 6)])
    >>> str(t), t.size
    ('1 2 4 / 3 5 6', 3)
    >>> [str(u) for u in YoungTableau.iterate(2)]
    ['1 2 / 3 4', '1 3 / 2 4']
    >>> YoungTableau([(1, 4), (2, 3)])
    Traceback (most recent call last):
    ...
    catalan.families.tableau.InvalidYoungTableau: column 1 (0-based) is not increasing: 3 is below 4
    """

    __slots__ = ("rows",)
    _code_slot = "rows"
    family = "young_tableau"
    Invalid = InvalidYoungTableau
    rows: tuple[tuple[int, ...], tuple[int, ...]]

    def __init__(self, rows: Iterable[Iterable[int]] = ((), ())) -> None:
        try:
            got = [tuple(r) for r in rows]
        except TypeError:
            msg = f"{rows!r} is not a pair of rows of integers"
            raise InvalidYoungTableau(msg) from None
        if len(got) != 2:
            msg = f"a tableau of shape (n, n) has 2 rows, got {len(got)}"
            raise InvalidYoungTableau(msg)
        top, bottom = got
        if len(top) != len(bottom):
            msg = f"the rows have lengths {len(top)} and {len(bottom)}; the shape (n, n) needs equal rows"
            raise InvalidYoungTableau(msg)
        m = 2 * len(top)
        seen = [None] * (m + 1)
        clean = []
        for name, row in (("top", top), ("bottom", bottom)):
            out = []
            for c, x in enumerate(row):
                if not is_integer(x):
                    msg = f"the entry at column {c} (0-based) of the {name} row is {x!r}, not an integer"
                    raise InvalidYoungTableau(msg)
                if not 1 <= x <= m:
                    msg = f"the entry at column {c} (0-based) of the {name} row is {x}, outside 1..{m}"
                    raise InvalidYoungTableau(msg)
                if seen[x] is not None:
                    msg = f"{x} appears twice: in the {seen[x]} and at column {c} (0-based) of the {name} row"
                    raise InvalidYoungTableau(msg)
                seen[x] = f"{name} row"  # type: ignore[call-overload]
                if out and x < out[-1]:
                    msg = f"the {name} row is not increasing at column {c} (0-based): {x} follows {out[-1]}"
                    raise InvalidYoungTableau(msg)
                out.append(int(x))
            clean.append(tuple(out))
        for c, (a, b) in enumerate(zip(*clean)):
            if b < a:
                msg = f"column {c} (0-based) is not increasing: {b} is below {a}"
                raise InvalidYoungTableau(msg)
        object.__setattr__(self, "rows", (clean[0], clean[1]))

    def _code(self) -> tuple[tuple[int, ...], tuple[int, ...]]:
        return self.rows

    _dyck_order = -1

    def _dyck_word(self) -> tuple[int, ...]:
        top, bottom = self.rows
        out = [0] * (len(top) + len(bottom))
        for i in top:
            out[i - 1] = 1
        return tuple(out)

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> YoungTableau:
        return YoungTableau._from_trusted(_rows_from_word(steps))

    @property
    def size(self) -> int:
        """n: the length of each row."""
        return len(self.rows[0])

    def __str__(self) -> str:
        top, bottom = self.rows
        return f"{' '.join(map(str, top))} / {' '.join(map(str, bottom))}".strip()

    def __repr__(self) -> str:
        return f"YoungTableau({self.rows!r})"

    @classmethod
    def parse(cls, text: str) -> YoungTableau:
        """Build from ``"1 2 4 / 3 5 6"`` (entries separated by spaces and/or commas).

        >>> YoungTableau.parse("1,3/2,4").rows
        ((1, 3), (2, 4))
        >>> YoungTableau.parse("1 2 3 4")
        Traceback (most recent call last):
        ...
        catalan.families.tableau.InvalidYoungTableau: '1 2 3 4' is not two rows separated by '/', e.g. '1 2 / 3 4'
        """
        text = cls._check_text(text)
        match = _ROWS.match(text)
        if match is None:
            msg = f"{text!r} is not two rows separated by '/', e.g. '1 2 / 3 4'"
            raise InvalidYoungTableau(msg)
        rows = []
        for name, part in zip(("top", "bottom"), match.groups()):
            row = []
            for c, token in enumerate(part.replace(",", " ").split()):
                value = natural_token_value(token)
                if value is None:
                    msg = f"entry {c} of the {name} row of {text!r} is {token!r}; entries are positive integers (ASCII digits, at most {MAX_TOKEN_DIGITS} of them)"
                    raise InvalidYoungTableau(msg)
                row.append(value)
            rows.append(row)
        return cls(rows)

    @classmethod
    def iterate(cls, n: int) -> Iterator[YoungTableau]:
        """Yield every standard tableau of shape (n, n), lexicographically by rows."""
        n = cls._check_n(n)
        # Dyck words in decreasing lexicographic order (1 before 0) give increasing top rows.
        return map(cls._from_dyck_word, balanced_words(n, (1,), 1, (0,), ()))


