"""Recognise a user's statistic: which registered statistics it equals through named bijections.

:func:`identify` evaluates the user's statistic on every object of sizes 0..max_n, maps the
objects along every chain of named bijections (every simple path of the bijection multigraph,
so parallel bijections such as ``1L0R`` and ``1R0L`` both count) to every family, and compares
with each registered statistic there: value for value (``equal``, or one of the affine
:data:`~catalan.statistics.RELATIONS` such as ``n - x``), or only in distribution.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from catalan._checks import check_size, is_integer
from catalan.bijections import BIJECTIONS
from catalan.errors import ArgumentTypeError, InvalidArgument, WrongFamily
from catalan.families import FAMILIES, CatalanObject, family_class
from catalan.statistics.base import (
    STATISTICS,
    InvalidStatisticValue,
    Statistic,
    statistic,
)
from catalan.statistics.carried import RELATIONS

__all__ = ["IDENTIFY_MAX_N", "IdentifyReport", "Match", "identify"]

#: The largest ``max_n`` :func:`identify` accepts (C_10 = 16,796 objects at the top size).
IDENTIFY_MAX_N = 10


@dataclass(frozen=True, slots=True)
class Match:
    """A registered statistic that the user's statistic equals, after a chain of bijections.

    ``user(x) = relation(stat(route(x)), n)`` for every object x of size n <= max_n, where
    ``route`` applies the named bijections in order (an empty route: the same family).
    """

    family: str
    statistic: str
    relation: str
    route: tuple[str, ...]

    def __str__(self) -> str:
        via = " -> ".join(self.route) if self.route else "itself"
        rel = "" if self.relation == "equal" else f"  [user = {self.relation} with x = that statistic]"
        return f"{self.family}.{self.statistic} via {via}{rel}"


@dataclass(frozen=True, slots=True)
class IdentifyReport:
    """The result of :func:`identify`.

    Attributes
    ----------
    family : str
        The user's family.
    sizes : tuple of int
        The sizes compared.
    distribution : dict
        ``{n: {value: count}}`` of the user's statistic.
    matches : tuple of Match
        Registered statistics equal to it through a chain of bijections (shortest routes first).
    equidistributed : tuple of str
        ``family.statistic`` names with the same distribution at every size compared, that no
        chain makes equal (up to a relation).
    """

    family: str
    sizes: tuple[int, ...]
    distribution: dict[int, dict[int, int]]
    matches: tuple[Match, ...]
    equidistributed: tuple[str, ...]

    def __str__(self) -> str:
        lines = [f"a statistic of {self.family}, compared for n = {self.sizes[0]}..{self.sizes[-1]}"]
        lines.append("equal through named bijections:" if self.matches else
                     "equal to no registered statistic through the named bijections")
        lines += [f"  {m}" for m in self.matches]
        if self.equidistributed:
            lines.append("equidistributed only: " + ", ".join(self.equidistributed))
        return "\n".join(lines)

    def __repr__(self) -> str:
        found = (f"{len(self.matches)} match(es), first {self.matches[0]}" if self.matches
                 else "no match")
        return (f"<IdentifyReport: a statistic of {self.family}, n = {self.sizes[0]}.."
                f"{self.sizes[-1]}: {found}; {len(self.equidistributed)} equidistributed only>")

    def _repr_html_(self) -> str:
        """For Jupyter: the matches as a table (family, statistic, route, relation)."""
        from html import escape

        rows = "".join(
            f"<tr><td>{escape(m.family)}</td><td>{escape(m.statistic)}</td>"
            f"<td>{escape(' -> '.join(m.route) or 'itself')}</td><td>{escape(m.relation)}</td></tr>"
            for m in self.matches)
        table = (f"<table><thead><tr><th>family</th><th>statistic</th><th>via</th>"
                 f"<th>relation</th></tr></thead><tbody>{rows}</tbody></table>"
                 if self.matches else "<p>equal to no registered statistic through the named "
                 "bijections</p>")
        extra = (f"<p>equidistributed only: {escape(', '.join(self.equidistributed))}</p>"
                 if self.equidistributed else "")
        return (f"<p>a statistic of {escape(self.family)}, compared for n = {self.sizes[0]}.."
                f"{self.sizes[-1]}</p>{table}{extra}")


def _routes(source: str, target: str) -> list[tuple[tuple[str, ...], list[Callable[[Any], Any]]]]:
    """Every simple chain of bijections from ``source`` to ``target`` with its maps."""
    out: list[tuple[tuple[str, ...], list[Callable[[Any], Any]]]] = []
    stack: list[tuple[str, tuple[str, ...], list[Callable[[Any], Any]], frozenset[str]]] = [
        (source, (), [], frozenset([source]))]
    while stack:
        fam, names, funcs, seen = stack.pop()
        if fam == target:
            out.append((names, funcs))
            continue
        for b in BIJECTIONS.values():
            if b.source == fam and b.target not in seen:
                stack.append((b.target, (*names, b.name), [*funcs, b.forward], seen | {b.target}))
            elif b.target == fam and b.source not in seen:
                stack.append((b.source, (*names, b.name), [*funcs, b.inverse], seen | {b.source}))
    out.sort(key=lambda r: (len(r[0]), r[0]))
    return out


def _user_values(stat: Callable[[Any], Any] | Mapping[Any, Any] | Statistic | str,
                 fam: str, max_n: int) -> dict[CatalanObject, int]:
    cls = family_class(fam)
    if isinstance(stat, (str, Statistic)):
        stat = statistic(fam, stat)
    if isinstance(stat, Mapping):
        for key in stat:
            if not isinstance(key, cls):
                msg = (f"the mapping's key {key!r} is not a {fam} object ({type(key).__name__}); "
                       f"identify compares statistics of {fam}")
                raise WrongFamily(msg)
        sizes = sorted({key.size for key in stat})
        objects = [x for n in sizes for x in cls.iterate(n)]
        missing = [x for x in objects if x not in stat]
        if missing:
            msg = (f"the mapping gives no value for {missing[0]!s} (size {missing[0].size}); it must "
                   f"cover every object of each size it mentions ({len(missing)} missing)")
            raise InvalidStatisticValue(msg)
        func = stat.__getitem__
    elif callable(stat):
        objects = [x for n in range(max_n + 1) for x in cls.iterate(n)]
        func = stat
    else:
        msg = (f"a statistic is a function of an object, a mapping from objects to integers or "
               f"a statistic name of {fam}; got {type(stat).__name__}")
        raise ArgumentTypeError(msg)
    values = {}
    for x in objects:
        v = func(x)
        if not is_integer(v):
            msg = f"the statistic returned {v!r} ({type(v).__name__}) on {x!r}; it must return integers"
            raise InvalidStatisticValue(msg)
        values[x] = int(v)
    return values


def identify(stat: Callable[[Any], int] | Mapping[Any, int] | Statistic | str,
             family: str | type[CatalanObject], max_n: int = 7) -> IdentifyReport:
    """Report every registered statistic that ``stat`` equals through a chain of named bijections,
    and those only equidistributed with it.

    Parameters
    ----------
    stat : callable, mapping, Statistic or str
        A function ``obj -> int`` on objects of ``family``; or a mapping from objects to
        integers covering every object of each size it mentions; or a registered statistic.
    family : str or type
        The family of the objects ``stat`` applies to.
    max_n : int
        The largest size compared (for a callable); at most :data:`IDENTIFY_MAX_N`.

    Returns
    -------
    IdentifyReport
        ``matches`` (equal value for value, or by one of the relations ``n - x``, ...) and
        ``equidistributed``.

    Raises
    ------
    catalan.UnknownFamily, catalan.statistics.UnknownStatistic
        For an unknown family, or a statistic name that ``family`` does not have or a
        :class:`Statistic` of another family (listing the choices).
    catalan.WrongFamily
        If a mapping's key is an object of another family.
    catalan.statistics.InvalidStatisticValue
        If ``stat`` returns a non-integer (naming the object), or a mapping misses an object.
    ValueError
        If ``max_n`` exceeds :data:`IDENTIFY_MAX_N` (checked before any work).

    Notes
    -----
    Cost: O(R (C_0 + ... + C_max_n) (n + S)) for R chains of bijections and S statistics; the
    default max_n = 7 compares 626 objects per chain, a fraction of a second. Agreement up to
    max_n is evidence, not proof; the claims of :data:`~catalan.statistics.CARRIED` are the
    proved ones.

    Examples
    --------
    >>> from catalan import identify
    >>> report = identify(lambda t: t.code().count(1), "binary_tree", max_n=5)  # the size
    >>> report.matches
    ()
    >>> def empty_left(t):  # nodes whose left subtree is empty: a 1 followed by a 0 in the code
    ...     c = t.code()
    ...     return sum(1 for a, b in zip(c, c[1:]) if a and not b)
    >>> report = identify(empty_left, "binary_tree")
    >>> [str(m) for m in report.matches if m.family == "dyck_path" and m.relation == "equal"]
    ['dyck_path.peaks via 1L0R', 'dyck_path.peaks via rotation -> contour']
    >>> str(report.matches[1])
    'binary_tree.canopy_zeros via itself  [user = n - x with x = that statistic]'
    >>> "avoiding_permutation.runs" in [f"{m.family}.{m.statistic}" for m in report.matches]
    True
    >>> identify(lambda t: 0.5, "binary_tree")
    Traceback (most recent call last):
    ...
    catalan.statistics.base.InvalidStatisticValue: the statistic returned 0.5 (float) on BinaryTree.parse('.'); it must return integers
    """
    fam = family_class(family).family
    max_n = check_size(max_n, "max_n")
    if max_n > IDENTIFY_MAX_N:
        msg = f"max_n = {max_n} is more than identify compares (at most {IDENTIFY_MAX_N})"
        raise InvalidArgument(msg)
    values = _user_values(stat, fam, max_n)
    sizes = tuple(sorted({x.size for x in values}))
    by_size: dict[int, Counter[int]] = {n: Counter() for n in sizes}
    for x, v in values.items():
        by_size[x.size][v] += 1
    user_dist = {n: dict(sorted(c.items())) for n, c in by_size.items()}
    matches: list[Match] = []
    matched: set[str] = set()
    for target in FAMILIES:
        stats = STATISTICS.get(target, {})
        if not stats:
            continue
        for names, funcs in _routes(fam, target):
            images = {}
            for x in values:
                y = x
                for f in funcs:
                    y = f(y)
                images[x] = y
            for sname, s in stats.items():
                rel = _relation(values, images, s.func)
                if rel is not None:
                    matches.append(Match(target, sname, rel, names))
                    matched.add(s.qualname)
    matches.sort(key=lambda m: len(m.route))  # stable: families in registration order
    equi = []
    for target, stats in STATISTICS.items():
        cls = family_class(target)
        for s in stats.values():
            if s.qualname in matched:
                continue
            if all(dict(sorted(Counter(map(s.func, cls.iterate(n))).items())) == user_dist[n]
                   for n in sizes):
                equi.append(s.qualname)
    return IdentifyReport(fam, sizes, user_dist, tuple(matches), tuple(equi))


def _relation(values: dict[Any, int], images: dict[Any, Any], func: Callable[[Any], int]) -> str | None:
    """The name of the relation ``user = rel(stat(image))`` that holds for every object, if any."""
    alive = dict(RELATIONS)
    for x, v in values.items():
        s = func(images[x])
        n = x.size
        for name in [k for k, rel in alive.items() if rel(s, n) != v]:
            del alive[name]
        if not alive:
            return None
    return next(iter(alive))
