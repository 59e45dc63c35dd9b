"""Bijections between the word families: Dyck paths, parentheses, lattice paths, Lukasiewicz words.

Each map is a letter-by-letter translation or a run-length recoding: one O(n) pass.
"""

from __future__ import annotations

from catalan._checks import expects
from catalan.bijections._graph import Bijection, register_bijection
from catalan.families import DyckPath, LatticePath, LukasiewiczWord, Parentheses
from catalan.families._preorder import dyck_to_lukasiewicz

__all__ = [
    "dyck_path_to_lattice_path",
    "dyck_path_to_parentheses",
    "lattice_path_to_dyck_path",
    "lattice_path_to_lukasiewicz_word",
    "lukasiewicz_word_to_lattice_path",
    "parentheses_to_dyck_path",
]

_dyck = DyckPath._from_trusted
_paren = Parentheses._from_trusted
_lattice = LatticePath._from_trusted
_luka = LukasiewiczWord._from_trusted
_TO_PAREN = str.maketrans("10", "()")
_TO_NE = str.maketrans("10", "NE")


@expects(DyckPath)
def dyck_path_to_parentheses(path: DyckPath) -> Parentheses:
    """Write each up step as ``(`` and each down step as ``)``. O(n).

    >>> str(dyck_path_to_parentheses(DyckPath.parse("110100")))
    '(()())'
    """
    return _paren(str(path).translate(_TO_PAREN))


@expects(Parentheses)
def parentheses_to_dyck_path(parens: Parentheses) -> DyckPath:
    """Inverse of :func:`dyck_path_to_parentheses`: ``(`` is an up step, ``)`` a down step.

    >>> str(parentheses_to_dyck_path(Parentheses("(())()")))
    '110010'
    """
    return _dyck(parens._dyck_word())


@expects(DyckPath)
def dyck_path_to_lattice_path(path: DyckPath) -> LatticePath:
    """Write each up step as ``N`` (north) and each down step as ``E`` (east). O(n).

    The Dyck path turned by 45 degrees: a point at height h after k steps becomes the lattice
    point ((k - h) / 2, (k + h) / 2), on or above the diagonal.

    >>> str(dyck_path_to_lattice_path(DyckPath.parse("110100")))
    'NNENEE'
    """
    return _lattice(str(path).translate(_TO_NE))


@expects(LatticePath)
def lattice_path_to_dyck_path(path: LatticePath) -> DyckPath:
    """Inverse of :func:`dyck_path_to_lattice_path`.

    >>> str(lattice_path_to_dyck_path(LatticePath("NENE")))
    '1010'
    """
    return _dyck(path._dyck_word())


@expects(LukasiewiczWord)
def lukasiewicz_word_to_lattice_path(word: LukasiewiczWord) -> LatticePath:
    """Parque's encoding: column x of the lattice path rises by ``t_x``, then the path steps east.

    The word ``t = (t_1, ..., t_{n+1})`` becomes ``N^{t_1} E N^{t_2} E ... N^{t_n} E``: after x
    east steps the path is at height ``t_1 + ... + t_x``, which is at least x because every proper
    prefix sum of ``t_i - 1`` is non-negative; the last entry ``t_{n+1} = 0`` is dropped. This is
    the paper's correspondence between ordered trees (via their preorder degrees) and lattice
    paths above the diagonal. O(n).

    References: V. Parque, "Learning obstacle-avoiding lattice paths using swarm heuristics:
    exploring the bijection to ordered trees" (the tuple t and its lattice path); Stanley,
    *Catalan Numbers* (2015).

    >>> str(lukasiewicz_word_to_lattice_path(LukasiewiczWord((2, 0, 1, 0))))
    'NNEENE'
    """
    return _lattice("".join("N" * d + "E" for d in word.degrees[:-1]))


@expects(LatticePath)
def lattice_path_to_lukasiewicz_word(path: LatticePath) -> LukasiewiczWord:
    """Inverse of :func:`lukasiewicz_word_to_lattice_path`: count the ``N`` before each ``E``.

    >>> lattice_path_to_lukasiewicz_word(LatticePath("NNEENE"))
    LukasiewiczWord((2, 0, 1, 0))
    """
    return _luka(dyck_to_lukasiewicz(path._dyck_word()))


register_bijection(Bijection(
    "parentheses", "dyck_path", "parentheses", dyck_path_to_parentheses, parentheses_to_dyck_path,
    cost=0.5,
    convention="up step = '(', down step = ')'",
    reference="Stanley, Catalan Numbers (2015); Deutsch, Dyck path enumeration (1999)",
))
register_bijection(Bijection(
    "north_east", "dyck_path", "lattice_path", dyck_path_to_lattice_path, lattice_path_to_dyck_path,
    cost=0.5,
    convention="up step = N, down step = E: the path turned by 45 degrees, above y = x",
    reference="Stanley, Catalan Numbers (2015); Deutsch, Dyck path enumeration (1999)",
))
register_bijection(Bijection(
    "parque_heights", "lukasiewicz_word", "lattice_path", lukasiewicz_word_to_lattice_path,
    lattice_path_to_lukasiewicz_word,
    cost=1.0,
    convention="column x rises by t_x: N^{t_1} E N^{t_2} E ... N^{t_n} E (the last entry, 0, dropped)",
    reference="Parque, Learning obstacle-avoiding lattice paths using swarm heuristics: exploring the bijection to ordered trees (the tuple t); Stanley, Catalan Numbers (2015)",
))
