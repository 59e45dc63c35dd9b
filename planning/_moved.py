"""Old module paths kept for one release: each is a module whose names warn and forward.

A module that moved keeps a small file at its old path whose module-level ``__getattr__``
(:pep:`562`) comes from :func:`moved`: reading a name there imports the new module, issues a
:class:`DeprecationWarning` naming the new path and the release that removes the old one, and
returns the new module's object (the same object, so ``isinstance`` and ``is`` checks hold).
Names the new module lacks raise :class:`AttributeError` without a warning, so ``hasattr`` and
the import system's probes see an ordinary module.
"""

from __future__ import annotations

import importlib
import warnings
from collections.abc import Callable
from typing import Any

__all__ = ["REMOVAL", "moved"]

#: The release that deletes the old module paths (docs/changelog.rst).
REMOVAL = "0.3.0"


def moved(old: str, new: str, removal: str = REMOVAL) -> Callable[[str], Any]:
    """The ``__getattr__`` of the old module ``old``, forwarding to ``new`` with a warning.

    Examples
    --------
    >>> import warnings
    >>> get = moved("planning.old_grid", "planning.maps.grid")
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     cls = get("GridMap")
    >>> from planning.maps.grid import GridMap
    >>> cls is GridMap, caught[0].category.__name__
    (True, 'DeprecationWarning')
    >>> print(caught[0].message)
    planning.old_grid is deprecated: import GridMap from planning.maps.grid (planning.old_grid is removed in 0.3.0)
    """

    def __getattr__(name: str) -> Any:
        if name.startswith("__") and name.endswith("__"):
            raise AttributeError(name)
        target = importlib.import_module(new)
        try:
            value = getattr(target, name)
        except AttributeError:
            msg = f"module {old!r} has no attribute {name!r} (it moved to {new})"
            raise AttributeError(msg) from None
        warnings.warn(f"{old} is deprecated: import {name} from {new} ({old} is removed in "
                      f"{removal})", DeprecationWarning, stacklevel=2)
        return value

    return __getattr__
