"""
A path on a real map
====================

The street map ``Berlin_1_256`` of the Moving AI Lab benchmarks (N. Sturtevant, "Benchmarks for
Grid-Based Pathfinding", 2012; Open Data Commons Attribution License), read with
:meth:`planning.GridMap.from_movingai`. No path of the paper's diagonal family avoids its
buildings, but the ``"monotone"`` family (every up-right lattice path) has one: its exact optimum
(:func:`planning.optimal_path`, red) is compared with the 8-connected optimum
(:func:`planning.shortest_grid_path`, blue), which may also move down and left.

The data lives outside the repository (``../shared/data/movingai``); on a fresh clone this
example falls back to a generated map of city blocks.
"""

from itertools import pairwise
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import planning

try:
    ROOT = Path(__file__).resolve().parents[2]
except NameError:  # run interactively
    ROOT = Path.cwd()
MAP = ROOT / ".." / "shared" / "data" / "movingai" / "Berlin_1_256.map"

if MAP.is_file():
    grid = planning.GridMap.from_movingai(MAP)
else:
    # city blocks of random sizes between streets, with a few closed streets (fixed seed)
    rng = np.random.default_rng(3)
    blocked = np.zeros((128, 128), dtype=bool)
    edges = np.cumsum(rng.integers(6, 14, size=20))
    edges = edges[edges < 126]
    for x0, x1 in pairwise(edges):
        for y0, y1 in pairwise(edges):
            right, up = rng.random(2) < 0.3  # close the street to the right or above
            blocked[y0 + 2 : y1 + 2 * up, x0 + 2 : x1 + 2 * right] = True
    blocked[:3, :3] = blocked[-3:, -3:] = False
    grid = planning.GridMap.from_array(blocked, name="generated city blocks")

best = planning.optimal_path(grid, path_class="monotone", collision="segment")
grid_path = planning.shortest_grid_path(grid)
diagonal = planning.optimal_path(grid, path_class="diagonal", collision="segment")

fig, ax = plt.subplots(figsize=(7.5, 7.5))
planning.draw_map(grid, grid_path.path, ax=ax, alpha=0.9, color="tab:blue", linewidth=1.5)
planning.draw_map(grid, best, ax=ax, alpha=1.0, color="tab:red", linewidth=1.5,
                  title=f"{grid.name}: {grid.width} x {grid.height}")
ax.plot([], [], color="tab:red", label=f"monotone optimum, {best.length:.1f}")
ax.plot([], [], color="tab:blue", label=f"8-connected optimum, {grid_path.length:.1f}")
ax.legend(loc="lower right")
print(f"diagonal family: {diagonal.reason if not diagonal.feasible else diagonal.length}")
print(f"monotone family optimum: {best.length:.2f}; 8-connected: {grid_path.length:.2f}")
plt.show()
