"""Tests of planning.search.sight against the independent oracles (closed and clear models)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from planning.lattice.frame import Frame
from planning.maps.grid import GridMap
from planning.search.sight import SightMap, segments_clear, segments_free


def _load(name: str):
    spec = importlib.util.spec_from_file_location(name, Path(__file__).parents[1].joinpath(f"{name}.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_pathcheck = _load("_pathcheck")
_clearref = _load("_clearref")


@pytest.mark.parametrize("seed", range(40))
def test_free_against_the_cell_oracle(seed: int) -> None:
    rng = np.random.default_rng(seed)
    h, w = (int(v) for v in rng.integers(1, 8, size=2))
    blocked = rng.random((h, w)) < rng.uniform(0.0, 0.6)
    p = np.stack([rng.integers(-1, w + 1, 40), rng.integers(-1, h + 1, 40)], axis=1)
    q = np.stack([rng.integers(-1, w + 1, 40), rng.integers(-1, h + 1, 40)], axis=1)
    got = SightMap(blocked).free(p, q)
    expected = [_pathcheck.segment_collision(blocked, a, b) is None for a, b in zip(p, q, strict=True)]
    assert got.tolist() == expected


@pytest.mark.parametrize("seed", range(40))
def test_clear_against_the_brute_force(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    h, w = (int(v) for v in rng.integers(1, 7, size=2))
    blocked = rng.random((h, w)) < rng.uniform(0.0, 0.6)
    p = np.stack([rng.integers(-1, 2 * w + 1, 40), rng.integers(-1, 2 * h + 1, 40)], axis=1)
    q = np.stack([rng.integers(-1, 2 * w + 1, 40), rng.integers(-1, 2 * h + 1, 40)], axis=1)
    got = segments_clear(blocked, p, q)
    assert got.tolist() == [_clearref.clear(blocked, a, b) for a, b in zip(p, q, strict=True)]


def test_free_implies_clear() -> None:
    rng = np.random.default_rng(7)
    blocked = rng.random((9, 9)) < 0.3
    p = rng.integers(0, 9, size=(500, 2))
    q = rng.integers(0, 9, size=(500, 2))
    free = segments_free(blocked, p, q)
    assert free.any()
    assert segments_clear(blocked, 2 * p, 2 * q)[free].all()


def test_long_segments_in_blocks(monkeypatch: pytest.MonkeyPatch) -> None:
    """Many segments of mixed spans are split into blocks; the answers do not change."""
    import planning.search.sight as sight

    rng = np.random.default_rng(3)
    blocked = rng.random((30, 40)) < 0.05
    p = rng.integers(0, 30, size=(300, 2))
    q = rng.integers(0, 30, size=(300, 2))
    whole = SightMap(blocked).free(p, q), SightMap(blocked).clear(p, q)
    monkeypatch.setattr(sight, "_CHUNK", 50)
    small = SightMap(blocked).free(p, q), SightMap(blocked).clear(p, q)
    assert all((a == b).all() for a, b in zip(whole, small, strict=True))


@pytest.mark.parametrize("seed", range(10))
def test_agrees_with_the_frame_segment_model(seed: int) -> None:
    """One-column steps: the same answer as planning.lattice.frame's swept cells (segment model)."""
    rng = np.random.default_rng(50 + seed)
    blocked = rng.random((8, 6)) < 0.25
    blocked[0, 0] = blocked[-1, -1] = False
    frame = Frame.of(GridMap.from_array(blocked))
    sight = SightMap(frame.blocked)
    for x in range(1, frame.a + 1):
        table = frame.transition_matrix(x, "segment")
        for y0 in range(frame.b + 1):
            for y1 in range(y0, frame.b + 1):
                ends_free = not frame.blocked[y0, x - 1] and not frame.blocked[y1, x]
                expected = bool(table[y0, y1]) and ends_free
                assert bool(sight.free((x - 1, y0), (x, y1))[0]) == expected, (x, y0, y1)


def test_shapes_and_broadcasting() -> None:
    sight = SightMap(np.zeros((3, 3), dtype=bool))
    assert sight.free((0, 0), (2, 2)).shape == (1,)
    assert sight.free([[0, 0], [1, 1]], (2, 2)).shape == (2,)
    assert sight.free(np.zeros((0, 2), dtype=int), np.zeros((0, 2), dtype=int)).shape == (0,)
