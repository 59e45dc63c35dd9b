"""Shared test settings: hypothesis profiles, a non-interactive matplotlib backend, and one
fuzz seed per run.

``make test`` runs the suite on two pytest-xdist workers (``-n 2 --dist loadgroup``). Tests that
must not run beside each other carry one ``pytest.mark.xdist_group`` name and run one after the
other in one worker: ``"processes"``, the kill and race tests of the study
(tests/planning/study/test_study_safety.py, test_study_store.py), ``"dask"``, the two Dask
LocalCluster tests (tests/planning/test_queries.py, study/test_study_backends.py), and
``"fuzz_contract"``, the whole of tests/test_fuzz_contract.py (its count of inputs is the
module's). pytest-xdist 3.6 or later: its workers run tests in the main thread, where the fuzz
time bound can set signal handlers.
"""

import os
import random

import matplotlib
import pytest
from hypothesis import HealthCheck, settings

matplotlib.use("Agg")

settings.register_profile("ci", max_examples=60, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("dev", max_examples=20, deadline=None)
settings.register_profile("thorough", max_examples=1000, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def pytest_configure(config: pytest.Config) -> None:
    """Draw the fuzz seed once for the whole run, unless ``FUZZ_SEED`` is set.

    tests/test_fuzz_contract.py reads ``FUZZ_SEED`` when it is imported, and under pytest-xdist
    every worker imports it. The process that starts the workers draws the seed here and puts it
    in the environment they inherit, so one seed is printed and replays the run.
    """
    if not hasattr(config, "workerinput"):  # not a pytest-xdist worker
        os.environ.setdefault("FUZZ_SEED", str(random.SystemRandom().randrange(2**32)))


def pytest_report_header() -> str:
    """The seed that replays the run's fuzz inputs (printed before any test runs)."""
    return (f"fuzz: FUZZ_SEED={os.environ['FUZZ_SEED']} "
            f"FUZZ_PROFILE={os.environ.get('FUZZ_PROFILE', 'default')} "
            f"FUZZ_TIME_LIMIT={os.environ.get('FUZZ_TIME_LIMIT', '20')} s per example")
