"""Segner's bracketings: the ways to multiply n + 1 letters with a binary, non-associative product."""

from __future__ import annotations

from collections.abc import Iterator

from catalan.errors import InvalidObject
from catalan.families._base import CatalanObject, batch_factory
from catalan.families._preorder import binary_code_blocks

__all__ = ["InvalidSegnerBracketing", "SegnerBracketing"]


class InvalidSegnerBracketing(InvalidObject):
    """A string that is not a complete bracketing of letters."""


class SegnerBracketing(CatalanObject):
    """A complete bracketing of a word of n + 1 letters: each pair of brackets encloses exactly two
    factors, each a letter or a bracketed product (Segner 1758; Catalan 1838).

    The letters are all written ``x`` (they are in a fixed order, so only the brackets carry
    information): ``x`` for n = 0, ``(xx)`` for n = 1, ``((xx)x)`` and ``(x(xx))`` for n = 2.
    There are ``C_n`` of them; n is the number of pairs of brackets (multiplications).

    Parameters
    ----------
    text : str
        The bracketing, e.g. ``"((xx)x)"``; spaces are ignored, and any lower-case letter may
        stand for ``x`` (``"((ab)c)"``).

    Raises
    ------
    InvalidSegnerBracketing
        Naming the position of the first character that cannot continue a bracketing, or what
        is missing at the end.

    Notes
    -----
    Stored as the extended preorder code of its full binary tree: 1 for each bracket pair (a
    product), 0 for each letter, in the order the opening brackets and letters are read (2n + 1
    entries). The code is that of :class:`~catalan.BinaryTree` (whose empty subtrees are the
    letters), so the canonical order is the binary trees' order: lexicographic on the code.
    Reading and writing are O(n) and iterative.

    Reference: J. A. von Segner, Novi Commentarii Acad. Sci. Petropolitanae 7 (1758/59);
    E. Catalan, J. Math. Pures Appl. 3 (1838); Stanley, *Catalan Numbers* (2015), item 3.

    Examples
    --------
    >>> [str(b) for b in SegnerBracketing.iterate(3)]
    ['(x(x(xx)))', '(x((xx)x))', '((xx)(xx))', '((x(xx))x)', '(((xx)x)x)']
    >>> SegnerBracketing("((ab)c)").size
    2
    >>> SegnerBracketing("(xxx)")
    Traceback (most recent call last):
    ...
    catalan.families.bracketing.InvalidSegnerBracketing: character 3 of '(xxx)' is 'x'; a bracket pair holds exactly two factors, closed by ')'
    """

    __slots__ = ("_pre",)
    _code_slot = "_pre"
    family = "segner_bracketing"
    Invalid = InvalidSegnerBracketing
    _pre: tuple[int, ...]

    def __init__(self, text: str = "x") -> None:
        text = self._check_text(text)
        object.__setattr__(self, "_pre", _read(text))

    def _code(self) -> tuple[int, ...]:
        return self._pre

    @property
    def code(self) -> tuple[int, ...]:
        """The extended preorder code: 1 per bracket pair, 0 per letter (2n + 1 entries)."""
        return self._pre

    def _dyck_word(self) -> tuple[int, ...]:
        return self._pre[:-1]

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> SegnerBracketing:
        return cls._from_trusted((*steps, 0))

    @property
    def size(self) -> int:
        """n: the number of bracket pairs (one less than the number of letters)."""
        return len(self._pre) // 2

    def __str__(self) -> str:
        out: list[str] = []
        pending: list[int] = []  # factors still to write in each open pair
        for entry in self._pre:
            if entry:
                out.append("(")
                pending.append(2)
                continue
            out.append("x")
            while pending:
                pending[-1] -= 1
                if pending[-1]:
                    break
                pending.pop()
                out.append(")")
        return "".join(out)

    def __repr__(self) -> str:
        return f"SegnerBracketing({str(self)!r})"

    @classmethod
    def parse(cls, text: str) -> SegnerBracketing:
        """Build from the text form (the constructor): ``parse(str(b)) == b``."""
        return cls(text)

    @classmethod
    def iterate(cls, n: int) -> Iterator[SegnerBracketing]:
        """Yield every bracketing of n + 1 letters, lexicographically by the code."""
        n = cls._check_n(n)
        return _BUILD(binary_code_blocks(n))


def _read(text: str) -> tuple[int, ...]:
    """The code of a bracketing, or :class:`InvalidSegnerBracketing` naming the position. O(n)."""
    code: list[int] = []
    factors: list[int] = []  # factors read so far in each open pair
    done = False
    for i, ch in enumerate(text):
        if ch == " ":
            continue
        if done:
            msg = f"character {i} of {text!r} is {ch!r}, after the bracketing is complete"
            raise InvalidSegnerBracketing(msg)
        if ch == "(" or ("a" <= ch <= "z"):
            if factors and factors[-1] == 2:
                msg = (f"character {i} of {text!r} is {ch!r}; a bracket pair holds exactly two "
                       "factors, closed by ')'")
                raise InvalidSegnerBracketing(msg)
            if ch == "(":
                code.append(1)
                factors.append(0)
                continue
            code.append(0)
            if not factors:
                done = True
            else:
                factors[-1] += 1
        elif ch == ")":
            if not factors or factors[-1] != 2:
                have = factors[-1] if factors else 0
                msg = (f"character {i} of {text!r} is ')' closing {have} factor(s); a bracket "
                       "pair holds exactly two" if factors else
                       f"character {i} of {text!r} is an unmatched ')'")
                raise InvalidSegnerBracketing(msg)
            factors.pop()
            if not factors:
                done = True
            else:
                factors[-1] += 1
        else:
            msg = (f"character {i} of {text!r} is {ch!r}; bracketings are written with '(', ')' "
                   "and letters a-z")
            raise InvalidSegnerBracketing(msg)
    if not done:
        what = f"{len(factors)} unclosed '('" if factors else "no letter"
        msg = f"the bracketing {text!r} is incomplete: {what} at the end"
        raise InvalidSegnerBracketing(msg)
    return tuple(code)


_BUILD = batch_factory(SegnerBracketing, "_pre")
