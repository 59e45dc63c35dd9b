"""Exact distributions and generating functions of statistics, without enumeration where possible.

:func:`distribution` and :func:`generating_function` first look for a polynomial-time method
(:mod:`catalan.statistics.recurrences`): for a Dyck-path statistic that has one, or for a
statistic of another family that a chain of claims of :data:`~catalan.statistics.CARRIED`
carries to one (the values then follow the chain's affine relation). Otherwise they enumerate
the C_n objects, and refuse up front beyond :data:`ENUMERATION_LIMIT` objects.
:func:`distribution_method` says which way a request goes, and at what cost.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Iterable, Mapping, Sequence
from itertools import product
from math import lgamma, log
from typing import Any

from catalan._checks import check_size, is_integer
from catalan._lazy import lazy_module
from catalan.bijections import BIJECTIONS
from catalan.errors import ArgumentTypeError, InvalidArgument, TooLarge
from catalan.families import CatalanObject, family_class
from catalan.limits import check_fits, check_work
from catalan.numbers import catalan_number
from catalan.progress import tracked
from catalan.statistics.base import (
    STATISTICS,
    InvalidStatisticValue,
    Statistic,
    UnknownStatistic,
    statistic,
)
from catalan.statistics.carried import Relation, carried_from
from catalan.statistics.recurrences import (
    LOCAL,
    RECURRENCE_BYTES,
    RECURRENCE_WORK,
    RECURRENCES,
    dyck_local_counts,
    local_counts_bytes,
    local_counts_work,
    macmahon_bytes,
    macmahon_coefficients,
    macmahon_work,
    narayana_row,
    q_catalan_bytes,
    q_catalan_coefficients,
    q_catalan_work,
    qt_catalan_bytes,
    qt_catalan_counts,
    qt_catalan_mpoly,
    qt_catalan_work,
)
from catalan.statistics.vectorised import (
    VECTORISED,
    VECTORISED_LIMIT,
    vectorised_bytes,
    vectorised_distribution,
)

np = lazy_module("numpy")
sympy = lazy_module("sympy")

__all__ = [
    "ENUMERATION_LIMIT",
    "Q_CATALAN_KINDS",
    "VARIABLES",
    "DistributionTooCostly",
    "distribution",
    "distribution_method",
    "generating_function",
    "joint_distribution",
    "narayana_polynomial",
    "q_catalan",
    "qt_catalan",
]

#: The most objects :func:`distribution` enumerates unless told otherwise (C_15 = 9,694,845,
#: about a minute and a half at ~10 microseconds per object).
ENUMERATION_LIMIT = 10_000_000

#: The names of the variables of :func:`generating_function`, one per statistic, in order.
VARIABLES = ("q", "t", "u", "v", "w", "x", "y", "z")

# joint (area, bounce)-type pairs on Dyck paths given by the q,t-Catalan matrix M[area, bounce]
# (and its transpose); (dinv, area) has the same matrix (Haglund 2008, Corollary 3.4).
_QT_PAIRS = {("area", "bounce"): False, ("bounce", "area"): True,
             ("dinv", "area"): False, ("area", "dinv"): True}


#: What names a statistic: its name, a :class:`Statistic`, or a function ``obj -> int``.
StatisticLike = str | Statistic | Callable[[Any], int]


class DistributionTooCostly(TooLarge):
    """A distribution that only enumeration can compute, beyond the enumeration limit."""


def _ends() -> dict[str, tuple[str, str]]:
    return {b.name: (b.source, b.target) for b in BIJECTIONS.values()}


def _array_to_counts(arr: np.ndarray) -> dict[tuple[int, ...], int]:
    return {tuple(int(i) for i in idx): int(arr[idx]) for idx in zip(*np.nonzero(arr), strict=True)}


def _direct_method(family: str, names: tuple[str, ...]):
    """``(evaluator n -> {values: count}, bytes(n), work(n))`` of a polynomial-time method, or None.

    ``bytes(n)`` estimates the peak memory of the method's work at size n from the true sizes
    of its coefficients (:data:`~catalan.statistics.recurrences.RECURRENCE_BYTES`), ``work(n)``
    its work units (:data:`~catalan.statistics.recurrences.RECURRENCE_WORK`).
    """
    if len(names) == 1 and (family, names[0]) in RECURRENCES:
        func = RECURRENCES[family, names[0]]
        return ((lambda n: _array_to_counts(func(n))), RECURRENCE_BYTES[family, names[0]],
                RECURRENCE_WORK[family, names[0]])
    if family != "dyck_path":
        return None
    if all(name in LOCAL for name in names):
        return ((lambda n: _array_to_counts(dyck_local_counts(list(names), n))),
                lambda n: local_counts_bytes(names, n), lambda n: local_counts_work(names, n))
    if names in _QT_PAIRS:
        transpose = _QT_PAIRS[names]

        def evaluate(n: int) -> dict[tuple[int, ...], int]:
            counts = qt_catalan_counts(n)
            return {(b, a) if transpose else (a, b): c for (a, b), c in counts.items()}
        return evaluate, qt_catalan_bytes, qt_catalan_work
    return None


def _plan(family: str, names: tuple[str, ...], n: int):
    """``(description, evaluator or None)``: how to compute the joint distribution."""
    method = _direct_method(family, names)
    if method is not None:
        return f"recurrence for {family} {', '.join(names)}", method, [Relation()] * len(names)
    ends = _ends()
    reach = [carried_from(family, name, ends) for name in names]
    for fam in sorted({fam for r in reach for fam, _ in r} - {family}):
        options = [[(stat, rel, min_n, chain) for (f, stat), (rel, min_n, chain) in r.items()
                    if f == fam] for r in reach]
        for combo in product(*options):
            chains = {c[3] for c in combo}
            if len(chains) != 1 or any(c[2] > n for c in combo):
                continue
            targets = tuple(c[0] for c in combo)
            method = _direct_method(fam, targets)
            if method is not None:
                (chain,) = chains
                desc = (f"recurrence for {fam} {', '.join(targets)}, carried from {fam} by "
                        f"{' then '.join(reversed(chain))}")
                return desc, method, [c[1].inverse() for c in combo]
    return None, None, None


def _user_statistic(fam: str, func: Callable[[Any], Any]) -> Statistic:
    """A user's callable as an (unregistered) statistic that checks each value is an integer."""
    name = getattr(func, "__name__", type(func).__name__)

    def checked(obj: CatalanObject) -> int:
        value = func(obj)
        if not is_integer(value):
            msg = (f"the statistic {name} returned {value!r} ({type(value).__name__}) on "
                   f"{obj!r}; it must return integers")
            raise InvalidStatisticValue(msg)
        return int(value)
    return Statistic(fam, name, checked, f"the user's function {name}")


def _resolve(family: str | type[CatalanObject],
             statistics: StatisticLike | Sequence[StatisticLike]) -> tuple[str, list[Statistic]]:
    fam = family_class(family).family
    single = isinstance(statistics, (str, Statistic)) or callable(statistics)
    if not single and (isinstance(statistics, Mapping) or not isinstance(statistics, Iterable)):
        msg = (f"statistics must be a name, a Statistic, a callable or a list of them; got "
               f"{statistics!r:.60} of type {type(statistics).__name__}")
        raise ArgumentTypeError(msg)
    items = [statistics] if single else list(statistics)  # type: ignore[arg-type]
    if not items:
        msg = f"give at least one statistic of {fam}; choose from {', '.join(sorted(STATISTICS.get(fam, {})))}"
        raise InvalidArgument(msg)
    return fam, [statistic(fam, s) if isinstance(s, (str, Statistic)) or not callable(s) else
                 _user_statistic(fam, s) for s in items]


def _registered(stat: Statistic) -> bool:
    return STATISTICS.get(stat.family, {}).get(stat.name) is stat


def _registered_plan(fam: str, stats: list[Statistic], n: int):
    """:func:`_plan` for registered statistics; a user's callable is only enumerated."""
    if all(_registered(s) for s in stats):
        return _plan(fam, tuple(s.name for s in stats), n)
    return None, None, None


def _vectorised(fam: str, stats: list[Statistic]) -> bool:
    return all(_registered(s) and (fam, s.name) in VECTORISED for s in stats)


def _catalan_text(n: int) -> str:
    """``C_n`` written out, or its order of magnitude past n = 2000 (no 4300-digit string)."""
    if n <= 2000:
        return f"{catalan_number(n):,}"
    if n > 10**15:  # lgamma would overflow; C_n = 4^n / (n^1.5 sqrt(pi)) (1 + O(1/n))
        if n.bit_length() > 1000:
            return "more than 10^(10^300)"
        return f"about 10^{n * 602059991328 // 10**12 - int(1.5 * log(n) / log(10)):,}"
    digits = (lgamma(2 * n + 1) - 2 * lgamma(n + 1) - log(n + 1)) / log(10)
    return f"about 10^{int(digits)}"


def _over(n: int, max_objects: int) -> bool:
    """Whether C_n > max_objects, without computing C_n when it is plainly larger (C_n >= 2^n, n >= 5)."""
    if n >= 5 and max_objects.bit_length() <= n:  # max_objects < 2^n
        return True
    return catalan_number(n) > max_objects


def distribution_method(family: str | type[CatalanObject],
                        statistics: StatisticLike | Sequence[StatisticLike], n: int) -> str:
    """How :func:`joint_distribution` computes these statistics at size n, with the cost.

    >>> distribution_method("dyck_path", "area", 30)
    'recurrence for dyck_path area (polynomial time)'
    >>> distribution_method("noncrossing_partition", "blocks", 20)
    'recurrence for dyck_path peaks, carried from dyck_path by biane (polynomial time)'
    >>> distribution_method("dyck_path", "tunnels", 5)
    'vectorised enumeration of C_5 = 42 packed words'
    >>> distribution_method("binary_tree", "path_length", 16)
    'vectorised enumeration of C_16 = 35,357,670 packed words'
    >>> distribution_method("binary_tree", lambda t: t.size, 10**6)
    'enumeration of C_1000000 = about 10^602050 objects'
    """
    n = check_size(n)
    fam, stats = _resolve(family, statistics)
    desc, _, _ = _registered_plan(fam, stats, n)
    if desc is not None:
        return f"{desc} (polynomial time)"
    if _vectorised(fam, stats):
        return f"vectorised enumeration of C_{n} = {_catalan_text(n)} packed words"
    return f"enumeration of C_{n} = {_catalan_text(n)} objects"


def joint_distribution(family: str | type[CatalanObject],
                       statistics: StatisticLike | Sequence[StatisticLike], n: int, *,
                       max_objects: int = ENUMERATION_LIMIT,
                       progress: bool | None = False) -> dict[tuple[int, ...], int]:
    """The joint distribution of statistics over the objects of size n: ``{values: count}``.

    Equivalent to ``Counter(tuple(s(x) for s in stats) for x in iterate(family, n))``, keys
    sorted. Uses a recurrence when :func:`distribution_method` finds one. Each statistic is a
    name, a :class:`Statistic` or a function ``obj -> int`` (enumerated). ``progress``: as in
    :func:`distribution`.

    Raises
    ------
    DistributionTooCostly
        If only enumeration applies and ``C_n > max_objects`` (checked before any work; see
        :func:`distribution` for the packed words' limit).
    catalan.TooLarge
        If the recurrence's arrays would not fit in the memory limit (checked before any work).
    catalan.statistics.UnknownStatistic, catalan.UnknownFamily
        Naming the valid choices.
    TypeError
        If ``max_objects`` is not an integer (booleans, floats and strings are refused).

    Examples
    --------
    >>> joint_distribution("dyck_path", ["peaks", "returns"], 3)
    {(1, 1): 1, (2, 1): 1, (2, 2): 2, (3, 3): 1}
    >>> joint_distribution("dyck_path", [lambda p: p.steps[0], "returns"], 2)
    {(1, 1): 1, (1, 2): 1}
    """
    n = check_size(n)
    explicit = max_objects is not ENUMERATION_LIMIT  # the default leaves packed words theirs
    max_objects = check_size(max_objects, "max_objects")
    fam, stats = _resolve(family, statistics)
    desc, method, relations = _registered_plan(fam, stats, n)
    if method is not None:
        func, need, work = method
        check_fits(need(n), f"the {desc} at n = {n}")
        check_work(work(n), f"the {desc} at n = {n:,}")
        counts: Counter[tuple[int, ...]] = Counter()
        for values, c in func(n).items():
            counts[tuple(r(v, n) for r, v in zip(relations, values, strict=True))] += c
        return dict(sorted(counts.items()))
    if _vectorised(fam, stats):
        limit, what = ((max_objects, "max_objects =") if explicit else
                       (VECTORISED_LIMIT, "the vectorised path's limit of"))
        if _over(n, limit):
            msg = (f"the distribution of {', '.join(s.qualname for s in stats)} at n = {n} needs "
                   f"C_{n} = {_catalan_text(n)} packed words, more than {what} {limit:,}")
            raise DistributionTooCostly(msg)
        check_fits(vectorised_bytes(n, len(stats)), f"the vectorised enumeration at n = {n}")
        return vectorised_distribution(fam, [s.name for s in stats], n, progress=progress)
    if _over(n, max_objects):
        fast = sorted(name for name in STATISTICS.get(fam, {})
                      if _plan(fam, (name,), n)[1] is not None)
        msg = (f"the distribution of {', '.join(s.qualname for s in stats)} at n = {n} needs "
               f"enumerating C_{n} = {_catalan_text(n)} objects, more than max_objects = "
               f"{max_objects:,}; statistics of {fam} with a recurrence: {', '.join(fast) or 'none'}")
        raise DistributionTooCostly(msg)
    funcs = [s.func for s in stats]
    cls = family_class(fam)
    objects = tracked(cls.iterate(n), catalan_number(n), "distribution", "objects",
                      enabled=progress, step=4096)
    if len(funcs) == 1:
        f = funcs[0]
        counts = Counter((f(x),) for x in objects)
    else:
        counts = Counter(tuple(f(x) for f in funcs) for x in objects)
    return dict(sorted(counts.items()))


def distribution(family: str | type[CatalanObject], statistic_name: StatisticLike, n: int, *,
                 max_objects: int = ENUMERATION_LIMIT,
                 progress: bool | None = False) -> dict[int, int]:
    """The exact distribution of a statistic over the objects of size ``n``: ``{value: count}``.

    Equivalent to ``Counter(stat(x) for x in iterate(family, n))`` with keys sorted; the counts
    sum to the Catalan number C_n.

    Parameters
    ----------
    family : str or type
        A registered family.
    statistic_name : str, Statistic or callable
        One of ``STATISTICS[family]``, or a function ``obj -> int`` (then enumerated).
    n : int
        The size.
    max_objects : int
        The most objects to enumerate when no recurrence applies. Left at its default
        (``ENUMERATION_LIMIT`` = 10^7), the enumeration of packed words
        (:mod:`catalan.statistics.vectorised`, about a hundred times faster per object) has its
        own limit, ``VECTORISED_LIMIT`` = 2 * 10^8 words; a value given bounds both.
    progress : bool or None
        Report an enumeration's progress on stderr (:mod:`catalan.progress`): ``None`` a bar
        on a terminal and a line every few seconds otherwise, ``True`` a bar, ``False``
        (default) nothing. A recurrence takes too little time to report.

    Returns
    -------
    dict
        Values in increasing order, each with the number of objects taking it (zero counts are
        omitted).

    Raises
    ------
    DistributionTooCostly
        If only enumeration applies and ``C_n > max_objects`` (checked before any work).
    UnknownStatistic, catalan.UnknownFamily
        Listing the valid choices.

    Notes
    -----
    Cost: polynomial in n when :func:`distribution_method` names a recurrence (area at n = 30
    takes milliseconds); otherwise enumeration, O(n C_n) time and O(n) memory (C_12 = 208,012
    objects take about a second).

    Examples
    --------
    >>> distribution("dyck_path", "peaks", 4)
    {1: 1, 2: 6, 3: 6, 4: 1}
    >>> distribution("noncrossing_partition", "blocks", 4) == distribution("dyck_path", "peaks", 4)
    True
    >>> distribution("ordered_tree", "root_degree", 4)
    {1: 5, 2: 5, 3: 3, 4: 1}
    >>> sum(distribution("dyck_path", "area", 30).values())
    3814986502092304
    >>> distribution("binary_tree", lambda t: t.code().count(1), 3)  # a callable is enumerated
    {3: 5}
    """
    joint = joint_distribution(family, statistic_name, n, max_objects=max_objects,
                               progress=progress)
    return {k[0]: v for k, v in joint.items()}


def generating_function(family: str | type[CatalanObject],
                        statistics: StatisticLike | Sequence[StatisticLike], n: int, *,
                        variables: Sequence[str] | None = None,
                        max_objects: int = ENUMERATION_LIMIT,
                        progress: bool | None = False) -> sympy.Poly:
    """``sum over objects x of size n of q^s1(x) t^s2(x) ...`` as a :class:`sympy.Poly`.

    One variable per statistic, named by ``variables`` (default q, t, u, v, w, x, y, z);
    ``progress`` as in :func:`distribution`.

    Raises
    ------
    DistributionTooCostly, UnknownStatistic, catalan.UnknownFamily
        As :func:`joint_distribution`; ``ValueError`` for a wrong number of variable names.

    Examples
    --------
    >>> generating_function("dyck_path", "area", 3)
    Poly(q**3 + q**2 + 2*q + 1, q, domain='ZZ')
    >>> generating_function("dyck_path", ["area", "bounce"], 3).as_expr()
    q**3 + q**2*t + q*t**2 + q*t + t**3
    """
    fam, stats = _resolve(family, statistics)
    names = tuple(variables) if variables is not None else VARIABLES[:len(stats)]
    if len(names) != len(stats) or len(set(names)) != len(names):
        msg = (f"give one distinct variable name per statistic: {len(stats)} statistics "
               f"({', '.join(s.name for s in stats)}), got variables={list(names)!r}"
               if variables is not None else
               f"at most {len(VARIABLES)} statistics at once, got {len(stats)}")
        raise InvalidArgument(msg)
    for name in names:  # sympy.symbols would read "x:3" as a range and "x,y" as two names
        if not isinstance(name, str):
            msg = f"a variable name must be a str, got {name!r} of type {type(name).__name__}"
            raise TypeError(msg)
        if not (name.isascii() and name.isidentifier()):
            msg = f"variable name {name!r} is not an ASCII identifier (letters, digits, _)"
            raise ValueError(msg)
    joint = joint_distribution(fam, stats, n, max_objects=max_objects, progress=progress)
    gens = [sympy.Symbol(name) for name in names]
    return sympy.Poly.from_dict(joint, *gens, domain="ZZ")


#: The kinds of :func:`q_catalan`: the statistic each one counts.
Q_CATALAN_KINDS = {"carlitz": "area", "macmahon": "major_index"}


def q_catalan(n: int, kind: str = "carlitz") -> sympy.Poly:
    """A q-Catalan number: ``sum q^area`` (Carlitz) or ``sum q^maj`` (MacMahon) over Dyck paths.

    Parameters
    ----------
    n : int
        The semilength.
    kind : {"carlitz", "macmahon"}
        ``"carlitz"`` (default): Carlitz and Riordan's ``C_n(q) = sum q^area``, with
        ``C_(n+1)(q) = sum_k q^k C_k(q) C_(n-k)(q)`` (Duke Math. J. 31, 1964), computed by the
        area-sequence program of :func:`~catalan.statistics.recurrences.q_catalan_coefficients`.
        ``"macmahon"``: MacMahon's ``sum q^maj = [2n choose n]_q / [n + 1]_q``, the major index
        of the valleys (SageMath's ``q_catalan_number``; MacMahon, *Combinatory Analysis*, 1915).

    Raises
    ------
    catalan.TooLarge
        If the work would not fit in the memory limit (estimated from the coefficient sizes,
        before any work).
    catalan.statistics.UnknownStatistic
        For another ``kind``, naming the choices.
    catalan.ArgumentTypeError
        If ``kind`` is not a str.

    Examples
    --------
    >>> q_catalan(3)
    Poly(q**3 + q**2 + 2*q + 1, q, domain='ZZ')
    >>> q_catalan(3, kind="macmahon")
    Poly(q**6 + q**4 + q**3 + q**2 + 1, q, domain='ZZ')
    >>> all(q_catalan(n) == generating_function("dyck_path", "area", n) for n in range(8))
    True
    >>> all(q_catalan(n, kind="macmahon") == generating_function("dyck_path", "major_index", n)
    ...     for n in range(8))
    True
    """
    n = check_size(n)
    if not isinstance(kind, str):
        msg = f"q_catalan's kind is a str, got {kind!r:.40} of type {type(kind).__name__}"
        raise ArgumentTypeError(msg)
    if kind not in Q_CATALAN_KINDS:
        msg = f"q_catalan has no kind {kind!r}; choose one of {', '.join(map(repr, Q_CATALAN_KINDS))}"
        raise UnknownStatistic(msg)
    if kind == "carlitz":
        check_fits(q_catalan_bytes(n), f"the q-Catalan (area) program at n = {n}")
        check_work(q_catalan_work(n), f"the q-Catalan (area) program at n = {n:,}")
        coeffs = q_catalan_coefficients(n)
    else:
        check_fits(macmahon_bytes(n), f"MacMahon's q-Catalan at n = {n}")
        check_work(macmahon_work(n), f"MacMahon's q-Catalan at n = {n:,}")
        coeffs = macmahon_coefficients(n)
    return sympy.Poly.from_dict({(i,): int(c) for i, c in enumerate(coeffs) if c},
                                sympy.Symbol("q"), domain="ZZ")


def qt_catalan(n: int) -> sympy.Poly:
    """The q,t-Catalan number ``C_n(q, t) = sum q^area t^bounce`` over Dyck paths (Haglund).

    Haglund's recurrence (*The q,t-Catalan numbers and the space of diagonal harmonics*, 2008,
    Theorem 3.10) on FLINT's bivariate polynomials. The polynomial is symmetric in q and t and
    equals ``sum q^dinv t^area`` (Garsia and Haglund 2002; Haglund 2008, Corollary 3.4); the
    tests check both.

    Raises
    ------
    catalan.TooLarge
        If Haglund's table would not fit in the memory limit (estimated from its term counts
        and coefficient sizes, before any work).

    >>> qt_catalan(3).as_expr()
    q**3 + q**2*t + q*t**2 + q*t + t**3
    """
    n = check_size(n)
    check_fits(qt_catalan_bytes(n), f"Haglund's recurrence at n = {n}")
    check_work(qt_catalan_work(n), f"Haglund's recurrence at n = {n:,}")
    return _mpoly_to_poly(qt_catalan_mpoly(n), sympy.symbols("q t"))


def _mpoly_to_poly(poly: Any, gens: Sequence[Any]) -> sympy.Poly:
    """A sympy ``Poly`` in two variables from a FLINT ``fmpz_mpoly``, through its dense form.

    Building the dense representation directly avoids ``Poly.from_dict``'s conversion of every
    term (about half the time of ``qt_catalan(30)`` otherwise).
    """
    from sympy.polys.domains import ZZ
    from sympy.polys.polyclasses import DMP

    monoms, coeffs = poly.monoms(), poly.coeffs()
    if not monoms:
        return sympy.Poly(0, *gens, domain="ZZ")
    if ZZ.dtype is not type(coeffs[0]):  # sympy's pure-Python ground types
        coeffs = [ZZ(int(c)) for c in coeffs]
    top_q = max(e[0] for e in monoms)
    top_t = max(e[1] for e in monoms)
    rows = [[ZZ.zero] * (top_t + 1) for _ in range(top_q + 1)]
    for e, c in zip(monoms, coeffs, strict=True):
        rows[top_q - e[0]][top_t - e[1]] = c
    rep = []
    for row in rows:  # dense rows drop their leading zeros; a zero row is []
        lead = next((i for i, c in enumerate(row) if c), len(row))
        rep.append(row[lead:])
    return sympy.Poly.new(DMP(rep, ZZ, 1), *gens)


def narayana_polynomial(n: int) -> sympy.Poly:
    """The Narayana polynomial ``N_n(t) = sum_k N(n, k) t^k``: Dyck paths by their peaks.

    ``N(n, k) = binomial(n, k) binomial(n, k - 1) / n`` (Narayana 1955); ``N_0 = 1``. The
    coefficients follow from their ratios, O(n) multiplications.

    Raises
    ------
    catalan.TooLarge
        If the n + 1 coefficients of up to 2n bits would not fit in the memory limit (checked
        before any work).

    >>> narayana_polynomial(3)
    Poly(t**3 + 3*t**2 + t, t, domain='ZZ')
    """
    n = check_size(n)
    check_fits(3 * (n + 1) * (2 * n + 64) // 8, f"the Narayana polynomial of degree {n:,}")
    t = sympy.Symbol("t")
    return sympy.Poly.from_dict({(k,): c for k, c in enumerate(narayana_row(n)) if c}, t,
                                domain="ZZ")
