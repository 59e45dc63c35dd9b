"""The entry-point groups planning.optimizers, planning.collisions and planning.encodings.

As tests/catalan/test_plugins.py does for ``catalan.families``: a temporary distribution (a
``dist-info`` folder with ``METADATA`` and ``entry_points.txt`` next to the plug-in's module)
is put on ``sys.path``, exactly what pip installs, and found by :mod:`importlib.metadata`.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import planning
from catalan.plugins import PluginWarning, Registry
from planning.optimizers import OPTIMIZERS, InvalidOption, UnknownMethod, get_optimizer

PLUGIN = "planning_local_plugin"
#: The plug-in's module is the extending tutorial's optimizer, as it would be shipped (its
#: decorator registers it on import; the entry point then finds it registered).
BODY = (Path(__file__).resolve().parents[3] / "docs" / "tutorials" / "local_search.py").read_text()


def _install(root: Path, body: str = BODY, entry: str = f"local = {PLUGIN}:LocalSearch") -> None:
    """A distribution with one ``planning.optimizers`` entry point, as pip would install it."""
    (root / f"{PLUGIN}.py").write_text(body)
    info = root / f"{PLUGIN}-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {PLUGIN}\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[planning.optimizers]\n{entry}\n")


@pytest.fixture
def forget_plugin():
    yield
    for name in ("local", "other"):
        if name in OPTIMIZERS.entries:
            planning.unregister_optimizer(name)
    sys.modules.pop(PLUGIN, None)


def test_the_optimizer_registry_is_the_shared_helper() -> None:
    assert isinstance(OPTIMIZERS, Registry) and OPTIMIZERS.group == "planning.optimizers"
    assert all(OPTIMIZERS.is_builtin(name) for name in list(OPTIMIZERS)[:10])


def test_an_installed_optimizer_loads_on_a_miss(tmp_path, monkeypatch, forget_plugin) -> None:
    _install(tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    OPTIMIZERS.enable_entry_points()  # as after a fresh import of planning
    cls = get_optimizer("local")  # a miss: the plug-ins load
    assert cls.__name__ == "LocalSearch" and cls.__module__ == PLUGIN
    assert list(OPTIMIZERS)[-1] == "local" and "local" in planning.PRESETS["paper"]
    grid = planning.benchmark_maps()["map01"]
    res = planning.plan(grid, method="local", budget=60, rng=0)
    assert (res.method, res.nfev) == ("local", 60)
    study = planning.Study(maps=["map01"], methods=["local"], runs=1, budget=30).run()
    assert study.cell("map01", "local", 0).nfev == 30
    with pytest.raises(UnknownMethod, match="local"):
        get_optimizer("no-such-method")  # the choices list the plug-in
    assert OPTIMIZERS.load_entry_points() == []  # loaded once
    with pytest.raises(InvalidOption, match="built-in"):
        planning.unregister_optimizer("sade")


def test_a_broken_optimizer_plugin_warns_and_the_rest_load(tmp_path, monkeypatch,
                                                           forget_plugin) -> None:
    _install(tmp_path, body="raise ImportError('missing dependency xyz')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.warns(PluginWarning, match="local.*failed to load.*missing dependency xyz"):
        assert OPTIMIZERS.load_entry_points() == []
    assert "local" not in OPTIMIZERS.entries and len(OPTIMIZERS) == 10


def test_an_optimizer_plugin_whose_name_disagrees_is_refused(tmp_path, monkeypatch,
                                                             forget_plugin) -> None:
    _install(tmp_path, body=BODY.replace("@planning.register_optimizer", ""),
             entry=f"other = {PLUGIN}:LocalSearch")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.warns(PluginWarning, match="optimizer name is 'local'; the two must agree"):
        OPTIMIZERS.load_entry_points()
    assert "other" not in OPTIMIZERS.entries and "local" not in OPTIMIZERS.entries


@pytest.mark.slow
def test_the_command_line_lists_and_runs_an_installed_optimizer(tmp_path) -> None:
    _install(tmp_path)
    env = {**os.environ, "MPLBACKEND": "Agg",
           "PYTHONPATH": os.pathsep.join([str(tmp_path), *sys.path])}
    cli = [sys.executable, "-m", "planning.cli"]

    def run(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run([*cli, *args], capture_output=True, text=True, env=env,
                              check=False, cwd=tmp_path)

    done = run("methods")
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1].split()[:2] == ["local", "Each"]
    done = run("solve", "map01", "--legs", "1", "--method", "local", "--budget", "30")
    assert done.returncode in (0, 1), done.stderr  # ran (1: no feasible path in 30 evaluations)
    assert "local" in done.stdout
    done = run("solve", "map01", "--legs", "1", "--method", "nope")
    assert done.returncode == 2 and "local" in done.stderr  # the choices name the plug-in
    _install_models(tmp_path)
    done = run("solve", "--help")  # one process for the three groups' choices
    assert done.returncode == 0, done.stderr
    # each option's help lists the choices (the usage line names a metavar)
    assert "local" in done.stdout.split("--method METHOD")[-1][:400]
    assert "wide" in done.stdout.split("--collision MODEL")[-1][:400]
    assert "alpha2" in done.stdout.split("--encoding ENCODING")[-1][:400]


MODELS_BODY = textwrap.dedent('''
    from planning.lattice.collision import CollisionModel
    from planning.lattice.encodings import Encoding

    WIDE = CollisionModel("wide", lambda h: ((h + 1) // 2 + 1, (h + 1) // 2 + 1))
    ALPHA2 = Encoding("alpha2", 1, "alpha")
    ''')


def _install_models(root: Path) -> None:
    """A distribution with a collision model and an encoding (and a misnamed entry point)."""
    (root / f"{PLUGIN}_models.py").write_text(MODELS_BODY)
    info = root / f"{PLUGIN}_models-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {PLUGIN}_models\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(
        f"[planning.collisions]\nwide = {PLUGIN}_models:WIDE\n\n"
        f"[planning.encodings]\nalpha2 = {PLUGIN}_models:ALPHA2\nmisnamed = {PLUGIN}_models:ALPHA2\n")


def test_installed_collision_models_and_encodings_load_too(tmp_path, monkeypatch) -> None:
    from planning.lattice.collision import COLLISIONS, unregister_collision
    from planning.lattice.encodings import ENCODINGS, unregister_encoding

    _install_models(tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    assert isinstance(COLLISIONS, Registry) and isinstance(ENCODINGS, Registry)
    COLLISIONS.enable_entry_points()
    ENCODINGS.enable_entry_points()
    try:
        assert planning.PathSpec(collision="wide").collision == "wide"  # a miss loads them
        with pytest.warns(PluginWarning, match="encoding name is 'alpha2'; the two must agree"):
            assert planning.PathSpec(encoding="alpha2").dim == 1
        assert list(COLLISIONS)[-1] == "wide" and "misnamed" not in ENCODINGS
        res = planning.plan(planning.benchmark_maps()["map01"], collision="wide",
                            encoding="alpha2", method="pso", budget=30, rng=0)
        assert res.nfev == 30
    finally:
        for registry, drop in ((COLLISIONS, unregister_collision), (ENCODINGS, unregister_encoding)):
            for name in ("wide", "alpha2"):
                if name in registry.entries:
                    drop(name)
        sys.modules.pop(f"{PLUGIN}_models", None)
