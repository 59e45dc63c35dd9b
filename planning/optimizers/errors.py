"""Deprecated old path of the optimizer errors, now in :mod:`planning.errors` (removed in 0.3.0)."""

from planning._moved import moved

__getattr__ = moved(__name__, "planning.errors")
