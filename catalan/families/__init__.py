"""The Catalan family classes, one module per kind of object, and the registry of families.

The registry (:data:`FAMILIES`, :func:`register_family`, :func:`family_class`) sits here, below
everything that accepts a family by name; the built-in families are registered below in the
order that :data:`FAMILIES` lists them. A new family is one module defining a
:class:`CatalanObject` subclass plus its registration (``@register_family`` on the class): see
the tutorial "Extending".
"""

from catalan.families._base import CatalanObject
from catalan.families._registry import (
    FAMILIES,
    family_class,
    freeze_builtin_families,
    register_family,
    unregister_family,
)
from catalan.families.area import AreaSequence, InvalidAreaSequence
from catalan.families.binary_tree import BinaryTree, InvalidBinaryTree
from catalan.families.bracketing import InvalidSegnerBracketing, SegnerBracketing
from catalan.families.forest import InvalidOrderedForest, OrderedForest
from catalan.families.noncrossing import (
    InvalidNoncrossingMatching,
    InvalidNoncrossingPartition,
    NoncrossingMatching,
    NoncrossingPartition,
)
from catalan.families.nonnesting import (
    InvalidNonnestingMatching,
    InvalidNonnestingPartition,
    NonnestingMatching,
    NonnestingPartition,
)
from catalan.families.ordered_tree import (
    InvalidLukasiewiczWord,
    InvalidOrderedTree,
    LukasiewiczWord,
    OrderedTree,
)
from catalan.families.patterns import (
    Avoiding123Permutation,
    Avoiding132Permutation,
    Avoiding213Permutation,
    Avoiding312Permutation,
    Avoiding321Permutation,
    InvalidAvoiding123Permutation,
    InvalidAvoiding132Permutation,
    InvalidAvoiding213Permutation,
    InvalidAvoiding312Permutation,
    InvalidAvoiding321Permutation,
    PatternAvoidingPermutation,
)
from catalan.families.permutation import AvoidingPermutation, InvalidAvoidingPermutation
from catalan.families.polyomino import InvalidParallelogramPolyomino, ParallelogramPolyomino
from catalan.families.tableau import InvalidYoungTableau, YoungTableau
from catalan.families.triangulation import InvalidTriangulation, Triangulation
from catalan.families.words import (
    DyckPath,
    InvalidDyckPath,
    InvalidLatticePath,
    InvalidParentheses,
    LatticePath,
    Parentheses,
)

__all__ = [
    "FAMILIES",
    "AreaSequence",
    "Avoiding123Permutation",
    "Avoiding132Permutation",
    "Avoiding213Permutation",
    "Avoiding312Permutation",
    "Avoiding321Permutation",
    "AvoidingPermutation",
    "BinaryTree",
    "CatalanObject",
    "DyckPath",
    "InvalidAreaSequence",
    "InvalidAvoiding123Permutation",
    "InvalidAvoiding132Permutation",
    "InvalidAvoiding213Permutation",
    "InvalidAvoiding312Permutation",
    "InvalidAvoiding321Permutation",
    "InvalidAvoidingPermutation",
    "InvalidBinaryTree",
    "InvalidDyckPath",
    "InvalidLatticePath",
    "InvalidLukasiewiczWord",
    "InvalidNoncrossingMatching",
    "InvalidNoncrossingPartition",
    "InvalidNonnestingMatching",
    "InvalidNonnestingPartition",
    "InvalidOrderedForest",
    "InvalidOrderedTree",
    "InvalidParallelogramPolyomino",
    "InvalidParentheses",
    "InvalidSegnerBracketing",
    "InvalidTriangulation",
    "InvalidYoungTableau",
    "LatticePath",
    "LukasiewiczWord",
    "NoncrossingMatching",
    "NoncrossingPartition",
    "NonnestingMatching",
    "NonnestingPartition",
    "OrderedForest",
    "OrderedTree",
    "ParallelogramPolyomino",
    "Parentheses",
    "PatternAvoidingPermutation",
    "SegnerBracketing",
    "Triangulation",
    "YoungTableau",
    "family_class",
    "register_family",
    "unregister_family",
]

for _cls in (DyckPath, Parentheses, LatticePath, OrderedTree, BinaryTree, Triangulation,
             LukasiewiczWord, NoncrossingPartition, NoncrossingMatching, AvoidingPermutation,
             YoungTableau, Avoiding123Permutation, Avoiding132Permutation, Avoiding213Permutation,
             Avoiding312Permutation, Avoiding321Permutation, OrderedForest, AreaSequence,
             SegnerBracketing, NonnestingPartition, NonnestingMatching, ParallelogramPolyomino):
    register_family(_cls)
del _cls
freeze_builtin_families()
