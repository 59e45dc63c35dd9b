"""Terminal pictures of family objects: :func:`ascii_art`, also ``obj.ascii_art()``.

Paths are drawn as mountains (``/`` and ``\\``) or as staircases on a grid, trees as node-link
diagrams (``o`` for a node), tableaux and permutations as their arrays; a family without a
picture of its own (one registered by a user) is drawn as the mountain of its Dyck word. Every
drawing is plain ASCII, iterative, and O(width x height) characters.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from catalan.display.layout import PictureTable, tree_layout
from catalan.errors import ArgumentTypeError
from catalan.families import (
    AreaSequence,
    AvoidingPermutation,
    BinaryTree,
    CatalanObject,
    DyckPath,
    LatticePath,
    NoncrossingMatching,
    NoncrossingPartition,
    NonnestingMatching,
    NonnestingPartition,
    OrderedForest,
    OrderedTree,
    ParallelogramPolyomino,
    Parentheses,
    SegnerBracketing,
    Triangulation,
    YoungTableau,
)
from catalan.families._base import set_renderer
from catalan.limits import check_fits

__all__ = ["ascii_art", "mountain", "register_ascii_art"]

_ART = PictureTable()


def register_ascii_art(cls: type) -> Callable[[Callable[[Any], str]], Callable[[Any], str]]:
    """Decorator: register ``func(obj) -> str`` as the ascii art of ``cls`` objects."""

    return _ART.register(cls)


def ascii_art(obj: CatalanObject) -> str:
    """A multi-line ASCII picture of ``obj`` (no trailing spaces, no final newline).

    Raises
    ------
    TypeError
        If ``obj`` is not a family object.

    Examples
    --------
    >>> import catalan
    >>> print(ascii_art(catalan.DyckPath.parse("110100")))
     /\\/\\
    /    \\
    >>> print(ascii_art(catalan.OrderedTree.parse("[[[]][]]")))
      o
    +-+-+
    o   o
    |
    o
    >>> print(ascii_art(catalan.NoncrossingPartition.parse("{1,4,5},{2,3},{6}")))
    +-----+-+
    | +-+ | |
    1 2 3 4 5 6
    """
    if not isinstance(obj, CatalanObject):
        msg = f"ascii_art expects a family object, got {type(obj).__name__}: {obj!r}"
        raise ArgumentTypeError(msg)
    func = _ART.get(type(obj))
    if func is None:
        return mountain(obj._dyck_word())
    return func(obj)


def art_bytes(rows: int, columns: int) -> int:
    """An upper bound on the peak memory of a ``rows x columns`` character picture.

    Each cell is one reference in a list of rows (8 bytes), then one character in the row's
    string and one in the joined result (ASCII: one byte each, twice while the join runs);
    each row a list and a string header (about 200 bytes).
    """
    return 12 * rows * columns + 200 * rows + 4096


def check_art(rows: int, columns: int, what: str) -> None:
    """Refuse, before it is built, a picture whose :func:`art_bytes` exceed the memory limit."""
    check_fits(art_bytes(rows, columns),
               f"the ASCII art of {what} ({rows:,} rows of {columns:,} characters)")


def _join(rows: list[list[str]]) -> str:
    return "\n".join("".join(row).rstrip() for row in rows)


def mountain(steps: tuple[int, ...] | list[int]) -> str:
    """The mountain of a Dyck word: ``/`` for an up step, ``\\`` for a down step, one column per
    step, the highest row first. ``"."`` for the empty word.

    >>> print(mountain((1, 0, 1, 1, 0, 0)))
       /\\
    /\\/  \\
    """
    if not steps:
        return "."
    height = top = 0
    cells: list[tuple[int, int, str]] = []
    for i, s in enumerate(steps):
        if s:
            cells.append((height, i, "/"))
            height += 1
            top = max(top, height)
        else:
            height -= 1
            cells.append((height, i, "\\"))
    check_art(top, len(steps), "a mountain")
    rows = [[" "] * len(steps) for _ in range(top)]
    for h, i, ch in cells:
        rows[top - 1 - h][i] = ch
    return _join(rows)


@register_ascii_art(DyckPath)
def _dyck(obj: DyckPath) -> str:
    return mountain(obj.steps)


@register_ascii_art(LatticePath)
def _lattice(obj: LatticePath) -> str:
    # Row k holds the north step from height k to k + 1 ("|" at column 2x) and the east steps at
    # height k ("_" at column 2x + 1, at the bottom of the character cell); "." marks the
    # diagonal cells. The top line holds the east steps at height n.
    n = obj.size
    if not n:
        return "."
    check_art(n + 1, 2 * n + 1, "a lattice path")
    rows = [[" "] * (2 * n + 1) for _ in range(n + 1)]
    for k in range(n):
        rows[n - k][2 * k + 1] = "."
    x = y = 0
    for ch in obj.steps:
        if ch == "N":
            rows[n - y][2 * x] = "|"
            y += 1
        else:
            rows[n - y][2 * x + 1] = "_"
            x += 1
    return _join(rows)


def _tree_art(xs: list[float], depth: list[int], parent: list[int]) -> str:
    if not xs:
        return "."
    # Columns: x values sorted and spread two characters apart, so halves stay on the grid.
    scale = 2 if all(float(x).is_integer() for x in xs) else 4
    col = [round(x * scale) for x in xs]
    shift = min(col)
    col = [c - shift for c in col]
    width = max(col) + 1
    levels = max(depth) + 1
    check_art(2 * levels - 1, width, "a tree")
    rows = [[" "] * width for _ in range(2 * levels - 1)]
    children: dict[int, list[int]] = {}
    for v, p in enumerate(parent):
        rows[2 * depth[v]][col[v]] = "o"
        if p >= 0:
            children.setdefault(p, []).append(v)
    for p, kids in children.items():
        line = rows[2 * depth[p] + 1]
        cols = [col[k] for k in kids]
        lo, hi = min(*cols, col[p]), max(*cols, col[p])
        if lo == hi:
            line[lo] = "|"
            continue
        for c in range(lo, hi + 1):
            line[c] = "-"
        for c in (*cols, col[p]):
            line[c] = "+"
    return _join(rows)


@register_ascii_art(OrderedTree)
def _ordered(obj: OrderedTree) -> str:
    return _tree_art(*tree_layout(obj))


@register_ascii_art(BinaryTree)
def _binary(obj: BinaryTree) -> str:
    return _tree_art(*tree_layout(obj))


@register_ascii_art(YoungTableau)
def _tableau(obj: YoungTableau) -> str:
    if not obj.size:
        return "."
    width = len(str(2 * obj.size))
    return "\n".join(" ".join(f"{x:>{width}}" for x in row) for row in obj.rows)


@register_ascii_art(AvoidingPermutation)
def _permutation(obj: AvoidingPermutation) -> str:
    # The permutation matrix, value n on top: "x" at (i, pi(i)).
    n = obj.size
    if not n:
        return "."
    check_art(n, 2 * n, "a permutation matrix")
    rows = [["."] * n for _ in range(n)]
    for i, v in enumerate(obj.values):
        rows[n - v][i] = "x"
    return "\n".join(" ".join(row) for row in rows)


@register_ascii_art(Parentheses)
def _parentheses(obj: Parentheses) -> str:
    return f"{mountain(obj._dyck_word())}\n{obj.text}" if obj.text else "."


def _blocks_art(blocks: tuple[tuple[int, ...], ...], m: int, *, nested: bool = True) -> str:
    """Elements 1..m on the bottom line; each block of two or more elements is a bar above its
    elements, blocks nested inside it drawn lower (noncrossing, so bars never cross). With
    ``nested=False`` (blocks that may cross), each bar takes the lowest row free over its span."""
    if not m:
        return "."
    width = len(str(m)) + 1
    col = [0] + [(k - 1) * width for k in range(1, m + 1)]
    level: dict[tuple[int, ...], int] = {}
    if nested:
        # A block's level is one more than the highest level of the blocks under it. The spans
        # of noncrossing blocks are nested or disjoint, so one pass with a stack of the open
        # spans finds every level: O(m log m) for the sort, O(m) after (it was O(m^2)).
        stack: list[list[Any]] = []  # [block, highest level found under it so far]

        def close() -> None:
            b, inner = stack.pop()
            level[b] = 1 + inner
            if stack:
                stack[-1][1] = max(stack[-1][1], level[b])

        for b in sorted((b for b in blocks if len(b) > 1), key=lambda b: (b[0], -b[-1])):
            while stack and stack[-1][0][-1] < b[0]:
                close()
            stack.append([b, 0])
        while stack:
            close()
    else:
        ends: list[int] = []  # the last element covered on each row so far
        for b in sorted(b for b in blocks if len(b) > 1):
            row = next((r for r, e in enumerate(ends) if e < b[0]), len(ends))
            if row == len(ends):
                ends.append(0)
            ends[row] = b[-1]
            level[b] = row + 1
    top = max(level.values(), default=0)
    check_art(top + 1, col[m] + width, "a noncrossing picture")
    rows = [[" "] * (col[m] + width) for _ in range(top + 1)]
    for k in range(1, m + 1):
        for i, ch in enumerate(str(k)):
            rows[top][col[k] + i] = ch
    for b, lv in level.items():
        bar = rows[top - lv]
        for c in range(col[b[0]], col[b[-1]] + 1):
            bar[c] = "-"
        for x in b:
            bar[col[x]] = "+"
            for r in range(top - lv + 1, top):
                if rows[r][col[x]] == " ":
                    rows[r][col[x]] = "|"
    return _join(rows)


@register_ascii_art(NoncrossingPartition)
def _partition(obj: NoncrossingPartition) -> str:
    return _blocks_art(obj.blocks, obj.size)


@register_ascii_art(NoncrossingMatching)
def _matching(obj: NoncrossingMatching) -> str:
    return _blocks_art(obj.arcs, 2 * obj.size)


@register_ascii_art(Triangulation)
def _triangulation(obj: Triangulation) -> str:
    return str(obj)  # the diagonals of the polygon: no honest picture fits a text grid


set_renderer("ascii", ascii_art)


# The pattern classes are pictured as the 231 class is (layout.PICTURED_AS); forests,
# bracketings and the nonnesting families have ascii art of their own.


@register_ascii_art(OrderedForest)
def _forest(obj: OrderedForest) -> str:
    return _tree_art(*tree_layout(obj))


@register_ascii_art(AreaSequence)
def _area_sequence(obj: AreaSequence) -> str:
    return _lattice(LatticePath._from_dyck_word(obj._dyck_word()))


@register_ascii_art(SegnerBracketing)
def _bracketing(obj: SegnerBracketing) -> str:
    # the full binary tree (a node per bracket pair, a leaf per letter) above the text
    return f"{_tree_art(*tree_layout(obj))}\n{obj}"


@register_ascii_art(NonnestingPartition)
def _nonnesting_partition(obj: NonnestingPartition) -> str:
    return _blocks_art(obj.blocks, obj.size, nested=False)


@register_ascii_art(NonnestingMatching)
def _nonnesting_matching(obj: NonnestingMatching) -> str:
    return _blocks_art(obj.arcs, 2 * obj.size, nested=False)


@register_ascii_art(ParallelogramPolyomino)
def _polyomino(obj: ParallelogramPolyomino) -> str:
    # "#" per cell, the top row first.
    if not obj.columns:
        return "."
    rows = [[" "] * obj.width for _ in range(obj.height)]
    for i, (b, t) in enumerate(obj.columns):
        for y in range(b, t + 1):
            rows[obj.height - 1 - y][i] = "#"
    return _join(rows)
