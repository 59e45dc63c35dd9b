"""Public optimizer hooks; the underscore hooks of 0.1 still work, with a DeprecationWarning."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from planning.optimizers import LEGACY_HOOKS, OPTIMIZERS, SaDE, minimize
from planning.optimizers._base import Optimizer

BOX = [(0.0, 1.0), (-2.0, 2.0)]


def sphere(x: np.ndarray) -> float:
    return float(((x - 0.25) ** 2).sum())


def _new_style() -> type[Optimizer]:
    class Local(Optimizer):
        name = "local-new"

        def configure(self) -> None:
            self.sigma = self.option_number("sigma", 0.0, open_low=True)

        def init_state(self, x: np.ndarray, f: np.ndarray) -> None:
            self.x, self.f = x.copy(), f.copy()

        def propose(self, idx: np.ndarray) -> np.ndarray:
            step = self.sigma * self.width * self.normal(len(idx), self.dim)
            return np.clip(self.x[:, idx] + step, self.low, self.high)

        def accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> None:
            better = f <= self.f[:, idx]
            self.x[:, idx] = np.where(better[..., None], x, self.x[:, idx])
            self.f[:, idx] = np.where(better, f, self.f[:, idx])

        def memory(self) -> tuple[np.ndarray, np.ndarray]:
            return self.x, self.f

    Local.defaults = {"sigma": 0.1}
    return Local


def _old_style() -> type[Optimizer]:
    class LocalOld(Optimizer):
        name = "local-old"
        defaults = {"sigma": 0.1}  # noqa: RUF012

        def _configure(self) -> None:
            self.sigma = self._number(self._options, "sigma", 0.0, open_low=True)

        def _init_state(self, x: np.ndarray, f: np.ndarray) -> None:
            self.x, self.f = x.copy(), f.copy()

        def _propose(self, idx: np.ndarray) -> np.ndarray:
            step = self.sigma * self._width * self._normal(len(idx), self._dim)
            return np.clip(self.x[:, idx] + step, self._low, self._high)

        def _accept(self, idx: np.ndarray, x: np.ndarray, f: np.ndarray) -> None:
            better = f <= self.f[:, idx]
            self.x[:, idx] = np.where(better[..., None], x, self.x[:, idx])
            self.f[:, idx] = np.where(better, f, self.f[:, idx])

        def _memory(self) -> tuple[np.ndarray, np.ndarray]:
            return self.x, self.f

    return LocalOld


def test_a_new_style_optimizer_defines_no_underscore_name_and_gives_no_warning() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cls = _new_style()
        res = minimize(sphere, bounds=BOX, method=cls, budget=300, rng=1)
    assert res.nfev == 300 and res.fun < 0.05


def test_old_underscore_hooks_warn_at_definition_and_give_the_same_runs() -> None:
    with pytest.warns(DeprecationWarning, match="is deprecated: name the hook") as caught:
        old = _old_style()
    assert sorted(str(w.message).split(" ")[0].split(".")[-1] for w in caught) == sorted(
        ["_configure", "_init_state", "_propose", "_accept", "_memory"])
    assert all(w.filename == __file__ for w in caught)  # the class statement's line
    with pytest.warns(DeprecationWarning, match=r"Optimizer\._(normal|number) is deprecated|call normal"):
        ran_old = minimize(sphere, bounds=BOX, method=old, budget=300, rng=1)
    ran_new = minimize(sphere, bounds=BOX, method=_new_style(), budget=300, rng=1)
    assert np.array_equal(ran_old.history, ran_new.history)
    assert np.array_equal(ran_old.x, ran_new.x)


def test_every_underscore_name_warns_and_reaches_the_public_one() -> None:
    opt = SaDE(BOX, rng=3, runs=2)
    twin = SaDE(BOX, rng=3, runs=2)
    for old, new in (("_random", "random"), ("_normal", "normal")):
        with pytest.warns(DeprecationWarning, match=f"call {new}"):
            a = getattr(opt, old)(4)
        assert np.array_equal(a, getattr(twin, new)(4))
    with pytest.warns(DeprecationWarning):
        assert opt._integers(5, 3).shape == (2, 3)
    assert set(LEGACY_HOOKS.values()) <= set(dir(Optimizer))


def test_an_old_style_subclass_of_a_builtin_reaches_the_builtin_through_super() -> None:
    with pytest.warns(DeprecationWarning):
        class Wrapped(SaDE):
            name = "wrapped"

            def _propose(self, idx: np.ndarray) -> np.ndarray:
                self.calls = getattr(self, "calls", 0) + 1
                return super()._propose(idx)

    with pytest.warns(DeprecationWarning, match=r"Optimizer\._propose is deprecated"):
        ours = Wrapped(BOX, budget=200, rng=5)
        res = ours.optimize(sphere)
    plain = minimize(sphere, bounds=BOX, method="sade", budget=200, rng=5)
    assert np.array_equal(res.history, plain.history) and ours.calls == 19


def test_the_box_is_public_and_read_only() -> None:
    opt = SaDE(BOX)
    assert opt.low.tolist() == [0.0, -2.0] and opt.high.tolist() == [1.0, 2.0]
    assert opt.width.tolist() == [1.0, 4.0] and opt.bounds.tolist() == [list(b) for b in BOX]
    with pytest.raises(ValueError, match="read-only"):
        opt.low[0] = 5.0
    assert opt.low[0] == 0.0


def test_builtins_define_only_public_hooks() -> None:
    for cls in OPTIMIZERS.values():
        for klass in cls.__mro__[:-2]:  # (Optimizer holds the deprecated aliases, object none)
            assert not set(LEGACY_HOOKS) & set(vars(klass)), klass
