"""Parallelogram polyominoes: cells in columns whose bottoms and tops both weakly rise."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from catalan._checks import MAX_TOKEN_DIGITS, is_integer, natural_token_value
from catalan.errors import InvalidObject
from catalan.families._shapes import DyckCoded

__all__ = ["InvalidParallelogramPolyomino", "ParallelogramPolyomino", "columns_to_dyck",
           "dyck_to_columns"]


class InvalidParallelogramPolyomino(InvalidObject):
    """Data that does not describe a parallelogram polyomino."""


def columns_to_dyck(columns: Sequence[tuple[int, int]]) -> tuple[int, ...]:
    """The Dyck word whose peaks are the column heights and valleys the overlaps less one. O(n).

    Column i (cells in rows ``b_i..t_i``) has height ``h_i = t_i - b_i + 1``; consecutive
    columns share ``o_i = t_i - b_{i+1} + 1 >= 1`` rows. The word rises to ``h_1``, falls to
    ``o_1 - 1``, rises to ``h_2``, ..., and falls to 0 from ``h_k``: semilength
    ``width + height - 1``. ``columns`` is trusted.

    >>> columns_to_dyck(((0, 1), (1, 2)))
    (1, 1, 0, 0, 1, 1, 0, 0)
    """
    out: list[int] = []
    low = 0  # the valley height before the column
    k = len(columns)
    for i, (b, t) in enumerate(columns):
        h = t - b + 1
        out.extend((1,) * (h - low))
        low = t - columns[i + 1][0] if i + 1 < k else 0  # o_i - 1
        out.extend((0,) * (h - low))
    return tuple(out)


def dyck_to_columns(steps: Sequence[int]) -> tuple[tuple[int, int], ...]:
    """Inverse of :func:`columns_to_dyck`: peaks give the heights, valleys the overlaps. O(n).

    >>> dyck_to_columns((1, 1, 0, 1, 0, 0))
    ((0, 1), (0, 1))
    """
    columns: list[tuple[int, int]] = []
    height = 0
    bottom = 0
    m = len(steps)
    peak = 0
    for t, s in enumerate(steps):
        if s:
            height += 1
            if t + 1 == m or not steps[t + 1]:
                peak = height
            continue
        height -= 1
        if t + 1 == m or steps[t + 1]:  # a valley (or the end): close the column
            top = bottom + peak - 1
            columns.append((bottom, top))
            bottom = top - height  # shares height + 1 rows with the next column
    return tuple(columns)


class ParallelogramPolyomino(DyckCoded):
    """A parallelogram polyomino: columns of cells, left to right, whose bottoms and tops weakly
    rise and where neighbouring columns share at least one row.

    Equivalently, the cells between two north/east lattice paths from (0, 0) to (w, h) that
    meet only at their ends. Size n = semiperimeter - 1 = ``width + height - 1``; the empty
    polyomino is the one of size 0. There are ``C_n`` of each size.

    Parameters
    ----------
    columns : iterable of (int, int)
        The rows ``(bottom, top)`` (inclusive) of each column, left to right; the first bottom
        is 0.

    Raises
    ------
    InvalidParallelogramPolyomino
        Naming the column and the rule it breaks.

    Notes
    -----
    Canonical order: the lexicographic order (0 < 1) of the code, the Dyck word whose peak
    heights are the column heights and whose valleys are the overlaps less one
    (:func:`columns_to_dyck`; ``_dyck_order = +1``). Text form: the columns as ``bottom..top``,
    e.g. ``"0..1 1..2"``; ``""`` for n = 0.

    Reference: Delest and Viennot, "Algebraic languages and polyominoes enumeration", Theoret.
    Comput. Sci. 34 (1984); Stanley, *Catalan Numbers* (2015); SageMath's
    ``ParallelogramPolyominoes``.

    Examples
    --------
    >>> p = ParallelogramPolyomino([(0, 1), (1, 2)])
    >>> str(p), p.size, p.width, p.height, p.area
    ('0..1 1..2', 4, 2, 3, 4)
    >>> [str(q) for q in ParallelogramPolyomino.iterate(2)]
    ['0..0 0..0', '0..1']
    >>> ParallelogramPolyomino([(0, 1), (2, 3)])
    Traceback (most recent call last):
    ...
    catalan.families.polyomino.InvalidParallelogramPolyomino: column 1 is 2..3 and column 0 is 0..1: neighbouring columns share at least one row
    """

    __slots__ = ("_word", "columns")
    family = "parallelogram_polyomino"
    Invalid = InvalidParallelogramPolyomino
    _shape_slot = "columns"
    _shape_from_word = staticmethod(dyck_to_columns)
    columns: tuple[tuple[int, int], ...]
    _word: tuple[int, ...]

    def __init__(self, columns: Iterable[tuple[int, int]] = ()) -> None:
        cols = []
        for i, item in enumerate(columns):
            try:
                b, t = item
            except (TypeError, ValueError):
                msg = f"column {i} is {item!r}, not a pair (bottom, top) of integers"
                raise InvalidParallelogramPolyomino(msg) from None
            if not (is_integer(b) and is_integer(t)):
                msg = f"column {i} is {item!r}; its rows must be integers"
                raise InvalidParallelogramPolyomino(msg)
            b, t = int(b), int(t)
            if t < b:
                msg = f"column {i} is {b}..{t}; its top row is below its bottom row"
                raise InvalidParallelogramPolyomino(msg)
            if not cols:
                if b != 0:
                    msg = f"column 0 starts at row {b}; the first column starts at row 0"
                    raise InvalidParallelogramPolyomino(msg)
            else:
                pb, pt = cols[-1]
                if b < pb or t < pt:
                    msg = (f"column {i} is {b}..{t} and column {i - 1} is {pb}..{pt}: bottoms and "
                           "tops rise weakly from left to right")
                    raise InvalidParallelogramPolyomino(msg)
                if b > pt:
                    msg = (f"column {i} is {b}..{t} and column {i - 1} is {pb}..{pt}: neighbouring "
                           "columns share at least one row")
                    raise InvalidParallelogramPolyomino(msg)
            cols.append((b, t))
        canonical = tuple(cols)
        object.__setattr__(self, "columns", canonical)
        object.__setattr__(self, "_word", columns_to_dyck(canonical))

    @property
    def width(self) -> int:
        """The number of columns."""
        return len(self.columns)

    @property
    def height(self) -> int:
        """The number of rows (0 if empty)."""
        return self.columns[-1][1] + 1 if self.columns else 0

    @property
    def area(self) -> int:
        """The number of cells."""
        return sum(t - b + 1 for b, t in self.columns)

    def __str__(self) -> str:
        return " ".join(f"{b}..{t}" for b, t in self.columns)

    def __repr__(self) -> str:
        return f"ParallelogramPolyomino({self.columns!r})"

    @classmethod
    def parse(cls, text: str) -> ParallelogramPolyomino:
        """Build from ``"0..1 1..2"`` (columns ``bottom..top`` separated by spaces or commas).

        >>> ParallelogramPolyomino.parse("0..0, 0..2").height
        3
        """
        text = cls._check_text(text)
        cols = []
        for i, token in enumerate(text.replace(",", " ").split()):
            parts = token.split("..")
            values = [natural_token_value(p) for p in parts] if len(parts) == 2 else [None]
            if None in values:
                msg = (f"column {i} of {text!r} is {token!r}; write columns as bottom..top "
                       f"(non-negative integers of at most {MAX_TOKEN_DIGITS} digits)")
                raise InvalidParallelogramPolyomino(msg)
            cols.append(tuple(values))
        return cls(cols)
