"""The protocol shared by every Catalan family class.

A family object is immutable, hashable and totally ordered. Each class provides a *code*: a tuple
(or string) that determines the object and whose lexicographic order is the family's canonical
order. Equality, hashing and comparisons all go through the code, so they are iterative and cost
O(n) whatever the shape of the object.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Iterable, Iterator
from itertools import chain, repeat
from typing import Any, ClassVar, TypeVar

from catalan.errors import ArgumentTypeError, InvalidObject
from catalan.limits import check_object_size
from catalan.numbers import catalan_number

__all__ = ["NOTEBOOK_MAX_SIZE", "CatalanObject", "batch_factory", "set_renderer", "trusted_factory"]

T = TypeVar("T", bound="CatalanObject")

# The display protocol: the modules that know how to draw (catalan.display.drawing, catalan.display.latex,
# catalan.display.ascii_art, above this floor) register their renderers here when catalan is imported,
# so the objects' display methods need no upward import.
_RENDERERS: dict[str, Callable[..., Any]] = {}

#: Jupyter's ``_repr_svg_``/``_repr_png_`` return None (Jupyter then shows the ``repr``) above
#: this size, so that displaying a huge object does not stall a notebook; call
#: :func:`catalan.draw` or :func:`catalan.display.drawing.to_svg` directly for those.
NOTEBOOK_MAX_SIZE = 5000


def set_renderer(kind: str, func: Callable[..., Any]) -> None:
    """Register ``func(obj, **options)`` as the ``kind`` renderer ("svg", "png", "latex", "ascii")."""
    _RENDERERS[kind] = func


def _render(kind: str, obj: CatalanObject, **options: Any) -> Any:
    try:
        func = _RENDERERS[kind]
    except KeyError:
        msg = f"no {kind} renderer is registered (they are registered by 'import catalan')"
        raise RuntimeError(msg) from None
    return func(obj, **options)


class CatalanObject:
    """Base class of the Catalan families: comparisons, hashing, counting and the text protocol.

    Subclasses set the class attributes :attr:`family` (the registry name) and :attr:`Invalid`
    (the family's :class:`ValueError` subclass) and implement ``_code``, ``size``, ``__str__``,
    ``parse`` and ``iterate``, and the Dyck-word hooks ``_dyck_word`` / ``_from_dyck_word``.

    **The trusted constructor.** The public constructors validate their input. Code whose output
    is valid by construction (enumeration, bijections, samplers) builds objects with
    ``cls._from_trusted(code)`` instead: the object whose :meth:`_code` is ``code``, without
    validation, so that ``type(x)._from_trusted(x._code()) == x`` for every object ``x``. It is
    internal to :mod:`catalan` (the underscore marks it so; it is never a public way to build an
    invalid object) and it is the one such convention of every family. A family whose code is
    stored as it is in one slot names that slot in :attr:`_code_slot`, and the class gets a
    one-call factory (:func:`trusted_factory`) as ``_from_trusted``; any other family overrides
    ``_from_trusted`` (a classmethod).
    """

    __slots__ = ()

    family: ClassVar[str]
    Invalid: ClassVar[type[InvalidObject]]

    #: The slot that stores the code as is, or None (see "The trusted constructor" above).
    _code_slot: ClassVar[str | None] = None

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if cls._code_slot is not None and "_from_trusted" not in cls.__dict__:
            cls._from_trusted = staticmethod(trusted_factory(cls, cls._code_slot))  # type: ignore[method-assign]

    @classmethod
    def _from_trusted(cls: type[T], code: Any) -> T:  # pragma: no cover - abstract
        """The object whose code is ``code``, built without validation (internal)."""
        msg = (f"{cls.__name__} declares no trusted constructor: set _code_slot or override "
               "_from_trusted")
        raise NotImplementedError(msg)

    # -- the code: identity and order -------------------------------------------------------
    def _code(self) -> Any:  # pragma: no cover - abstract
        raise NotImplementedError

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return bool(self._code() == other._code())  # type: ignore[attr-defined]

    def __ne__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return bool(self._code() != other._code())  # type: ignore[attr-defined]

    def __lt__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return bool(self._code() < other._code())  # type: ignore[attr-defined]

    def __le__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return bool(self._code() <= other._code())  # type: ignore[attr-defined]

    def __gt__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return bool(self._code() > other._code())  # type: ignore[attr-defined]

    def __ge__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return bool(self._code() >= other._code())  # type: ignore[attr-defined]

    def __hash__(self) -> int:
        return hash((self.family, self._code()))

    # -- the Dyck-word hooks ----------------------------------------------------------------
    #: +1 when ``_dyck_word`` maps the canonical order onto the lexicographic order of Dyck words
    #: (0 < 1), -1 when it reverses it. Ranking, unranking, uniform sampling and the hypothesis
    #: strategies of every family are built on this order (anti-)isomorphism.
    _dyck_order: ClassVar[int] = 1

    def _dyck_word(self) -> tuple[int, ...]:  # pragma: no cover - abstract
        """The Dyck word (1 up, 0 down; length 2n) of the order (anti-)isomorphism."""
        raise NotImplementedError

    @classmethod
    def _from_dyck_word(cls: type[T], steps: tuple[int, ...]) -> T:  # pragma: no cover - abstract
        """Inverse of :meth:`_dyck_word`; ``steps`` is trusted to be a Dyck word."""
        raise NotImplementedError

    # -- immutability -----------------------------------------------------------------------
    def __setattr__(self, name: str, value: object) -> None:
        msg = f"{type(self).__name__} objects are immutable; cannot set {name!r}"
        raise AttributeError(msg)

    def __delattr__(self, name: str) -> None:
        msg = f"{type(self).__name__} objects are immutable; cannot delete {name!r}"
        raise AttributeError(msg)

    def __copy__(self: T) -> T:
        return self

    def __deepcopy__(self: T, memo: dict) -> T:
        return self

    # -- size, counting, enumeration, text --------------------------------------------------
    @property
    def size(self) -> int:  # pragma: no cover - abstract
        """The Catalan index n: there are ``catalan_number(n)`` objects of this size."""
        raise NotImplementedError

    @classmethod
    def count(cls, n: int) -> int:
        """Return the number of objects of size ``n``: the Catalan number ``C_n``."""
        return catalan_number(n)

    @classmethod
    def iterate(cls: type[T], n: int) -> Iterator[T]:  # pragma: no cover - abstract
        """Yield every object of size ``n`` in canonical order."""
        raise NotImplementedError

    @classmethod
    def parse(cls: type[T], text: str) -> T:  # pragma: no cover - abstract
        """Build an object from its text form, the inverse of ``str``."""
        raise NotImplementedError

    @classmethod
    def _check_text(cls, text: object) -> str:
        if not isinstance(text, str):
            msg = f"{cls.__name__}.parse expects a str, got {type(text).__name__}: {text!r}"
            raise ArgumentTypeError(msg)
        return text

    @staticmethod
    def _check_n(n: object) -> int:
        """``n`` as the size of objects about to be built: :func:`catalan.limits.check_object_size`."""
        return check_object_size(n)

    def __reduce__(self) -> tuple:
        return (type(self).parse, (str(self),))

    # -- display (renderers registered by the drawing modules, see set_renderer) ------------
    def ascii_art(self) -> str:
        """A multi-line ASCII picture (:func:`catalan.display.ascii_art.ascii_art`)."""
        return _render("ascii", self)  # type: ignore[no-any-return]

    def to_latex(self, *, document: bool = False) -> str:
        """A TikZ picture, or a whole document (:func:`catalan.display.latex.to_latex`)."""
        return _render("latex", self, document=document)  # type: ignore[no-any-return]

    def _repr_svg_(self) -> str | None:
        """The drawing as SVG, for Jupyter (None above :data:`NOTEBOOK_MAX_SIZE`)."""
        return None if self.size > NOTEBOOK_MAX_SIZE else _render("svg", self)

    def _repr_png_(self) -> bytes | None:
        """The drawing as PNG, for Jupyter (None above :data:`NOTEBOOK_MAX_SIZE`)."""
        return None if self.size > NOTEBOOK_MAX_SIZE else _render("png", self)


def trusted_factory(cls: type[T], *slots: str) -> Any:
    """Return a fast constructor ``make(*values)`` that fills ``slots`` without validation.

    It writes through the slot descriptors, bypassing the immutable ``__setattr__``; only
    enumeration and conversion code whose output is valid by construction may use it.
    """
    new = object.__new__
    setters = tuple(getattr(cls, name).__set__ for name in slots)
    if len(setters) == 1:
        (set0,) = setters

        def make1(value: Any) -> T:
            obj = new(cls)
            set0(obj, value)
            return obj

        return make1

    def make(*values: Any) -> T:
        obj = new(cls)
        for setter, value in zip(setters, values):
            setter(obj, value)
        return obj

    return make


def batch_factory(cls: type[T], slot: str, **others: Any) -> Callable[[Iterable[list]], Iterator[T]]:
    """Return ``build(blocks)``: the trusted objects of a stream of blocks of codes, in order.

    Each code fills ``slot``; every other slot gets a constant, or ``func(code)`` when its value
    in ``others`` is callable. The objects of a block are made and filled by C-level loops (no
    Python call per object), which is what makes enumeration fast.
    """
    new = object.__new__
    fill = getattr(cls, slot).__set__
    extra = [(getattr(cls, name).__set__, value) for name, value in others.items()]

    def make(codes: list) -> list[T]:
        objs = list(map(new, repeat(cls, len(codes))))
        deque(map(fill, objs, codes), 0)
        for setter, value in extra:
            values = map(value, codes) if callable(value) else repeat(value)
            deque(map(setter, objs, values), 0)
        return objs

    def build(blocks: Iterable[list]) -> Iterator[T]:
        return chain.from_iterable(map(make, blocks))

    return build
