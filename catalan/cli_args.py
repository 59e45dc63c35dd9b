"""Argument types and stream handling shared by the command lines: ``catalan`` and those built on it (``catalan-plan``).

>>> import argparse
>>> from catalan.cli_args import integer
>>> parser = argparse.ArgumentParser(prog="demo")
>>> _ = parser.add_argument("--runs", type=integer)
>>> parser.parse_args(["--runs", "-3"]).runs
-3
>>> integer("1_0")
Traceback (most recent call last):
...
argparse.ArgumentTypeError: invalid integer '1_0' (ASCII digits only, e.g. 10)
"""

from __future__ import annotations

import argparse
import os
import re
import sys

__all__ = ["integer", "silence_stdout"]

_INTEGER = re.compile(r"-?[0-9]+", re.ASCII)


def integer(text: str) -> int:
    """An integer option or argument: ASCII digits with an optional minus sign, nothing else.

    ``int()`` would also take ``"٣"`` (Arabic-Indic three), ``" 3 "`` and ``"1_0"``. Raises
    :class:`argparse.ArgumentTypeError`, whose message argparse prints as it is.
    """
    if _INTEGER.fullmatch(text) is None:
        msg = f"invalid integer {text!r} (ASCII digits only, e.g. 10)"
        raise argparse.ArgumentTypeError(msg)
    return int(text)


def silence_stdout() -> None:
    """Point stdout at /dev/null after the reader closed the pipe (``catalan list ... | head``).

    The interpreter's final flush of the unwritten buffer then raises nothing (the recipe of
    Python's :mod:`signal` docs); a command line returns its status quietly after a
    :class:`BrokenPipeError`.
    """
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):  # a replaced stream (tests): drop it
        sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - lives until exit
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)
