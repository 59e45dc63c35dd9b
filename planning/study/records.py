"""Validation of a stored cell record against the study's configuration.

A line of ``cells.jsonl`` can be valid JSON with a matching checksum and still not be a cell of
this study: copied from another study, written by a buggy tool, or edited and re-checksummed.
:func:`check_record` says why a record cannot be used, or returns ``None``; nothing downstream
(:class:`~planning.study.study.CellResult`, the report) then meets a wrong type.

The checks: ``map``, ``method`` and ``run`` name a cell of the study; ``seed`` is that cell's
:func:`~planning.study.seeding.cell_seed` under the manifest's seed; ``alpha`` is a finite number
within the study's bounds (``null`` for the ``uniform`` baseline, which has none); ``value`` a number (not NaN); ``feasible`` a boolean, with
``length`` a finite non-negative number when feasible and ``null`` otherwise, and
``first_collision`` -1 exactly when feasible; ``gap`` and ``optimum`` numbers or ``null``;
``climbs`` a list of integers; ``nfev`` equal to the budget; ``history`` change points
``[k, v]`` with ``k`` increasing within ``1..nfev`` and ``v`` non-increasing, ending at
``value``. Keys beyond these (added by later versions) are covered by the checksum only.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from planning.study.seeding import cell_seed

__all__ = ["PATH_SAMPLING_BASELINES", "check_record"]

#: Methods whose cells draw paths directly (no alpha; ``alpha`` is ``null``).
PATH_SAMPLING_BASELINES = ("uniform",)


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 40 else f"{text[:37]}..."


def check_record(record: Mapping[str, Any], config: Mapping[str, Any]) -> str | None:
    """Why ``record`` is not a cell of the study ``config`` (a :meth:`Study.config`), or ``None``.

    Examples
    --------
    >>> from planning.study import Study
    >>> study = Study(maps=["map03"], methods=["pso"], runs=1, budget=20)
    >>> record = study.run().records()[0]
    >>> check_record(record, study.config) is None
    True
    >>> check_record({**record, "nfev": 7}, study.config)
    'nfev is 7; the budget is 20'
    >>> check_record({**record, "feasible": "false"}, study.config)
    "feasible is 'false'; expected true or false"
    """
    names = [m["name"] for m in config["maps"]]
    if record["map"] not in names or not isinstance(record["map"], str):
        return f"map {_show(record['map'])} is not a map of this study"
    if not isinstance(record["method"], str) or record["method"] not in config["methods"]:
        return f"method {_show(record['method'])} is not a method of this study"
    run = record["run"]
    if not _is_int(run) or not 0 <= run < int(config["runs"]):
        return f"run {_show(run)} is not a run of this study (0 to {int(config['runs']) - 1})"
    return _check_seed(record, config) or _check_values(record, config)


def _check_seed(record: Mapping[str, Any], config: Mapping[str, Any]) -> str | None:
    seed = record["seed"]
    expected = cell_seed(int(config["seed"]), record["map"], record["method"], record["run"])
    if (not isinstance(seed, dict) or seed.get("entropy") != expected.entropy
            or seed.get("spawn_key") != list(expected.spawn_key)):
        return (f"seed {_show(seed)} is not the seed of cell ({record['map']}, "
                f"{record['method']}, {record['run']}) under the study seed {config['seed']}")
    return None


def _check_values(record: Mapping[str, Any], config: Mapping[str, Any]) -> str | None:
    low, high = (float(b) for b in config["bounds"])
    alpha, value, feasible = record["alpha"], record["value"], record["feasible"]
    if alpha is None and record["method"] in PATH_SAMPLING_BASELINES:
        pass  # a baseline that draws paths directly has no alpha
    elif not _is_number(alpha) or not low <= alpha <= high:
        return f"alpha is {_show(alpha)}; expected a number in [{low}, {high}]"
    if not _is_number(value) or (isinstance(value, float) and math.isnan(value)):
        return f"value is {_show(value)}; expected a number"
    if not isinstance(feasible, bool):
        return f"feasible is {_show(feasible)}; expected true or false"
    length, collision = record["length"], record["first_collision"]
    if feasible != (length is not None) or (
            feasible and not (_is_number(length) and 0 <= length < math.inf)):
        return f"length is {_show(length)} for feasible={feasible}"
    if not _is_int(collision) or (collision == -1) != feasible or collision < -1:
        return f"first_collision is {_show(collision)} for feasible={feasible}"
    for key in ("gap", "optimum"):
        if record[key] is not None and not _is_number(record[key]):
            return f"{key} is {_show(record[key])}; expected a number or null"
    climbs = record["climbs"]
    if not isinstance(climbs, list) or not all(_is_int(c) for c in climbs):
        return f"climbs is {_show(climbs)}; expected a list of integers"
    nfev, budget = record["nfev"], int(config["budget"])
    if not _is_int(nfev) or nfev != budget:
        return f"nfev is {_show(nfev)}; the budget is {budget}"
    return _check_history(record["history"], nfev, value)


def _check_history(history: Any, nfev: int, value: float) -> str | None:
    if not isinstance(history, list) or not history:
        return f"history is {_show(history)}; expected a non-empty list of [k, v] pairs"
    last_k, last_v = 0, math.inf
    for i, point in enumerate(history):
        ok = (isinstance(point, list) and len(point) == 2 and _is_int(point[0])
              and _is_number(point[1]) and not math.isnan(point[1]))
        if not ok or not last_k < point[0] <= nfev or point[1] > last_v:
            return (f"history point {i} is {_show(point)}; expected [k, v] with k increasing "
                    f"in 1..{nfev} and v non-increasing")
        last_k, last_v = point
    if history[0][0] != 1 or last_v != value:
        return f"history {_show(history)} does not start at 1 and end at the value {value}"
    return None
