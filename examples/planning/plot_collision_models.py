"""
The three collision models
==========================

One lattice path, the Lukasiewicz word ``t = (3, 0, 2, 1, 0, 1, 0, 0)`` of an ordered tree with 8
nodes, on an 8 x 8 map. Its nodes are :math:`P_x = (x, t_1 + \\dots + t_x)`; the shaded cells
are those a collision model checks:

* ``"node"``: only the cells of the nodes (the paper's Algorithm 1, which may cut corners);
* ``"staircase"``: the lattice path itself, up first: column ``x - 1`` from :math:`Y_{x-1}` to
  :math:`Y_x`, then the node;
* ``"segment"`` (the default): every cell whose closed unit square meets a straight segment
  :math:`P_{x-1} P_x`, what a robot following the polyline sweeps; a diagonal step also takes
  both side cells.

Cells are unit squares centred on integer coordinates, with ``y = 0`` at the bottom. The blocked
cell at (2, 4) is missed by the ``"node"`` model only; the one at (4, 5) touches the path's
corner and is caught by the ``"segment"`` model only.
"""

import matplotlib.pyplot as plt
import numpy as np

import planning
from planning.lattice.collision import swept_extents

t = np.array([3, 0, 2, 1, 0, 1, 0, 0])
heights = np.concatenate([[0], np.cumsum(t[:-1])])
nodes = np.column_stack([np.arange(8), heights])
blocked = np.zeros((8, 8), dtype=bool)
blocked[4, 2] = True  # (x, y) = (2, 4)
blocked[5, 4] = True  # (x, y) = (4, 5)
grid = planning.GridMap.from_array(blocked)


def occupied(model):
    """The cells a model checks, from planning.lattice.collision.swept_extents."""
    cells = {(0, 0)}
    rise = np.diff(heights)
    e0, e1 = swept_extents(rise, model)
    for x in range(1, 8):
        y0, y1 = heights[x - 1], heights[x]
        cells.update((x - 1, y) for y in range(y0, y0 + e0[x - 1] + 1))
        cells.update((x, y) for y in range(y1 - e1[x - 1], y1 + 1))
    return sorted(cells)


fig, axes = plt.subplots(1, 3, figsize=(13, 4.6))
for ax, model in zip(axes, planning.lattice.collision.COLLISIONS):
    cells = occupied(model)
    hits = [c for c in cells if not grid.is_free(*c)]
    planning.draw_map(grid, nodes, ax=ax, alpha=1.0, color="black", cells=cells,
                      title=f'"{model}": {len(cells)} cells, {len(hits)} blocked')
    for x, y in hits:
        ax.add_patch(plt.Rectangle((x - 0.5, y - 0.5), 1, 1, fill=False, edgecolor="red", lw=2.5))
    ax.plot(nodes[:, 0], nodes[:, 1], "o", color="black", markersize=4)
    ax.set_xticks(range(8))
    ax.set_yticks(range(8))
    ax.set_xticks(np.arange(-0.5, 8), minor=True)
    ax.set_yticks(np.arange(-0.5, 8), minor=True)
    ax.grid(which="minor", color="0.8", linewidth=0.5)
    ax.tick_params(which="minor", length=0)
fig.tight_layout()
plt.show()
