"""The study of the paper: every (map, method, run) cell, stored, resumable, on any backend.

:class:`Study` holds a validated configuration (maps, methods, runs, budget, seed, objective
and optimizer options); :meth:`Study.run` computes the missing cells (:mod:`.runner`) on the
chosen backend (:mod:`.executors`), appends each finished group to the output folder
(:mod:`.store`) and returns a :class:`StudyResult`. The seeding (:mod:`.seeding`) makes every
cell a function of the configuration and its own names only.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path, PurePath
from types import MappingProxyType
from typing import Any

import numpy as np

from catalan import __version__
from planning._checks import brief_repr, check_choice, check_count
from planning.errors import (
    ConfigMismatch,
    InvalidBounds,
    OptimizerError,
    PathOptionError,
    ScenarioError,
    StoreError,
    StoreWarning,
    StudyError,
    StudyTypeError,
)
from planning.lattice.sampler import PathResult, cached_frame
from planning.lattice.spec import PathSpec
from planning.maps.files import check_scenario_sizes, read_scenarios
from planning.maps.grid import GridMap
from planning.maps.paper import benchmark_maps
from planning.optimizers import BASELINES, OPTIMIZERS, PRESETS, Optimizer, get_optimizer
from planning.planner import ALPHA_BOUNDS, check_alpha_bounds
from planning.study import store
from planning.study.executors import check_main_guard, run_tasks
from planning.study.lock import folder_lock
from planning.study.records import check_record
from planning.study.runner import expand_history, run_task

__all__ = ["CellResult", "Study", "StudyResult", "load_study", "scenario_tasks"]

_NAME = re.compile(r"^[A-Za-z0-9_.-]+$")

#: Where a resume moves the damaged or foreign lines of ``cells.jsonl`` (one JSON object each:
#: the line number, the reason and the original text).
REJECTED = "cells.rejected.jsonl"


def _map_digest(grid: GridMap) -> str:
    h = hashlib.sha256()
    h.update(repr((grid.shape, grid.start, grid.goal)).encode())
    h.update(np.packbits(grid.blocked).tobytes())
    return h.hexdigest()[:16]


def _positive(name: str, value: Any, minimum: int = 1) -> int:
    return check_count(name, value, minimum, StudyError)


def _choice(name: str, value: Any, choices: Sequence[str]) -> str:
    return check_choice(name, value, choices, StudyError)


def scenario_tasks(path: str | PurePath) -> list[tuple[str, GridMap]]:
    """The tasks of a Moving AI ``.scen`` file: one ``(name, map)`` per problem, in file order.

    Each map is the scenario's ``.map`` file (looked up next to the ``.scen`` file) with the
    problem's start and goal as its default query; names are ``<scen stem>-<k>`` with ``k``
    the problem's index from 0 (four digits).

    Raises
    ------
    StudyError
        If the map file is missing or its size differs from the one the problem states.

    Examples
    --------
    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> GridMap.from_text("...\\n...").to_movingai(folder / "m.map")
    >>> _ = (folder / "q.scen").write_text("version 1\\n0\\tm.map\\t3\\t2\\t0\\t1\\t2\\t0\\t2\\n")
    >>> [(name, grid.start, grid.goal) for name, grid in scenario_tasks(folder / "q.scen")]
    [('q-0000', (0, 0), (2, 1))]
    """
    path = Path(path)
    try:
        problems = read_scenarios(path)
    except OSError as exc:
        msg = f"cannot read the scenario file {str(path)!r}: {exc.strerror or exc}"
        raise StudyError(msg) from None
    loaded: dict[str, GridMap] = {}
    for k, problem in enumerate(problems):
        if problem.map in loaded:
            continue
        file = path.parent / problem.map
        if not file.is_file():
            msg = f"{path}: problem {k} names the map {problem.map!r}, not found at {file}"
            raise StudyError(msg)
        grid = loaded[problem.map] = GridMap.from_movingai(file)
        try:  # problems numbered within their map (a file usually names one map)
            check_scenario_sizes([p for p in problems if p.map == problem.map], grid.width,
                                 grid.height, source=str(path), map_name=problem.map)
        except ScenarioError as exc:
            raise StudyError(str(exc)) from None
    out = []
    for k, problem in enumerate(problems):
        grid = loaded[problem.map]
        name = f"{path.stem}-{k:04d}"
        out.append((name, GridMap(grid.blocked, problem.start, problem.goal, name)))
    return out


#: The options of :class:`~planning.PathSpec` a study takes (each map gives its own query).
STUDY_OPTIONS = ("side", "path_class", "collision", "encoding", "penalty", "offset", "random",
                 "n_samples")


def _study_spec(spec: Any, options: Mapping[str, Any]) -> PathSpec:
    """The study's :class:`PathSpec` from ``spec`` and the keyword options, or a StudyError."""
    try:
        spec = PathSpec.for_call("Study", spec, options, STUDY_OPTIONS)
        spec.check_applies(STUDY_OPTIONS, "a study (each map gives its own start and goal)")
    except PathOptionError as exc:
        raise StudyError(str(exc)) from None
    return spec


def _resolve_methods(methods: list[Any]) -> dict[str, type[Optimizer]]:
    """Method names and classes -> ``{name: class}`` in order (names unique, classes named)."""
    if not methods:
        msg = "methods must be a non-empty list of method names or optimizer classes"
        raise StudyError(msg)
    classes: dict[str, type[Optimizer]] = {}
    for m in methods:
        if isinstance(m, type) and issubclass(m, Optimizer):
            try:
                get_optimizer(m)  # refuses an abstract class
            except OptimizerError as exc:
                raise StudyError(str(exc)) from None
            name = m.name
            if not isinstance(name, str) or not _NAME.match(name):
                msg = f"optimizer class {m.__name__} needs a 'name' of letters, digits, '_', '.' or '-'"
                raise StudyError(msg)
            if OPTIMIZERS.get(name, m) is not m:
                msg = (f"optimizer class {m.__name__} is named {name!r}, the name of the "
                       f"registered {OPTIMIZERS[name].__name__}; give it another name")
                raise StudyError(msg)
        else:
            name = _choice("method", m, (*OPTIMIZERS, *BASELINES))
            m = get_optimizer(name)
        if name in classes:
            msg = f"methods must be unique; {name!r} appears twice"
            raise StudyError(msg)
        classes[name] = m
    return classes


def _check_options(options: Any) -> dict[str, dict[str, Any]]:
    """``options`` as ``{method name: {option: value}}``, refusing anything else with a StudyError."""
    if options is None:
        return {}
    if not isinstance(options, Mapping):
        msg = (f"options must be a mapping of method name to a mapping of options, e.g. "
               f"{{'pso': {{'omega': 0.5}}}}; got {brief_repr(options)} of type "
               f"{type(options).__name__}")
        raise StudyError(msg)
    out = {}
    for method, values in options.items():
        if not isinstance(method, str) or not isinstance(values, Mapping):
            msg = (f"options[{brief_repr(method)}] must map a method name to a mapping of "
                   f"options; got {brief_repr(values)} of type {type(values).__name__}")
            raise StudyError(msg)
        out[method] = dict(values)
    return out


def _resolve_maps(maps: Any) -> dict[str, GridMap]:
    bench = benchmark_maps()
    if maps is None:
        return dict(bench)
    items: list[tuple[str, GridMap]] = []
    if isinstance(maps, Mapping):
        items = [(str(k), v) for k, v in maps.items()]
    else:
        if isinstance(maps, (str, GridMap, PurePath)):
            maps = [maps]
        if not isinstance(maps, (list, tuple)):
            msg = (f"maps must be a benchmark map name, a GridMap, a path, or a list or dict of "
                   f"them; got {maps!r:.60} of type {type(maps).__name__}")
            raise StudyTypeError(msg)
        for item in maps:
            if isinstance(item, (str, PurePath)) and str(item).endswith(".scen"):
                items.extend(scenario_tasks(item))
            elif isinstance(item, str):
                if item not in bench:
                    msg = (f"unknown benchmark map {item!r}; choose map01 .. map20 or pass "
                           f"GridMap objects")
                    raise StudyError(msg)
                items.append((item, bench[item]))
            else:
                items.append((getattr(item, "name", ""), item))
    out: dict[str, GridMap] = {}
    for name, grid in items:
        if not isinstance(grid, GridMap):
            msg = f"map {name!r} is a {type(grid).__name__}, not a GridMap"
            raise StudyError(msg)
        if not _NAME.match(name):
            msg = (f"map name {name!r} must be non-empty letters, digits, '_', '.' or '-' "
                   f"(it names files); give the GridMap a name or pass a dict")
            raise StudyError(msg)
        if name in out:
            msg = f"map name {name!r} appears twice; map names must be unique"
            raise StudyError(msg)
        out[name] = grid if grid.name == name else GridMap(grid.blocked, grid.start,
                                                           grid.goal, name)
    if not out:
        msg = "a study needs at least one map"
        raise StudyError(msg)
    return out


class Study:
    """The configuration of a study: maps x methods x runs, each run ``budget`` evaluations.

    Parameters
    ----------
    maps : None, sequence of str or GridMap, or mapping of str to GridMap, optional
        Benchmark map names (``"map01"`` ..), named :class:`~planning.GridMap` objects, or a
        dict name -> map; default all 20 benchmark maps. Names must be unique (they key the
        seeds and name files). A path to a Moving AI ``.scen`` file (alone or in the list)
        adds one task per problem (:func:`scenario_tasks`): the scenario's map with the
        problem's start and goal; every cell then runs the paper's single path of the
        configured path class for that query.
    methods : sequence of str or Optimizer subclass, optional
        Names of :data:`planning.OPTIMIZERS` or optimizer classes (registered or not; a
        class is known in the study by its ``name``); default every registered optimizer, the
        paper's ten in the paper's order first. A study of an unregistered class runs and is
        stored, but reloading it (:func:`load_study`) needs the class registered.
    runs : int, optional
        Independent runs per (map, method), default 20 (the paper's).
    budget : int, optional
        Evaluations per run, default 1000 (the paper's).
    seed : int, optional
        The root seed (default 2026); see :mod:`planning.study.seeding`.
    popsize : int, optional
        Population size, default 10 (the paper's).
    bounds : (float, float), optional
        The search box of alpha, default :data:`planning.planner.ALPHA_BOUNDS`.
    preset : str or None, optional
        Optimizer preset, default ``"paper"``.
    spec : PathSpec, optional
        What a path is in every cell (:class:`planning.PathSpec`, without start and goal:
        each map gives its query); the options below, given as keywords, override its fields.
    collision, side, path_class, random, n_samples
        Objective options (:class:`planning.PathObjective`); defaults ``"segment"``,
        ``"above"``, ``"diagonal"``, ``"fresh"`` (the paper's), 1. ``family`` is the
        deprecated old name of ``path_class`` (the configuration stores it under its old key
        ``"family"``, so stored studies stay readable).
    penalty : {"progress", "flat"}, optional
        How a colliding path scores (:data:`planning.lattice.objective.PENALTIES`); default
        ``"progress"``.
    offset : {1, 0}, optional
        The reading of the sampler's index (:mod:`catalan.samplers.biased`); default 1.
    encoding : str, optional
        What the optimizers search (:data:`planning.ENCODINGS`); default ``"paper"`` (alpha).
        Penalty, offset and encoding are stored in the manifest; a manifest written before
        they existed reads as the defaults.
    options : mapping of str to mapping, optional
        Extra options per method, e.g. ``{"pso": {"constriction": True}}``.
    paired : bool, optional
        Common random numbers across methods (default False): run ``r`` of every method of a
        map draws its objective's uniforms from one seed,
        :func:`~planning.study.seeding.paired_objective_seed`, so the runs of two methods are
        paired by seed (the decisive tables then use signed-rank tests). The optimizers keep
        their own seeds. With ``random="common"`` the paired runs see the very same paths for
        the same parameters.
    reliability : int, optional
        Fresh draws per cell for the reliability of the returned parameters (default 0: off):
        each cell's best parameters are evaluated again ``reliability`` times on fresh random
        numbers from :func:`~planning.study.seeding.reliability_seed` and the record gains
        ``"reliability": {"draws", "feasible_share", "median_length"}`` (median over the
        feasible draws, ``null`` when none is).
    **settings
        ``popsize``, ``bounds``, ``preset``, ``paired``, ``reliability`` and the path options
        above, as keywords.

    Raises
    ------
    StudyError
        For an unknown map, method, option or a bad number, naming it.

    Examples
    --------
    >>> study = Study(maps=["map11", "map12"], methods=["sade", "pso"], runs=2, budget=60)
    >>> len(study.cells()), study.cells()[0]
    (8, ('map11', 'sade', 0))
    >>> result = study.run()
    >>> result.cell("map11", "sade", 1).nfev
    60
    """

    def __init__(
        self,
        maps: Any = None,
        methods: Sequence[str | type[Optimizer]] | None = None,
        *,
        runs: int = 20,
        budget: int = 1000,
        seed: int = 2026,
        options: Mapping[str, Mapping[str, Any]] | None = None,
        spec: PathSpec | None = None,
        **settings: Any,
    ) -> None:
        popsize = settings.pop("popsize", 10)
        bounds = settings.pop("bounds", ALPHA_BOUNDS)
        preset = settings.pop("preset", "paper")
        paired = settings.pop("paired", False)
        reliability = settings.pop("reliability", 0)
        path_options = settings
        self._maps = _resolve_maps(maps)
        if isinstance(methods, str):
            methods = [methods]
        classes = _resolve_methods(list(OPTIMIZERS) if methods is None else list(methods))
        methods = list(classes)
        try:
            lo, hi = check_alpha_bounds(bounds)
        except InvalidBounds as exc:
            raise StudyError(str(exc)) from None
        if preset is not None and preset not in PRESETS:
            msg = f"unknown preset {preset!r}; choose one of {', '.join(PRESETS)} or None"
            raise StudyError(msg)
        options = _check_options(options)
        spec = _study_spec(spec, path_options)
        for m in options:
            if m not in methods:
                msg = f"options given for {m!r}, which is not among the methods {methods}"
                raise StudyError(msg)
        config = {
            "maps": [{"name": n, "shape": list(g.shape), "start": list(g.start),
                      "goal": list(g.goal), "digest": _map_digest(g)}
                     for n, g in self._maps.items()],
            "methods": methods,
            "runs": _positive("runs", runs),
            "budget": _positive("budget", budget),
            "seed": _positive("seed", seed, 0),
            "popsize": _positive("popsize", popsize),
            "bounds": [lo, hi],
            "preset": preset,
            "collision": spec.collision,
            "side": spec.side,
            "family": spec.path_class,
            "random": spec.random,
            "n_samples": spec.n_samples,
            "options": options,
            "penalty": spec.penalty,
            "offset": spec.offset,
            "encoding": spec.encoding,
            "paired": _flag("paired", paired),
            "reliability": _positive("reliability", reliability, 0),
        }
        for m, cls in classes.items():  # let each optimizer validate its options now
            try:
                cls([(lo, hi)], popsize=config["popsize"], budget=1, rng=0, preset=preset,
                    **options.get(m, {}))
            except OptimizerError as exc:
                raise StudyError(str(exc)) from None
        self._config = config
        self._classes = classes
        self._spec = spec

    # -- configuration -------------------------------------------------------------------------
    @property
    def config(self) -> Mapping[str, Any]:
        """The full configuration as JSON-ready data (stored in ``manifest.json``)."""
        return MappingProxyType(self._config)

    @property
    def spec(self) -> PathSpec:
        """What a path is in every cell (:class:`planning.PathSpec`; the maps give the queries)."""
        return self._spec

    @property
    def maps(self) -> Mapping[str, GridMap]:
        """The maps by name, in study order."""
        return MappingProxyType(self._maps)

    @property
    def methods(self) -> tuple[str, ...]:
        """The method names, in study order."""
        return tuple(self._config["methods"])

    def cells(self) -> list[tuple[str, str, int]]:
        """Every cell ``(map, method, run)`` in study order (map, then method, then run)."""
        return [(m, h, r) for m in self._maps for h in self.methods
                for r in range(self._config["runs"])]

    def __repr__(self) -> str:
        c = self._config
        return (f"Study(maps={len(c['maps'])}, methods={len(c['methods'])}, runs={c['runs']}, "
                f"budget={c['budget']}, seed={c['seed']}, collision={c['collision']!r})")

    @classmethod
    def from_folder(cls, folder: str | Path) -> Study:
        """The study stored in ``folder`` (its manifest and maps).

        Raises
        ------
        StoreError
            Without a readable manifest or map files.

        Examples
        --------
        >>> import tempfile
        >>> folder = Path(tempfile.mkdtemp())
        >>> _ = Study(maps=["map03"], methods=["pso"], runs=1, budget=20).run(folder)
        >>> Study.from_folder(folder)
        Study(maps=1, methods=1, runs=1, budget=20, seed=2026, collision='segment')
        """
        folder = Path(folder)
        doc = store.read_manifest(folder)
        if doc is None:
            msg = f"{folder} holds no study (no {store.MANIFEST})"
            raise StoreError(msg)
        config = doc["config"]
        maps = {}
        for entry in config["maps"]:
            path = folder / "maps" / f"{entry['name']}.txt"
            try:
                text = path.read_text(encoding="ascii")
            except OSError:
                msg = f"{path}: map file missing; the folder is incomplete"
                raise StoreError(msg) from None
            maps[entry["name"]] = GridMap.from_text(text, start=tuple(entry["start"]),
                                                    goal=tuple(entry["goal"]),
                                                    name=entry["name"], source=str(path))
        config = {**_SAMPLER_DEFAULTS, **config}  # older manifests: the defaults
        keys = ("runs", "budget", "seed", "popsize", "bounds", "preset", "collision", "side",
                "random", "n_samples", "options", *_SAMPLER_DEFAULTS)
        study = cls(maps, config["methods"], path_class=config["family"],
                    **{k: config[k] for k in keys})
        _compare(study.config, config, folder)
        return study

    # -- running -------------------------------------------------------------------------------
    def run(
        self,
        output: str | Path | None = None,
        *,
        resume: bool = False,
        workers: int | None = None,
        executor: Any = None,
        progress: bool | None = None,
        methods_per_task: int | None = None,
    ) -> StudyResult:
        """Compute every missing cell and return the complete result.

        Parameters
        ----------
        output : str or path, optional
            The output folder (created); without it nothing is stored.
        resume : bool, optional
            Continue the study already in ``output``: only missing cells are computed. An
            existing study is refused without it, and with it if its configuration differs.
        workers : int, optional
            Run the tasks on a local process pool of this size.
        executor : concurrent.futures.Executor or distributed.Client, optional
            Run the tasks there instead.
        progress : bool, optional
            ``True``: a tqdm progress bar on stderr; ``False``: none; default: a bar when stderr
            is a terminal, otherwise a line every few seconds with the cells done, the total and
            the time left (:mod:`planning.study.progress`).
        methods_per_task : int, optional
            Methods per task (all runs of a (map, method) pair always share a task); default
            all methods of a map, fewer when a pool has more workers than there are maps.

        Returns
        -------
        StudyResult

        Raises
        ------
        StudyError, ConfigMismatch, StoreError
            For bad arguments, an existing study (without ``resume``) or a different one, or
            unreadable files.
        StoreLocked
            If another run is writing to ``output`` (:mod:`planning.study.lock`).

        Warns
        -----
        StoreWarning
            On resume, for damaged or foreign lines of ``cells.jsonl`` (named by line number):
            they are moved to ``cells.rejected.jsonl`` and their cells computed again.
        """
        if workers is not None:
            workers = _positive("workers", workers)
        if workers is not None and workers > 1 and executor is None:
            check_main_guard()  # before the folder is touched: spawned workers re-run a script
        folder = None if output is None else Path(output)
        if folder is None:
            return self._run(None, {}, workers, executor, progress, methods_per_task)
        folder.mkdir(parents=True, exist_ok=True)
        with folder_lock(folder):  # one writer per folder: a second run is refused here
            done = self._open(folder, resume)
            return self._run(folder, done, workers, executor, progress, methods_per_task)

    def _run(self, folder: Path | None, done: dict[tuple[str, str, int], dict],
             workers: int | None, executor: Any, progress: bool | None,
             methods_per_task: int | None) -> StudyResult:
        cells = self.cells()
        missing_pairs: dict[str, list[str]] = {}
        for m, h, r in cells:
            if (m, h, r) not in done and h not in missing_pairs.get(m, []):
                missing_pairs.setdefault(m, []).append(h)
        tasks = self._tasks(missing_pairs, workers, methods_per_task)
        n_missing = sum(1 for c in cells if c not in done)
        bar = _progress_bar(n_missing, progress)

        def take(records: list[dict]) -> None:
            new = [r for r in records if (r["map"], r["method"], r["run"]) not in done]
            if folder is not None:
                store.append_cells(folder, new)
            for rec in new:
                done[(rec["map"], rec["method"], rec["run"])] = rec
            bar.update(len(new))

        try:
            run_tasks(run_task, tasks, workers=workers, executor=executor, on_result=take)
        finally:
            bar.close()
        return StudyResult(dict(self._config), dict(self._maps),
                           tuple(CellResult.from_record(done[c]) for c in cells), folder)

    def _tasks(self, pairs: Mapping[str, list[str]], workers: int | None,
               per_task: int | None) -> list[tuple[Any, ...]]:
        if per_task is None:
            per_task = len(self.methods)
            if workers and workers > 1 and pairs:
                split = math.ceil(2 * workers / len(pairs))
                per_task = max(1, math.ceil(len(self.methods) / split))
        per_task = _positive("methods_per_task", per_task)
        tasks = []
        for m, methods in pairs.items():
            for i in range(0, len(methods), per_task):
                chunk = [self._classes[h] for h in methods[i:i + per_task]]
                tasks.append((self._maps[m], self._config, chunk))
        return tasks

    def _open(self, folder: Path, resume: bool) -> dict[tuple[str, str, int], dict]:
        folder.mkdir(parents=True, exist_ok=True)
        doc = store.read_manifest(folder)
        if doc is None:
            if (folder / store.CELLS).exists():
                msg = f"{folder} has {store.CELLS} but no {store.MANIFEST}; not a study folder"
                raise StoreError(msg)
            (folder / "maps").mkdir(exist_ok=True)
            for name, grid in self._maps.items():
                store.write_atomic(folder / "maps" / f"{name}.txt", grid.to_text())
            store.write_atomic(folder / store.MANIFEST,
                               store.manifest_text(self._config, __version__))
            return {}
        if not resume:
            msg = (f"{folder} already holds a study; pass resume=True (--resume) to continue "
                   f"it, or choose another folder")
            raise StudyError(msg)
        _compare(self._config, doc["config"], folder)
        if doc.get("package_version") != __version__:
            msg = (f"{folder} was written by version {doc.get('package_version')!r}, this is "
                   f"{__version__!r}; differing key: package_version (results could differ)")
            raise ConfigMismatch(msg)
        if doc["format_version"] != store.FORMAT_VERSION:
            msg = (f"{folder} holds a study of store format version {doc['format_version']} "
                   f"(cells without checksums); load_study and report read it, but a run does "
                   f"not resume it: run the study into a new folder")
            raise StoreError(msg)
        store.repair(folder)
        done, bad = _stored_cells(folder, doc)
        if bad:
            _set_aside(folder, bad, done)
        return done


#: Configuration keys added with their defaults: a manifest without them is read as these.
_SAMPLER_DEFAULTS = {"penalty": "progress", "offset": 1, "encoding": "paper", "paired": False,
                     "reliability": 0}


def _flag(name: str, value: Any) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        msg = f"{name} must be True or False, got {value!r}"
        raise StudyError(msg)
    return bool(value)


def _stored_cells(folder: Path, doc: Mapping[str, Any]
                  ) -> tuple[dict[tuple[str, str, int], dict], list[tuple[int, str]]]:
    """The usable cells of ``folder`` by key, and the bad lines as ``(line number, reason)``.

    A line is bad when it is not a checksummed cell record (:func:`store.read_lines`), not a
    cell of the manifest's study (:func:`~planning.study.records.check_record`), or a second,
    different record of a cell already read.
    """
    config = doc["config"]
    checksums = doc["format_version"] >= 2
    done: dict[tuple[str, str, int], dict] = {}
    first: dict[tuple[str, str, int], int] = {}
    bad = []
    for number, rec, reason in store.read_lines(folder, checksums=checksums):
        if reason is None:
            reason = check_record(rec, config)
        if reason is None:
            key = (rec["map"], rec["method"], rec["run"])
            if key not in done:
                done[key] = {k: v for k, v in rec.items() if k != "checksum"}
                first[key] = number
                continue
            if store.cell_checksum(rec) == store.cell_checksum(done[key]):
                continue  # the same record twice: harmless
            reason = f"a second, different record of cell {key} (the first is line {first[key]})"
        bad.append((number, reason))
    return done, bad


def _set_aside(folder: Path, bad: list[tuple[int, str]], done: Mapping[Any, dict]) -> None:
    """Move the bad lines to ``cells.rejected.jsonl`` and rewrite ``cells.jsonl`` without them."""
    raw = (folder / store.CELLS).read_bytes().split(b"\n")
    rejected = "".join(
        json.dumps({"line": n, "reason": reason,
                    "text": raw[n - 1].decode("utf-8", "replace")}) + "\n"
        for n, reason in bad)
    with open(folder / REJECTED, "a", encoding="utf-8") as handle:
        handle.write(rejected)
        handle.flush()
        os.fsync(handle.fileno())
    store.rewrite_cells(folder, done.values())
    shown = "; ".join(f"line {n}: {reason}" for n, reason in bad[:5])
    more = f" (and {len(bad) - 5} more)" if len(bad) > 5 else ""
    msg = (f"{folder / store.CELLS}: {len(bad)} damaged or foreign cell line(s) moved to "
           f"{REJECTED} and their cells computed again: {shown}{more}")
    warnings.warn(StoreWarning(msg), stacklevel=4)


def _compare(new: Mapping[str, Any], old: Mapping[str, Any], folder: Path) -> None:
    old = {**_SAMPLER_DEFAULTS, **old}
    keys = sorted(set(new) | set(old))
    differ = [k for k in keys if _jsonish(new.get(k)) != _jsonish(old.get(k))]
    if differ:
        parts = []
        for k in differ:
            if k == "maps":
                parts.append("maps (names, sizes, start/goal or contents)")
            else:
                parts.append(f"{k} (stored {old.get(k)!r}, requested {new.get(k)!r})")
        msg = f"{folder} holds a study with another configuration; differing keys: " + \
            "; ".join(parts)
        raise ConfigMismatch(msg)


def _jsonish(value: Any) -> Any:
    """Normalise tuples to lists (as JSON stores them) for comparison."""
    import json

    return json.loads(json.dumps(value))


def _progress_bar(total: int, progress: bool | None) -> Any:
    from planning.study.progress import progress as reporter

    return reporter(total, "study", "cells", progress)


@dataclass(frozen=True, slots=True, eq=False)
class CellResult:
    """One finished cell (map, method, run): the fields of a store record (:mod:`.store`).

    ``length`` is ``inf`` and ``gap`` ``inf`` for an infeasible best path; ``gap`` and
    ``optimum`` are ``nan`` when the map has no feasible path of the family. ``history`` is
    the full best-so-far score after each evaluation.

    Examples
    --------
    >>> cell = Study(maps=["map07"], methods=["pso"], runs=1, budget=30).run().cells[0]
    >>> cell.map, cell.method, cell.run, cell.nfev, cell.history.shape
    ('map07', 'pso', 0, 30, (30,))
    >>> cell.feasible == (cell.value < 99) and cell.record["climbs"] == list(cell.climbs)
    True
    """

    map: str
    method: str
    run: int
    spawn_key: tuple[int, ...]
    alpha: float
    value: float
    feasible: bool
    length: float
    gap: float
    optimum: float
    first_collision: int
    climbs: tuple[int, ...]
    nfev: int
    history: np.ndarray
    record: Mapping[str, Any]

    def __repr__(self) -> str:
        what = (f"length {self.length:.4f}, gap {max(self.gap, 0.0):.2%}"
                if self.feasible and not math.isnan(self.gap) else
                f"length {self.length:.4f}" if self.feasible else
                f"no collision-free path (first collision at segment {self.first_collision})")
        return (f"CellResult({self.map}, {self.method}, run {self.run}: {what}, "
                f"alpha {self.alpha:.4g}, {self.nfev} evaluations)")

    @classmethod
    def from_record(cls, rec: Mapping[str, Any]) -> CellResult:
        """Build from a store record."""
        feasible = bool(rec["feasible"])
        opt = math.nan if rec["optimum"] is None else float(rec["optimum"])
        length = float(rec["length"]) if feasible else math.inf
        gap = float(rec["gap"]) if rec["gap"] is not None else (
            math.nan if math.isnan(opt) else math.inf)
        hist = expand_history(rec["history"], rec["nfev"])
        hist.setflags(write=False)
        return cls(rec["map"], rec["method"], int(rec["run"]),
                   tuple(int(k) for k in rec["seed"]["spawn_key"]),
                   math.nan if rec["alpha"] is None else float(rec["alpha"]),
                   float(rec["value"]), feasible, length, gap, opt,
                   int(rec["first_collision"]), tuple(int(c) for c in rec["climbs"]),
                   int(rec["nfev"]), hist, MappingProxyType(dict(rec)))


@dataclass(frozen=True, eq=False)
class StudyResult:
    """All cells of a finished study, with its configuration and maps.

    Attributes
    ----------
    config : dict
    maps : dict of str to GridMap
    cells : tuple of CellResult
        In study order (map, method, run).
    folder : Path or None

    Examples
    --------
    >>> result = Study(maps=["map01"], methods=["derand"], runs=2, budget=40).run()
    >>> [c.run for c in result.cells], result.methods, result.map_names
    ([0, 1], ('derand',), ('map01',))
    >>> result.best_path(result.cells[0]).nodes[0]
    (0, 0)
    """

    config: dict
    maps: dict
    cells: tuple
    folder: Path | None = None

    def __repr__(self) -> str:
        where = f" in {str(self.folder)!r}" if self.folder is not None else ""
        solved = sum(1 for c in self.cells if c.feasible)
        return (f"<StudyResult{where}: {len(self.map_names)} maps x {len(self.methods)} methods x "
                f"{self.runs} runs x {self.config.get('budget', '?')} evaluations; "
                f"{solved:,} of {len(self.cells):,} cells feasible>")

    def success_figure(self) -> Any:
        """A :class:`matplotlib.figure.Figure`: the success ratio of each method on each map."""
        from matplotlib.figure import Figure

        from planning.study.statistics import success_ratios

        ratios = success_ratios(self)
        fig = Figure(figsize=(min(12.0, 1.5 + 0.45 * len(self.map_names)),
                              1.0 + 0.35 * len(self.methods)), layout="constrained")
        ax = fig.add_subplot()
        image = ax.imshow(ratios, vmin=0, vmax=1, cmap="viridis", aspect="auto")
        ax.set_xticks(range(len(self.map_names)), [m.removeprefix("map") for m in self.map_names],
                      fontsize=7)
        ax.set_yticks(range(len(self.methods)), self.methods, fontsize=7)
        ax.set_title(f"success ratio ({self.runs} runs per map and method)", fontsize=8)
        fig.colorbar(image, ax=ax, shrink=0.8)
        return fig

    def _repr_png_(self) -> bytes:
        """For Jupyter: :meth:`success_figure` as PNG (beside the table of :meth:`_repr_html_`)."""
        import io

        buffer = io.BytesIO()
        self.success_figure().savefig(buffer, format="png", dpi=80)
        return buffer.getvalue()

    def _repr_html_(self) -> str:
        """For Jupyter: the success ratio per method and map (a table), and the median gap."""
        from html import escape

        head = "".join(f"<th>{escape(m)}</th>" for m in self.map_names)
        rows = []
        for method in self.methods:
            cells = []
            gaps = []
            for name in self.map_names:
                group = self.group(name, method)
                ok = [c for c in group if c.feasible]
                cells.append(f"<td>{len(ok) / len(group):.2f}</td>" if group else "<td></td>")
                gaps += [c.gap for c in ok if not math.isnan(c.gap)]
            median = f"{max(float(np.median(gaps)), 0.0):.2%}" if gaps else "&ndash;"
            rows.append(f"<tr><th>{escape(method)}</th>{''.join(cells)}<td>{median}</td></tr>")
        return (f"<p>{escape(repr(self))}</p><table><thead><tr><th>method</th>{head}"
                f"<th>median gap (feasible runs)</th></tr></thead><tbody>{''.join(rows)}"
                f"</tbody></table><p>success ratio per map: the share of runs whose best path "
                f"is collision free</p>")

    @property
    def methods(self) -> tuple[str, ...]:
        """Method names in study order."""
        return tuple(self.config["methods"])

    @property
    def map_names(self) -> tuple[str, ...]:
        """Map names in study order."""
        return tuple(m["name"] for m in self.config["maps"])

    @property
    def runs(self) -> int:
        """Runs per (map, method)."""
        return int(self.config["runs"])

    def cell(self, map_name: str, method: str, run: int) -> CellResult:
        """The cell ``(map_name, method, run)``.

        Raises
        ------
        KeyError
            For a cell not in the study.
        """
        i = self.map_names.index(map_name) if map_name in self.map_names else -1
        j = self.methods.index(method) if method in self.methods else -1
        if i < 0 or j < 0 or not 0 <= run < self.runs:
            msg = f"no cell ({map_name!r}, {method!r}, {run!r}) in this study"
            raise KeyError(msg)
        return self.cells[(i * len(self.methods) + j) * self.runs + run]

    def group(self, map_name: str, method: str) -> tuple[CellResult, ...]:
        """The runs of one (map, method) pair, in run order."""
        return tuple(self.cell(map_name, method, r) for r in range(self.runs))

    def records(self) -> list[dict]:
        """The store records of all cells, in study order (what ``cells.jsonl`` holds)."""
        return [dict(c.record) for c in self.cells]

    def best_path(self, cell: CellResult) -> PathResult:
        """The cell's best path as a :class:`~planning.PathResult` (to its first collision)."""
        grid = self.maps[cell.map]
        frame = cached_frame(grid, self.config["side"], self.config["family"], None, None)
        first = -1 if cell.feasible else cell.first_collision
        return PathResult.from_climbs(frame, np.array(cell.climbs, dtype=np.int64), first,
                                      cell.length if cell.feasible else None)


def load_study(folder: str | Path, *, complete: bool = True) -> StudyResult:
    """The result stored in ``folder`` (a study run with an output folder).

    Parameters
    ----------
    complete : bool, optional
        Require every cell (default); ``False`` returns the finished cells only.

    Raises
    ------
    StoreError
        Without a study in ``folder``; for a damaged or foreign line in ``cells.jsonl`` (a
        checksum mismatch, a wrong type, an ``nfev`` other than the budget, a seed that is not
        the cell's: the message names the lines; such a cell is never used); or, with
        ``complete``, when cells are missing (the message says how many and how to resume).

    Warns
    -----
    StoreWarning
        For a store of format version 1 (no checksums; its cells are still validated).

    Examples
    --------
    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp()) / "study"
    >>> ran = Study(maps=["map03"], methods=["derand"], runs=2, budget=40).run(folder)
    >>> load_study(folder).records() == ran.records()
    True
    """
    folder = Path(folder)
    study = Study.from_folder(folder)
    doc = store.read_manifest(folder)
    if doc["format_version"] != store.FORMAT_VERSION:
        warnings.warn(store.old_format_warning(folder), stacklevel=2)
    records, bad = _stored_cells(folder, doc)
    if bad:
        shown = "; ".join(f"line {n}: {reason}" for n, reason in bad[:5])
        more = f" (and {len(bad) - 5} more)" if len(bad) > 5 else ""
        msg = (f"{folder / store.CELLS}: {len(bad)} damaged or foreign cell line(s), not used: "
               f"{shown}{more}; resume the study (catalan-plan study --resume -o {folder}) to "
               f"set them aside and compute those cells again")
        raise StoreError(msg)
    cells = [c for c in study.cells() if c in records]
    if complete and len(cells) < len(study.cells()):
        missing = len(study.cells()) - len(cells)
        msg = (f"{folder}: {missing} of {len(study.cells())} cells are missing; finish the "
               f"study with resume=True (catalan-plan study --resume -o {folder})")
        raise StoreError(msg)
    return StudyResult(dict(study.config), dict(study.maps),
                       tuple(CellResult.from_record(records[c]) for c in cells), folder)
