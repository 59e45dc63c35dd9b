"""One root for every catalan exception, each also the builtin that matches its concern."""

import inspect
import sys

import pytest

import catalan
import catalan.bijections
import catalan.statistics

BUILTINS = (ValueError, TypeError, IndexError, AssertionError, MemoryError)


def _exceptions():
    """Every exception class defined in a loaded module of catalan (importing catalan loads all)."""
    found = {}
    for module_name, module in sorted(sys.modules.items()):
        if module_name != "catalan" and not module_name.startswith("catalan."):
            continue
        for obj in vars(module).values():
            if (inspect.isclass(obj) and issubclass(obj, BaseException)
                    and not issubclass(obj, Warning)  # (catalan.plugins.PluginWarning)
                    and obj.__module__.startswith("catalan") and not obj.__name__.startswith("_")):
                found[obj.__qualname__] = obj
    return sorted(found.items())


EXCEPTIONS = _exceptions()


def test_the_public_exceptions_are_found():
    names = {name for name, _ in EXCEPTIONS}
    assert {"CatalanError", "TooLarge", "LatticeTooLarge", "InvalidDyckPath", "WrongFamily",
            "VerificationError", "UnknownOrder"} <= names
    assert len(names) >= 29


@pytest.mark.parametrize("name, cls", EXCEPTIONS)
def test_every_exception_has_the_root_and_a_builtin(name, cls):
    assert issubclass(cls, catalan.CatalanError), f"{name} is not a CatalanError"
    assert cls is catalan.CatalanError or issubclass(cls, BUILTINS), f"{name} has no builtin base"


@pytest.mark.parametrize("name, cls", EXCEPTIONS)
def test_every_limit_is_one_too_large(name, cls):
    if "TooLarge" in name or "TooCostly" in name:
        assert issubclass(cls, catalan.TooLarge)
        assert issubclass(cls, ValueError) and issubclass(cls, MemoryError)


def test_raised_errors_are_caught_by_the_root_and_the_builtin():
    with pytest.raises(catalan.CatalanError):
        catalan.DyckPath.parse("10x")
    with pytest.raises(ValueError):
        catalan.family_class("dyck")
    with pytest.raises(MemoryError) as info:
        catalan.tamari_lattice(catalan.LATTICE_MAX_SIZE + 1)
    assert isinstance(info.value, catalan.TooLarge)
    with pytest.raises(TypeError) as info:
        catalan.statistic("dyck_path", "peaks")(catalan.BinaryTree.parse("[.,.]"))
    assert isinstance(info.value, catalan.CatalanError)


def test_bad_arguments_are_catalan_errors_and_builtins():
    with pytest.raises(catalan.InvalidArgument, match="n must be a non-negative integer"):
        catalan.count("dyck_path", -1)
    with pytest.raises(catalan.ArgumentTypeError, match="must be an integer"):
        catalan.count("dyck_path", 2.0)
    with pytest.raises(catalan.IndexOutOfRange, match="out of range"):
        catalan.unrank("dyck_path", 3, 5)
    assert issubclass(catalan.IndexOutOfRange, IndexError)
