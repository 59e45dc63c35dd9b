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
"""

from catalan._version import __version__
from catalan.arrays import ArrayTooLarge, enumerate_array
from catalan.biased_sampler import LukasiewiczState, sample_lukasiewicz
from catalan.bijections import (
    BIJECTIONS,
    Bijection,
    InvalidRoute,
    UnknownBijection,
    VerificationError,
    VerificationReport,
    bijection_graph,
    convert,
    draw_bijection_graph,
    register_bijection,
    route,
    unregister_bijection,
    verify,
)
from catalan.drawing import draw
from catalan.errors import InvalidObject, TooLarge, UnknownFamily, WrongFamily
from catalan.families import (
    AvoidingPermutation,
    BinaryTree,
    CatalanObject,
    DyckPath,
    InvalidAvoidingPermutation,
    InvalidBinaryTree,
    InvalidDyckPath,
    InvalidLatticePath,
    InvalidLukasiewiczWord,
    InvalidNoncrossingMatching,
    InvalidNoncrossingPartition,
    InvalidOrderedTree,
    InvalidParentheses,
    InvalidTriangulation,
    InvalidYoungTableau,
    LatticePath,
    LukasiewiczWord,
    NoncrossingMatching,
    NoncrossingPartition,
    OrderedTree,
    Parentheses,
    Triangulation,
    YoungTableau,
)
from catalan.gray import UnknownOrder, iter_binary_tree_rotations, iter_dyck_gray
from catalan.limits import get_memory_limit, set_memory_limit
from catalan.numbers import ballot_number, catalan_number, narayana_number
from catalan.ranking import rank, rank_array, unrank, unrank_array
from catalan.registry import (
    FAMILIES,
    count,
    family_class,
    iterate,
    parse,
    register_family,
    unregister_family,
)
from catalan.sampling import sample, sample_array
from catalan.statistics import CARRIED, STATISTICS, UnknownStatistic, distribution, statistic

__all__ = [
    "BIJECTIONS",
    "CARRIED",
    "FAMILIES",
    "STATISTICS",
    "ArrayTooLarge",
    "AvoidingPermutation",
    "Bijection",
    "BinaryTree",
    "CatalanObject",
    "DyckPath",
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
    "InvalidTriangulation",
    "InvalidYoungTableau",
    "LatticePath",
    "LukasiewiczState",
    "LukasiewiczWord",
    "NoncrossingMatching",
    "NoncrossingPartition",
    "OrderedTree",
    "Parentheses",
    "TooLarge",
    "Triangulation",
    "UnknownBijection",
    "UnknownFamily",
    "UnknownOrder",
    "UnknownStatistic",
    "VerificationError",
    "VerificationReport",
    "WrongFamily",
    "YoungTableau",
    "__version__",
    "ballot_number",
    "bijection_graph",
    "catalan_number",
    "convert",
    "count",
    "distribution",
    "draw",
    "draw_bijection_graph",
    "enumerate_array",
    "family_class",
    "get_memory_limit",
    "iter_binary_tree_rotations",
    "iter_dyck_gray",
    "iterate",
    "narayana_number",
    "parse",
    "rank",
    "rank_array",
    "register_bijection",
    "register_family",
    "route",
    "sample",
    "sample_array",
    "sample_lukasiewicz",
    "set_memory_limit",
    "statistic",
    "unrank",
    "unrank_array",
    "unregister_bijection",
    "unregister_family",
    "verify",
]
