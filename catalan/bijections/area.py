"""The bijection between Dyck paths and their area sequences (Catalan words). O(n)."""

from __future__ import annotations

from catalan.bijections._graph import Bijection, register_bijection
from catalan.families import AreaSequence, DyckPath

__all__ = ["area_sequence_to_dyck_path_object", "dyck_path_to_area_sequence_object"]


def dyck_path_to_area_sequence_object(path: DyckPath) -> AreaSequence:
    """The :class:`~catalan.AreaSequence` of a Dyck path: the height before each up step. O(n).

    Reference: Haglund, *The q,t-Catalan Numbers and the Space of Diagonal Harmonics*, AMS
    (2008), chapter 1; SageMath's ``DyckWord.to_area_sequence``.

    See Also
    --------
    area_sequence_to_dyck_path_object : the inverse.

    >>> str(dyck_path_to_area_sequence_object(DyckPath.parse("11010100")))
    '0,1,1,1'
    """
    return AreaSequence._from_dyck_word(path.steps)


def area_sequence_to_dyck_path_object(sequence: AreaSequence) -> DyckPath:
    """Inverse of :func:`dyck_path_to_area_sequence_object`: row i is an up step and then
    ``a_i + 1 - a_{i+1}`` down steps. O(n).

    >>> str(area_sequence_to_dyck_path_object(AreaSequence((0, 1, 1, 1))))
    '11010100'
    """
    return DyckPath._from_trusted(sequence._dyck_word())


register_bijection(Bijection(
    "area_rows", "dyck_path", "area_sequence", dyck_path_to_area_sequence_object,
    area_sequence_to_dyck_path_object, cost=1.0,
    convention="a_i = the height of the path before its i-th up step (whole cells of row i)",
    reference="Haglund, The q,t-Catalan Numbers (2008), ch. 1; SageMath DyckWord.to_area_sequence",
))
