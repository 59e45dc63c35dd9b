"""Deprecated old path of :mod:`planning.routes.legs` (removed in 0.3.0); reading a name here warns."""

from planning._moved import moved

__getattr__ = moved(__name__, "planning.routes.legs")
