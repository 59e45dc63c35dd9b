"""Lattices drawn as Hasse diagrams (matplotlib, SVG, PNG, TikZ) and notebook pictures that fit."""

import pickle
import re
from itertools import pairwise

import matplotlib
import networkx as nx
import pytest

import catalan
from catalan.display.drawing import draw_hasse, summary_png
from catalan.display.layout import hasse_layout, is_hasse_diagram

matplotlib.use("Agg")

LATTICES = [("tamari", n) for n in (0, 1, 3, 4)] + [("stanley", 4), ("kreweras", 4)]


@pytest.mark.parametrize(("name", "n"), LATTICES)
def test_layers_are_ranks(name, n):
    g = catalan.lattice(name, n)
    pos = hasse_layout(g.nodes, g.edges)
    assert set(pos) == set(g.nodes)
    longest = {}
    for v in nx.topological_sort(g):  # oracle: longest chain from a minimal element
        longest[v] = max((longest[u] + 1 for u in g.predecessors(v)), default=0)
    assert all(pos[v][1] == longest[v] for v in g.nodes)
    for a, b in g.edges:  # every cover goes up
        assert pos[a][1] < pos[b][1]
    layer_xs = {}
    for x, k in pos.values():
        layer_xs.setdefault(k, []).append(x)
    for xs in layer_xs.values():  # unit spacing, centred
        xs.sort()
        assert all(abs(b - a - 1) < 1e-9 for a, b in pairwise(xs))
        assert abs(sum(xs)) < 1e-9


def test_graded_lattices_layer_by_their_grading():
    for obj, (_, k) in hasse_layout(*_graph("stanley", 4)).items():
        assert k == catalan.statistic("dyck_path", "area")(obj)  # the bottom 1010... has area 0
    for obj, (_, k) in hasse_layout(*_graph("kreweras", 4)).items():
        assert k == 4 - len(obj.blocks)


def _graph(name, n):
    g = catalan.lattice(name, n)
    return g.nodes, g.edges


def test_layout_refuses_a_cycle():
    with pytest.raises(ValueError, match="cycle"):
        hasse_layout("ab", [("a", "b"), ("b", "a")])


@pytest.mark.parametrize(("name", "n"), LATTICES)
def test_draw_svg_png_latex(name, n):
    g = catalan.lattice(name, n)
    assert is_hasse_diagram(g)
    ax = catalan.draw(g)
    try:
        assert f"n = {n}" in ax.get_title()
        assert len(ax.collections[0].get_segments()) == g.number_of_edges()
    finally:
        matplotlib.pyplot.close(ax.figure)
    assert catalan.to_svg(g).lstrip().startswith("<?xml")
    assert catalan.to_png(g)[:4] == b"\x89PNG"
    tex = catalan.to_latex(g)
    assert tex == g.to_latex() and tex.startswith("\\begin{tikzpicture}")
    assert len(re.findall(r"\\node\[[^\]]*\] \(v\d+\) at", tex)) == g.number_of_nodes()
    assert len(re.findall(r"\\draw\[gray\] \(v\d+\) -- \(v\d+\);", tex)) == g.number_of_edges()
    assert tex.count("{") == tex.count("}")
    assert catalan.to_latex(g, document=True).startswith("\\documentclass")
    # the notebook gets one picture, scaled to the cell
    assert 'max-width: 100%' in g._repr_svg_() and g._repr_png_() is None


def test_label_choices():
    g = catalan.tamari_lattice(4)
    pictures = draw_hasse(g)
    text = draw_hasse(g, labels="text")
    dots = draw_hasse(g, labels="none", alpha=0.5)
    try:
        assert len(pictures.child_axes) == 14 and not pictures.texts
        assert sorted(t.get_text() for t in text.texts) == sorted(str(v) for v in g.nodes)
        assert not dots.texts and dots.collections[0].get_alpha() == 0.5
    finally:
        for ax in (pictures, text, dots):
            matplotlib.pyplot.close(ax.figure)
    assert len(draw_hasse(catalan.tamari_lattice(5)).texts) == 42  # auto: text up to 60 nodes
    matplotlib.pyplot.close("all")
    with pytest.raises(ValueError, match="labels must be one of"):
        draw_hasse(g, labels="names")
    with pytest.raises(TypeError, match="lattice's Hasse diagram"):
        draw_hasse(nx.DiGraph())
    with pytest.raises(TypeError, match="family object or a lattice's Hasse diagram"):
        catalan.draw(nx.path_graph(3))
    with pytest.raises(TypeError, match="family object or a lattice's Hasse diagram"):
        catalan.to_latex(nx.path_graph(3))


_SCOPE = re.compile(r"\\begin\{scope\}\[shift=\{\((-?[\d.]+),(-?[\d.]+)\)\}, scale=([\d.]+), "
                    r"shift=\{\((-?[\d.]+),(-?[\d.]+)\)\}, transform shape\]\n(.*?)\n *\\end\{scope\}",
                    re.DOTALL)
_BOX = re.compile(r"\\node\[[^\]]*minimum width=([\d.]+)cm[^\]]*\] \(v(\d+)\) at \((-?[\d.]+),(-?[\d.]+)\)")


@pytest.mark.parametrize(("name", "n"), [("tamari", 3), ("tamari", 4), ("stanley", 4),
                                         ("kreweras", 4), ("tamari", 1)])
def test_tikz_has_small_pictures_at_the_nodes(name, n):
    """Each element's own TikZ picture, centred in its box and shrunk to fit inside it."""
    g = catalan.lattice(name, n)
    tex = catalan.to_latex(g)  # auto: pictures up to 14 elements
    assert tex == g.to_latex() == catalan.to_latex(g, labels="pictures")
    scale = float(re.match(r"\\begin\{tikzpicture\}\[scale=([\d.]+)\]", tex).group(1))
    boxes = [(float(w) / scale, float(x), float(y)) for w, _, x, y in _BOX.findall(tex)]
    scopes = _SCOPE.findall(tex)
    assert len(boxes) == len(scopes) == g.number_of_nodes()
    nodes = list(g.nodes)
    for (side, bx, by), (sx, sy, shrink, cx, cy, body), obj in zip(boxes, scopes, nodes, strict=True):
        assert (float(sx), float(sy)) == (bx, by)  # the picture sits at its node
        own = catalan.to_latex(obj).splitlines()[1:-1]  # the element's own picture, as it is
        assert [line.strip() for line in body.splitlines()] == [line.strip() for line in own]
        for x, y in re.findall(r"\((-?[\d.]+),(-?[\d.]+)\)", body):
            # TikZ applies the options right to left: shift by -c, scale, shift to the node
            px = bx + float(shrink) * (float(x) + float(cx))
            py = by + float(shrink) * (float(y) + float(cy))
            assert abs(px - bx) <= side / 2 + 1e-6 and abs(py - by) <= side / 2 + 1e-6
    for i, (side, x1, y1) in enumerate(boxes):  # no two boxes overlap
        for _, x2, y2 in boxes[i + 1:]:
            assert max(abs(x1 - x2), abs(y1 - y2)) >= side - 1e-6
    assert tex.count("{") == tex.count("}")


def test_tikz_label_choices():
    g = catalan.tamari_lattice(4)
    text = catalan.to_latex(g, labels="text")
    assert "\\begin{scope}" not in text
    assert sorted(re.findall(r"\{(\[[^}]*)\};", text)) == sorted(str(v) for v in g.nodes)
    dots = catalan.to_latex(g, labels="none")
    assert dots.count("circle, fill=") == 14 and "scope" not in dots
    assert "\\begin{scope}" not in catalan.to_latex(catalan.tamari_lattice(5))  # 42: text
    with pytest.raises(ValueError, match="labels must be one of"):
        catalan.to_latex(g, labels="names")
    with pytest.raises(ValueError, match="is for a Hasse diagram"):
        catalan.to_latex(catalan.DyckPath("10"), labels="text")


def test_hasse_diagram_is_a_digraph_with_a_short_repr():
    g = catalan.tamari_lattice(4)
    assert isinstance(g, nx.DiGraph)
    assert repr(g) == ("<HasseDiagram: the tamari lattice on binary_tree of size 4, "
                       "14 elements, 21 covers>")
    copy = pickle.loads(pickle.dumps(g))
    assert type(copy) is type(g) and set(copy.edges) == set(g.edges)
    assert catalan.count_intervals(g) == 68
    ax = g.draw()
    assert ax is not None and g.plot is not None
    matplotlib.pyplot.close("all")


def test_huge_objects_get_a_summary_picture_and_a_short_text():
    big = catalan.sample("dyck_path", 30000, rng=2)
    assert big._repr_svg_() is None
    png = big._repr_png_()
    assert png[:4] == b"\x89PNG" and len(png) < 200_000
    assert summary_png(big) == png

    class Printer:
        def text(self, value):
            self.value = value

    printer = Printer()
    big._repr_pretty_(printer, False)
    assert len(printer.value) < 400 and "size 30,000" in printer.value
    small = catalan.DyckPath("1100")
    small._repr_pretty_(printer, False)
    assert printer.value == repr(small)


def test_wide_drawings_fit_the_cell():
    wide = catalan.sample("young_tableau", 100, rng=1)
    svg = wide._repr_svg_()
    head = svg[svg.index("<svg"):svg.index(">", svg.index("<svg"))]
    assert 'style="max-width: 100%; height: auto"' in head and "viewBox" in head
