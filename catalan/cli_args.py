"""Argument types shared by the command lines: ``catalan`` and those built on it (``catalan-plan``).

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
import re

__all__ = ["integer"]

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
