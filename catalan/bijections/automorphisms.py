"""Deprecated path of :mod:`catalan.bijections.automorphism_registry` (moved in catalan 0.2.0; removed in 0.3.0).

Importing ``catalan.bijections.automorphisms`` warns (:class:`DeprecationWarning`) and gives the module
:mod:`catalan.bijections.automorphism_registry` itself; import from there, or the public names from :mod:`catalan`.
"""

from catalan._moved import moved_module

moved_module(__name__, "catalan.bijections.automorphism_registry")
