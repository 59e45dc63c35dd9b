"""The registry helper behind every registry, and plug-ins installed as entry points.

The entry points are tested with a real (temporary) distribution: a ``dist-info`` folder with
``METADATA`` and ``entry_points.txt`` next to the plug-in's module, put on ``sys.path``, exactly
what ``pip install`` leaves in ``site-packages``.
"""

import os
import subprocess
import sys
import textwrap

import pytest

import catalan
from catalan.plugins import PluginWarning, Registry

PLUGIN = "catalan_test_plugin"


class UnknownThing(ValueError):
    pass


def test_register_lookup_unregister():
    things = Registry("thing", unknown=UnknownThing)
    things.register("a", 1)
    things.freeze_builtins()
    assert things.register("b", 2) == 2
    assert things.register("b", 2) == 2  # the same object again: a no-op
    with pytest.raises(ValueError, match="the thing name 'b' is already registered"):
        things.register("b", 3)
    with pytest.raises(ValueError, match="non-empty string"):
        things.register("", 3)
    assert list(things) == ["a", "b"] and len(things) == 2 and things["b"] == 2
    with pytest.raises(TypeError):
        things["c"] = 3  # read-only
    with pytest.raises(UnknownThing, match=r"^unknown thing 'c'; choose one of a, b$"):
        things.lookup("c")
    with pytest.raises(UnknownThing, match=r"unknown thing \['c'\]"):
        things.lookup(["c"])  # not even a name
    with pytest.raises(ValueError, match="'a' is a built-in thing"):
        things.unregister("a")
    things.add_unregister_guard(lambda name: "b is in use" if name == "b" else None)
    with pytest.raises(ValueError, match="b is in use"):
        things.unregister("b")
    with pytest.raises(UnknownThing):
        things.unregister("zzz")
    assert things.is_builtin("a") and not things.is_builtin("b")


def test_every_registry_is_one():
    for table in (catalan.FAMILIES, catalan.BIJECTIONS, catalan.AUTOMORPHISMS, catalan.LATTICES,
                  *catalan.STATISTICS.values()):
        assert isinstance(table, Registry)


def test_register_and_unregister_a_statistic():
    stat = catalan.register_statistic("dyck_path", "test_first_run",
                                      lambda p: p.steps.index(0), "up steps before the first down")
    try:
        assert catalan.statistic("dyck_path", "test_first_run") is stat
        assert catalan.distribution("dyck_path", "test_first_run", 3) == {1: 2, 2: 2, 3: 1}
        with pytest.raises(ValueError, match="already has a statistic"):
            catalan.register_statistic("dyck_path", "test_first_run", len, "x")
    finally:
        assert catalan.unregister_statistic("dyck_path", "test_first_run") is stat
    with pytest.raises(catalan.UnknownStatistic, match="no statistic 'test_first_run'; choose one of"):
        catalan.statistic("dyck_path", "test_first_run")
    with pytest.raises(ValueError, match="'peaks' is a built-in statistic of dyck_path"):
        catalan.unregister_statistic("dyck_path", "peaks")


def test_a_family_with_statistics_cannot_be_unregistered():
    class Solo(catalan.DyckPath):
        __slots__ = ()
        family = "test_solo"

    catalan.register_family(Solo)
    try:
        catalan.register_statistic(Solo, "test_size", lambda w: w.size, "the size")
        with pytest.raises(ValueError, match=r"'test_solo' still has the statistic.*test_size"):
            catalan.unregister_family(Solo)
        catalan.unregister_statistic(Solo, "test_size")
        assert "test_solo" not in catalan.STATISTICS
        with pytest.raises(catalan.UnknownStatistic, match="test_solo has no statistic 'x'"):
            catalan.statistic(Solo, "x")
        assert "test_solo" not in catalan.STATISTICS  # a lookup adds no empty table
    finally:
        assert catalan.unregister_family(Solo) is Solo


def _install(root, body=None, entry=f"plugin_path = {PLUGIN}:PluginPath"):
    """A distribution with one ``catalan.families`` entry point, as pip would install it."""
    (root / f"{PLUGIN}.py").write_text(body or textwrap.dedent("""
        import catalan

        class PluginPath(catalan.DyckPath):
            '''Dyck paths under another name: a family from outside the package.'''
            __slots__ = ()
            family = "plugin_path"
        """))
    info = root / f"{PLUGIN}-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {PLUGIN}\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[catalan.families]\n{entry}\n")


@pytest.fixture
def forget_plugin():
    yield
    if "plugin_path" in catalan.FAMILIES.entries:
        catalan.unregister_family("plugin_path")
    sys.modules.pop(PLUGIN, None)


def test_an_installed_family_plugin_loads_on_a_miss(tmp_path, monkeypatch, forget_plugin):
    _install(tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    catalan.FAMILIES.enable_entry_points()  # as after a fresh import of catalan
    cls = catalan.family_class("plugin_path")  # a miss: the plug-ins load
    assert cls.__name__ == "PluginPath" and cls.__module__ == PLUGIN
    assert "plugin_path" in catalan.FAMILIES
    assert catalan.count("plugin_path", 4) == 14
    with pytest.raises(catalan.UnknownFamily, match="plugin_path"):
        catalan.family_class("no_such_family")  # the choices list the plug-in
    assert catalan.FAMILIES.load_entry_points() == []  # loaded once


def test_a_broken_plugin_warns_and_the_rest_load(tmp_path, monkeypatch, forget_plugin):
    _install(tmp_path, body="raise ImportError('missing dependency xyz')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.warns(PluginWarning, match="plugin_path.*failed to load.*missing dependency xyz"):
        assert catalan.FAMILIES.load_entry_points() == []
    assert "plugin_path" not in catalan.FAMILIES.entries


def test_a_plugin_whose_name_disagrees_is_refused(tmp_path, monkeypatch, forget_plugin):
    _install(tmp_path, entry=f"other_name = {PLUGIN}:PluginPath")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.warns(PluginWarning, match="family name is 'plugin_path'; the two must agree"):
        catalan.FAMILIES.load_entry_points()
    assert "other_name" not in catalan.FAMILIES.entries


@pytest.mark.slow
def test_the_command_line_sees_an_installed_plugin(tmp_path):
    _install(tmp_path)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), *sys.path])}
    cli = [sys.executable, "-m", "catalan.cli"]
    done = subprocess.run([*cli, "count", "plugin_path", "5"], capture_output=True, text=True,
                          env=env, check=False)
    assert (done.returncode, done.stdout.strip()) == (0, "42"), done.stderr
    done = subprocess.run([*cli, "count", "nope", "5"], capture_output=True, text=True, env=env,
                          check=False)
    assert done.returncode == 2 and "plugin_path" in done.stderr
