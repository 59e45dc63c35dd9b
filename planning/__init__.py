"""Obstacle-avoiding lattice paths on occupancy grids, built on :mod:`catalan`.

Grid maps and their file formats, the 20 benchmark maps, paths sampled by Parque's ordered-tree
sampler under three collision models, the objective f(alpha), the exact optimum by dynamic
programming, ten swarm optimizers behind one ask/tell interface, and the study runner.

>>> import planning
>>> grid = planning.benchmark_maps()["map03"]
>>> best = planning.optimal_path(grid)
>>> best.feasible, round(best.length, 2)
(True, 72.97)
"""

from catalan import __version__

# Errors (every one a PlanningError)
from planning.errors import (
    InvalidCell,
    InvalidLeg,
    MapError,
    MapFormatError,
    OptionNotApplicable,
    PathOptionError,
    PathOptionTypeError,
    PlanningError,
    ScenarioError,
    ScenarioTypeError,
)

# Lattice paths: the specification, sampler, objective and exact baselines
from planning.lattice.collision import (
    COLLISIONS,
    CollisionModel,
    register_collision,
    unregister_collision,
)
from planning.lattice.encodings import ENCODINGS, Encoding, register_encoding, unregister_encoding
from planning.lattice.exact import count_paths, optimal_path, sample_feasible
from planning.lattice.frame import Frame
from planning.lattice.objective import PathObjective
from planning.lattice.reachable import ReachableTable, reachable_table, sample_reachable
from planning.lattice.sampler import PathBatch, PathResult, sample_paths
from planning.lattice.spec import PathSpec

# Maps, files and drawing
from planning.maps.drawing import draw_map
from planning.maps.files import Scenario, check_scenario_sizes, read_scenarios, scenario_at
from planning.maps.grid import GridMap
from planning.maps.paper import benchmark_map_descriptions, benchmark_maps

# Optimizers
from planning.optimizers import (
    DPS,
    OPTIMIZERS,
    PRESETS,
    PSO,
    PSOFER,
    PSOSP,
    RBDE,
    DEBest,
    DERand,
    DESim,
    Optimizer,
    OptimizeResult,
    SaDE,
    UMSSaDE,
    minimize,
    minimize_many,
    register_optimizer,
    unregister_optimizer,
)

# Planning, routes and studies
from planning.planner import PlanResult, plan
from planning.queries import plan_many
from planning.routes.legs import Leg
from planning.routes.route import RouteObjective, pull_string

# Grid searches
from planning.search.anyangle import AnyAngleResult, CoarseRoute, anyangle_reference, coarse_route
from planning.search.backbone import AnyAnglePath, anyangle_path, centre_optimum
from planning.search.grid_paths import GridPathResult, shortest_grid_path
from planning.study import Study, StudyResult, load_study

__all__ = [
    "COLLISIONS",
    "DPS",
    "ENCODINGS",
    "OPTIMIZERS",
    "PRESETS",
    "PSO",
    "PSOFER",
    "PSOSP",
    "RBDE",
    "AnyAnglePath",
    "AnyAngleResult",
    "CoarseRoute",
    "CollisionModel",
    "DEBest",
    "DERand",
    "DESim",
    "Encoding",
    "Frame",
    "GridMap",
    "GridPathResult",
    "InvalidCell",
    "InvalidLeg",
    "Leg",
    "MapError",
    "MapFormatError",
    "OptimizeResult",
    "Optimizer",
    "OptionNotApplicable",
    "PathBatch",
    "PathObjective",
    "PathOptionError",
    "PathOptionTypeError",
    "PathResult",
    "PathSpec",
    "PlanResult",
    "PlanningError",
    "ReachableTable",
    "RouteObjective",
    "SaDE",
    "Scenario",
    "ScenarioError",
    "ScenarioTypeError",
    "Study",
    "StudyResult",
    "UMSSaDE",
    "__version__",
    "anyangle_path",
    "anyangle_reference",
    "benchmark_map_descriptions",
    "benchmark_maps",
    "centre_optimum",
    "check_scenario_sizes",
    "coarse_route",
    "count_paths",
    "draw_map",
    "load_study",
    "minimize",
    "minimize_many",
    "optimal_path",
    "plan",
    "plan_many",
    "pull_string",
    "reachable_table",
    "read_scenarios",
    "register_collision",
    "register_encoding",
    "register_optimizer",
    "sample_feasible",
    "sample_paths",
    "sample_reachable",
    "scenario_at",
    "shortest_grid_path",
    "unregister_collision",
    "unregister_encoding",
    "unregister_optimizer",
]

# the plug-ins that installed distributions declare (entry-point groups "planning.optimizers",
# "planning.collisions", "planning.encodings") load on first listing or on a missed name, once
# the package is whole
OPTIMIZERS.enable_entry_points()
COLLISIONS.enable_entry_points()
ENCODINGS.enable_entry_points()
