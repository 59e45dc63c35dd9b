"""Occupancy grids: the :class:`GridMap` every planner in :mod:`planning` works on.

Conventions (they are part of the API, see the "Planning on grids" docs page):

- ``blocked[y, x]`` is a boolean array of shape ``(H, W)``; ``y = 0`` is the *bottom* row and
  ``x = 0`` the left column, so ``(x, y)`` reads like a point in the plane.
- Cell ``(x, y)`` is the closed unit square centred on the integer point ``(x, y)``.
- A map loads whatever its file holds (blocked corners included). Start and goal belong to the
  *query*: every planner takes ``start=`` and ``goal=``. A map also carries a default query,
  ``start`` and ``goal`` (the paper's set-up: bottom-left to top-right corner unless given),
  which the planners use when called without cells. Default corners are not checked (they may
  be blocked: the planner then reports it); cells given explicitly must be free.

Loaders of top-down formats (text, images, Moving AI ``.map`` files) flip the rows, so that the
first line of a file is the top row ``y = H - 1``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np

from planning._checks import brief_repr, check_choice, check_free_cell
from planning._checks import parse_cell as parse_cell  # re-export (old import path)
from planning.errors import InvalidCell, MapError, MapFormatError, MapTypeError
from planning.maps.files import (
    format_movingai,
    format_text,
    parse_movingai,
    parse_text,
    read_image,
    write_image,
)

if TYPE_CHECKING:
    from os import PathLike

    from numpy.typing import ArrayLike

__all__ = ["GridMap", "InvalidCell", "MapError", "MapFormatError", "cached_per_map", "check_grid",
           "check_query", "query_cells"]


def _validate_blocked(array: ArrayLike) -> np.ndarray:
    """Return a read-only C-contiguous boolean copy of ``array`` or raise :class:`MapError`."""
    try:
        arr = np.asarray(array)
    except ValueError as exc:
        msg = f"a map must be a rectangular 2-D array; got rows of different lengths ({exc})"
        raise MapError(msg) from None
    if arr.ndim != 2:
        msg = (
            f"a map must be a 2-D array (rows y, columns x); got {arr.ndim} dimension(s), "
            f"shape {arr.shape}"
        )
        raise MapError(msg)
    if arr.size == 0:
        msg = f"a map must have at least one cell; got shape {arr.shape}"
        raise MapError(msg)
    if arr.dtype != np.bool_:
        if arr.dtype.kind not in "biuf":
            msg = f"a map must hold booleans or 0/1 numbers; got dtype {arr.dtype}"
            raise MapError(msg)
        bad = ~((arr == 0) | (arr == 1))
        if bad.any():
            y, x = (int(v) for v in np.argwhere(bad)[0])
            msg = (
                f"a map must hold booleans or 0/1 numbers; got {arr[y, x].item()!r} at row y={y}, "
                f"column x={x} (array index [{y}, {x}])"
            )
            raise MapError(msg)
    base = np.array(arr, dtype=bool, order="C", copy=True)
    base.setflags(write=False)
    # A view of a read-only base cannot be made writeable again (``setflags(write=True)``
    # raises), so shared maps (the cached benchmark maps, frames) stay intact.
    return base.view()


@dataclass(frozen=True, eq=False, slots=True)
class GridMap:
    """An occupancy grid with a default query (start and goal cell); immutable, validated, hashable.

    Parameters
    ----------
    blocked : array_like of bool, shape (H, W)
        ``blocked[y, x]`` is true for an obstacle cell; row ``y = 0`` is the bottom row.
        Booleans or the numbers 0 and 1 are accepted; the map keeps a read-only boolean copy.
    start : tuple of int, optional
        The default query's start cell ``(x, y)``; default ``(0, 0)``, the bottom-left cell
        (not checked: it may be blocked). Planners take their own ``start=``.
    goal : tuple of int, optional
        The default query's goal cell ``(x, y)``; default ``(W - 1, H - 1)``, the top-right
        cell (not checked). Any position relative to the start.
    name : str, optional
        A label, used in plots and messages.

    Raises
    ------
    MapError
        If the array is not 2-D, is empty or holds values other than booleans or 0/1, or if a
        start or goal given explicitly is not a pair of integers, outside the map or blocked.

    Notes
    -----
    Two maps are equal when their blocked arrays, start, goal and name are equal; the hash
    follows the same rule, so maps can be dictionary keys. Checking a cell costs O(1);
    construction and hashing cost O(H W).

    Examples
    --------
    >>> grid = GridMap.from_array([[0, 0, 0], [0, 1, 0]], name="tiny")
    >>> grid
    GridMap(width=3, height=2, start=(0, 0), goal=(2, 1), blocked=1, name='tiny')
    >>> grid.shape, grid.width, grid.height
    ((2, 3), 3, 2)
    >>> grid.is_free(1, 1), grid.is_free(1, 0), grid.is_free(5, 0)
    (False, True, False)
    >>> grid.blocked.flags.writeable
    False
    >>> grid == GridMap.from_array(grid.blocked, name="tiny")
    True
    """

    blocked: np.ndarray
    start: tuple[int, int] = field(default=None)  # type: ignore[assignment]
    goal: tuple[int, int] = field(default=None)  # type: ignore[assignment]
    name: str = ""

    def __post_init__(self) -> None:
        blocked = _validate_blocked(self.blocked)
        height, width = blocked.shape
        start = (0, 0) if self.start is None else check_free_cell("start", self.start, blocked)
        goal = ((width - 1, height - 1) if self.goal is None
                else check_free_cell("goal", self.goal, blocked))
        if not isinstance(self.name, str):
            msg = f"name must be a str; got {self.name!r}"
            raise MapError(msg)
        object.__setattr__(self, "blocked", blocked)
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "goal", goal)

    # -- construction ------------------------------------------------------------------------

    @classmethod
    def from_array(
        cls,
        array: ArrayLike,
        *,
        start: tuple[int, int] | None = None,
        goal: tuple[int, int] | None = None,
        name: str = "",
    ) -> GridMap:
        """Build a map from an array ``blocked[y, x]`` (row ``y = 0`` at the bottom).

        Equivalent to ``GridMap(array, start, goal, name)``.

        Parameters
        ----------
        array : array_like of bool or 0/1, shape (H, W)
            Truthy entries are obstacles. The array is copied.
        start, goal : tuple of int, optional
            Cells ``(x, y)``; defaults ``(0, 0)`` and ``(W - 1, H - 1)``.
        name : str, optional
            A label.

        Returns
        -------
        GridMap

        Raises
        ------
        MapError
            For a non 2-D, empty or non-boolean array, or a bad start or goal.

        Examples
        --------
        >>> import numpy as np
        >>> GridMap.from_array(np.zeros((4, 5), dtype=bool)).goal
        (4, 3)
        >>> GridMap.from_array([[0, 2]])
        Traceback (most recent call last):
        ...
        planning.errors.MapError: a map must hold booleans or 0/1 numbers; got 2 at row y=0, ...
        """
        return cls(array, start, goal, name)

    # -- queries -----------------------------------------------------------------------------

    @property
    def width(self) -> int:
        """Number of columns ``W``, the x extent (examples: the class docstring)."""
        return int(self.blocked.shape[1])

    @property
    def height(self) -> int:
        """Number of rows ``H``, the y extent (examples: the class docstring)."""
        return int(self.blocked.shape[0])

    @property
    def shape(self) -> tuple[int, int]:
        """The array shape ``(H, W)`` (examples: the class docstring)."""
        return (self.height, self.width)

    def is_free(self, x: int, y: int) -> bool:
        """Whether cell ``(x, y)`` is inside the map and not blocked (outside cells are not free).

        Runtime complexity: O(1).

        Examples
        --------
        >>> grid = GridMap.from_array([[0, 1, 0]])
        >>> grid.is_free(0, 0), grid.is_free(1, 0), grid.is_free(-1, 0)
        (True, False, False)
        """
        if not (0 <= x < self.width and 0 <= y < self.height):
            return False
        return not bool(self.blocked[y, x])

    # -- value semantics ---------------------------------------------------------------------

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, GridMap):
            return NotImplemented
        return (
            self.start == other.start
            and self.goal == other.goal
            and self.name == other.name
            and self.blocked.shape == other.blocked.shape
            and bool(np.array_equal(self.blocked, other.blocked))
        )

    def __hash__(self) -> int:
        return hash((self.blocked.shape, self.blocked.tobytes(), self.start, self.goal, self.name))

    def __reduce__(self) -> tuple[Any, ...]:
        # rebuild through the constructor, so that unpickled maps are validated and read-only;
        # the default corners go as None (they may be blocked, which an explicit cell may not)
        height, width = self.blocked.shape
        start = None if self.start == (0, 0) else self.start
        goal = None if self.goal == (width - 1, height - 1) else self.goal
        return (type(self), (self.blocked, start, goal, self.name))

    def __repr__(self) -> str:
        return (
            f"GridMap(width={self.width}, height={self.height}, start={self.start}, "
            f"goal={self.goal}, blocked={int(self.blocked.sum())}, name={self.name!r})"
        )

    # -- file formats (implemented in planning.maps.files) ----------------------------------------

    @classmethod
    def from_text(
        cls,
        text: str,
        *,
        start: tuple[int, int] | None = None,
        goal: tuple[int, int] | None = None,
        name: str = "",
        source: str = "<text>",
    ) -> GridMap:
        """Parse an ASCII map: ``#`` or ``@`` blocked, ``.`` free, the first line the top row.

        Parameters
        ----------
        text : str
            One line per row, all of the same length; a final newline is allowed, blank lines
            elsewhere are not. Whitespace at the end of a line is ignored.
        start, goal : tuple of int, optional
            Cells ``(x, y)`` with ``y = 0`` the *last* line of the text.
        name : str, optional
            A label.
        source : str, optional
            The file name quoted in error messages.

        Returns
        -------
        GridMap

        Raises
        ------
        MapFormatError
            For an empty text, rows of different lengths or an unknown character, naming the
            source, line and column (both from 1).
        MapError
            For a bad start or goal.

        Examples
        --------
        >>> grid = GridMap.from_text('''
        ... .#.
        ... ...
        ... ''')
        >>> grid.blocked.astype(int)
        array([[0, 0, 0],
               [0, 1, 0]])
        >>> print(grid.to_text(), end="")
        .#.
        ...
        """
        return cls(parse_text(text, source=source), start, goal, name)

    def to_text(self) -> str:
        """The map as ASCII text, ``#`` blocked and ``.`` free, top row first, one line per row.

        Inverse of :meth:`from_text` (start, goal and name are not stored).

        Examples
        --------
        >>> print(GridMap.from_array([[0, 0], [1, 0]]).to_text(), end="")
        #.
        ..
        """
        return format_text(self.blocked)

    @classmethod
    def from_movingai(
        cls,
        path: str | PathLike[str],
        *,
        start: tuple[int, int] | None = None,
        goal: tuple[int, int] | None = None,
        name: str | None = None,
    ) -> GridMap:
        """Read a Moving AI Lab ``.map`` file (rows flipped, so ``y = 0`` is the file's last row).

        The format (N. Sturtevant, "Benchmarks for Grid-Based Pathfinding", IEEE TCIAIG 4(2),
        2012) has four header lines ``type octile``, ``height H``, ``width W``, ``map``, then
        ``H`` rows of ``W`` characters. ``.``, ``G`` (ground) and ``S`` (swamp) are passable;
        ``@``, ``O`` (out of bounds), ``T`` (trees) and ``W`` (water, which ground units cannot
        enter) are blocked.

        Parameters
        ----------
        path : str or path-like
            The file to read.
        start, goal : tuple of int, optional
            Cells ``(x, y)`` in the flipped (y up) convention.
        name : str, optional
            Default: the file name without its suffix.

        Returns
        -------
        GridMap

        Raises
        ------
        MapFormatError
            For a missing or wrong header, wrong number or length of rows, unknown characters
            or trailing non-blank lines, naming the file, line and column.
        MapError
            For a bad start or goal given explicitly (blocked corners of game maps are fine: the
        default query is not checked).

        Examples
        --------
        >>> import tempfile, pathlib
        >>> folder = pathlib.Path(tempfile.mkdtemp())
        >>> GridMap.from_text(".@.\\n...").to_movingai(folder / "tiny.map")
        >>> print((folder / "tiny.map").read_text(), end="")
        type octile
        height 2
        width 3
        map
        .@.
        ...
        >>> GridMap.from_movingai(folder / "tiny.map", goal=(1, 0))
        GridMap(width=3, height=2, start=(0, 0), goal=(1, 0), blocked=1, name='tiny')
        """
        path = Path(path)
        text = path.read_text(encoding="ascii", errors="replace")
        blocked = parse_movingai(text, source=str(path))
        return cls(blocked, start, goal, path.stem if name is None else name)

    def to_movingai(self, path: str | PathLike[str]) -> None:
        """Write the map as a Moving AI ``.map`` file (``.`` free, ``@`` blocked, top row first).

        Inverse of :meth:`from_movingai` (start and goal are not stored; the name is the file
        name). See :meth:`from_movingai` for an example.

        Examples
        --------
        >>> import tempfile, pathlib
        >>> target = pathlib.Path(tempfile.mkdtemp()) / "one.map"
        >>> GridMap.from_array([[0]]).to_movingai(target)
        >>> GridMap.from_movingai(target).shape
        (1, 1)
        """
        Path(path).write_text(format_movingai(self.blocked), encoding="ascii")

    @classmethod
    def from_image(
        cls,
        path: str | PathLike[str],
        *,
        threshold: float = 0.5,
        start: tuple[int, int] | None = None,
        goal: tuple[int, int] | None = None,
        name: str | None = None,
    ) -> GridMap:
        """Read an image file (PNG), one pixel per cell: dark pixels are obstacles.

        A pixel is blocked when its luminance ``0.299 R + 0.587 G + 0.114 B`` (channels scaled
        to [0, 1]) is below ``threshold``; a fully transparent pixel (alpha 0) is free. The top
        pixel row is the top map row ``y = H - 1``. Reading uses :func:`matplotlib.image.imread`.

        Parameters
        ----------
        path : str or path-like
            The image file.
        threshold : float, optional
            Luminance in (0, 1] below which a pixel is blocked; default 0.5.
        start, goal, name : optional
            As for :meth:`from_movingai`: the default query (cells ``(x, y)``, y up) and
            the label (default: the file name without its suffix).

        Raises
        ------
        MapFormatError
            If the file is not an image matplotlib can read, naming the file.
        MapError
            For a threshold outside (0, 1], or a bad start or goal.

        Examples
        --------
        >>> import tempfile, pathlib
        >>> target = pathlib.Path(tempfile.mkdtemp()) / "tiny.png"
        >>> grid = GridMap.from_text(".#.\\n...\\n..#")
        >>> grid.to_image(target)
        >>> GridMap.from_image(target) == GridMap(grid.blocked, name="tiny")
        True
        """
        path = Path(path)
        blocked = read_image(path, threshold=threshold)
        return cls(blocked, start, goal, path.stem if name is None else name)

    def to_image(self, path: str | PathLike[str]) -> None:
        """Write the map as a PNG, one pixel per cell: black blocked, white free, top row first.

        Inverse of :meth:`from_image`. Writing uses :func:`matplotlib.image.imsave`.

        Examples
        --------
        >>> import tempfile, pathlib
        >>> target = pathlib.Path(tempfile.mkdtemp()) / "dot.png"
        >>> GridMap.from_array([[1, 0]], start=(1, 0)).to_image(target)
        >>> GridMap.from_image(target, start=(1, 0)).blocked
        array([[ True, False]])
        """
        write_image(self.blocked, Path(path))


def check_grid(grid: Any, what: str = "grid") -> GridMap:
    """Return ``grid`` if it is a :class:`GridMap`, else raise :class:`~planning.errors.MapTypeError`.

    Every planner (:func:`~planning.plan`, :func:`~planning.optimal_path`, ...) checks its map
    with this before any work, so a wrong argument is named instead of failing deep inside.

    Examples
    --------
    >>> check_grid([[0]])
    Traceback (most recent call last):
    ...
    planning.errors.MapTypeError: grid must be a GridMap (build one with GridMap.from_array, from_text, ...), got [[0]] of type list
    """
    if not isinstance(grid, GridMap):
        msg = (f"{what} must be a GridMap (build one with GridMap.from_array, from_text, ...), "
               f"got {brief_repr(grid)} of type {type(grid).__name__}")
        raise MapTypeError(msg)
    return grid


def query_cells(
    grid: GridMap, start: tuple[int, int] | None, goal: tuple[int, int] | None
) -> tuple[tuple[int, int], tuple[int, int]]:
    """The checked ``(start, goal)`` of a query on ``grid``; ``None`` takes the map's default.

    Raises :class:`~planning.errors.InvalidCell` if either cell is blocked or outside the map.

    Examples
    --------
    >>> grid = GridMap.from_text("...\\n.#.")
    >>> query_cells(grid, None, (0, 1))
    ((0, 0), (0, 1))
    """
    return check_query(grid, start, goal)[:2]


_Built = TypeVar("_Built")


def cached_per_map(
    build: Callable[[np.ndarray], _Built], maxsize: int = 8
) -> Callable[[np.ndarray], _Built]:
    """Wrap ``build(blocked)`` in a cache keyed by the map's contents (the last ``maxsize`` maps).

    The wrapper takes any array of ``blocked[y, x]``; an equal map (same shape and cells) reuses
    the object built for the first, which ``build`` gets as a read-only boolean array.

    Examples
    --------
    >>> count = cached_per_map(lambda blocked: [int(blocked.sum())])
    >>> blocked = np.eye(3, dtype=bool)
    >>> count(blocked) is count(blocked.copy()), count(blocked)
    (True, [3])
    """
    @lru_cache(maxsize=maxsize)
    def of_contents(shape: tuple[int, ...], data: bytes) -> _Built:
        return build(np.frombuffer(data, dtype=bool).reshape(shape))

    def cached(blocked: np.ndarray) -> _Built:
        blocked = np.ascontiguousarray(blocked, dtype=bool)
        return of_contents(blocked.shape, blocked.tobytes())

    return cached


def check_query(grid: GridMap, start: Any, goal: Any, *, origin: str = "bottom"
                ) -> tuple[tuple[int, int], tuple[int, int], None]:
    """Parse and check ``start`` and ``goal`` (default: the map's query): the query contract.

    A cell outside the map or on a blocked cell is bad input, whichever function is asked:
    :class:`~planning.errors.InvalidCell` (an unreachable goal, by contrast, is an outcome the
    planners report as ``feasible=False``). With ``origin="top"`` the given cells count rows
    from the top, as Moving AI files do (``y`` becomes ``H - 1 - y``); the returned cells are in
    the maps' convention, ``y = 0`` the bottom row. The third entry is always None (kept for
    callers of the old signature, which returned a problem sentence there).

    Raises
    ------
    InvalidCell
        If a cell is not a pair of integers, outside the map or blocked.
    MapTypeError
        If ``grid`` is not a :class:`~planning.GridMap`.

    Examples
    --------
    >>> grid = GridMap.from_text("..\\n#.")
    >>> check_query(grid, (1, 0), (0, 1))
    ((1, 0), (0, 1), None)
    >>> check_query(grid, (1, 0), (0, 0), origin="top")  # (0, 0) from the top is (0, 1)
    ((1, 1), (0, 1), None)
    >>> check_query(grid, None, None)
    Traceback (most recent call last):
    ...
    planning.errors.InvalidCell: start (0, 0) is a blocked cell (the map's default start: pass start=(x, y), a free cell)
    """
    check_grid(grid)
    origin = check_choice("origin", origin, ("bottom", "top"))
    cells = []
    for what, cell, default in (("start", start, grid.start), ("goal", goal, grid.goal)):
        if cell is None:
            try:
                cells.append(check_free_cell(what, default, grid.blocked))
            except InvalidCell as exc:  # say where the cell came from, and the way out
                msg = f"{exc} (the map's default {what}: pass {what}=(x, y), a free cell)"
                raise InvalidCell(msg) from None
            continue
        x, y = parse_cell(what, cell)
        if origin == "top":
            if not 0 <= y < grid.height:
                msg = (f"{what} {(x, y)} is outside the map; with origin='top' y must be in "
                       f"0..{grid.height - 1}")
                raise InvalidCell(msg)
            y = grid.height - 1 - y
        cells.append(check_free_cell(what, (x, y), grid.blocked))
    return cells[0], cells[1], None
