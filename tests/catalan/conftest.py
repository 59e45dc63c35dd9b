"""A toy family registered by the tests of the open registries, then removed.

``ABWord`` spells a Dyck path with ``a`` (up) and ``b`` (down). It uses only what a user's family
would (the public base class, its hooks and the documented trusted constructor), and its order is
the reverse of the Dyck order (``'a' < 'b'`` while up > down), so the ``_dyck_order = -1`` code
paths run too. The :func:`toy_family` fixture registers it with a bijection to Dyck paths and
removes both afterwards, so no other test sees it.
"""

from collections.abc import Iterator
from contextlib import contextmanager

import pytest

import catalan

TOY = "ab_word"


class InvalidABWord(catalan.InvalidObject):
    """A string that is not a Dyck path spelt with a (up) and b (down)."""


class ABWord(catalan.CatalanObject):
    """A Dyck path spelt with ``a`` (up) and ``b`` (down), in string order (a toy family)."""

    __slots__ = ("text",)
    _code_slot = "text"
    family = TOY
    Invalid = InvalidABWord
    _dyck_order = -1  # 'a' (up) < 'b' (down) reverses the Dyck order (down < up)

    def __init__(self, text: str = "") -> None:
        height = 0
        for i, letter in enumerate(text):
            if letter not in ("a", "b"):
                msg = f"letter {i} of {text!r} is {letter!r}; letters are a (up) or b (down)"
                raise InvalidABWord(msg)
            height += 1 if letter == "a" else -1
            if height < 0:
                msg = f"{text!r} goes below the axis at letter {i}"
                raise InvalidABWord(msg)
        if height:
            msg = f"{text!r} ends at height {height}, not 0"
            raise InvalidABWord(msg)
        object.__setattr__(self, "text", text)

    def _code(self) -> str:
        return self.text

    @property
    def size(self) -> int:
        return len(self.text) // 2

    def __str__(self) -> str:
        return self.text

    def __repr__(self) -> str:
        return f"ABWord({self.text!r})"

    @classmethod
    def parse(cls, text: str) -> "ABWord":
        return cls(cls._check_text(text))

    def _dyck_word(self) -> tuple[int, ...]:
        return tuple(1 if letter == "a" else 0 for letter in self.text)

    @classmethod
    def _from_dyck_word(cls, steps: tuple[int, ...]) -> "ABWord":
        return cls._from_trusted("".join("a" if s else "b" for s in steps))

    @classmethod
    def iterate(cls, n: int) -> Iterator["ABWord"]:
        n = cls._check_n(n)
        words = [p.steps for p in catalan.DyckPath.iterate(n)]
        return map(cls._from_dyck_word, reversed(words))


TOY_BIJECTION = catalan.Bijection(
    "ab_letters", TOY, "dyck_path",
    forward=lambda w: catalan.DyckPath(w._dyck_word()),
    inverse=lambda p: ABWord._from_dyck_word(p.steps),
    convention="a is an up step, b a down step", reference="(the test suite)")


@contextmanager
def registered_toy() -> Iterator[type[ABWord]]:
    """Register :class:`ABWord` and its bijection; unregister both on the way out."""
    catalan.register_family(ABWord)
    try:
        catalan.register_bijection(TOY_BIJECTION)
        try:
            yield ABWord
        finally:
            catalan.unregister_bijection(TOY_BIJECTION.name)
    finally:
        catalan.unregister_family(TOY)


@pytest.fixture
def toy_family() -> Iterator[type[ABWord]]:
    """The toy family, registered for the duration of one test."""
    with registered_toy() as cls:
        yield cls
