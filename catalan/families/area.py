"""Area sequences of Dyck paths, also called Catalan words: ``a_1 = 0``, ``0 <= a_{i+1} <= a_i + 1``."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence

from catalan._checks import is_integer
from catalan.families._shapes import IntegerSequence
from catalan.families.words import InvalidDyckPath, balanced_words

__all__ = ["AreaSequence", "InvalidAreaSequence", "area_to_dyck_word", "check_area_sequence",
           "dyck_word_to_area"]


class InvalidAreaSequence(InvalidDyckPath):
    """A sequence that is not the area sequence of a Dyck path (a Catalan word)."""


def dyck_word_to_area(steps: Sequence[int]) -> tuple[int, ...]:
    """The area sequence of a Dyck word: the height before each up step. O(n).

    >>> dyck_word_to_area((1, 1, 0, 1, 0, 1, 0, 0))
    (0, 1, 1, 1)
    """
    out = []
    height = 0
    for step in steps:
        if step:
            out.append(height)
            height += 1
        else:
            height -= 1
    return tuple(out)


def area_to_dyck_word(values: Sequence[int]) -> tuple[int, ...]:
    """Inverse of :func:`dyck_word_to_area`: an up step, then ``a_i + 1 - a_{i+1}`` down steps. O(n).

    >>> area_to_dyck_word((0, 1, 1, 1))
    (1, 1, 0, 1, 0, 1, 0, 0)
    """
    steps: list[int] = []
    n = len(values)
    for i, a in enumerate(values):
        after = values[i + 1] if i + 1 < n else 0
        steps.append(1)
        steps.extend((0,) * (a + 1 - after))
    return tuple(steps)


def check_area_sequence(values: tuple, name: str = "the area sequence") -> tuple[int, ...]:
    """``values`` as a tuple of ints if it is an area sequence, else :class:`InvalidAreaSequence`.

    The message names the first entry that is not an integer, or breaks ``a_1 = 0`` or
    ``0 <= a_{i+1} <= a_i + 1``. O(n).
    """
    for i, a in enumerate(values):
        if not is_integer(a):
            msg = f"entry {i} of {name} {values!r} is {a!r}; entries are integers"
            raise InvalidAreaSequence(msg)
        top = values[i - 1] + 1 if i else 0
        if not 0 <= a <= top:
            rule = "the first entry is 0" if not i else "one more than the entry before at most"
            shown = repr(values) if len(values) <= 30 else f"of length {len(values)}"
            msg = f"entry {i} of {name} {shown} is {a}; it must lie in 0..{top} ({rule})"
            raise InvalidAreaSequence(msg)
    return tuple(int(a) for a in values)


class AreaSequence(IntegerSequence):
    """An area sequence (Catalan word) ``(a_1, ..., a_n)``: ``a_1 = 0``, ``0 <= a_{i+1} <= a_i + 1``.

    ``a_i`` is the number of whole cells in row i between a Dyck path (north/east, above the
    diagonal) and the diagonal: the height of the path before its i-th up step. The sum is the
    area.

    Parameters
    ----------
    values : iterable of int
        The entries ``a_1, ..., a_n``.

    Raises
    ------
    InvalidAreaSequence
        Naming the first entry that is not an integer or breaks the rule.

    Notes
    -----
    Canonical order: the lexicographic order of :attr:`values`, the code; the Dyck word
    (:func:`area_to_dyck_word`) keeps it. Text form: the entries separated by commas, ``""``
    for n = 0 (:meth:`parse` also takes spaces). Reference: Haglund, *The q,t-Catalan Numbers and the Space of Diagonal
    Harmonics*, AMS (2008), chapter 1; Baril, Kirgizov and Vajnovszki, "Descent distribution on
    Catalan words avoiding a pattern of length at most three", Discrete Math. 341 (2018)
    (Catalan words).

    Examples
    --------
    >>> AreaSequence.parse("0 1 1")
    AreaSequence((0, 1, 1))
    >>> [str(a) for a in AreaSequence.iterate(3)]
    ['0,0,0', '0,0,1', '0,1,0', '0,1,1', '0,1,2']
    >>> AreaSequence((0, 2))
    Traceback (most recent call last):
    ...
    catalan.families.area.InvalidAreaSequence: entry 1 of the area sequence (0, 2) is 2; it must lie in 0..1 (one more than the entry before at most)
    """

    __slots__ = ("values",)
    _code_slot = "values"
    _entry_kind = "non-negative"
    family = "area_sequence"
    Invalid = InvalidAreaSequence
    values: tuple[int, ...]

    def __init__(self, values: Iterable[int] = ()) -> None:
        object.__setattr__(self, "values", check_area_sequence(tuple(values)))

    def _code(self) -> tuple[int, ...]:
        return self.values

    def _dyck_word(self) -> tuple[int, ...]:
        return area_to_dyck_word(self.values)

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> AreaSequence:
        return cls._from_trusted(dyck_word_to_area(steps))

    @classmethod
    def iterate(cls, n: int) -> Iterator[AreaSequence]:
        """Yield every area sequence of length n in lexicographic order."""
        n = cls._check_n(n)
        return map(cls._from_dyck_word, balanced_words(n, (0,), -1, (1,), ()))
