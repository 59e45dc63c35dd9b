r"""Parque's biased sampler of Lukasiewicz words (ordered trees): step-wise and in batches.

(This module was called ``catalan.paper_sampler``, after the paper; that name remains an alias
for one release.)

The sampler of V. Parque, "Learning Obstacle-Avoiding Lattice Paths using Swarm Heuristics:
Exploring the Bijection to Ordered Trees" (equations 5-12 and Algorithm 1) builds the preorder
child counts :math:`t_1, \dots, t_n` of an ordered tree with ``n`` nodes from left to right:

.. math::

    S_i = \sum_{j < i} (t_j - 1), \qquad
    U_i = (n - 1) - \sum_{j < i} t_j, \qquad
    L_i = \min\bigl(1 - \operatorname{sgn}(S_i),\ U_i\bigr),

    \lambda_i = r_i \Bigl(\frac{i - o}{n}\Bigr)^{\alpha}, \qquad
    t_i = \bigl\lfloor L_i + \lambda_i (U_i - L_i) + \tfrac12 \bigr\rfloor,

with :math:`r_i` uniform on :math:`[0, 1)`, rounding half up, and the *offset* ``o``.

**Two readings of the index** (``offset=``). Equation 13 of the paper writes
:math:`\lambda = r (x_i / n)^\alpha` with :math:`x_i` "the x-coordinate of the ``i``-th node"
for ``i = 1 .. n``; with the node convention :math:`P_i = (i, Y_i)` used for the lattice path
this is :math:`x_i = i`, ``offset=0``: :math:`\lambda_1 = r_1 (1/n)^\alpha > 0`, so the first
entry is free for every alpha and, as :math:`\alpha \to 0^+`, the support grows to all
:math:`C_{n-1}` words. Algorithm 1 instead starts with :math:`\lambda = 0` and computes the
:math:`\lambda` of the next call from the current ``x``, i.e. entry ``i`` uses
:math:`(i - 1)/n`: ``offset=1``, the default (the reading every published number of this
project was computed with), under which :math:`t_1 = 1` for every :math:`\alpha > 0`.

*Alpha = 0.* With ``offset=1`` the first factor is :math:`0^0`, which numpy (and Python)
evaluate as 1, so at exactly :math:`\alpha = 0` the first entry is drawn freely
(:math:`\lambda_1 = r_1`): this follows neither Algorithm 1 (its first call has
:math:`\lambda = 0`, so :math:`t_1 = 1` always) nor the limit :math:`\alpha \to 0^+`
(:math:`t_1 = 1`). It is kept because the default must reproduce the published study bit for
bit, and that study depends on it: the swarms clip at the box edge alpha = 0, where this
convention gives the L-shaped paths (collision free on some maps, on others never: see the
planning docs' study page). With
``offset=0`` no :math:`0^0` arises: :math:`\lambda_i = r_i` at :math:`\alpha = 0` is the
limit :math:`\alpha \to 0^+`, and :math:`\lambda` is continuous in alpha.

*The global n.* Algorithm 1 decrements ``n`` at every call (``n <- n - 1``) and uses that
``n`` both as its stopping counter and inside :math:`\lambda = r (x / n)^\alpha`. Read
literally, ``x + n`` stays constant, so :math:`x / n > 1` after half the entries, then
:math:`\lambda > 1` for large alpha and :math:`t_i` would leave :math:`[L_i, U_i]` (the word
would not be a tree). We use equation 13's global ``n`` (the number of nodes) in every
:math:`\lambda`, which keeps :math:`\lambda \in [0, 1)` and every output a Lukasiewicz word;
the shrinking ``n`` is read as the recursion counter only.

**The** :math:`L_n` **correction.** The paper states :math:`L_i = 1 - \operatorname{sgn}(S_i)` and
claims :math:`L_n = U_n = 0`. By induction :math:`S_i \ge 0`, :math:`U_i \ge 0` and
:math:`S_i + U_i = n - i` for every ``i`` (each step keeps :math:`t_i \in [L_i, U_i]`, and when
:math:`S_i = 0` with ``i < n`` the invariant gives :math:`U_i = n - i \ge 1`, so
:math:`t_i \ge 1` is possible). At ``i = n`` this forces :math:`S_n = U_n = 0`, so the paper's own
formula gives :math:`L_n = 1 > U_n = 0`: an empty range. The only ``i`` with
:math:`1 - \operatorname{sgn}(S_i) > U_i` is ``i = n`` (it needs :math:`S_i = 0 = U_i`, hence
``i = n``), so clamping, :math:`L_i = \min(1 - \operatorname{sgn}(S_i), U_i)`, changes nothing
else and forces :math:`t_n = 0`. Every output is then a Lukasiewicz word: the entries sum to
``n - 1`` and every proper prefix sum of :math:`t_j - 1` is :math:`S_{i+1} \ge 0`.

**Support (what the sampler can reach, offset=1).** Every Lukasiewicz word satisfies
:math:`L_i \le t_i \le U_i`, so the bounds exclude nothing. But the factor
:math:`((i - 1)/n)^\alpha` is 0 at ``i = 1`` for every :math:`\alpha > 0`, so then
:math:`t_1 = L_1 = 1` always (for ``n >= 2``): the root has exactly one child, and only
:math:`C_{n-2}` of the :math:`C_{n-1}` words can occur. For a fixed :math:`\alpha > 0` the
support is smaller still (entry ``i`` can exceed :math:`L_i` by at most
:math:`\lfloor ((i-1)/n)^\alpha (U_i - L_i) + \frac12 \rfloor`, less one when this is an integer);
the union over all :math:`\alpha > 0` is exactly the words with :math:`t_1 = 1`. Only
:math:`\alpha = 0` (where :math:`0^0 = 1`, so :math:`\lambda_i = r_i`) reaches all
:math:`C_{n-1}` words. With ``offset=0`` the factor :math:`(i/n)^\alpha` is positive for
every entry, entry ``i`` can exceed :math:`L_i` by up to about
:math:`(i/n)^\alpha (U_i - L_i) + \frac12`, and the union over :math:`\alpha > 0` is every
word. The distribution is biased, never uniform for ``n >= 4``; use the uniform samplers of
the families for uniform words.

**Random stream.** The words are drawn in blocks of up to 16384 (``_BLOCK_WORDS``); for a
block of ``m`` words the sampler draws ``r = rng.random((n, m))`` and uses ``r[i - 1, b]`` for
entry ``i`` of word ``b`` of the block (entry-major, so that each vectorised step reads one
contiguous row). A single word (``size=None``) uses ``rng.random(n)``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from catalan._checks import check_optional_size, check_size, checked_rng
from catalan.errors import ArgumentTypeError, InvalidArgument
from catalan.families.ordered_tree import LukasiewiczWord
from catalan.limits import check_fits

if TYPE_CHECKING:  # numpy is imported where it is used: 'import catalan' stays quick
    import numpy as np
    from numpy.typing import ArrayLike

# check_alpha, check_offset, factor_table, climb_block and lukasiewicz_targets are public: the
# planning layer's path sampler runs the same climb (planning.lattice.sampler).
__all__ = ["OFFSETS", "LukasiewiczState", "check_alpha", "check_offset", "climb_block",
           "climb_word", "factor_table", "lukasiewicz_targets", "sample_lukasiewicz"]

#: The two readings of the sampler's index (module docstring): ``1`` uses ``(i - 1)/n``
#: (Algorithm 1, the default), ``0`` uses ``i/n`` (equation 13 with ``x_i = i``).
OFFSETS = (0, 1)

#: Words drawn per block of the batch sampler: large enough that numpy's per-call overhead is
#: small, small enough that the per-entry vectors stay in cache.
_BLOCK_WORDS = 16384


def check_alpha(alpha: Any, name: str = "alpha") -> np.ndarray:
    """Return ``alpha`` as a float64 array of values in ``[0, inf]``, or raise naming the value."""
    import numpy as np
    try:
        if isinstance(alpha, (str, bytes)) or np.asarray(alpha).dtype.kind in "USO":
            raise TypeError
        arr = np.asarray(alpha, dtype=np.float64)
    except (TypeError, ValueError):
        msg = f"{name} must be a non-negative real number or an array of them; got {alpha!r}"
        raise ArgumentTypeError(msg) from None
    if isinstance(alpha, (bool, np.bool_)) or np.asarray(alpha).dtype == np.bool_:
        msg = f"{name} must be a non-negative real number, not a boolean; got {alpha!r}"
        raise ArgumentTypeError(msg)
    bad = np.isnan(arr) | (arr < 0)
    if bad.any():
        where = np.argwhere(np.atleast_1d(bad))[0]
        value = np.atleast_1d(arr)[tuple(where)]
        pos = "" if arr.ndim == 0 else f" at index {tuple(int(w) for w in where)}"
        msg = f"{name} must be >= 0 (inf allowed, NaN not); got {float(value)!r}{pos}"
        raise InvalidArgument(msg)
    return arr


def check_offset(offset: Any) -> int:
    """Return ``offset`` as an int of :data:`OFFSETS`, or raise naming the value.

    Examples
    --------
    >>> check_offset(0), check_offset(1)
    (0, 1)
    >>> check_offset(2)
    Traceback (most recent call last):
    ...
    catalan.errors.InvalidArgument: offset must be 0 (equation 13: x_i = i) or 1 (Algorithm 1: i - 1); got 2
    """
    import numpy as np
    if isinstance(offset, (bool, np.bool_)) or not isinstance(offset, (int, np.integer)):
        msg = f"offset must be the integer 0 or 1; got {offset!r}"
        raise ArgumentTypeError(msg)
    if int(offset) not in OFFSETS:
        msg = f"offset must be 0 (equation 13: x_i = i) or 1 (Algorithm 1: i - 1); got {offset!r}"
        raise InvalidArgument(msg)
    return int(offset)


def _check_nodes(n_nodes: Any) -> int:
    n = check_size(n_nodes, "n_nodes")
    if n < 1:
        msg = f"n_nodes must be at least 1 (a tree has a root); got {n}"
        raise InvalidArgument(msg)
    return n


@dataclass(frozen=True, slots=True)
class LukasiewiczState:
    r"""The state of the step-wise sampler before entry ``position`` of a word of ``n_nodes``.

    Immutable: :meth:`advance` returns the next state. ``excess`` is :math:`S_i` and
    ``remaining`` is :math:`U_i` of the module docstring; :meth:`bounds` gives the range
    :math:`[L_i, U_i]` of the next entry and :meth:`draw` the paper's biased choice in it.

    Parameters
    ----------
    n_nodes : int
        Number of nodes ``n >= 1`` (the word has ``n`` entries).
    position : int, optional
        The 1-based index ``i`` of the next entry; ``n + 1`` once the word is complete.
    excess : int, optional
        :math:`S_i = \sum_{j<i} (t_j - 1)`.
    remaining : int, optional
        :math:`U_i = (n - 1) - \sum_{j<i} t_j`; default ``n - 1`` (the start state).

    Raises
    ------
    ValueError
        If the fields are not a reachable state (they must satisfy
        ``excess + remaining == n - position`` with both non-negative, or be the complete
        state ``position = n + 1``, ``excess = -1``, ``remaining = 0``).

    Notes
    -----
    Each method costs O(1); a word costs O(n) steps. Reference: Parque, equations 5-12.

    Examples
    --------
    >>> state = LukasiewiczState.start(4)
    >>> state.bounds()
    (1, 3)
    >>> state = state.advance(2)
    >>> state.position, state.excess, state.remaining, state.bounds()
    (2, 1, 1, (0, 1))
    >>> for t in (0, 1, 0):
    ...     state = state.advance(t)
    >>> state.done
    True
    >>> state.advance(0)
    Traceback (most recent call last):
    ...
    catalan.errors.InvalidArgument: the word of 4 nodes is complete; no entry 5 to advance
    """

    n_nodes: int
    position: int = 1
    excess: int = 0
    remaining: int | None = None

    def __post_init__(self) -> None:
        n = _check_nodes(self.n_nodes)
        remaining = n - 1 if self.remaining is None else self.remaining
        if self.position == n + 1:
            valid = self.excess == -1 and remaining == 0
        else:
            valid = (1 <= self.position <= n and self.excess >= 0 and remaining >= 0
                     and self.excess + remaining == n - self.position)
        if not valid:
            msg = (
                f"not a sampler state for {n} nodes: position={self.position}, "
                f"excess={self.excess}, remaining={remaining} (need excess + remaining == "
                f"n_nodes - position, both >= 0, or the complete state position=n_nodes+1, "
                f"excess=-1, remaining=0)"
            )
            raise InvalidArgument(msg)
        object.__setattr__(self, "remaining", remaining)

    @classmethod
    def start(cls, n_nodes: int) -> LukasiewiczState:
        """The state before the first entry: ``position=1, excess=0, remaining=n_nodes-1``.

        Examples
        --------
        >>> LukasiewiczState.start(3)
        LukasiewiczState(n_nodes=3, position=1, excess=0, remaining=2)
        """
        return cls(n_nodes)

    @property
    def done(self) -> bool:
        """Whether all ``n_nodes`` entries have been chosen.

        Examples
        --------
        >>> LukasiewiczState.start(1).advance(0).done
        True
        """
        return self.position > self.n_nodes

    def bounds(self) -> tuple[int, int]:
        r"""The bounds ``(L_i, U_i)`` of the next entry, with the clamped :math:`L_i`.

        Here :math:`L_i = \min(1 - \mathrm{sgn}\,S_i, U_i)`. Every entry in the range keeps the word
        completable, and every Lukasiewicz word with this prefix continues with an entry in it.

        Examples
        --------
        >>> LukasiewiczState(3, position=3, excess=0, remaining=0).bounds()  # i = n: t_n = 0
        (0, 0)
        """
        if self.done:
            msg = f"the word of {self.n_nodes} nodes is complete; it has no entry {self.position}"
            raise InvalidArgument(msg)
        upper = int(self.remaining)  # type: ignore[arg-type]
        lower = min(1 if self.excess == 0 else 0, upper)
        return lower, upper

    def factor(self, alpha: float, offset: int = 1) -> float:
        r"""The paper's :math:`((i - o)/n)^\alpha` for the next entry ``i`` (``0 ** 0 == 1``).

        ``offset`` ``o`` is 1 (Algorithm 1, default) or 0 (equation 13); module docstring.

        Examples
        --------
        >>> LukasiewiczState.start(4).advance(1).factor(2.0)
        0.0625
        >>> LukasiewiczState.start(4).advance(1).factor(2.0, offset=0)
        0.25
        """
        return ((self.position - check_offset(offset)) / self.n_nodes) ** float(alpha)

    def draw(self, r: float, alpha: float, offset: int = 1) -> int:
        r"""The paper's entry :math:`\lfloor L + r ((i-o)/n)^\alpha (U - L) + 1/2 \rfloor`.

        Parameters
        ----------
        r : float
            A number in ``[0, 1)``.
        alpha : float
            The curvature preference, ``>= 0``.
        offset : {1, 0}, optional
            The reading of the index (module docstring); default 1.

        Examples
        --------
        >>> state = LukasiewiczState.start(5).advance(1)
        >>> state.draw(0.0, 1.0), state.draw(0.99, 0.0), state.draw(0.99, 1.0)
        (1, 3, 1)
        >>> start = LukasiewiczState.start(4)
        >>> start.draw(0.99, 0.5), start.draw(0.99, 0.5, offset=0)  # 1 + 0.99 * 0.5 * 2
        (1, 2)
        """
        import numpy as np
        if isinstance(r, bool) or not isinstance(r, (int, float, np.floating, np.integer)):
            msg = f"r must be a real number in [0, 1); got {r!r}"
            raise ArgumentTypeError(msg)
        if not 0.0 <= r < 1.0:
            msg = f"r must be in [0, 1); got {r!r}"
            raise InvalidArgument(msg)
        lower, upper = self.bounds()
        if not (type(alpha) is float and alpha >= 0.0):  # the common case needs no numpy
            alpha = float(check_alpha(alpha))
        lam = r * self.factor(alpha, offset)
        return math.floor(lower + lam * (upper - lower) + 0.5)

    def advance(self, t: int) -> LukasiewiczState:
        """The state after choosing entry ``t`` for the current position.

        Raises
        ------
        ValueError
            If the word is complete or ``t`` is outside :meth:`bounds`.

        Examples
        --------
        >>> LukasiewiczState.start(3).advance(0)
        Traceback (most recent call last):
        ...
        catalan.errors.InvalidArgument: entry 1 must be in [1, 2]; got 0
        """
        import numpy as np
        if self.done:
            msg = (f"the word of {self.n_nodes} nodes is complete; "
                   f"no entry {self.position} to advance")
            raise InvalidArgument(msg)
        if isinstance(t, (bool, np.bool_)) or not isinstance(t, (int, np.integer)):
            msg = f"entry {self.position} must be an integer; got {t!r}"
            raise ArgumentTypeError(msg)
        t = int(t)
        lower, upper = self.bounds()
        if not lower <= t <= upper:
            msg = f"entry {self.position} must be in [{lower}, {upper}]; got {t!r}"
            raise InvalidArgument(msg)
        return LukasiewiczState(
            self.n_nodes, self.position + 1, self.excess + t - 1,
            int(self.remaining) - t,  # type: ignore[arg-type]
        )


def factor_table(n_entries: int, denominator: int, alpha: np.ndarray,
                 offset: int = 1) -> tuple[np.ndarray, Any]:
    """Return ``(table, index)``: ``table[i, m] = ((i + 1 - offset) / denominator) ** unique_alpha[m]``.

    Row ``i`` (0-based) is entry ``i + 1``; ``offset`` 1 gives the default ``(i - 1)/n`` of
    the 1-based entry, 0 gives ``i/n``. ``index`` maps each word of the batch to its column
    (``None`` when all share one alpha).
    """
    import numpy as np
    base = (np.arange(n_entries, dtype=np.float64) + (1 - offset)) / denominator
    flat = alpha.ravel()
    if flat.size and np.all(flat == flat[0]):
        return np.power(base, flat[0])[:, None], None
    uniq, index = np.unique(flat, return_inverse=True)
    return np.power(base[:, None], uniq[None, :]), index.ravel()


def climb_block(
    r: np.ndarray, targets: np.ndarray, total: Any, table: np.ndarray, index: Any,
    on_row: Callable[[int, np.ndarray], bool] | None = None,
) -> np.ndarray:
    r"""Run the paper's equations for a block of words: one numpy step per entry for all words.

    The one climb-drawing loop of the project: :func:`sample_lukasiewicz` runs it for words,
    the planning layer's path sampler for the paths of a frame and its routes for many legs of
    different sizes at once.

    Generalised bounds (planning uses them for rectangles): with :math:`Y_{i-1}` the sum of the
    earlier entries, :math:`U_i = \mathrm{total} - Y_{i-1}` and
    :math:`L_i = \min(\max(0, D_i - Y_{i-1}), U_i)` for the targets :math:`D_i` (a lower bound
    on :math:`Y_i`); entry ``i`` of word ``b`` is
    :math:`\lfloor L_i + (r_{ib} f_{ib}) (U_i - L_i) + \tfrac12 \rfloor` for its factor
    :math:`f_{ib}`, computed in this order for every word. The paper's case is
    ``total = n - 1`` and :math:`D_i = i`, where :math:`\max(0, i - Y_{i-1}) = 1 -
    \mathrm{sgn}(S_i)`; it is recognised and its bounds take three numpy steps instead of five
    (the same values, so the same words).

    Parameters
    ----------
    r : ndarray, shape (n, k)
        The uniform numbers, entry-major: ``r[i, b]`` is used for entry ``i`` of word ``b``.
        Overwritten (the rows are written in place, so ``r`` may be a view).
    targets : ndarray, shape (n,) or (n, k)
        The :math:`D_i`, shared by all words or one column per word.
    total : int or ndarray of shape (k,)
        The sum of the entries, shared or one per word.
    table, index
        From :func:`factor_table`: entry ``i`` of word ``b`` has the factor ``table[i, 0]``
        when ``index`` is None, else ``table[i, index[b]]``. A table of ``k`` columns with
        ``index`` None gives every word its own column of factors.
    on_row : callable, optional
        Called as ``on_row(i, row)`` once entry ``i`` (0-based) of every word is in ``row``;
        returning false stops the loop (the later rows are then left as uniforms). Planning
        uses it to check collisions column by column and stop once every path has collided.

    Returns
    -------
    ndarray of float64, shape (n, k)
        The entries (integer valued), written into ``r``.

    Examples
    --------
    >>> import numpy as np
    >>> r = np.full((4, 2), 0.99)
    >>> table, index = factor_table(4, 4, np.array([0.0, 50.0]))
    >>> climb_block(r, lukasiewicz_targets(4), 3, table, index).T.tolist()  # the paper's case
    [[3.0, 0.0, 0.0, 0.0], [1.0, 1.0, 1.0, 0.0]]
    >>> r = np.full((3, 2), 0.5)  # two rectangles: climbs of 5 and 2 in 3 entries
    >>> climb_block(r, np.array([[0.0, 0.0], [0.0, 0.0], [5.0, 2.0]]), np.array([5, 2]),
    ...             np.ones((3, 2)), None).T.tolist()
    [[3.0, 1.0, 1.0], [1.0, 1.0, 0.0]]
    """
    import numpy as np
    n, k = r.shape
    paper = (np.ndim(total) == 0 and total == n - 1
             and np.array_equal(targets, lukasiewicz_targets(n)))
    y = np.zeros(k)
    lower = np.empty(k)
    span = np.empty(k)
    fac = np.empty(k) if index is not None else None
    own = index is None and table.shape[1] > 1  # a column of factors per word
    for i in range(n):
        row = r[i]
        if paper and i == n - 1:
            row.fill(0.0)  # L_n = U_n = 0, so t_n = 0 (module docstring)
        else:
            if paper:
                _paper_bounds(i, n, y, lower, span)
            else:
                _bounds(targets[i], total, y, lower, span)
            if index is None:
                np.multiply(row, table[i] if own else table[i, 0], out=row)
            else:
                np.take(table[i], index, out=fac)
                np.multiply(row, fac, out=row)
            np.multiply(row, span, out=row)
            np.add(lower, row, out=row)
            np.add(row, 0.5, out=row)
            np.floor(row, out=row)
            np.add(y, row, out=y)
        if on_row is not None and not on_row(i, row):
            break
    return r


def climb_word(r: Sequence[float], targets: Sequence[float], total: float,
               factors: Sequence[float]) -> list[int]:
    """One word of :func:`climb_block` in plain Python, for a few words at a time.

    The same operations in the same order as the general bounds of :func:`climb_block` (whose
    paper's bounds give the same values), so the entries are equal bit for bit; without
    numpy's per-call overhead a word of ``n`` entries costs O(n) Python steps, faster than a
    numpy step per entry for a handful of words (planning's small batches).

    Parameters
    ----------
    r : sequence of float
        The word's uniforms (at least ``len(targets)``).
    targets : sequence of float
        The :math:`D_i`.
    total : float
        The sum of the entries.
    factors : sequence of float
        The word's factors :math:`f_i` (a column of :func:`factor_table`).

    Examples
    --------
    >>> import numpy as np
    >>> r = np.full((4, 1), 0.99)
    >>> table, _ = factor_table(4, 4, np.array([50.0]))
    >>> climb_word(r[:, 0].tolist(), lukasiewicz_targets(4).tolist(), 3, table[:, 0].tolist())
    [1, 1, 1, 0]
    >>> climb_block(r, lukasiewicz_targets(4), 3, table, None)[:, 0].tolist()
    [1.0, 1.0, 1.0, 0.0]
    """
    word, y = [], 0.0
    for i, target in enumerate(targets):
        upper = total - y
        lower = target - y
        if lower < 0.0:
            lower = 0.0
        if lower > upper:
            lower = upper
        v = r[i] * factors[i]
        v = v * (upper - lower)
        t = int(lower + v + 0.5)  # floor, as the value is not negative
        word.append(t)
        y += t
    return word


def _bounds(target: Any, total: Any, y: np.ndarray, lower: np.ndarray,
            span: np.ndarray) -> None:
    """Write :math:`L_i` into ``lower`` and :math:`U_i - L_i` into ``span`` (general case)."""
    import numpy as np
    np.subtract(total, y, out=span)  # U
    np.subtract(target, y, out=lower)
    np.maximum(lower, 0.0, out=lower)
    np.minimum(lower, span, out=lower)
    np.subtract(span, lower, out=span)


def _paper_bounds(i: int, n: int, y: np.ndarray, lower: np.ndarray, span: np.ndarray) -> None:
    """:func:`_bounds` for the paper's case and ``i < n``, using ``S_i = Y_{i-1} - (i - 1)``.

    ``L_i = 1`` exactly when ``Y_{i-1} = i - 1``: the values of the general bounds, in fewer
    steps (the last entry, ``t_n = 0``, is set by :func:`climb_block`).
    """
    import numpy as np
    np.equal(y, i, out=lower)
    np.subtract(n - 1, y, out=span)
    np.subtract(span, lower, out=span)


def lukasiewicz_targets(n_nodes: int) -> np.ndarray:
    """The targets ``D_i = i`` of the paper's case (see :func:`climb_block`)."""
    import numpy as np
    return np.arange(1, n_nodes + 1, dtype=np.float64)


def sample_lukasiewicz(
    n_nodes: int,
    alpha: float | ArrayLike,
    *,
    rng: np.random.Generator | int | None = None,
    size: int | None = None,
    offset: int = 1,
) -> Any:
    r"""Draw Lukasiewicz words of ``n_nodes`` entries with Parque's alpha-biased sampler.

    See the module docstring for the equations, the :math:`L_n` correction (which makes
    :math:`t_n = 0` always) and the support. Small ``alpha`` makes early entries large (in the
    lattice-path picture: climb first, an L-shaped path); large ``alpha`` keeps the entries at
    their lower bounds (the path hugs the diagonal).

    Parameters
    ----------
    n_nodes : int
        Number of nodes ``n >= 1`` of the tree; the word has ``n`` entries summing to ``n - 1``.
    alpha : float or array_like of float
        Curvature preference in ``[0, inf]``. With ``size`` given, an array is broadcast to
        shape ``(size,)``: one alpha per word.
    rng : numpy.random.Generator or int or None, optional
        Passed to :func:`numpy.random.default_rng`; see the module docstring for the order in
        which the batch uses its numbers.
    size : int or None, optional
        ``None`` for one word, else the number of words.
    offset : {1, 0}, optional
        The reading of the index: 1 (default, Algorithm 1) uses :math:`((i - 1)/n)^\alpha`,
        0 (equation 13 with :math:`x_i = i`) uses :math:`(i/n)^\alpha`; see the module
        docstring for why they differ and for alpha = 0.

    Returns
    -------
    LukasiewiczWord or ndarray
        For ``size=None`` a :class:`~catalan.LukasiewiczWord`; otherwise an int64 array of
        shape ``(size, n_nodes)``, one word per row (stored column-major, as the sampler
        works entry by entry; ``numpy.ascontiguousarray`` gives row-major order).

    Raises
    ------
    TypeError
        If ``n_nodes`` or ``size`` is not an integer, or ``alpha`` is not a real number.
    ValueError
        If ``n_nodes < 1``, ``size < 0``, ``alpha`` is negative or NaN, or an ``alpha`` array
        does not broadcast to ``(size,)`` (or is not a scalar when ``size`` is ``None``).

    Notes
    -----
    Runtime complexity: O(n) per word. The batch form runs one vectorised numpy step per entry
    for a block of up to 16384 words at once: about 2 million words per second at ``n = 50``
    with one alpha, about 0.65 million with a different alpha for every word (the factors
    :math:`((i-1)/n)^\alpha` then cost ``n`` powers per distinct alpha); see
    ``benchmarks/bench_sampler.py``. A single word costs about 10 microseconds per entry.

    Examples
    --------
    >>> word = sample_lukasiewicz(8, 1.0, rng=7)
    >>> word.degrees, sum(word.degrees)
    ((1, 2, 1, 0, 1, 2, 0, 0), 7)
    >>> words = sample_lukasiewicz(8, [0.0, 100.0], rng=7, size=2)
    >>> words.shape, words[1].tolist()
    ((2, 8), [1, 1, 1, 1, 1, 1, 1, 0])
    >>> bool((sample_lukasiewicz(50, 0.5, rng=1, size=1000)[:, -1] == 0).all())
    True
    >>> first = sample_lukasiewicz(8, 0.5, rng=1, size=1000, offset=0)[:, 0]
    >>> sorted(set(first.tolist()))  # with offset=1 the first entry would always be 1
    [1, 2, 3]
    >>> sample_lukasiewicz(0, 1.0)
    Traceback (most recent call last):
    ...
    catalan.errors.InvalidArgument: n_nodes must be at least 1 (a tree has a root); got 0
    """
    import numpy as np
    n = _check_nodes(n_nodes)
    k = check_optional_size(size)
    check_fits(8 * n * (1 if k is None else max(k, 1)),
               f"{'a word' if k is None else f'{k:,} words'} of {n:,} int64 degrees")
    alphas = check_alpha(alpha)
    offset = check_offset(offset)
    if k is None:
        if alphas.ndim != 0:
            msg = f"with size=None alpha must be a scalar; got an array of shape {alphas.shape}"
            raise InvalidArgument(msg)
        words = _sample_batch(n, alphas.reshape(1), 1, checked_rng(rng), offset)
        return _as_word(words[0])
    try:
        alphas = np.broadcast_to(alphas, (k,))
    except ValueError:
        msg = f"alpha of shape {alphas.shape} does not broadcast to size ({k},)"
        raise InvalidArgument(msg) from None
    if k == 0:  # no loop over the n entries for no words
        return np.zeros((0, n), dtype=np.int64)
    return _sample_batch(n, alphas, k, checked_rng(rng), offset)


def _sample_batch(n: int, alphas: np.ndarray, k: int, gen: np.random.Generator,
                  offset: int = 1) -> np.ndarray:
    import numpy as np
    out = np.empty((n, k), dtype=np.int64)  # entry-major, returned as the (k, n) view out.T
    targets = lukasiewicz_targets(n)
    for start in range(0, k, _BLOCK_WORDS):
        stop = min(k, start + _BLOCK_WORDS)
        r = gen.random((n, stop - start))
        table, index = factor_table(n, n, alphas[start:stop], offset)
        climb_block(r, targets, n - 1, table, index)
        out[:, start:stop] = r
    return out.T


def _as_word(degrees: np.ndarray) -> Any:
    """Wrap one word as a :class:`~catalan.LukasiewiczWord` (a 1-D array without that class)."""
    return LukasiewiczWord._from_trusted(tuple(degrees.tolist()))  # valid by construction
