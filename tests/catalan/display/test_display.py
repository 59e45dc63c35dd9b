"""Display for every registered family: notebook SVG/PNG, TikZ (compiled where pdflatex exists),
ascii art, and drawings that scale with the object's size."""

import re
import shutil
import subprocess
import sys

import matplotlib
import pytest

import catalan
from catalan import FAMILIES
from catalan.display.ascii_art import ascii_art, mountain
from catalan.display.drawing import figure_size
from catalan.display.latex import to_latex

matplotlib.use("Agg")

OBJECTS = [(name, n) for name in FAMILIES for n in (0, 1, 4)]


def _last(name, n):
    return list(catalan.iterate(name, n))[-1]


@pytest.mark.parametrize(("name", "n"), OBJECTS)
def test_notebook_reprs(name, n):
    obj = _last(name, n)
    svg = obj._repr_svg_()
    assert svg.lstrip().startswith("<?xml") and '<svg style="max-width: 100%; height: auto"' in svg
    assert obj._repr_png_() is None  # one image format per output
    assert catalan.to_png(obj)[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(("name", "n"), OBJECTS)
def test_latex_is_a_tikzpicture(name, n):
    obj = _last(name, n)
    text = obj.to_latex()
    assert text == to_latex(obj)
    assert text.startswith("\\begin{tikzpicture}") and text.endswith("\\end{tikzpicture}")
    assert text.count("{") == text.count("}") and text.count("(") == text.count(")")
    assert all(line.rstrip().endswith((";", "]", "}")) for line in text.splitlines())
    doc = obj.to_latex(document=True)
    assert doc.startswith("\\documentclass{article}") and text in doc


def _compile(tmp_path, stem, source):
    (tmp_path / f"{stem}.tex").write_text(source)
    done = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", f"{stem}.tex"],
                          cwd=tmp_path, capture_output=True, timeout=120)
    log = done.stdout.decode(errors="replace")
    assert done.returncode == 0, log[-2000:]
    assert (tmp_path / f"{stem}.pdf").stat().st_size > 0
    assert "Overfull" not in log, log[-2000:]  # the picture fits the page


# Needs pdflatex with TikZ (Debian: texlive-latex-base, texlive-latex-recommended (xcolor),
# texlive-pictures).
@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex is not installed")
@pytest.mark.parametrize("name", list(FAMILIES))
def test_latex_compiles(name, tmp_path):
    objects = [_last(name, n) for n in (0, 1, 3)] + [catalan.sample(name, 30, rng=7)]
    for k, obj in enumerate(objects):
        _compile(tmp_path, f"doc{k}", obj.to_latex(document=True))
    # The fragment form, inside a document of the user's that loads tikz.
    fragments = "\n\n".join(obj.to_latex() for obj in objects)
    _compile(tmp_path, "fragments", "\\documentclass{article}\n\\usepackage{tikz}\n"
             f"\\begin{{document}}\n{fragments}\n\\end{{document}}\n")


_COORD = re.compile(r"\((-?[0-9.]+),(-?[0-9.]+)\)")


@pytest.mark.parametrize("name", list(FAMILIES))
@pytest.mark.parametrize("n", [3, 30, 200])
def test_latex_pictures_fit_the_page(name, n):
    # Small pictures keep 0.5 cm per unit; large ones shrink to fit 11 cm x 17 cm.
    text = catalan.sample(name, n, rng=n).to_latex()
    scale = float(re.match(r"\\begin\{tikzpicture\}\[scale=([0-9.]+)\]", text).group(1))
    points = [(float(x), float(y)) for x, y in _COORD.findall(text)]
    xs, ys = [x for x, _ in points], [y for _, y in points]
    assert 0 < scale <= 0.5
    assert scale * (max(xs) - min(xs)) <= 11.0 and scale * (max(ys) - min(ys)) <= 17.0
    if n == 3:
        assert scale == 0.5
    # Labels only where they do not crowd: none on big polygons, circles and arc diagrams.
    if n == 200 and name in ("triangulation", "noncrossing_partition", "noncrossing_matching"):
        assert "\\node" not in text


@pytest.mark.parametrize(("name", "n"), OBJECTS)
def test_ascii_art(name, n):
    obj = _last(name, n)
    art = obj.ascii_art()
    assert art == ascii_art(obj) and art.isascii() and art
    assert all(line == line.rstrip() for line in art.splitlines())


def test_ascii_art_of_paths_and_trees_is_multi_line():
    path = catalan.DyckPath.parse("11011000")
    art = path.ascii_art().splitlines()
    assert len(art) == 3  # the height
    # Each column holds one step: "/" for up, "\" for down, at the right height.
    for i, s in enumerate(path.steps):
        column = [line[i] if i < len(line) else " " for line in art]
        assert [c for c in column if c != " "] == ["/" if s else "\\"]
    tree = catalan.sample("binary_tree", 30, rng=3)
    lines = tree.ascii_art().splitlines()
    height = max(catalan.display.layout.binary_tree_layout(tree)[1]) + 1
    assert len(lines) == 2 * height - 1
    assert sum(line.count("o") for line in lines) == 30
    ordered = catalan.sample("ordered_tree", 30, rng=3)
    assert sum(line.count("o") for line in ordered.ascii_art().splitlines()) == 31
    lattice = catalan.LatticePath("NNENEE").ascii_art().splitlines()
    assert len(lattice) == 4 and sum(line.count("|") for line in lattice) == 3
    assert sum(line.count("_") for line in lattice) == 3


def test_ascii_art_of_large_objects_does_not_recurse():
    deep = catalan.OrderedTree.from_preorder_degrees((1,) * 3000 + (0,))
    assert len(deep.ascii_art().splitlines()) == 2 * 3001 - 1


def test_display_works_for_a_user_family(toy_family):
    # A family with no picture of its own is shown through its Dyck word.
    obj = toy_family("aabbab")
    word = obj._dyck_word()
    assert obj.ascii_art() == mountain(word)
    assert obj.to_latex() == catalan.DyckPath(word).to_latex()
    assert catalan.to_png(obj)[:4] == b"\x89PNG"
    assert "<svg" in obj._repr_svg_() and obj._repr_png_() is None


def test_draw_scales_with_the_object():
    import matplotlib.pyplot as plt

    small = catalan.BinaryTree.parse("[[.,.],[.,.]]")
    big = catalan.sample("binary_tree", 1000, rng=7)
    assert figure_size(small) == (4.0, 4.0)
    width, height = figure_size(big)
    assert width > 20 and height > 10
    sizes = {}
    for label, tree in (("small", small), ("big", big)):
        ax = catalan.draw(tree)
        try:
            nodes = ax.lines[-1]
            # the x spacing of neighbouring nodes (one in-order step) in points
            box = ax.get_position()
            span = ax.get_xlim()[1] - ax.get_xlim()[0]
            spacing = box.width * ax.figure.get_size_inches()[0] * 72 / span
            sizes[label] = (nodes.get_markersize(), spacing, ax.collections[0].get_linewidths()[0])
        finally:
            plt.close(ax.figure)
    ms, spacing, lw = sizes["big"]
    assert 0 < ms <= 0.7 * spacing  # neighbours never overlap: not a blob
    assert lw <= ms
    assert sizes["small"][0] == 8  # small trees keep full-size markers
    assert sizes["small"][0] > ms


def test_draw_passes_matplotlib_keywords():
    import matplotlib.pyplot as plt

    ax = catalan.draw(catalan.OrderedTree.parse("[[][]]"), alpha=0.4, zorder=5, markersize=3)
    try:
        nodes = ax.lines[-1]
        assert nodes.get_alpha() == 0.4 and nodes.get_zorder() == 5 and nodes.get_markersize() == 3
        assert ax.collections[0].get_alpha() == 0.4
    finally:
        plt.close(ax.figure)
    with pytest.raises(TypeError, match=r"unknown style option\(s\) colour"):
        catalan.draw(catalan.DyckPath(), colour="red")
    # A property of patches only: refused by the path's line, and no figure is left open.
    before = plt.get_fignums()
    with pytest.raises(TypeError, match="Line2D has no property among hatch"):
        catalan.draw(catalan.DyckPath.parse("10"), hatch="/")
    assert plt.get_fignums() == before


def test_importing_catalan_does_not_import_matplotlib():
    code = "import sys, catalan; catalan.DyckPath.parse('10').ascii_art(); print('matplotlib' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "False"
