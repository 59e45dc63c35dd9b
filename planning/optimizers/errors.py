"""The exceptions of :mod:`planning.optimizers` (defined in :mod:`planning.errors`).

Bad input is a :class:`ValueError` subclass per concern (an unknown method, an unknown or bad
option, bad bounds, a bad budget or population size); misuse of the ask/tell protocol is an
:class:`AskTellError`. This module keeps the old import path.
"""

from __future__ import annotations

from planning.errors import (
    AskTellError,
    InvalidBounds,
    InvalidOption,
    OptimizerError,
    UnknownMethod,
)

__all__ = ["AskTellError", "InvalidBounds", "InvalidOption", "OptimizerError", "UnknownMethod"]
