"""Tests of planning.maps.grid: GridMap construction, validation and value semantics."""

from __future__ import annotations

import copy
import dataclasses
import pickle

import numpy as np
import pytest

from planning import GridMap, MapError, MapFormatError


def test_defaults_and_shape() -> None:
    grid = GridMap.from_array(np.zeros((3, 5), dtype=bool))
    assert grid.start == (0, 0)
    assert grid.goal == (4, 2)
    assert grid.shape == (3, 5)
    assert (grid.width, grid.height) == (5, 3)
    assert grid.name == ""


def test_orientation_y_up() -> None:
    # blocked[y, x]: row 0 of the array is the bottom row y = 0.
    array = np.zeros((2, 3), dtype=bool)
    array[0, 2] = True  # x = 2, y = 0 (bottom-right)
    grid = GridMap.from_array(array, goal=(1, 1))
    assert not grid.is_free(2, 0)
    assert grid.is_free(2, 1)
    assert grid.is_free(0, 0)


@pytest.mark.parametrize("x, y", [(-1, 0), (0, -1), (3, 0), (0, 2)])
def test_is_free_outside_is_false(x: int, y: int) -> None:
    grid = GridMap.from_array(np.zeros((2, 3), dtype=bool))
    assert grid.is_free(x, y) is False


def test_array_is_copied_and_read_only() -> None:
    array = np.zeros((2, 2), dtype=bool)
    grid = GridMap.from_array(array)
    array[1, 0] = True
    assert not grid.blocked[1, 0]
    assert grid.blocked.flags.writeable is False
    with pytest.raises(ValueError, match="read-only"):
        grid.blocked[0, 1] = True
    assert grid.blocked.dtype == np.bool_


def test_frozen() -> None:
    grid = GridMap.from_array([[0, 0]])
    with pytest.raises(dataclasses.FrozenInstanceError):
        grid.name = "x"  # type: ignore[misc]


@pytest.mark.parametrize(
    "array",
    [
        np.array([[0, 1], [1, 0]]),
        np.array([[0.0, 1.0], [1.0, 0.0]]),
        [[False, True], [True, False]],
        np.array([[0, 1], [1, 0]], dtype=np.uint8),
    ],
)
def test_accepts_bool_and_zero_one(array: object) -> None:
    grid = GridMap.from_array(array, start=(0, 0), goal=(1, 1))
    assert grid.blocked.tolist() == [[False, True], [True, False]]


@pytest.mark.parametrize(
    "array, fragment",
    [
        (np.zeros(4), "2-D"),
        (np.zeros((2, 2, 2)), "2-D"),
        (np.zeros((0, 3)), "at least one cell"),
        (np.zeros((3, 0)), "at least one cell"),
        (np.array([[0, 2]]), r"got 2 at row y=0, column x=1"),
        (np.array([[0.0, 0.5]]), r"got 0.5"),
        (np.array([["a", "b"]]), "dtype"),
        (np.array([[None, None]], dtype=object), "dtype"),
    ],
)
def test_bad_arrays(array: np.ndarray, fragment: str) -> None:
    with pytest.raises(MapError, match=fragment):
        GridMap.from_array(array)


def test_any_relative_position_and_unchecked_default_corners() -> None:
    array = np.zeros((3, 3), dtype=bool)
    array[0, 0] = array[2, 2] = True
    grid = GridMap.from_array(array)  # both default corners blocked: the map still loads
    assert (grid.start, grid.goal) == ((0, 0), (2, 2))
    assert GridMap.from_array(array, start=(2, 1), goal=(0, 2)).goal == (0, 2)


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        ({"start": (1, 0)}, r"start \(1, 0\) is a blocked cell"),
        ({"goal": (1, 0)}, r"goal \(1, 0\) is a blocked cell"),
        ({"start": (3, 0)}, r"start \(3, 0\) is outside the map; x must be in 0..2"),
        ({"goal": (0, -1)}, r"goal \(0, -1\) is outside"),
        ({"start": (0,)}, r"start must be a pair of integers"),
        ({"goal": (1.5, 2)}, r"goal must be a pair of integers"),
        ({"goal": "ab"}, r"goal must be a pair"),
        ({"start": (True, 0)}, r"start must be a pair"),
        ({"name": 3}, r"name must be a str"),
    ],
)
def test_bad_start_goal(kwargs: dict[str, object], fragment: str) -> None:
    array = np.zeros((3, 3), dtype=bool)
    array[0, 1] = True
    with pytest.raises(MapError, match=fragment):
        GridMap.from_array(array, **kwargs)  # type: ignore[arg-type]


def test_numpy_integer_cells_become_python_ints() -> None:
    grid = GridMap.from_array(np.zeros((3, 3)), start=np.array([1, 0]), goal=(np.int64(2), 2))
    assert grid.start == (1, 0) and grid.goal == (2, 2)
    assert all(type(v) is int for v in grid.start + grid.goal)


def test_start_equal_goal_allowed() -> None:
    grid = GridMap.from_array([[0]])
    assert grid.start == grid.goal == (0, 0)


def test_equality_and_hash() -> None:
    rng = np.random.default_rng(5)
    array = rng.random((6, 7)) < 0.3
    array[0, 0] = array[-1, -1] = False
    a = GridMap.from_array(array, name="m")
    b = GridMap.from_array(array.copy(), name="m")
    assert a == b and hash(a) == hash(b)
    assert len({a, b}) == 1
    assert a != GridMap.from_array(array, name="other")
    flipped = array.copy()
    flipped[3, 3] = not flipped[3, 3]
    flipped[0, 0] = False
    assert a != GridMap.from_array(flipped, name="m")
    # same bytes, different shape
    assert GridMap.from_array(np.zeros((2, 3))) != GridMap.from_array(np.zeros((3, 2)))
    assert a != GridMap.from_array(array, name="m", goal=(0, 0))
    assert a != "m"


def test_pickle_and_copy_keep_the_array_read_only() -> None:
    grid = GridMap.from_text("#.\n..", name="x")
    for other in (pickle.loads(pickle.dumps(grid)), copy.deepcopy(grid), copy.copy(grid)):
        assert other == grid and hash(other) == hash(grid)
        assert other.blocked.flags.writeable is False
    corners = GridMap.from_text(".#\n#.")  # blocked default corners pickle too
    assert pickle.loads(pickle.dumps(corners)) == corners
    moved = GridMap.from_text("..\n..", start=(1, 0), goal=(0, 0))
    assert pickle.loads(pickle.dumps(moved)) == moved


def test_replace_revalidates() -> None:
    grid = GridMap.from_array([[0, 1], [0, 0]])
    assert dataclasses.replace(grid, goal=(0, 1)).goal == (0, 1)
    with pytest.raises(MapError):
        dataclasses.replace(grid, goal=(1, 0))


def test_format_error_is_map_error() -> None:
    assert issubclass(MapFormatError, MapError)
    assert issubclass(MapError, ValueError)


def test_repr_is_short() -> None:
    grid = GridMap.from_array(np.zeros((50, 50)), name="big")
    expected = "GridMap(width=50, height=50, start=(0, 0), goal=(49, 49), blocked=0, name='big')"
    assert repr(grid) == expected
