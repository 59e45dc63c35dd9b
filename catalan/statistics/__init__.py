"""Statistics of the Catalan families, their distributions and generating functions.

A *statistic* maps each object of a family to a non-negative integer; :data:`STATISTICS` maps
each family name to its statistics by name (:mod:`~catalan.statistics.base`). The definitions
live in :mod:`~catalan.statistics.dyck` (Dyck paths, parentheses, lattice paths),
:mod:`~catalan.statistics.trees` (ordered and binary trees, Lukasiewicz words, triangulations),
:mod:`~catalan.statistics.permutations` and :mod:`~catalan.statistics.partitions`
(noncrossing partitions and matchings, tableaux). :data:`CARRIED`
(:mod:`~catalan.statistics.carried`) says which bijection carries which statistic;
:mod:`~catalan.statistics.recurrences` computes distributions in polynomial time and
:mod:`~catalan.statistics.distributions` chooses between them and enumeration;
:mod:`~catalan.statistics.identify` recognises a user's statistic.
"""

from catalan.statistics import dyck, partitions, patterns, permutations, sequences, trees
from catalan.statistics.base import (
    STATISTICS,
    InvalidStatisticValue,
    Statistic,
    UnknownStatistic,
    freeze_builtin_statistics,
    register_statistic,
    statistic,
    unregister_statistic,
)
from catalan.statistics.carried import CARRIED, RELATIONS, Carried, Relation, carried_from
from catalan.statistics.distributions import (
    ENUMERATION_LIMIT,
    Q_CATALAN_KINDS,
    VARIABLES,
    DistributionTooCostly,
    distribution,
    distribution_method,
    generating_function,
    joint_distribution,
    narayana_polynomial,
    q_catalan,
    qt_catalan,
)
from catalan.statistics.identify import IDENTIFY_MAX_N, IdentifyReport, Match, identify

__all__ = [
    "CARRIED",
    "ENUMERATION_LIMIT",
    "IDENTIFY_MAX_N",
    "Q_CATALAN_KINDS",
    "RELATIONS",
    "STATISTICS",
    "VARIABLES",
    "Carried",
    "DistributionTooCostly",
    "IdentifyReport",
    "InvalidStatisticValue",
    "Match",
    "Relation",
    "Statistic",
    "UnknownStatistic",
    "carried_from",
    "distribution",
    "distribution_method",
    "dyck",
    "generating_function",
    "identify",
    "joint_distribution",
    "narayana_polynomial",
    "partitions",
    "patterns",
    "permutations",
    "q_catalan",
    "qt_catalan",
    "register_statistic",
    "sequences",
    "statistic",
    "trees",
    "unregister_statistic",
]

freeze_builtin_statistics()
