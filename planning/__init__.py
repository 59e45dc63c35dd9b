"""Obstacle-avoiding lattice paths on occupancy grids, built on :mod:`catalan`.

Grid maps and their file formats, the 20 benchmark maps, paths sampled by Parque's ordered-tree
sampler under three collision models, the objective f(alpha), the exact optimum by dynamic
programming, ten swarm optimizers behind one ask/tell interface, and the study runner.

>>> import planning
>>> grid = planning.benchmark_maps()["map03"]
>>> best = planning.optimal_path(grid)
>>> best.feasible, round(best.length, 2)
(True, 72.97)

The public names below are imported on first use (PEP 562), so that ``import planning`` and
``catalan-plan --help`` do not load numpy, scipy and numba before they are needed; ``dir()``,
``__all__`` and ``from planning import *`` list them all. Submodules (``planning.maps``, ...)
are reachable as attributes too.
"""

from __future__ import annotations

import importlib
from typing import Any

#: Where each public name lives: module -> the names it gives.
_EXPORTS: dict[str, tuple[str, ...]] = {
    "catalan": ("__version__",),
    # Errors (every one a PlanningError)
    "planning.errors": ("InvalidCell", "InvalidLeg", "MapError", "MapFormatError",
                        "OptionNotApplicable", "PathOptionError", "PathOptionTypeError",
                        "PlanTooMuchWork", "PlanningError", "ScenarioError",
                        "ScenarioTypeError"),
    # Lattice paths: the specification, sampler, objective and exact baselines
    "planning.lattice.collision": ("COLLISIONS", "CollisionModel", "register_collision",
                                   "unregister_collision"),
    "planning.lattice.encodings": ("ENCODINGS", "Encoding", "register_encoding",
                                   "unregister_encoding"),
    "planning.lattice.exact": ("count_paths", "optimal_path", "sample_feasible"),
    "planning.lattice.frame": ("Frame",),
    "planning.lattice.objective": ("PathObjective",),
    "planning.lattice.reachable": ("ReachableTable", "reachable_table", "sample_reachable"),
    "planning.lattice.sampler": ("PathBatch", "PathResult", "sample_paths"),
    "planning.lattice.spec": ("PathSpec",),
    # Maps, files and drawing
    "planning.maps.drawing": ("draw_map",),
    "planning.maps.files": ("Scenario", "check_scenario_sizes", "read_scenarios",
                            "scenario_at"),
    "planning.maps.grid": ("GridMap",),
    "planning.maps.paper": ("benchmark_map_descriptions", "benchmark_maps"),
    # Optimizers
    "planning.optimizers": ("DPS", "OPTIMIZERS", "PRESETS", "PSO", "PSOFER", "PSOSP", "RBDE",
                            "DEBest", "DERand", "DESim", "Optimizer", "OptimizeResult", "SaDE",
                            "UMSSaDE", "minimize", "minimize_many", "register_optimizer",
                            "unregister_optimizer"),
    # Planning, routes and studies
    "planning.planner": ("PlanResult", "plan"),
    "planning.queries": ("plan_many",),
    "planning.routes.legs": ("Leg",),
    "planning.routes.route": ("RouteObjective", "pull_string"),
    # Grid searches
    "planning.search.anyangle": ("AnyAngleResult", "CoarseRoute", "anyangle_reference",
                                 "coarse_route"),
    "planning.search.backbone": ("AnyAnglePath", "anyangle_path", "centre_optimum"),
    "planning.search.centre": ("CentreOptimum", "centre_shortest"),
    "planning.search.grid_paths": ("GridPathResult", "shortest_grid_path"),
    "planning.study": ("Study", "StudyResult", "load_study"),
}

_HOME = {name: module for module, names in _EXPORTS.items() for name in names}

__all__ = sorted(_HOME, key=lambda name: (not name.isupper(), not name[0].isupper(), name))


def __getattr__(name: str) -> Any:
    module = _HOME.get(name)
    if module is not None:
        value = getattr(importlib.import_module(module), name)
        globals()[name] = value  # later reads skip this function
        return value
    if not name.startswith("__"):  # a submodule: planning.maps, planning.study, ...
        try:
            return importlib.import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"{__name__}.{name}":
                raise
    msg = f"module {__name__!r} has no attribute {name!r}"
    raise AttributeError(msg)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_HOME))
