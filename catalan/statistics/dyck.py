"""Statistics of Dyck paths, parenthesis words and north-east lattice paths.

A Dyck path of semilength n is a word of n up steps (1) and n down steps (0) whose prefixes never
have more 0s than 1s. Positions are 1-based; the *height* after a prefix is its number of 1s
minus its number of 0s. Read as a lattice path from (0, 0) to (n, n), 1 is a north step and 0
an east step, and the path stays weakly above the diagonal (the convention of Haglund's book).
The *area sequence* ``(a_1, ..., a_n)`` gives, for the i-th up step, the height before it:
the number of whole cells between the path and the diagonal in row i.

References: J. Haglund, *The q,t-Catalan numbers and the space of diagonal harmonics*, AMS
University Lecture Series 41 (2008), chapters 1 and 3 (area, bounce, dinv); E. Deutsch, "Dyck
path enumeration", Discrete Math. 204 (1999) 167-202 (peaks, valleys, returns, double rises,
hills, initial rises, height); A. Denise and R. Simion, "Two combinatorial statistics on Dyck
paths", Discrete Math. 137 (1995) 155-176 (pyramid weight); E. Elizalde and E. Deutsch,
"A simple and unusual bijection for Dyck paths and its consequences", Ann. Comb. 7 (2003)
(centred tunnels); P. A. MacMahon, *Combinatory Analysis* (1915) (major index).

Every statistic is one O(n) pass without recursion (``dinv`` too, with a table of counts).
"""

from __future__ import annotations

from catalan._checks import expects
from catalan.families import DyckPath, LatticePath, Parentheses
from catalan.statistics.base import register_statistic

__all__ = [
    "area_sequence",
    "dyck_area",
    "dyck_bounce",
    "dyck_dinv",
    "dyck_double_falls",
    "dyck_double_rises",
    "dyck_final_falls",
    "dyck_first_return",
    "dyck_height",
    "dyck_hills",
    "dyck_initial_rises",
    "dyck_major_index",
    "dyck_peak_height_sum",
    "dyck_peaks",
    "dyck_pyramid_weight",
    "dyck_returns",
    "dyck_tunnels",
    "dyck_valleys",
    "lattice_area",
    "lattice_height",
    "lattice_touches",
    "parentheses_adjacent_pairs",
    "parentheses_depth",
]


def area_sequence(steps: tuple[int, ...]) -> list[int]:
    """The heights before the up steps, in order: ``a_i`` for the i-th up step.

    >>> area_sequence((1, 1, 0, 1, 0, 0))
    [0, 1, 1]
    """
    out = []
    h = 0
    for s in steps:
        if s:
            out.append(h)
            h += 1
        else:
            h -= 1
    return out


@expects(DyckPath)
def dyck_peaks(p: DyckPath) -> int:
    """Peaks: positions i with an up step at i and a down step at i + 1 (Deutsch 1999).

    Their number follows the Narayana numbers N(n, k).
    """
    s = p.steps
    return sum(1 for i in range(len(s) - 1) if s[i] and not s[i + 1])


@expects(DyckPath)
def dyck_valleys(p: DyckPath) -> int:
    """Valleys: a down step followed by an up step (one fewer than the peaks when n >= 1)."""
    s = p.steps
    return sum(1 for i in range(len(s) - 1) if not s[i] and s[i + 1])


@expects(DyckPath)
def dyck_returns(p: DyckPath) -> int:
    """Returns (SageMath's touch points): down steps that end on the axis (Deutsch 1999).

    Their number follows the ballot numbers ``k / (2n - k) * binomial(2n - k, n)``.
    """
    h = count = 0
    for s in p.steps:
        h += 1 if s else -1
        if h == 0:
            count += 1
    return count


@expects(DyckPath)
def dyck_height(p: DyckPath) -> int:
    """The largest height reached: the maximum of SageMath's ``heights()`` (Deutsch 1999)."""
    h = top = 0
    for s in p.steps:
        h += 1 if s else -1
        top = max(top, h)
    return top


@expects(DyckPath)
def dyck_area(p: DyckPath) -> int:
    """Area: whole unit cells between the path and the diagonal, the sum of the area sequence.

    The area statistic of the q-Catalan numbers of Carlitz and Riordan and of the q,t-Catalan
    numbers (Haglund 2008, chapter 1).
    """
    h = area = 0
    for s in p.steps:
        if s:
            area += h
            h += 1
        else:
            h -= 1
    return area


@expects(DyckPath)
def dyck_bounce(p: DyckPath) -> int:
    """Haglund's bounce: the sum of the x-coordinates j_i of the bounce path's diagonal touches.

    Read the path as a north/east lattice path from (0, 0) to (n, n). A ball leaves (n, n)
    westward, turns south when it meets the top of a north step of the path and west again when
    it meets the diagonal; it touches the diagonal at ``(j_1, j_1), ..., (j_r, j_r) = (0, 0)``,
    and ``bounce = j_1 + ... + j_(r-1)`` (Haglund 2008, Definition 3.1). Going west at height y
    the ball meets the y-th north step, whose x-coordinate is the number of east steps before it.
    """
    east_before: list[int] = []  # east steps before each north step
    e = 0
    for s in p.steps:
        if s:
            east_before.append(e)
        else:
            e += 1
    total = 0
    y = len(east_before)
    while y:
        y = east_before[y - 1]
        total += y
    return total


@expects(DyckPath)
def dyck_dinv(p: DyckPath) -> int:
    """Haglund's dinv: pairs i < j of the area sequence with ``a_i = a_j`` or ``a_i = a_j + 1``.

    ``sum q^dinv t^area`` is the q,t-Catalan number, as is ``sum q^area t^bounce``
    (Haglund 2008, Corollary 3.4 and Theorem 3.15, through the zeta map).
    """
    seen: dict[int, int] = {}
    total = 0
    for a in area_sequence(p.steps):
        total += seen.get(a, 0) + seen.get(a + 1, 0)
        seen[a] = seen.get(a, 0) + 1
    return total


@expects(DyckPath)
def dyck_major_index(p: DyckPath) -> int:
    """Major index (SageMath's): the sum of the positions i of the valleys (0 at i, 1 at i + 1).

    ``sum q^maj`` is MacMahon's q-Catalan number ``[2n choose n]_q / [n + 1]_q``.
    """
    s = p.steps
    return sum(i + 1 for i in range(len(s) - 1) if not s[i] and s[i + 1])


@expects(DyckPath)
def dyck_pyramid_weight(p: DyckPath) -> int:
    """Pyramid weight: the sum of the lengths h of the maximal pyramids ``1^h 0^h``.

    Each peak is the centre of one maximal pyramid, of length the smaller of the run of up steps
    ending at it and the run of down steps starting after it (Denise and Simion 1995).
    """
    s = p.steps
    total = up = i = 0
    n2 = len(s)
    while i < n2:
        if s[i]:
            up += 1
            i += 1
            continue
        down = 0
        while i < n2 and not s[i]:
            down += 1
            i += 1
        if up:
            total += min(up, down)
        up = 0
    return total


@expects(DyckPath)
def dyck_double_rises(p: DyckPath) -> int:
    """Double rises: two consecutive up steps (Deutsch 1999)."""
    s = p.steps
    return sum(1 for i in range(len(s) - 1) if s[i] and s[i + 1])


@expects(DyckPath)
def dyck_double_falls(p: DyckPath) -> int:
    """Double falls: two consecutive down steps (Deutsch 1999)."""
    s = p.steps
    return sum(1 for i in range(len(s) - 1) if not s[i] and not s[i + 1])


@expects(DyckPath)
def dyck_initial_rises(p: DyckPath) -> int:
    """Initial rise: the length of the maximal run of up steps at the start (Deutsch 1999)."""
    k = 0
    for s in p.steps:
        if not s:
            break
        k += 1
    return k


@expects(DyckPath)
def dyck_final_falls(p: DyckPath) -> int:
    """Final descent: the length of the maximal run of down steps at the end (Deutsch 1999)."""
    k = 0
    for s in reversed(p.steps):
        if s:
            break
        k += 1
    return k


@expects(DyckPath)
def dyck_hills(p: DyckPath) -> int:
    """Hills: peaks at height 1, i.e. factors ``10`` starting on the axis (Deutsch 1999).

    Paths without hills are counted by the Fine numbers.
    """
    s = p.steps
    h = count = 0
    for i, step in enumerate(s):
        if step and h == 0 and not s[i + 1]:
            count += 1
        h += 1 if step else -1
    return count


@expects(DyckPath)
def dyck_first_return(p: DyckPath) -> int:
    """Half the position of the first return to the axis (0 for the empty path).

    The semilength of the first factor of the first-return decomposition ``1 A 0 B``, plus one.
    """
    h = 0
    for i, s in enumerate(p.steps):
        h += 1 if s else -1
        if h == 0:
            return (i + 1) // 2
    return 0


@expects(DyckPath)
def dyck_tunnels(p: DyckPath) -> int:
    """Centred tunnels (SageMath's ``number_of_tunnels()``): matched up/down steps at
    positions i < j with ``i + j = 2n + 1``, i.e. symmetric about the middle of the word.

    A tunnel is an up step and the down step that first returns to the height before it
    (Elizalde and Deutsch 2003).
    """
    s = p.steps
    n2 = len(s)
    stack: list[int] = []
    count = 0
    for j, step in enumerate(s, start=1):
        if step:
            stack.append(j)
        elif stack.pop() + j == n2 + 1:
            count += 1
    return count


@expects(DyckPath)
def dyck_peak_height_sum(p: DyckPath) -> int:
    """The sum of the heights of the peaks (the height after each up step followed by a down)."""
    s = p.steps
    h = total = 0
    for i, step in enumerate(s):
        h += 1 if step else -1
        if step and not s[i + 1]:
            total += h
    return total


# -- parentheses and lattice paths ----------------------------------------------------------------
@expects(Parentheses)
def parentheses_depth(w: Parentheses) -> int:
    """Nesting depth: the largest number of parentheses open at once."""
    depth = top = 0
    for ch in w.text:
        depth += 1 if ch == "(" else -1
        top = max(top, depth)
    return top


@expects(Parentheses)
def parentheses_adjacent_pairs(w: Parentheses) -> int:
    """Occurrences of ``()``: pairs of parentheses with nothing between them."""
    return w.text.count("()")


@expects(LatticePath)
def lattice_area(p: LatticePath) -> int:
    """Whole unit cells between the path and the diagonal.

    In the row from height y to y + 1 the path steps north at some x, leaving the cells
    x .. y - 1 between it and the diagonal.
    """
    x = area = y = 0
    for ch in p.steps:
        if ch == "N":
            area += y - x
            y += 1
        else:
            x += 1
    return area


@expects(LatticePath)
def lattice_touches(p: LatticePath) -> int:
    """Points (k, k) with k >= 1 where the path comes back to the diagonal."""
    x = y = count = 0
    for ch in p.steps:
        if ch == "N":
            y += 1
        else:
            x += 1
            if x == y:
                count += 1
    return count


@expects(LatticePath)
def lattice_height(p: LatticePath) -> int:
    """The largest ``y - x`` on the path: how far it strays from the diagonal."""
    x = y = top = 0
    for ch in p.steps:
        if ch == "N":
            y += 1
            top = max(top, y - x)
        else:
            x += 1
    return top


_add = register_statistic
_add(DyckPath, "peaks", dyck_peaks, "occurrences of an up step followed by a down step")
_add(DyckPath, "returns", dyck_returns, "down steps that end on the axis (height 0)")
_add(DyckPath, "height", dyck_height, "the largest height reached")
_add(DyckPath, "area", dyck_area,
     "whole unit cells between the path and the diagonal: the sum, over up steps, of the height "
     "before the step (the area statistic of the q,t-Catalan numbers)")
_add(DyckPath, "bounce", dyck_bounce, "Haglund's bounce statistic (sum of the bounce path's touches)")
_add(DyckPath, "dinv", dyck_dinv, "Haglund's dinv: pairs of rows with area a_i = a_j or a_j + 1")
_add(DyckPath, "major_index", dyck_major_index, "the sum of the positions of the valleys")
_add(DyckPath, "pyramid_weight", dyck_pyramid_weight, "the total length of the maximal pyramids")
_add(DyckPath, "valleys", dyck_valleys, "occurrences of a down step followed by an up step")
_add(DyckPath, "double_rises", dyck_double_rises, "occurrences of two up steps in a row")
_add(DyckPath, "double_falls", dyck_double_falls, "occurrences of two down steps in a row")
_add(DyckPath, "initial_rises", dyck_initial_rises, "the length of the first run of up steps")
_add(DyckPath, "final_falls", dyck_final_falls, "the length of the last run of down steps")
_add(DyckPath, "hills", dyck_hills, "peaks at height 1")
_add(DyckPath, "first_return", dyck_first_return, "half the position of the first return")
_add(DyckPath, "tunnels", dyck_tunnels, "centred tunnels: matched steps symmetric about the middle")
_add(DyckPath, "peak_heights", dyck_peak_height_sum, "the sum of the heights of the peaks")
_add(Parentheses, "depth", parentheses_depth, "the largest number of parentheses open at once")
_add(Parentheses, "adjacent_pairs", parentheses_adjacent_pairs, "occurrences of ()")
_add(LatticePath, "area", lattice_area, "whole unit cells between the path and the diagonal")
_add(LatticePath, "touches", lattice_touches, "returns to the diagonal after the start")
_add(LatticePath, "height", lattice_height, "the largest y - x along the path")
