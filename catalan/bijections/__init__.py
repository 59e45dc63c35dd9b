"""Named bijections between the Catalan families, the bijection graph, conversion and verification.

Every map is registered as a :class:`Bijection` (name, source, target, forward, inverse, cost,
convention, reference, default) in :data:`BIJECTIONS`, and the registry is the
:class:`networkx.DiGraph` returned by :func:`bijection_graph`. :func:`convert` composes the
cheapest chain of default bijections, or follows a named route; :func:`verify` checks every
bijection exhaustively for small sizes. The modules group the maps by theme:
:mod:`~catalan.bijections.words` (letter-by-letter recodings), :mod:`~catalan.bijections.trees`
(contour, preorder degrees, rotation, ``1L0R``/``1R0L``, dual tree) and
:mod:`~catalan.bijections.dyck` (matchings, tableaux, noncrossing partitions, stack sorting).

>>> import catalan
>>> t = catalan.OrderedTree.parse("[[[]][]]")
>>> str(catalan.convert(t, "noncrossing_partition"))
'{1,2},{3}'
>>> catalan.route("ordered_tree", "noncrossing_partition")
[('contour', 'ordered_tree', 'dyck_path'), ('biane', 'dyck_path', 'noncrossing_partition')]
"""

from catalan.bijections import dyck, trees, words
from catalan.bijections._graph import (
    BIJECTIONS,
    Bijection,
    InvalidRoute,
    UnknownBijection,
    bijection_graph,
    convert,
    draw_bijection_graph,
    freeze_builtin_bijections,
    register_bijection,
    route,
    unregister_bijection,
)
from catalan.bijections.verify import (
    BijectionCheck,
    Counterexample,
    VerificationError,
    VerificationReport,
    verify,
)

__all__ = [
    "BIJECTIONS",
    "Bijection",
    "BijectionCheck",
    "Counterexample",
    "InvalidRoute",
    "UnknownBijection",
    "VerificationError",
    "VerificationReport",
    "bijection_graph",
    "convert",
    "draw_bijection_graph",
    "dyck",
    "register_bijection",
    "route",
    "trees",
    "unregister_bijection",
    "verify",
    "words",
]

freeze_builtin_bijections()
