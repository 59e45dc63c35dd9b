"""
A turning route on a Moving AI map, leg by leg as ordered trees
===============================================================

Problem 0 of the Moving AI scenario file ``ost003d-random-1.scen`` (a map of the game Baldur's
Gate II; N. Sturtevant, "Benchmarks for Grid-Based Pathfinding", 2012) asks for a route that
turns around walls. :func:`planning.plan` with ``start=`` and ``goal=`` plans a route of legs
joined at waypoints with ``legs="auto"`` (:mod:`planning.routes.route`): each leg is a monotone lattice path of its own
rectangle, drawn by Parque's sampler and converted to an ordered tree by the cycle lemma
(:meth:`planning.routes.legs.Leg.to_tree`). Left: the route (waypoints in orange) and the 8-connected
optimum; right: the trees of the first legs.

The data lives outside the repository (``../shared/data/movingai``, or the folder named by
``CATALAN_MOVINGAI_DIR``); on a fresh clone this
example falls back to a generated map with the same kind of query.
"""

import os
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import catalan
import planning

try:
    ROOT = Path(__file__).resolve().parents[2]
except NameError:  # run interactively
    ROOT = Path.cwd()
DATA = Path(os.environ.get("CATALAN_MOVINGAI_DIR", ROOT / ".." / "shared" / "data" / "movingai"))

if (DATA / "ost003d.map").is_file():
    grid = planning.GridMap.from_movingai(DATA / "ost003d.map")
    problem = planning.read_scenarios(DATA / "ost003d-random-1.scen")[0]
    start, goal = problem.start, problem.goal  # converted from the file's top-left origin
else:
    blocked = np.zeros((60, 60), dtype=bool)  # two walls with gaps at opposite ends
    blocked[20, 5:] = blocked[40, :55] = True
    grid = planning.GridMap.from_array(blocked, name="two walls")
    start, goal = (50, 5), (50, 55)

res = planning.plan(grid, start=start, goal=goal, rng=0, legs="auto",
                    references=("grid", "any_angle"))
walk = planning.shortest_grid_path(grid, start=start, goal=goal)
print(f"{len(res.legs)} legs, length {res.length:.2f}; 8-connected optimum "
      f"{res.references['grid']:.2f}, any-angle {res.references['any_angle']:.2f}")

fig = plt.figure(figsize=(11, 6))
ax = fig.add_axes([0.02, 0.05, 0.5, 0.9])
planning.draw_map(grid, walk.path, ax=ax, alpha=0.8, color="tab:gray", linewidth=1.0,
                  start=start, goal=goal)
planning.draw_map(grid, res.path, ax=ax, alpha=1.0, color="tab:blue", linewidth=1.8,
                  start=start, goal=goal, title=f"{grid.name}: {len(res.legs)} legs, "
                  f"length {res.length:.1f} (grey: 8-connected, {walk.length:.1f})")
xs, ys = zip(*[leg.goal for leg in res.legs[:-1]], strict=True)
ax.plot(xs, ys, "o", color="tab:orange", markersize=4, zorder=4)
pad = 8
(x0, y0), (x1, y1) = np.min(res.nodes, axis=0), np.max(res.nodes, axis=0)
ax.set_xlim(x0 - pad, x1 + pad)
ax.set_ylim(y0 - pad, y1 + pad)

shown = res.legs[:4]
for i, leg in enumerate(shown):
    tree, shift = leg.to_tree()
    tax = fig.add_axes([0.56 + 0.22 * (i % 2), 0.52 - 0.46 * (i // 2), 0.2, 0.4])
    catalan.draw(tree, ax=tax)
    tax.set_title(f"leg {i + 1}: {leg.start} -> {leg.goal}\n{leg.b} edges, rotation {shift}",
                  fontsize=8)
plt.show()
