"""Families as objects: :func:`family` and the Sage-style collections (``catalan.BinaryTrees(4)``).

``family("binary_tree")`` is the whole family (all sizes); calling it with a size gives the
objects of that size as a sized, iterable, indexable collection whose positions are the ranks
of the canonical order: ``len``, ``in``, ``[k]`` (unrank), ``[a:b]`` (a rank range), ``index``
(rank), ``random``, ``first``, ``last``, with SageMath's names as aliases where they differ
(``cardinality``, ``random_element``, ``rank``, ``unrank``, ``list``). Nothing is enumerated
that is not asked for: ``BinaryTrees(300)[10**100]`` is one unranking.

Every registered family has such a collection, including families registered later: the
Sage-style name is the plural of the class name (``BinaryTrees``, ``DyckPaths``, with Sage's
``DyckWords`` as an alias), or the class attribute ``collection_name`` when a family sets one;
:func:`collection_names` lists them, and ``catalan.<Name>`` finds them.

>>> from catalan import family
>>> trees = family("binary_tree")(4)
>>> trees
binary trees of size 4: 14 objects
>>> len(trees), str(trees[7]), trees.index(trees[7])
(14, '[[.,[.,.]],[.,.]]', 7)
>>> [str(t) for t in trees[:2]]
['[.,[.,[.,[.,.]]]]', '[.,[.,[[.,.],.]]]']
>>> trees.first() == next(iter(trees)), trees.last() == list(trees)[-1]
(True, True)
>>> trees[7] in trees, trees[7] in family("binary_tree")(5)
(True, False)
"""

from __future__ import annotations

from collections.abc import Iterator
from itertools import count as _naturals
from typing import Any

from catalan._checks import check_size, is_integer
from catalan.errors import ArgumentTypeError, InvalidArgument
from catalan.families import FAMILIES, CatalanObject, family_class
from catalan.numbers import catalan_number
from catalan.orders.ranking import iterate_range, rank, unrank
from catalan.samplers.uniform import sample

__all__ = ["Family", "SizedFamily", "collection_names", "family", "family_collection",
           "family_collection_name"]

# Plural forms that are not "class name + s", and Sage's names for our families.
_PLURALS = {"Parentheses": "ParenthesesStrings", "YoungTableau": "YoungTableaux"}
_SAGE_NAMES = {"DyckWords": "dyck_path", "StandardTableaux": "young_tableau"}


def _words(cls: type[CatalanObject]) -> str:
    return cls.family.replace("_", " ")


class Family:
    """One Catalan family, all sizes; ``Family(n)`` is the :class:`SizedFamily` of size ``n``.

    >>> from catalan import DyckPaths
    >>> DyckPaths
    DyckPaths: the family 'dyck_path'
    >>> DyckPaths(3).cardinality(), [str(p) for p in DyckPaths(3)][:2]
    (5, ['101010', '101100'])
    """

    __slots__ = ("object_class",)
    object_class: type[CatalanObject]

    def __init__(self, family: str | type[CatalanObject]) -> None:
        object.__setattr__(self, "object_class", family_class(family))

    def __setattr__(self, name: str, value: object) -> None:
        msg = f"Family objects are immutable; cannot set {name!r}"
        raise AttributeError(msg)

    @property
    def name(self) -> str:
        """The family's registry name (``"binary_tree"``)."""
        return self.object_class.family

    def __call__(self, n: int) -> SizedFamily:
        """The objects of size ``n``."""
        return SizedFamily(self.object_class, n)

    def __iter__(self) -> Iterator[CatalanObject]:
        """Every object of every size: size 0, then 1, 2, ... (endless, as Sage's ``BinaryTrees()``)."""
        for n in _naturals():
            yield from self.object_class.iterate(n)

    def __contains__(self, obj: object) -> bool:
        return isinstance(obj, self.object_class)

    def parse(self, text: str) -> CatalanObject:
        """An object from its text form (:func:`catalan.parse`)."""
        return self.object_class.parse(text)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Family) and other.object_class is self.object_class

    def __hash__(self) -> int:
        return hash(("Family", self.name))

    def __repr__(self) -> str:
        return f"{family_collection_name(self.object_class)}: the family {self.name!r}"

    def __reduce__(self) -> tuple:
        return (Family, (self.name,))


class SizedFamily:
    """The objects of one size of one family, indexed by rank in the canonical order.

    >>> from catalan import BinaryTrees
    >>> B = BinaryTrees(4)
    >>> B.cardinality(), str(B.unrank(7)), B.rank(B[7]), str(B.random_element(rng=1))
    (14, '[[.,[.,.]],[.,.]]', 7, '[.,[.,[[.,.],.]]]')
    >>> B[-1] == B.last(), len(B[3:10:2])
    (True, 4)
    """

    __slots__ = ("n", "object_class")
    object_class: type[CatalanObject]
    n: int

    def __init__(self, family: str | type[CatalanObject], n: int) -> None:
        object.__setattr__(self, "object_class", family_class(family))
        object.__setattr__(self, "n", check_size(n, "n"))

    def __setattr__(self, name: str, value: object) -> None:
        msg = f"SizedFamily objects are immutable; cannot set {name!r}"
        raise AttributeError(msg)

    @property
    def family(self) -> Family:
        """The whole family (all sizes)."""
        return Family(self.object_class)

    def cardinality(self) -> int:
        """The number of objects, the Catalan number ``C_n`` (any size, unlike ``len``)."""
        return catalan_number(self.n)

    def __len__(self) -> int:
        total = catalan_number(self.n)
        if total.bit_length() >= 63:
            msg = (f"{_words(self.object_class)}s of size {self.n}: {total:,} objects, more than "
                   f"len() can return; use .cardinality()")
            raise OverflowError(msg)
        return total

    def __bool__(self) -> bool:
        return True  # C_n >= 1 for every n

    def __iter__(self) -> Iterator[CatalanObject]:
        return self.object_class.iterate(self.n)

    def __contains__(self, obj: object) -> bool:
        return isinstance(obj, self.object_class) and obj.size == self.n

    def __getitem__(self, key: int | slice) -> Any:
        """``[k]``: the object of rank ``k`` (negative counts from the end); ``[a:b:c]``: a list."""
        if isinstance(key, slice):
            start, stop, step = key.indices(self.cardinality())
            if step == 1:
                return list(iterate_range(self.object_class, self.n, start, max(start, stop)))
            return [self[i] for i in range(start, stop, step)]
        if not is_integer(key):
            msg = (f"{self!r} is indexed by rank (an integer or a slice), got "
                   f"{type(key).__name__}: {key!r}")
            raise ArgumentTypeError(msg)
        return unrank(self.object_class, self.n, int(key))

    def index(self, obj: CatalanObject) -> int:
        """The rank of ``obj``: its position in the canonical order (:func:`catalan.rank`)."""
        if obj not in self:
            shown = repr(obj) if len(repr(obj)) <= 60 else f"{repr(obj)[:57]}..."
            msg = f"{shown} is not one of the {self!r}"
            raise InvalidArgument(msg)
        return rank(obj)

    def random(self, *, rng: Any = None) -> CatalanObject:
        """A uniformly random object (:func:`catalan.sample`); ``rng`` as numpy's ``default_rng``."""
        return sample(self.object_class, self.n, rng=rng)  # type: ignore[return-value]

    def first(self) -> CatalanObject:
        """The first object of the canonical order."""
        return self[0]  # type: ignore[no-any-return]

    def last(self) -> CatalanObject:
        """The last object of the canonical order."""
        return self[-1]  # type: ignore[no-any-return]

    def list(self) -> list[CatalanObject]:
        """Every object, in the canonical order (Sage's ``list()``)."""
        return list(self)

    # SageMath's names
    rank = index
    unrank = __getitem__
    random_element = random

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, SizedFamily) and other.object_class is self.object_class
                and other.n == self.n)

    def __hash__(self) -> int:
        return hash(("SizedFamily", self.object_class.family, self.n))

    def __repr__(self) -> str:
        total = self.cardinality()
        shown = f"{total:,}" if total < 10**15 else f"about {total:.3e}"
        noun = "object" if total == 1 else "objects"
        return f"{_words(self.object_class)}s of size {self.n}: {shown} {noun}"

    def __reduce__(self) -> tuple:
        return (SizedFamily, (self.object_class.family, self.n))


def family(name: str | type[CatalanObject], n: int | None = None) -> Family | SizedFamily:
    """The family ``name`` as an object: all sizes, or the objects of size ``n``.

    >>> family("dyck_path")
    DyckPaths: the family 'dyck_path'
    >>> family("dyck_path", 10)[4861] == family("dyck_path")(10)[4861]
    True
    """
    fam = Family(name)
    return fam if n is None else fam(n)


def family_collection_name(cls: type[CatalanObject]) -> str:
    """The Sage-style name of a family class's collection: ``BinaryTree`` -> ``BinaryTrees``."""
    own = cls.__dict__.get("collection_name")
    if isinstance(own, str):
        return own
    return _PLURALS.get(cls.__name__, f"{cls.__name__}s")


def collection_names() -> dict[str, str]:
    """Every Sage-style collection name, ``{name: family}``, for the registered families.

    >>> collection_names()["BinaryTrees"], collection_names()["DyckWords"]
    ('binary_tree', 'dyck_path')
    """
    names = {family_collection_name(cls): name for name, cls in FAMILIES.items()}
    names.update({alias: fam for alias, fam in _SAGE_NAMES.items()
                  if fam in FAMILIES and alias not in names})
    return names


def family_collection(name: str) -> Family:
    """The :class:`Family` called ``name`` in Sage style (``"BinaryTrees"``); KeyError if none."""
    return Family(collection_names()[name])
