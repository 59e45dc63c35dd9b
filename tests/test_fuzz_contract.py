"""A fuzz suite that can fail (issue 23, item 7): the error contract of both packages.

Every target either answers or raises an error of ours: an exception class of :mod:`catalan` or
:mod:`planning`, or a :class:`ValueError` / :class:`TypeError` raised by our own code (the
innermost frame of its traceback in one of the two packages) with a non-empty message. A
foreign exception (an ``AttributeError``, a ``TypeError`` or ``IndexError`` raised inside numpy,
sympy, networkx or CPython, a ``ZeroDivisionError``, ``OverflowError``, ``RuntimeError``, a
dependency's error) fails, and so does an example that runs past :data:`TIME_LIMIT` seconds
(CPU time, ``SIGPROF``, with a wall-clock backstop): a stall ends its target at once, reported
with its input and seed, unshrunk. The parsers are also held to what they accept: an accepted input
must mean what was generated (a header's ``+2`` or a scenario length ``nan`` is not a value).

Profiles (``FUZZ_PROFILE``):

- ``default``: randomized, a few hundred inputs a target class, seed printed on failure
  (``FUZZ_SEED=<seed>`` replays it); this is what ``make test`` runs.
- ``fixed``: the same sizes, derandomized (every run replays the same inputs).
- ``slow``: randomized, 50 times the default (by hand:
  ``FUZZ_PROFILE=slow .venv/bin/python -m pytest -p no:cacheprovider tests/test_fuzz_contract.py``).

Each example has a hard time bound (``FUZZ_TIME_LIMIT``, default 20 s: the machine is shared;
the slowest honest example takes well under a second).
"""

from __future__ import annotations

import dataclasses
import dis
import inspect
import io
import math
import os
import random
import re
import signal
import string
import sys
import time
import traceback
from collections.abc import Callable
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, seed, settings
from hypothesis import strategies as st

import catalan
import planning
from catalan.cli import main as catalan_main
from planning.cli import main as plan_main
from planning.maps.files import parse_movingai, read_scenarios

PROFILE = os.environ.get("FUZZ_PROFILE", "default")
if PROFILE not in ("default", "fixed", "slow"):  # pragma: no cover - a typo in the variable
    msg = f"FUZZ_PROFILE must be default, fixed or slow; got {PROFILE!r}"
    raise ValueError(msg)
SEED = int(os.environ.get("FUZZ_SEED", random.SystemRandom().randrange(2**32)))
TIME_LIMIT = float(os.environ.get("FUZZ_TIME_LIMIT", "20"))
#: The wall-clock bound of an example, in multiples of its CPU-time bound: wall time not spent
#: waiting for a core (a sleep, a wait for a lock or a child).
WALL_FACTOR = 1.5
#: The bound on all wall time, waits for a core included, in multiples of the CPU-time bound.
WALL_CAP = 10
SCALE = {"default": 1, "fixed": 1, "slow": 50}[PROFILE]
PACKAGES = tuple(str(Path(m.__file__).parent) for m in (catalan, planning))
COUNT = {"inputs": 0}
_RAISE = dis.opmap["RAISE_VARARGS"]
#: One pytest-xdist worker runs the whole module, in order (make test): the count of inputs
#: (test_zz_the_number_of_inputs, last) is that of every target. The seed is drawn once for all
#: workers in tests/conftest.py.
pytestmark = pytest.mark.xdist_group("fuzz_contract")


def fuzz(examples: int) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """The settings of a target: ``examples`` inputs a profile unit, randomized under SEED."""
    conf = settings(max_examples=examples * SCALE, deadline=None, database=None,
                    derandomize=PROFILE == "fixed", suppress_health_check=list(HealthCheck),
                    print_blob=True)

    def decorate(test: Callable[..., Any]) -> Callable[..., Any]:
        test = conf(test)
        return test if PROFILE == "fixed" else seed(SEED)(test)
    return decorate


class Stalled(BaseException):
    """An example that ran past the time bound.

    A :class:`BaseException`, for two reasons. Code under test that catches every
    ``Exception`` (``verify`` reports any failure of a map as a counterexample) does not
    swallow it. And hypothesis does not shrink it: it treats only ``Exception`` as a failure,
    so a stall ends the target at once with its input and seed in the message, instead of
    spending the time bound again on every shrinking step (a 40 s stall shrank for over
    200 s without a report).
    """


def _in_hook(frame: Any) -> bool:
    """Whether ``frame`` or a caller runs the unraisable hook :func:`time_bound` installs
    (through which pytest's, or any other in force, is called)."""
    while frame is not None:
        if frame.f_code.co_name == "fuzz_unraisable_hook":
            return True
        frame = frame.f_back
    return False


@contextmanager
def time_bound(what: str, limit: float | None = None):
    """Raise :class:`Stalled` in the block once it runs past ``limit`` (default TIME_LIMIT) s of CPU.

    CPU time of the process (``ITIMER_PROF``): on a shared machine at load 11 a 40-minute slow
    run saw a command-line example pass 20 s of wall time and not fail again. A wall-clock
    bound of :data:`WALL_FACTOR` times the limit catches what spends no CPU (a sleep, a wait);
    the time the main thread spent waiting for a core (its run-queue delay, from
    ``/proc/self/schedstat`` where there is one) does not count: at load 10 on two cores the
    first call of a numba kernel took 7 s of CPU and 40 s of wall time. All wall time is still
    bounded, at :data:`WALL_CAP` times the limit.

    The alarm repeats every 0.5 s after the first, and the block fails if it fired, on exit
    or with whatever error the interruption turned into: code under test that catches even a
    ``BaseException`` (a bare ``except:``) cannot swallow the interruption and run on unbounded.

    A finaliser (a ``__del__``, a weakref callback, a C library's callback into Python) is the
    one place the interruption cannot propagate: CPython hands an exception raised there to
    ``sys.unraisablehook``. Inside the block that hook drops a :class:`Stalled` (the block
    fails all the same; an interrupted numba compile callback surfaced later as numba's
    ``RuntimeError: no compiled object yet``), and the alarm never raises inside an unraisable
    hook: a repeat that fired while pytest's hook formatted the first one broke the hook
    ("Failed to process unraisable exception"). The next repeat, 0.5 s later, raises outside
    it. Nor does it raise in this function's own frame, so the timers are always switched off
    and the handlers restored.
    """
    limit = TIME_LIMIT if limit is None else limit
    clocks = {signal.SIGPROF: f"{limit} s of CPU time",
              signal.SIGALRM: f"{WALL_FACTOR * limit:g} s of wall time (a sleep or a wait)"}
    fired: list[str] = []
    here = sys._getframe().f_code
    previous_hook = sys.unraisablehook
    start, queued = time.monotonic(), _queued()

    def alarm(signum: int, frame: Any) -> None:
        if signum == signal.SIGALRM and not fired:
            wall = time.monotonic() - start
            if wall >= WALL_CAP * limit:
                clocks[signum] = f"{WALL_CAP * limit:g} s of wall time (the machine too loaded)"
            elif (spent := wall - (_queued() - queued)) < WALL_FACTOR * limit:  # load: wait on
                signal.setitimer(signal.ITIMER_REAL, max(WALL_FACTOR * limit - spent, 0.01), 0.5)
                return
        fired.append(f"{what} ran past {clocks[signum]} (FUZZ_SEED={SEED} replays it)")
        if frame is None or (frame.f_code is not here and not _in_hook(frame)):
            raise Stalled(fired[-1])

    def fuzz_unraisable_hook(unraisable: Any) -> None:
        if not isinstance(unraisable.exc_value, Stalled):  # a stall is reported by the block
            previous_hook(unraisable)
    old = signal.signal(signal.SIGPROF, alarm), signal.signal(signal.SIGALRM, alarm)
    sys.unraisablehook = fuzz_unraisable_hook
    signal.setitimer(signal.ITIMER_PROF, limit, 0.5)  # CPU time: a loaded machine is no stall
    signal.setitimer(signal.ITIMER_REAL, WALL_FACTOR * limit, 0.5)  # a sleep or a wait
    try:
        yield
    except Exception as error:
        if fired:  # what the interruption turned into: the stall is the cause
            became = f"{fired[0]}; the interruption became {type(error).__name__}: {error}"
            raise Stalled(became) from error
        raise
    finally:
        # ignore first: a handler already due could otherwise re-arm the wall timer after it
        # was switched off, and the default action restored below would end the process
        signal.signal(signal.SIGPROF, signal.SIG_IGN)
        signal.signal(signal.SIGALRM, signal.SIG_IGN)
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGPROF, old[0])
        signal.signal(signal.SIGALRM, old[1])
        sys.unraisablehook = previous_hook
    if fired:
        caught = f"{fired[0]}; the interruption was caught inside"
        raise Stalled(caught)


def _queued() -> float:
    """Seconds the main thread has waited for a core (Linux), or 0 where that is not known."""
    try:
        with open("/proc/self/schedstat", "rb") as stats:
            return int(stats.read().split()[1]) / 1e9
    except (OSError, IndexError, ValueError):
        return 0.0


def ours(error: BaseException) -> bool:
    """Whether ``error`` keeps the contract: our class, or a ValueError/TypeError we raised.

    "We raised" means a ``raise`` statement in one of our modules: the innermost frame is
    ours and the instruction it stopped at is a ``raise`` (read from the code object that ran,
    not from the source file on disk, which may have changed since it was imported). A
    ``TypeError`` from ``len(None)`` in our code, or one raised inside numpy's C code (which
    adds no frame), is foreign.
    """
    module = type(error).__module__.split(".")[0]
    if module in ("catalan", "planning"):
        return True
    if isinstance(error, OSError) and error.filename is not None:  # a missing file, a folder
        return True
    if type(error) not in (ValueError, TypeError, KeyError, IndexError):
        return False
    tb = _innermost(error)
    if tb is None:
        return False
    code = tb.tb_frame.f_code
    return code.co_filename.startswith(PACKAGES) and code.co_code[tb.tb_lasti] == _RAISE


def _innermost(error: BaseException) -> Any:
    """The innermost entry of ``error``'s traceback (where it was raised), or None."""
    tb = error.__traceback__
    while tb is not None and tb.tb_next is not None:
        tb = tb.tb_next
    return tb


def call(what: str, func: Callable[..., Any], *args: Any, **kwargs: Any) -> tuple[bool, Any]:
    """``(True, value)`` or ``(False, error)``; fail on a foreign error, a stall or no message.

    A call that does not fit the signature (a missing or unknown argument) is the caller's
    mistake, not a value: hypothesis drops it.
    """
    try:
        inspect.signature(func).bind(*args, **kwargs)
    except TypeError:
        assume(False)
    except ValueError:  # no signature (a builtin)
        pass
    COUNT["inputs"] += 1
    try:
        with time_bound(what):
            return True, func(*args, **kwargs)
    except Stalled as error:  # not shrunk (each step would take the bound): say the input here
        stalled = f"{error}\n  with args={args!r:.500} kwargs={kwargs!r:.500}"
        raise Stalled(stalled) from None
    except Exception as error:
        inner = _innermost(error)
        if isinstance(error, TypeError) and inner and inner.tb_frame.f_code.co_filename == __file__:
            assume(False)  # raised by the call itself (a wrapper's narrower signature)
        if not ours(error):  # the traceback is formatted only then: it reads the source files
            where = "".join(traceback.format_exception(error)[-3:])
            msg = (f"{what}: foreign {type(error).__name__}: {error}\n{where}"
                   f"(FUZZ_SEED={SEED} replays it)")
            raise AssertionError(msg) from None
        assert str(error).strip(), f"{what}: {type(error).__name__} without a message"
        return False, error


@pytest.fixture(autouse=True, scope="module")
def small_limits():
    """A 256 kB memory limit and a work limit of about 5 s (a quarter of the time bound), so
    that every size drawn is refused up front or answered at once, and a work estimate that is
    not an upper bound runs past the time bound."""
    old = catalan.set_memory_limit(256_000)
    old_work = catalan.set_work_limit(5 * 10**9)
    yield
    catalan.set_memory_limit(old)
    catalan.set_work_limit(old_work)


@pytest.mark.parametrize("catch_all", [Exception, BaseException])
def test_a_stall_is_not_swallowed_by_the_code_under_test(catch_all: type) -> None:
    caught = []

    def swallowing() -> int:  # a loop that reports every failure and goes on
        while len(caught) < 3:
            try:
                sum(range(10**7))
            except catch_all as error:  # a bare ``except:`` is the BaseException case
                caught.append(error)
        return len(caught)
    with pytest.raises(Stalled, match=r"swallowing ran past 0\.2 s"), time_bound("swallowing", 0.2):
        swallowing()
    # ``except Exception`` never sees it; a catch-all that does is interrupted again 0.5 s on
    assert (len(caught) == 0) == (catch_all is Exception)


def _spin(seconds: float) -> None:
    """Run Python bytecode (where a signal handler can run) for ``seconds`` of CPU."""
    end = time.process_time() + seconds
    while time.process_time() < end:
        pass


@contextmanager
def _unraisable_hook(hook: Callable[[Any], None]):
    previous, sys.unraisablehook = sys.unraisablehook, hook
    try:
        yield
    finally:
        sys.unraisablehook = previous


def test_a_stall_in_a_finaliser_fails_the_block_not_the_unraisable_hook() -> None:
    class Slow:
        def __del__(self) -> None:
            _spin(60)  # a stall where no exception can propagate

    seen: list[Any] = []
    with _unraisable_hook(seen.append), pytest.raises(Stalled, match="caught inside"), \
            time_bound("a finaliser", 0.2):
        Slow()
    assert seen == []  # not a stray "exception ignored in" warning: the block reports it


def test_the_repeating_alarm_never_breaks_an_unraisable_hook() -> None:
    class Failing:
        def __del__(self) -> None:
            msg = "in a finaliser"
            raise ValueError(msg)

    done: list[Any] = []

    def slow_hook(unraisable: Any) -> None:  # pytest's formats a traceback: a slow moment
        _spin(0.8)  # past the bound and a repeat of the alarm
        done.append(unraisable.exc_value)
    with _unraisable_hook(slow_hook), pytest.raises(Stalled, match="caught inside"), \
            time_bound("a slow hook", 0.1):
        Failing()
    assert [type(e) for e in done] == [ValueError]  # the hook ran to its end, uninterrupted


def test_a_stall_is_reported_at_once_without_shrinking(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(globals(), "TIME_LIMIT", 0.1)
    runs: list[int] = []

    def spin(x: int) -> int:
        while x > 10:
            x += 1
        return x

    @fuzz(20)
    @given(x=st.integers(0, 10**6))
    def target(x: int) -> None:
        runs.append(x)
        call("spin", spin, x)
    with pytest.raises(Stalled) as info:
        target()
    assert runs[-1] > 10 and sum(x > 10 for x in runs) == 1  # the first stall ends the target
    clock = r"(0\.1 s of CPU time|0\.15 s of wall time \(a sleep or a wait\))"  # a loaded machine
    assert re.fullmatch(rf"spin ran past {clock} \(FUZZ_SEED={SEED} replays it\)\n"
                        rf"  with args=\({runs[-1]},\) kwargs=\{{\}}", str(info.value))


def test_a_sleep_is_a_stall_of_wall_time() -> None:
    with pytest.raises(Stalled, match=r"a sleep ran past 0\.15 s of wall time"), \
            time_bound("a sleep", 0.1):
        time.sleep(5)


def test_waiting_for_a_core_is_not_a_stall_but_all_wall_time_is_bounded(
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(globals(), "_queued", time.monotonic)  # as if every second were a wait
    with time_bound("a loaded machine", 0.1):  # 0.15 s of wall time would be a stall
        time.sleep(0.5)
    with pytest.raises(Stalled, match=r"ran past 1 s of wall time \(the machine too loaded\)"), \
            time_bound("a loaded machine", 0.1):
        time.sleep(5)


def test_an_interruption_turned_into_another_error_is_a_stall() -> None:
    with pytest.raises(Stalled, match=r"spun ran past .*; the interruption became "
                                      r"ValueError: a counterexample"), time_bound("spun", 0.1):
        try:
            _spin(5)
        except Stalled:  # as a catch-all that reports and goes on, or a broken library state
            msg = "a counterexample"
            raise ValueError(msg) from None


@pytest.mark.parametrize(("where", "body", "expected"), [
    (PACKAGES[0], "raise ValueError('ours')", True),
    (PACKAGES[1], "raise TypeError('ours')", True),
    (PACKAGES[0], "return len(None)", False),  # a TypeError in our code, not raised by us
    ("/elsewhere", "raise ValueError('theirs')", False)])
def test_ours_reads_the_instruction_that_ran_not_the_file_on_disk(where: str, body: str,
                                                                  expected: bool) -> None:
    namespace: dict[str, Any] = {}  # no such file: the source line cannot be read back
    exec(compile(f"def probe():\n    {body}\n", f"{where}/_not_on_disk.py", "exec"), namespace)
    with pytest.raises((ValueError, TypeError)) as info:
        namespace["probe"]()
    assert ours(info.value) is expected


# -- values of every kind ----------------------------------------------------------------------
scalars = (st.none() | st.booleans() | st.integers(-5, 40) | st.integers(-(2**70), 2**70)
           | st.floats() | st.text(max_size=6) | st.binary(max_size=3)
           | st.sampled_from([np.int64(3), np.float64(0.5), np.bool_(True), 10**400, 10**9, -1,
                              0, 1, 2, "dyck_path", "area", "tamari", "x:3", 1e308, math.nan]))
junk = st.recursive(scalars, lambda inner: st.lists(inner, max_size=4)
                    | st.tuples(inner, inner) | st.dictionaries(st.text(max_size=2), inner,
                                                               max_size=2)
                    | st.frozensets(st.integers(-3, 3), max_size=3), max_leaves=8)
#: The largest size of the objects drawn.
SMALL = 5
objects = st.builds(lambda fam, n, k: catalan.unrank(fam, n, k % catalan.count(fam, n)),
                    st.sampled_from(sorted(catalan.FAMILIES)), st.integers(0, SMALL),
                    st.integers(0, 10**6))
arguments = junk | objects | st.sampled_from(sorted(catalan.FAMILIES))
#: Public functions whose whole purpose is to run long or change global state.
SKIP = {"set_memory_limit", "set_work_limit", "register_family", "unregister_family", "register_bijection",
        "unregister_bijection", "register_automorphism", "unregister_automorphism",
        "register_lattice", "unregister_lattice", "register_optimizer", "unregister_optimizer",
        "draw", "draw_bijection_graph", "draw_map", "load_study", "benchmark_maps",
        "benchmark_map_descriptions"}


def _public(pkg: Any) -> list[str]:
    return [n for n in pkg.__all__ if n not in SKIP and callable(getattr(pkg, n))
            and not inspect.isclass(getattr(pkg, n))]


@fuzz(30)
@given(name=st.sampled_from(_public(catalan)), args=st.lists(arguments, max_size=3),
       kwargs=st.dictionaries(st.sampled_from(["n", "via", "size", "rng", "order", "variables",
                                               "max_objects", "dpi", "start", "stop"]),
                              arguments, max_size=2))
def test_every_public_catalan_function(name: str, args: list, kwargs: dict) -> None:
    call(f"catalan.{name}(*{args!r:.200}, **{kwargs!r:.200})", getattr(catalan, name), *args,
         **kwargs)


TINY = planning.GridMap.from_text("....\n.#..\n....")


@fuzz(8)
@given(name=st.sampled_from(_public(planning)), args=st.lists(junk, max_size=2),
       kwargs=st.dictionaries(st.sampled_from(["start", "goal", "budget", "legs", "collision",
                                               "method", "size", "rng", "bounds", "x0",
                                               "options", "seed", "popsize"]),
                              junk, max_size=3))
def test_every_public_planning_function(name: str, args: list, kwargs: dict) -> None:
    func = getattr(planning, name)
    if name in ("minimize", "minimize_many"):
        args = [lambda x: 0.0, *args]
        kwargs.setdefault("budget", 5) if "options" not in kwargs else None
    elif name not in ("read_scenarios", "scenario_at", "check_scenario_sizes"):
        args = [TINY, *args]
    if isinstance(kwargs.get("budget"), int) and not isinstance(kwargs["budget"], bool):
        kwargs["budget"] = min(kwargs["budget"], 20)
    call(f"planning.{name}(*{args!r:.200}, **{kwargs!r:.200})", func, *args, **kwargs)


# -- the maps, conversions and statistics refuse another family (item 1) ------------------------
@fuzz(40)
@given(obj=objects, target=st.sampled_from(sorted(catalan.FAMILIES)),
       stat=st.sampled_from([(f, s) for f, d in catalan.STATISTICS.items() for s in d]))
def test_statistics_and_conversions_of_any_object(obj: Any, target: str, stat: tuple) -> None:
    ok, value = call(f"statistic{stat}({obj!r})", catalan.statistic(*stat), obj)
    assert ok == (obj.family == stat[0]), f"{stat} of a {obj.family}: {value!r}"
    ok, image = call(f"convert({obj!r}, {target})", catalan.convert, obj, target)
    assert ok and image.family == target and catalan.convert(image, obj.family) == obj


@fuzz(20)
@given(family=st.sampled_from(sorted(catalan.FAMILIES)), n=st.integers(-2, 6) | scalars,
       stats=st.lists(st.sampled_from(["area", "peaks", "height", "leaves", "blocks", "bogus"]),
                      min_size=1, max_size=2), variables=st.none() | st.lists(scalars, max_size=2))
def test_distributions_and_generating_functions(family: str, n: Any, stats: list,
                                                variables: Any) -> None:
    call("distribution", catalan.distribution, family, stats[0], n)
    call("generating_function", catalan.generating_function, family, stats, n,
         variables=variables)


@fuzz(10)
@given(family=st.sampled_from(sorted(catalan.FAMILIES)), values=junk)
def test_identify(family: str, values: Any) -> None:
    call("identify", catalan.identify, values, family)


@fuzz(10)
@given(name=st.sampled_from(["tamari", "stanley", "kreweras", "bogus", 3]), n=st.integers(-1, 5)
       | scalars, a=objects | junk, b=objects | junk)
def test_lattices(name: Any, n: Any, a: Any, b: Any) -> None:
    call("lattice", catalan.lattice, name, n)
    for func in (catalan.tamari_leq, catalan.stanley_meet, catalan.kreweras_join):
        call(func.__name__, func, a, b)
    call("count_intervals", catalan.count_intervals, a)


@fuzz(60)
@given(obj=objects | junk, dpi=st.sampled_from([None] * 6 + [1, 9, 50, 1e6, True, "x", -3,
                                                             math.nan]),
       family=st.sampled_from(sorted(catalan.FAMILIES)), rank=st.integers(0, 10**6))
def test_display(obj: Any, dpi: Any, family: str, rank: int) -> None:
    call("ascii_art", catalan.ascii_art, obj)
    call("to_latex", catalan.to_latex, obj)
    if dpi is not None:  # a rendering costs a tenth of a second: one example in four
        call("to_png", catalan.to_png, obj, dpi=dpi)
    # and one object of each small size of a drawn family: a drawn size alone misses one size
    # for a whole run now and then (a stall injected at size 5 once passed 60 examples)
    for n in range(SMALL + 1):
        small = catalan.unrank(family, n, rank % catalan.count(family, n))
        for func in (catalan.ascii_art, catalan.to_latex):
            ok, _ = call(f"{func.__name__}({small!r})", func, small)
            assert ok, f"{func.__name__} refused a size-{n} {family}"


# -- minimize's driver never evaluates a bad point (item 1) ------------------------------------
@fuzz(15)
@given(method=st.sampled_from(sorted(planning.OPTIMIZERS)),
       low=st.floats(-1e100, 1e100) | st.floats(-1e308, 1e308),
       width=st.floats(1e-300, 1e100) | st.floats(1e-300, 1e308),
       x0=st.none() | st.lists(st.floats() | st.integers(-(10**400), 10**400), max_size=2))
def test_minimize_evaluates_only_finite_points_inside_the_bounds(method: str, low: float,
                                                                 width: float, x0: Any) -> None:
    high = low + width
    seen: list[np.ndarray] = []

    def fun(x: np.ndarray) -> float:
        seen.append(np.array(x, dtype=float))
        return float(np.sum(x))

    ok, res = call("minimize", planning.minimize, fun, x0, bounds=[(low, high)], method=method,
                   options={"maxfev": 25}, rng=0)
    for x in [*seen, *([res.x] if ok else [])]:
        assert np.isfinite(x).all() and (low <= x).all() and (x <= high).all(), x


# -- parsers: valid by construction, accepted only for what they mean (items 4, 7) --------------
ASCII_BLANKS = " \t"
ODD_BLANKS = ["\u00a0", "\u3000", "\x0b", "\x0c", "\u2028", "\x85", "\u2009"]
ODD_DIGITS = ["\u0663", "\u00b2", "\uff13", "+", "_", "-", ".0", "e0", "0x"]
#: Spellings of a number that are not a non-negative decimal in ASCII (or not finite).
BAD_NUMBERS = ["nan", "NaN", "inf", "Infinity", "-0", "-1", "+1", "1e400", "1_0", "0x1", "1,5",
               "\u0663", "\uff11"]


def _mutate(text: str, data: st.DataObject) -> str:
    """``text`` with one odd character inserted (a non-ASCII blank or digit, a sign...).

    Half the time next to a digit, where a lax number parser would take it.
    """
    digits = [i for i, c in enumerate(text) if c.isdigit()]
    near = st.sampled_from(digits).flatmap(lambda i: st.sampled_from([i, i + 1]))
    where = data.draw(near | st.integers(0, len(text)) if digits else st.integers(0, len(text)))
    odd = data.draw(st.sampled_from([ODD_BLANKS, ODD_DIGITS[:3], ODD_DIGITS[3:]]).flatmap(
        st.sampled_from))  # a blank, a digit or a sign-like character, each a third of the time
    return text[:where] + odd + text[where:]


def _next_to_a_digit(text: str, data: st.DataObject, odd: str) -> str:
    """``text`` with ``odd`` inserted just before or after one of its digits."""
    digits = [i for i, c in enumerate(text) if c.isdigit()]
    where = data.draw(st.sampled_from(digits)) + data.draw(st.sampled_from([0, 1]))
    return text[:where] + odd + text[where:]


def _movingai(blocked: np.ndarray, sep: str) -> str:
    rows = "\n".join("".join("@" if b else "." for b in row) for row in blocked[::-1])
    h, w = blocked.shape
    return f"type octile\nheight{sep}{h}\nwidth{sep}{w}\nmap\n{rows}\n"


grids = st.tuples(st.integers(1, 6), st.integers(1, 6), st.integers(0, 2**36)).map(
    lambda t: np.random.default_rng(t[2]).random((t[0], t[1])) < 0.3)


@fuzz(60)
@given(blocked=grids, sep=st.text(alphabet=ASCII_BLANKS, min_size=1, max_size=3),
       data=st.data())
def test_movingai_accepts_exactly_what_it_means(blocked: np.ndarray, sep: str,
                                                data: st.DataObject) -> None:
    text = _movingai(blocked, sep)
    ok, parsed = call("parse_movingai", parse_movingai, text)
    assert ok and np.array_equal(parsed, blocked), "a valid map was refused or misread"
    header, body = text.split("map\n", 1)
    # one drawn insertion, and every odd character next to a drawn digit: hypothesis draws the
    # first choices of a list far more often, so a drawn character alone may miss one for a run
    headers = [_mutate(header, data)] + [_next_to_a_digit(header, data, odd)
                                         for odd in ODD_BLANKS + ODD_DIGITS]
    for mutated in headers:
        odd = mutated + "map\n" + body
        ok, parsed = call("parse_movingai", parse_movingai, odd)
        if ok:  # an odd character may only land where it changes nothing: it must not
            msg = f"accepted a header with an odd character: {odd!r}"
            raise AssertionError(msg)


def _scen_line(h: int, w: int, cells: tuple[int, int, int, int], length: str) -> list[str]:
    sx, sy, gx, gy = cells
    return ["0", "m.map", str(w), str(h), str(sx), str(sy), str(gx), str(gy), length]


@fuzz(50)
@given(h=st.integers(1, 30), w=st.integers(1, 30), data=st.data(),
       length=st.floats(0, 1e6) | st.integers(0, 10**6))
def test_scenarios_accept_exactly_what_they_mean(h: int, w: int, data: st.DataObject,
                                                 length: float, tmp_path_factory) -> None:
    cells = (data.draw(st.integers(0, w - 1)), data.draw(st.integers(0, h - 1)),
             data.draw(st.integers(0, w - 1)), data.draw(st.integers(0, h - 1)))
    fields = _scen_line(h, w, cells, repr(float(length)) if isinstance(length, float)
                        else str(length))
    path = tmp_path_factory.mktemp("scen") / "m.scen"
    path.write_text("version 1\n" + "\t".join(fields) + "\n", encoding="utf-8")
    ok, parsed = call("read_scenarios", read_scenarios, path)
    assert ok, f"a valid scenario was refused: {parsed}"
    [s] = parsed
    assert (s.width, s.height, s.optimal_length) == (w, h, float(length))
    assert (s.start_x, s.goal_x) == (cells[0], cells[2])
    # a drawn field, then the length, each with a drawn odd character and every odd spelling:
    # hypothesis draws the first choices of a list far more often, so a spelling drawn alone
    # may not come up in a run (a length accepting "nan" passed 150 examples once)
    for k in (data.draw(st.integers(2, 7)), 8):
        for bad in [_mutate(fields[k], data), *BAD_NUMBERS, fields[k] + "\u00a0"]:
            odd = [*fields[:k], bad, *fields[k + 1:]]
            path.write_text("version 1\n" + "\t".join(odd) + "\n", encoding="utf-8")
            ok, parsed = call("read_scenarios", read_scenarios, path)
            if ok:
                value = dataclasses.astuple(parsed[0])[k]
                decimal = r"(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"  # 3, 3., .5, 1e3
                assert k == 8 and re.fullmatch(decimal, bad) and math.isfinite(value), (
                    f"accepted field {k} as {value!r} from {bad!r}")


# -- the command lines: one line, the documented codes, never a traceback (item 5) -------------
def _run_cli(main: Callable[[list[str]], int], argv: list[str]) -> tuple[int, str, str]:
    """Exit code, stdout and stderr of one command, with no progress lines on stderr (a
    ``verify`` that passed its line interval on a loaded machine wrote two, which are not an
    error's lines; the progress reports are tested in their own files)."""
    out, err = io.StringIO(), io.StringIO()
    interval = os.environ.get("CATALAN_PROGRESS_INTERVAL")
    os.environ["CATALAN_PROGRESS_INTERVAL"] = "1e9"
    try:
        with redirect_stdout(out), redirect_stderr(err):
            code = main(argv)
    finally:
        if interval is None:
            del os.environ["CATALAN_PROGRESS_INTERVAL"]
        else:
            os.environ["CATALAN_PROGRESS_INTERVAL"] = interval
    return code, out.getvalue(), err.getvalue()


def test_the_command_lines_run_without_progress_lines(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CATALAN_PROGRESS_INTERVAL", "0")  # a line on every update
    code, out, err = _run_cli(catalan_main, ["verify", "--max-n", "2"])
    assert (code, err) == (0, "") and out
    assert os.environ["CATALAN_PROGRESS_INTERVAL"] == "0"  # restored


words = st.text(alphabet=string.ascii_letters + string.digits + "-_,.:()[]{} " + "".join(
    ODD_BLANKS + ODD_DIGITS), max_size=12)
CATALAN_COMMANDS = ["count", "list", "rank", "unrank", "sample", "convert", "verify",
                    "distribution", "identify", "--help-x"]


@fuzz(40)
@given(cmd=st.sampled_from(CATALAN_COMMANDS), family=st.sampled_from(sorted(catalan.FAMILIES))
       | words, rest=st.lists(words | st.sampled_from(["--limit", "--count", "--seed", "--json",
                                                       "3", "--max-n", "--order", "gray"]),
                              max_size=4))
def test_catalan_command_line(cmd: str, family: str, rest: list[str]) -> None:
    argv = [cmd, family, *rest]
    if cmd == "verify":
        small = [r for r in rest if r.isascii() and r.isdigit() and int(r) < 5]
        argv = [cmd, "--max-n", *(small[:1] or ["3"])]
    ok, result = call(f"catalan {argv}", _run_cli, catalan_main, argv)
    assert ok, result
    code, out, err = result
    assert code in (0, 1, 2), (argv, code, err)
    assert "Traceback" not in err and err.count("\n") <= 1, (argv, err)
    for token in argv:
        if any(c in token for c in ODD_DIGITS[:3]) and code == 0:
            assert not token.strip("-").isdigit() or token.isascii(), (argv, out)


@fuzz(15)
@given(args=st.lists(words | st.sampled_from(["--start", "--goal", "--budget", "--legs",
                                              "--method", "pso", "3,3", "0,0", "5", "auto",
                                              "--collision", "node", "--index"]), max_size=5))
def test_catalan_plan_solve(args: list[str]) -> None:
    argv = ["solve", "map01", "--budget", "20", *args]
    ok, result = call(f"catalan-plan {argv}", _run_cli, plan_main, argv)
    assert ok, result
    code, _, err = result
    assert code in (0, 1, 2), (argv, code, err)
    assert "Traceback" not in err and err.count("\n") <= 1, (argv, err)


def test_zz_the_number_of_inputs(capsys: pytest.CaptureFixture) -> None:
    with capsys.disabled():
        print(f"\nfuzz: {COUNT['inputs']:,} inputs under profile {PROFILE} (FUZZ_SEED={SEED})",
              file=sys.stderr)
