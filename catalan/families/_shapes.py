"""Two shapes several families share: "the code is the Dyck word", and "an integer sequence".

:class:`DyckCoded` serves the families that store their Dyck word (1 up, 0 down) beside their
own description and use that word as the code (``==``, ``hash``, ``<``), the ``_dyck_word`` hook
(``_dyck_order = +1``) and the canonical order (lexicographic, 0 < 1): the noncrossing and
nonnesting partitions and matchings, the parallelogram polyominoes and the 231-avoiding
permutations. :class:`IntegerSequence` serves the families written as a tuple of integers
``values`` (``"2,1,3"``): the area sequences and the pattern-avoiding permutations.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any, ClassVar, TypeVar

from catalan.families._base import CatalanObject, trusted_factory
from catalan.families._tokens import parse_integers
from catalan.families.words import balanced_words

__all__ = ["DyckCoded", "IntegerSequence"]

T = TypeVar("T", bound=CatalanObject)


class DyckCoded(CatalanObject):
    """A family whose code is its Dyck word, kept in the slot ``_word``.

    A subclass declares the slots ``(_word, <shape>)``, names the second in :attr:`_shape_slot`
    and gives :meth:`_shape_from_word` (a staticmethod: the family's own description of a trusted
    Dyck word). The class then gets the trusted constructor (the code *is* the Dyck word, so
    ``_from_trusted`` is ``_from_dyck_word``), ``size`` (half the word's length) and ``iterate``
    (the Dyck words in lexicographic order, each decoded once, O(n) per object).
    """

    __slots__ = ()
    _word: tuple[int, ...]

    #: The slot holding the family's own description (``"blocks"``, ``"arcs"``, ...).
    _shape_slot: ClassVar[str | None] = None
    #: ``make(shape, word)``, the trusted factory of the two slots (made for each subclass).
    _make: ClassVar[Callable[[Any, tuple[int, ...]], Any]]

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if cls._shape_slot is not None:
            cls._make = staticmethod(trusted_factory(cls, cls._shape_slot, "_word"))  # type: ignore[assignment]

    @staticmethod
    def _shape_from_word(steps: tuple[int, ...]) -> Any:  # pragma: no cover - abstract
        raise NotImplementedError

    def _code(self) -> tuple[int, ...]:
        return self._word

    def _dyck_word(self) -> tuple[int, ...]:
        return self._word

    @classmethod
    def _from_dyck_word(cls: type[T], steps: tuple[int, ...]) -> T:
        steps = tuple(steps)
        return cls._make(cls._shape_from_word(steps), steps)  # type: ignore[attr-defined]

    _from_trusted = _from_dyck_word  # the code is the Dyck word itself

    @property
    def size(self) -> int:
        """n: half the length of the Dyck word."""
        return len(self._word) // 2

    @classmethod
    def iterate(cls: type[T], n: int) -> Iterator[T]:
        """Yield every object of size ``n`` in canonical order (lexicographic Dyck words)."""
        n = cls._check_n(n)  # type: ignore[attr-defined]
        return map(cls._from_dyck_word, balanced_words(n, (0,), -1, (1,), ()))


class IntegerSequence(CatalanObject):
    """A family written as the tuple of integers ``values``: size, text form, ``repr`` and ``parse``.

    ``str`` joins the entries with commas (``"2,1,3"``); :meth:`parse` takes commas and/or
    spaces between entries (``""`` is n = 0), each entry ASCII digits, and refuses the first
    entry that is not with the family's ``Invalid`` error, saying the entries are
    :attr:`_entry_kind` integers; the constructor checks the values themselves.
    """

    __slots__ = ()
    values: tuple[int, ...]

    #: How the entries are described when one is not an integer: "positive" or "non-negative".
    _entry_kind: ClassVar[str] = "positive"

    @property
    def size(self) -> int:
        """n: the number of entries."""
        return len(self.values)

    def __str__(self) -> str:
        return ",".join(map(str, self.values))

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.values!r})"

    @classmethod
    def parse(cls: type[T], text: str) -> T:
        """Build from ``"2,1,3"`` (commas and/or spaces between entries; ``""`` is n = 0)."""
        entries = parse_integers(cls._check_text(text), cls.Invalid, cls._entry_kind)  # type: ignore[attr-defined]
        return cls(entries)  # type: ignore[call-arg]
