"""A collision model of one's own: a segment is free when both the staircase and the segment
models call it free (the whole rise in the column it leaves, half of it in the one it enters).
"""

import numpy as np

from planning.lattice.collision import CollisionModel, register_collision


def strict_extents(rise: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows checked above the node left (``e0``) and below the node reached (``e1``)."""
    return rise.copy(), (rise + 1) // 2


STRICT = register_collision(CollisionModel(
    "strict", strict_extents, final_climb=True,
    description="free under both the staircase and the segment model"))
