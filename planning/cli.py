"""The ``catalan-plan`` command: solve one map, run or resume a study, write its report, the maps.

Usage::

    catalan-plan solve MAP [--start X,Y] [--goal X,Y] [--origin bottom|top] [--legs L]
                           [--references grid,any_angle,centre] [--exact]
                           [--method M] [--budget B] [--seed S] [--collision C] [-o PNG]
    catalan-plan solve MAP --scen FILE [--index K | --all [--workers N]] [...]
    catalan-plan study [--maps ...] [--methods ...] [--runs R] [--budget B] [--seed S]
                       [--collision C] [--workers N | --scheduler ADDRESS] [--resume] -o DIR
    catalan-plan report -o DIR
    catalan-plan maps [-o DIR]
    catalan-plan methods

``MAP`` is a benchmark name (``map01`` .. ``map20``) or a file: ``.map`` (Moving AI), ``.png``
(dark pixels blocked) or ``.txt`` (``#`` blocked). ``--start``/``--goal`` take cells ``X,Y`` in
the maps' convention: ``y = 0`` is the *bottom* row (``--origin top``: the top row, as in Moving
AI files; default: the map's corners, the paper's set-up). A query is answered by the any-angle
backbone (under the other collision models: a route of lattice legs) unless ``--legs`` asks
otherwise, or an option of the paper's sampler (``--penalty``, ``--offset``, ``--encoding``) is
given: then by the paper's single path (``--legs 1``); reference lengths and the exact optimum
only with ``--references`` and ``--exact``. ``--scen`` reads the queries of a Moving AI scenario
file instead, in that file's own convention (``y = 0`` the top row, converted); ``--index K``
(default 0) picks problem ``K`` of the file counted from 0, ``--all`` solves every problem. Long
work reports its progress on stderr: a bar on a terminal, otherwise a line every few seconds
with the work done, the total and the time left (:mod:`catalan.progress`). ``solve --all``
counts the queries, a study its cells, a report its figures; one ``solve`` query names its
stages (load, backbone or waypoints, the search's evaluations out of ``--budget``, the exact
optimum, the references, the picture) and ``maps -o`` the maps written. Exit status: 0 when a
collision-free path was found (for ``--all``: for every problem), 1 when the run found none (the
goal is unreachable, or a route of fixed legs collides: the reason is printed and the picture
marks the queried start and goal), 2 for bad input or usage (a start or goal outside the map or
on a blocked cell included), with one line on stderr.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
import warnings
from collections.abc import Callable, Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any, NoReturn, overload

from catalan.cli_args import integer as _int_arg

__all__ = ["main"]


class _Fail(Exception):
    """A usage or input error: one line on stderr, exit 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        raise _Fail(message)


def _load_map(spec: str) -> Any:
    import planning

    bench = planning.benchmark_maps()
    if spec in bench:
        return bench[spec]
    path = Path(spec)
    suffix = path.suffix.lower()
    if suffix not in (".map", ".png", ".txt"):
        msg = (f"unknown map {spec!r}: give a benchmark name (map01 .. map20) or a .map, .png "
               f"or .txt file")
        raise _Fail(msg)
    if not path.is_file():
        msg = f"map file {spec!r} does not exist"
        raise _Fail(msg)
    if suffix == ".map":
        return planning.GridMap.from_movingai(path)
    if suffix == ".png":
        return planning.GridMap.from_image(path)
    return planning.GridMap.from_text(path.read_text(encoding="utf-8"), name=path.stem,
                                      source=str(path))


class _Names(Sequence[str]):
    """The names of a registry as an option's ``choices``, read each time they are needed.

    argparse reads ``choices`` only to check a value given or to print the subcommand's help,
    so ``catalan-plan --help`` (and every command line that does not give the option) loads
    neither the registry nor numpy, scipy and numba behind it; plug-ins registered later
    are seen too.
    """

    def __init__(self, load: Callable[[], Iterable[str]]) -> None:
        self._load = load

    def _names(self) -> list[str]:
        return list(self._load())

    @overload
    def __getitem__(self, index: int) -> str: ...
    @overload
    def __getitem__(self, index: slice) -> Sequence[str]: ...
    def __getitem__(self, index: int | slice) -> str | Sequence[str]:
        return self._names()[index]

    def __len__(self) -> int:
        return len(self._names())

    def __contains__(self, value: object) -> bool:
        return value in self._names()

    def __iter__(self) -> Iterator[str]:
        return iter(self._names())


def _optimizers() -> list[str]:
    from planning.optimizers import OPTIMIZERS

    return list(OPTIMIZERS)


def _collisions() -> list[str]:
    from planning.lattice.collision import COLLISIONS

    return list(COLLISIONS)


def _encodings() -> list[str]:
    from planning.lattice.encodings import ENCODINGS

    return list(ENCODINGS)


def _penalties() -> list[str]:
    from planning.lattice.spec import PENALTIES

    return list(PENALTIES)


class _Version(argparse.Action):
    """``--version``: the package's version, imported only when asked for."""

    def __init__(self, option_strings: list[str], dest: str = argparse.SUPPRESS,
                 help: str = "show the version and exit") -> None:
        super().__init__(option_strings, dest=dest, default=argparse.SUPPRESS, nargs=0,
                         help=help)

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace,
                 values: Any, option_string: str | None = None) -> None:
        from catalan import __version__

        print(f"catalan-plan {__version__} (catalan-paths)")  # on stdout, as argparse's
        parser.exit()


def _sampler_arguments(parser: argparse.ArgumentParser) -> None:
    """``--penalty``, ``--offset`` and ``--encoding`` (the objective's reading of the paper)."""
    parser.add_argument("--penalty", choices=_Names(_penalties), metavar="PENALTY",
                        help="how a colliding path scores: %(choices)s (default progress)")
    parser.add_argument("--offset", type=_int_arg, choices=[1, 0],
                        help="sampler index reading: 1 (i-1)/n (default) or 0 i/n (eq. 13)")
    parser.add_argument("--encoding", choices=_Names(_encodings), metavar="ENCODING",
                        help="what the optimizer searches: %(choices)s (default paper: one "
                        "alpha)")


def _sampler_options(args: argparse.Namespace) -> dict[str, Any]:
    """The ``--penalty``, ``--offset`` and ``--encoding`` given (the others keep the defaults)."""
    return {k: getattr(args, k) for k in ("penalty", "offset", "encoding")
            if getattr(args, k) is not None}


# ASCII digits and ASCII blanks only: ``\d`` and ``\s`` would take Arabic-Indic digits and
# no-break spaces as well (issue 23)
_CELL = re.compile(r"^[ \t]*(-?[0-9]+)[ \t]*,[ \t]*(-?[0-9]+)[ \t]*$", re.ASCII)


def _cell_arg(option: str, text: str | None) -> tuple[int, int] | None:
    """``"X,Y"`` as a pair of ints (None stays None); anything else is a usage error."""
    if text is None:
        return None
    match = _CELL.match(text)
    if match is None:
        msg = (f"{option} {text!r} is not a cell; expected X,Y (two integers, y = 0 the "
               f"bottom row), e.g. {option} 3,4")
        raise _Fail(msg)
    return int(match.group(1)), int(match.group(2))


def _scenario_queries(args: argparse.Namespace, grid: Any) -> list[tuple[int, Any]]:
    """The ``(index, Scenario)`` pairs that ``--scen``, ``--index`` and ``--all`` select."""
    from planning.maps.files import (
        check_scenario_map,
        check_scenario_sizes,
        read_scenarios,
        scenario_at,
    )

    if args.start is not None or args.goal is not None:
        msg = "--scen gives the start and goal; drop --start/--goal"
        raise _Fail(msg)
    path = Path(args.scen)
    if not path.is_file():
        msg = f"scenario file {args.scen!r} does not exist"
        raise _Fail(msg)
    scenarios = read_scenarios(path)
    if not scenarios:
        msg = f"scenario file {args.scen!r} holds no problems"
        raise _Fail(msg)
    check_scenario_map(scenarios, args.map, source=args.scen)
    check_scenario_sizes(scenarios, grid.width, grid.height, source=args.scen, map_name=args.map)
    if args.all:
        return list(enumerate(scenarios))
    index = 0 if args.index is None else args.index
    return [(index, scenario_at(scenarios, index, source=args.scen))]


def _names(values: list[str] | None) -> list[str] | None:
    if not values:
        return None
    out = [v.strip() for item in values for v in item.split(",") if v.strip()]
    return None if out == ["all"] else out


def _parser() -> _Parser:
    parser = _Parser(prog="catalan-plan", description="Obstacle-avoiding lattice paths tuned "
                     "by swarm optimizers: single runs and the paper's study.",
                     epilog="Start with: catalan-plan maps; catalan-plan methods; "
                            "catalan-plan COMMAND --help.")
    parser.add_argument("--version", action=_Version)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser,
                                metavar="COMMAND")
    solve = sub.add_parser("solve", help="optimise alpha on one map")
    solve.add_argument("map", help="benchmark name (map01..map20) or a .map/.png/.txt file")
    solve.add_argument("--start", help="start cell X,Y (y = 0 the bottom row; default the "
                       "map's bottom-left corner)")
    solve.add_argument("--goal", help="goal cell X,Y (y = 0 the bottom row; default the map's "
                       "top-right corner)")
    solve.add_argument("--scen", help="a Moving AI .scen file: solve its problems (the file's "
                       "top-left origin is converted)")
    pick = solve.add_mutually_exclusive_group()
    pick.add_argument("--index", type=_int_arg, help="with --scen: the problem, from 0 (default 0)")
    pick.add_argument("--all", action="store_true", help="with --scen: every problem")
    solve.add_argument("--workers", type=_int_arg, help="with --scen --all: local worker "
                       "processes (results do not depend on it)")
    solve.add_argument("--method", choices=_Names(lambda: [*_optimizers(), "descent"]),
                       metavar="METHOD", help="optimizer: %(choices)s (default sade; with "
                       "--cost: descent, the waypoint descent)")
    solve.add_argument("--cost", default="length", choices=["length", "clearance", "turns"],
                       help="what the route minimises (default length; others bend the "
                       "backbone's path by a waypoint search)")
    solve.add_argument("--budget", type=_int_arg, help="evaluations (default 1000 for --legs 1, "
                       "50 for a route)")
    solve.add_argument("--legs", help="'any-angle' (default under the segment model): the "
                       "any-angle backbone; 'auto': a route of lattice legs joined at waypoints "
                       "from the map (default for the other models); 1: the paper's single "
                       "path, alpha tuned (default when --penalty, --offset or --encoding is "
                       "given); 2-4: a few-leg route, each leg drawn through the "
                       "reachable set (collision free); N > 4: N legs at equal steps")
    solve.add_argument("--origin", default="bottom", choices=["bottom", "top"],
                       help="which row y = 0 of --start/--goal is (default bottom; top: Moving "
                       "AI's convention)")
    solve.add_argument("--references", help="comma-separated reference lengths to compute: "
                       "grid (8-connected optimum), any_angle (corner visibility graph; slow on "
                       "large maps), centre (cell-centre optimum, small maps)")
    solve.add_argument("--exact", action="store_true", help="also compute the exact optimum "
                       "of the path's family (the paper's DP; for a route, per leg)")
    solve.add_argument("--seed", type=_int_arg, default=0,
                       help="seed of the run's random numbers (default 0)")
    solve.add_argument("--collision", default="segment", choices=_Names(_collisions),
                       metavar="MODEL", help="how a path meets the blocked cells: "
                       "%(choices)s (default segment)")
    _sampler_arguments(solve)
    solve.add_argument("-o", "--output", help="write a picture of the path (PNG)")

    study = sub.add_parser("study", help="run (or resume) a study into a folder")
    study.add_argument("--maps", nargs="+", help="names or files, comma or space separated; "
                       "a .scen file adds one task per problem (default: the 20 benchmark "
                       "maps)")
    study.add_argument("--methods", nargs="+", help="method names (default: all ten; list them "
                       "with: catalan-plan methods)")
    study.add_argument("--runs", type=_int_arg, default=20, help="runs per map and method (default 20)")
    study.add_argument("--budget", type=_int_arg, default=1000,
                       help="evaluations per run (default 1000)")
    study.add_argument("--seed", type=_int_arg, default=2026,
                       help="the study's root seed (default 2026)")
    study.add_argument("--collision", default="segment", choices=_Names(_collisions),
                       metavar="MODEL", help="how a path meets the blocked cells: "
                       "%(choices)s (default segment)")
    study.add_argument("--paired", action="store_true",
                       help="common random numbers: run r of every method shares its seed")
    study.add_argument("--reliability", type=int, default=0, metavar="DRAWS",
                       help="re-evaluate each run's parameters on DRAWS fresh draws (default 0)")
    _sampler_arguments(study)
    where = study.add_mutually_exclusive_group()
    where.add_argument("--workers", type=_int_arg, help="local worker processes")
    where.add_argument("--scheduler", help="address of a Dask scheduler (extra 'dask')")
    study.add_argument("--resume", action="store_true",
                       help="continue the study already in the output folder")
    study.add_argument("--no-report", action="store_true", help="skip figures and report.md")
    study.add_argument("--svg", action="store_true", help="also write the figures as SVG")
    study.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder")

    report = sub.add_parser("report", help="write the figures and report.md of a study folder")
    report.add_argument("-o", "--output", metavar="DIR",
                        help="the study's folder (where `catalan-plan study -o DIR` wrote it)")
    report.add_argument("folder", nargs="?", default=None,
                        help="the same folder given without -o (older spelling)")
    report.add_argument("--svg", action="store_true", help="also write the figures as SVG")
    report.add_argument("--workers", type=_int_arg, default=2,
                        help="processes drawing the figures (default 2)")

    maps = sub.add_parser("maps", help="list the benchmark maps; with -o, write them (.map, "
                          ".png) and an overview figure")
    maps.add_argument("-o", "--output", metavar="DIR", help="output folder (omit to list)")

    sub.add_parser("methods", help="list the optimizers (--method, --methods)")
    return parser


def _solve(args: argparse.Namespace) -> int:
    """``solve``: one query in stages (load, search, ...; catalan.progress), or ``--all``."""
    from catalan.progress import Stages

    if args.all:
        return _solve_queries(args)
    with Stages(f"solve {args.map}", enabled=None) as work:
        work.stage("load")
        grid, options, queries = _solve_setup(args)
        ((k, (start, goal)),) = queries
        import planning
        from planning.maps.grid import check_query

        origin = "bottom" if k is not None else args.origin  # scenarios are converted
        res = planning.plan(grid, start=start, goal=goal, rng=args.seed, origin=origin,
                            **options)
        query = check_query(grid, start, goal, origin=origin)[:2]
        if args.output:
            work.stage("picture")
            _draw_solve(args, grid, res, query)
    _report_solve(args, grid, res, k, query)
    return 0 if res.feasible else 1


def _solve_queries(args: argparse.Namespace) -> int:
    """``solve --scen FILE --all``: every problem of the file (progress per query)."""
    import planning

    grid, options, queries = _solve_setup(args)
    results = planning.plan_many(grid, [q for _, q in queries], rng=args.seed,
                                 workers=args.workers, progress=None, **options)
    for (k, (start, goal)), res in zip(queries, results, strict=True):
        text = (f"length {res.length:.4f}" if res.feasible else
                f"no collision-free path ({_reason(res.reason)})")
        print(f"problem {k}: start {start} goal {goal}: {text}")
    solved = sum(res.feasible for res in results)
    print(f"{solved} of {len(queries)} problems solved with a collision-free path")
    return 0 if solved == len(queries) else 1


def _solve_setup(args: argparse.Namespace) -> tuple[Any, dict[str, Any], list[Any]]:
    """The map, the options of ``plan`` and the queries of a ``solve`` command (all checked)."""
    grid = _load_map(args.map)
    if args.scen is None:
        if args.index is not None or args.all:
            msg = "--index and --all need --scen FILE"
            raise _Fail(msg)
        queries = [(None, (_cell_arg("--start", args.start), _cell_arg("--goal", args.goal)))]
    else:
        queries = [(k, (s.start, s.goal)) for k, s in _scenario_queries(args, grid)]
    if args.all and args.output:
        msg = "-o draws one query; drop --all or -o"
        raise _Fail(msg)
    legs: Any = args.legs
    if legs is None and _sampler_options(args):  # options of the paper's sampler: its path
        legs = "1"
    elif legs is None:  # a query, the map's corners included: the backbone (segment model)
        legs = "any-angle" if args.collision == "segment" else "auto"
    if legs not in ("auto", "any-angle"):
        if not (legs.isascii() and legs.isdigit()) or int(legs) < 1:
            msg = f"--legs {legs!r} is not 'any-angle', 'auto' or a number of legs >= 1"
            raise _Fail(msg)
        legs = int(legs)
    references = _reference_names(args.references)
    if args.budget is not None and args.budget < 1:
        msg = f"--budget must be at least 1; got {args.budget}"
        raise _Fail(msg)
    options = {"method": args.method, "budget": args.budget, "collision": args.collision,
               "cost": args.cost,
               "legs": legs, "references": references, "exact": args.exact,
               **_sampler_options(args)}
    if args.workers is not None and (not args.all or args.workers < 1):
        msg = ("--workers needs --scen FILE --all" if not args.all
               else f"--workers must be at least 1; got {args.workers}")
        raise _Fail(msg)
    return grid, options, queries  # --all: problem k seeded by the k-th child of --seed


def _reason(reason: str) -> str:
    """A plan's reason without its own "no path: " (the CLI line already says it)."""
    return reason.removeprefix("no path: ")


# Library phrases that name Python arguments, in command-line words.
_CLI_WORDS = (("pass resume=True (--resume) to continue it", "add --resume to continue it"),
              ("the map's default start: pass start=(x, y), a free cell",
               "the map's default start: give --start X,Y, a free cell"),
              ("the map's default goal: pass goal=(x, y), a free cell",
               "the map's default goal: give --goal X,Y, a free cell"),
              ("finish the study with resume=True (catalan-plan study --resume",
               "finish it (catalan-plan study --resume"),
              ("(exact=False skips it)", "(drop --exact)"),
              ("; raise it with catalan.set_work_limit",
               "; lower --budget, or raise it with catalan.set_work_limit from Python"))


def _cli_words(text: str) -> str:
    for python, cli in _CLI_WORDS:
        text = text.replace(python, cli)
    return text


def _reference_names(text: str | None) -> tuple[str, ...]:
    from planning.planner import REFERENCES

    names = tuple(v.strip() for v in (text or "").split(",") if v.strip())
    for name in names:
        if name not in REFERENCES:
            msg = f"--references: unknown reference {name!r}; choose among {', '.join(REFERENCES)}"
            raise _Fail(msg)
    return names


def _report_solve(args: argparse.Namespace, grid: Any, res: Any, index: int | None,
                  query: tuple[tuple[int, int], tuple[int, int]]) -> None:
    """Print one solved query (its picture, if any, is written); ``query``: its start and goal."""
    opt = res.optimum
    nodes = res.nodes
    where = f" from {query[0]} to {query[1]}"
    problem = "" if index is None else f", problem {index} of {args.scen}"
    print(f"map {grid.name or args.map} ({grid.width} x {grid.height}){problem}{where}, "
          f"method {res.method}, {res.nfev} evaluations, seed {args.seed}, {args.collision} "
          f"collision model")
    if res.method.startswith("backbone"):
        shape = f"any-angle path of {max(len(nodes) - 1, 0)} segments"
    elif res.legs:
        shape = f"a route of {len(res.legs)} leg{'s' if len(res.legs) != 1 else ''}"
    else:
        shape = f"best alpha {res.alpha:.6g}"
    if res.feasible:
        extra = "" if args.cost == "length" else f", {args.cost} cost {res.cost:.4f}"
        print(f"{shape}: collision-free path of length {res.length:.4f}{extra}")
    else:
        print(f"no collision-free path found: {_reason(res.reason)}")
    labels = {"grid": "8-connected optimum", "any_angle": "any-angle shortest (corners)",
              "centre": "cell-centre any-angle optimum"}
    for name, value in res.references.items():
        ratio = (f" (ratio {res.length / value:.4f})"
                 if res.feasible and math.isfinite(value) and value > 0 else "")
        print(f"{labels[name]} {value:.4f}{ratio}")
    if opt is not None and opt.feasible:
        from planning.study.report import format_percent

        gap = f", gap {format_percent(res.gap)}%" if res.feasible else ""
        print(f"exact optimum {opt.length:.4f}{gap}")
    elif opt is not None:
        print(f"exact optimum: {opt.reason}")
    if args.output:
        print(f"picture written to {Path(args.output).resolve()}")


def _draw_solve(args: argparse.Namespace, grid: Any, res: Any,
                query: tuple[tuple[int, int], tuple[int, int]]) -> None:
    """Write the picture of a solved query to ``args.output`` (PNG)."""
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    import planning

    opt = res.optimum
    nodes = res.nodes

    fig = Figure(figsize=(6, 6), layout="constrained")
    ax = fig.subplots()
    routed = bool(res.legs)
    drawn_optimum = opt is not None and opt.feasible and not routed
    if drawn_optimum:
        planning.draw_map(grid, opt, ax=ax, alpha=0.9, color="tab:red", linewidth=1.2,
                          endpoints=False)
    state = (f"length {res.length:.2f}" if res.feasible
             else "no collision-free path" + (" (attempt drawn)" if nodes else ""))
    notes = [f"{len(res.legs)} legs, dots: waypoints"] if routed else []
    if drawn_optimum:
        notes.append("red: optimum")
    note = f" ({', '.join(notes)})" if notes else ""
    planning.draw_map(grid, res.path if nodes else None, ax=ax, alpha=1.0,
                      linewidth=2.0, start=query[0], goal=query[1],
                      title=f"{grid.name}: {res.method}, {state}{note}")
    marks = [Line2D([], [], marker="o", color="tab:green", linestyle="", label="start"),
             Line2D([], [], marker="*", color="tab:red", markersize=11, linestyle="",
                    label="goal")]
    fig.legend(handles=marks, loc="outside lower center", ncols=2, frameon=False)
    if len(res.legs) > 1:
        xs, ys = zip(*[leg.goal for leg in res.legs[:-1]], strict=True)
        ax.plot(xs, ys, "o", color="tab:orange", markersize=4, zorder=4)
    Path(args.output).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.output, dpi=110)


def _study(args: argparse.Namespace) -> int:
    from planning.study import Study, success_table, write_report
    from planning.study.store import MANIFEST

    maps_arg = _names(args.maps)
    maps = None if maps_arg is None else [Path(m) if m.endswith(".scen") else _load_map(m)
                                          for m in maps_arg]
    study = Study(maps, _names(args.methods), runs=args.runs, budget=args.budget,
                  seed=args.seed, collision=args.collision, paired=args.paired,
                  reliability=args.reliability, **_sampler_options(args))
    executor, client = None, None
    if args.scheduler:
        try:
            from distributed import Client
        except ImportError:
            msg = "--scheduler needs dask.distributed: pip install 'catalan-paths[dask]'"
            raise _Fail(msg) from None
        client = Client(args.scheduler)
        executor = client.get_executor()
    if args.resume and not (Path(args.output) / MANIFEST).exists():  # a mistyped folder?
        print(f"catalan-plan: note: {args.output} holds no study yet; starting one",
              file=sys.stderr)
    try:
        result = study.run(args.output, resume=args.resume, workers=args.workers,
                           executor=executor)
    finally:
        if client is not None:
            client.close()
    print(success_table(result))
    print(f"\n{len(result.cells)} cells stored in {Path(args.output).resolve()}")
    if not args.no_report:
        path = write_report(result, formats=("png", "svg") if args.svg else ("png",),
                            workers=args.workers or 1)
        print(f"report written to {path.resolve()}")
    return 0


def _report(args: argparse.Namespace) -> int:
    from planning.study import load_study, write_report

    if args.workers < 1:
        msg = f"--workers must be at least 1; got {args.workers}"
        raise _Fail(msg)
    if args.output and args.folder and args.output != args.folder:
        msg = f"two folders given ({args.output!r} with -o and {args.folder!r}); give one, with -o"
        raise _Fail(msg)
    folder = args.output or args.folder
    if folder is None:
        msg = "give the study's folder: catalan-plan report -o DIR"
        raise _Fail(msg)
    path = write_report(load_study(folder),
                        formats=("png", "svg") if args.svg else ("png",), workers=args.workers)
    print(f"report written to {path.resolve()}")
    return 0


def _methods(args: argparse.Namespace) -> int:
    from planning.optimizers import OPTIMIZERS

    width = max(map(len, OPTIMIZERS))
    for name, cls in OPTIMIZERS.items():
        doc = (cls.__doc__ or "").strip().splitlines()
        print(f"{name:<{width}}  {doc[0] if doc else cls.__name__}")
    return 0


def _maps(args: argparse.Namespace) -> int:
    import planning

    if args.output is None:
        from planning.maps.paper import benchmark_map_descriptions

        maps = planning.benchmark_maps()
        descriptions = benchmark_map_descriptions()
        for name, grid in maps.items():
            blocked = int(grid.blocked.sum())
            print(f"{name}  {grid.width}x{grid.height}, {blocked} blocked cells: "
                  f"{descriptions.get(name, '')}")
        print("(or any .map, .png or .txt file; write these with: catalan-plan maps -o DIR)")
        return 0
    from catalan.progress import Stages

    out = Path(args.output)
    with Stages(f"maps -o {args.output}", enabled=None) as work:
        work.stage("load")
        from planning.study.figures import maps_figure
        from planning.study.study import StudyResult

        out.mkdir(parents=True, exist_ok=True)
        maps = planning.benchmark_maps()
        work.stage("write", total=len(maps), unit="maps")
        for name, grid in maps.items():
            grid.to_movingai(out / f"{name}.map")
            grid.to_image(out / f"{name}.png")
            work.advance()
        work.stage("overview figure")
        config = {"maps": [{"name": n} for n in maps], "methods": [], "runs": 0,
                  "side": "above", "collision": "segment", "family": "diagonal"}
        fig = maps_figure(StudyResult(config, dict(maps), ()))
        fig.savefig(out / "maps_overview.png", dpi=110)
    print(f"{len(maps)} maps (.map and .png) and maps_overview.png written to {out.resolve()}")
    return 0


def _one_line_warning(message: Warning | str, category: type[Warning], *_args: Any,
                      **_kwargs: Any) -> None:
    """Show a warning (e.g. damaged store lines set aside) as one line on stderr."""
    text = " ".join(str(message).split())
    print(f"catalan-plan: warning: {text}", file=sys.stderr)


#: Exit status of a run interrupted because a worker process died (killed, out of memory).
EXIT_INTERRUPTED = 3
#: Exit status of an unexpected internal error (reported in one line, never a traceback).
EXIT_INTERNAL = 4


def _broken_pool() -> type[Exception]:
    """``BrokenProcessPool``, imported when needed: its module costs a third of ``--help``."""
    from concurrent.futures.process import BrokenProcessPool

    return BrokenProcessPool


def main(argv: list[str] | None = None) -> int:
    """Run ``catalan-plan`` with ``argv`` (default ``sys.argv[1:]``); return the exit status.

    The exit status is 0 on success, 1 when a command ran but found no answer (no path), 2
    for bad input, :data:`EXIT_INTERRUPTED` (3) when a worker process died (the study keeps
    its finished runs; ``--resume`` continues), :data:`EXIT_INTERNAL` (4) for an internal
    error, 130 for Ctrl-C. Every error is one line on stderr, never a traceback.

    Examples
    --------
    >>> main(["solve", "map99"])
    2
    """
    commands = {"solve": _solve, "study": _study, "report": _report, "maps": _maps,
                "methods": _methods}
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _one_line_warning
            warnings.simplefilter("always", UserWarning)  # e.g. StoreWarning: shown, not raised
            args = _parser().parse_args(argv)
            return commands[args.command](args)
    except _Fail as exc:
        print(f"catalan-plan: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # e.g. ``catalan-plan methods | head -3``
        from catalan.cli_args import silence_stdout

        silence_stdout()
        return 0
    except (ValueError, TypeError, OSError, KeyError) as exc:
        text = _cli_words(" ".join(str(exc).split())) or type(exc).__name__
        print(f"catalan-plan: error: {text}", file=sys.stderr)
        return 2
    except MemoryError:
        print("catalan-plan: error: out of memory (use smaller maps or fewer runs or workers)",
              file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("catalan-plan: interrupted (a study continues with --resume)", file=sys.stderr)
        return 130
    except _broken_pool():  # evaluated only when an error reaches this clause
        print("catalan-plan: interrupted: a worker process died (killed, or out of memory); "
              "the runs finished so far are kept, a study continues with --resume",
              file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as exc:
        text = " ".join(str(exc).split())
        print(f"catalan-plan: internal error: {type(exc).__name__}: {text} (a bug: please "
              f"report it with the command line)", file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
