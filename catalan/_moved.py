"""The old import paths of moved modules: each warns once, then *is* the module at its new path.

Used by the one-line shim modules left at the old paths (``catalan/ranking.py``, ...) for one
release; the changelog (``docs/changelog.rst``) lists each with the version that removes it.
"""

from __future__ import annotations

import importlib
import sys
import warnings
from types import FrameType, ModuleType

__all__ = ["REMOVAL", "deprecated_attribute", "moved_module"]

#: The release that removes the old paths and aliases deprecated in this one.
REMOVAL = "0.3.0"


def _stacklevel() -> int:
    """The stack level of the first frame that is not this module, a shim, importlib's machinery
    or a package's ``__getattr__``: the line that asked for the old path, which the warning names."""
    level, frame = 1, sys._getframe(1)
    while frame is not None and _internal(frame):
        frame = frame.f_back
        # warnings.warn itself skips importlib's bootstrap frames when it counts the levels
        if frame is not None and not _bootstrap(frame):
            level += 1
    return level


def _bootstrap(frame: FrameType) -> bool:
    name = frame.f_code.co_filename
    return "importlib" in name and "_bootstrap" in name


def _internal(frame: FrameType) -> bool:
    module = frame.f_globals.get("__name__") or ""
    return (frame.f_code.co_filename == __file__ or module in _SHIMS
            or frame.f_code.co_filename.startswith("<frozen importlib")
            or module == "importlib" or module.startswith("importlib.")
            or (frame.f_code.co_name == "__getattr__" and module.startswith("catalan")))


_SHIMS: set[str] = set()


def moved_module(old: str, new: str) -> ModuleType:
    """Warn that module ``old`` moved to ``new``; make ``old`` an alias of ``new`` in ``sys.modules``.

    Called by the shim module ``old`` while it is being imported: afterwards ``import old`` and
    ``from old import name`` give the objects of ``new`` themselves (same module object, so
    ``monkeypatch`` and ``isinstance`` behave as before).
    """
    _SHIMS.add(old)
    module = importlib.import_module(new)
    warnings.warn(f"{old} moved to {new}; import from {new} (or from the package) instead: "
                  f"the old path will be removed in catalan {REMOVAL}",
                  DeprecationWarning, stacklevel=_stacklevel())
    sys.modules[old] = module
    return module


def deprecated_attribute(owner: str, name: str, new: str, value: object) -> object:
    """Warn that ``owner.name`` is an old name of ``new``, and return ``value``."""
    warnings.warn(f"{owner}.{name} is deprecated; use {new} instead: the old name will be removed "
                  f"in catalan {REMOVAL}", DeprecationWarning, stacklevel=3)
    return value
