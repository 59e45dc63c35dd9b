"""Parallelogram polyominoes and Dyck paths: peaks are the column heights, valleys the overlaps."""

from __future__ import annotations

from catalan.bijections._graph import Bijection, register_bijection
from catalan.families import DyckPath, ParallelogramPolyomino

__all__ = ["dyck_path_to_parallelogram_polyomino", "parallelogram_polyomino_to_dyck_path"]


def parallelogram_polyomino_to_dyck_path(polyomino: ParallelogramPolyomino) -> DyckPath:
    """The Dyck path that rises to the height of column 1, falls to the overlap of columns 1 and
    2 less one, rises to the height of column 2, ..., and falls to 0 after the last column.

    Semiperimeter n + 1 gives semilength n; columns become peaks. O(n).

    Reference: Delest and Viennot, Theoret. Comput. Sci. 34 (1984) (parallelogram polyominoes
    and Dyck words); Stanley, *Catalan Numbers* (2015).

    See Also
    --------
    dyck_path_to_parallelogram_polyomino : the inverse.

    >>> str(parallelogram_polyomino_to_dyck_path(ParallelogramPolyomino.parse("0..1 1..2")))
    '11001100'
    """
    return DyckPath._from_trusted(polyomino._dyck_word())


def dyck_path_to_parallelogram_polyomino(path: DyckPath) -> ParallelogramPolyomino:
    """Inverse of :func:`parallelogram_polyomino_to_dyck_path`: peak heights give the columns,
    valley heights (plus one) their overlaps.

    >>> str(dyck_path_to_parallelogram_polyomino(DyckPath.parse("110100")))
    '0..1 0..1'
    """
    return ParallelogramPolyomino._from_dyck_word(path.steps)


register_bijection(Bijection(
    "column_heights", "parallelogram_polyomino", "dyck_path",
    parallelogram_polyomino_to_dyck_path, dyck_path_to_parallelogram_polyomino, cost=1.0,
    convention="peak heights = column heights; valley heights = overlaps of neighbouring "
               "columns less one",
    reference="Delest and Viennot, Theoret. Comput. Sci. 34 (1984); Stanley, Catalan Numbers (2015)",
))
