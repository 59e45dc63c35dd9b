"""Permutations avoiding one pattern of length 3: the classes of 123, 132, 213, 312 and 321.

Every one of the six classes of S_3 is counted by the Catalan numbers (MacMahon 1915 for 123;
Knuth 1968 for 231 and 312; Simion and Schmidt, "Restricted permutations", European J. Combin. 6
(1985), for all six and their bijections). The 231 class is
:class:`~catalan.families.permutation.AvoidingPermutation`; this module holds the other five,
built on one base class :class:`PatternAvoidingPermutation`: validation (a permutation of 1..n
with no occurrence of the pattern, found in O(n) and named), the text form, and the code. Each
class's code is the Dyck word of one published O(n) bijection (or O(n log n), said where), so
the canonical order is the lexicographic order of the values for 123, 132, 312 and 321 (the
word keeps it or reverses it) and the lexicographic order of the word for 213, and ranking,
unranking, uniform sampling, the Gray order and the hypothesis strategies of :mod:`catalan`
follow from it:

============================  ==========  =====================================================
class                         pattern     code (Dyck word: 1 up, 0 down)
============================  ==========  =====================================================
:class:`Avoiding123Permutation`  123      Krattenthaler: left-to-right minima (up runs) and
                                          one down step per entry
:class:`Avoiding132Permutation`  132      Krattenthaler: a down step to the height of the
                                          number of larger entries to the right
:class:`Avoiding213Permutation`  213      stack sorting into decreasing order (push/pop)
:class:`Avoiding312Permutation`  312      stack permutations: push 1, 2, ..., n; pop outputs
:class:`Avoiding321Permutation`  321      Billey-Jockusch-Stanley: peaks at the weak
                                          excedances
============================  ==========  =====================================================

Reference: C. Krattenthaler, "Permutations with restricted patterns and Dyck paths", Adv. in
Appl. Math. 27 (2001) 510-530; S. C. Billey, W. Jockusch, R. P. Stanley, "Some combinatorial
properties of Schubert polynomials", J. Algebraic Combin. 2 (1993) 345-374; D. E. Knuth, TAOCP
vol. 1, 2.2.1, exercises 2-5.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from typing import ClassVar

from catalan._checks import is_integer
from catalan.errors import InvalidObject
from catalan.families._shapes import IntegerSequence
from catalan.families.permutation import stack_word, stack_word_to_values
from catalan.families.words import balanced_words

__all__ = [
    "PATTERN_CLASSES",
    "Avoiding123Permutation",
    "Avoiding132Permutation",
    "Avoiding213Permutation",
    "Avoiding312Permutation",
    "Avoiding321Permutation",
    "InvalidAvoiding123Permutation",
    "InvalidAvoiding132Permutation",
    "InvalidAvoiding213Permutation",
    "InvalidAvoiding312Permutation",
    "InvalidAvoiding321Permutation",
    "PatternAvoidingPermutation",
    "find_pattern",
    "krattenthaler_123_values",
    "krattenthaler_123_word",
    "krattenthaler_132_values",
    "krattenthaler_132_word",
    "peak_word_321",
    "peak_word_321_values",
    "stack_pushes_values",
    "stack_pushes_word",
]


# -- finding an occurrence of a pattern of length 3 ----------------------------------------------
def _find_123(v: Sequence[int]) -> tuple[int, int, int] | None:
    """Positions i < j < k with v[i] < v[j] < v[k], or None: prefix minima and suffix maxima. O(n)."""
    n = len(v)
    if n < 3:
        return None
    suffix_max = [0] * n
    best = n - 1
    for k in range(n - 1, -1, -1):
        if v[k] > v[best]:
            best = k
        suffix_max[k] = best
    low = 0
    for j in range(1, n - 1):
        if v[low] < v[j] < v[suffix_max[j + 1]]:
            return low, j, suffix_max[j + 1]
        if v[j] < v[low]:
            low = j
    return None


def _find_132(v: Sequence[int]) -> tuple[int, int, int] | None:
    """Positions i < j < k with v[i] < v[k] < v[j], or None. O(n).

    Scan from the right with a stack whose top is its smallest entry; an entry popped by a larger
    one to its left is a candidate for the '2' (the largest popped so far is kept, with the entry
    that popped it as the '3'); an entry below the candidate completes a 132.
    """
    stack: list[int] = []
    two = three = -1
    for i in range(len(v) - 1, -1, -1):
        if two >= 0 and v[i] < v[two]:
            return i, three, two
        while stack and v[stack[-1]] < v[i]:
            two, three = stack.pop(), i
        stack.append(i)
    return None


# pattern -> (reverse first?, complement?, the base pattern the transform turns it into)
_REDUCTIONS: dict[tuple[int, int, int], tuple[bool, bool, str]] = {
    (1, 2, 3): (False, False, "123"),
    (3, 2, 1): (True, False, "123"),
    (1, 3, 2): (False, False, "132"),
    (2, 3, 1): (True, False, "132"),
    (3, 1, 2): (False, True, "132"),
    (2, 1, 3): (True, True, "132"),
}


def find_pattern(values: Sequence[int], pattern: Sequence[int]) -> tuple[int, int, int] | None:
    """The first occurrence found of a pattern of length 3 in a permutation, as 0-based positions.

    ``values`` is a permutation of 1..n (trusted); ``pattern`` one of the six permutations of
    (1, 2, 3). The search reduces the pattern to 123 or 132 by reversal and complement (an
    occurrence of ``p`` in ``v`` is one of ``reverse(p)`` in ``reverse(v)``, and likewise for the
    complement) and scans once. O(n).

    Returns
    -------
    tuple of int or None
        Positions ``i < j < k`` whose values are order-isomorphic to ``pattern``, or None when
        ``values`` avoids it.

    Examples
    --------
    >>> find_pattern((1, 3, 2, 4), (1, 2, 3))
    (0, 1, 3)
    >>> find_pattern((3, 2, 1), (1, 2, 3)) is None
    True
    >>> find_pattern((2, 4, 1, 3), (3, 1, 2))
    (1, 2, 3)
    """
    try:
        reverse, complement, base = _REDUCTIONS[tuple(pattern)]  # type: ignore[index]
    except KeyError:
        msg = f"the pattern {tuple(pattern)!r} is not a permutation of (1, 2, 3)"
        raise ValueError(msg) from None
    n = len(values)
    w: Sequence[int] = values[::-1] if reverse else values
    if complement:
        w = [n + 1 - x for x in w]
    found = (_find_123 if base == "123" else _find_132)(w)
    if found is None or not reverse:
        return found
    i, j, k = found
    return n - 1 - k, n - 1 - j, n - 1 - i


# -- the five codes (Dyck words), each with its inverse -------------------------------------------
def krattenthaler_123_word(values: Sequence[int]) -> tuple[int, ...]:
    """Krattenthaler's Dyck word of a 123-avoiding permutation (trusted). O(n).

    Read the entries left to right. A left-to-right minimum m, after the previous one m' (n + 1
    before the first), adds m' - m up steps; every entry then adds one down step. A 123-avoiding
    permutation is fixed by the values and positions of its left-to-right minima (the other
    entries decrease), which the word records.

    Reference: Krattenthaler, Adv. in Appl. Math. 27 (2001), section 2.

    >>> krattenthaler_123_word((3, 1, 2))
    (1, 0, 1, 1, 0, 0)
    """
    out: list[int] = []
    low = len(values) + 1
    for x in values:
        if x < low:
            out.extend((1,) * (low - x))
            low = x
        out.append(0)
    return tuple(out)


def krattenthaler_123_values(steps: Sequence[int]) -> tuple[int, ...]:
    """Inverse of :func:`krattenthaler_123_word`: minima from the up runs, the rest decreasing. O(n).

    >>> krattenthaler_123_values((1, 0, 1, 1, 0, 0))
    (3, 1, 2)
    """
    n = len(steps) // 2
    values = [0] * n
    used = [False] * (n + 2)
    low = n + 1
    run = pos = 0
    for s in steps:
        if s:
            run += 1
            continue
        if run:
            low -= run
            values[pos] = low
            used[low] = True
            run = 0
        pos += 1
    rest = (x for x in range(n, 0, -1) if not used[x])
    return tuple(x if x else next(rest) for x in values)


def _fenwick_build(n: int) -> list[int]:
    """A Fenwick tree over 1..n with every count 1 (built in O(n))."""
    tree = [0] + [1] * n
    for i in range(1, n + 1):
        j = i + (i & -i)
        if j <= n:
            tree[j] += tree[i]
    return tree


def krattenthaler_132_word(values: Sequence[int]) -> tuple[int, ...]:
    """Krattenthaler's Dyck word of a 132-avoiding permutation (trusted). O(n log n).

    Entry ``pi(j)`` adds the up steps needed and then one down step that ends at height
    ``h_j``, the number of entries to the right of ``pi(j)`` that are larger than it (a Fenwick
    tree counts them, scanning from the right).

    Reference: Krattenthaler, Adv. in Appl. Math. 27 (2001), section 2.

    >>> krattenthaler_132_word((2, 3, 1))
    (1, 1, 0, 0, 1, 0)
    """
    n = len(values)
    tree = [0] * (n + 1)
    larger = [0] * n
    for j in range(n - 1, -1, -1):
        x = values[j]
        seen = n - 1 - j  # entries to the right
        i, below = x, 0
        while i > 0:
            below += tree[i]
            i -= i & -i
        larger[j] = seen - below
        i = x
        while i <= n:
            tree[i] += 1
            i += i & -i
    out: list[int] = []
    height = 0
    for h in larger:
        out.extend((1,) * (h + 1 - height))
        out.append(0)
        height = h
    return tuple(out)


def krattenthaler_132_values(steps: Sequence[int]) -> tuple[int, ...]:
    """Inverse of :func:`krattenthaler_132_word`: a down step to height h takes the (h+1)-th
    largest value not yet used (a Fenwick-tree descent). O(n log n).

    >>> krattenthaler_132_values((1, 1, 0, 0, 1, 0))
    (2, 3, 1)
    """
    n = len(steps) // 2
    tree = _fenwick_build(n)
    top = 1 << n.bit_length()
    unused = n
    height = 0
    out: list[int] = []
    for s in steps:
        if s:
            height += 1
            continue
        height -= 1
        k = unused - height  # the k-th smallest unused value
        pos, step = 0, top
        while step:
            nxt = pos + step
            if nxt <= n and tree[nxt] < k:
                pos = nxt
                k -= tree[nxt]
            step >>= 1
        x = pos + 1
        out.append(x)
        i = x
        while i <= n:
            tree[i] -= 1
            i += i & -i
        unused -= 1
    return tuple(out)


def _decreasing_stack_word(values: Sequence[int]) -> tuple[int, ...]:
    """Stack sorting into decreasing order (pop while the top is larger than the next entry)."""
    n = len(values)
    return stack_word([n + 1 - x for x in values])


def _decreasing_stack_values(steps: Sequence[int]) -> tuple[int, ...]:
    n = len(steps) // 2
    return tuple(n + 1 - x for x in stack_word_to_values(steps))


def stack_pushes_word(values: Sequence[int]) -> tuple[int, ...]:
    """The push (1) / pop (0) word that outputs a 312-avoiding permutation from 1, 2, ..., n. O(n).

    Push 1, 2, ..., n in order onto a stack and pop at any time: the outputs are exactly the
    312-avoiding permutations (Knuth, TAOCP vol. 1, 2.2.1, exercise 2), and the word of pushes
    and pops determines the output. ``values`` is trusted.

    >>> stack_pushes_word((2, 1, 3))
    (1, 1, 0, 0, 1, 0)
    """
    out: list[int] = []
    pushed = 0
    for x in values:
        if x > pushed:
            out.extend((1,) * (x - pushed))
            pushed = x
        out.append(0)
    return tuple(out)


def stack_pushes_values(steps: Sequence[int]) -> tuple[int, ...]:
    """Inverse of :func:`stack_pushes_word`: run the pushes and pops, collect the outputs. O(n).

    >>> stack_pushes_values((1, 1, 0, 0, 1, 0))
    (2, 1, 3)
    """
    stack: list[int] = []
    out: list[int] = []
    pushed = 0
    for s in steps:
        if s:
            pushed += 1
            stack.append(pushed)
        else:
            out.append(stack.pop())
    return tuple(out)


def peak_word_321(values: Sequence[int]) -> tuple[int, ...]:
    """The Billey-Jockusch-Stanley Dyck word of a 321-avoiding permutation (trusted). O(n).

    Read as a north (1) / east (0) path from (0, 0) to (n, n) above the diagonal, its peaks
    (a north step followed by an east step, or the end) are the points ``(i - 1, pi(i))`` of the
    weak excedances ``pi(i) >= i``. A 321-avoiding permutation is fixed by the positions and
    values of its weak excedances (both increase; the other entries increase too).

    Reference: Billey, Jockusch and Stanley, J. Algebraic Combin. 2 (1993) 345-374; in this
    form, e.g., Elizalde and Pak, "Bijections for refined restricted permutations", J. Combin.
    Theory Ser. A 105 (2004).

    >>> peak_word_321((2, 3, 1))
    (1, 1, 0, 1, 0, 0)
    """
    out: list[int] = []
    x = y = 0
    for i, v in enumerate(values):
        if v > i:  # a weak excedance pi(i + 1) >= i + 1, peak at (i, v)
            out.extend((0,) * (i - x))
            out.extend((1,) * (v - y))
            x, y = i, v
    out.extend((0,) * (len(values) - x))
    return tuple(out)


def peak_word_321_values(steps: Sequence[int]) -> tuple[int, ...]:
    """Inverse of :func:`peak_word_321`: the peaks give the weak excedances, the rest increase. O(n).

    >>> peak_word_321_values((1, 1, 0, 1, 0, 0))
    (2, 3, 1)
    """
    n = len(steps) // 2
    values = [0] * n
    used = [False] * (n + 1)
    x = y = 0
    m = len(steps)
    for t, s in enumerate(steps):
        if s:
            y += 1
            if t + 1 == m or not steps[t + 1]:
                values[x] = y
                used[y] = True
        else:
            x += 1
    rest = (v for v in range(1, n + 1) if not used[v])
    return tuple(v if v else next(rest) for v in values)


# -- the classes -----------------------------------------------------------------------------------
class PatternAvoidingPermutation(IntegerSequence):
    """Base class of the permutations of 1..n in one-line notation that avoid one pattern of S_3.

    A subclass sets :attr:`pattern`, ``family``, ``Invalid`` and the two static methods
    ``_values_to_word`` / ``_word_to_values`` (its code and the inverse). Validation is O(n):
    the entries must be 1..n once each, and :func:`find_pattern` must find no occurrence (the
    message names the positions of the one it finds). Text form: the values separated by
    commas, e.g. ``"2,1,3"`` (``""`` for n = 0), read back by :meth:`parse` with commas or spaces.
    """

    __slots__ = ()  # each class holds its own slots, "values" and "_word"
    pattern: ClassVar[tuple[int, int, int]]
    #: Whether the code is :attr:`values` (the canonical order is then the lexicographic order of
    #: the values, and ``_dyck_order`` says whether the word keeps or reverses it); otherwise the
    #: code is the Dyck word.
    _lex_values: ClassVar[bool] = True
    values: tuple[int, ...]
    _word: tuple[int, ...]

    @staticmethod
    def _values_to_word(values: Sequence[int]) -> tuple[int, ...]:  # pragma: no cover - abstract
        raise NotImplementedError

    @staticmethod
    def _word_to_values(steps: Sequence[int]) -> tuple[int, ...]:  # pragma: no cover - abstract
        raise NotImplementedError

    def __init__(self, values: Iterable[int] = ()) -> None:
        vals = tuple(values)
        n = len(vals)
        seen = [-1] * (n + 1)
        for i, v in enumerate(vals):
            if not is_integer(v):
                msg = f"entry {i} is {v!r}; entries are the integers 1..{n}"
                raise self.Invalid(msg)
            if not 1 <= v <= n:
                msg = f"entry {i} is {v}; a permutation of length {n} takes the values 1..{n}"
                raise self.Invalid(msg)
            if seen[v] >= 0:
                msg = f"the value {v} appears at positions {seen[v]} and {i} (0-based)"
                raise self.Invalid(msg)
            seen[v] = i
        clean = tuple(int(v) for v in vals)
        found = find_pattern(clean, self.pattern)
        if found is not None:
            i, j, k = found
            shown = repr(clean) if n <= 30 else f"the permutation of length {n}"
            name = "".join(map(str, self.pattern))
            msg = (f"positions {i}, {j}, {k} (0-based) hold {clean[i]}, {clean[j]}, {clean[k]}: "
                   f"the pattern {name} in {shown}")
            raise self.Invalid(msg)
        object.__setattr__(self, "values", clean)
        object.__setattr__(self, "_word", self._values_to_word(clean))

    def _code(self) -> tuple[int, ...]:
        return self.values if self._lex_values else self._word

    def _dyck_word(self) -> tuple[int, ...]:
        return self._word

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> PatternAvoidingPermutation:
        steps = tuple(steps)
        obj = object.__new__(cls)
        object.__setattr__(obj, "values", cls._word_to_values(steps))
        object.__setattr__(obj, "_word", steps)
        return obj

    @classmethod
    def _from_trusted(cls, code: tuple[int, ...]) -> PatternAvoidingPermutation:
        code = tuple(code)
        return cls._from_values(code) if cls._lex_values else cls._from_dyck_word(code)

    @classmethod
    def _from_values(cls, values: tuple[int, ...]) -> PatternAvoidingPermutation:
        """The object of a trusted avoiding permutation (internal, for the bijections)."""
        obj = object.__new__(cls)
        object.__setattr__(obj, "values", values)
        object.__setattr__(obj, "_word", cls._values_to_word(values))
        return obj

    @classmethod
    def iterate(cls, n: int) -> Iterator[PatternAvoidingPermutation]:
        """Yield every permutation of 1..n avoiding the pattern, in canonical order (lexicographic codes).

        The Dyck words come in lexicographic order (0 < 1), or in its reverse (1 < 0) for a class
        whose word reverses the canonical order; each costs one decoding, O(n).
        """
        n = cls._check_n(n)
        if cls._dyck_order == 1:
            words = balanced_words(n, (0,), -1, (1,), ())
        else:
            words = balanced_words(n, (1,), 1, (0,), ())
        return map(cls._from_dyck_word, words)


class InvalidAvoiding123Permutation(InvalidObject):
    """Data that is not a 123-avoiding permutation of 1..n."""


class InvalidAvoiding132Permutation(InvalidObject):
    """Data that is not a 132-avoiding permutation of 1..n."""


class InvalidAvoiding213Permutation(InvalidObject):
    """Data that is not a 213-avoiding permutation of 1..n."""


class InvalidAvoiding312Permutation(InvalidObject):
    """Data that is not a 312-avoiding permutation of 1..n."""


class InvalidAvoiding321Permutation(InvalidObject):
    """Data that is not a 321-avoiding permutation of 1..n."""


class Avoiding123Permutation(PatternAvoidingPermutation):
    """A permutation of 1..n with no increasing subsequence of length 3 (no pattern 123).

    Equivalently, a union of two decreasing subsequences (Schensted 1961).

    Notes
    -----
    Canonical order: the lexicographic order of :attr:`values`, the code. Krattenthaler's Dyck
    word (:func:`krattenthaler_123_word`) reverses it (``_dyck_order = -1``), which ranking,
    unranking and sampling use. Validation is O(n) (:func:`find_pattern`).

    Examples
    --------
    >>> [str(p) for p in Avoiding123Permutation.iterate(3)]
    ['1,3,2', '2,1,3', '2,3,1', '3,1,2', '3,2,1']
    >>> Avoiding123Permutation((2, 1, 3, 4))
    Traceback (most recent call last):
    ...
    catalan.families.patterns.InvalidAvoiding123Permutation: positions 1, 2, 3 (0-based) hold 1, 3, 4: the pattern 123 in (2, 1, 3, 4)
    """

    __slots__ = ("_word", "values")
    family = "avoiding_123_permutation"
    Invalid = InvalidAvoiding123Permutation
    pattern = (1, 2, 3)
    _dyck_order = -1
    _values_to_word = staticmethod(krattenthaler_123_word)
    _word_to_values = staticmethod(krattenthaler_123_values)


class Avoiding132Permutation(PatternAvoidingPermutation):
    """A permutation of 1..n with no positions i < j < k having ``pi(i) < pi(k) < pi(j)``.

    Notes
    -----
    Canonical order: the lexicographic order of :attr:`values`, the code. Krattenthaler's Dyck
    word (:func:`krattenthaler_132_word`, O(n log n)) reverses it (``_dyck_order = -1``).
    Validation is O(n).

    Examples
    --------
    >>> [str(p) for p in Avoiding132Permutation.iterate(3)]
    ['1,2,3', '2,1,3', '2,3,1', '3,1,2', '3,2,1']
    """

    __slots__ = ("_word", "values")
    family = "avoiding_132_permutation"
    Invalid = InvalidAvoiding132Permutation
    pattern = (1, 3, 2)
    _dyck_order = -1
    _values_to_word = staticmethod(krattenthaler_132_word)
    _word_to_values = staticmethod(krattenthaler_132_values)


class Avoiding213Permutation(PatternAvoidingPermutation):
    """A permutation of 1..n with no positions i < j < k having ``pi(j) < pi(i) < pi(k)``.

    They are the permutations that one stack sorts into decreasing order, the complements of
    the 231-avoiding ones.

    Notes
    -----
    Canonical order: the lexicographic order of the push (1) / pop (0) word of stack sorting
    into decreasing order (before reading x, pop while the top is larger than x), the code. It
    is not the lexicographic order of the values (from n = 4 on), as for the 231 class.
    Validation is O(n).

    Examples
    --------
    >>> [str(p) for p in Avoiding213Permutation.iterate(3)]
    ['3,2,1', '3,1,2', '2,3,1', '1,3,2', '1,2,3']
    """

    __slots__ = ("_word", "values")
    family = "avoiding_213_permutation"
    Invalid = InvalidAvoiding213Permutation
    pattern = (2, 1, 3)
    _lex_values = False
    _values_to_word = staticmethod(_decreasing_stack_word)
    _word_to_values = staticmethod(_decreasing_stack_values)


class Avoiding312Permutation(PatternAvoidingPermutation):
    """A permutation of 1..n with no positions i < j < k having ``pi(j) < pi(k) < pi(i)``.

    They are the stack permutations: the outputs of a stack fed 1, 2, ..., n (Knuth 1968), and
    the inverses of the 231-avoiding permutations.

    Notes
    -----
    Canonical order: the lexicographic order of :attr:`values`, the code; the push (1) / pop
    (0) word that produces the permutation (:func:`stack_pushes_word`) keeps it (at the first
    entry where two permutations differ, the larger one needs another push where the smaller one
    pops). Validation is O(n).

    Examples
    --------
    >>> [str(p) for p in Avoiding312Permutation.iterate(3)]
    ['1,2,3', '1,3,2', '2,1,3', '2,3,1', '3,2,1']
    """

    __slots__ = ("_word", "values")
    family = "avoiding_312_permutation"
    Invalid = InvalidAvoiding312Permutation
    pattern = (3, 1, 2)
    _values_to_word = staticmethod(stack_pushes_word)
    _word_to_values = staticmethod(stack_pushes_values)


class Avoiding321Permutation(PatternAvoidingPermutation):
    """A permutation of 1..n with no decreasing subsequence of length 3 (no pattern 321).

    Equivalently, a union of two increasing subsequences; the fully commutative elements of
    S_n (Billey, Jockusch and Stanley 1993).

    Notes
    -----
    Canonical order: the lexicographic order of :attr:`values`, the code; the
    Billey-Jockusch-Stanley Dyck word (:func:`peak_word_321`) keeps it. Validation is O(n).

    Examples
    --------
    >>> [str(p) for p in Avoiding321Permutation.iterate(3)]
    ['1,2,3', '1,3,2', '2,1,3', '2,3,1', '3,1,2']
    """

    __slots__ = ("_word", "values")
    family = "avoiding_321_permutation"
    Invalid = InvalidAvoiding321Permutation
    pattern = (3, 2, 1)
    _values_to_word = staticmethod(peak_word_321)
    _word_to_values = staticmethod(peak_word_321_values)


#: The five classes of this module, in the order of their patterns.
PATTERN_CLASSES: tuple[type[PatternAvoidingPermutation], ...] = (
    Avoiding123Permutation, Avoiding132Permutation, Avoiding213Permutation,
    Avoiding312Permutation, Avoiding321Permutation,
)
