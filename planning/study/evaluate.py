"""Deprecated old path of :class:`planning.lattice.objective.BatchObjective` (removed in 0.3.0)."""

from planning._moved import moved

__getattr__ = moved(__name__, "planning.lattice.objective")
