"""231-avoiding permutations: the permutations that one stack sorts (Knuth 1968)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from catalan._checks import is_integer, sequence_arg
from catalan.errors import InvalidObject
from catalan.families._shapes import DyckCoded, IntegerSequence

__all__ = [
    "AvoidingPermutation",
    "InvalidAvoidingPermutation",
    "stack_word",
    "stack_word_to_values",
]


class InvalidAvoidingPermutation(InvalidObject):
    """Data that is not a 231-avoiding permutation of 1..n."""


def stack_word(values: Sequence[int]) -> tuple[int, ...]:
    """The push (1) / pop (0) word of stack sorting: before reading x, pop while the top is below x.

    For a 231-avoiding permutation the output is 1, 2, ..., n and the word is a Dyck word
    (Knuth, TAOCP vol. 1, 2.2.1, exercises 4-5). ``values`` is trusted. O(n).

    >>> stack_word((2, 1, 3))
    (1, 1, 0, 0, 1, 0)
    """
    stack: list[int] = []
    out: list[int] = []
    push, pop = stack.append, stack.pop
    for x in values:
        while stack and stack[-1] < x:
            pop()
            out.append(0)
        push(x)
        out.append(1)
    out.extend((0,) * len(stack))
    return tuple(out)


def stack_word_to_values(steps: Sequence[int]) -> tuple[int, ...]:
    """Inverse of :func:`stack_word`: the k-th pop outputs k, so it labels the entry it pops. O(n).

    >>> stack_word_to_values((1, 1, 0, 0, 1, 0))
    (2, 1, 3)
    """
    n = len(steps) // 2
    values = [0] * n
    stack: list[int] = []
    read = 0
    written = 0
    for s in steps:
        if s:
            stack.append(read)
            read += 1
        else:
            written += 1
            values[stack.pop()] = written
    return tuple(values)


class AvoidingPermutation(DyckCoded, IntegerSequence):
    """A permutation of 1..n in one-line notation with no occurrence of the pattern 231.

    No positions i < j < k have ``values[k] < values[i] < values[j]``; equivalently one pass
    through a stack sorts it (Knuth 1968), hence the name stack-sortable permutation.

    Parameters
    ----------
    values : iterable of int
        The one-line notation ``(pi(1), ..., pi(n))``.

    Raises
    ------
    InvalidAvoidingPermutation
        Naming the offending position: a non-integer, a value outside 1..n, a repeated value, or
        three positions forming the pattern 231.

    Notes
    -----
    Canonical order: the lexicographic order (0 < 1) of the stack-sorting word
    (:func:`stack_word`, push = 1, pop = 0), which is the code and the ``_dyck_word`` hook
    (``_dyck_order = +1``). It is *not* the lexicographic order of :attr:`values` (from n = 4 on:
    ``4132`` comes before ``3214``): no standard Dyck-word bijection is monotone for that order.
    Validation is O(n): stack sorting fails exactly on a 231 pattern, which it names.

    Text form: the values separated by commas, e.g. ``"2,1,3"``; n = 0 is ``""``; :meth:`parse`
    also takes spaces.

    Examples
    --------
    >>> p = AvoidingPermutation((2, 1, 3))
    >>> str(p), p.size
    ('2,1,3', 3)
    >>> AvoidingPermutation.parse("3 1 2")
    AvoidingPermutation((3, 1, 2))
    >>> [str(q) for q in AvoidingPermutation.iterate(3)]
    ['1,2,3', '1,3,2', '2,1,3', '3,1,2', '3,2,1']
    >>> AvoidingPermutation((2, 3, 1))
    Traceback (most recent call last):
    ...
    catalan.families.permutation.InvalidAvoidingPermutation: positions 0, 1, 2 (0-based) hold 2, 3, 1: the pattern 231 in (2, 3, 1)
    """

    __slots__ = ("_word", "values")
    family = "avoiding_permutation"
    Invalid = InvalidAvoidingPermutation
    _shape_slot = "values"
    _shape_from_word = staticmethod(stack_word_to_values)
    #: The avoided pattern.
    pattern = (2, 3, 1)
    values: tuple[int, ...]
    _word: tuple[int, ...]

    def __init__(self, values: Iterable[int] = ()) -> None:
        vals = sequence_arg(values, "the values of an AvoidingPermutation")
        n = len(vals)
        where = [-1] * (n + 1)
        for i, v in enumerate(vals):
            if not is_integer(v):
                msg = f"entry {i} is {v!r}; entries are the integers 1..{n}"
                raise InvalidAvoidingPermutation(msg)
            if not 1 <= v <= n:
                msg = f"entry {i} is {v}; a permutation of length {n} takes the values 1..{n}"
                raise InvalidAvoidingPermutation(msg)
            if where[v] >= 0:
                msg = f"the value {v} appears at positions {where[v]} and {i} (0-based)"
                raise InvalidAvoidingPermutation(msg)
            where[v] = i
        clean = tuple(int(v) for v in vals)
        # Stack sorting: a popped value must be the next one of 1, 2, ..., n. When the pop is
        # triggered by a larger x while a smaller value e is still unread, (top, x, e) is a 231.
        stack: list[int] = []
        written = 0
        for j, x in enumerate(clean):
            while stack and stack[-1] < x:
                top = stack.pop()
                written += 1
                if top != written:
                    e = written
                    msg = (f"positions {where[top]}, {j}, {where[e]} (0-based) hold {top}, {x}, "
                           f"{e}: the pattern 231 in {clean}")
                    raise InvalidAvoidingPermutation(msg)
            stack.append(x)
        object.__setattr__(self, "values", clean)
        object.__setattr__(self, "_word", stack_word(clean))
