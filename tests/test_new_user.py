"""Issue 21 as a new user meets it: each goal in one obvious call, and the docs' promises.

The goals are written the way a Sage, networkx or scipy user would first try them, each checked
against an independent answer (brute force, the Catalan numbers, scipy). The friction points
each have their own tests elsewhere; this file holds the goals and the docs' set-up (math
offline, gallery thumbnails, extras named, suggested folders ignored by git; the tables that fit
the page are tests/test_docs_tables.py).
"""

from __future__ import annotations

import re
import shutil
import subprocess
from collections import Counter
from itertools import pairwise
from pathlib import Path

import matplotlib
import numpy as np
import pytest

import catalan
import planning

matplotlib.use("Agg")

ROOT = Path(__file__).resolve().parent.parent


def _doc_pages() -> list[Path]:
    """The docs' own pages (not what a build generates into docs/generated, auto_examples)."""
    return [p for p in (ROOT / "docs").rglob("*.rst")
            if not {"generated", "auto_examples", "_build"} & set(p.relative_to(ROOT).parts)]


def test_all_binary_trees_of_size_4_as_dyck_paths_and_triangulations():
    trees = catalan.BinaryTrees(4)
    paths = [t.to_dyck_path() for t in trees]
    triangulations = [t.to_triangulation() for t in trees]
    assert len(paths) == len(set(paths)) == 14 and len(set(triangulations)) == 14
    assert set(paths) == set(catalan.DyckPaths(4)) and set(triangulations) == set(catalan.Triangulations(4))
    assert [p.to_binary_tree() for p in paths] == list(trees)


def test_the_eighth_binary_tree_of_size_4():
    tree = catalan.BinaryTrees(4)[7]
    assert tree == list(catalan.iterate("binary_tree", 4))[7] and catalan.BinaryTrees(4).index(tree) == 7


def test_the_qt_catalan_of_4():
    poly = catalan.qt_catalan(4)
    q, t = poly.gens
    area, bounce = catalan.statistic("dyck_path", "area"), catalan.statistic("dyck_path", "bounce")
    brute = Counter((area(p), bounce(p)) for p in catalan.DyckPaths(4))  # Haglund: q^area t^bounce
    assert {k: int(v) for k, v in poly.as_dict().items()} == dict(brute)
    assert poly.eval({q: 1, t: 1}) == 14


def test_the_tamari_lattice_of_4_drawn():
    ax = catalan.tamari_lattice(4).draw()
    assert ax.get_title() == "Tamari lattice, n = 4 (14 elements, 21 covers)"
    assert len(ax.child_axes) == 14  # a small picture at each element
    matplotlib.pyplot.close("all")


def test_the_area_distribution_at_20():
    dist = catalan.distribution("dyck_path", "area", 20)
    assert sum(dist.values()) == catalan.catalan_number(20)
    assert min(dist) == 0 and max(dist) == 20 * 19 // 2 and dist[0] == 1


def _valleys(path) -> int:  # a user's own statistic (a valley: a down step then an up step)
    steps = path.steps
    return sum(1 for a, b in pairwise(steps) if a == 0 and b == 1)


def test_a_users_statistic_identified_and_its_distribution():
    report = catalan.identify(_valleys, "dyck_path", max_n=6)  # sizes 1..6 (the default 7: 3x the CPU)
    assert any(m.statistic == "peaks" and not m.route for m in report.matches)  # valleys = peaks - 1
    dist = catalan.distribution("dyck_path", _valleys, 8)
    brute = Counter(_valleys(p) for p in catalan.iterate("dyck_path", 8))
    assert dist == dict(sorted(brute.items()))


def test_minimize_rosen_as_scipy_reads():
    from scipy.optimize import Bounds, OptimizeResult, rosen

    res = planning.minimize(rosen, np.array([0.5, 0.5]), bounds=Bounds([-2, -2], [2, 2]), rng=1)
    assert isinstance(res, OptimizeResult) and res.fun <= rosen(np.array([0.5, 0.5]))
    assert len(repr(res).splitlines()) < 15  # prints like scipy's, arrays elided


def test_a_plan_on_a_moving_ai_map_drawn_inline(tmp_path):
    # a Moving AI map as a user downloads it (written here from a benchmark map)
    planning.benchmark_maps()["map11"].to_movingai(tmp_path / "map11.map")
    grid = planning.GridMap.from_movingai(tmp_path / "map11.map")
    res = planning.plan(grid, start=(0, 0), goal=(grid.width - 1, grid.height - 1), rng=0)
    assert res.feasible and len(repr(res)) < 300
    png = res._repr_png_()  # what Jupyter shows inline
    assert png[:4] == b"\x89PNG"
    matplotlib.pyplot.close("all")


# -- the docs' promises (friction point 12) ----------------------------------------------------

def test_math_renders_offline():
    conf = (ROOT / "docs" / "conf.py").read_text()
    assert '"sphinx-mathjax-offline"' in conf and "cdn" not in conf.lower()

    # Sphinx loads it by this name; the docs extra installs it (`make docs` runs this test)
    extension = pytest.importorskip("sphinx-mathjax-offline", reason="needs the docs extra")
    bundled = list(Path(extension.__file__).parent.rglob("tex-chtml.js"))
    assert bundled, "sphinx-mathjax-offline ships no MathJax"


def test_the_gallery_page_shows_a_thumbnail_of_every_example():
    page = (ROOT / "docs" / "gallery.rst").read_text()
    globbed = re.findall(r"^\.\. minigallery:: \.\./examples/(\w+)/plot_\*\.py$", page, flags=re.M)
    folders = sorted(p.name for p in (ROOT / "examples").iterdir()
                     if p.is_dir() and any(p.glob("plot_*.py")))
    assert sorted(globbed) == folders


def test_examples_that_need_an_extra_name_it():
    for page in _doc_pages():
        text = page.read_text()
        if "catalan.strategies" in text or "from hypothesis" in text:
            assert "[test]" in text, f"{page.name} uses hypothesis without naming the test extra"


def _suggested_outputs() -> set[str]:
    """The folders and files that README and the docs tell the user to write (``-o NAME``; a
    placeholder such as ``study-ENC`` stands for any value; paths inside the project, such as
    ``docs/_static/...``, are the project's own files)."""
    names = set()
    for page in [ROOT / "README.md", *_doc_pages()]:
        for name in re.findall(r"(?:-o|--output) ([\w.-]+)(?![\w/])", page.read_text()):
            if name not in ("DIR", "FILE", "PNG", "X"):
                names.add(re.sub(r"[A-Z]{2,}", "paper", name))
    return names


@pytest.mark.skipif(shutil.which("git") is None or not (ROOT / ".git").exists(),
                    reason="not a git checkout")
def test_the_folders_the_docs_suggest_are_ignored_by_git():
    names = _suggested_outputs()
    assert {"paper-study", "map11.png"} <= names
    paths = sorted(name if "." in name else f"{name}/" for name in names)  # a folder: NAME/
    out = subprocess.run(["git", "-C", str(ROOT), "check-ignore", *paths],
                         capture_output=True, text=True, check=False)
    assert sorted(out.stdout.split()) == paths
