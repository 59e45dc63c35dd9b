"""The module paths that moved in 0.2.0 still import, for one release, with a warning naming the
new path and the removal version; they give the new module itself."""

import importlib
import sys

import pytest

import catalan
import catalan.bijections

MOVED = {
    "catalan.ranking": "catalan.orders.ranking",
    "catalan.gray": "catalan.orders.gray",
    "catalan.arrays": "catalan.orders.arrays",
    "catalan.sampling": "catalan.samplers.uniform",
    "catalan.biased_sampler": "catalan.samplers.biased",
    "catalan.paper_sampler": "catalan.samplers.biased",
    "catalan.drawing": "catalan.display.drawing",
    "catalan.latex": "catalan.display.latex",
    "catalan.ascii_art": "catalan.display.ascii_art",
    "catalan.layout": "catalan.display.layout",
    "catalan.registry": "catalan.facade",
    "catalan.bijections.maps": "catalan.bijections.self_maps",
    "catalan.bijections.automorphisms": "catalan.bijections.automorphism_registry",
}


def _forget(monkeypatch, old):
    monkeypatch.delitem(sys.modules, old, raising=False)
    parent, _, child = old.rpartition(".")
    if isinstance(vars(sys.modules[parent]).get(child), type(sys)):  # (hasattr would import it)
        monkeypatch.delattr(sys.modules[parent], child)


@pytest.mark.parametrize("old, new", sorted(MOVED.items()))
def test_the_old_path_warns_and_is_the_new_module(monkeypatch, old, new):
    _forget(monkeypatch, old)
    with pytest.warns(DeprecationWarning, match=rf"{old} moved to {new}.*removed in catalan 0\.3\.0") as record:
        module = importlib.import_module(old)
    assert module is importlib.import_module(new)
    assert record[0].filename == __file__  # the warning points at the importing line


@pytest.mark.parametrize("old", ["catalan.ranking", "catalan.drawing", "catalan.bijections.maps"])
def test_the_old_path_as_an_attribute_warns(monkeypatch, old):
    _forget(monkeypatch, old)
    parent, _, child = old.rpartition(".")
    with pytest.warns(DeprecationWarning, match=rf"moved to {MOVED[old]}"):
        module = getattr(sys.modules[parent], child)
    assert module is importlib.import_module(MOVED[old])


def test_importing_the_old_ascii_art_module_keeps_the_function(monkeypatch):
    _forget(monkeypatch, "catalan.ascii_art")
    with pytest.warns(DeprecationWarning, match="catalan.display.ascii_art"):
        import catalan.ascii_art
    assert callable(catalan.ascii_art) and catalan.ascii_art is sys.modules["catalan.display.ascii_art"].ascii_art


def test_names_from_the_old_path(monkeypatch):
    _forget(monkeypatch, "catalan.registry")
    with pytest.warns(DeprecationWarning, match="catalan.facade"):
        from catalan.registry import count
    assert count is catalan.count


def test_an_unknown_attribute_still_fails():
    with pytest.raises(AttributeError, match="no_such_module"):
        catalan.no_such_module  # noqa: B018
    with pytest.raises(AttributeError, match="no_such_module"):
        catalan.bijections.no_such_module  # noqa: B018
