"""Dyck paths, parenthesis strings and lattice paths: the Catalan families that are words.

The three share one automaton, the height of a walk that never goes below zero, and are
enumerated by :func:`catalan.orders._lexwords.lex_words`.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from itertools import chain

from catalan._checks import is_integer
from catalan.errors import ArgumentTypeError, InvalidObject
from catalan.families._base import CatalanObject, batch_factory
from catalan.orders._lexwords import lex_blocks

__all__ = [
    "DyckPath",
    "InvalidDyckPath",
    "InvalidLatticePath",
    "InvalidParentheses",
    "LatticePath",
    "Parentheses",
]

_set = object.__setattr__


def viable_height(height: int, remaining: int) -> bool:
    """A walk at ``height`` can return to 0 in exactly ``remaining`` unit steps."""
    return 0 <= height <= remaining and (remaining - height) % 2 == 0


def _balanced_blocks(n: int, first: object, first_step: int, second: object, empty: object) -> Iterator:
    # ``first`` is the smaller letter, moving the height by ``first_step`` (+1 or -1).
    def moves(h: int, _r: int) -> tuple:
        return ((first, h + first_step), (second, h - first_step))

    return lex_blocks(2 * n, 0, moves, viable_height, empty=empty)


def balanced_words(n: int, first: object, first_step: int, second: object, empty: object) -> Iterator:
    """The balanced words of size ``n`` over two letters in lexicographic order, one by one.

    ``first`` is the smaller letter and moves the height by ``first_step`` (+1 or -1), ``second``
    the other way; each word is the concatenation of its letters starting from ``empty``. The
    Dyck words are ``balanced_words(n, (0,), -1, (1,), ())``.

    >>> list(balanced_words(2, "(", 1, ")", ""))
    ['(())', '()()']
    """
    return chain.from_iterable(_balanced_blocks(n, first, first_step, second, empty))


class InvalidDyckPath(InvalidObject):
    """Data that is not a Dyck path."""


class InvalidParentheses(InvalidObject):
    """A string that is not a balanced parenthesis string."""


class InvalidLatticePath(InvalidObject):
    """Data that is not a lattice path above the diagonal."""


class DyckPath(CatalanObject):
    """A Dyck path: up steps (1) and down steps (0) that never go below height 0 and end at 0.

    Parameters
    ----------
    steps : iterable of int
        The steps, ``1`` for up and ``0`` for down; the path of size ``n`` has ``2n`` steps.

    Raises
    ------
    InvalidDyckPath
        If a step is not 0 or 1 (its position is named), the path goes below the axis (where
        is named), or it does not end at height 0.

    Notes
    -----
    Canonical order: lexicographic on :attr:`steps` with ``0 < 1``, so the first path of size
    ``n`` is ``1010...10`` and the last ``11...100...0``. Text form: the steps as digits, e.g.
    ``"1100"``; :meth:`parse` also accepts ``U``/``D``. Validation costs O(n).

    Examples
    --------
    >>> p = DyckPath((1, 1, 0, 1, 0, 0))
    >>> p.size, str(p), p.heights()
    (3, '110100', (0, 1, 2, 1, 2, 1, 0))
    >>> [str(q) for q in DyckPath.iterate(3)]
    ['101010', '101100', '110010', '110100', '111000']
    >>> DyckPath((1, 0, 0, 1))
    Traceback (most recent call last):
    ...
    catalan.families.words.InvalidDyckPath: the path goes below the axis at step 2 (0-based): 100
    """

    __slots__ = ("steps",)
    _code_slot = "steps"
    family = "dyck_path"
    Invalid = InvalidDyckPath
    steps: tuple[int, ...]

    def __init__(self, steps: Iterable[int] = ()) -> None:
        steps = tuple(steps)
        height = 0
        clean = []
        for i, step in enumerate(steps):
            if not is_integer(step) or step not in (0, 1):
                msg = f"step {i} is {step!r}; steps are 1 (up) or 0 (down)"
                raise InvalidDyckPath(msg)
            step = int(step)
            clean.append(step)
            height += 1 if step else -1
            if height < 0:
                text = "".join(map(str, steps[: i + 1]))
                shown = text if len(text) <= 60 else "..." + text[-57:]
                msg = f"the path goes below the axis at step {i} (0-based): {shown}"
                raise InvalidDyckPath(msg)
        if height:
            msg = f"the path ends at height {height}, not 0 (after {len(steps)} steps)"
            raise InvalidDyckPath(msg)
        _set(self, "steps", tuple(clean))

    def _code(self) -> tuple[int, ...]:
        return self.steps

    @property
    def size(self) -> int:
        """Half the number of steps."""
        return len(self.steps) // 2

    def _dyck_word(self) -> tuple[int, ...]:
        return self.steps

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> DyckPath:
        return cls._from_trusted(tuple(steps))

    def heights(self) -> tuple[int, ...]:
        """The heights after 0, 1, ..., 2n steps (2n + 1 values, first and last 0)."""
        out = [0]
        h = 0
        for s in self.steps:
            h += 1 if s else -1
            out.append(h)
        return tuple(out)

    def __str__(self) -> str:
        return "".join("1" if s else "0" for s in self.steps)

    def __repr__(self) -> str:
        return f"DyckPath({self.steps!r})"

    @classmethod
    def parse(cls, text: str) -> DyckPath:
        """Build a path from ``"1100"`` (or ``"UUDD"``, case-insensitive).

        >>> DyckPath.parse("UUDD") == DyckPath.parse("1100")
        True
        """
        text = cls._check_text(text)
        table = {"1": 1, "0": 0, "U": 1, "D": 0, "u": 1, "d": 0}
        steps = []
        for i, ch in enumerate(text):
            try:
                steps.append(table[ch])
            except KeyError:
                msg = f"character {i} of {text!r} is {ch!r}; a Dyck path is written with 1/0 or U/D"
                raise InvalidDyckPath(msg) from None
        return cls(steps)

    @classmethod
    def iterate(cls, n: int) -> Iterator[DyckPath]:
        """Yield every Dyck path of size ``n`` in canonical (lexicographic, 0 < 1) order."""
        n = cls._check_n(n)
        return _BUILD_DYCKPATH(_balanced_blocks(n, (0,), -1, (1,), ()))


class Parentheses(CatalanObject):
    """A balanced string of ``n`` pairs of parentheses.

    Parameters
    ----------
    text : str
        Made of ``(`` and ``)`` only; every prefix has at least as many ``(`` as ``)``.

    Raises
    ------
    InvalidParentheses
        Naming the first position where the string has an unknown character or an unmatched
        ``)``, or how many ``(`` remain open at the end.

    Notes
    -----
    Canonical order: the order of the strings themselves (``(`` < ``)`` as in ASCII), so the first
    string of size ``n`` is ``((...))`` and the last ``()()...()``. The text form is the string.

    Examples
    --------
    >>> [str(p) for p in Parentheses.iterate(3)]
    ['((()))', '(()())', '(())()', '()(())', '()()()']
    >>> Parentheses("(()")
    Traceback (most recent call last):
    ...
    catalan.families.words.InvalidParentheses: 1 unmatched '(' at the end of '(()'
    """

    __slots__ = ("text",)
    _code_slot = "text"
    family = "parentheses"
    Invalid = InvalidParentheses
    text: str

    def __init__(self, text: str = "") -> None:
        if not isinstance(text, str):
            msg = f"Parentheses expects a str, got {type(text).__name__}: {text!r}"
            raise ArgumentTypeError(msg)
        depth = 0
        for i, ch in enumerate(text):
            if ch == "(":
                depth += 1
            elif ch == ")":
                depth -= 1
                if depth < 0:
                    msg = f"unmatched ')' at position {i} (0-based) of {text!r}"
                    raise InvalidParentheses(msg)
            else:
                msg = f"character {i} of {text!r} is {ch!r}; only '(' and ')' are allowed"
                raise InvalidParentheses(msg)
        if depth:
            msg = f"{depth} unmatched '(' at the end of {text!r}"
            raise InvalidParentheses(msg)
        _set(self, "text", text)

    def _code(self) -> str:
        return self.text

    _dyck_order = -1  # '(' is an up step, and '(' < ')' while up > down

    def _dyck_word(self) -> tuple[int, ...]:
        return tuple(1 if ch == "(" else 0 for ch in self.text)

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> Parentheses:
        return cls._from_trusted("".join("(" if s else ")" for s in steps))

    @property
    def size(self) -> int:
        """The number of pairs."""
        return len(self.text) // 2

    def __str__(self) -> str:
        return self.text

    def __repr__(self) -> str:
        return f"Parentheses({self.text!r})"

    @classmethod
    def parse(cls, text: str) -> Parentheses:
        """Build from the string itself (the constructor with a type check)."""
        return cls(cls._check_text(text))

    @classmethod
    def iterate(cls, n: int) -> Iterator[Parentheses]:
        """Yield every balanced string of size ``n`` in canonical (string) order."""
        n = cls._check_n(n)
        return _BUILD_PARENTHESES(_balanced_blocks(n, "(", 1, ")", ""))


class LatticePath(CatalanObject):
    """A lattice path of ``N`` (north) and ``E`` (east) steps from (0, 0) to (n, n) with y >= x.

    Parameters
    ----------
    steps : str
        The steps as a string over ``N`` and ``E``; no point of the path lies below the diagonal.

    Raises
    ------
    InvalidLatticePath
        Naming the first bad character, the first point below the diagonal, or the end point when
        it is not on the diagonal.

    Notes
    -----
    Canonical order: the order of the step strings (``E`` < ``N``). The text form is the string.
    ``N`` plays the role of an up step of a Dyck path, so the step-by-step translation to
    :class:`DyckPath` preserves the order.

    Examples
    --------
    >>> p = LatticePath("NNEE")
    >>> p.points()
    ((0, 0), (0, 1), (0, 2), (1, 2), (2, 2))
    >>> [str(q) for q in LatticePath.iterate(2)]
    ['NENE', 'NNEE']
    """

    __slots__ = ("steps",)
    _code_slot = "steps"
    family = "lattice_path"
    Invalid = InvalidLatticePath
    steps: str

    def __init__(self, steps: str = "") -> None:
        if not isinstance(steps, str):
            msg = f"LatticePath expects a str of N and E, got {type(steps).__name__}: {steps!r}"
            raise ArgumentTypeError(msg)
        x = y = 0
        for i, ch in enumerate(steps):
            if ch == "N":
                y += 1
            elif ch == "E":
                x += 1
                if x > y:
                    msg = (f"step {i} (0-based) of {steps!r} reaches ({x}, {y}), below the "
                           "diagonal y = x")
                    raise InvalidLatticePath(msg)
            else:
                msg = f"character {i} of {steps!r} is {ch!r}; steps are 'N' and 'E'"
                raise InvalidLatticePath(msg)
        if x != y:
            msg = f"the path {steps!r} ends at ({x}, {y}), not on the diagonal"
            raise InvalidLatticePath(msg)
        _set(self, "steps", steps)

    def _code(self) -> str:
        return self.steps

    def _dyck_word(self) -> tuple[int, ...]:
        return tuple(1 if ch == "N" else 0 for ch in self.steps)

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> LatticePath:
        return cls._from_trusted("".join("N" if s else "E" for s in steps))

    @property
    def size(self) -> int:
        """The side n of the square: half the number of steps."""
        return len(self.steps) // 2

    def points(self) -> tuple[tuple[int, int], ...]:
        """The 2n + 1 lattice points visited, from (0, 0) to (n, n)."""
        x = y = 0
        out = [(0, 0)]
        for ch in self.steps:
            if ch == "N":
                y += 1
            else:
                x += 1
            out.append((x, y))
        return tuple(out)

    def __str__(self) -> str:
        return self.steps

    def __repr__(self) -> str:
        return f"LatticePath({self.steps!r})"

    @classmethod
    def parse(cls, text: str) -> LatticePath:
        """Build from the step string (the constructor with a type check)."""
        return cls(cls._check_text(text))

    @classmethod
    def iterate(cls, n: int) -> Iterator[LatticePath]:
        """Yield every lattice path of size ``n`` in canonical (string, E < N) order."""
        n = cls._check_n(n)
        return _BUILD_LATTICEPATH(_balanced_blocks(n, "E", -1, "N", ""))


_BUILD_DYCKPATH = batch_factory(DyckPath, "steps")
_BUILD_PARENTHESES = batch_factory(Parentheses, "text")
_BUILD_LATTICEPATH = batch_factory(LatticePath, "steps")
