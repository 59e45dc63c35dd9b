"""The objective of many runs at once (old import path of :class:`planning.lattice.objective.BatchObjective`).

:class:`BatchObjective` holds ``K`` *slots* (one per (method, run) of a study task) and evaluates
them in one vectorised call; it is the engine of :class:`planning.PathObjective`, which is its
one-slot case. It lives in :mod:`planning.lattice.objective`; this module keeps the old import path.
"""

from __future__ import annotations

from planning.lattice.objective import BatchObjective

__all__ = ["BatchObjective"]
