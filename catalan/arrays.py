"""Deprecated path of :mod:`catalan.orders.arrays` (moved in catalan 0.2.0; removed in 0.3.0).

Importing ``catalan.arrays`` warns (:class:`DeprecationWarning`) and gives the module
:mod:`catalan.orders.arrays` itself; import from there, or the public names from :mod:`catalan`.
"""

from catalan._moved import moved_module

moved_module(__name__, "catalan.orders.arrays")
