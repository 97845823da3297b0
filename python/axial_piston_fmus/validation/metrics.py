"""Comparison metrics: RMS and max error, steady-state error, rise and settling time per step.

Steps are found in the step channel's input (compensator pressure or
command): a step starts where the input leaves its previous level by more
than ``threshold`` of its range within ``window`` s. A step's segment lasts
until the next step (or the end). For each segment and for the measured and
the simulated response y:
  - y0 = mean of y over the 5 % of the segment before the step (at least
    ``pre`` s), yf = mean of y over the last ``final_fraction`` of the segment;
  - rise time: 10 % -> 90 % of the way from y0 to yf (first crossings);
  - settling time: from the step start to the last time |y - yf| exceeds
    ``band`` x |yf - y0| (2 % by default);
  - steady-state error: simulated yf minus measured yf.
For a first-order response y = 1 - exp(-t/tau) these give tau ln 9 and tau ln 50.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class StepResponse:
    t_step: float
    y0: float
    yf: float
    rise_time: float  # s (nan if it never reaches 90 %)
    settling_time: float  # s


@dataclass
class StepMetrics:
    index: int
    t_step: float
    t_end: float
    measured: StepResponse
    simulated: StepResponse

    @property
    def steady_state_error(self) -> float:
        return self.simulated.yf - self.measured.yf


@dataclass
class Metrics:
    rms: float
    max: float
    integral_sq: float  # integral of the squared error [unit^2 s]
    steps: list[StepMetrics]


def find_steps(
    t: np.ndarray, u: np.ndarray, threshold: float = 0.05, window: float = 0.02, min_spacing: float = 0.05
) -> list[float]:
    """Times where u steps (changes by > threshold*range within window)."""
    dt = float(np.median(np.diff(t)))
    w = max(1, int(round(window / dt)))
    r = np.ptp(u)
    if r == 0:
        return []
    du = np.abs(u[w:] - u[:-w])
    idx = np.flatnonzero(du > threshold * r)
    steps: list[float] = []
    for i in idx:
        ts = t[i]
        if not steps or ts - steps[-1] > max(min_spacing, window):
            # refine: first sample in [i, i+w] where the change exceeds 10 % of the jump
            seg = np.abs(u[i : i + w + 1] - u[i])
            jump = seg.max()
            k = i + int(np.argmax(seg > 0.1 * jump))
            steps.append(float(t[max(0, k - 1)]))
    return steps


def step_response(
    t: np.ndarray,
    y: np.ndarray,
    t_step: float,
    t_end: float,
    pre: float = 0.005,
    final_fraction: float = 0.2,
    band: float = 0.02,
) -> StepResponse:
    m = (t >= t_step) & (t <= t_end)
    ts, ys = t[m], y[m]
    seg_len = t_end - t_step
    before = (t < t_step) & (t >= t_step - max(pre, 0.05 * seg_len))
    y0 = float(np.mean(y[before])) if before.any() else float(ys[0])
    fin = ts >= t_end - final_fraction * seg_len
    yf = float(np.mean(ys[fin]))
    d = yf - y0
    if d == 0:
        return StepResponse(t_step, y0, yf, float("nan"), 0.0)
    f = (ys - y0) / d
    i10 = np.flatnonzero(f >= 0.1)
    i90 = np.flatnonzero(f >= 0.9)
    rise = float("nan")
    if i10.size and i90.size:
        rise = float(_cross(ts, f, 0.9, i90[0]) - _cross(ts, f, 0.1, i10[0]))
    out = np.flatnonzero(np.abs(ys - yf) > band * abs(d))
    settle = 0.0 if not out.size else float(ts[min(out[-1] + 1, len(ts) - 1)] - t_step)
    return StepResponse(t_step, y0, yf, rise, settle)


def _cross(t: np.ndarray, f: np.ndarray, level: float, i: int) -> float:
    """Time where f crosses level between samples i-1 and i (linear)."""
    if i == 0 or f[i] == f[i - 1]:
        return float(t[i])
    return float(t[i - 1] + (level - f[i - 1]) / (f[i] - f[i - 1]) * (t[i] - t[i - 1]))


def compute(
    t: np.ndarray,
    measured: np.ndarray,
    simulated: np.ndarray,
    u: np.ndarray | None = None,
    t_from: float = 0.0,
    **step_kw,
) -> Metrics:
    m = t >= t_from
    e = simulated[m] - measured[m]
    dt = np.diff(t[m])
    isq = float(np.sum(0.5 * (e[1:] ** 2 + e[:-1] ** 2) * dt))
    steps: list[StepMetrics] = []
    if u is not None:
        st = find_steps(t, u)
        bounds = st + [float(t[-1])]
        for k, ts in enumerate(st):
            te = bounds[k + 1]
            steps.append(
                StepMetrics(
                    k + 1,
                    ts,
                    te,
                    step_response(t, measured, ts, te, **step_kw),
                    step_response(t, simulated, ts, te, **step_kw),
                )
            )
    return Metrics(float(np.sqrt(np.mean(e**2))), float(np.max(np.abs(e))), isq, steps)
