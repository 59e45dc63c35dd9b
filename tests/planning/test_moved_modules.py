"""The old module paths of the folder move warn, name the new path, and give the same objects."""

from __future__ import annotations

import importlib
import warnings

import pytest

MOVED = {
    "planning.grid": "planning.maps.grid",
    "planning.mapio": "planning.maps.files",
    "planning.benchmarks": "planning.maps.paper",
    "planning.drawing": "planning.maps.drawing",
    "planning.astar": "planning.search.grid_paths",
    "planning.sight": "planning.search.sight",
    "planning.anyangle": "planning.search.anyangle",
    "planning.geometry": ("planning.lattice.frame", "planning.lattice.collision",
                          "planning.lattice.path_class"),
    "planning.paths": "planning.lattice.sampler",
    "planning.encodings": "planning.lattice.encodings",
    "planning.exact": "planning.lattice.exact",
    "planning.objective": "planning.lattice.objective",
    "planning.legs": "planning.routes.legs",
    "planning.routes": "planning.routes.route",
    "planning.study.evaluate": "planning.lattice.objective",
    "planning.study.errors": "planning.errors",
    "planning.optimizers.errors": "planning.errors",
}


def _public(module_name: str) -> list[str]:
    module = importlib.import_module(module_name)
    return list(getattr(module, "__all__", [n for n in vars(module) if not n.startswith("_")]))


@pytest.mark.parametrize("old, new", sorted(MOVED.items()))
def test_old_path_warns_and_forwards(old: str, new: str | tuple[str, ...]) -> None:
    shim = importlib.import_module(old)  # importing alone does not warn
    for part in (new,) if isinstance(new, str) else new:
        _check_forwarded(shim, old, part)


def test_old_geometry_keeps_its_query_check_and_families() -> None:
    import planning.geometry as old
    from planning.lattice.path_class import PATH_CLASSES
    from planning.maps.grid import check_query
    with pytest.warns(DeprecationWarning, match="planning.maps.grid"):
        assert old.check_query is check_query
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert old.FAMILIES is PATH_CLASSES
    assert {w.category for w in caught} == {DeprecationWarning}
    assert any("FAMILIES is deprecated" in str(w.message) for w in caught)


def _check_forwarded(shim, old: str, new: str) -> None:
    names = _public(new)
    assert names, new
    for name in names:
        with pytest.warns(DeprecationWarning, match=rf"{old} is deprecated: import {name} "
                          rf"from {new} \({old} is removed in 0\.3\.0\)"):
            value = getattr(shim, name)
        assert value is getattr(importlib.import_module(new), name)


def test_from_import_warns_at_the_callers_line() -> None:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        from planning.geometry import Frame  # noqa: F401
    assert [w.filename for w in caught] == [__file__]


@pytest.mark.parametrize("old", sorted(MOVED))
def test_unknown_and_dunder_names_raise_attribute_error_without_warning(old: str) -> None:
    shim = importlib.import_module(old)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert not hasattr(shim, "no_such_name")
        assert not hasattr(shim, "__test__")
