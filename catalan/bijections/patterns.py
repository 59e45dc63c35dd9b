"""Bijections of the pattern-avoiding permutations: to Dyck paths, between the six classes of S_3,
and the symmetries that fix a class.

* To Dyck paths (each the class's code, see :mod:`catalan.families.patterns`):
  ``krattenthaler_123``, ``krattenthaler_132`` (Krattenthaler 2001), ``stack_pushes`` (312;
  Knuth 1968), ``decreasing_stack_sorting`` (213) and ``billey_jockusch_stanley`` (321).
* ``simion_schmidt``: 132 to 123 keeping the left-to-right minima (values and positions).
* The symmetries of the square act on the six classes (Simion and Schmidt 1985):
  reversal ``pi(n), ..., pi(1)``, complement ``n + 1 - pi(i)`` and inverse turn an avoider of p
  into an avoider of the reversed, complemented or inverted pattern. The maps between two
  different classes are bijections of the graph (``reverse_231_132``, ...); those that fix a
  class are registered in :data:`~catalan.AUTOMORPHISMS` (``inverse_132``, ...).

Every map is iterative and O(n) (``krattenthaler_132`` O(n log n)).

References: R. Simion and F. W. Schmidt, "Restricted permutations", European J. Combin. 6
(1985) 383-406; C. Krattenthaler, "Permutations with restricted patterns and Dyck paths", Adv.
in Appl. Math. 27 (2001) 510-530; S. C. Billey, W. Jockusch and R. P. Stanley, J. Algebraic
Combin. 2 (1993) 345-374; D. E. Knuth, TAOCP vol. 1 (1968), 2.2.1.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from catalan.bijections._graph import Bijection, register_bijection
from catalan.bijections.automorphism_registry import Automorphism, register_automorphism
from catalan.families import (
    Avoiding123Permutation,
    Avoiding132Permutation,
    Avoiding213Permutation,
    Avoiding312Permutation,
    Avoiding321Permutation,
    AvoidingPermutation,
    DyckPath,
)
from catalan.families.patterns import PatternAvoidingPermutation
from catalan.families.permutation import stack_word

__all__ = [
    "complement_permutation",
    "complement_values",
    "dyck_path_to_123_avoiding",
    "dyck_path_to_132_avoiding",
    "dyck_path_to_213_avoiding",
    "dyck_path_to_312_avoiding",
    "dyck_path_to_321_avoiding",
    "inverse_permutation",
    "inverse_values",
    "permutation_to_dyck_path",
    "reverse_complement_permutation",
    "reverse_permutation",
    "reverse_values",
    "simion_schmidt",
    "simion_schmidt_inverse",
]

_dyck = DyckPath._from_trusted

#: The pattern of each class, as the string the bijection names use.
_CLASSES: dict[str, type] = {
    "123": Avoiding123Permutation,
    "132": Avoiding132Permutation,
    "213": Avoiding213Permutation,
    "231": AvoidingPermutation,
    "312": Avoiding312Permutation,
    "321": Avoiding321Permutation,
}


def reverse_values(values: Sequence[int]) -> tuple[int, ...]:
    """The reversal ``pi(n), ..., pi(1)``: it turns an avoider of p into one of p reversed.

    >>> reverse_values((2, 3, 1))
    (1, 3, 2)
    """
    return tuple(values[::-1])


def complement_values(values: Sequence[int]) -> tuple[int, ...]:
    """The complement ``n + 1 - pi(i)``: it turns an avoider of p into one of p complemented.

    >>> complement_values((2, 3, 1))
    (2, 1, 3)
    """
    m = len(values) + 1
    return tuple(m - x for x in values)


def inverse_values(values: Sequence[int]) -> tuple[int, ...]:
    """The inverse permutation: it turns an avoider of p into one of the inverse of p.

    >>> inverse_values((2, 3, 1))
    (3, 1, 2)
    """
    out = [0] * len(values)
    for i, x in enumerate(values, start=1):
        out[x - 1] = i
    return tuple(out)


#: The class of each pattern, keyed by the pattern.
_BY_PATTERN: dict[tuple[int, ...], type] = {
    (1, 2, 3): Avoiding123Permutation,
    (1, 3, 2): Avoiding132Permutation,
    (2, 1, 3): Avoiding213Permutation,
    (2, 3, 1): AvoidingPermutation,
    (3, 1, 2): Avoiding312Permutation,
    (3, 2, 1): Avoiding321Permutation,
}


def _make(pattern: tuple[int, ...], values: tuple[int, ...]) -> Any:
    """The trusted object of the class avoiding ``pattern`` with these (valid) values."""
    cls = _BY_PATTERN[pattern]
    if cls is AvoidingPermutation:
        return AvoidingPermutation._from_dyck_word(stack_word(values))
    return cls._from_values(values)


def reverse_permutation(permutation: Any) -> Any:
    """The reversal of an avoider of p, as an object of the class that avoids p reversed. O(n).

    An involution on the six classes: 231 and 132 swap, 213 and 312, 123 and 321.

    Reference: Simion and Schmidt, European J. Combin. 6 (1985) (the symmetries of the square).

    >>> str(reverse_permutation(AvoidingPermutation((2, 1, 3))))
    '3,1,2'
    >>> type(reverse_permutation(Avoiding123Permutation((3, 1, 2)))).__name__
    'Avoiding321Permutation'
    """
    return _make(reverse_values(permutation.pattern), reverse_values(permutation.values))


def complement_permutation(permutation: Any) -> Any:
    """The complement of an avoider of p, as an object of the class that avoids p complemented. O(n).

    An involution on the six classes: 231 and 213 swap, 132 and 312, 123 and 321.

    Reference: Simion and Schmidt, European J. Combin. 6 (1985) (the symmetries of the square).

    >>> str(complement_permutation(AvoidingPermutation((2, 1, 3))))
    '2,3,1'
    >>> type(complement_permutation(Avoiding132Permutation((2, 3, 1)))).__name__
    'Avoiding312Permutation'
    """
    return _make(complement_values(permutation.pattern), complement_values(permutation.values))


def inverse_permutation(permutation: Any) -> Any:
    """The inverse of an avoider of p, as an object of the class that avoids p inverted. O(n).

    An involution: 231 and 312 swap; 123, 132, 213 and 321 are involutions, so the inverse
    stays in their class.

    Reference: Simion and Schmidt, European J. Combin. 6 (1985) (the symmetries of the square).

    >>> str(inverse_permutation(AvoidingPermutation((3, 1, 2))))
    '2,3,1'
    >>> str(inverse_permutation(Avoiding132Permutation((2, 3, 1))))
    '3,1,2'
    """
    return _make(inverse_values(permutation.pattern), inverse_values(permutation.values))


def reverse_complement_permutation(permutation: Any) -> Any:
    """``pi(i) -> n + 1 - pi(n + 1 - i)``, within the class (for 123 and 321, their own reverse
    complements; 231 and 312 swap, 132 and 213). O(n).

    Reference: Simion and Schmidt, European J. Combin. 6 (1985) (the symmetries of the square).

    >>> str(reverse_complement_permutation(Avoiding123Permutation((2, 3, 1))))
    '3,1,2'
    """
    pattern = complement_values(reverse_values(permutation.pattern))
    return _make(pattern, complement_values(reverse_values(permutation.values)))


def permutation_to_dyck_path(permutation: PatternAvoidingPermutation) -> DyckPath:
    """The Dyck path of the permutation's code (the class's bijection, see the table above). O(n).

    Reference: see the module docstring (Krattenthaler 2001; Knuth 1968; Billey, Jockusch and
    Stanley 1993).

    >>> str(permutation_to_dyck_path(Avoiding312Permutation((2, 1, 3))))
    '110010'
    >>> str(permutation_to_dyck_path(Avoiding123Permutation((3, 1, 2))))
    '101100'
    """
    return _dyck(permutation._dyck_word())


def dyck_path_to_123_avoiding(path: DyckPath) -> Avoiding123Permutation:
    """Inverse of Krattenthaler's 123 bijection (:func:`~catalan.families.patterns.krattenthaler_123_values`).

    >>> str(dyck_path_to_123_avoiding(DyckPath.parse("101100")))
    '3,1,2'
    """
    return Avoiding123Permutation._from_dyck_word(path.steps)


def dyck_path_to_132_avoiding(path: DyckPath) -> Avoiding132Permutation:
    """Inverse of Krattenthaler's 132 bijection (:func:`~catalan.families.patterns.krattenthaler_132_values`).

    >>> str(dyck_path_to_132_avoiding(DyckPath.parse("110010")))
    '2,3,1'
    """
    return Avoiding132Permutation._from_dyck_word(path.steps)


def dyck_path_to_213_avoiding(path: DyckPath) -> Avoiding213Permutation:
    """Inverse of stack sorting into decreasing order: the k-th pop outputs n + 1 - k.

    >>> str(dyck_path_to_213_avoiding(DyckPath.parse("110010")))
    '2,3,1'
    """
    return Avoiding213Permutation._from_dyck_word(path.steps)


def dyck_path_to_312_avoiding(path: DyckPath) -> Avoiding312Permutation:
    """Inverse of :func:`~catalan.families.patterns.stack_pushes_word`: run the pushes and pops.

    >>> str(dyck_path_to_312_avoiding(DyckPath.parse("110010")))
    '2,1,3'
    """
    return Avoiding312Permutation._from_dyck_word(path.steps)


def dyck_path_to_321_avoiding(path: DyckPath) -> Avoiding321Permutation:
    """Inverse of the Billey-Jockusch-Stanley bijection: peaks give the weak excedances.

    >>> str(dyck_path_to_321_avoiding(DyckPath.parse("110100")))
    '2,3,1'
    """
    return Avoiding321Permutation._from_dyck_word(path.steps)


def _left_to_right_minima(values: Sequence[int]) -> list[bool]:
    low = len(values) + 1
    out = []
    for x in values:
        out.append(x < low)
        low = min(low, x)
    return out


def simion_schmidt(permutation: Avoiding132Permutation) -> Avoiding123Permutation:
    """The Simion-Schmidt bijection from 132- to 123-avoiding permutations. O(n).

    Keep the left-to-right minima, values and positions; write the other values in decreasing
    order into the other positions. The image avoids 123, and it has the same left-to-right
    minima.

    Reference: Simion and Schmidt, European J. Combin. 6 (1985).

    See Also
    --------
    simion_schmidt_inverse : the inverse.

    >>> str(simion_schmidt(Avoiding132Permutation((3, 4, 1, 2))))
    '3,4,1,2'
    >>> str(simion_schmidt(Avoiding132Permutation((2, 3, 4, 1))))
    '2,4,3,1'
    """
    values = permutation.values
    minima = _left_to_right_minima(values)
    kept = {x for x, m in zip(values, minima) if m}
    rest = (x for x in range(len(values), 0, -1) if x not in kept)
    return Avoiding123Permutation._from_values(
        tuple(x if m else next(rest) for x, m in zip(values, minima)))


def simion_schmidt_inverse(permutation: Avoiding123Permutation) -> Avoiding132Permutation:
    """Inverse of :func:`simion_schmidt`: keep the left-to-right minima; fill each other position,
    left to right, with the smallest unused value above the last minimum. O(n) amortised.

    The smallest unused value above x is found with a next-unused pointer array compressed
    iteratively (union-find by path halving).

    >>> str(simion_schmidt_inverse(Avoiding123Permutation((2, 4, 3, 1))))
    '2,3,4,1'
    """
    values = permutation.values
    n = len(values)
    minima = _left_to_right_minima(values)
    nxt = list(range(n + 2))  # nxt[v]: a value >= v that may be unused (n + 1 is a sentinel)

    def take(v: int) -> int:
        root = v
        while nxt[root] != root:
            nxt[root] = nxt[nxt[root]]
            root = nxt[root]
        nxt[root] = root + 1
        return root

    for x, m in zip(values, minima):
        if m:
            nxt[x] = x + 1
    out = []
    low = n + 1
    for x, m in zip(values, minima):
        if m:
            low = x
            out.append(x)
        else:
            out.append(take(low + 1))
    return Avoiding132Permutation._from_values(tuple(out))


_TO_DYCK = [
    ("krattenthaler_123", Avoiding123Permutation, dyck_path_to_123_avoiding, 1.0,
     "a left-to-right minimum m after m' (n + 1 first) adds m' - m up steps; every entry a down step",
     "Krattenthaler, Adv. in Appl. Math. 27 (2001), section 2"),
    ("krattenthaler_132", Avoiding132Permutation, dyck_path_to_132_avoiding, 1.5,
     "entry pi(j) adds up steps and one down step to the height of the number of larger "
     "entries to its right",
     "Krattenthaler, Adv. in Appl. Math. 27 (2001), section 2"),
    ("decreasing_stack_sorting", Avoiding213Permutation, dyck_path_to_213_avoiding, 1.0,
     "push = up step, pop = down step; pop while the top is larger than the next entry",
     "Knuth, TAOCP vol. 1 (1968), 2.2.1 ex. 4-5, applied to the complement; Simion and Schmidt (1985)"),
    ("stack_pushes", Avoiding312Permutation, dyck_path_to_312_avoiding, 1.0,
     "push 1, 2, ..., n in order (up steps); each pop (down step) outputs the next entry",
     "Knuth, TAOCP vol. 1 (1968), 2.2.1 ex. 2"),
    ("billey_jockusch_stanley", Avoiding321Permutation, dyck_path_to_321_avoiding, 1.0,
     "as a north/east path, the peaks are the points (i - 1, pi(i)) of the weak excedances",
     "Billey, Jockusch and Stanley, J. Algebraic Combin. 2 (1993); Elizalde and Pak, "
     "J. Combin. Theory Ser. A 105 (2004)"),
]
for _name, _cls, _inverse, _cost, _convention, _reference in _TO_DYCK:
    register_bijection(Bijection(_name, _cls.family, "dyck_path", permutation_to_dyck_path,
                                 _inverse, cost=_cost, convention=_convention,
                                 reference=_reference))

register_bijection(Bijection(
    "simion_schmidt", Avoiding132Permutation.family, Avoiding123Permutation.family,
    simion_schmidt, simion_schmidt_inverse, cost=1.0,
    convention="keep the left-to-right minima; the other values go in decreasing order",
    reference="Simion and Schmidt, European J. Combin. 6 (1985)",
))

_SYMMETRY = "Simion and Schmidt, European J. Combin. 6 (1985) (the symmetries of the square)"
_KINDS = {"reverse": reverse_permutation, "complement": complement_permutation,
          "inverse": inverse_permutation}
# (kind, source pattern, target pattern, default); each map is an involution on the classes
_BETWEEN = [
    ("reverse", "231", "132", True),
    ("complement", "231", "213", True),
    ("inverse", "231", "312", True),
    ("reverse", "213", "312", True),
    ("complement", "132", "312", True),
    ("reverse", "123", "321", True),
    ("complement", "123", "321", False),
]
for _kind, _a, _b, _default in _BETWEEN:
    register_bijection(Bijection(
        f"{_kind}_{_a}_{_b}", _CLASSES[_a].family, _CLASSES[_b].family, _KINDS[_kind],
        _KINDS[_kind], cost=1.0,
        convention=f"the {_kind} of the permutation (a {_a}-avoider becomes a {_b}-avoider)",
        reference=_SYMMETRY, default=_default,
    ))

# the symmetries that fix a class: the inverse fixes 123, 132, 213 and 321 (involutions); the
# reverse complement fixes 123 and 321
for _p in ("123", "132", "213", "321"):
    register_automorphism(Automorphism(
        f"inverse_{_p}", _CLASSES[_p].family, inverse_permutation, inverse_permutation, order=2,
        convention=f"the inverse permutation (the pattern {_p} is an involution)",
        reference=_SYMMETRY))
for _p in ("123", "321"):
    register_automorphism(Automorphism(
        f"reverse_complement_{_p}", _CLASSES[_p].family, reverse_complement_permutation,
        reverse_complement_permutation, order=2,
        convention=f"pi(i) -> n + 1 - pi(n + 1 - i) (the pattern {_p} is its own reverse complement)",
        reference=_SYMMETRY))
