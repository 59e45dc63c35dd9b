"""Parque's biased Lukasiewicz-word sampler: the vectorised batch against a plain-Python loop.

Ours: :func:`catalan.sample_lukasiewicz` with ``size=100_000`` at ``n = 50`` (scalar alpha, and
a vector of 100,000 different alphas). Baseline, measured in the same run: a plain-Python loop of
the same equations (issue 4, item 5, with the ``L_i = min(1 - sgn S_i, U_i)`` fix), one word at a
time, drawing its ``n`` uniforms from the same kind of generator. Figures are words per second,
medians of repeats; the ratio is ours / baseline. Goal: >= 1,000,000 words/s and >= 50x.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import median_time, report, sized

from catalan import sample_lukasiewicz

N, BATCH, PLAIN = sized((50, 100_000, 2_000), (50, 200, 10))


def plain_words(count: int, alpha: float, rng: np.random.Generator) -> list[list[int]]:
    """The equations in plain Python (numbers from ``rng.random``, one word at a time)."""
    n = N
    out = []
    for _ in range(count):
        r = rng.random(n).tolist()
        s, u, word = 0, n - 1, []
        for i in range(1, n + 1):
            lower = min(1 - (1 if s > 0 else 0), u)
            lam = r[i - 1] * ((i - 1) / n) ** alpha
            t = math.floor(lower + lam * (u - lower) + 0.5)
            word.append(t)
            u -= t
            s += t - 1
        out.append(word)
    return out


def main() -> None:
    rng = np.random.default_rng(0)
    plain = PLAIN / median_time(lambda: plain_words(PLAIN, 1.0, rng), repeat=3)
    ours = BATCH / median_time(lambda: sample_lukasiewicz(N, 1.0, rng=rng, size=BATCH), repeat=7)
    alphas = np.linspace(0.0, 5.0, BATCH)
    ours_vec = BATCH / median_time(
        lambda: sample_lukasiewicz(N, alphas, rng=rng, size=BATCH), repeat=7)
    report(f"sample_lukasiewicz n={N}, batch {BATCH:,}, one alpha", ours, plain, unit="words/s",
           higher_is_better=True, baseline_name="plain Python")
    report(f"sample_lukasiewicz n={N}, batch {BATCH:,}, {BATCH:,} alphas", ours_vec, plain,
           unit="words/s", higher_is_better=True, baseline_name="plain Python")


if __name__ == "__main__":
    main()
