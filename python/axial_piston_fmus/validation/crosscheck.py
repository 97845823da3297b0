"""Joint tuning of several tests and the leave-one-out cross-check."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from . import metrics
from .simulate import Evaluator, SimSetup, compare
from .tuning import ParamSpec, Pool, TuneResult


@dataclass
class CrossCheck:
    left_out: str
    params: dict[str, float]
    objective_train: float
    metrics: metrics.Metrics

    def line(self) -> str:
        return (
            f"cross-check on '{self.left_out}': RMS {np.degrees(self.metrics.rms):.4f} deg, max "
            f"{np.degrees(self.metrics.max):.4f} deg, J = {self.metrics.integral_sq:.4g} rad^2 s with "
            + ", ".join(f"{n}={v:.4g}" for n, v in self.params.items())
        )


def evaluate(setup: SimSetup, params: dict[str, float]) -> metrics.Metrics:
    """Metrics of one test simulated with ``params``."""
    ev = Evaluator(setup)
    try:
        c = compare(setup, ev.simulate(params))
    finally:
        ev.close()
    return metrics.compute(setup.time, c.angle_measured, c.angle_simulated, t_from=setup.weight_start)


def leave_one_out(
    setups: Sequence[SimSetup],
    specs: Sequence[ParamSpec],
    tune: Callable[[Pool], TuneResult],
    pool_kw: dict | None = None,
    progress: Callable[[str], None] | None = None,
) -> list[CrossCheck]:
    """For each test: tune on the others (jointly), simulate the one left out with the result."""
    out = []
    for k, s in enumerate(setups):
        rest = [x for i, x in enumerate(setups) if i != k]
        if progress:
            progress(f"leave-one-out: tuning on {len(rest)} test(s) without '{s.test_name}'")
        with Pool(rest, specs, **(pool_kw or {})) as pool:
            r = tune(pool)
        cc = CrossCheck(s.test_name, r.as_dict(), r.objective, evaluate(s, r.as_dict()))
        if progress:
            progress("  " + cc.line())
        out.append(cc)
    return out
