"""A Catalan family of your own: the height sequences of Dyck paths (the "Extending" tutorial).

One module holds the whole family: its error class, the family class (registered by the
``@catalan.register_family`` decorator) and one named bijection that links it to the bijection
graph. Importing the module is all it takes for :func:`catalan.iterate`, :func:`catalan.rank`,
:func:`catalan.sample`, :func:`catalan.convert`, :func:`catalan.verify`, the hypothesis
strategies and :func:`catalan.draw` to know the family.
"""

from __future__ import annotations

from collections.abc import Iterator
from itertools import pairwise

import catalan

__all__ = ["HeightSequence", "InvalidHeights"]


class InvalidHeights(catalan.InvalidObject):
    """Not the height sequence of a Dyck path."""


@catalan.register_family
class HeightSequence(catalan.CatalanObject):
    """The heights h_0 = 0, h_1, ..., h_2n = 0 of a Dyck path after each step, as a tuple.

    Comparing two height sequences lexicographically compares the paths step by step (a higher
    height means an up step where the other path went down), so the canonical order is the
    lexicographic order of the Dyck words: ``_dyck_order = 1``.
    """

    __slots__ = ("heights",)
    _code_slot = "heights"  # the code is stored as is: _from_trusted(heights) comes for free
    family = "height_sequence"
    Invalid = InvalidHeights
    _dyck_order = 1

    def __init__(self, heights: tuple[int, ...] = (0,)) -> None:
        heights = tuple(heights)
        if not heights or heights[0] != 0 or heights[-1] != 0:
            msg = f"{heights!r} must start and end at 0"
            raise InvalidHeights(msg)
        for i, (a, b) in enumerate(pairwise(heights), start=1):
            if abs(b - a) != 1 or b < 0:
                msg = f"entry {i} of {heights!r} is {b!r} after {a!r}"
                raise InvalidHeights(msg)
        object.__setattr__(self, "heights", heights)

    def _code(self) -> tuple[int, ...]:
        return self.heights

    @property
    def size(self) -> int:
        return (len(self.heights) - 1) // 2

    def __str__(self) -> str:
        return " ".join(map(str, self.heights))

    def __repr__(self) -> str:
        return f"HeightSequence({self.heights!r})"

    @classmethod
    def parse(cls, text: str) -> HeightSequence:
        return cls(tuple(int(token) for token in cls._check_text(text).split()))

    def _dyck_word(self) -> tuple[int, ...]:
        return tuple(int(b > a) for a, b in pairwise(self.heights))

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> HeightSequence:
        heights = [0]
        for s in steps:
            heights.append(heights[-1] + (1 if s else -1))
        return cls._from_trusted(tuple(heights))  # valid by construction: no second check

    @classmethod
    def iterate(cls, n: int) -> Iterator[HeightSequence]:
        n = cls._check_n(n)
        return (cls._from_dyck_word(p.steps) for p in catalan.DyckPath.iterate(n))


def heights_to_dyck_path(h: HeightSequence) -> catalan.DyckPath:
    """The Dyck path that climbs through the heights ``h``: an up step where the height grows.

    >>> str(heights_to_dyck_path(HeightSequence((0, 1, 0, 1, 0))))
    '1010'
    """
    return catalan.DyckPath(h._dyck_word())


def dyck_path_to_heights(path: catalan.DyckPath) -> HeightSequence:
    """Inverse of :func:`heights_to_dyck_path`: the heights after each step of ``path``.

    >>> str(dyck_path_to_heights(catalan.DyckPath.parse("1100")))
    '0 1 2 1 0'
    """
    return HeightSequence._from_dyck_word(path.steps)


catalan.register_bijection(catalan.Bijection(
    name="heights", source="height_sequence", target="dyck_path",
    forward=heights_to_dyck_path, inverse=dyck_path_to_heights,
    convention="the path's height after each step", reference="(the Extending tutorial)"))
