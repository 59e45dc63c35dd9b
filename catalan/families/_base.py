"""The protocol shared by every Catalan family class.

A family object is immutable, hashable and totally ordered. Each class provides a *code*: a tuple
(or string) that determines the object and whose lexicographic order is the family's canonical
order. Equality, hashing and comparisons all go through the code, so they are iterative and cost
O(n) whatever the shape of the object.
"""

from __future__ import annotations

import inspect
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from functools import wraps
from itertools import chain, repeat
from typing import Any, ClassVar, TypeVar

from catalan.errors import ArgumentTypeError, InvalidObject
from catalan.limits import check_object_size
from catalan.numbers import catalan_number

__all__ = ["NOTEBOOK_MAX_SIZE", "SAGE_METHOD_ALIASES", "CatalanObject", "batch_factory", "set_renderer",
           "set_service", "trusted_factory"]

T = TypeVar("T", bound="CatalanObject")

# The display protocol: the modules that know how to draw (catalan.display.drawing, catalan.display.latex,
# catalan.display.ascii_art, above this floor) register their renderers here when catalan is imported,
# so the objects' display methods need no upward import.
_RENDERERS: dict[str, Callable[..., Any]] = {}

#: Up to this size Jupyter shows an object's drawing as SVG; above it a summary picture (PNG,
#: :func:`catalan.display.drawing.summary_png`), so that displaying a huge object does not stall
#: a notebook; call :func:`catalan.draw` or :func:`catalan.to_svg` directly for the full drawing.
NOTEBOOK_MAX_SIZE = 5000


# The graph protocol, the same way round: the layers above (the family registry, the bijection
# graph, the statistics) register what the objects' ``to``/``statistic`` methods call.
_SERVICES: dict[str, Callable[..., Any]] = {}

#: Sage's method names that differ from ours, as ``{sage name: our generated name}``; an object
#: answers to the Sage name whenever it answers to ours (``t.to_dyck_word()``, ``t.number_of_leaves()``).
SAGE_METHOD_ALIASES: dict[str, str] = {
    "to_dyck_word": "to_dyck_path",
    "to_standard_tableau": "to_young_tableau",
    "number_of_leaves": "leaves",
    "number_of_peaks": "peaks",
    "number_of_touch_points": "returns",
    "number_of_descents": "descents",
    "number_of_inversions": "inversions",
    "number_of_fixed_points": "fixed_points",
    "number_of_blocks": "blocks",
}


def set_service(kind: str, func: Callable[..., Any]) -> None:
    """Register a service of the graph protocol: ``"families"`` (``() -> mapping name -> class``),
    ``"convert"`` (``(obj, family, via) -> object``), ``"statistics"`` (``(family) -> mapping
    name -> Statistic``)."""
    _SERVICES[kind] = func


def _service(kind: str) -> Callable[..., Any]:
    try:
        return _SERVICES[kind]
    except KeyError:
        msg = f"no {kind} service is registered (they are registered by 'import catalan')"
        raise RuntimeError(msg) from None


def _statistics_of(cls: type) -> Any:
    return _SERVICES["statistics"](cls.family) if "statistics" in _SERVICES else {}


def _generated_names(cls: type) -> list[str]:
    """The names :meth:`CatalanObject.__getattr__` answers for objects of ``cls``."""
    names = []
    if "families" in _SERVICES and "convert" in _SERVICES:
        names += [f"to_{name}" for name in _SERVICES["families"]() if name != cls.family]
    names += list(_statistics_of(cls))
    known = set(names)
    names += [alias for alias, target in SAGE_METHOD_ALIASES.items()
              if target in known and alias not in known]
    return names


def _generated_method(obj: CatalanObject, name: str) -> Callable[..., Any] | None:
    """The bound method ``obj.<name>`` generated from the graph (see :class:`CatalanObject`), or None."""
    cls = type(obj)
    stats = _statistics_of(cls)
    if name not in stats and name.startswith("to_") and "families" in _SERVICES:
        target = name[3:]
        if target in _SERVICES["families"]() and target != cls.family:
            def convert(via: Any = None) -> CatalanObject:
                return obj.to(target, via=via)

            convert.__name__ = name
            convert.__doc__ = (f"This {cls.family} mapped to {target} through the bijection graph "
                               f"(``obj.to({target!r}, via=via)``).")
            return convert
    if name in stats:
        stat = stats[name]

        def value() -> int:
            return stat(obj)  # type: ignore[no-any-return]

        value.__name__ = name
        value.__doc__ = f"The statistic {name!r} of this {cls.family}: {stat.description}."
        return value
    alias = SAGE_METHOD_ALIASES.get(name)
    if alias is not None and alias != name:
        return _generated_method(obj, alias)
    return None


def _takes_text(init: Callable[..., Any]) -> bool:
    """Whether a constructor's first parameter is annotated ``str`` (it reads text itself)."""
    params = list(inspect.signature(init).parameters.values())[1:]
    return bool(params) and params[0].annotation in (str, "str")


def _text_constructor(cls: type[CatalanObject], init: Callable[..., Any]) -> Callable[..., Any]:
    """Wrap ``cls.__init__`` so that one positional string is read by ``cls.parse``.

    ``DyckPath("1100")``, ``BinaryTree("[[.,.],.]")``: the text form is unambiguous (it is the
    one :meth:`CatalanObject.parse` reads), so the constructor parses it; text that ``parse``
    refuses raises the family's error saying so, with ``parse``'s reason.
    """

    @wraps(init)
    def __init__(self: CatalanObject, *args: Any, **kwargs: Any) -> None:
        if len(args) == 1 and not kwargs and isinstance(args[0], str):
            text = args[0]
            try:
                parsed = type(self).parse(text)
            except InvalidObject as exc:
                shown = text if len(text) <= 60 else f"{text[:57]}..."
                msg = (f"{type(self).__name__}({shown!r}): a string is read as the text form "
                       f"(catalan.parse({type(self).family!r}, text)), which refused it: {exc}")
                raise type(exc)(msg) from None
            for klass in type(self).__mro__:
                for slot in klass.__dict__.get("__slots__", ()):
                    if hasattr(parsed, slot):
                        getattr(klass, slot).__set__(self, getattr(parsed, slot))
            return
        init(self, *args, **kwargs)

    return __init__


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
        if "_repr_pretty_" not in cls.__dict__:
            # IPython takes a class's own __repr__ before an inherited _repr_pretty_: copy it down
            cls._repr_pretty_ = CatalanObject._repr_pretty_  # type: ignore[method-assign]
        init = cls.__dict__.get("__init__")
        if init is not None and not _takes_text(init):
            cls.__init__ = _text_constructor(cls, init)  # type: ignore[method-assign]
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

    # -- the graph: conversions and statistics (services registered above, see set_service) ---
    def to(self, family: str | type[CatalanObject], via: Any = None) -> CatalanObject:
        """This object mapped to ``family`` through the bijection graph (:func:`catalan.convert`).

        Every object also has one method ``to_<family>()`` per other family, and one method per
        statistic of its family (``t.leaves()``), listed by ``dir(obj)``; Sage's names where they
        differ (``to_dyck_word``, ``number_of_leaves``: :data:`SAGE_METHOD_ALIASES`).
        """
        return _service("convert")(self, family, via)  # type: ignore[no-any-return]

    def statistic(self, name: str) -> int:
        """The value of the statistic ``name`` of this object's family (:func:`catalan.statistic`)."""
        stats = _service("statistics")(self.family)
        if name not in stats:
            known = ", ".join(sorted(stats)) or "none registered"
            msg = f"{self.family} has no statistic {name!r}; choose one of {known}"
            raise _service("unknown_statistic")(msg)
        return stats[name](self)  # type: ignore[no-any-return]

    def statistics(self) -> dict[str, int]:
        """Every statistic of this object's family, ``{name: value}``."""
        return {name: stat(self) for name, stat in _service("statistics")(self.family).items()}

    def __getattr__(self, name: str) -> Any:
        # Only reached when ordinary lookup fails: the generated to_<family> and statistic methods.
        if not name.startswith("_"):
            method = _generated_method(self, name)
            if method is not None:
                return method
        msg = f"{type(self).__name__!r} object has no attribute {name!r}"
        raise AttributeError(msg)

    def __dir__(self) -> list[str]:
        return sorted(set(super().__dir__()) | set(_generated_names(type(self))))

    # -- display (renderers registered by the drawing modules, see set_renderer) ------------
    def ascii_art(self) -> str:
        """A multi-line ASCII picture (:func:`catalan.display.ascii_art.ascii_art`)."""
        return _render("ascii", self)  # type: ignore[no-any-return]

    def to_latex(self, *, document: bool = False) -> str:
        """A TikZ picture, or a whole document (:func:`catalan.display.latex.to_latex`)."""
        return _render("latex", self, document=document)  # type: ignore[no-any-return]

    # Jupyter: one image per output. Up to NOTEBOOK_MAX_SIZE the drawing as SVG scaled to the
    # cell width (and no PNG); beyond it a summary picture as PNG (and no SVG), and a short text.
    def _repr_svg_(self) -> str | None:
        """For Jupyter: the drawing as SVG, scaled down to the cell width when wider; None above
        :data:`NOTEBOOK_MAX_SIZE` (then :meth:`_repr_png_` gives a summary picture)."""
        return None if self.size > NOTEBOOK_MAX_SIZE else _render("notebook_svg", self)

    def _repr_png_(self) -> bytes | None:
        """For Jupyter: None up to :data:`NOTEBOOK_MAX_SIZE` (the SVG is shown), above it a
        summary picture (:func:`catalan.display.drawing.summary_png`). The full drawing as PNG
        is :func:`catalan.to_png`."""
        return _render("summary_png", self) if self.size > NOTEBOOK_MAX_SIZE else None

    def _repr_pretty_(self, printer: Any, cycle: bool) -> None:
        """For IPython: the repr, cut to a few lines for a large object (``str(obj)`` is whole)."""
        text = repr(self)
        if len(text) > 400:
            text = (f"{text[:150]} ... {text[-60:]}  <{type(self).__name__} of size "
                    f"{self.size:,}; repr is {len(text):,} characters>")
        printer.text(text)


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
