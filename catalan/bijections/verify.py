"""Exhaustive verification of the registered bijections for all small sizes.

For a bijection ``f: A -> B`` and each size n, :func:`verify` runs through every object x of A
of size n and checks that ``f(x)`` is a valid object of B of size n (it is an instance of B's
class and survives the validating round trip ``B.parse(str(f(x))) == f(x)``), that no two x
have the same image (a hash set), and that ``f.inverse(f(x)) == x``. Injectivity plus
``|A_n| = C_n = |B_n|`` (checked: the number of distinct images is ``B.count(n)``) makes f onto
B_n; and an inverse that undoes f on all of A_n is then f's inverse on all of B_n, so
``f(f.inverse(y)) == y`` needs no separate pass.

The maps of a family onto itself (:data:`~catalan.bijections.automorphism_registry.AUTOMORPHISMS`) get
the same checks with source = target, and, when they declare an order k (2 for an involution),
the check that k applications of the map give every object back.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from catalan._checks import check_size
from catalan.bijections._graph import BIJECTIONS, Bijection, UnknownBijection
from catalan.bijections.automorphism_registry import AUTOMORPHISMS, Automorphism
from catalan.errors import ArgumentTypeError, CatalanError
from catalan.families import family_class
from catalan.limits import check_object_size, check_work, get_work_limit
from catalan.numbers import catalan_number
from catalan.progress import tracked

__all__ = ["BijectionCheck", "Counterexample", "VerificationError", "VerificationReport",
           "check_unit_work", "verify", "verify_work"]

#: Work units each registered check spends on one object of size n, per size unit (n + 1): the
#: map, the validating text round trip, the hash and the inverse (and, for a map of order k, its
#: k - 1 further applications). Calibrated per check from ``verify(m, [name])`` in four runs on
#: a shared machine (CPU time, medians of 3 runs at m = 7 and 8 and one at m = 9, at load 1;
#: at m = 8 and 9 at load 4-7; at m = 8 at load 9-13 and again at load 3, where single checks
#: took up to twice as long as at first): each is 1.6x the largest of its seven per-unit costs,
#: rounded up to 500. So the estimate bounds each check on its own, and their sum bounds
#: ``verify`` of all of them: ``verify(8)`` of the 46 checks (about 13 s) is admitted under the
#: default work limit, ``verify(9)`` (about 49 s) is not.
#: ``benchmarks/bench_work_limits.py`` prints each check's estimate against its CPU time.
VERIFY_UNIT_WORK: dict[str, int] = {
    "area_rows": 10_500, "products": 8_500, "arcs": 24_500, "rows": 19_500, "biane": 21_500,
    "stack_sorting": 11_500, "contour": 16_000, "preorder_degrees": 13_000, "rotation": 13_500,
    "1L0R": 12_500, "1R0L": 15_500, "dual_tree": 33_500, "add_root": 11_500,
    "natural_correspondence": 14_500, "queue_arcs": 12_000, "same_ends_matching": 20_500,
    "same_ends_partition": 33_500, "krattenthaler_123": 15_000, "krattenthaler_132": 17_000,
    "decreasing_stack_sorting": 15_500, "stack_pushes": 14_000, "billey_jockusch_stanley": 17_000,
    "simion_schmidt": 25_000, "reverse_231_132": 17_000, "complement_231_213": 17_000,
    "inverse_231_312": 15_500, "reverse_213_312": 16_500, "complement_132_312": 20_500,
    "reverse_123_321": 15_500, "complement_123_321": 17_000, "column_heights": 13_500,
    "parentheses": 4_000, "north_east": 3_500, "parque_heights": 5_500, "inverse_123": 13_500,
    "inverse_132": 25_000, "inverse_213": 18_000, "inverse_321": 17_500,
    "reverse_complement_123": 13_500, "reverse_complement_321": 12_500, "zeta": 15_000,
    "dyck_reverse": 10_000, "lalanne_kreweras": 11_500, "binary_tree_mirror": 16_000,
    "ordered_tree_mirror": 27_000, "kreweras_complement": 25_000,
}
#: The per-unit work of a check that is not registered (a user's :class:`Bijection` or
#: :class:`~catalan.Automorphism` object): the slowest registered one's. A user's map may be slower
#: still; the estimate cannot know, so raise the work limit for a slow one.
VERIFY_DEFAULT_UNIT_WORK = max(VERIFY_UNIT_WORK.values())
#: Work units of one check besides its objects (resolving the families, counting).
VERIFY_CHECK_WORK = 10**6


class VerificationError(CatalanError, AssertionError):
    """Raised by :func:`verify` (when asked) if a bijection fails a check."""


@dataclass(frozen=True, slots=True)
class Counterexample:
    """The first object (smallest size, then canonical order) on which a check failed."""

    bijection: str
    n: int
    check: str  #: one of "valid image", "injective", "onto", "round trip", "order", "raised"
    obj: object
    detail: str

    def __str__(self) -> str:
        return f"{self.bijection} at n = {self.n}: {self.check} fails on {self.obj!r}: {self.detail}"


@dataclass(frozen=True, slots=True)
class BijectionCheck:
    """The outcome for one bijection: sizes checked, objects mapped and the first failure."""

    name: str
    source: str
    target: str
    max_n: int
    objects: int
    counterexample: Counterexample | None

    @property
    def ok(self) -> bool:
        """Whether every check passed."""
        return self.counterexample is None


@dataclass(frozen=True, slots=True)
class VerificationReport:
    """What :func:`verify` found: one :class:`BijectionCheck` per bijection.

    ``ok`` is true when every bijection passed; ``failures`` lists the others; ``str(report)``
    is a one-line-per-bijection summary.
    """

    max_n: int
    checks: tuple[BijectionCheck, ...]

    @property
    def ok(self) -> bool:
        """Whether every bijection passed."""
        return all(c.ok for c in self.checks)

    @property
    def failures(self) -> tuple[BijectionCheck, ...]:
        """The checks that found a counterexample."""
        return tuple(c for c in self.checks if not c.ok)

    def __str__(self) -> str:
        lines = [f"verified {len(self.checks)} bijection(s) for n <= {self.max_n}: "
                 f"{'all passed' if self.ok else f'{len(self.failures)} failed'}"]
        for c in self.checks:
            status = "ok" if c.ok else f"FAILED: {c.counterexample}"
            lines.append(f"  {c.name:<19} {c.source} -> {c.target} ({c.objects} objects): {status}")
        return "\n".join(lines)

    def __repr__(self) -> str:
        state = "all passed" if self.ok else f"{len(self.failures)} failed, first {self.failures[0].name}"
        return f"<VerificationReport: {len(self.checks)} bijection(s) for n <= {self.max_n}: {state}>"

    def _repr_html_(self) -> str:
        """For Jupyter: one table row per bijection, the failures first."""
        from html import escape

        checks = sorted(self.checks, key=lambda c: c.ok)
        rows = "".join(
            f"<tr><td>{escape(c.name)}</td><td>{escape(c.source)} &rarr; {escape(c.target)}</td>"
            f"<td>{c.objects:,}</td><td>{'ok' if c.ok else escape(f'FAILED: {c.counterexample}')}"
            f"</td></tr>" for c in checks)
        return (f"<p>verified {len(self.checks)} bijection(s) for n &le; {self.max_n}: "
                f"{'all passed' if self.ok else f'{len(self.failures)} failed'}</p><table><thead>"
                f"<tr><th>bijection</th><th>families</th><th>objects</th><th>result</th></tr>"
                f"</thead><tbody>{rows}</tbody></table>")

    def raise_for_failures(self) -> None:
        """Raise :class:`VerificationError` naming the first counterexample, if any."""
        if not self.ok:
            first = self.failures[0].counterexample
            msg = f"bijection check failed: {first}"
            raise VerificationError(msg)


def _check(b: Bijection | Automorphism, max_n: int) -> BijectionCheck:
    source = family_class(b.source)
    target = family_class(b.target)
    forward, inverse = b.forward, b.inverse
    order = b.order if isinstance(b, Automorphism) else None
    mapped = 0
    for n in range(max_n + 1):
        preimage: dict[object, object] = {}
        for x in source.iterate(n):
            mapped += 1
            try:
                y = forward(x)
            except Exception as exc:  # any failure is a counterexample
                return _fail(b, max_n, mapped, n, "raised", x, f"forward raised {exc!r}")
            if type(y) is not target or y.size != n:
                detail = f"the image {y!r} is not a {target.__name__} of size {n}"
                return _fail(b, max_n, mapped, n, "valid image", x, detail)
            try:
                valid = target.parse(str(y)) == y
            except ValueError as exc:
                valid = False
                detail = f"the image {y!r} is invalid: {exc}"
            else:
                detail = f"the image {y!r} does not survive parse(str(.))"
            if not valid:
                return _fail(b, max_n, mapped, n, "valid image", x, detail)
            other = preimage.setdefault(y, x)
            if other is not x:
                detail = f"{other!r} and {x!r} both map to {y!r}"
                return _fail(b, max_n, mapped, n, "injective", x, detail)
            try:
                back = inverse(y)
            except Exception as exc:
                return _fail(b, max_n, mapped, n, "raised", x, f"the inverse raised {exc!r} on {y!r}")
            if back != x:
                detail = f"it maps to {y!r}, which the inverse maps to {back!r}"
                return _fail(b, max_n, mapped, n, "round trip", x, detail)
            if order is not None:
                z = y
                for _ in range(order - 1):
                    z = forward(z)
                if z != x:
                    detail = f"applying the map {order} times gives {z!r}"
                    return _fail(b, max_n, mapped, n, "order", x, detail)
        expected = target.count(n)
        if len(preimage) != expected:
            missing = next((y for y in target.iterate(n) if y not in preimage), None)
            detail = (f"{len(preimage)} distinct images for {expected} {target.__name__} objects; "
                      f"{missing!r} is missed")
            return _fail(b, max_n, mapped, n, "onto", missing, detail)
    return BijectionCheck(b.name, b.source, b.target, max_n, mapped, None)


def _fail(b: Bijection | Automorphism, max_n: int, mapped: int, n: int, check: str, obj: object,
          detail: str) -> BijectionCheck:
    return BijectionCheck(b.name, b.source, b.target, max_n, mapped,
                          Counterexample(b.name, n, check, obj, detail))


def _resolve(name: object) -> Bijection | Automorphism:
    if not isinstance(name, str):
        msg = (f"a bijection is a name, a Bijection or an Automorphism; got {name!r:.60} of type "
               f"{type(name).__name__}")
        raise ArgumentTypeError(msg)
    found = BIJECTIONS.get(name) or AUTOMORPHISMS.get(name)
    if found is None:
        msg = (f"unknown bijection {name!r}; choose one of "
               f"{', '.join(sorted([*BIJECTIONS, *AUTOMORPHISMS]))}")
        raise UnknownBijection(msg)
    return found


def check_unit_work(check: Bijection | Automorphism) -> int:
    """Work units ``check`` spends on an object of size n, per size unit, in :func:`verify`.

    A registered bijection or map has its own calibrated figure (:data:`VERIFY_UNIT_WORK`);
    any other object, the slowest registered one's (:data:`VERIFY_DEFAULT_UNIT_WORK`).

    >>> check_unit_work(BIJECTIONS["parentheses"]), check_unit_work(AUTOMORPHISMS["kreweras_complement"])
    (4000, 25000)
    """
    registered = BIJECTIONS.get(check.name) or AUTOMORPHISMS.get(check.name)
    if registered is check and check.name in VERIFY_UNIT_WORK:
        return VERIFY_UNIT_WORK[check.name]
    return VERIFY_DEFAULT_UNIT_WORK


def verify_work(max_n: int, checks: int | Iterable[str | Bijection | Automorphism] = 1) -> int:
    r"""The work estimate of :func:`verify` up to ``max_n`` for ``checks``: a list of bijections
    and maps (names or objects), or a number of checks each as slow as the slowest registered one.

    ``sum_c (VERIFY_UNIT_WORK[c] * sum_{n <= max_n} (n + 1) C_n + VERIFY_CHECK_WORK)`` work
    units: each check's term is its own upper bound (:func:`check_unit_work`), so the estimate
    bounds every check alone as well as all of them together. Past n = 60 (about ``10**36``
    units already) the sum stops once it is over the work limit, so a huge ``max_n`` costs no
    time to estimate.

    >>> verify_work(4, ["parentheses"])  # 1 + 2 + 2*3 + 5*4 + 14*5 = 99 object size units
    1396000
    >>> verify_work(4, 2) == 2 * (VERIFY_DEFAULT_UNIT_WORK * 99 + VERIFY_CHECK_WORK)
    True
    """
    if isinstance(checks, int):
        units, count_checks = VERIFY_DEFAULT_UNIT_WORK * checks, checks
    else:
        chosen = [c if isinstance(c, (Bijection, Automorphism)) else _resolve(c) for c in checks]
        units, count_checks = sum(check_unit_work(c) for c in chosen), len(chosen)
    total, count, limit = 0, 1, get_work_limit()
    for n in range(max_n + 1):
        total += (n + 1) * count
        if n >= 60 and units * total > limit:
            break
        count = count * 2 * (2 * n + 1) // (n + 2)  # C_{n+1}
    return units * total + VERIFY_CHECK_WORK * count_checks


def verify(max_n: int, bijections: Iterable[str | Bijection | Automorphism] | None = None, *,
           raise_on_failure: bool = False, progress: bool | None = False) -> VerificationReport:
    """Check bijections and maps of a family onto itself exhaustively for all sizes ``0..max_n``.

    Parameters
    ----------
    max_n : int
        The largest size checked.
    bijections : iterable of str, Bijection or Automorphism, optional
        Names of registered bijections or maps (:data:`~catalan.AUTOMORPHISMS`), or
        :class:`Bijection`/:class:`~catalan.Automorphism` objects (registered or not, e.g. one
        under development); every registered bijection and map by default.
    raise_on_failure : bool
        Raise :class:`VerificationError` on the first failing bijection instead of only
        reporting it.
    progress : bool or None
        Report progress on stderr, one step per bijection or map (:mod:`catalan.progress`):
        ``None`` a bar on a terminal and a line every few seconds otherwise, ``True`` a bar,
        ``False`` (default) nothing.

    Returns
    -------
    VerificationReport
        One :class:`BijectionCheck` per bijection or map, with the first counterexample of each
        (a map's check has the same family as source and target).

    Raises
    ------
    VerificationError
        If ``raise_on_failure`` and a check fails.
    catalan.bijections.UnknownBijection
        If a name is not registered (the message lists them).

    Notes
    -----
    Cost: sum over n <= max_n of C_n objects per bijection, each mapped, validated through its
    text form, hashed and mapped back (and, for a map of order k, mapped k - 1 more times), so
    O(C_{max_n} max_n) per bijection or map; the images of one size are held in a hash set
    (``2 C_{max_n}`` objects). Both are checked before any work starts: the work against
    :func:`catalan.get_work_limit` (:func:`verify_work`) and the set against
    :func:`catalan.get_memory_limit`. The work estimate is the sum of each check's own upper
    bound (:data:`VERIFY_UNIT_WORK`, calibrated per check); ``verify(8)`` of all 46 checks is
    admitted (estimated at about 13 s of CPU; it took 3.8 s at load 1 and 8.2 s at load 12),
    ``verify(9)`` is refused (about 49 s; it took 15-16 s at load 1-7): raise the work limit
    for it.

    Examples
    --------
    >>> report = verify(6)
    >>> report.ok, len(report.checks) == len(BIJECTIONS) + len(AUTOMORPHISMS)
    (True, True)
    >>> print(verify(4, ["lalanne_kreweras"]))
    verified 1 bijection(s) for n <= 4: all passed
      lalanne_kreweras    dyck_path -> dyck_path (23 objects): ok
    >>> import catalan
    >>> broken = Bijection("broken", "dyck_path", "parentheses",
    ...                    lambda p: catalan.Parentheses("()" * p.size),
    ...                    lambda q: catalan.DyckPath((1, 0) * q.size))
    >>> print(verify(3, [broken]).failures[0].counterexample)
    broken at n = 2: injective fails on DyckPath((1, 1, 0, 0)): DyckPath((1, 0, 1, 0)) and DyckPath((1, 1, 0, 0)) both map to Parentheses('()()')
    """
    max_n = check_size(max_n, "max_n")
    if bijections is not None and (isinstance(bijections, (str, Bijection, Automorphism))
                                   or not isinstance(bijections, Iterable)):
        msg = (f"bijections must be a list of names, Bijection or Automorphism objects; got "
               f"{bijections!r:.60} of type {type(bijections).__name__}")
        raise ArgumentTypeError(msg)
    chosen = [*BIJECTIONS.values(), *AUTOMORPHISMS.values()] if bijections is None else [
        b if isinstance(b, (Bijection, Automorphism)) else _resolve(b) for b in bijections
    ]
    check_work(verify_work(max_n, chosen),
               f"verifying {len(chosen)} bijection(s) and map(s) for n <= {max_n:,}")
    if chosen:
        check_object_size(max_n, count=2 * catalan_number(max_n))
    checks = []
    for b in tracked(chosen, len(chosen), "verify", "bijections", enabled=progress):
        result = _check(b, max_n)
        checks.append(result)
        if raise_on_failure and not result.ok:
            VerificationReport(max_n, tuple(checks)).raise_for_failures()
    return VerificationReport(max_n, tuple(checks))
