"""Tuning constraints on an analytic objective (no FMU): stiction >= Coulomb is hard in the GA and
in every gradient method, the GA never ends worse than its start, the gradient methods start where
they are told, and the bounds are narrowed to the feasible set."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from axial_piston_fmus.validation.tuning import (
    FRICTION,
    GASettings,
    ParamSpec,
    UnitBox,
    check_bounds,
    enforce_karnopp,
    run_ga,
    run_gradient,
)


class FakePool:
    """Stands in for tuning.Pool: J = sum ((x - target) / scale)^2, every evaluated point kept."""

    def __init__(self, specs: list[ParamSpec], target: dict[str, float]) -> None:
        self.specs = specs
        self.names = [s.name for s in specs]
        self.target = np.array([target[n] for n in self.names])
        self.scale = np.array([s.range for s in specs])
        self.evaluations = 0
        self.n_workers = 1
        self.seen: list[np.ndarray] = []

    def map(self, X: np.ndarray, want_residuals: bool = False) -> list[tuple[float, Any, str]]:
        out = []
        for x in np.atleast_2d(np.asarray(X, float)):
            self.seen.append(x.copy())
            r = (x - self.target) / self.scale
            out.append((float(r @ r), r if want_residuals else None, ""))
        self.evaluations += len(out)
        return out


# the unconstrained optimum breaks Karnopp: Coulomb 30 N.m above stiction 10 N.m
INFEASIBLE = {"friction.viscous": 3.0, "friction.coulomb": 30.0, "friction.stiction": 10.0}


def _feasible(x: np.ndarray, names: list[str]) -> bool:
    return x[names.index("friction.stiction")] >= x[names.index("friction.coulomb")] - 1e-12


def test_ga_keeps_stiction_at_least_coulomb() -> None:
    pool = FakePool(FRICTION, INFEASIBLE)
    res = run_ga(pool, GASettings(pop_size=20, generations=8, seeds=(1,)))
    assert _feasible(res.x, pool.names), res.x
    assert all(_feasible(x, pool.names) for x in pool.seen), "an infeasible point was evaluated"
    # the constrained optimum lies on stiction = Coulomb, between 10 and 30 N.m
    c, st = res.x[1], res.x[2]
    assert 5 < c < 35 and abs(st - c) < 10


def test_ga_never_ends_worse_than_its_start() -> None:
    target = {"friction.viscous": 3.0, "friction.coulomb": 12.0, "friction.stiction": 20.0}
    start = np.array([3.0, 12.0, 20.0])  # the start is the optimum itself
    pool = FakePool(FRICTION, target)
    res = run_ga(pool, GASettings(pop_size=10, generations=3, seeds=(2,)), start=start)
    assert res.objective <= 1e-12
    np.testing.assert_allclose(pool.seen[0], start)


@pytest.mark.parametrize("method", ["trf", "L-BFGS-B", "SLSQP"])
def test_gradient_methods_keep_stiction_at_least_coulomb(method: str) -> None:
    pool = FakePool(FRICTION, INFEASIBLE)
    x0 = np.array([2.0, 15.0, 25.0])
    res = run_gradient(pool, x0, method, max_iter=50)
    np.testing.assert_allclose(pool.seen[0], x0)  # starts where it is told
    assert all(_feasible(x, pool.names) for x in pool.seen), "an infeasible point was evaluated"
    assert _feasible(res.x, pool.names)
    # the constrained optimum of this quadratic: on the line c = st, at the range-weighted mean
    w_c, w_s = 1 / 60**2, 1 / 90**2
    expect = (30 * w_c + 10 * w_s) / (w_c + w_s)
    assert res.x[1] == pytest.approx(expect, abs=0.5) and res.x[2] == pytest.approx(expect, abs=0.5)
    assert res.x[0] == pytest.approx(3.0, abs=0.05)


def test_unit_box_round_trip_and_feasibility() -> None:
    box = UnitBox(FRICTION)
    rng = np.random.default_rng(0)
    for u in rng.random((200, 3)):
        x = box.to_x(u)
        assert x[2] >= x[1] and 0 <= x[1] <= 60 and 0 <= x[2] <= 90
    x = np.array([2.0, 15.0, 25.0])
    np.testing.assert_allclose(box.to_x(box.to_u(x)), x)


def test_enforce_and_bounds() -> None:
    np.testing.assert_allclose(
        enforce_karnopp(np.array([1.0, 17.1, 16.9]), ["friction.viscous", "friction.coulomb", "friction.stiction"]),
        [1.0, 17.1, 17.1],
    )
    specs, notes = check_bounds(
        [ParamSpec("friction.coulomb", 0, 100, "N.m"), ParamSpec("friction.stiction", 5, 90, "N.m")]
    )
    assert (specs[0].upper, specs[1].lower) == (90, 5) and len(notes) == 1 and "narrowed to 0 .. 90" in notes[0]
    only, notes = check_bounds([ParamSpec("friction.stiction", 0, 90, "N.m")], {"friction.coulomb": 15.0})
    assert only[0].lower == 15.0 and "fixed Coulomb friction 15" in notes[0]
    with pytest.raises(ValueError, match="no room for stiction >= Coulomb"):
        check_bounds([ParamSpec("friction.stiction", 0, 10, "N.m")], {"friction.coulomb": 15.0})
