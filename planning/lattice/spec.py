"""What a path is: one immutable, validated :class:`PathSpec`, built once and passed down.

A path of :mod:`planning` is defined by ten options: the query (``start``, ``goal``), the frame
(``side``, ``path_class``), the collision model, and what the objective does with the sampler
(``encoding``, ``penalty``, ``offset``, ``random``, ``n_samples``). :class:`PathSpec` holds them,
checks every one of them once when it is built, and is then handed unchanged to the objectives
(:class:`~planning.PathObjective`, :class:`~planning.lattice.objective.BatchObjective`), the
sampler (:func:`~planning.sample_paths`), the exact solvers (:func:`~planning.optimal_path`,
:func:`~planning.count_paths`, :func:`~planning.sample_feasible`), :func:`~planning.plan`, the
routes and :class:`~planning.Study`. Those functions also take the options as keywords (a
convenience converted into a spec once, by :meth:`PathSpec.of`).

A mode that cannot use an option refuses it: :meth:`PathSpec.check_applies` raises
:class:`~planning.errors.OptionNotApplicable` naming every option that was given but does not
apply (a route of legs, for instance, has no ``encoding``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from catalan.samplers.biased import check_offset
from planning._checks import check_choice, check_count, parse_cell
from planning.errors import OptionNotApplicable, PathOptionError
from planning.lattice.collision import check_collision
from planning.lattice.encodings import Encoding, check_encoding
from planning.lattice.path_class import PATH_CLASSES, SIDES, path_class_arg

__all__ = ["PENALTIES", "RANDOM_MODES", "PathSpec"]

#: How the objective draws its uniforms: ``"fresh"`` numbers per evaluation (the paper's), or
#: one ``"common"`` block reused by every evaluation.
RANDOM_MODES = ("fresh", "common")
#: How a colliding path scores (:func:`planning.lattice.objective.path_scores`).
PENALTIES = ("progress", "flat")


@dataclass(frozen=True)
class PathSpec:
    """The specification of a path: query, frame, collision model and objective options.

    Every field is checked when the spec is built (in this order: collision, penalty, offset,
    encoding, random, side, path class, n_samples, start, goal); the spec is immutable
    (:meth:`replace` returns a new one) and hashable.

    Parameters
    ----------
    start, goal : (int, int) or None, optional
        The query's cells ``(x, y)``; None (default) means the map's own query. Only their
        syntax is checked here; whether they lie on a free cell is a property of the map.
    side : {"above", "below"}, optional
        The side of the diagonal the paths keep to (default ``"above"``).
    path_class : {"diagonal", "monotone"}, optional
        :mod:`planning.lattice.path_class` (default ``"diagonal"``, the paper's).
    collision : str, optional
        A collision model of :data:`planning.lattice.collision.COLLISIONS` (default
        ``"segment"``).
    encoding : str, optional
        What an optimizer searches (:data:`planning.ENCODINGS`; default ``"paper"``: alpha).
    penalty : {"progress", "flat"}, optional
        How a colliding path scores (default ``"progress"``).
    offset : {1, 0}, optional
        The reading of the sampler's index (:mod:`catalan.samplers.biased`; default 1).
    random : {"fresh", "common"}, optional
        Fresh uniforms per evaluation (default, the paper's) or one common block.
    n_samples : int, optional
        Paths drawn per evaluation, the best one scoring (default 1).

    Raises
    ------
    PathOptionError
        For a bad value, naming the option, the value and the choices.

    Examples
    --------
    >>> spec = PathSpec(collision="node", encoding="knots")
    >>> spec.collision, spec.encoding, spec.dim
    ('node', 'knots', 6)
    >>> spec.replace(side="below").side
    'below'
    >>> PathSpec(penalty="harsh")
    Traceback (most recent call last):
    ...
    planning.errors.PathOptionError: unknown penalty 'harsh'; choose one of 'progress', 'flat'
    """

    start: tuple[int, int] | None = None
    goal: tuple[int, int] | None = None
    side: str = "above"
    path_class: str = "diagonal"
    collision: str = "segment"
    encoding: str = "paper"
    penalty: str = "progress"
    offset: int = 1
    random: str = "fresh"
    n_samples: int = 1

    def __post_init__(self) -> None:
        put = object.__setattr__
        put(self, "collision", check_collision(self.collision))
        put(self, "penalty", check_choice("penalty", self.penalty, PENALTIES))
        try:
            put(self, "offset", check_offset(self.offset))
        except (TypeError, ValueError) as exc:
            raise PathOptionError(str(exc)) from None
        put(self, "encoding", check_encoding(self.encoding).name)
        put(self, "random", check_choice("random mode", self.random, RANDOM_MODES))
        put(self, "side", check_choice("side", self.side, SIDES))
        put(self, "path_class", check_choice("path class", self.path_class, PATH_CLASSES))
        put(self, "n_samples", check_count("n_samples", self.n_samples, 1, PathOptionError))
        for name in ("start", "goal"):
            cell = getattr(self, name)
            if cell is not None:
                put(self, name, parse_cell(name, cell, PathOptionError))

    # -- building ------------------------------------------------------------------------------
    @classmethod
    def of(cls, spec: PathSpec | None = None, /, **options: Any) -> PathSpec:
        """``spec`` (default: the defaults) with the options given as keywords.

        The keyword conveniences of the top-level functions come here once: a keyword whose
        value is None is not given; ``family`` is the deprecated old name of ``path_class``.

        Raises
        ------
        TypeError
            For a keyword that is not an option of a path (like any unknown keyword), or a
            ``spec`` that is not a :class:`PathSpec`.
        PathOptionError
            For a bad value.

        Examples
        --------
        >>> PathSpec.of(collision="node", side=None).collision
        'node'
        >>> PathSpec.of(PathSpec(side="below"), n_samples=3)
        PathSpec(start=None, goal=None, side='below', path_class='diagonal', collision='segment', encoding='paper', penalty='progress', offset=1, random='fresh', n_samples=3)
        """
        if spec is not None and not isinstance(spec, PathSpec):
            msg = f"spec must be a PathSpec or None, not {type(spec).__name__}"
            raise TypeError(msg)
        given = cls.given_options(options)
        if spec is None:
            return cls(**given)
        return spec.replace(**given) if given else spec

    @classmethod
    def for_call(cls, where: str, spec: PathSpec | None, options: Mapping[str, Any],
                 allowed: Iterable[str] | None = None) -> PathSpec:
        """:meth:`of` for the function ``where``, whose keyword options are limited to ``allowed``.

        A keyword outside ``allowed`` is refused as Python refuses an unknown keyword (with
        ``family`` allowed alongside ``path_class``); the fields of ``spec`` the function does
        not use are left alone (a spec built for an objective serves the sampler too).

        Raises
        ------
        TypeError
            For a keyword outside ``allowed``.

        Examples
        --------
        >>> PathSpec.for_call("sample_paths", None, {"penalty": "flat"}, ("side",))
        Traceback (most recent call last):
        ...
        TypeError: sample_paths() got an unexpected keyword argument 'penalty'
        """
        if allowed is not None:
            names = set(allowed) | ({"family"} if "path_class" in allowed else set())
            for key in options:
                if key not in names:
                    msg = f"{where}() got an unexpected keyword argument {key!r}"
                    raise TypeError(msg)
        return cls.of(spec, **options)

    @classmethod
    def given_options(cls, options: Mapping[str, Any]) -> dict[str, Any]:
        """The options of ``options`` that are given (not None), ``family`` read as path_class.

        Raises
        ------
        TypeError
            For a name that is not a field of :class:`PathSpec` (nor ``family``).
        """
        names = cls.fields()
        unknown = [k for k in options if k not in names and k != "family"]
        if unknown:
            msg = (f"unexpected keyword argument {unknown[0]!r}; the options of a path are "
                   f"{', '.join(names)}")
            raise TypeError(msg)
        given = {k: v for k, v in options.items() if v is not None and k != "family"}
        if options.get("family") is not None or "path_class" in given:
            given["path_class"] = path_class_arg(given.get("path_class"), options.get("family"))
        return given

    @classmethod
    def fields(cls) -> tuple[str, ...]:
        """The option names, in field order."""
        return tuple(f.name for f in dataclasses.fields(cls))

    def replace(self, **changes: Any) -> PathSpec:
        """A copy with ``changes`` (validated again)."""
        return dataclasses.replace(self, **changes)

    # -- reading -------------------------------------------------------------------------------
    @property
    def encoder(self) -> Encoding:
        """The :class:`~planning.Encoding` named by :attr:`encoding`."""
        return check_encoding(self.encoding)

    @property
    def dim(self) -> int:
        """The dimension of the searched parameter vector (the encoding's)."""
        return self.encoder.dim

    def non_default(self) -> tuple[str, ...]:
        """The names of the fields that differ from their defaults, in field order."""
        return tuple(f.name for f in dataclasses.fields(self)
                     if getattr(self, f.name) != f.default)

    def check_applies(self, allowed: Iterable[str], mode: str,
                      given: Iterable[str] = ()) -> None:
        """Refuse the options of this spec (or ``given`` by keyword) that ``mode`` cannot use.

        An option counts as set when it differs from its default or its name is in ``given``.

        Raises
        ------
        OptionNotApplicable
            Naming every such option and the mode.

        Examples
        --------
        >>> PathSpec(encoding="knots").check_applies(("collision",), "a route of legs")
        Traceback (most recent call last):
        ...
        planning.errors.OptionNotApplicable: encoding='knots' does not apply to a route of legs (it uses only collision)
        """
        allowed = tuple(allowed)
        named = set(self.non_default()) | set(given)
        extra = [n for n in self.fields() if n in named and n not in allowed]
        if extra:
            shown = ", ".join(f"{n}={getattr(self, n)!r}" for n in extra)
            verb = "does" if len(extra) == 1 else "do"
            msg = (f"{shown} {verb} not apply to {mode} (it uses only "
                   f"{', '.join(allowed) or 'none of the path options'})")
            raise OptionNotApplicable(msg)
