"""Routes: monotone legs joined at waypoints, string pulling and the route objective.

:mod:`planning.routes.legs` holds the legs, :mod:`planning.routes.route` the routes. Before the
folders, ``planning.routes`` was the module now at :mod:`planning.routes.route`: its names read
from here still work, with a :class:`DeprecationWarning`, until 0.3.0.
"""

from planning._moved import moved

__getattr__ = moved(__name__, "planning.routes.route")
