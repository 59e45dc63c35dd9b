"""Deprecated old path of :mod:`planning.lattice.frame`, :mod:`~planning.lattice.collision`,
:mod:`~planning.lattice.path_class` and :func:`planning.maps.grid.check_query` (removed in 0.3.0).
"""

from planning._moved import moved

__getattr__ = moved(__name__, ("planning.lattice.frame", "planning.lattice.collision",
                                 "planning.lattice.path_class", "planning.maps.grid"))
