"""The registry of optimizers by name: :data:`OPTIMIZERS` and :func:`get_optimizer`."""

from __future__ import annotations

from types import MappingProxyType

from planning.errors import UnknownMethod
from planning.optimizers._base import Optimizer
from planning.optimizers.debest import DEBest
from planning.optimizers.derand import DERand
from planning.optimizers.desim import DESim
from planning.optimizers.dps import DPS
from planning.optimizers.pso import PSO
from planning.optimizers.psofer import PSOFER
from planning.optimizers.psosp import PSOSP
from planning.optimizers.rbde import RBDE
from planning.optimizers.sade import SaDE
from planning.optimizers.umssade import UMSSaDE

__all__ = ["OPTIMIZERS", "get_optimizer"]

#: The ten optimizers of the paper's study, by name, in the paper's order.
OPTIMIZERS = MappingProxyType(
    {
        cls.name: cls
        for cls in (PSO, PSOSP, DPS, PSOFER, DEBest, DERand, DESim, SaDE, UMSSaDE, RBDE)
    }
)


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
        if method._propose is Optimizer._propose:
            msg = (f"{method.__name__} is an abstract optimizer (it does not implement _propose); "
                   f"choose one of {', '.join(sorted(OPTIMIZERS))} or a subclass that does")
            raise UnknownMethod(msg)
        return method
    try:
        return OPTIMIZERS[method]
    except (KeyError, TypeError):
        msg = f"unknown method {method!r}; choose one of {', '.join(sorted(OPTIMIZERS))}"
        raise UnknownMethod(msg) from None
