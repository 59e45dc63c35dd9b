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
from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["REMOVAL", "moved"]

_MISSING = object()

#: The release that deletes the old module paths (docs/changelog.rst).
REMOVAL = "0.3.0"


def moved(old: str, new: str | Sequence[str], removal: str = REMOVAL) -> Callable[[str], Any]:
    """The ``__getattr__`` of the old module ``old``, forwarding to ``new`` with a warning.

    ``new`` is a module name, or several (a module split in parts): the first that has the name
    gives it.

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

    targets = (new,) if isinstance(new, str) else tuple(new)

    def __getattr__(name: str) -> Any:
        if name.startswith("__") and name.endswith("__"):
            raise AttributeError(name)
        modules = [(where, vars(importlib.import_module(where))) for where in targets]
        public = [(w, d) for w, d in modules if name in d.get("__all__", ())]
        for where, names in public + [(w, d) for w, d in modules if name in d]:
            warnings.warn(f"{old} is deprecated: import {name} from {where} ({old} is "
                          f"removed in {removal})", DeprecationWarning, stacklevel=2)
            return names[name]
        for where in targets:  # a name the new module itself provides lazily (and warns about)
            value = getattr(importlib.import_module(where), name, _MISSING)
            if value is not _MISSING:
                warnings.warn(f"{old} is deprecated: import from {where} ({old} is removed in "
                              f"{removal})", DeprecationWarning, stacklevel=2)
                return value
        msg = f"module {old!r} has no attribute {name!r} (it moved to {', '.join(targets)})"
        raise AttributeError(msg)

    return __getattr__
