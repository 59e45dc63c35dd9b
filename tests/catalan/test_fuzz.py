"""Fuzzing the catalan error contract: every parser, constructor and public entry point either
answers or raises one of the documented error types with a non-empty message.

The memory limit is lowered to 10 kB for the module, so every size drawn is either refused up
front or small enough to answer at once. Each target draws 16 times the profile's
``max_examples`` (960 under ``ci``, 16,000 under ``thorough``), 10 times for the targets fed
arbitrary nested values (600 and 10,000); ``ci`` is derandomized, so every run of the suite
replays the same inputs (new ones come from ``thorough`` and tests/test_fuzz_contract.py's random
seeds). The contract: :class:`ValueError` (the package's
subclasses, e.g. :class:`~catalan.InvalidObject`, :class:`~catalan.TooLarge`) for bad values,
:class:`TypeError` for wrong types, :class:`IndexError` for an index out of range (``unrank``); never an
``AttributeError``, ``OverflowError``, ``RecursionError``, ``MemoryError`` or a hang.
"""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import catalan
from catalan import FAMILIES
from catalan.cli import main

FUZZ = settings(max_examples=16 * settings.default.max_examples, deadline=None,
                suppress_health_check=list(HealthCheck))
FUZZ_JUNK = settings(max_examples=10 * settings.default.max_examples, deadline=None,
                     suppress_health_check=list(HealthCheck))
ERRORS = (ValueError, TypeError)

#: Anything a caller might pass: scalars of every type, nested lists and tuples of them.
scalars = (st.none() | st.booleans() | st.integers() | st.integers(-(2**70), 2**70)
           | st.floats() | st.text(max_size=8) | st.binary(max_size=4)
           | st.sampled_from([np.int64(3), np.float64(0.5), np.bool_(True), 2**64, -1, 0, 1]))
junk = st.recursive(scalars, lambda inner: st.lists(inner, max_size=6)
                    | st.tuples(inner, inner) | st.dictionaries(st.text(max_size=3), inner,
                                                               max_size=3), max_leaves=12)

#: Text that looks like the families' text forms: their characters, digits, separators.
ALPHABET = "()[].,-/{}: 0123456789UDNE+_#١²\n"
near_text = st.text(alphabet=ALPHABET, max_size=40) | st.text(max_size=20)
sizes = (st.integers(-3, 12) | st.integers(-(2**80), 2**80) | st.sampled_from([10**9, 2**63])
         | scalars)


@pytest.fixture(autouse=True, scope="module")
def small_memory_limit():
    """A 256 kB limit, so that every size the fuzzer draws is refused or quick to build (an
    object's estimate includes 128 KiB of cached tables, so a smaller limit refuses size 0)."""
    old = catalan.set_memory_limit(256_000)
    yield
    catalan.set_memory_limit(old)


def _check(error: BaseException, allowed: tuple[type[BaseException], ...] = ERRORS) -> None:
    assert isinstance(error, allowed), f"{type(error).__name__}: {error}"
    assert str(error).strip(), f"{type(error).__name__} without a message"


@FUZZ
@given(family=st.sampled_from(sorted(FAMILIES)), text=near_text)
def test_parse(family, text):
    try:
        obj = catalan.parse(family, text)
    except ERRORS as error:
        _check(error)
        return
    assert catalan.parse(family, str(obj)) == obj


@FUZZ_JUNK
@given(family=st.sampled_from(sorted(FAMILIES)), value=junk)
def test_parse_of_a_non_string(family, value):
    try:
        catalan.parse(family, value)
    except ERRORS as error:
        _check(error)


@FUZZ_JUNK
@given(family=st.sampled_from(sorted(FAMILIES)), args=st.lists(junk, max_size=2))
def test_constructors(family, args):
    cls = FAMILIES[family]
    try:
        obj = cls(*args)
    except ERRORS as error:
        _check(error)
        return
    assert type(obj).parse(str(obj)) == obj


@FUZZ
@given(family=st.sampled_from(sorted(FAMILIES)) | scalars, n=sizes, index=sizes)
def test_count_unrank_iterate_sample(family, n, index):
    for call in (lambda: catalan.count(family, n),
                 lambda: catalan.unrank(family, n, index),
                 lambda: next(iter(catalan.iterate(family, n, start=index, stop=None))),
                 lambda: next(iter(catalan.iterate(family, n, order="gray"))),
                 lambda: catalan.sample(family, n, rng=0, size=index)):
        try:
            call()
        except StopIteration:
            pass
        except (*ERRORS, IndexError) as error:
            _check(error, (*ERRORS, IndexError))


@FUZZ
@given(n=sizes, k=sizes)
def test_numbers_and_arrays(n, k):
    for call in (lambda: catalan.catalan_number(n), lambda: catalan.ballot_number(n, k),
                 lambda: catalan.narayana_number(n, k),
                 lambda: catalan.sample_array(n, rng=0, size=k),
                 lambda: catalan.enumerate_array("dyck_path", n),
                 lambda: catalan.sample_lukasiewicz(n, 1.0, rng=0, size=k)):
        try:
            call()
        except ERRORS as error:
            _check(error)


@FUZZ
@given(family=st.sampled_from(sorted(FAMILIES)), name=st.text(max_size=10) | scalars,
       other=st.sampled_from(sorted(FAMILIES)), n=st.integers(0, 4))
def test_statistics_and_convert(family, name, other, n):
    obj = catalan.unrank(other, n, 0)
    for call in (lambda: catalan.statistic(family, name)(obj),
                 lambda: catalan.convert(obj, family), lambda: catalan.convert(obj, name),
                 lambda: catalan.rank(name)):
        try:
            call()
        except ERRORS as error:
            _check(error)


WORDS = ["count", "list", "rank", "unrank", "sample", "convert", "verify", "--json", "--limit",
         "--order", "gray", "lex", "--count", "--seed", "--to", "--max-n", "dyck_path",
         "binary_tree", "triangulation", "3", "-1", "0", "99999999999999999999", "1_0", "١",
         "110100", "[.,.]", "x", ""]


@settings(max_examples=4 * settings.default.max_examples, deadline=None,
          suppress_health_check=list(HealthCheck))
@given(argv=st.lists(st.sampled_from(WORDS), min_size=1, max_size=6))
def test_cli(argv, capsys):
    if argv[0] == "verify" and "--max-n" in argv:  # keep verify small
        argv = ["verify", "--max-n", "2"]
    status = main(argv)
    captured = capsys.readouterr()
    assert status in (0, 1, 2)
    if status == 2:
        assert len(captured.err.strip().splitlines()) == 1 and "Traceback" not in captured.err
