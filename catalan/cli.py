"""The ``catalan`` command: count, list, rank, unrank, sample, convert, draw and verify from a shell.

Objects are read and written in their families' text forms (``catalan list dyck_path 3`` prints
``101010`` ...); ``--json`` prints one JSON document instead. Bad input (an unknown family, a text
that does not parse, an index out of range, ...) prints one line to stderr and exits with status 2;
a verification that finds a counterexample exits with status 1. ``distribution FAMILY STAT N``
prints ``value count`` lines; ``identify FAMILY EXPR`` takes ``module:function`` or a Python
expression in the object ``x`` and exits with status 1 when no registered statistic matches.
``verify``, ``identify`` and an enumerated ``distribution`` report their progress on stderr: a bar
on a terminal, otherwise a line every few seconds with the work done, the total and the time left
(:mod:`catalan.progress`); so do ``list`` and ``sample`` when their output goes to a file (printed
on a terminal, the lines themselves show the progress; piped to a program on a terminal, a pager
say, no bar is drawn over its screen). ``count``, ``rank``, ``unrank``, ``convert`` and ``draw`` do
one computation each: on a terminal a bar naming it appears once it has run a second, otherwise a
line says it still runs once it passes the line interval, and a last line says when it is done;
``families`` and ``statistics`` answer at once. Work estimated beyond the work or memory limit is
refused up front; ``--work-limit UNITS`` and ``--memory-limit BYTES`` (on every command) raise them
(:func:`catalan.set_work_limit`, :func:`catalan.set_memory_limit`). ``python -m catalan`` runs this
command line too.

Examples
--------
>>> main(["count", "binary_tree", "10"])
16796
0
>>> main(["unrank", "parentheses", "3", "1", "--json"])
{"family": "parentheses", "n": 3, "index": 1, "object": "(()())"}
0
"""

from __future__ import annotations

import argparse
import json
import os
import re
import stat
import sys
from collections.abc import Iterator, Sequence
from itertools import islice
from typing import Any, NoReturn

import catalan
from catalan.cli_args import integer as _int_arg
from catalan.cli_args import silence_stdout
from catalan.errors import ArgumentTypeError, InvalidArgument

__all__ = ["main"]


class _UsageError(Exception):
    """A command line that argparse refuses (reported in one line, status 2)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        msg = f"{self.prog}: error: {message}"
        raise _UsageError(msg)


def _end_progress() -> None:
    """End the command's progress report (a bar is cleared) before its answer is printed."""
    from catalan.progress import active_stages

    work = active_stages()
    if work is not None:
        work.finish()


#: The commands that do one computation each, reported as one stage (a line when it runs long;
#: the others count their own work, or take no time).
_ONE_STAGE = {"count": "counting", "rank": "ranking", "unrank": "unranking",
              "convert": "converting", "draw": "drawing"}


def _emit(args: argparse.Namespace, data: dict[str, Any], lines: Sequence[str]) -> None:
    _end_progress()
    if args.json:
        print(json.dumps(data))
    else:
        for line in lines:
            print(line)


def _cmd_count(args: argparse.Namespace) -> int:
    cls = catalan.family_class(args.family)
    value = catalan.count(cls, args.n)
    _emit(args, {"family": cls.family, "n": args.n, "count": value}, [str(value)])
    return 0


def _cmd_list(args: argparse.Namespace) -> int:
    cls = catalan.family_class(args.family)
    if args.limit is not None and args.limit < 0:
        msg = f"--limit must be non-negative, got {args.limit}"
        raise InvalidArgument(msg)
    if args.order == "lex":  # from rank 0: the first object comes at once at any size
        objects = catalan.iterate(cls, args.n, start=0, stop=args.limit)
    else:
        objects = catalan.iterate(cls, args.n, order=args.order)
        if args.limit is not None:  # zip with a range: islice stops at sys.maxsize
            objects = (obj for obj, _ in zip(objects, range(args.limit)))
    head = {"family": cls.family, "n": args.n, "order": args.order}
    total = _list_total(cls, args.n, args.limit)
    _stream(args, head, _tracked(iter(objects), total, f"list {cls.family} {args.n}"))
    return 0


def _list_total(cls: Any, n: int, limit: int | None) -> int:
    """How many objects ``catalan list`` prints (``limit`` when the count is refused as too large)."""
    if limit is not None and n >= 5 and limit.bit_length() <= n:
        return limit  # C_n >= 2^n > limit for n >= 5 (C_5 = 42, C_(n+1) / C_n >= 2): no count
    try:
        total = catalan.count(cls, n)
    except (ValueError, TypeError):  # a size whose count is refused: the limit bounds the list
        return limit or 0
    return total if limit is None else min(total, limit)


def _tracked(objects: Iterator[Any], total: int, desc: str) -> Iterator[Any]:
    """``objects``, their progress reported on stderr when the output goes to a file.

    Printed to a terminal, the lines themselves show the progress (and a bar would break
    them); piped to another program on a terminal (``| less``, ``| head``), that program may
    own the screen, so no bar is drawn over it. Written to a file, a bar on a terminal, and
    with stderr redirected too (a script, CI) lines every few seconds (:mod:`catalan.progress`),
    count the objects in blocks of :data:`_LIST_BLOCK`.
    """
    from catalan.progress import tracked

    if sys.stdout.isatty() or (sys.stderr.isatty() and not _to_a_file(sys.stdout)):
        return objects
    return tracked(objects, total, desc, "objects", enabled=None, step=_LIST_BLOCK)


def _to_a_file(stream: Any) -> bool:
    """Whether ``stream`` writes to a regular file (not a pipe, a terminal or a test's buffer)."""
    try:
        return stat.S_ISREG(os.fstat(stream.fileno()).st_mode)
    except (AttributeError, OSError, ValueError):
        return False


def _stream(args: argparse.Namespace, head: dict[str, Any], objects: Iterator[Any]) -> None:
    """Print the objects as they come: constant memory, the first line flushed at once.

    ``head``: the JSON document's other fields (with ``--json``; the objects go under
    ``"objects"``). The first object is built before anything is written, so an error raised
    by the enumeration leaves no partial output. Later lines go out in blocks of
    :data:`_LIST_BLOCK` (one write per block), which keeps the cost per line close to
    ``str(obj)``.
    """
    first = next(objects, None)
    out = sys.stdout
    if args.json:
        start = json.dumps(head)[:-1]
        out.write(f'{start}, "objects": [')
        if first is not None:
            out.write(json.dumps(str(first)))
            out.flush()
            for block in iter(lambda: list(islice(objects, _LIST_BLOCK)), []):
                out.write("".join(f", {json.dumps(str(obj))}" for obj in block))
        out.write("]}\n")
        return
    if first is None:
        return
    out.write(f"{first}\n")
    out.flush()
    for block in iter(lambda: list(islice(objects, _LIST_BLOCK)), []):
        out.write("".join(f"{obj}\n" for obj in block))


#: Lines written per call by ``catalan list`` after the first.
_LIST_BLOCK = 4096


def _cmd_rank(args: argparse.Namespace) -> int:
    obj = catalan.parse(args.family, args.text)
    value = catalan.rank(obj)
    _emit(args, {"family": obj.family, "object": str(obj), "n": obj.size, "rank": value},
          [str(value)])
    return 0


def _cmd_unrank(args: argparse.Namespace) -> int:
    obj = catalan.unrank(args.family, args.n, args.index)
    _emit(args, {"family": obj.family, "n": args.n, "index": args.index, "object": str(obj)},
          [str(obj)])
    return 0


def _cmd_sample(args: argparse.Namespace) -> int:
    cls = catalan.family_class(args.family)
    if args.count < 0:
        msg = f"--count must be non-negative, got {args.count}"
        raise InvalidArgument(msg)
    from catalan.samplers.uniform import iter_sample

    objects = iter_sample(cls, args.n, rng=args.seed, size=args.count)
    head = {"family": cls.family, "n": args.n, "seed": args.seed}
    _stream(args, head, _tracked(objects, args.count, f"sample {cls.family} {args.n}"))
    return 0


def _cmd_convert(args: argparse.Namespace) -> int:
    obj = catalan.parse(args.family, args.text)
    target = catalan.family_class(args.to)
    image = catalan.convert(obj, target)
    _emit(args, {"from": obj.family, "to": target.family, "object": str(obj), "image": str(image)},
          [str(image)])
    return 0


def _cmd_draw(args: argparse.Namespace) -> int:
    obj = catalan.parse(args.family, args.text)
    fmt = _draw_format(args)
    if fmt == "tex":
        data: str | bytes = catalan.to_latex(obj, document=True)
    elif fmt == "ascii":
        data = obj.ascii_art() + "\n"
    else:
        from catalan.display.drawing import render

        data = render(obj, fmt)  # its work checked for this format before it is drawn
    if args.output is None:
        _end_progress()
        if isinstance(data, str):
            sys.stdout.write(data)
        else:
            sys.stdout.flush()
            sys.stdout.buffer.write(data)
        return 0
    try:
        with open(args.output, "w" if isinstance(data, str) else "wb") as out:
            out.write(data)
    except OSError as exc:
        msg = f"cannot write the drawing to {args.output!r}: {exc}"
        raise InvalidArgument(msg) from None
    _emit(args, {"family": obj.family, "object": str(obj), "file": args.output, "format": fmt},
          [f"wrote {args.output}"])
    return 0


_DRAW_FORMATS = ("png", "svg", "pdf", "tex", "ascii")
# The file suffixes of each format (--format and -o FILE must agree).
_SUFFIXES = {"png": (".png",), "svg": (".svg",), "pdf": (".pdf",), "tex": (".tex",),
             "ascii": (".txt",)}


def _draw_format(args: argparse.Namespace) -> str:
    """The format of ``catalan draw``: ``--format`` or the output file's suffix; a suffix that
    names another format than ``--format`` is an error (``-o t.png --format svg``)."""
    ext = None if args.output is None else os.path.splitext(args.output)[1].lower()
    from_suffix = next((fmt for fmt, exts in _SUFFIXES.items() if ext in exts), None)
    if args.format is not None:
        if from_suffix is not None and from_suffix != args.format:
            msg = (f"--format {args.format} does not match the output file {args.output!r}; "
                   f"name the file {os.path.splitext(args.output)[0]}{_SUFFIXES[args.format][0]} "
                   f"or drop --format")
            raise InvalidArgument(msg)
        return str(args.format)
    if args.output is None:
        return "ascii"  # on a terminal: the picture as text
    if from_suffix is None:
        msg = (f"the output file {args.output!r} needs a suffix that names the format "
               f"({', '.join(e for exts in _SUFFIXES.values() for e in exts)}), or give --format")
        raise InvalidArgument(msg)
    return from_suffix


def _cmd_verify(args: argparse.Namespace) -> int:
    report = catalan.verify(args.max_n, progress=None)
    if args.json:
        checks = [{"name": c.name, "source": c.source, "target": c.target, "objects": c.objects,
                   "ok": c.ok, "counterexample": None if c.ok else str(c.counterexample)}
                  for c in report.checks]
        print(json.dumps({"max_n": report.max_n, "ok": report.ok, "checks": checks}))
    else:
        print(report)
    return 0 if report.ok else 1


def _cmd_distribution(args: argparse.Namespace) -> int:
    cls = catalan.family_class(args.family)
    stat = catalan.statistic(cls, args.statistic)
    dist = catalan.distribution(cls, stat, args.n, max_objects=args.max_objects, progress=None)
    method = catalan.statistics.distribution_method(cls, stat, args.n)
    _emit(args, {"family": cls.family, "statistic": stat.name, "n": args.n, "method": method,
                 "distribution": [[value, count] for value, count in dist.items()]},
          [f"{value} {count}" for value, count in dist.items()])
    return 0


def _user_statistic(spec: str) -> Any:
    """A statistic from the command line: ``module:function``, or a Python expression in ``x``."""
    import importlib

    if re.fullmatch(r"[A-Za-z_][\w.]*:[A-Za-z_]\w*", spec):
        module, _, name = spec.partition(":")
        try:
            func = getattr(importlib.import_module(module), name)
        except (ImportError, AttributeError) as exc:
            msg = f"cannot load the statistic {spec!r}: {exc}"
            raise InvalidArgument(msg) from None
        if not callable(func):
            msg = f"{spec!r} is not a function"
            raise ArgumentTypeError(msg)
        return func
    try:
        code = compile(spec, "<statistic>", "eval")
    except SyntaxError as exc:
        msg = (f"the statistic {spec!r} is neither module:function nor a Python expression in x "
               f"({exc.msg})")
        raise InvalidArgument(msg) from None

    def evaluate(x: Any) -> Any:
        try:
            return eval(code, {"catalan": catalan}, {"x": x})  # the user's own expression
        except Exception as exc:  # report the object it failed on
            msg = f"the statistic {spec!r} raised {type(exc).__name__}: {exc} on {x!r}"
            raise InvalidArgument(msg) from None

    return evaluate


def _cmd_identify(args: argparse.Namespace) -> int:
    cls = catalan.family_class(args.family)
    report = catalan.identify(_user_statistic(args.statistic), cls, max_n=args.max_n,
                              progress=None)
    if args.json:
        print(json.dumps({
            "family": report.family, "sizes": list(report.sizes),
            "matches": [{"family": m.family, "statistic": m.statistic, "relation": m.relation,
                         "route": list(m.route), "at_zero": m.at_zero} for m in report.matches],
            "equidistributed": list(report.equidistributed)}))
    else:
        print(report)
    if not report.matches:
        print(f"catalan identify: no registered statistic equals it through the named maps "
              f"for n <= {report.sizes[-1]}", file=sys.stderr)
        return 1
    return 0


def _cmd_families(args: argparse.Namespace) -> int:
    from catalan.family_sets import family_collection_name

    rows = [{"family": name, "class": cls.__name__, "collection": family_collection_name(cls),
             "statistics": len(catalan.STATISTICS.get(name, {})),
             "example": str(catalan.unrank(cls, 3, 1))}
            for name, cls in catalan.FAMILIES.items()]
    width = max(len(r["family"]) for r in rows)
    cls_width = max(len(r["class"]) for r in rows)
    lines = [f"{r['family']:<{width}}  {r['class']:<{cls_width}}  {r['statistics']:>2} statistics  "
             f"e.g. {r['example']}" for r in rows]
    _emit(args, {"families": rows}, lines)
    return 0


def _cmd_statistics(args: argparse.Namespace) -> int:
    names = [catalan.family_class(args.family).family] if args.family else list(catalan.FAMILIES)
    rows = [{"family": fam, "statistic": stat.name, "description": stat.description}
            for fam in names for stat in catalan.STATISTICS.get(fam, {}).values()]
    if args.family:
        lines = [f"{r['statistic']:<22} {r['description']}" for r in rows]
    else:
        lines = [f"{r['family']:<22} {r['statistic']:<22} {r['description']}" for r in rows]
    _emit(args, {"statistics": rows}, lines or [f"{names[0]} has no registered statistic"])
    return 0


# The help of the positional arguments, the same everywhere.
_FAMILY_HELP = "a family name (list them with: catalan families)"
_N_HELP = "the size n (the count is the Catalan number C_n)"
_TEXT_HELP = "an object in its family's text form (quote it), e.g. 110100 or '[[.,.],.]'"
_STAT_HELP = "a statistic of the family (list them with: catalan statistics FAMILY)"


def _add_statistics_commands(sub: Any, common: _Parser) -> None:
    p = sub.add_parser("families", parents=[common],
                       help="the registered families, their classes and text forms")
    p.set_defaults(func=_cmd_families)

    p = sub.add_parser("statistics", parents=[common],
                       help="the registered statistics (of one family, or of all)")
    p.add_argument("family", nargs="?", default=None,
                   help="only this family's statistics (list the families with: catalan families)")
    p.set_defaults(func=_cmd_statistics)

    p = sub.add_parser("distribution", parents=[common],
                       help="the exact distribution of a statistic over the objects of size N")
    p.add_argument("family", help=_FAMILY_HELP)
    p.add_argument("statistic", help=_STAT_HELP)
    p.add_argument("n", type=_int_arg, help=_N_HELP)
    p.add_argument("--max-objects", type=_int_arg, default=catalan.statistics.ENUMERATION_LIMIT,
                   dest="max_objects", help="refuse to enumerate more objects than this")
    p.set_defaults(func=_cmd_distribution)

    p = sub.add_parser("identify", parents=[common],
                       help="which registered statistics a statistic of yours equals")
    p.add_argument("family", help=_FAMILY_HELP)
    p.add_argument("statistic", help="module:function, or a Python expression in the object x")
    p.add_argument("--max-n", type=_int_arg, default=7, dest="max_n",
                   help="the largest size compared (default 7)")
    p.set_defaults(func=_cmd_identify)


def _parser() -> _Parser:
    common = _Parser(add_help=False)
    common.add_argument("--json", action="store_true", help="print one JSON document")
    common.add_argument("--work-limit", type=_limit_arg, metavar="UNITS", dest="work_limit",
                        help="refuse work estimated above this many units (default 3e10, "
                        "about 30 s of CPU)")
    common.add_argument("--memory-limit", type=_limit_arg, metavar="BYTES", dest="memory_limit",
                        help="refuse work estimated to need more memory (default 2147483648, "
                        "2 GiB)")
    parser = _Parser(prog="catalan", description="Catalan families: count, enumerate, rank, "
                     "sample, convert, draw and verify (objects in their text forms).",
                     epilog="Start with: catalan families; catalan statistics FAMILY; "
                            "catalan COMMAND --help.")
    parser.add_argument("--version", action="version",
                        version=f"catalan {catalan.__version__} (catalan-paths)")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser,
                                metavar="COMMAND")

    p = sub.add_parser("count", parents=[common], help="the number of objects of size N")
    p.add_argument("family", help=_FAMILY_HELP)
    p.add_argument("n", type=_int_arg, help=_N_HELP)
    p.set_defaults(func=_cmd_count)

    p = sub.add_parser("list", parents=[common], help="the objects of size N, one per line")
    p.add_argument("family", help=_FAMILY_HELP)
    p.add_argument("n", type=_int_arg, help=_N_HELP)
    p.add_argument("--order", choices=("lex", "gray"), default="lex",
                   help="lex: canonical order (default); gray: minimal-change order")
    p.add_argument("--limit", type=_int_arg, default=None, help="print at most this many")
    p.set_defaults(func=_cmd_list)

    p = sub.add_parser("rank", parents=[common], help="the index of an object in its family")
    p.add_argument("family", help=_FAMILY_HELP)
    p.add_argument("text", help=_TEXT_HELP)
    p.set_defaults(func=_cmd_rank)

    p = sub.add_parser("unrank", parents=[common], help="the object of size N at an index")
    p.add_argument("family", help=_FAMILY_HELP)
    p.add_argument("n", type=_int_arg, help=_N_HELP)
    p.add_argument("index", type=_int_arg,
                   help="the rank, 0 to C_n - 1 (negative counts from the end)")
    p.set_defaults(func=_cmd_unrank)

    p = sub.add_parser("sample", parents=[common], help="uniformly random objects of size N")
    p.add_argument("family", help=_FAMILY_HELP)
    p.add_argument("n", type=_int_arg, help=_N_HELP)
    p.add_argument("--seed", type=_int_arg, default=None, help="seed for a reproducible draw")
    p.add_argument("--count", type=_int_arg, default=1, help="how many objects (default 1)")
    p.set_defaults(func=_cmd_sample)

    p = sub.add_parser("convert", parents=[common], help="map an object to another family")
    p.add_argument("family", help=_FAMILY_HELP)
    p.add_argument("text", help=_TEXT_HELP)
    p.add_argument("--to", required=True, metavar="FAMILY", help="the target family")
    p.set_defaults(func=_cmd_convert)

    p = sub.add_parser("draw", parents=[common], help="draw an object (image or TikZ)")
    p.add_argument("family", help=_FAMILY_HELP)
    p.add_argument("text", help=_TEXT_HELP)
    p.add_argument("-o", "--output", default=None, metavar="FILE",
                   help="the file to write; its suffix names the format (.png, .svg, .pdf, "
                        ".tex, .txt); stdout when omitted")
    p.add_argument("--format", choices=_DRAW_FORMATS, default=None,
                   help="png, svg, pdf, tex (a TikZ document for pdflatex) or ascii (a text "
                        "picture); default: the output file's suffix, or ascii on stdout; "
                        "it must agree with the suffix")
    p.set_defaults(func=_cmd_draw)

    p = sub.add_parser("verify", parents=[common], help="check every bijection for n <= N")
    p.add_argument("--max-n", type=_int_arg, required=True, dest="max_n",
                   help="check every size up to this one")
    p.set_defaults(func=_cmd_verify)
    _add_statistics_commands(sub, common)
    return parser


_LIMIT = re.compile(r"([0-9]+)(?:[eE]([0-9]+))?", re.ASCII)


def _limit_arg(text: str) -> int:
    """A limit: ASCII digits, optionally in powers of ten (``3e11``), at least 1."""
    match = _LIMIT.fullmatch(text.strip())
    if match is None or int(match.group(1)) == 0 or int(match.group(2) or 0) > 30:
        msg = f"invalid limit {text!r} (a positive whole number such as 300000000000 or 3e11)"
        raise argparse.ArgumentTypeError(msg)
    return int(match.group(1)) * 10 ** int(match.group(2) or 0)


#: Exit status of an unexpected internal error (reported in one line, never a traceback).
EXIT_INTERNAL = 4


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``catalan`` command with ``argv`` (``sys.argv[1:]`` by default); return the exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program name.

    Returns
    -------
    int
        0 on success, 1 when ``verify`` finds a counterexample or ``identify`` no match, 2 for
        bad input (one line on stderr, no traceback), :data:`EXIT_INTERNAL` (4) for an
        internal error (one line too), 130 for Ctrl-C.

    Examples
    --------
    >>> main(["rank", "dyck_path", "110100"])
    3
    0
    >>> main(["list", "binary_tree", "3", "--order", "gray", "--limit", "2"])
    [[[.,.],.],.]
    [[.,.],[.,.]]
    0
    """
    if hasattr(sys, "set_int_max_str_digits"):
        # Counts and ranks of large objects have more than 4300 digits; this is a command-line
        # process of its own, so lifting CPython's guard on int <-> str conversion is safe here.
        sys.set_int_max_str_digits(0)
    parser = _parser()
    try:
        args = parser.parse_args(list(sys.argv[1:] if argv is None else argv))
    except _UsageError as exc:
        print(exc, file=sys.stderr)
        return 2
    except SystemExit as exc:  # --help
        return int(exc.code or 0)
    limits = (catalan.get_work_limit(), catalan.get_memory_limit())
    try:
        if args.work_limit is not None:
            catalan.set_work_limit(args.work_limit)
        if args.memory_limit is not None:
            catalan.set_memory_limit(args.memory_limit)
        from catalan.progress import Stages

        stage = _ONE_STAGE.get(args.command)
        with Stages(f"catalan {args.command}", enabled=None if stage else False) as work:
            work.stage(stage or args.command)
            return int(args.func(args))
    except BrokenPipeError:  # e.g. ``catalan list dyck_path 20 | head``
        silence_stdout()
        return 0
    except (ValueError, TypeError, IndexError, OverflowError) as exc:
        text = " ".join(str(exc).split())
        for python, option in (("catalan.set_work_limit", "--work-limit UNITS"),
                               ("catalan.set_memory_limit", "--memory-limit BYTES")):
            text = text.replace(f"raise it with {python}", f"raise it with {option}")
        print(f"catalan {args.command}: error: {text}", file=sys.stderr)
        return 2
    except MemoryError:
        print(f"catalan {args.command}: error: out of memory (lower the size or the count, or "
              "set a lower catalan.set_memory_limit so that such work is refused up front)",
              file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"catalan {args.command}: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:
        text = " ".join(str(exc).split())
        print(f"catalan {args.command}: internal error: {type(exc).__name__}: {text} (a bug: "
              f"please report it with the command line)", file=sys.stderr)
        return EXIT_INTERNAL
    finally:  # main() may run in a longer process (tests, a notebook): the limits come back
        catalan.set_work_limit(limits[0])
        catalan.set_memory_limit(limits[1])


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
