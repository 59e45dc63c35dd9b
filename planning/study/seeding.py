"""The seeds of a study: one root seed, one :class:`~numpy.random.SeedSequence` per cell.

For the root seed ``seed``, map name ``m``, method name ``h`` and run ``r`` (0-based) the cell's
sequence is::

    SeedSequence(seed, spawn_key=(name_key(m), name_key(h), r))

which is ``SeedSequence(seed, spawn_key=(name_key(m), name_key(h))).spawn(runs)[r]`` for any
``runs > r``: the pair's sequence spawns its runs, as :func:`planning.minimize_many` does. The
cell is exactly ``planning.plan(grid, method=h, rng=cell_seed(seed, m, h, r), ...)``: the
optimizer draws from the cell's sequence, the objective from its first child
(:func:`planning.planner.objective_seed`). The keys depend on names only, so a cell's results do
not depend on the order of the maps and methods, on which other maps and methods the study
holds, on the number of runs beyond it, on the workers or the executor, or on resuming.
"""

from __future__ import annotations

import hashlib

import numpy as np

__all__ = ["cell_seed", "name_key", "pair_seed", "paired_objective_seed", "reliability_seed"]

#: The method key of the objective seeds shared by all methods in a paired study.
PAIRED_KEY = "<paired>"


def name_key(name: str) -> int:
    """A stable 64-bit key for a map or method name: the first 8 bytes of its SHA-256.

    Examples
    --------
    >>> name_key("map01") == name_key("map01"), name_key("map01") == name_key("map02")
    (True, False)
    >>> 0 <= name_key("sade") < 2**64
    True
    """
    return int.from_bytes(hashlib.sha256(name.encode("utf-8")).digest()[:8], "big")


def pair_seed(seed: int, map_name: str, method: str) -> np.random.SeedSequence:
    """The sequence of a (map, method) pair; its ``spawn(runs)`` are the runs' sequences.

    Examples
    --------
    >>> s = pair_seed(2026, "map11", "sade")
    >>> s.spawn(3)[2].spawn_key == cell_seed(2026, "map11", "sade", 2).spawn_key
    True
    """
    return np.random.SeedSequence(seed, spawn_key=(name_key(map_name), name_key(method)))


def cell_seed(seed: int, map_name: str, method: str, run: int) -> np.random.SeedSequence:
    """The sequence of one cell (map, method, run); see the module docstring.

    Examples
    --------
    >>> cell_seed(1, "map01", "pso", 4).spawn_key[-1]
    4
    """
    return np.random.SeedSequence(seed, spawn_key=(name_key(map_name), name_key(method), run))


def paired_objective_seed(seed: int, map_name: str, run: int) -> np.random.SeedSequence:
    """The objective seed of run ``run`` of *every* method of a map in a paired study.

    ``SeedSequence(seed, spawn_key=(name_key(map), name_key("<paired>"), run, 0))``: the
    objective seed :func:`planning.planner.objective_seed` of a cell of the pseudo-method
    ``"<paired>"`` (not a valid method name, so it is no cell's own seed).

    Examples
    --------
    >>> paired_objective_seed(1, "map01", 3).spawn_key[-2:]
    (3, 0)
    """
    return np.random.SeedSequence(seed, spawn_key=(name_key(map_name), name_key(PAIRED_KEY),
                                                   run, 0))


def reliability_seed(seq: np.random.SeedSequence) -> np.random.SeedSequence:
    """The seed of a cell's reliability draws: the second child of the cell's sequence.

    The first child (spawn key ``... , 0``) seeds the objective; this one (``..., 1``) is used
    by nothing else, so the fresh draws are independent of the run.

    Examples
    --------
    >>> reliability_seed(cell_seed(1, "map01", "pso", 4)).spawn_key[-2:]
    (4, 1)
    """
    return np.random.SeedSequence(seq.entropy, spawn_key=(*seq.spawn_key, 1),
                                  pool_size=seq.pool_size)
