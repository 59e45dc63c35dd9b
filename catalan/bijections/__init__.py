"""Named bijections between the Catalan families, the bijection graph, conversion and verification.

Every map is registered as a :class:`Bijection` (name, source, target, forward, inverse, cost,
convention, reference, default) in :data:`BIJECTIONS`, and the registry is the
:class:`networkx.DiGraph` returned by :func:`bijection_graph`. :func:`convert` composes the
cheapest chain of default bijections, or follows a named route; :func:`verify` checks every
bijection exhaustively for small sizes. The modules group the maps by theme:
:mod:`~catalan.bijections.words` (letter-by-letter recodings), :mod:`~catalan.bijections.trees`
(contour, preorder degrees, rotation, ``1L0R``/``1R0L``, dual tree) and
:mod:`~catalan.bijections.dyck` (matchings, tableaux, noncrossing partitions, stack sorting). The
maps of a family onto itself (zeta map, Kreweras complement, involutions) are in
:mod:`~catalan.bijections.self_maps`, registered in :data:`AUTOMORPHISMS`
(:mod:`~catalan.bijections.automorphism_registry`).

>>> import catalan
>>> t = catalan.OrderedTree.parse("[[[]][]]")
>>> str(catalan.convert(t, "noncrossing_partition"))
'{1,2},{3}'
>>> catalan.route("ordered_tree", "noncrossing_partition")
[('contour', 'ordered_tree', 'dyck_path'), ('biane', 'dyck_path', 'noncrossing_partition')]
"""

from catalan.bijections import (
    area,
    bracketings,
    dyck,
    forests,
    nonnesting,
    patterns,
    polyominoes,
    self_maps,
    trees,
    words,
)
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
from catalan.bijections.automorphism_registry import (
    AUTOMORPHISMS,
    Automorphism,
    UnknownAutomorphism,
    freeze_builtin_automorphisms,
    register_automorphism,
    unregister_automorphism,
)
from catalan.bijections.self_maps import (
    InvalidAreaSequence,
    area_sequence_to_dyck_path,
    binary_tree_mirror,
    dyck_path_reverse,
    dyck_path_to_area_sequence,
    kreweras_complement,
    kreweras_complement_inverse,
    lalanne_kreweras,
    ordered_tree_mirror,
    zeta_map,
    zeta_map_inverse,
)
from catalan.bijections.verify import (
    BijectionCheck,
    Counterexample,
    VerificationError,
    VerificationReport,
    verify,
)

__all__ = [
    "AUTOMORPHISMS",
    "BIJECTIONS",
    "Automorphism",
    "Bijection",
    "BijectionCheck",
    "Counterexample",
    "InvalidAreaSequence",
    "InvalidRoute",
    "UnknownAutomorphism",
    "UnknownBijection",
    "VerificationError",
    "VerificationReport",
    "area",
    "area_sequence_to_dyck_path",
    "bijection_graph",
    "binary_tree_mirror",
    "bracketings",
    "convert",
    "draw_bijection_graph",
    "dyck",
    "dyck_path_reverse",
    "dyck_path_to_area_sequence",
    "forests",
    "kreweras_complement",
    "kreweras_complement_inverse",
    "lalanne_kreweras",
    "nonnesting",
    "ordered_tree_mirror",
    "patterns",
    "polyominoes",
    "register_automorphism",
    "register_bijection",
    "route",
    "self_maps",
    "trees",
    "unregister_automorphism",
    "unregister_bijection",
    "verify",
    "words",
    "zeta_map",
    "zeta_map_inverse",
]


def __getattr__(name: str) -> object:
    # The modules renamed in 0.2.0 (maps -> self_maps, automorphisms -> automorphism_registry):
    # importing the old path warns and gives the new module (catalan._moved).
    if name in ("maps", "automorphisms"):
        import importlib

        return importlib.import_module(f"catalan.bijections.{name}")
    msg = f"module 'catalan.bijections' has no attribute {name!r}"
    raise AttributeError(msg)


freeze_builtin_bijections()
freeze_builtin_automorphisms()
