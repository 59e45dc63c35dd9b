"""Deprecated path of :mod:`catalan.samplers.uniform` (moved in catalan 0.2.0; removed in 0.3.0).

Importing ``catalan.sampling`` warns (:class:`DeprecationWarning`) and gives the module
:mod:`catalan.samplers.uniform` itself; import from there, or the public names from :mod:`catalan`.
"""

from catalan._moved import moved_module

moved_module(__name__, "catalan.samplers.uniform")
