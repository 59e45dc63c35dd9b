"""
Coordinates, sides and families
===============================

The conventions of :mod:`planning`: cell ``(x, y)`` is the unit square centred on the integer
point ``(x, y)``, ``y = 0`` is the bottom row (``blocked[y, x]``), the start is bottom-left and
the goal top-right. Left: paths of the paper's family above the diagonal (small alpha gives
L-shaped paths, large alpha hugs the diagonal) and, with ``side="below"``, the mirrored family
below it. Right: the ``"monotone"`` family, all monotone lattice paths (a Lukasiewicz word plus
a rotation, by the cycle lemma), drawn with the same alphas.
"""

import matplotlib.pyplot as plt
import numpy as np

import planning

grid = planning.GridMap.from_array(np.zeros((30, 30), dtype=bool), name="30 x 30, empty")
rng = np.random.default_rng(7)
colors = {0.1: "tab:orange", 1.2: "tab:green", 6.0: "tab:purple"}

fig, axes = plt.subplots(1, 2, figsize=(11, 5.4))
for ax, family in zip(axes, ["diagonal", "monotone"]):
    planning.draw_map(grid, ax=ax, title=f'path_class="{family}"')
    for alpha, color in colors.items():
        for side in ("above", "below"):
            batch = planning.sample_paths(grid, alpha, size=15, rng=rng, side=side, path_class=family)
            planning.draw_map(grid, batch, ax=ax, alpha=0.35, color=color, title=ax.get_title())
        ax.plot([], [], color=color, label=f"alpha = {alpha}")
    ax.plot([0, 29], [0, 29], ":", color="0.4", lw=1)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_xlabel("x (column)")
    ax.set_ylabel("y (row)")
fig.tight_layout()
plt.show()
