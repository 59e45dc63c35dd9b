"""Deprecated path of :mod:`catalan.samplers.biased` (moved in catalan 0.2.0; removed in 0.3.0).

Importing ``catalan.biased_sampler`` warns (:class:`DeprecationWarning`) and gives the module
:mod:`catalan.samplers.biased` itself; import from there, or the public names from :mod:`catalan`.
"""

from catalan._moved import moved_module

moved_module(__name__, "catalan.samplers.biased")
