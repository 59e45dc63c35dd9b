"""TikZ pictures of family objects: :func:`to_latex`, also ``obj.to_latex()``.

The output is a ``tikzpicture`` environment that needs only ``\\usepackage{tikz}`` (no
library), or with ``document=True`` a complete ``article`` document that ``pdflatex`` compiles
as it is. The pictures follow :func:`catalan.draw`: a mountain for Dyck paths (and, through their
Dyck word, parentheses and any family without a picture of its own), a staircase on a grid for
lattice paths and Lukasiewicz words, node-link diagrams for trees, a polygon for triangulations,
points on a circle for noncrossing partitions, arcs for matchings, dots for permutations, boxes
for tableaux. Coordinates are printed with at most three decimals; the size is O(n) characters.
The scale is 0.5 cm per unit, shrunk for large objects so that the picture's coordinates fit in
11 cm x 17 cm (an ``article`` page's text block); text (labels, entries) keeps its size, and the
polygon, circle and arc pictures drop their point labels above 40 points, where they would overlap.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from typing import Any

from catalan import families as fam
from catalan.display.layout import (
    PictureTable,
    hasse_labels,
    hasse_layout,
    is_hasse_diagram,
    north_east_points,
    polygon_points,
    tree_layout,
)
from catalan.errors import ArgumentTypeError, InvalidArgument
from catalan.families._base import set_renderer
from catalan.limits import check_display

__all__ = ["register_latex", "to_latex"]

_TIKZ = PictureTable()
_COLOR = "blue!60!black"
_SCALE = 0.5  # cm per unit for small pictures
_MAX_WIDTH = 11.0  # cm: article's text width is 12.2 cm, less the indent and the marks' overhang
_MAX_HEIGHT = 17.0  # cm: its text height is 19.4 cm
_MAX_LABELS = 40  # point labels on polygons, circles and arcs up to this many points
_COORD = re.compile(r"\((-?[0-9.]+),(-?[0-9.]+)\)")


def register_latex(cls: type) -> Callable[[Callable[[Any], list[str]]], Callable[[Any], list[str]]]:
    """Decorator: register ``func(obj) -> list of TikZ commands`` as the picture of ``cls``."""
    return _TIKZ.register(cls)


def to_latex(obj: fam.CatalanObject, *, document: bool = False, labels: str = "auto") -> str:
    """The TikZ picture of ``obj``: a ``tikzpicture`` environment, or a whole document.

    Parameters
    ----------
    obj : CatalanObject or Hasse diagram
        An object of any family, or a lattice's Hasse diagram (:func:`catalan.tamari_lattice`
        and the like), layered by rank as in :func:`catalan.display.drawing.draw_hasse`.
    document : bool
        Wrap the picture in a minimal ``article`` document (``tikz`` package, empty page style)
        that compiles with ``pdflatex``.
    labels : {"auto", "pictures", "text", "none"}
        For a Hasse diagram, what stands at each element: its own small TikZ picture in a box,
        its text form in a box, or a dot; ``"auto"`` as in ``draw_hasse`` (pictures up to 14
        elements, text up to 60, dots beyond).

    Raises
    ------
    TypeError
        If ``obj`` is not a family object.
    catalan.TooMuchWork
        If the picture's work (:func:`catalan.limits.display_work`) is over the work limit:
        above size 600,000 or so by default (:func:`catalan.set_work_limit`).
    catalan.InvalidArgument
        If ``labels`` is not one of the choices, or is given for a family object.

    Examples
    --------
    >>> import catalan
    >>> print(to_latex(catalan.DyckPath.parse("10")))
    \\begin{tikzpicture}[scale=0.5]
      \\draw[very thin, gray!40] (0,0) -- (2,0);
      \\draw[thick, blue!60!black] (0,0) -- (1,1) -- (2,0);
    \\end{tikzpicture}
    """
    if is_hasse_diagram(obj):
        lines, scale = _hasse(obj, hasse_labels(labels, obj.number_of_nodes()))
    elif labels != "auto" and isinstance(obj, fam.CatalanObject):
        msg = f"labels={labels!r} is for a Hasse diagram; a {type(obj).__name__} has no nodes to label"
        raise InvalidArgument(msg)
    elif not isinstance(obj, fam.CatalanObject):
        shown = repr(obj) if len(repr(obj)) <= 80 else f"{repr(obj)[:77]}..."
        msg = (f"to_latex expects a family object or a lattice's Hasse diagram, got "
               f"{type(obj).__name__}: {shown}")
        raise ArgumentTypeError(msg)
    else:
        check_display(obj.size, "the TikZ picture", "tikz")  # catalan.set_work_limit
        lines = _picture(obj)
        scale = _fit_scale(lines)
    body = "\n".join([f"\\begin{{tikzpicture}}[scale={_num(scale)}]",
                      *(f"  {line}" for line in lines), "\\end{tikzpicture}"])
    if not document:
        return body
    return "\n".join(["\\documentclass{article}", "\\usepackage{tikz}", "\\pagestyle{empty}",
                      "\\begin{document}", body, "\\end{document}", ""])


def _picture(obj: fam.CatalanObject) -> list[str]:
    """The TikZ commands of ``obj``'s picture, in its own units."""
    func = _TIKZ.get(type(obj))
    return func(obj) if func is not None else _mountain(obj._dyck_word())


def _extent(lines: list[str]) -> tuple[float, float, float, float] | None:
    """``(xmin, ymin, xmax, ymax)`` of the ``(x,y)`` coordinates in ``lines`` (None: there are none)."""
    xs: list[float] = []
    ys: list[float] = []
    for line in lines:
        for x, y in _COORD.findall(line):
            xs.append(float(x))
            ys.append(float(y))
    if not xs:
        return None
    return min(xs), min(ys), max(xs), max(ys)


def _fit_scale(lines: list[str], margin: float = 0.0) -> float:
    """0.5, or less so that the ``(x,y)`` coordinates in ``lines``, with ``margin`` units more
    on every side, span at most 11 x 17 cm."""
    box = _extent(lines)
    if box is None:
        return _SCALE
    width, height = box[2] - box[0] + 2 * margin, box[3] - box[1] + 2 * margin
    scale = min(_SCALE, _MAX_WIDTH / max(width, 1e-9), _MAX_HEIGHT / max(height, 1e-9))
    return math.floor(scale * 1000) / 1000  # printed with three decimals: round down, never up


def _circle_radius(m: int) -> float:
    """3 units, growing with ``m`` so neighbouring vertices stay about 0.9 units apart."""
    return max(3.0, 0.15 * m)


def _num(x: float) -> str:
    text = f"{x:.3f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _pt(x: float, y: float) -> str:
    return f"({_num(x)},{_num(y)})"


def _polyline(points: list[tuple[float, float]], style: str) -> str:
    return f"\\draw[{style}] " + " -- ".join(_pt(x, y) for x, y in points) + ";"


def _mountain(steps: tuple[int, ...]) -> list[str]:
    points = [(0, 0)]
    h = 0
    for i, s in enumerate(steps, start=1):
        h += 1 if s else -1
        points.append((i, h))
    if len(points) == 1:
        return ["\\fill (0,0) circle (2pt);"]
    return [f"\\draw[very thin, gray!40] (0,0) -- ({len(steps)},0);",
            _polyline(points, f"thick, {_COLOR}")]


@register_latex(fam.DyckPath)
def _dyck(obj: fam.DyckPath) -> list[str]:
    return _mountain(obj.steps)


def _grid_path(points: list[tuple[float, float]], n: int) -> list[str]:
    if not n:
        return ["\\fill (0,0) circle (2pt);"]
    return [f"\\draw[very thin, gray!40] (0,0) grid ({n},{n});",
            f"\\draw[dashed, gray] (0,0) -- ({n},{n});",
            _polyline(points, f"thick, {_COLOR}")]


@register_latex(fam.LatticePath)
def _lattice(obj: fam.LatticePath) -> list[str]:
    return _grid_path(list(obj.points()), obj.size)


@register_latex(fam.LukasiewiczWord)
def _lukasiewicz(obj: fam.LukasiewiczWord) -> list[str]:
    points = [(0, 0)]
    height = 0
    for x, t in enumerate(obj.degrees[:-1], start=1):
        height += t
        points.append((x, height))
    return _grid_path(points, obj.size)


def _tree(obj: fam.OrderedTree | fam.BinaryTree | fam.OrderedForest) -> list[str]:
    xs, depth, parent = tree_layout(obj)
    if not xs:
        return ["\\node at (0,0) {empty forest};" if isinstance(obj, fam.OrderedForest)
                else "\\node at (0,0) {empty tree};"]
    lines = [f"\\draw[gray] {_pt(xs[p], -depth[p])} -- {_pt(xs[v], -depth[v])};"
             for v, p in enumerate(parent) if p >= 0]
    lines += [f"\\fill[{_COLOR}] {_pt(x, -d)} circle (4pt);" for x, d in zip(xs, depth)]
    return lines


register_latex(fam.OrderedTree)(_tree)
register_latex(fam.BinaryTree)(_tree)


@register_latex(fam.Triangulation)
def _triangulation(obj: fam.Triangulation) -> list[str]:
    m = obj.size + 2
    r = _circle_radius(m)
    pts = [(r * x, r * y) for x, y in polygon_points(m, offset=0.5)]
    lines = [_polyline([*pts, pts[0]], "thick")]
    lines += [f"\\draw[{_COLOR}] {_pt(*pts[i])} -- {_pt(*pts[j])};" for i, j in sorted(obj.diagonals)]
    if m <= _MAX_LABELS:
        lines += [f"\\node[font=\\scriptsize] at {_pt(x + 0.45 * x / r, y + 0.45 * y / r)} {{{k}}};"
                  for k, (x, y) in enumerate(pts)]
    return lines


@register_latex(fam.NoncrossingPartition)
def _partition(obj: fam.NoncrossingPartition) -> list[str]:
    n = obj.size
    r = _circle_radius(n)
    pts = [(r * x, r * y) for x, y in polygon_points(n, clockwise=True)]
    lines = [f"\\draw[gray!40] (0,0) circle ({_num(r)});"]
    for block in obj.blocks:
        corners = [pts[x - 1] for x in block]
        if len(block) >= 3:
            lines.append(_polyline([*corners, corners[0]], f"{_COLOR}, fill={_COLOR}!20"))
        elif len(block) == 2:
            lines.append(_polyline(corners, f"thick, {_COLOR}"))
    for k, (x, y) in enumerate(pts, start=1):
        lines.append(f"\\fill[{_COLOR}] {_pt(x, y)} circle (3pt);")
        if n <= _MAX_LABELS:
            lines.append(f"\\node[font=\\scriptsize] at {_pt(x + 0.45 * x / r, y + 0.45 * y / r)} {{{k}}};")
    return lines


@register_latex(fam.NoncrossingMatching)
def _matching(obj: fam.NoncrossingMatching) -> list[str]:
    m = 2 * obj.size
    if not m:
        return ["\\node at (0,0) {empty matching};"]
    lines = [f"\\draw[thick, {_COLOR}] ({i},0) arc (180:0:{_num((j - i) / 2)});" for i, j in obj.arcs]
    label = m <= _MAX_LABELS
    lines += [f"\\fill ({k},0) circle (2pt)" + (f" node[below, font=\\scriptsize] {{{k}}};" if label else ";")
              for k in range(1, m + 1)]
    return lines


@register_latex(fam.AvoidingPermutation)
def _permutation(obj: fam.AvoidingPermutation) -> list[str]:
    n = obj.size
    if not n:
        return ["\\node at (0,0) {empty permutation};"]
    lines = [f"\\draw[very thin, gray!40] (0.5,0.5) grid ({n}.5,{n}.5);"]
    lines += [f"\\fill[{_COLOR}] ({i},{v}) circle (4pt);" for i, v in enumerate(obj.values, start=1)]
    return lines


@register_latex(fam.YoungTableau)
def _tableau(obj: fam.YoungTableau) -> list[str]:
    if not obj.size:
        return ["\\node at (0,0) {empty tableau};"]
    lines = []
    # Entries keep their size while long rows shrink the boxes: past 22 boxes (0.5 cm each no
    # longer fits 11 cm) the entries are set \tiny.
    node = "\\node" if max(len(row) for row in obj.rows) <= 22 else "\\node[font=\\tiny]"
    for r, row in enumerate(obj.rows):
        for c, entry in enumerate(row):
            lines.append(f"\\draw[{_COLOR}] ({c},{-r - 1}) rectangle ({c + 1},{-r});")
            lines.append(f"{node} at {_pt(c + 0.5, -r - 0.5)} {{{entry}}};")
    return lines


_TEX_SPECIAL = {"\\": "\\textbackslash{}", "{": "\\{", "}": "\\}", "_": "\\_", "%": "\\%",
                "#": "\\#", "&": "\\&", "$": "\\$", "^": "\\^{}", "~": "\\~{}"}


def _tex_text(text: str) -> str:
    return "".join(_TEX_SPECIAL.get(c, c) for c in text)


_HASSE_BOX = 1.5  # units: the side of a picture's box at a Hasse diagram's node
_HASSE_STEP = 2.1  # units between the boxes' centres, across and up


def _hasse(graph: Any, labels: str) -> tuple[list[str], float]:
    """A Hasse diagram, layered by rank: a line per cover and, at each element, its picture in a
    box (``labels="pictures"``), its text form in a box, or a dot; and the picture's scale.

    A small picture is the element's own TikZ picture in a scope that centres it in its box and
    shrinks it, text and marks included (``transform shape``), to 85% of the box.
    """
    nodes = list(graph.nodes)
    pos = hasse_layout(nodes, graph.edges)
    name = {v: f"v{i}" for i, v in enumerate(nodes)}
    if labels == "pictures":
        dx, dy = _HASSE_STEP, _HASSE_STEP
    else:
        width = max((len(str(v)) for v in nodes), default=1)
        dx, dy = (max(2.0, 0.22 * width), 1.6) if labels == "text" else (1.0, 1.0)
    at = {v: (dx * x, dy * y) for v, (x, y) in pos.items()}
    centres = [_pt(x, y) for x, y in at.values()]
    scale = _fit_scale(centres, _HASSE_BOX / 2 if labels == "pictures" else 0.5)
    if labels == "pictures":
        side = f"{_num(_HASSE_BOX * scale)}cm"  # node sizes are not scaled by the picture's scale
        style = (f"draw={_COLOR}, rounded corners=2pt, fill=white, inner sep=0pt, "
                 f"minimum width={side}, minimum height={side}")
        lines = [f"\\node[{style}] ({name[v]}) at {_pt(*at[v])} {{}};" for v in nodes]
    elif labels == "text":
        lines = [f"\\node[draw={_COLOR}, rounded corners=2pt, inner sep=2pt, "
                 f"font=\\ttfamily\\scriptsize] ({name[v]}) at {_pt(*at[v])} "
                 f"{{{_tex_text(str(v)) or '(empty)'}}};" for v in nodes]
    else:
        lines = [f"\\node[circle, fill={_COLOR}, inner sep=1.2pt] ({name[v]}) at {_pt(*at[v])} {{}};"
                 for v in nodes]
    lines += [f"\\draw[gray] ({name[a]}) -- ({name[b]});" for a, b in graph.edges]
    if labels == "pictures":
        for v in nodes:
            lines += _small_picture(v, at[v])
    return lines, scale


def _small_picture(obj: fam.CatalanObject, centre: tuple[float, float]) -> list[str]:
    """``obj``'s picture in a scope centred at ``centre``, shrunk into a Hasse diagram's box."""
    inner = _picture(obj)
    box = _extent(inner) or (0.0, 0.0, 0.0, 0.0)
    size = max(box[2] - box[0], box[3] - box[1], 1.0)
    shrink = 0.85 * _HASSE_BOX / size
    cx, cy = (box[0] + box[2]) / 2, (box[1] + box[3]) / 2
    # the options act right to left on coordinates: centre on (0, 0), shrink, move to the node
    scope = (f"\\begin{{scope}}[shift={{{_pt(*centre)}}}, scale={_num(shrink)}, "
             f"shift={{{_pt(-cx, -cy)}}}, transform shape]")
    return [scope, *(f"  {line}" for line in inner), "\\end{scope}"]


set_renderer("latex", to_latex)


# The pattern classes, forests, bracketings and nonnesting families: layout.PICTURED_AS.


@register_latex(fam.AreaSequence)
def _area_sequence(obj: fam.AreaSequence) -> list[str]:
    return _grid_path(north_east_points(obj._dyck_word()), obj.size)


@register_latex(fam.ParallelogramPolyomino)
def _polyomino(obj: fam.ParallelogramPolyomino) -> list[str]:
    if not obj.columns:
        return ["\\node at (0,0) {empty polyomino};"]
    return [f"\\filldraw[fill={_COLOR}!30, draw={_COLOR}] {_pt(i, y)} rectangle {_pt(i + 1, y + 1)};"
            for i, (b, t) in enumerate(obj.columns) for y in range(b, t + 1)]
