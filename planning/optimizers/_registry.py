"""The open registry of optimizers: :data:`OPTIMIZERS`, :func:`register_optimizer`, presets.

The ten optimizers of the paper's study are registered here, in the paper's order; a new one is
one module with an :class:`~planning.optimizers.Optimizer` subclass plus
``@register_optimizer`` on it. :data:`OPTIMIZERS` is a :class:`catalan.plugins.Registry` with the
entry-point group ``planning.optimizers``: an installed distribution that declares

.. code-block:: toml

   [project.entry-points."planning.optimizers"]
   local = "local_search:LocalSearch"

has its optimizer registered the first time the methods are listed (``catalan-plan methods``,
the choices of ``--method``) or its name is asked for, with no import by the user. Presets live
on the classes (:attr:`Optimizer.presets`); :data:`PRESETS` is derived from the registry on
every access.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from types import MappingProxyType
from typing import Any

from catalan.plugins import Registry, named_adopter
from planning.errors import InvalidOption, UnknownMethod
from planning.optimizers._base import Optimizer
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

__all__ = ["BASELINES", "OPTIMIZERS", "PRESETS", "get_optimizer", "register_optimizer",
           "unregister_optimizer"]

#: The registered optimizers by name (a read-only :class:`catalan.plugins.Registry`), the
#: paper's ten first in the paper's order, then those added by :func:`register_optimizer` and
#: those that installed plug-ins declare in the entry-point group ``planning.optimizers``.
OPTIMIZERS: Registry[type[Optimizer]] = Registry(
    "method", unknown=UnknownMethod, group="planning.optimizers",
    adopt=named_adopter("optimizer", "name", lambda obj: register_optimizer(obj), InvalidOption))

#: Baseline methods known by name to :func:`get_optimizer` (so to ``plan``, ``minimize`` and
#: ``Study``) but not among :data:`OPTIMIZERS` (not in a default study): ``"random"``, uniform
#: random search of the same box (:class:`~planning.optimizers.random_search.RandomSearch`),
#: and ``"uniform"``, the shortest of ``budget`` uniformly drawn feasible paths (study only,
#: :class:`~planning.optimizers.random_search.UniformFeasible`).
BASELINES: Mapping[str, type[Optimizer]] = MappingProxyType(
    {"random": RandomSearch, "uniform": UniformFeasible})


def register_optimizer(cls: type[Optimizer]) -> type[Optimizer]:
    """Add an optimizer class to :data:`OPTIMIZERS` under its ``name`` (usable as a decorator).

    The class is then known by name to :func:`~planning.minimize`, :func:`~planning.plan`,
    :class:`~planning.Study` and the command line. Registering the same class twice is
    harmless. An installed distribution declares its optimizers in the entry-point group
    ``planning.optimizers`` instead (module docstring).

    Raises
    ------
    InvalidOption
        If ``cls`` is not an :class:`Optimizer` subclass with a non-empty ``name``, or the name
        is taken by another class.

    Examples
    --------
    >>> import numpy as np
    >>> from planning.optimizers import Optimizer, minimize
    >>> @register_optimizer
    ... class Grid(Optimizer):
    ...     '''Evaluate a fixed grid of points, then the same points again.'''
    ...     name = "grid-demo"
    ...     def initial_positions(self):
    ...         t = np.linspace(0, 1, self.popsize)[None, :, None]
    ...         return self._low + t * self._width
    ...     def init_state(self, x, f):
    ...         self._x = x
    ...     def propose(self, idx):
    ...         return self._x[:, idx]
    ...     def accept(self, idx, x, f):
    ...         pass
    ...     def memory(self):
    ...         return self._x, self._x[..., 0]
    >>> minimize(lambda x: float((x[0] - 0.3) ** 2), [(0, 1)], method="grid-demo",
    ...          budget=20, popsize=11).x
    array([0.3])
    >>> unregister_optimizer("grid-demo") is Grid
    True
    """
    name = getattr(cls, "name", None)
    if not (isinstance(cls, type) and issubclass(cls, Optimizer) and isinstance(name, str)
            and name):
        msg = f"{cls!r} is not an Optimizer subclass with a non-empty 'name'"
        raise InvalidOption(msg)
    if name in BASELINES and BASELINES[name] is not cls:
        msg = f"the method name {name!r} is taken by the baseline {BASELINES[name].__name__}"
        raise InvalidOption(msg)
    other = OPTIMIZERS.entries.get(name, cls)
    if other is not cls:
        msg = f"the method name {name!r} is already registered for {other.__name__}"
        raise InvalidOption(msg)
    return OPTIMIZERS.register(name, cls)


def unregister_optimizer(method: str | type[Optimizer]) -> type[Optimizer]:
    """Remove an optimizer added by :func:`register_optimizer` and return its class.

    The paper's ten cannot be removed.

    Raises
    ------
    UnknownMethod
        If ``method`` is not registered.
    InvalidOption
        For a built-in optimizer.
    """
    cls = get_optimizer(method)
    if OPTIMIZERS.entries.get(cls.name) is not cls:
        msg = f"{cls.__name__} is not registered"
        raise UnknownMethod(msg)
    if OPTIMIZERS.is_builtin(cls.name):
        msg = f"{cls.name!r} is a built-in optimizer and cannot be unregistered"
        raise InvalidOption(msg)
    return OPTIMIZERS.unregister(cls.name)


def get_optimizer(method: str | type[Optimizer]) -> type[Optimizer]:
    """Return the optimizer class registered as ``method`` (a class is returned as is).

    Raises
    ------
    UnknownMethod
        If ``method`` is not a registered name; the message lists them.

    Examples
    --------
    >>> get_optimizer("rbde").__name__
    'RBDE'
    """
    if isinstance(method, type) and issubclass(method, Optimizer):
        if method.propose is Optimizer.propose:
            msg = (f"{method.__name__} is an abstract optimizer (it does not implement propose); "
                   f"choose one of {', '.join(sorted(OPTIMIZERS))} or a subclass that does")
            raise UnknownMethod(msg)
        return method
    if isinstance(method, str) and method not in OPTIMIZERS and method in BASELINES:
        return BASELINES[method]
    return OPTIMIZERS.lookup(method)


class _Presets(Mapping[str, Mapping[str, Mapping[str, Any]]]):
    """``PRESETS[preset][method]``: the options ``preset`` sets for each registered method.

    Derived from the classes' :attr:`~Optimizer.presets` on every access, so it is never out
    of date; a method that does not define a preset is absent from its table.
    """

    def _names(self) -> list[str]:
        seen: dict[str, None] = {}
        for cls in OPTIMIZERS.values():
            seen.update(dict.fromkeys(cls.presets))
        return list(seen)

    def __getitem__(self, preset: str) -> Mapping[str, Mapping[str, Any]]:
        table = {name: MappingProxyType(dict(cls.presets[preset]))
                 for name, cls in OPTIMIZERS.items() if preset in cls.presets}
        if not table:
            raise KeyError(preset)
        return MappingProxyType(table)

    def __iter__(self) -> Iterator[str]:
        return iter(self._names())

    def __len__(self) -> int:
        return len(self._names())

    def __repr__(self) -> str:
        return f"PRESETS({dict((k, dict(v)) for k, v in self.items())!r})"


#: ``PRESETS[preset][method]`` is the dict of options the preset sets for that method (derived
#: from the registered classes' ``presets``); ``"paper"`` holds the settings of the paper's study.
PRESETS: Mapping[str, Mapping[str, Mapping[str, Any]]] = _Presets()

for _cls in (PSO, PSOSP, DPS, PSOFER, DEBest, DERand, DESim, SaDE, UMSSaDE, RBDE):
    register_optimizer(_cls)
OPTIMIZERS.freeze_builtins()
