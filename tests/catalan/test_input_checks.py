"""Regression tests for bad input, large sizes and memory found in review."""

import tracemalloc

import matplotlib.pyplot as plt
import numpy as np
import pytest

import catalan
from catalan.cli import main


@pytest.mark.parametrize("name", sorted(catalan.FAMILIES))
def test_first_object_of_a_large_size_needs_linear_memory(name):
    n = 2000
    tracemalloc.start()
    try:
        first = next(catalan.iterate(name, n))
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert first == catalan.unrank(name, n, 0)
    # O(n) memory (about 22 MB at most, mostly shared tables); the old prefix stack needed O(n^2):
    # about 1 GB at n = 5000, so about 160 MB here.
    assert peak < 60_000_000, f"{peak / 1e6:.0f} MB"


def test_cli_prints_numbers_of_any_length(capsys):
    assert main(["count", "dyck_path", "3000"]) == 0
    assert capsys.readouterr().out.strip() == str(catalan.catalan_number(3000))


@pytest.mark.parametrize("family, text", [
    ("lukasiewicz_word", "²,0,0"), ("lukasiewicz_word", "١,٠"), ("triangulation", "٤-gon: ٠-٢"),
    ("noncrossing_matching", "١-٢"), ("avoiding_permutation", "²,1"), ("young_tableau", "1 / ²"),
    ("noncrossing_partition", "{²}"),
])
def test_only_ascii_digits_are_numbers(family, text):
    with pytest.raises(catalan.InvalidObject):
        catalan.parse(family, text)


def test_numpy_integers_are_integers_and_floats_or_bools_are_not():
    assert catalan.AvoidingPermutation(np.array([2, 1])).values == (2, 1)
    assert catalan.Triangulation(np.int64(2), [(np.int64(0), np.int64(2))]).size == 2
    assert catalan.NoncrossingMatching([(np.int64(1), np.int64(2))]).size == 1
    assert catalan.YoungTableau([np.array([1]), np.array([2])]).size == 1
    assert type(catalan.DyckPath(np.array([1, 0])).steps[0]) is int
    for bad in (lambda: catalan.DyckPath([1.0, 0]), lambda: catalan.DyckPath(np.array([True, False])),
                lambda: catalan.BinaryTree.from_code([1.0, 0, 0]),
                lambda: catalan.LukasiewiczWord([np.True_, 0])):
        with pytest.raises(catalan.InvalidObject):
            bad()


def test_rank_array_refuses_stray_bits_and_float_rows():
    with pytest.raises(ValueError, match="bits above the 4 steps"):
        catalan.rank_array("dyck_path", 2, [0b11010])
    with pytest.raises(TypeError, match="integer or boolean"):
        catalan.rank_array("dyck_path", 1, [[1.0, 0.0]])


def test_route_names_a_missing_chain():
    class Lonely(catalan.DyckPath):
        __slots__ = ()
        family = "lonely_test_path"

    catalan.register_family(Lonely)
    try:
        with pytest.raises(catalan.InvalidRoute, match="no chain of default bijections"):
            catalan.route("lonely_test_path", "dyck_path")
    finally:
        catalan.unregister_family("lonely_test_path")


def test_cli_draw_needs_an_extension(tmp_path, capsys):
    target = tmp_path / "noext"
    assert main(["draw", "dyck_path", "1100", "-o", str(target)]) == 2
    assert "needs a suffix that names the format" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


def test_draw_rejects_bad_style_before_opening_a_figure():
    before = plt.get_fignums()
    with pytest.raises(TypeError, match="unknown style"):
        catalan.draw(catalan.DyckPath(), colour="red")
    assert plt.get_fignums() == before


def test_messages_stay_short_for_huge_objects():
    big = catalan.DyckPath((1, 0) * 50_000)
    with pytest.raises(catalan.UnknownFamily) as info:
        catalan.family_class(big)
    # the object is cut to 80 characters; the rest is the list of the registered families
    assert len(str(info.value)) < 160 + len(", ".join(catalan.FAMILIES))
    with pytest.raises(catalan.InvalidDyckPath) as info:
        catalan.DyckPath((1, 0) * 50_000 + (0,))
    assert len(str(info.value)) < 200
