"""Tests of planning.draw_map, rendered on the Agg backend."""

from __future__ import annotations

import io

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.image as mpimg
import matplotlib.pyplot as plt

from planning import GridMap, benchmark_maps, draw_map, optimal_path, sample_paths


@pytest.fixture(autouse=True)
def _close_figures():
    """Close the figures of each test (no accumulation warnings)."""
    yield
    plt.close("all")


def render(ax) -> np.ndarray:
    buffer = io.BytesIO()
    ax.figure.savefig(buffer, format="png", dpi=50)
    buffer.seek(0)
    return mpimg.imread(buffer)


def pixel_at(ax, image: np.ndarray, x: float, y: float) -> np.ndarray:
    """The RGB of the rendered image at data point (x, y)."""
    px, py = ax.transData.transform((x, y)) * 50 / ax.figure.dpi
    rows = image.shape[0]
    return image[round(rows - py), round(px), :3]


def segments(ax) -> list[np.ndarray]:
    return [np.asarray(s) for s in ax.collections[0].get_segments()]


def test_map_orientation_and_not_blank() -> None:
    grid = GridMap.from_text(
        """
        .....
        .....
        ...#.
        .....
        #....
        """.replace(" ", ""),
        start=(1, 0),
    )
    ax = draw_map(grid, endpoints=False)
    image = render(ax)
    assert image[..., :3].std() > 0.05
    # (0, 0) is blocked (bottom-left), (3, 2) blocked; (0, 4) and (4, 0) free
    assert pixel_at(ax, image, 0, 0).mean() < 0.4
    assert pixel_at(ax, image, 3, 2).mean() < 0.4
    assert pixel_at(ax, image, 0, 4).mean() > 0.9
    assert pixel_at(ax, image, 4, 0).mean() > 0.9


def test_paths_are_drawn_in_colour() -> None:
    grid = GridMap.from_array(np.zeros((20, 20)))
    path = np.array([(0, 0), (0, 19), (19, 19)])
    ax = draw_map(grid, path, color="red", alpha=1.0, linewidth=4, endpoints=False)
    image = render(ax)
    r, g, b = pixel_at(ax, image, 0, 10)
    assert r > 0.8 and g < 0.3 and b < 0.3
    assert pixel_at(ax, image, 12, 5).mean() > 0.95  # away from the path: white


def test_transparency_accumulates() -> None:
    grid = GridMap.from_array(np.zeros((10, 10)))
    one = [(0, 0), (5, 5), (9, 9)]
    ax1 = draw_map(grid, [one], alpha=0.2, color="black", linewidth=5, endpoints=False)
    ax2 = draw_map(grid, [one] * 5, alpha=0.2, color="black", linewidth=5, endpoints=False)
    light = pixel_at(ax1, render(ax1), 5, 5).mean()
    dark = pixel_at(ax2, render(ax2), 5, 5).mean()
    assert dark < light < 1.0
    assert ax1.collections[0].get_colors()[0][3] == pytest.approx(0.2)


@pytest.mark.parametrize(
    "paths, expected",
    [
        (None, []),
        ([], []),
        ([(0, 0), (2, 3), (4, 4)], [3]),
        (np.array([(0, 0), (2, 3), (4, 4)]), [3]),
        (np.zeros((4, 5, 2)), [5, 5, 5, 5]),
        ([[(0, 0), (4, 4)], [(0, 0), (1, 3), (2, 4), (4, 4)]], [2, 4]),
        ([np.array([(0, 0), (4, 4)]), np.array([(0, 0), (0, 4), (4, 4)])], [2, 3]),
        (np.array([[(0, 0), (1, 2), (-1, -1)], [(0, 0), (1, 1), (2, 2)]]), [2, 3]),
    ],
)
def test_accepted_path_inputs(paths: object, expected: list[int]) -> None:
    grid = GridMap.from_array(np.zeros((5, 5)))
    ax = draw_map(grid, paths)
    assert [len(s) for s in segments(ax)] == expected


def test_path_result_like_objects() -> None:
    class Result:
        polyline = ((0, 0), (1, 4), (4, 4))

    grid = GridMap.from_array(np.zeros((5, 5)))
    assert [len(s) for s in segments(draw_map(grid, Result()))] == [3]
    assert [len(s) for s in segments(draw_map(grid, [Result(), Result()]))] == [3, 3]


def test_sample_batch() -> None:
    grid = benchmark_maps()["map01"]
    batch = sample_paths(grid, [0.1, 5.0], size=2, rng=0)
    assert batch.feasible.tolist() == [True, False]
    ax = draw_map(grid, batch)
    lines = segments(ax)
    assert len(lines) == 2
    for line, feasible in zip(lines, batch.feasible, strict=True):
        assert tuple(line[0]) == (0, 0)
        if feasible:
            assert tuple(line[-1]) == (49, 49)
            assert np.all(np.diff(line, axis=0) >= 0)


def test_optimal_path_result() -> None:
    grid = benchmark_maps()["map12"]
    best = optimal_path(grid)
    [line] = segments(draw_map(grid, best))
    assert [tuple(p) for p in line] == [tuple(map(float, p)) for p in best.polyline]
    blocked = GridMap.from_text("..\n#.\n..")
    none = optimal_path(blocked, side="below")
    assert not none.feasible
    assert segments(draw_map(blocked, none)) == []


def test_cells_title_axes() -> None:
    grid = GridMap.from_array(np.zeros((4, 6)), name="named")
    _, ax = plt.subplots()
    out = draw_map(grid, ax=ax, cells=[(1, 1), (2, 1)], title="custom")
    assert out is ax
    assert len(ax.patches) == 2
    assert ax.get_title() == "custom"
    assert draw_map(grid).get_title() == "named"
    assert [float(v) for v in ax.get_xlim()] == [-0.5, 5.5]
    assert [float(v) for v in ax.get_ylim()] == [-0.5, 3.5]


@pytest.mark.parametrize("bad", [np.zeros((3, 3)), np.zeros((2, 3, 3)), [[(0, 0, 0), (1, 1, 1)]]])
def test_bad_path_shapes(bad: object) -> None:
    grid = GridMap.from_array(np.zeros((5, 5)))
    with pytest.raises(ValueError, match=r"shape \(N, 2\)"):
        draw_map(grid, bad)


def test_matplotlib_not_imported_by_planning() -> None:
    import subprocess
    import sys

    code = "import sys; from planning import *; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"
