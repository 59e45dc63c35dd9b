"""Catalan combinatorics: the Catalan families as validated immutable objects, exact counts,
enumeration in documented orders, ranking, uniform and biased sampling, verified bijections,
statistics and drawings.

>>> import catalan
>>> catalan.count("dyck_path", 5)
42
>>> [str(t) for t in catalan.iterate("binary_tree", 2)]
['[.,[.,.]]', '[[.,.],.]']
>>> str(catalan.convert(catalan.parse("binary_tree", "[[.,.],.]"), "triangulation"))
'4-gon: 0-2'
>>> catalan.BinaryTrees(4)[7].to_dyck_path()
DyckPath((1, 1, 0, 1, 0, 0, 1, 0))

Every family has a Sage-style collection, ``catalan.<Plural>`` (``BinaryTrees``, ``DyckPaths``,
``DyckWords``, ...; :func:`catalan.family_sets.collection_names` lists them), looked up in the
family registry when asked for, so families registered later have one too.
"""

import sys
import types

from catalan._version import __version__
from catalan.bijections import (
    AUTOMORPHISMS,
    BIJECTIONS,
    Automorphism,
    Bijection,
    InvalidAreaSequence,
    InvalidRoute,
    UnknownAutomorphism,
    UnknownBijection,
    VerificationError,
    VerificationReport,
    area_sequence_to_dyck_path,
    bijection_graph,
    convert,
    draw_bijection_graph,
    dyck_path_to_area_sequence,
    kreweras_complement,
    lalanne_kreweras,
    register_automorphism,
    register_bijection,
    route,
    unregister_automorphism,
    unregister_bijection,
    verify,
    zeta_map,
)
from catalan.display.ascii_art import ascii_art
from catalan.display.drawing import draw, to_png, to_svg
from catalan.display.latex import to_latex
from catalan.errors import (
    ArgumentTypeError,
    CatalanError,
    IndexOutOfRange,
    InvalidArgument,
    InvalidObject,
    InvalidSeed,
    TooLarge,
    TooMuchWork,
    UnknownFamily,
    WrongFamily,
)
from catalan.facade import (
    FAMILIES,
    count,
    family_class,
    iterate,
    parse,
    register_family,
    unregister_family,
)
from catalan.families import (
    AreaSequence,
    Avoiding123Permutation,
    Avoiding132Permutation,
    Avoiding213Permutation,
    Avoiding312Permutation,
    Avoiding321Permutation,
    AvoidingPermutation,
    BinaryTree,
    CatalanObject,
    DyckPath,
    InvalidAvoiding123Permutation,
    InvalidAvoiding132Permutation,
    InvalidAvoiding213Permutation,
    InvalidAvoiding312Permutation,
    InvalidAvoiding321Permutation,
    InvalidAvoidingPermutation,
    InvalidBinaryTree,
    InvalidDyckPath,
    InvalidLatticePath,
    InvalidLukasiewiczWord,
    InvalidNoncrossingMatching,
    InvalidNoncrossingPartition,
    InvalidNonnestingMatching,
    InvalidNonnestingPartition,
    InvalidOrderedForest,
    InvalidOrderedTree,
    InvalidParallelogramPolyomino,
    InvalidParentheses,
    InvalidSegnerBracketing,
    InvalidTriangulation,
    InvalidYoungTableau,
    LatticePath,
    LukasiewiczWord,
    NoncrossingMatching,
    NoncrossingPartition,
    NonnestingMatching,
    NonnestingPartition,
    OrderedForest,
    OrderedTree,
    ParallelogramPolyomino,
    Parentheses,
    PatternAvoidingPermutation,
    SegnerBracketing,
    Triangulation,
    YoungTableau,
)
from catalan.family_sets import Family, SizedFamily, family
from catalan.lattices import (
    LATTICE_MAX_SIZE,
    LATTICES,
    Lattice,
    LatticeTooLarge,
    SizeMismatch,
    UnknownLattice,
    count_intervals,
    kreweras_join,
    kreweras_lattice,
    kreweras_leq,
    kreweras_meet,
    lattice,
    register_lattice,
    stanley_join,
    stanley_lattice,
    stanley_leq,
    stanley_meet,
    tamari_join,
    tamari_lattice,
    tamari_leq,
    tamari_meet,
    unregister_lattice,
)
from catalan.limits import get_memory_limit, get_work_limit, set_memory_limit, set_work_limit
from catalan.numbers import ballot_number, catalan_number, narayana_number
from catalan.orders.arrays import ArrayTooLarge, enumerate_array
from catalan.orders.gray import UnknownOrder, iter_binary_tree_rotations, iter_dyck_gray
from catalan.orders.ranking import rank, rank_array, unrank, unrank_array
from catalan.samplers.biased import LukasiewiczState, sample_lukasiewicz
from catalan.samplers.uniform import sample, sample_array
from catalan.statistics import (
    CARRIED,
    STATISTICS,
    DistributionTooCostly,
    IdentifyReport,
    InvalidStatisticValue,
    UnknownStatistic,
    distribution,
    generating_function,
    identify,
    narayana_polynomial,
    q_catalan,
    qt_catalan,
    register_statistic,
    statistic,
    unregister_statistic,
)

__all__ = [
    "AUTOMORPHISMS",
    "BIJECTIONS",
    "CARRIED",
    "FAMILIES",
    "LATTICES",
    "LATTICE_MAX_SIZE",
    "STATISTICS",
    "ArgumentTypeError",
    "ArrayTooLarge",
    "Automorphism",
    "AvoidingPermutation",
    "Bijection",
    "BinaryTree",
    "CatalanError",
    "CatalanObject",
    "DistributionTooCostly",
    "DyckPath",
    "Family",
    "IdentifyReport",
    "IndexOutOfRange",
    "InvalidAreaSequence",
    "InvalidArgument",
    "InvalidAvoidingPermutation",
    "InvalidBinaryTree",
    "InvalidDyckPath",
    "InvalidLatticePath",
    "InvalidLukasiewiczWord",
    "InvalidNoncrossingMatching",
    "InvalidNoncrossingPartition",
    "InvalidObject",
    "InvalidOrderedTree",
    "InvalidParentheses",
    "InvalidRoute",
    "InvalidSeed",
    "InvalidStatisticValue",
    "InvalidTriangulation",
    "InvalidYoungTableau",
    "Lattice",
    "LatticePath",
    "LatticeTooLarge",
    "LukasiewiczState",
    "LukasiewiczWord",
    "NoncrossingMatching",
    "NoncrossingPartition",
    "OrderedTree",
    "Parentheses",
    "SizeMismatch",
    "SizedFamily",
    "TooLarge",
    "TooMuchWork",
    "Triangulation",
    "UnknownAutomorphism",
    "UnknownBijection",
    "UnknownFamily",
    "UnknownLattice",
    "UnknownOrder",
    "UnknownStatistic",
    "VerificationError",
    "VerificationReport",
    "WrongFamily",
    "YoungTableau",
    "__version__",
    "area_sequence_to_dyck_path",
    "ascii_art",
    "ballot_number",
    "bijection_graph",
    "catalan_number",
    "convert",
    "count",
    "count_intervals",
    "distribution",
    "draw",
    "draw_bijection_graph",
    "dyck_path_to_area_sequence",
    "enumerate_array",
    "family",
    "family_class",
    "generating_function",
    "get_memory_limit",
    "get_work_limit",
    "identify",
    "iter_binary_tree_rotations",
    "iter_dyck_gray",
    "iterate",
    "kreweras_complement",
    "kreweras_join",
    "kreweras_lattice",
    "kreweras_leq",
    "kreweras_meet",
    "lalanne_kreweras",
    "lattice",
    "narayana_number",
    "narayana_polynomial",
    "parse",
    "q_catalan",
    "qt_catalan",
    "rank",
    "rank_array",
    "register_automorphism",
    "register_bijection",
    "register_family",
    "register_lattice",
    "register_statistic",
    "route",
    "sample",
    "sample_array",
    "sample_lukasiewicz",
    "set_memory_limit",
    "set_work_limit",
    "stanley_join",
    "stanley_lattice",
    "stanley_leq",
    "stanley_meet",
    "statistic",
    "tamari_join",
    "tamari_lattice",
    "tamari_leq",
    "tamari_meet",
    "to_latex",
    "to_png",
    "to_svg",
    "unrank",
    "unrank_array",
    "unregister_automorphism",
    "unregister_bijection",
    "unregister_family",
    "unregister_lattice",
    "unregister_statistic",
    "verify",
    "zeta_map",
]

__all__ += [  # issue 22: the new families
    "AreaSequence",
    "Avoiding123Permutation",
    "Avoiding132Permutation",
    "Avoiding213Permutation",
    "Avoiding312Permutation",
    "Avoiding321Permutation",
    "InvalidAvoiding123Permutation",
    "InvalidAvoiding132Permutation",
    "InvalidAvoiding213Permutation",
    "InvalidAvoiding312Permutation",
    "InvalidAvoiding321Permutation",
    "InvalidNonnestingMatching",
    "InvalidNonnestingPartition",
    "InvalidOrderedForest",
    "InvalidParallelogramPolyomino",
    "InvalidSegnerBracketing",
    "NonnestingMatching",
    "NonnestingPartition",
    "OrderedForest",
    "ParallelogramPolyomino",
    "PatternAvoidingPermutation",
    "SegnerBracketing",
]

# Installed plug-ins (entry-point group "catalan.families") load once catalan is whole, the first
# time the families are listed or a name is missed (catalan.plugins).
FAMILIES.enable_entry_points()

# The module paths that moved in 0.2.0, as attributes (``catalan.ranking``): importing the old path
# warns and gives the new module (:mod:`catalan._moved`).
_MOVED_MODULES = frozenset({"arrays", "biased_sampler", "drawing", "gray", "latex", "layout",
                            "paper_sampler", "ranking", "registry", "sampling"})


def __getattr__(name: str) -> object:
    if name in _MOVED_MODULES:
        import importlib

        return importlib.import_module(f"catalan.{name}")
    # The Sage-style collections (catalan.BinaryTrees), from the registry as it is now.
    from catalan.family_sets import collection_names, family_collection

    if name in collection_names():
        return family_collection(name)
    msg = f"module 'catalan' has no attribute {name!r}"
    raise AttributeError(msg)


def __dir__() -> list[str]:
    from catalan.family_sets import collection_names

    return sorted(set(globals()) | set(collection_names()))


class _Package(types.ModuleType):
    """catalan's module type: ``import catalan.ascii_art`` (the deprecated module path) must not
    replace the function :func:`catalan.ascii_art` with the module, as the import system does
    for a submodule it loads."""

    def __setattr__(self, name: str, value: object) -> None:
        if name == "ascii_art" and isinstance(value, types.ModuleType):
            return
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
