"""Every exception of :mod:`planning`, at the bottom of the package (it imports only :mod:`catalan.errors`).

Bad input is a :class:`ValueError` subclass per concern: a bad map (:class:`MapError`, a
malformed file :class:`MapFormatError`, a scenario that does not fit its map
:class:`ScenarioError`, a bad start or goal cell :class:`InvalidCell`), a bad path
query option (:class:`PathOptionError`), a bad optimizer method, option or bounds
(:class:`OptimizerError` and its subclasses), a bad study configuration or store
(:class:`StudyError` and its subclasses). Misuse of the ask/tell protocol is an
:class:`AskTellError`. A limit (:class:`MapTooLarge`) is also a :class:`catalan.TooLarge`, the
one root of the limits of both packages (a :class:`ValueError` and a :class:`MemoryError`). The old import paths ``planning.optimizers.errors`` and
``planning.study.errors`` still give them, with a :class:`DeprecationWarning`, until 0.3.0.
"""

from __future__ import annotations

from catalan.errors import TooLarge, TooMuchWork

__all__ = [
    "AskTellError",
    "ConfigMismatch",
    "InvalidBounds",
    "InvalidCell",
    "InvalidLeg",
    "InvalidOption",
    "MapError",
    "MapFormatError",
    "MapTooLarge",
    "MapTypeError",
    "ObjectiveValueError",
    "OptimizerError",
    "OptionNotApplicable",
    "PathOptionError",
    "PathOptionTypeError",
    "PlanTooMuchWork",
    "PlanningError",
    "ProposalError",
    "ScenarioError",
    "ScenarioTypeError",
    "StoreError",
    "StoreLocked",
    "StoreWarning",
    "StudyError",
    "StudyTypeError",
    "UnknownMethod",
]


class PlanningError(Exception):
    """The root of every exception :mod:`planning` raises (like networkx's ``NetworkXException``).

    Each error also subclasses the matching builtin (:class:`ValueError` for bad input,
    :class:`TypeError` for a value of the wrong type, :class:`RuntimeError` for a misused
    protocol), so ``except ValueError`` keeps working.

    Examples
    --------
    >>> import planning
    >>> try:
    ...     planning.PathObjective(planning.benchmark_maps()["map01"], collision="fuzzy")
    ... except planning.PlanningError as exc:
    ...     print(type(exc).__name__, isinstance(exc, ValueError))
    PathOptionError True
    """


# -- maps and path queries --------------------------------------------------------------------
class MapError(PlanningError, ValueError):
    """Bad map data: an array that is not a 2-D boolean grid, or a bad start or goal cell.

    Examples
    --------
    >>> from planning import GridMap
    >>> GridMap.from_array([[0, 2]])
    Traceback (most recent call last):
    ...
    planning.errors.MapError: a map must hold booleans or 0/1 numbers; got 2 at row y=0, ...
    """


class MapFormatError(MapError):
    """A malformed map or scenario file; the message names the file, line and column.

    Examples
    --------
    >>> from planning import GridMap
    >>> GridMap.from_text("..\\n.x", source="tiny.txt")
    Traceback (most recent call last):
    ...
    planning.errors.MapFormatError: tiny.txt, line 2, column 2: unknown character 'x'; ...
    """


class MapTooLarge(MapError, TooLarge):
    """A map too large for the work asked, refused before the work starts.

    An image map with more pixels than :data:`planning.maps.files.MAX_IMAGE_PIXELS` (refused
    from its header), or more free cells than :func:`~planning.search.backbone.centre_optimum`
    compares. A :class:`MapError` and a :class:`catalan.TooLarge` (so a :class:`ValueError` and a
    :class:`MemoryError`): ``except catalan.TooLarge`` catches the limits of both packages.

    Examples
    --------
    >>> import catalan
    >>> from planning.search.backbone import centre_optimum
    >>> from planning import GridMap
    >>> try:
    ...     centre_optimum(GridMap.from_text("....\\n...."), max_cells=4)
    ... except catalan.TooLarge as exc:
    ...     print(type(exc).__name__, isinstance(exc, MemoryError), isinstance(exc, PlanningError))
    MapTooLarge True True
    """


class PlanTooMuchWork(PlanningError, TooMuchWork):
    """A planning call whose estimated work is over :func:`catalan.get_work_limit`, refused first.

    :func:`planning.plan` with ``legs=1`` and the exact solvers estimate their work from the
    query (:mod:`planning.lattice.work`). A :class:`PlanningError` and a
    :class:`catalan.TooMuchWork` (so a :class:`ValueError` too); the message names the
    estimate, the limit and :func:`catalan.set_work_limit`.

    Examples
    --------
    >>> import catalan
    >>> issubclass(PlanTooMuchWork, catalan.TooMuchWork), issubclass(PlanTooMuchWork, ValueError)
    (True, True)
    """


class MapTypeError(MapError, TypeError):
    """A map argument of the wrong type: not a :class:`~planning.GridMap`, or map text that is not a str.

    Examples
    --------
    >>> from planning import GridMap
    >>> GridMap.from_text(None)
    Traceback (most recent call last):
    ...
    planning.errors.MapTypeError: map text must be a str, got None of type NoneType
    """


class ScenarioError(MapError):
    """A scenario problem that does not fit its map, or a problem index out of range.

    Examples
    --------
    >>> from planning.maps.files import Scenario, scenario_at
    >>> scenario_at([Scenario(0, "m.map", 4, 3, 0, 2, 3, 0, 3.4)], 1, source="m.scen")
    Traceback (most recent call last):
    ...
    planning.errors.ScenarioError: problem 1 is out of range: m.scen has 1 problems (0..0)
    """


class ScenarioTypeError(ScenarioError, TypeError):
    """Scenarios or a problem index of the wrong type (``scenario_at(None, None)``).

    Examples
    --------
    >>> from planning.maps.files import scenario_at
    >>> scenario_at(None, 0)
    Traceback (most recent call last):
    ...
    planning.errors.ScenarioTypeError: scenarios must be a list of Scenario (read_scenarios), got NoneType
    """


class PathOptionError(PlanningError, ValueError):
    """An unknown side, collision model, path shape or random mode, or a bad path option."""


class PathOptionTypeError(PathOptionError, TypeError):
    """A path or plan option of the wrong type (``budget="x"``, ``plan_many(grid, None)``).

    Examples
    --------
    >>> import planning
    >>> planning.plan(planning.benchmark_maps()["map01"], budget="x")
    Traceback (most recent call last):
    ...
    planning.errors.PathOptionTypeError: budget must be an integer >= 1; got 'x'
    """


class OptionNotApplicable(PathOptionError):
    """A path option given to a mode that does not use it (:meth:`planning.PathSpec.check_applies`).

    Examples
    --------
    >>> import planning
    >>> grid = planning.benchmark_maps()["map05"]
    >>> planning.plan(grid, start=(0, 0), goal=(49, 49), legs=2, encoding="knots")
    Traceback (most recent call last):
    ...
    planning.errors.OptionNotApplicable: encoding='knots' does not apply to a route of legs ...
    """


class InvalidCell(MapError, PathOptionError):
    """A start or goal that is not a pair of integers, lies outside the map or is blocked.

    Both a :class:`MapError` (raised while building a map) and a :class:`PathOptionError`
    (raised for the cells of a path query), so either ``except`` clause catches it.

    Examples
    --------
    >>> from planning import GridMap
    >>> GridMap.from_array([[0, 1], [0, 0]], goal=(1, 0))
    Traceback (most recent call last):
    ...
    planning.errors.InvalidCell: goal (1, 0) is a blocked cell
    """


# -- optimizers -------------------------------------------------------------------------------
class InvalidLeg(PathOptionError):
    """Climbs that are not a lattice path of a leg's rectangle, or a bad tree for a leg.

    Examples
    --------
    >>> from planning.routes.legs import Leg
    >>> Leg((0, 0), (2, 4), (1, 1, 1))
    Traceback (most recent call last):
    ...
    planning.errors.InvalidLeg: climbs (1, 1, 1) are not 3 non-negative integers summing to 4 (the leg (0, 0) -> (2, 4))
    """


class OptimizerError(PlanningError, ValueError):
    """Base class of the bad-input errors of :mod:`planning.optimizers`."""


class UnknownMethod(OptimizerError):
    """A method name that is not registered in :data:`planning.OPTIMIZERS`.

    Examples
    --------
    >>> from planning.optimizers import get_optimizer
    >>> get_optimizer("nelder-mead")
    Traceback (most recent call last):
    ...
    planning.errors.UnknownMethod: unknown method 'nelder-mead'; choose one of ...
    """


class InvalidOption(OptimizerError):
    """An option the optimizer does not have, a value out of range, a bad preset or budget.

    Examples
    --------
    >>> from planning.optimizers import PSO
    >>> PSO([(0, 1)], inertia=0.5)
    Traceback (most recent call last):
    ...
    planning.errors.InvalidOption: unknown option 'inertia' for method 'pso'; ...
    """


class InvalidBounds(OptimizerError):
    """Bounds that are not finite ``(low, high)`` pairs with ``low < high``.

    Examples
    --------
    >>> from planning.optimizers import PSO
    >>> PSO([(1, 0)])
    Traceback (most recent call last):
    ...
    planning.errors.InvalidBounds: bound 0 is (1.0, 0.0); low must be below high
    """


class ObjectiveValueError(PlanningError, TypeError):
    """An objective that returned something other than a real number (a bool, a str, None, ...).

    Examples
    --------
    >>> from planning import minimize
    >>> minimize(lambda x: "1.5", [(0, 1)], method="pso", budget=5)
    Traceback (most recent call last):
    ...
    planning.errors.ObjectiveValueError: the objective returned '1.5' of type str; it must return a real number (int or float; NaN counts as +inf)
    """


class AskTellError(PlanningError, RuntimeError):
    """The ask/tell protocol was not followed (tell without ask, wrong shapes, budget used).

    Examples
    --------
    >>> from planning.optimizers import PSO
    >>> PSO([(0, 1)]).tell([[0.5]], [1.0])
    Traceback (most recent call last):
    ...
    planning.errors.AskTellError: tell() without a pending ask()
    """


class ProposalError(AskTellError):
    """An optimizer proposed points the driver will not evaluate: not finite, outside the bounds, or not numbers.

    The message names the optimizer (a user-registered one's bug, never the objective's).
    """


# -- studies ----------------------------------------------------------------------------------
class StudyError(PlanningError, ValueError):
    """A bad study configuration: unknown map or method, bad runs, budget, seed or option.

    Examples
    --------
    >>> from planning.study import Study
    >>> Study(maps=["map99"])
    Traceback (most recent call last):
    ...
    planning.errors.StudyError: unknown benchmark map 'map99'; choose map01 .. map20 or pass GridMap objects
    """


class StudyTypeError(StudyError, TypeError):
    """A study argument of the wrong type (a number where a list of maps belongs, ...)."""


class ConfigMismatch(StudyError):
    """An output folder holds a study with another configuration; the message names the keys."""


class StoreError(StudyError):
    """An output folder whose files cannot be read as a study (not a kill's truncated line)."""


class StoreLocked(StoreError):
    """A study folder that another run is writing (:mod:`planning.study.lock`)."""


class StoreWarning(UserWarning):
    """A study store read with a reservation: damaged cells set aside on resume, or an old
    store whose cells carry no checksums."""
