"""Map and scenario file formats: ASCII text, images, Moving AI ``.map`` and ``.scen`` files.

The :class:`~planning.GridMap` methods ``from_text``/``to_text``, ``from_image``/``to_image`` and
``from_movingai``/``to_movingai`` call the parsers and writers here; this module adds
:func:`read_scenarios` for Moving AI scenario files. All of these formats are top-down (the first
line is the top row), so the parsers flip the rows into the ``y = 0`` at the bottom convention.

Reference: N. Sturtevant, "Benchmarks for Grid-Based Pathfinding", IEEE Transactions on
Computational Intelligence and AI in Games 4(2):144-148, 2012 (the Moving AI Lab formats).
"""

from __future__ import annotations

import re
import warnings
from collections.abc import Sequence  # scenario_at checks its argument at run time
from dataclasses import dataclass
from os import PathLike
from pathlib import Path

import numpy as np

from planning.errors import (
    MapError,
    MapFormatError,
    MapTooLarge,
    MapTypeError,
    ScenarioError,
    ScenarioTypeError,
)

__all__ = ["MAX_IMAGE_PIXELS", "SCENARIO_VERSIONS", "Scenario", "check_scenario_map",
           "check_scenario_sizes", "read_scenarios", "scenario_at"]

#: The most pixels an image map may have (4096 x 4096). The size is read from the file's header
#: and checked before any pixel is decoded: decoding takes about 50 bytes a pixel, so the
#: largest image takes under 1 GiB while it is converted.
MAX_IMAGE_PIXELS = 4096 * 4096

#: The ``version`` lines of a Moving AI ``.scen`` file that :func:`read_scenarios` knows.
SCENARIO_VERSIONS = ("1", "1.0")

#: A Moving AI header value or a ``.scen`` integer: ASCII digits only (no sign, no ``_``).
_DIGITS = re.compile(r"[0-9]{1,18}\Z")
#: An optimal length: a non-negative decimal in ASCII, optionally with an exponent.
_LENGTH = re.compile(r"(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]{1,3})?\Z")

#: ASCII text maps: character -> blocked.
TEXT_CHARACTERS: dict[str, bool] = {".": False, "#": True, "@": True}

#: Moving AI ``.map`` terrain: ``.`` and ``G`` ground and ``S`` swamp are passable; ``@`` and
#: ``O`` out of bounds, ``T`` trees and ``W`` water (not enterable from ground) are blocked.
MOVINGAI_CHARACTERS: dict[str, bool] = {
    ".": False,
    "G": False,
    "S": False,
    "@": True,
    "O": True,
    "T": True,
    "W": True,
}



#: The blanks the map and scenario formats know: ASCII space and tab. ``str.split()`` and
#: ``str.strip()`` would also take a no-break or an ideographic space, and ``str.splitlines()``
#: would break lines at ``\x0b``, ``\x0c`` or ``\u2028`` (issue 23).
_BLANKS = " \t"


def _ascii_lines(text: str) -> list[str]:
    """The lines of ``text``, broken at ``\n`` (``\r\n`` too) only, trailing blanks dropped."""
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return [(line[:-1] if line.endswith("\r") else line).rstrip(_BLANKS) for line in lines]


def _ascii_split(line: str) -> list[str]:
    """The words of ``line`` between runs of ASCII spaces and tabs."""
    return [part for part in re.split(r"[ \t]+", line) if part]


def _fail(source: str, line: int, column: int, what: str) -> MapFormatError:
    """The error for a problem at ``line``, ``column`` (both from 1) of ``source``."""
    return MapFormatError(f"{source}, line {line}, column {column}: {what}")


def _parse_rows(
    rows: list[tuple[int, str]], table: dict[str, bool], source: str, width: int
) -> np.ndarray:
    """Rows ``(line number, text)`` top first -> ``blocked[y, x]`` with ``y = 0`` at the bottom.

    The first row with a problem is reported: an unknown character (its column), else a wrong
    length. Vectorised: one code-point lookup for the whole text.
    """
    lookup = np.full(128, -1, dtype=np.int8)
    for char, is_blocked in table.items():
        lookup[ord(char)] = int(is_blocked)
    joined = "".join(text for _, text in rows)
    # "surrogatepass" keeps lone surrogates as code points, so they are reported as unknown
    # characters with their line and column instead of failing to encode.
    codes = np.frombuffer(joined.encode("utf-32-le", "surrogatepass"), dtype=np.uint32)
    values = np.where(codes < 128, lookup[np.minimum(codes, 127)], -1)
    lengths = np.array([len(text) for _, text in rows])
    bad_chars = np.flatnonzero(values < 0)
    offsets = np.concatenate([[0], np.cumsum(lengths)])
    char_row = int(np.searchsorted(offsets, bad_chars[0], side="right") - 1) if bad_chars.size else None
    bad_lengths = np.flatnonzero(lengths != width)
    length_row = int(bad_lengths[0]) if bad_lengths.size else None
    if char_row is not None and (length_row is None or char_row <= length_row):
        lineno, text = rows[char_row]
        column = int(bad_chars[0] - offsets[char_row])
        choices = " ".join(repr(c) for c in table)
        msg = f"unknown character {text[column]!r}; valid characters are {choices}"
        raise _fail(source, lineno, column + 1, msg)
    if length_row is not None:
        lineno, text = rows[length_row]
        msg = f"row has {len(text)} characters; expected {width}"
        raise _fail(source, lineno, min(len(text), width) + 1, msg)
    return values.reshape(len(rows), width)[::-1].astype(bool)


def parse_text(text: str, *, source: str = "<text>") -> np.ndarray:
    """Parse an ASCII map (``#``/``@`` blocked, ``.`` free, first line on top) to ``blocked[y, x]``.

    Blank lines before the first and after the last row are ignored, as is whitespace at the
    end of a line; a blank line between rows is an error.

    Examples
    --------
    >>> parse_text("#.\\n..").astype(int)
    array([[0, 0],
           [1, 0]])
    """
    _check_str(text)
    lines = _ascii_lines(text)
    numbered = [(i + 1, line) for i, line in enumerate(lines)]
    while numbered and not numbered[0][1]:
        numbered.pop(0)
    while numbered and not numbered[-1][1]:
        numbered.pop()
    if not numbered:
        raise _fail(source, 1, 1, "the map text has no rows")
    for lineno, line in numbered:
        if not line:
            raise _fail(source, lineno, 1, "blank line between map rows")
    return _parse_rows(numbered, TEXT_CHARACTERS, source, len(numbered[0][1]))


def format_text(blocked: np.ndarray) -> str:
    """Format ``blocked[y, x]`` as ASCII text, ``#`` blocked, ``.`` free, top row first.

    Examples
    --------
    >>> format_text(np.array([[False, True]]))
    '.#\\n'
    """
    return "".join("".join("#" if b else "." for b in row) + "\n" for row in blocked[::-1])


def _check_str(text: object) -> None:
    if not isinstance(text, str):
        shown = repr(text) if len(repr(text)) <= 60 else f"{repr(text)[:57]}..."
        msg = f"map text must be a str, got {shown} of type {type(text).__name__}"
        raise MapTypeError(msg)


def _header_value(line: str, key: str, lineno: int, source: str) -> int:
    parts = _ascii_split(line)
    if len(parts) != 2 or parts[0] != key:
        msg = f"expected the header line '{key} <positive integer>'; got {line!r}"
        raise _fail(source, lineno, 1, msg)
    value = int(parts[1]) if _DIGITS.match(parts[1]) else 0
    if value <= 0:
        msg = f"{key} must be a positive integer; got {parts[1]!r}"
        raise _fail(source, lineno, line.index(parts[1]) + 1, msg)
    return value


def parse_movingai(text: str, *, source: str = "<movingai>") -> np.ndarray:
    """Parse the text of a Moving AI ``.map`` file into ``blocked[y, x]`` (rows flipped).

    The header is ``type octile``, ``height H``, ``width W`` (these two in either order), ``map``;
    then ``H`` rows of ``W`` characters from :data:`MOVINGAI_CHARACTERS`. Only blank lines may
    follow the rows.

    Examples
    --------
    >>> parse_movingai("type octile\\nheight 1\\nwidth 3\\nmap\\n.T.\\n")
    array([[False,  True, False]])
    >>> parse_movingai("type octile\\nheight 1\\nwidth 3\\nmap\\n.T.\\nxyz\\n", source="m.map")
    Traceback (most recent call last):
    ...
    planning.errors.MapFormatError: m.map, line 6, column 1: trailing content after the 1 map ...
    """
    _check_str(text)
    lines = _ascii_lines(text)
    if not lines or not lines[0]:
        raise _fail(source, 1, 1, "missing header; a Moving AI map starts with 'type octile'")
    parts = _ascii_split(lines[0])
    if parts != ["type", "octile"]:
        msg = f"expected the header line 'type octile'; got {lines[0]!r}"
        raise _fail(source, 1, 1, msg)
    sizes: dict[str, int] = {}
    lineno = 1
    while True:
        lineno += 1
        if lineno > len(lines):
            missing = [key for key in ("height", "width") if key not in sizes] + ["map"]
            msg = f"the file ends inside the header; missing {', '.join(repr(m) for m in missing)}"
            raise _fail(source, lineno, 1, msg)
        line = lines[lineno - 1]
        words = _ascii_split(line)
        key = words[0] if words else ""
        if key == "map" and line == "map":
            break
        if key in ("height", "width") and key not in sizes:
            sizes[key] = _header_value(line, key, lineno, source)
            continue
        expected = [repr(f"{k} <n>") for k in ("height", "width") if k not in sizes] + ["'map'"]
        msg = f"unexpected header line {line!r}; expected {' or '.join(expected)}"
        raise _fail(source, lineno, 1, msg)
    for key in ("height", "width"):
        if key not in sizes:
            msg = f"the header has no '{key}' line before 'map'"
            raise _fail(source, lineno, 1, msg)
    height, width = sizes["height"], sizes["width"]
    first = lineno + 1
    body = [(i + 1, lines[i]) for i in range(first - 1, min(first - 1 + height, len(lines)))]
    if len(body) < height:
        msg = f"the file ends after {len(body)} of the {height} map rows"
        raise _fail(source, len(lines) + 1, 1, msg)
    blocked = _parse_rows(body, MOVINGAI_CHARACTERS, source, width)
    for i in range(first - 1 + height, len(lines)):
        if lines[i]:
            msg = f"trailing content after the {height} map rows: {lines[i][:40]!r}"
            raise _fail(source, i + 1, 1, msg)
    return blocked


def format_movingai(blocked: np.ndarray) -> str:
    """Format ``blocked[y, x]`` as a Moving AI ``.map`` text (``.`` free, ``@`` blocked).

    Examples
    --------
    >>> print(format_movingai(np.array([[True, False]])), end="")
    type octile
    height 1
    width 2
    map
    @.
    """
    height, width = blocked.shape
    rows = "".join("".join("@" if b else "." for b in row) + "\n" for row in blocked[::-1])
    return f"type octile\nheight {height}\nwidth {width}\nmap\n{rows}"


def read_image(path: Path, *, threshold: float = 0.5) -> np.ndarray:
    """Read an image into ``blocked[y, x]``: luminance below ``threshold`` is blocked, alpha 0 free.

    Examples
    --------
    >>> import tempfile
    >>> target = Path(tempfile.mkdtemp()) / "a.png"
    >>> write_image(np.array([[True, False]]), target)
    >>> read_image(target)
    array([[ True, False]])
    """
    if isinstance(threshold, (bool, np.bool_)) or not isinstance(threshold, (int, float,
                                                                        np.integer, np.floating)):
        msg = (f"threshold must be a real number in (0, 1], got {threshold!r} of type "
               f"{type(threshold).__name__}")
        raise MapTypeError(msg)
    if not (0.0 < threshold <= 1.0):
        msg = f"threshold must be in (0, 1]; got {threshold!r}"
        raise MapError(msg)
    _check_pixels(path)
    import matplotlib.image as mpimg

    try:
        image = np.asarray(mpimg.imread(path))
    except (OSError, ValueError, SyntaxError, OverflowError) as error:
        msg = f"{path}: not an image matplotlib can read ({error})"
        raise MapFormatError(msg) from None
    if image.dtype.kind in "iu":
        image = image / float(np.iinfo(image.dtype).max)
    image = image.astype(float)
    if image.ndim == 2:
        luminance = image
        opaque = np.ones(image.shape, dtype=bool)
    elif image.ndim == 3 and image.shape[2] in (3, 4):
        luminance = image[..., :3] @ np.array([0.299, 0.587, 0.114])
        opaque = image[..., 3] > 0 if image.shape[2] == 4 else np.ones(image.shape[:2], bool)
    else:
        msg = (
            f"{path}: unsupported image shape {image.shape}; "
            f"expected (H, W), (H, W, 3) or (H, W, 4)"
        )
        raise MapFormatError(msg)
    return ((luminance < threshold) & opaque)[::-1].copy()


def _check_pixels(path: Path) -> None:
    """Refuse an image whose header declares more than :data:`MAX_IMAGE_PIXELS` pixels.

    Pillow (the reader behind :func:`matplotlib.image.imread`) opens a file lazily: ``size``
    comes from the header, nothing is decoded. Its own decompression-bomb guard (a warning, then
    an error, far above our limit) is turned into :class:`~planning.errors.MapTooLarge`.
    """
    from PIL import Image

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            with Image.open(path) as image:
                width, height = image.size
    except Image.DecompressionBombError as error:
        msg = f"{path}: the image is too large to read ({error}); the limit is {MAX_IMAGE_PIXELS:,} pixels"
        raise MapTooLarge(msg) from None
    except (OSError, ValueError, SyntaxError, OverflowError) as error:
        msg = f"{path}: not an image matplotlib can read ({error})"
        raise MapFormatError(msg) from None
    if width * height > MAX_IMAGE_PIXELS:
        msg = (f"{path}: the image is {width} x {height} = {width * height:,} pixels, over the "
               f"limit of {MAX_IMAGE_PIXELS:,} (planning.maps.files.MAX_IMAGE_PIXELS)")
        raise MapTooLarge(msg)


def write_image(blocked: np.ndarray, path: Path) -> None:
    """Write ``blocked[y, x]`` as a PNG (black blocked, white free, top row first).

    Examples
    --------
    >>> import tempfile
    >>> target = Path(tempfile.mkdtemp()) / "b.png"
    >>> write_image(np.array([[False]]), target)
    >>> target.stat().st_size > 0
    True
    """
    import matplotlib.image as mpimg

    pixels = (~np.asarray(blocked, dtype=bool))[::-1].astype(float)
    mpimg.imsave(path, pixels, cmap="gray", vmin=0.0, vmax=1.0, format="png")


@dataclass(frozen=True, slots=True)
class Scenario:
    """One problem of a Moving AI ``.scen`` file, with the file's top-left origin.

    ``start`` and ``goal`` give the cells in the :class:`~planning.GridMap` convention
    (``y = 0`` at the bottom, so ``y = height - 1 - start_y``).

    Examples
    --------
    >>> s = Scenario(0, "tiny.map", 4, 3, 0, 2, 3, 0, 3.41421356)
    >>> s.start, s.goal
    ((0, 0), (3, 2))
    """

    bucket: int
    map: str
    width: int
    height: int
    start_x: int
    start_y: int
    goal_x: int
    goal_y: int
    optimal_length: float

    @property
    def start(self) -> tuple[int, int]:
        """The start cell ``(x, y)`` with ``y = 0`` the bottom row."""
        return (self.start_x, self.height - 1 - self.start_y)

    @property
    def goal(self) -> tuple[int, int]:
        """The goal cell ``(x, y)`` with ``y = 0`` the bottom row."""
        return (self.goal_x, self.height - 1 - self.goal_y)


_SCEN_FIELDS = (
    "bucket",
    "map",
    "width",
    "height",
    "start x",
    "start y",
    "goal x",
    "goal y",
    "optimal length",
)


def _split_fields(line: str) -> list[tuple[int, str]]:
    """Fields with their 1-based start column; tab-separated, else whitespace-separated."""
    out: list[tuple[int, str]] = []
    sep = "\t" if "\t" in line else " "
    pos = 0
    for part in line.split(sep):
        if part.strip(_BLANKS):
            out.append((pos + len(part) - len(part.lstrip(_BLANKS)) + 1, part.strip(_BLANKS)))
        pos += len(part) + 1
    return out


def read_scenarios(path: str | PathLike[str]) -> list[Scenario]:
    """Read a Moving AI ``.scen`` file: ``version 1``, then one tab-separated problem per line.

    Each problem line holds bucket, map, map width, map height, start x, start y, goal x,
    goal y and the optimal 8-connected length (diagonal cost sqrt 2, no corner cutting), with
    the origin at the top-left; see :class:`Scenario` for the flipped cells.

    Parameters
    ----------
    path : str or path-like
        The scenario file.

    Returns
    -------
    list of Scenario
        In file order.

    Raises
    ------
    MapFormatError
        For a missing or unknown version line (:data:`SCENARIO_VERSIONS`), a line with the wrong
        number of fields, an integer field that is not ASCII digits (no sign, ``_`` or other
        digits), an optimal length that is not a finite non-negative decimal, or a start or goal
        outside the stated map size, naming file, line and column.

    Examples
    --------
    >>> import tempfile
    >>> target = Path(tempfile.mkdtemp()) / "tiny.scen"
    >>> _ = target.write_text("version 1\\n0\\ttiny.map\\t4\\t3\\t0\\t2\\t3\\t0\\t3.41421356\\n")
    >>> [s] = read_scenarios(target)
    >>> s.map, s.start, s.goal, s.optimal_length
    ('tiny.map', (0, 0), (3, 2), 3.41421356)
    """
    if not isinstance(path, (str, PathLike)):
        msg = (f"a scenario path must be a str or a path, got {path!r:.60} of type "
               f"{type(path).__name__}")
        raise MapTypeError(msg)
    source = str(path)
    lines = _ascii_lines(Path(path).read_text(encoding="utf-8", errors="replace"))
    first = _ascii_split(lines[0]) if lines else []
    if len(first) != 2 or first[0] != "version":
        got = lines[0] if lines else ""
        msg = f"missing version line; expected 'version 1', got {got!r}"
        raise _fail(source, 1, 1, msg)
    if first[1] not in SCENARIO_VERSIONS:
        msg = f"unknown version {first[1]!r}; this reader knows version {' and '.join(SCENARIO_VERSIONS)}"
        raise _fail(source, 1, lines[0].index(first[1]) + 1, msg)
    scenarios = []
    for index, line in enumerate(lines[1:], start=2):
        if not line.strip(_BLANKS):
            continue
        fields = _split_fields(line)
        if len(fields) != len(_SCEN_FIELDS):
            too_many = len(fields) > len(_SCEN_FIELDS)
            column = fields[len(_SCEN_FIELDS)][0] if too_many else len(line) + 1
            msg = (
                f"expected {len(_SCEN_FIELDS)} fields ({', '.join(_SCEN_FIELDS)}); "
                f"got {len(fields)}"
            )
            raise _fail(source, index, column, msg)
        values: list[int | float | str] = []
        for k, (column, text) in enumerate(fields):
            if k == 1:
                values.append(text)
                continue
            if not (_LENGTH if k == 8 else _DIGITS).match(text) or (
                    k == 8 and not np.isfinite(float(text))):
                kind = ("a finite non-negative decimal number" if k == 8
                        else "a non-negative integer (ASCII digits)")
                msg = f"{_SCEN_FIELDS[k]} must be {kind}; got {text!r}"
                raise _fail(source, index, column, msg)
            values.append(float(text) if k == 8 else int(text))
        scenario = Scenario(*values)  # type: ignore[arg-type]
        for k, (value, limit) in enumerate(
            zip(values[4:8], (values[2], values[3]) * 2, strict=True), start=4
        ):
            if not 0 <= value < limit:  # type: ignore[operator]
                msg = f"{_SCEN_FIELDS[k]} {value} is outside the map size 0..{limit - 1}"  # type: ignore[operator]
                raise _fail(source, index, fields[k][0], msg)
        scenarios.append(scenario)
    return scenarios


def scenario_at(scenarios: Sequence[Scenario], index: int, *,
                source: str = "the scenario file") -> Scenario:
    """Problem ``index`` (from 0) of ``scenarios``; a typed error naming the valid range.

    Equivalent to ``scenarios[index]`` for ``0 <= index < len(scenarios)`` (no negative
    indices: a scenario file's problems are numbered from 0).

    Raises
    ------
    ScenarioTypeError
        If ``scenarios`` is not a sequence or ``index`` not an integer.
    ScenarioError
        If ``index`` is not in ``0..len(scenarios) - 1``.

    Examples
    --------
    >>> s = Scenario(0, "m.map", 4, 3, 0, 2, 3, 0, 3.41421356)
    >>> scenario_at([s], 0) is s
    True
    """
    if isinstance(scenarios, (str, bytes)) or not isinstance(scenarios, Sequence):
        msg = f"scenarios must be a list of Scenario (read_scenarios), got {type(scenarios).__name__}"
        raise ScenarioTypeError(msg)
    n = len(scenarios)
    valid = f"0..{n - 1}" if n else "none"
    if isinstance(index, bool) or not isinstance(index, (int, np.integer)):
        msg = (f"problem {index!r:.40} is not an integer index ({type(index).__name__}): "
               f"{source} has {n} problems ({valid})")
        raise ScenarioTypeError(msg)
    if not 0 <= index < n:
        msg = f"problem {index!r} is out of range: {source} has {n} problems ({valid})"
        raise ScenarioError(msg)
    return scenarios[int(index)]


def check_scenario_map(scenarios: Sequence[Scenario], map_path: str | PathLike[str], *,
                       source: str = "the scenario file") -> None:
    """Check that every problem names the map it is about to be solved on.

    A scenario line names its map file (``bucket``, ``map``, ...); it is compared with the
    file name of ``map_path`` without folders and suffix (``arena2`` for
    ``maps/arena2.map``), so the same problem set read next to another map of the same size
    is refused instead of solved.

    Raises
    ------
    ScenarioError
        Naming the first problem (from 0) for another map, and both names.

    Examples
    --------
    >>> s = Scenario(0, "maps/arena.map", 3, 3, 0, 2, 2, 0, 2.83)
    >>> check_scenario_map([s], "data/arena.map")
    >>> check_scenario_map([s], "tiny.txt", source="arena.scen")
    Traceback (most recent call last):
    ...
    planning.errors.ScenarioError: arena.scen: problem 0 names the map 'maps/arena.map', not tiny.txt; solve it on arena.map
    """
    want = Path(map_path).stem
    for k, s in enumerate(scenarios):
        named = Path(s.map.replace("\\", "/"))
        if named.stem != want:
            msg = (f"{source}: problem {k} names the map {s.map!r}, not {Path(map_path).name}; "
                   f"solve it on {named.name}")
            raise ScenarioError(msg)


def check_scenario_sizes(scenarios: Sequence[Scenario], width: int, height: int, *,
                         source: str = "the scenario file", map_name: str = "the map") -> None:
    """Check that every problem is stated for a ``width x height`` map (the map it runs on).

    A scenario file names the size of its map on every line; a problem for another size
    would put its start and goal in the wrong cells after the row flip.

    Raises
    ------
    ScenarioError
        Naming the first problem (from 0) whose size differs, and both sizes.

    Examples
    --------
    >>> s = Scenario(0, "m.map", 3, 3, 0, 2, 2, 0, 2.83)
    >>> check_scenario_sizes([s], 4, 3, source="m.scen", map_name="other.map")
    Traceback (most recent call last):
    ...
    planning.errors.ScenarioError: m.scen: problem 0 is for a 3 x 3 map (m.map); other.map is 4 x 3
    """
    for k, s in enumerate(scenarios):
        if (s.width, s.height) != (width, height):
            msg = (f"{source}: problem {k} is for a {s.width} x {s.height} map ({s.map}); "
                   f"{map_name} is {width} x {height}")
            raise ScenarioError(msg)
