"""Fuzzing the planning error contract: every parser, constructor and public entry point either
answers or raises a documented error type (a :class:`ValueError` subclass for bad values, a
:class:`TypeError` subclass for wrong types) with a non-empty message; the command line exits 2
with one line on stderr.

Each target draws a multiple of the profile's ``max_examples``: 16 times for the text parsers,
10 times for the targets fed arbitrary nested values (960 and 600 under ``ci``, ten thousand and
more under ``thorough``), 5 times for those that run an optimizer (a budget of a few evaluations
on a tiny map). ``ci`` is derandomized, so every run of the suite replays the same inputs (new
ones come from ``thorough`` and tests/test_fuzz_contract.py's random seeds).
"""

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import planning
from planning import OPTIMIZERS, GridMap
from planning.cli import main
from planning.errors import AskTellError
from planning.maps.files import parse_movingai
from planning.study.records import check_record

BASE = settings.default.max_examples
FUZZ = settings(max_examples=16 * BASE, deadline=None, suppress_health_check=list(HealthCheck))
FUZZ_JUNK = settings(max_examples=10 * BASE, deadline=None,
                     suppress_health_check=list(HealthCheck))
FUZZ_SLOW = settings(max_examples=5 * BASE, deadline=None,
                     suppress_health_check=list(HealthCheck))
ERRORS = (ValueError, TypeError)

scalars = (st.none() | st.booleans() | st.integers() | st.integers(-(2**70), 2**70)
           | st.floats() | st.text(max_size=6)
           | st.sampled_from([np.int64(3), np.float64(0.5), np.bool_(True), 10**400, -1, 0, 1]))
junk = st.recursive(scalars, lambda inner: st.lists(inner, max_size=4) | st.tuples(inner, inner),
                    max_leaves=8)
TINY = GridMap.from_text("....\n.#..\n....")


def _check(error: BaseException) -> None:
    assert isinstance(error, ERRORS), f"{type(error).__name__}: {error}"
    assert str(error).strip(), f"{type(error).__name__} without a message"


@FUZZ
@given(text=st.text(alphabet=".#@x \n\t", max_size=30) | st.text(max_size=10) | junk)
def test_from_text(text):
    try:
        grid = GridMap.from_text(text)
    except ERRORS as error:
        _check(error)
        return
    assert GridMap.from_text(grid.to_text()).blocked.tolist() == grid.blocked.tolist()


HEADER = st.sampled_from(["type octile", "height", "width", "map", "1", "2", "+2", "1_0", "١",
                          "-1", "0", "..", ".T", "@", " ", "9" * 30, "2.0", "type"])


@FUZZ
@given(lines=st.lists(st.lists(HEADER, max_size=3).map(" ".join), max_size=7))
def test_parse_movingai(lines):
    try:
        blocked = parse_movingai("\n".join(lines))
    except ERRORS as error:
        _check(error)
        return
    assert blocked.ndim == 2 and blocked.dtype == bool


FIELD = st.sampled_from(["0", "1", "3", "4", "m.map", "1_0", "+1", "-1", "nan", "inf", "1e999",
                         "3.5", ".5", "٣", "", "x", "1e2", "9" * 25])


@FUZZ_JUNK
@given(version=st.sampled_from(["1", "1.0", "2", "nan", "one", "١"]),
       rows=st.lists(st.lists(FIELD, min_size=7, max_size=10).map("\t".join), max_size=3))
def test_read_scenarios(tmp_path_factory, version, rows):
    path = tmp_path_factory.getbasetemp() / "fuzz.scen"
    path.write_text("\n".join([f"version {version}", *rows]) + "\n", encoding="utf-8")
    try:
        scenarios = planning.read_scenarios(path)
    except ERRORS as error:
        _check(error)
        return
    for s in scenarios:
        assert 0 <= s.optimal_length < float("inf")
        assert 0 <= s.start_x < s.width and 0 <= s.goal_y < s.height


@FUZZ_JUNK
@given(data=junk, start=junk, goal=junk)
def test_from_array(data, start, goal):
    try:
        GridMap.from_array(data, start=start, goal=goal)
    except ERRORS as error:
        _check(error)


OPTION = st.sampled_from(["omega", "c1", "c2", "F", "CR", "popsize", "synchronous",
                          "bound_handling", "acceptance", "nothing"])


@FUZZ_JUNK
@given(method=st.sampled_from(sorted(OPTIMIZERS)) | junk, bounds=junk,
       options=st.dictionaries(OPTION, junk, max_size=2), popsize=junk, budget=junk, runs=junk)
def test_optimizer_constructors(method, bounds, options, popsize, budget, runs):
    try:
        cls = planning.optimizers.get_optimizer(method)
        cls(bounds, popsize=popsize, budget=budget, runs=runs, **options)
    except ERRORS as error:
        _check(error)


@FUZZ_SLOW
@given(value=junk | st.floats(), vectorized=st.booleans(),
       method=st.sampled_from(sorted(OPTIMIZERS)))
def test_minimize_objective_values(value, vectorized, method):
    def objective(x):
        return [value] * len(x) if vectorized else value

    try:
        res = planning.minimize(objective, [(0, 1)], method=method, budget=4, popsize=4, rng=0,
                                vectorized=vectorized)
    except AskTellError as error:  # a vectorised objective that returns the wrong shape
        assert vectorized and "shape" in str(error)
        return
    except ERRORS as error:
        _check(error)
        return
    assert isinstance(res.fun, float)


@FUZZ_SLOW
@given(grid=st.just(TINY) | junk, start=junk | st.tuples(st.integers(-2, 5), st.integers(-2, 5)),
       side=st.sampled_from(["above", "below"]) | junk,
       collision=st.sampled_from(["segment", "cell"]) | junk,
       bounds=junk | st.tuples(st.floats(-1, 20), st.floats(-1, 20)))
def test_planners(grid, start, side, collision, bounds):
    for call in (lambda: planning.optimal_path(grid, start=start, side=side, collision=collision),
                 lambda: planning.count_paths(grid, goal=start, side=side),
                 lambda: planning.plan(grid, method="pso", budget=3, rng=0, start=start,
                                       collision=collision, bounds=bounds),
                 lambda: planning.shortest_grid_path(grid, start=start)):
        try:
            call()
        except ERRORS as error:
            _check(error)


STUDY_KEY = st.sampled_from(["runs", "budget", "seed", "popsize", "bounds", "preset",
                             "collision", "side", "path_class", "random", "n_samples", "options"])


@FUZZ_SLOW
@given(maps=st.just(["map03"]) | junk, methods=st.just(["pso"]) | junk,
       kwargs=st.dictionaries(STUDY_KEY, junk, max_size=3))
def test_study_constructor(maps, methods, kwargs):
    try:
        planning.Study(maps=maps, methods=methods, **kwargs)
    except ERRORS as error:
        _check(error)


@pytest.fixture(scope="module")
def fresh_record():
    study = planning.Study(maps=["map03"], methods=["pso"], runs=1, budget=10)
    return study.run().records()[0], json.loads(json.dumps(dict(study.config)))


@FUZZ_JUNK
@given(data=st.data())
def test_check_record_never_raises(fresh_record, data):
    record, config = fresh_record
    key = data.draw(st.sampled_from(sorted(record)))
    changed = {**record, key: data.draw(junk | st.floats())}
    reason = check_record(changed, config)
    assert reason is None or (isinstance(reason, str) and reason)


WORDS = ["solve", "study", "report", "maps", "map03", "map99", "--budget", "--method", "--seed",
         "--collision", "--runs", "--maps", "--methods", "pso", "nope", "segment",
         "3", "0", "-1", "1_0", "99999999999999999999", "x.png", "x.map", "", "--resume"]


@settings(max_examples=2 * BASE, deadline=None, suppress_health_check=list(HealthCheck))
@given(argv=st.lists(st.sampled_from(WORDS), min_size=1, max_size=6))
def test_cli(argv, capsys, tmp_path_factory):
    if argv[0] in ("study", "maps"):  # never write outside the test's folder, keep it small
        argv = [*argv, "--no-report", "-o", str(tmp_path_factory.mktemp("cli"))]
        if argv[0] == "study":
            argv += ["--maps", "map03", "--methods", "pso", "--runs", "1", "--budget", "5"]
    elif argv[0] == "solve":
        argv = [*argv, "--budget", "5"]
    status = main(argv)
    captured = capsys.readouterr()
    assert status in (0, 1, 2)
    if status == 2:
        assert len(captured.err.strip().splitlines()) == 1 and "Traceback" not in captured.err
