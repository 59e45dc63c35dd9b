"""An optimizer of one's own: a Gaussian local search, one module outside the package."""

from types import MappingProxyType

import numpy as np

import planning


@planning.register_optimizer
class LocalSearch(planning.Optimizer):
    """Each member tries x + sigma * width * N(0, 1), clipped to the box, kept when no worse."""

    name = "local"
    defaults = MappingProxyType({"sigma": 0.1})

    def configure(self):
        self._sigma = self.option_number("sigma", 0.0, np.inf, open_low=True)

    def init_state(self, x, f):
        self._x, self._f = x.copy(), f.copy()

    def propose(self, idx):
        step = self._sigma * self.width * self.normal(len(idx), self.dim)
        return np.clip(self._x[:, idx] + step, self.low, self.high)

    def accept(self, idx, x, f):
        better = f <= self._f[:, idx]
        self._x[:, idx] = np.where(better[..., None], x, self._x[:, idx])
        self._f[:, idx] = np.where(better, f, self._f[:, idx])

    def memory(self):
        return self._x, self._f
