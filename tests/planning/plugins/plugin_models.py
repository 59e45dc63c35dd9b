"""The collision model and the encoding of the extending tutorial, as objects the tests add and remove.

They are the tutorial's own modules (docs/tutorials/strict_collision.py and halves_encoding.py,
each one module outside the package, registering its plug-in on import): loaded here from their
files, then unregistered, so that ``register()`` and ``unregister()`` can add and remove
``"strict"`` (a segment is free when both the staircase and the segment models call it free)
and ``"halves"`` (one alpha for each half of the columns) around each test.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import planning
from planning.lattice.collision import register_collision, unregister_collision
from planning.lattice.encodings import register_encoding, unregister_encoding

_TUTORIALS = Path(__file__).resolve().parents[3] / "docs" / "tutorials"


def _load(stem: str):
    spec = importlib.util.spec_from_file_location(f"_plugin_models_{stem}", _TUTORIALS / f"{stem}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # registers its plug-in
    return module


_strict = _load("strict_collision")
unregister_collision("strict")
_halves = _load("halves_encoding")
unregister_encoding("halves")

strict_extents = _strict.strict_extents
Halves = _halves.Halves
STRICT = _strict.STRICT
HALVES = _halves.HALVES


def register() -> None:
    register_collision(STRICT)
    register_encoding(HALVES)


def unregister() -> None:
    unregister_collision("strict")
    unregister_encoding("halves")


__all__ = ["HALVES", "STRICT", "Halves", "planning", "register", "strict_extents", "unregister"]
