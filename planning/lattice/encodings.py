r"""Encodings: what the optimizers search, each a parameterisation of the ordered-tree sampler.

Parque's sampler draws the climbs of a path entry by entry,
:math:`t_i = \lfloor L_i + \lambda_i (U_i - L_i) + \frac12 \rfloor` with
:math:`\lambda_i = r_i ((i - o)/n)^\alpha` (:mod:`catalan.samplers.biased`; ``o`` is the
offset). Every choice of :math:`\lambda_i \in [0, 1]` keeps :math:`t_i` in
:math:`[L_i, U_i]`, so *every* sequence of lambdas gives a valid Lukasiewicz word (a path of
the family), and every word is reached by some sequence. An *encoding* maps a parameter vector
``x`` of dimension ``D`` to the lambdas, i.e. to the pair :math:`(r_i, \phi_i)` with
:math:`\lambda_i = r_i \phi_i`:

``"paper"`` (``D = 1``, the default)
    The paper: ``x = (alpha,)``, :math:`\phi_i = ((i - o)/n)^\alpha`, :math:`r_i` the
    objective's uniforms (fresh or common). The search is one-dimensional.
``"segments"`` (``D = 5``)
    Piecewise alpha: the ``n`` entries are cut into five equal runs of columns and run ``s``
    uses its own :math:`\alpha_s`, :math:`\phi_i = ((i - o)/n)^{\alpha_{s(i)}}`, with the
    objective's uniforms. ``x`` lies in the alpha box in every coordinate.
``"knots"`` (``D = 6``)
    Common random numbers optimised: the uniforms :math:`r_i` are not drawn but set by the
    optimizer, through six knots :math:`u_1..u_6 \in [0, 1]` at evenly spaced entries,
    interpolated linearly and cubed, :math:`r_i = u(i)^3`, with :math:`\phi_i = 1`
    (``alpha = 0``). The cube spreads the small lambdas that give flat runs and diagonal
    steps (:math:`\lambda_i (U_i - L_i) < \frac12`) over as much of the box as the climbs.
    The path is a deterministic function of ``x`` (the objective's uniforms are drawn, so the
    stream keeps its layout, but only the monotone family's rotation uses them).

``"reachable"`` (``D = 1``)
    The paper's one alpha, each climb restricted to the heights that are collision free and
    still reach the goal (:mod:`planning.lattice.reachable`): every draw is a collision-free
    path of the family, for every alpha and every uniform. The lambdas are the paper's.
``"reachable-knots"`` (``D = 10``)
    Ten knots :math:`u_1..u_{10} \in [0, 1]` at evenly spaced columns, interpolated
    linearly, give each column ``x`` a target height :math:`T_x = m_x + u(x) (b - m_x)`
    (:math:`m_x` the class's lowest height: the knot is the share of the room above it);
    the path follows the targets through the reachable set
    (:meth:`planning.lattice.reachable.ReachableTable.follow`): a deterministic, always
    collision-free path per vector, and every feasible path is the image of some targets.
``"reachable-taut"`` (``D = 10``)
    ``reachable-knots``, then the followed path pulled taut: the shortest collision-free path
    within :attr:`Encoding.width` ``= 2`` cells of it, column by column
    (:meth:`planning.lattice.reachable.ReachableTable.tighten`, an exact dynamic programme
    over a band of five heights, O(a) vectorised steps). Never longer than the followed path,
    still collision free and deterministic; the band keeps the route the knots chose around
    the obstacles (the optimizers still choose it), it removes the steps that ten linear
    knots cannot place. The study's documented choice for the feasibility-preserving search
    (docs/study.rst compares it with ``reachable-knots``, its ``width = 0``).

Each encoding is searched by the same ten optimizers over its box (:meth:`Encoding.bounds`).
The three ``reachable`` encodings are *feasibility preserving*: on a map whose family has a
feasible path, every parameter vector yields one (the proof is in
:mod:`planning.lattice.reachable`); the reachable table is computed once per map and
specification (cached).

Examples
--------
>>> import numpy as np
>>> enc = ENCODINGS["knots"]
>>> enc.dim, enc.bounds((0.0, 10.0))[0]
(6, (0.0, 1.0))
>>> r, table, index = enc.lambdas(np.full((2, 6), 0.5), np.zeros((8, 2)), 8, offset=1)
>>> r.shape, float(r[0, 0]), table.shape, index
((8, 2), 0.125, (8, 1), None)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from catalan.plugins import Registry, named_adopter
from catalan.samplers.biased import factor_table
from planning.errors import PathOptionError

__all__ = ["ENCODINGS", "Encoding", "check_encoding", "register_encoding", "unregister_encoding"]


@dataclass(frozen=True)
class Encoding:
    """A parameterisation of the sampler's lambdas (module docstring).

    Attributes
    ----------
    name : str
    dim : int
        The dimension ``D`` of a parameter vector.
    kind : str
        ``"alpha"`` (one alpha), ``"segments"`` (one alpha per run of columns) or
        ``"knots"`` (optimised uniforms); any other word for a user's encoding.
    reachable : bool
        Whether the climbs are drawn through the reachable set (feasibility preserving).
    width : int
        For a reachable knots encoding: the band (cells each side) in which the followed path
        is pulled taut (:meth:`~planning.lattice.reachable.ReachableTable.tighten`); 0: not.

    Notes
    -----
    A new encoding is a subclass overriding :meth:`lambdas` (and :meth:`bounds`, :meth:`check`
    or :attr:`sets_uniforms` where they differ), added with :func:`register_encoding`; every
    objective, :func:`~planning.plan` and :class:`~planning.Study` then take its name
    (docs/tutorials/extending.rst shows one).
    """

    name: str
    dim: int
    kind: str
    reachable: bool = False
    width: int = 0

    @property
    def uses_uniforms(self) -> bool:
        """Whether a candidate's path depends on the objective's uniforms: not for the
        deterministic reachable knots encodings (``reachable-knots``, ``reachable-taut``),
        whose objectives therefore draw none."""
        return not (self.reachable and self.kind == "knots")

    @property
    def sets_uniforms(self) -> bool:
        """Whether :meth:`lambdas` returns the numbers ``r`` themselves (they replace the
        objective's uniforms in the stream), as ``"knots"`` does."""
        return self.kind == "knots"

    def bounds(self, alpha_bounds: tuple[float, float]) -> list[tuple[float, float]]:
        """The search box: the alpha box per alpha coordinate, ``[0, 1]`` per knot.

        Examples
        --------
        >>> ENCODINGS["segments"].bounds((0.0, 10.0))[:2]
        [(0.0, 10.0), (0.0, 10.0)]
        """
        if self.kind == "knots":
            return [(0.0, 1.0)] * self.dim
        return [tuple(float(v) for v in alpha_bounds)] * self.dim  # type: ignore[misc]

    def check(self, x: np.ndarray) -> np.ndarray:
        """``x`` as a float array ``(m, D)`` of valid parameters, or raise naming the bad one.

        Alphas must be ``>= 0`` (``inf`` allowed), knots in ``[0, 1]``.

        Raises
        ------
        PathOptionError
            For a wrong shape or a value outside the domain.
        """
        arr = np.asarray(x, dtype=np.float64)
        if arr.ndim == 1 and self.dim == 1:
            arr = arr[:, None]
        if arr.ndim != 2 or arr.shape[1] != self.dim:
            msg = (f"encoding {self.name!r} takes parameter vectors of length {self.dim}; "
                   f"got an array of shape {np.shape(x)}")
            raise PathOptionError(msg)
        hi = 1.0 if self.kind == "knots" else np.inf
        bad = np.argwhere(~((arr >= 0.0) & (arr <= hi)))
        if bad.size:
            i, j = (int(v) for v in bad[0])
            what = "knots lie in [0, 1]" if self.kind == "knots" else "alphas are >= 0"
            msg = (f"encoding {self.name!r}: parameter {j} of vector {i} is "
                   f"{float(arr[i, j])!r}; {what}")
            raise PathOptionError(msg)
        return arr

    def lambdas(self, x: np.ndarray, r: np.ndarray, n: int, *, offset: int = 1
                ) -> tuple[np.ndarray, np.ndarray, Any]:
        r"""The sampler's inputs for the parameter vectors ``x`` (checked, ``(m, D)``).

        Returns ``(r, table, index)`` for :func:`catalan.samplers.biased.climb_block`: the
        numbers :math:`r_i` (``(n, m)``, the given uniforms' first ``n`` rows, or the knots'
        values) and the factor table with its column index, so that
        :math:`\lambda_i = r_i \cdot \mathrm{table}[i, \mathrm{index}_j]`.

        Parameters
        ----------
        x : ndarray, shape (m, D)
        r : ndarray, shape (n, m) or more rows
            The objective's uniforms for these paths (entry-major).
        n : int
            Number of entries (the frame's climbs).
        offset : {1, 0}, optional
            The reading of the sampler's index (:mod:`catalan.samplers.biased`).
        """
        m = x.shape[0]
        if self.kind == "alpha":
            table, index = factor_table(n, n, x[:, 0], offset)
            return r[:n], table, index
        if self.kind == "segments":
            runs = np.minimum((np.arange(n) * self.dim) // max(n, 1), self.dim - 1)
            base = (np.arange(n, dtype=np.float64) + (1 - offset)) / n
            table = np.power(base[:, None], x[:, runs].T)
            return r[:n], table, np.arange(m)
        weights = _knot_weights(n, self.dim)
        values = weights @ x.T  # (n, m): the knots interpolated linearly
        np.power(values, 3, out=values)
        np.clip(values, 0.0, 1.0, out=values)
        return values, np.ones((n, 1)), None


    def targets(self, x: np.ndarray, n: int) -> np.ndarray:
        """The knots of ``x`` (``(m, D)``) interpolated linearly at the ``n`` entries, ``(n, m)``.

        Used by ``reachable-knots`` as shares of the room above the lowest height.

        Examples
        --------
        >>> ENCODINGS["reachable-knots"].targets(np.linspace(0, 1, 10)[None, :], 4).ravel()
        array([0.        , 0.33333333, 0.66666667, 1.        ])
        """
        x = np.asarray(x, dtype=np.float64)
        if self.dim == 1 or n == 1:
            return np.repeat(x[:, :1].T, n, axis=0)
        left, frac = _knot_positions(n, self.dim)
        # two rounded products and a rounded sum per entry: the same bits for any batch size
        # and any BLAS (a matrix product may fuse them, differently per size and thread count)
        return (1.0 - frac)[:, None] * x.T[left] + frac[:, None] * x.T[left + 1]


def _knot_positions(n: int, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Per entry ``i`` the knot to its left and the fraction of the way to the next one,
    knots placed at ``linspace(0, n - 1, k)`` (``n, k >= 2``)."""
    pos = np.arange(n) * (k - 1) / (n - 1)
    left = np.minimum(np.floor(pos).astype(np.int64), k - 2)
    return left, pos - left


def _knot_weights(n: int, k: int) -> np.ndarray:
    """``(n, k)`` weights of linear interpolation between ``k`` evenly spaced knots.

    Row ``i`` interpolates at entry ``i`` between knots placed at ``linspace(0, n - 1, k)``
    (equal to :func:`numpy.interp` of the knot values).
    """
    out = np.zeros((n, k))
    if k == 1 or n == 1:
        out[:, 0] = 1.0
        return out
    left, frac = _knot_positions(n, k)
    rows = np.arange(n)
    out[rows, left] = 1.0 - frac
    out[rows, left + 1] = frac
    return out


#: The encodings by name (module docstring), a read-only :class:`catalan.plugins.Registry`;
#: ``"paper"`` is the default everywhere. Add one with :func:`register_encoding`, or from an
#: installed distribution through the entry-point group ``planning.encodings`` (an
#: :class:`Encoding` object per entry point, named as the encoding).
ENCODINGS: Registry[Encoding] = Registry(
    "encoding", unknown=PathOptionError, group="planning.encodings",
    adopt=named_adopter("encoding", "name", lambda obj: register_encoding(obj), PathOptionError))
for _encoding in (
    Encoding("paper", 1, "alpha"),
    Encoding("segments", 5, "segments"),
    Encoding("knots", 6, "knots"),
    Encoding("reachable", 1, "alpha", reachable=True),
    Encoding("reachable-knots", 10, "knots", reachable=True),
    Encoding("reachable-taut", 10, "knots", reachable=True, width=2),
):
    ENCODINGS.register(_encoding.name, _encoding)
ENCODINGS.freeze_builtins()


def register_encoding(encoding: Encoding) -> Encoding:
    """Add ``encoding`` to :data:`ENCODINGS` under its name, and return it.

    Raises
    ------
    PathOptionError
        For a name already registered, or an object that is not an :class:`Encoding` of
        dimension >= 1.

    Examples
    --------
    >>> extra = register_encoding(Encoding("alpha2", 1, "alpha"))
    >>> "alpha2" in ENCODINGS, unregister_encoding("alpha2") is extra
    (True, True)
    """
    if not isinstance(encoding, Encoding):
        msg = f"register_encoding takes an Encoding, not {type(encoding).__name__}"
        raise PathOptionError(msg)
    if not isinstance(encoding.name, str) or not encoding.name:
        msg = f"an encoding needs a non-empty name; got {encoding.name!r}"
        raise PathOptionError(msg)
    if encoding.name in ENCODINGS.entries:
        msg = f"encoding {encoding.name!r} is already registered"
        raise PathOptionError(msg)
    if isinstance(encoding.dim, bool) or not isinstance(encoding.dim, int) or encoding.dim < 1:
        msg = f"encoding {encoding.name!r}: dim must be an integer >= 1; got {encoding.dim!r}"
        raise PathOptionError(msg)
    return ENCODINGS.register(encoding.name, encoding)


def unregister_encoding(name: str) -> Encoding:
    """Remove the registered encoding ``name`` (not a built-in one) and return it.

    Raises
    ------
    PathOptionError
        For an unknown name or a built-in encoding.
    """
    check_encoding(name)
    if ENCODINGS.is_builtin(name):
        msg = f"encoding {name!r} is built in and cannot be unregistered"
        raise PathOptionError(msg)
    return ENCODINGS.unregister(name)


def check_encoding(name: Any) -> Encoding:
    """The encoding called ``name`` (a key of :data:`ENCODINGS`), or raise listing the choices.

    Raises
    ------
    PathOptionError
        For an unknown name.

    Examples
    --------
    >>> check_encoding("paper").dim
    1
    >>> check_encoding("spline")
    Traceback (most recent call last):
    ...
    planning.errors.PathOptionError: unknown encoding 'spline'; choose one of knots, paper, reachable, reachable-knots, reachable-taut, segments
    """
    return ENCODINGS.lookup(name)

# The plug-ins that installed distributions declare (entry-point group "planning.encodings") load on
# first listing or on a missed name; enabled here, planning's own names being imported on first use.
ENCODINGS.enable_entry_points()
