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
from collections.abc import Sequence
from itertools import product
from math import prod
from typing import TYPE_CHECKING

from catalan._checks import check_size
from catalan.bijections import BIJECTIONS
from catalan.errors import InvalidArgument, TooLarge
from catalan.families import CatalanObject, family_class
from catalan.limits import check_fits
from catalan.numbers import catalan_number, narayana_number
from catalan.statistics.base import STATISTICS, Statistic, statistic
from catalan.statistics.carried import Relation, carried_from
from catalan.statistics.recurrences import (
    LOCAL,
    RECURRENCES,
    dyck_local_counts,
    q_catalan_coefficients,
    qt_catalan_coefficients,
)

if TYPE_CHECKING:  # sympy (half a second) and numpy are imported where used: 'import catalan' stays quick
    import numpy as np
    import sympy

__all__ = [
    "ENUMERATION_LIMIT",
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


class DistributionTooCostly(TooLarge):
    """A distribution that only enumeration can compute, beyond the enumeration limit."""


def _ends() -> dict[str, tuple[str, str]]:
    return {b.name: (b.source, b.target) for b in BIJECTIONS.values()}


def _array_to_counts(arr: np.ndarray) -> dict[tuple[int, ...], int]:
    import numpy as np
    return {tuple(int(i) for i in idx): int(arr[idx]) for idx in zip(*np.nonzero(arr), strict=True)}


def _direct_method(family: str, names: tuple[str, ...]):
    """``(evaluator n -> {values: count}, bytes(n))`` of a polynomial-time method, or None.

    ``bytes(n)`` is a lower bound on the memory the method's arrays take at size n.
    """
    if len(names) == 1 and (family, names[0]) in RECURRENCES:
        func = RECURRENCES[family, names[0]]
        if names[0] in ("area", "bounce", "dinv"):  # Carlitz: n arrays of n^2 / 2 coefficients
            return (lambda n: _array_to_counts(func(n))), lambda n: 8 * n**3 // 6
        return (lambda n: _array_to_counts(func(n))), lambda n: 8 * (n + 1) ** 2
    if family != "dyck_path":
        return None
    if all(name in LOCAL for name in names):
        def need(n: int) -> int:  # one array per height: (n + 1) times the product of the ranges
            return 8 * (n + 1) * prod(LOCAL[name][1](n) + 1 for name in names)
        return (lambda n: _array_to_counts(dyck_local_counts(list(names), n))), need
    if names in _QT_PAIRS:
        transpose = _QT_PAIRS[names]
        # Haglund's table: the matrices of C_(m,k), m <= n, k <= m, of (m^2 / 2)^2 entries
        return (lambda n: _array_to_counts(qt_catalan_coefficients(n).T if transpose
                                           else qt_catalan_coefficients(n))), lambda n: n**6 // 12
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


def _resolve(family: str | type[CatalanObject], statistics: str | Statistic | Sequence[str | Statistic]
             ) -> tuple[str, list[Statistic]]:
    fam = family_class(family).family
    items = [statistics] if isinstance(statistics, (str, Statistic)) else list(statistics)
    if not items:
        msg = f"give at least one statistic of {fam}; choose from {', '.join(sorted(STATISTICS.get(fam, {})))}"
        raise InvalidArgument(msg)
    return fam, [statistic(fam, s) for s in items]


def distribution_method(family: str | type[CatalanObject],
                        statistics: str | Statistic | Sequence[str | Statistic], n: int) -> str:
    """How :func:`joint_distribution` computes these statistics at size n, with the cost.

    >>> distribution_method("dyck_path", "area", 30)
    'recurrence for dyck_path area (polynomial time)'
    >>> distribution_method("noncrossing_partition", "blocks", 20)
    'recurrence for dyck_path peaks, carried from dyck_path by biane (polynomial time)'
    >>> distribution_method("dyck_path", "tunnels", 5)
    'enumeration of C_5 = 42 objects'
    """
    n = check_size(n)
    fam, stats = _resolve(family, statistics)
    desc, _, _ = _plan(fam, tuple(s.name for s in stats), n)
    if desc is not None:
        return f"{desc} (polynomial time)"
    return f"enumeration of C_{n} = {catalan_number(n):,} objects"


def joint_distribution(family: str | type[CatalanObject],
                       statistics: str | Statistic | Sequence[str | Statistic], n: int, *,
                       max_objects: int = ENUMERATION_LIMIT) -> dict[tuple[int, ...], int]:
    """The joint distribution of statistics over the objects of size n: ``{values: count}``.

    Equivalent to ``Counter(tuple(s(x) for s in stats) for x in iterate(family, n))``, keys
    sorted. Uses a recurrence when :func:`distribution_method` finds one.

    Raises
    ------
    DistributionTooCostly
        If only enumeration applies and ``C_n > max_objects`` (checked before any work).
    catalan.TooLarge
        If the recurrence's arrays would not fit in the memory limit (checked before any work).
    catalan.statistics.UnknownStatistic, catalan.UnknownFamily
        Naming the valid choices.

    Examples
    --------
    >>> joint_distribution("dyck_path", ["peaks", "returns"], 3)
    {(1, 1): 1, (2, 1): 1, (2, 2): 2, (3, 3): 1}
    """
    n = check_size(n)
    fam, stats = _resolve(family, statistics)
    desc, method, relations = _plan(fam, tuple(s.name for s in stats), n)
    if method is not None:
        func, need = method
        check_fits(need(n), f"the {desc} at n = {n}")
        counts: Counter[tuple[int, ...]] = Counter()
        for values, c in func(n).items():
            counts[tuple(r(v, n) for r, v in zip(relations, values, strict=True))] += c
        return dict(sorted(counts.items()))
    total = catalan_number(n)
    if total > max_objects:
        fast = sorted(name for name in STATISTICS.get(fam, {})
                      if _plan(fam, (name,), n)[1] is not None)
        msg = (f"the distribution of {', '.join(s.qualname for s in stats)} at n = {n} needs "
               f"enumerating C_{n} = {total:,} objects, more than max_objects = {max_objects:,}; "
               f"statistics of {fam} with a recurrence: {', '.join(fast) or 'none'}")
        raise DistributionTooCostly(msg)
    funcs = [s.func for s in stats]
    cls = family_class(fam)
    if len(funcs) == 1:
        f = funcs[0]
        counts = Counter((f(x),) for x in cls.iterate(n))
    else:
        counts = Counter(tuple(f(x) for f in funcs) for x in cls.iterate(n))
    return dict(sorted(counts.items()))


def distribution(family: str | type[CatalanObject], statistic_name: str | Statistic, n: int, *,
                 max_objects: int = ENUMERATION_LIMIT) -> dict[int, int]:
    """The exact distribution of a statistic over the objects of size ``n``: ``{value: count}``.

    Equivalent to ``Counter(stat(x) for x in iterate(family, n))`` with keys sorted; the counts
    sum to the Catalan number C_n.

    Parameters
    ----------
    family : str or type
        A registered family.
    statistic_name : str or Statistic
        One of ``STATISTICS[family]``.
    n : int
        The size.
    max_objects : int
        The most objects to enumerate when no recurrence applies.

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
    """
    joint = joint_distribution(family, statistic_name, n, max_objects=max_objects)
    return {k[0]: v for k, v in joint.items()}


def generating_function(family: str | type[CatalanObject],
                        statistics: str | Statistic | Sequence[str | Statistic], n: int, *,
                        variables: Sequence[str] | None = None,
                        max_objects: int = ENUMERATION_LIMIT) -> sympy.Poly:
    """``sum over objects x of size n of q^s1(x) t^s2(x) ...`` as a :class:`sympy.Poly`.

    One variable per statistic, named by ``variables`` (default q, t, u, v, w, x, y, z).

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
    joint = joint_distribution(fam, stats, n, max_objects=max_objects)
    import sympy

    gens = sympy.symbols(names)
    return sympy.Poly.from_dict(joint, *gens, domain="ZZ")


def q_catalan(n: int) -> sympy.Poly:
    """The q-Catalan number ``C_n(q) = sum q^area`` over Dyck paths of semilength n.

    Carlitz and Riordan's recurrence ``C_(n+1)(q) = sum_k q^k C_k(q) C_(n-k)(q)`` (Duke Math.
    J. 31, 1964); O(n^4), exact.

    >>> q_catalan(3)
    Poly(q**3 + q**2 + 2*q + 1, q, domain='ZZ')
    """
    n = check_size(n)
    check_fits(8 * n**3 // 6, f"the q-Catalan recurrence at n = {n}")
    coeffs = q_catalan_coefficients(n)
    import sympy

    return sympy.Poly.from_dict({(i,): int(c) for i, c in enumerate(coeffs) if c},
                                sympy.Symbol("q"), domain="ZZ")


def qt_catalan(n: int) -> sympy.Poly:
    """The q,t-Catalan number ``C_n(q, t) = sum q^area t^bounce`` over Dyck paths (Haglund).

    Haglund's recurrence (*The q,t-Catalan numbers and the space of diagonal harmonics*, 2008,
    Theorem 3.10). The polynomial is symmetric in q and t and equals ``sum q^dinv t^area``
    (Garsia and Haglund 2002; Haglund 2008, Corollary 3.4); the tests check both.

    >>> qt_catalan(3).as_expr()
    q**3 + q**2*t + q*t**2 + q*t + t**3
    """
    n = check_size(n)
    check_fits(n**6 // 12, f"Haglund's recurrence at n = {n}")
    mat = qt_catalan_coefficients(n)
    import sympy

    q, t = sympy.symbols("q t")
    return sympy.Poly.from_dict(_array_to_counts(mat), q, t, domain="ZZ")


def narayana_polynomial(n: int) -> sympy.Poly:
    """The Narayana polynomial ``N_n(t) = sum_k N(n, k) t^k``: Dyck paths by their peaks.

    ``N(n, k) = binomial(n, k) binomial(n, k - 1) / n`` (Narayana 1955); ``N_0 = 1``.

    >>> narayana_polynomial(3)
    Poly(t**3 + 3*t**2 + t, t, domain='ZZ')
    """
    n = check_size(n)
    import sympy

    t = sympy.Symbol("t")
    return sympy.Poly.from_dict({(k,): narayana_number(n, k) for k in range(n + 1)
                                 if narayana_number(n, k)}, t, domain="ZZ")
