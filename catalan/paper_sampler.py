"""Deprecated alias of :mod:`catalan.samplers.biased` (removed in catalan 0.3.0).

The module of Parque's biased sampler of Lukasiewicz words was named after the paper; it is now
:mod:`catalan.samplers.biased`, named for what it does. Importing this module warns
(:class:`DeprecationWarning`) and gives that module itself::

    from catalan.samplers.biased import sample_lukasiewicz   # instead of catalan.paper_sampler
"""

from catalan._moved import moved_module

moved_module(__name__, "catalan.samplers.biased")
