"""Every map, conversion and statistic refuses an object of another family (issue 23, item 1)."""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import typing
import warnings

import pytest

import catalan
from catalan.families import CatalanObject


def _family_functions() -> list[tuple[str, typing.Callable, tuple[type, ...]]]:
    """(qualified name, function, the family classes of its leading positional parameters)."""
    found = []
    names = ["catalan", *(m.name for m in pkgutil.walk_packages(catalan.__path__, "catalan."))]
    for mname in names:
        with warnings.catch_warnings():
            warnings.simplefilter("error", DeprecationWarning)
            try:
                mod = importlib.import_module(mname)
            except DeprecationWarning:  # an old path kept as a shim
                continue
        for name, func in vars(mod).items():
            if name.startswith("_") or not inspect.isfunction(func) or func.__module__ != mname:
                continue
            try:
                hints = typing.get_type_hints(inspect.unwrap(func))
            except NameError:  # an annotation imported only for type checkers
                hints = func.__annotations__
            classes = []
            for p in inspect.signature(func).parameters.values():
                a = hints.get(p.name)
                if not (p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
                        and inspect.isclass(a) and issubclass(a, CatalanObject)
                        and a is not CatalanObject):
                    break
                classes.append(a)
            if classes:
                found.append((f"{mname}.{name}", func, tuple(classes)))
    return found


#: Maps taking a base class several families share (checked there by isinstance of the base).
SHARED_BASE = {"catalan.bijections.patterns.permutation_to_dyck_path",
               "catalan.statistics.patterns.permutation_left_to_right_minima"}
FUNCTIONS = [f for f in _family_functions() if f[0] not in SHARED_BASE]
OBJECTS = {name: catalan.unrank(name, 3, 1) for name in catalan.FAMILIES}


def test_the_maps_and_statistics_are_found() -> None:
    assert len(FUNCTIONS) > 100


@pytest.mark.parametrize(("qualname", "func", "classes"), FUNCTIONS, ids=[f[0] for f in FUNCTIONS])
def test_another_familys_object_is_refused(qualname: str, func: typing.Callable,
                                           classes: tuple[type, ...]) -> None:
    right = [OBJECTS[next(k for k, v in catalan.FAMILIES.items() if v is c)] for c in classes]
    for obj in OBJECTS.values():
        for i, cls in enumerate(classes):
            if isinstance(obj, cls):
                continue
            args = [*right[:i], obj, *right[i + 1:]]
            with pytest.raises(catalan.WrongFamily, match=cls.__name__):
                func(*args)
    for junk in (None, "1100", 3, (1, 0)):
        with pytest.raises(catalan.WrongFamily):
            func(junk, *right[1:])


def test_issue_23_zeta_map_and_area_sequence_of_a_lattice_path() -> None:
    path = catalan.LatticePath("NNEE")
    with pytest.raises(catalan.WrongFamily, match="zeta_map takes a DyckPath"):
        catalan.zeta_map(path)
    with pytest.raises(catalan.WrongFamily, match="DyckPath"):
        catalan.dyck_path_to_area_sequence(path)
    assert isinstance(catalan.WrongFamily("x"), TypeError)
    dyck = catalan.convert(path, "dyck_path")
    assert catalan.dyck_path_to_area_sequence(dyck) == (0, 1)
