"""Recognise a user's statistic as FindStat would: which registered statistics it equals through
chains of named maps, up to an affine relation.

:func:`identify` evaluates the user's statistic on every object of sizes 0..max_n and maps the
objects along every chain of up to two named maps (bijections, either way, and the
automorphisms of :data:`catalan.AUTOMORPHISMS`), and along a shortest chain of bijections to
each family those do not reach. It compares with each registered statistic there, value for
value, up to a relation ``user = a x + b n + c`` (a = +-1, b and c in -2..2:
:data:`~catalan.statistics.RELATIONS`), on the sizes n >= 1; whether the relation also holds at
size 0 is reported apart, as FindStat does (size 0 often breaks a relation that holds
everywhere else). Matches are ranked: simpler relation, shorter chain, registration order.
Statistics that agree only in distribution are listed apart. A pair of statistics is matched
jointly, against pairs of registered statistics along the same chain.
"""

from __future__ import annotations

from collections import Counter, deque
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from catalan._checks import check_size, is_integer
from catalan.bijections import AUTOMORPHISMS, BIJECTIONS
from catalan.errors import ArgumentTypeError, InvalidArgument, WrongFamily
from catalan.families import CatalanObject, family_class
from catalan.numbers import catalan_number
from catalan.progress import progress as reporter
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
    """A registered statistic that the user's statistic equals, after a chain of maps.

    ``user(x) = relation(stat(route(x)), n)`` for every object x of size 1 <= n <= max_n, where
    ``route`` applies the named maps in order (an empty route: the object itself); ``at_zero``
    says whether it holds at size 0 too (None when size 0 was not compared). For a pair of
    statistics, ``statistic`` and ``relation`` name both, joined by ``" & "``.
    """

    family: str
    statistic: str
    relation: str
    route: tuple[str, ...]
    at_zero: bool | None = True

    def __str__(self) -> str:
        via = " -> ".join(self.route) if self.route else "itself"
        rel = "" if self.relation == "equal" else f"  [user = {self.relation} with x = that statistic]"
        zero = "" if self.at_zero is not False else "  (not at size 0)"
        return f"{self.family}.{self.statistic} via {via}{rel}{zero}"

    def apply(self, obj: CatalanObject) -> CatalanObject:
        """The image of ``obj`` along :attr:`route` (bijections either way, automorphisms)."""
        for name in self.route:
            obj = _step(name, obj)
        return obj


def _step(name: str, obj: CatalanObject) -> CatalanObject:
    base, inverse = (name[:-3], True) if name.endswith("^-1") else (name, False)
    if base in AUTOMORPHISMS:
        auto = AUTOMORPHISMS[base]
        return auto.inverse(obj) if inverse else auto.forward(obj)
    b = BIJECTIONS[base]
    return b.forward(obj) if b.source == obj.family else b.inverse(obj)


@dataclass(frozen=True, slots=True)
class IdentifyReport:
    """The result of :func:`identify`.

    Attributes
    ----------
    family : str
        The user's family.
    sizes : tuple of int
        The sizes compared (size 0, when present, is reported apart in each match).
    distribution : dict
        ``{n: {value: count}}`` of the user's statistic (of the pair of values, for a pair).
    matches : tuple of Match
        Registered statistics equal to it through a chain of maps, ranked (simplest relation,
        shortest chain first).
    equidistributed : tuple of str
        ``family.statistic`` names with the same distribution at every size n >= 1 compared,
        that no chain makes equal (up to a relation).
    """

    family: str
    sizes: tuple[int, ...]
    distribution: dict[int, dict[Any, int]]
    matches: tuple[Match, ...]
    equidistributed: tuple[str, ...]

    def __str__(self) -> str:
        lines = [f"a statistic of {self.family}, compared for n = {self.sizes[0]}..{self.sizes[-1]}"]
        lines.append("equal through named maps:" if self.matches else
                     "equal to no registered statistic through the named maps")
        lines += [f"  {m}" for m in self.matches]
        if self.equidistributed:
            lines.append("equidistributed only: " + ", ".join(self.equidistributed))
        return "\n".join(lines)

    def __repr__(self) -> str:
        return (f"IdentifyReport({self.family!r}, sizes={self.sizes[0]}..{self.sizes[-1]}, "
                f"{len(self.matches)} matches, {len(self.equidistributed)} equidistributed)")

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



Chain = tuple[tuple[str, ...], list[Callable[[Any], Any]], str]


def _moves(fam: str) -> list[tuple[str, Callable[[Any], Any], str]]:
    """The maps leaving ``fam``: ``(name, function, family reached)``."""
    out = []
    for b in BIJECTIONS.values():
        if b.source == fam:
            out.append((b.name, b.forward, b.target))
        elif b.target == fam:
            out.append((b.name, b.inverse, b.source))
    for auto in AUTOMORPHISMS.values():
        if auto.family == fam:
            out.append((auto.name, auto.forward, fam))
            if auto.order != 2:
                out.append((f"{auto.name}^-1", auto.inverse, fam))
    return out


def _chains(source: str) -> list[Chain]:
    """The empty chain, every chain of one or two maps, and a shortest bijection chain to each
    family those miss; shortest first."""
    out: list[Chain] = [((), [], source)]
    for name1, f1, fam1 in _moves(source):
        out.append(((name1,), [f1], fam1))
        for name2, f2, fam2 in _moves(fam1):
            if name2 == name1 and fam1 != source:
                continue  # a bijection and back
            out.append(((name1, name2), [f1, f2], fam2))
    reached = {c[2] for c in out}
    queue = deque([((), [], source)])
    seen = {source}
    while queue:  # breadth first over the bijections for the families not yet reached
        names, funcs, fam = queue.popleft()
        for b in BIJECTIONS.values():
            for nxt, f in ((b.target, b.forward), (b.source, b.inverse)):
                if fam in (b.source, b.target) and nxt != fam and nxt not in seen:
                    seen.add(nxt)
                    chain = ((*names, b.name), [*funcs, f], nxt)
                    queue.append(chain)
                    if nxt not in reached:
                        out.append(chain)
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
        if sizes and sizes[-1] > IDENTIFY_MAX_N:
            msg = (f"the mapping has an object of size {sizes[-1]}; identify compares whole sizes "
                   f"up to {IDENTIFY_MAX_N} (C_{sizes[-1]} = {catalan_number(sizes[-1]):,} objects "
                   f"would be needed at size {sizes[-1]})")
            raise InvalidArgument(msg)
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


def identify(stat: Callable[[Any], int] | Mapping[Any, int] | Statistic | str | Sequence[Any],
             family: str | type[CatalanObject], max_n: int = 7, *,
             progress: bool | None = False) -> IdentifyReport:
    """Report every registered statistic that ``stat`` equals through a chain of named maps, up
    to a relation, and those only equidistributed with it.

    Parameters
    ----------
    stat : callable, mapping, Statistic or str, or a pair of them
        A function ``obj -> int`` on objects of ``family``; or a mapping from objects to
        integers covering every object of each size it mentions; or a registered statistic. A
        pair (tuple or list of two) is matched jointly, as :func:`joint_distribution` counts.
    family : str or type
        The family of the objects ``stat`` applies to.
    max_n : int
        The largest size compared (for a callable); at most :data:`IDENTIFY_MAX_N`.
    progress : bool or None
        Report progress on stderr, one step per chain of maps and per family compared
        (:mod:`catalan.progress`): ``None`` a bar on a terminal and a line every few seconds
        otherwise, ``True`` a bar, ``False`` (default) nothing.

    Returns
    -------
    IdentifyReport
        ``matches`` (equal value for value on the sizes n >= 1, up to one of the relations
        ``x + 1``, ``n - x``, ``2n - x``, ...; each says whether size 0 agrees) and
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
        If ``max_n`` exceeds :data:`IDENTIFY_MAX_N`, or a mapping has an object larger (checked
        before any work); if a pair does not have two statistics.

    Notes
    -----
    Cost: O(R (C_0 + ... + C_max_n) (n + S)) for R chains of maps and S statistics (S^2 pairs
    for a pair); the default max_n = 7 compares 626 objects per chain, a few seconds in all.
    Agreement up to max_n is evidence, not proof; the claims of
    :data:`~catalan.statistics.CARRIED` are the proved ones.

    Examples
    --------
    >>> from catalan import identify
    >>> report = identify(lambda t: t.code().count(1), "binary_tree", max_n=5)  # the size
    >>> report.matches
    ()
    >>> def empty_left(t):  # nodes whose left subtree is empty: a 1 followed by a 0 in the code
    ...     c = t.code()
    ...     return sum(1 for a, b in zip(c, c[1:]) if a and not b)
    >>> report = identify(empty_left, "binary_tree", max_n=6)
    >>> [str(m) for m in report.matches if m.family == "dyck_path" and m.relation == "equal"][:2]
    ['dyck_path.peaks via 1L0R', 'dyck_path.peaks via rotation -> contour']
    >>> "avoiding_permutation.runs" in [f"{m.family}.{m.statistic}" for m in report.matches]
    True
    >>> report = identify("valleys", "dyck_path", max_n=5)  # valleys = peaks - 1 for n >= 1
    >>> next(str(m) for m in report.matches if m.statistic == "peaks" and not m.route)
    'dyck_path.peaks via itself  [user = x - 1 with x = that statistic]  (not at size 0)'
    >>> identify(lambda t: 0.5, "binary_tree")
    Traceback (most recent call last):
    ...
    catalan.statistics.base.InvalidStatisticValue: the statistic returned 0.5 (float) on BinaryTree.parse('.'); it must return integers
    >>> identify("binary_tree", lambda t: 0)  # distribution's order: family first
    Traceback (most recent call last):
    ...
    catalan.errors.ArgumentTypeError: identify takes the statistic first and the family second: identify(stat, 'binary_tree'); got the family name first and a function as the family
    """
    swapped = isinstance(family, Mapping) or (callable(family) and not isinstance(family, type))
    if swapped and isinstance(stat, str) and _names_a_family(stat):
        what = "a mapping" if isinstance(family, Mapping) else "a function"
        msg = (f"identify takes the statistic first and the family second: identify(stat, "
               f"{stat!r}); got the family name first and {what} as the family")
        raise ArgumentTypeError(msg)
    fam = family_class(family).family
    max_n = check_size(max_n, "max_n")
    if max_n > IDENTIFY_MAX_N:
        msg = f"max_n = {max_n} is more than identify compares (at most {IDENTIFY_MAX_N})"
        raise InvalidArgument(msg)
    pair = isinstance(stat, (tuple, list))
    if pair:
        if len(stat) != 2:
            msg = f"identify matches one statistic or a pair of two; got {len(stat)} statistics"
            raise InvalidArgument(msg)
        first, second = (_user_values(s, fam, max_n) for s in stat)
        if set(first) != set(second):
            msg = "the two statistics of the pair must be given on the same objects"
            raise InvalidStatisticValue(msg)
        columns = [first, second]
    else:
        columns = [_user_values(stat, fam, max_n)]
    objects = list(columns[0])
    sizes_of = [x.size for x in objects]
    user = [[col[x] for x in objects] for col in columns]
    sizes = tuple(sorted(set(sizes_of)))
    by_size: dict[int, Counter[Any]] = {n: Counter() for n in sizes}
    for i, n in enumerate(sizes_of):
        by_size[n][tuple(u[i] for u in user) if pair else user[0][i]] += 1
    user_dist = {n: dict(sorted(c.items())) for n, c in by_size.items()}
    degenerate = any(_constant_per_size(u, sizes_of) for u in user)
    matches: list[tuple[tuple[int, int, int], Match]] = []
    matched: set[str] = set()
    rank = {name: i for i, name in enumerate(RELATIONS)}
    image_cache: dict[tuple[str, ...], list[Any]] = {(): objects}
    chains = list(_chains(fam))
    bar = reporter(len(chains) + len(STATISTICS), "identify", "steps", progress)
    for order, (names, funcs, target) in enumerate(chains):
        bar.update()
        stats = STATISTICS.get(target, {})
        if names not in image_cache:
            prefix = image_cache.get(names[:-1])
            if prefix is not None:
                image_cache[names] = [funcs[-1](y) for y in prefix]
            else:
                image_cache[names] = [_through(x, funcs) for x in objects]
        if not stats or degenerate:
            continue
        images = image_cache[names]
        values = {sname: [s.func(y) for y in images] for sname, s in stats.items()}
        fits = [{sname: _fit(u, v, sizes_of) for sname, v in values.items()} for u in user]
        if not pair:
            for sname, fit in fits[0].items():
                if fit is not None:
                    rel, zero = fit
                    matches.append(((rank[rel], len(names), order),
                                    Match(target, sname, rel, names, zero)))
                    matched.add(f"{target}.{sname}")
            continue
        for s1, fit1 in fits[0].items():
            for s2, fit2 in fits[1].items():
                if s1 == s2 or fit1 is None or fit2 is None:
                    continue
                zero = None if fit1[1] is None else bool(fit1[1] and fit2[1])
                matches.append(((rank[fit1[0]] + rank[fit2[0]], len(names), order),
                                Match(target, f"{s1} & {s2}", f"{fit1[0]} & {fit2[0]}", names, zero)))
                matched.add(f"{target}.{s1} & {s2}")
    matches.sort(key=lambda m: m[0])
    equi = _equidistributed(user_dist, sizes, matched, pair, bar)
    bar.close()
    return IdentifyReport(fam, sizes, user_dist, tuple(m for _, m in matches), tuple(equi))


def _through(x: Any, funcs: list[Callable[[Any], Any]]) -> Any:
    for f in funcs:
        x = f(x)
    return x


def _constant_per_size(values: list[int], sizes_of: list[int]) -> bool:
    """Whether the statistic takes one value at each size n >= 1 (then every relation is trivial)."""
    seen: dict[int, int] = {}
    for v, n in zip(values, sizes_of, strict=True):
        if n and seen.setdefault(n, v) != v:
            return False
    return True


_BY_COEFFICIENTS = {(r.a, r.b, r.c): name for name, r in RELATIONS.items()}


def _fit(user: list[int], stat: list[int], sizes_of: list[int]) -> tuple[str, bool | None] | None:
    """``(relation name, holds at size 0)`` with ``user = a stat + b n + c`` on the sizes n >= 1."""
    for a in (1, -1):
        offsets: dict[int, int] = {}
        ok = True
        for u, v, n in zip(user, stat, sizes_of, strict=True):
            if n and offsets.setdefault(n, u - a * v) != u - a * v:
                ok = False
                break
        if not ok or not offsets:
            continue
        ns = sorted(offsets)
        if len(ns) == 1:
            b, c = 0, offsets[ns[0]]
        else:
            rise = offsets[ns[1]] - offsets[ns[0]]
            if rise % (ns[1] - ns[0]):
                continue
            b = rise // (ns[1] - ns[0])
            c = offsets[ns[0]] - b * ns[0]
            if any(offsets[n] != b * n + c for n in ns):
                continue
        name = _BY_COEFFICIENTS.get((a, b, c))
        if name is None:
            continue
        zero = [u == a * v + c for u, v, n in zip(user, stat, sizes_of, strict=True) if n == 0]
        return name, (all(zero) if zero else None)
    return None


def _equidistributed(user_dist: dict[int, dict[Any, int]], sizes: tuple[int, ...],
                     matched: set[str], pair: bool, bar: Any) -> list[str]:
    out = []
    compared = [n for n in sizes if n] or list(sizes)
    for target, stats in STATISTICS.items():
        bar.update()
        cls = family_class(target)
        objs = {n: list(cls.iterate(n)) for n in compared}
        values = {name: {n: [s.func(x) for x in objs[n]] for n in compared}
                  for name, s in stats.items()}
        if not pair:
            for name in stats:
                qual = f"{target}.{name}"
                if qual not in matched and all(
                        dict(sorted(Counter(values[name][n]).items())) == user_dist[n]
                        for n in compared):
                    out.append(qual)
            continue
        for s1 in stats:
            for s2 in stats:
                qual = f"{target}.{s1} & {s2}"
                if s1 != s2 and qual not in matched and all(
                        dict(sorted(Counter(zip(values[s1][n], values[s2][n], strict=True)).items()))
                        == user_dist[n] for n in compared):
                    out.append(qual)
    return out


def _names_a_family(value: Any) -> bool:
    """Whether ``value`` is the name of a registered family."""
    try:
        family_class(value)
    except (ValueError, TypeError):
        return False
    return True
