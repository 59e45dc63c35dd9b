"""Deprecated alias of :mod:`catalan.samplers.biased`, kept for one release.

The module of Parque's biased sampler of Lukasiewicz words was named after the paper; it is now
:mod:`catalan.samplers.biased`, named for what it does. Importing this module warns
(:class:`DeprecationWarning`) and gives the same objects::

    from catalan.samplers.biased import sample_lukasiewicz   # instead of catalan.paper_sampler
"""

import warnings

from catalan.samplers.biased import (
    LukasiewiczState,
    check_alpha,
    climb_block,
    lukasiewicz_targets,
    sample_lukasiewicz,
)

__all__ = ["LukasiewiczState", "check_alpha", "climb_block", "lukasiewicz_targets",
           "sample_lukasiewicz"]

warnings.warn("catalan.paper_sampler is renamed catalan.samplers.biased; the old name will be "
              "removed in the next release", DeprecationWarning, stacklevel=2)
