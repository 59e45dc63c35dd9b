"""An encoding of one's own: two alphas, one for each half of the columns."""

import numpy as np

from planning.lattice.encodings import Encoding, register_encoding


class Halves(Encoding):
    """``x = (alpha_1, alpha_2)``: the first half of the entries uses ``alpha_1``."""

    def lambdas(self, x: np.ndarray, r: np.ndarray, n: int, *, offset: int = 1):
        half = np.arange(n) >= n // 2
        base = (np.arange(n, dtype=np.float64) + (1 - offset)) / n
        table = np.power(base[:, None], np.where(half[:, None], x[:, 1], x[:, 0]))
        return r[:n], table, np.arange(x.shape[0])  # lambda = r * table[:, index]


HALVES = register_encoding(Halves("halves", 2, "halves"))
