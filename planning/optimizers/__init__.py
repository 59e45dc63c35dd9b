"""Ten gradient-free optimizers behind one ask/tell protocol, batched over independent runs.

The heuristics of the paper's study (PSO, PSOSP, DPS, PSOFER, DE/best/1/bin, DE/rand/1/bin,
DESIM, SaDE, UMSSADE, RBDE), registered by name in :data:`OPTIMIZERS` (open:
:func:`register_optimizer` adds one); the front ends :func:`minimize` and :func:`minimize_many`
over the one ask/tell loop :func:`run_lockstep`; the ``paper`` preset of each class, collected
in :data:`PRESETS`.

Examples
--------
>>> from planning.optimizers import OPTIMIZERS, minimize
>>> list(OPTIMIZERS)
['pso', 'psosp', 'dps', 'psofer', 'debest', 'derand', 'desim', 'sade', 'umssade', 'rbde']
>>> res = minimize(lambda x: float(x[0] ** 2), [(-1, 1)], method="pso", budget=300, rng=0,
...                preset="paper")
>>> res.nfev
300
"""

from typing import Any

from planning.errors import (
    AskTellError,
    InvalidBounds,
    InvalidOption,
    OptimizerError,
    ProposalError,
    UnknownMethod,
)
from planning.optimizers import _result
from planning.optimizers._base import LEGACY_HOOKS, Optimizer, run_lockstep, spawn_generators
from planning.optimizers._bounds import BOUND_HANDLING, parse_bounds, repair
from planning.optimizers._minimize import minimize, minimize_many
from planning.optimizers._registry import (
    BASELINES,
    OPTIMIZERS,
    PRESETS,
    get_optimizer,
    register_optimizer,
    unregister_optimizer,
)
from planning.optimizers.debest import DEBest
from planning.optimizers.derand import DERand
from planning.optimizers.desim import DESim
from planning.optimizers.dps import DPS
from planning.optimizers.pso import PSO
from planning.optimizers.psofer import PSOFER
from planning.optimizers.psosp import PSOSP
from planning.optimizers.random_search import RandomSearch, UniformFeasible
from planning.optimizers.rbde import RBDE
from planning.optimizers.sade import SaDE
from planning.optimizers.umssade import UMSSaDE

__all__ = [
    "BASELINES",
    "BOUND_HANDLING",
    "DPS",
    "LEGACY_HOOKS",
    "OPTIMIZERS",
    "PRESETS",
    "PSO",
    "PSOFER",
    "PSOSP",
    "RBDE",
    "AskTellError",
    "DEBest",
    "DERand",
    "DESim",
    "InvalidBounds",
    "InvalidOption",
    "OptimizeResult",
    "Optimizer",
    "OptimizerError",
    "ProposalError",
    "RandomSearch",
    "SaDE",
    "UMSSaDE",
    "UniformFeasible",
    "UnknownMethod",
    "get_optimizer",
    "minimize",
    "minimize_many",
    "parse_bounds",
    "register_optimizer",
    "repair",
    "run_lockstep",
    "spawn_generators",
    "unregister_optimizer",
]

# The plug-ins that installed distributions declare (entry-point group "planning.optimizers")
# load on first listing or on a missed name. Enabled here, where the registry is public, and
# not in planning/__init__, whose names are imported on first use: once this package is
# whole, a plug-in's ``import planning`` finds everything it needs.
OPTIMIZERS.enable_entry_points()


def __getattr__(name: str) -> Any:
    # OptimizeResult is built on first use, so that importing the optimizers does not import
    # scipy.optimize (planning.optimizers._result)
    if name == "OptimizeResult":
        return _result.OptimizeResult
    msg = f"module {__name__!r} has no attribute {name!r}"
    raise AttributeError(msg)
