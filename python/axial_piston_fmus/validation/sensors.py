"""Sensor models and channel-delay alignment.

A sensor reads a physical quantity ``x(t)`` (setting-piston travel for the
LVDT, yoke angle for the angle sensor) as

    y(t) = gain * L[x](t - delay) + offset

where ``L`` is an optional first-order lag with ``time_constant`` (the
sensor's electronics / anti-alias filter; 0 = none). Comparing simulation and
measurement, the simulated ``x`` goes through ``dynamics`` (delay and lag)
and the measured ``y`` through ``static_inverse`` ((y - offset) / gain):
both are then in the physical unit of ``x`` and carry the same dynamics.

Channel delays (e.g. of a DAQ's per-channel filters) are removed by
``align``: a channel recorded ``d`` seconds late is shifted earlier by ``d``.
``estimate_delay`` finds the delay between two signals by cross-correlating
their derivatives (sub-sample by parabolic interpolation).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np


@dataclass(frozen=True)
class Sensor:
    kind: str  # "lvdt" or "angle"
    gain: float = 1.0  # reading per SI unit of the measured quantity
    offset: float = 0.0  # reading at zero (SI unit of the reading: m for the LVDT, rad for the angle sensor)
    delay: float = 0.0  # s
    time_constant: float = 0.0  # s, first-order lag (0: none)

    def __post_init__(self) -> None:
        if not np.isfinite(self.gain) or self.gain == 0:
            raise ValueError(f"sensor {self.kind}: gain = {self.gain} must be finite and non-zero")
        if self.delay < 0 or not np.isfinite(self.delay):
            raise ValueError(f"sensor {self.kind}: delay = {self.delay} s must be >= 0")
        if self.time_constant < 0 or not np.isfinite(self.time_constant):
            raise ValueError(f"sensor {self.kind}: time_constant = {self.time_constant} s must be >= 0")

    def with_(self, **kw) -> Sensor:
        return replace(self, **kw)

    def dynamics(self, t: np.ndarray, x: np.ndarray) -> np.ndarray:
        """Delay and lag of the sensor applied to x(t) (uniform or not)."""
        y = delay_signal(t, x, self.delay)
        if self.time_constant > 0:
            y = first_order_lag(t, y, self.time_constant)
        return y

    def forward(self, t: np.ndarray, x: np.ndarray) -> np.ndarray:
        """The reading the sensor gives for x(t)."""
        return self.gain * self.dynamics(t, x) + self.offset

    def static_inverse(self, y: np.ndarray) -> np.ndarray:
        return (np.asarray(y, float) - self.offset) / self.gain


def delay_signal(t: np.ndarray, x: np.ndarray, delay: float) -> np.ndarray:
    """x(t - delay), held at x[0] before the start."""
    if delay == 0:
        return np.asarray(x, float).copy()
    return np.interp(np.asarray(t) - delay, t, x, left=x[0], right=x[-1])


def first_order_lag(t: np.ndarray, x: np.ndarray, tau: float) -> np.ndarray:
    """Exact discretisation of tau*y' + y = x with x linear between samples; y(0) = x(0)."""
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    y = np.empty_like(x)
    y[0] = x[0]
    dt = np.diff(t)
    a = np.exp(-dt / tau)
    # ramp-invariant: y_{k+1} = a y_k + (1-a) x_k + dx (1 - tau/dt (1-a))
    b = tau / dt * (1 - a)
    for k in range(len(dt)):
        dx = x[k + 1] - x[k]
        y[k + 1] = a[k] * y[k] + (1 - a[k]) * x[k] + dx * (1 - b[k])
    return y


def align(t: np.ndarray, x: np.ndarray, delay: float) -> np.ndarray:
    """A channel recorded ``delay`` seconds late, moved back onto the common time base."""
    if delay == 0:
        return np.asarray(x, float).copy()
    return np.interp(np.asarray(t) + delay, t, x, left=x[0], right=x[-1])


def estimate_delay(t: np.ndarray, reference: np.ndarray, signal: np.ndarray, max_delay: float) -> float:
    """Delay d >= -max_delay..max_delay such that signal(t) ~ reference(t - d).

    Needs a uniform grid. Uses the cross-correlation of the derivatives (so
    offsets do not matter) and a parabola through the peak.
    """
    dt = float(np.median(np.diff(t)))
    if not np.allclose(np.diff(t), dt, rtol=1e-6, atol=1e-12):
        raise ValueError("estimate_delay needs a uniform time grid (resample first)")
    a = np.diff(reference) - np.mean(np.diff(reference))
    b = np.diff(signal) - np.mean(np.diff(signal))
    m = int(round(max_delay / dt))
    lags = np.arange(-m, m + 1)
    n = len(a)
    c = np.array([np.dot(a[max(0, -k) : n - max(0, k)], b[max(0, k) : n - max(0, -k)]) for k in lags])
    i = int(np.argmax(c))
    frac = 0.0
    if 0 < i < len(c) - 1:
        den = c[i - 1] - 2 * c[i] + c[i + 1]
        if den != 0:
            frac = 0.5 * (c[i - 1] - c[i + 1]) / den
    return float((lags[i] + frac) * dt)
