"""Preprocessing keeps a step's shape and removes noise; metrics against closed forms; sensor models."""

from __future__ import annotations

import numpy as np
import pytest

from axial_piston_fmus.validation import metrics
from axial_piston_fmus.validation.preprocess import lowpass, resample, smooth
from axial_piston_fmus.validation.sensors import Sensor, align, estimate_delay, first_order_lag


def first_order(t: np.ndarray, t0: float, tau: float, y0: float = 0.0, y1: float = 1.0) -> np.ndarray:
    return np.where(t < t0, y0, y1 + (y0 - y1) * np.exp(-np.clip(t - t0, 0, None) / tau))


def test_lowpass_keeps_step_shape_and_removes_noise() -> None:
    rng = np.random.default_rng(7)
    t = np.arange(0, 1, 1e-3)
    clean = first_order(t, 0.3, 0.02)
    noisy = clean + rng.normal(0, 0.02, len(t))
    f = lowpass(t, noisy, 40.0)
    # noise: RMS of the deviation from the clean signal falls by a measured factor
    # (the filter is linear: filtered noise = filtered noisy - filtered clean). White noise at
    # fs = 1 kHz through a 40 Hz zero-phase 4th-order Butterworth keeps about sqrt(2*40/1000) of its RMS
    before = np.sqrt(np.mean((noisy - clean) ** 2))
    after = np.sqrt(np.mean((f - lowpass(t, clean, 40.0)) ** 2))
    assert after < before / 3, (before, after)
    assert np.sqrt(np.mean((f - clean) ** 2)) < before / 2
    # shape: on the clean response (tau = 20 ms) the filter rounds the corner at the step by < 8 % of
    # the step (measured 6.4 %), changes it by < 1 % RMS, keeps the rise time within 10 %, no phase lag
    fc = lowpass(t, clean, 40.0)
    assert np.max(np.abs(fc - clean)) < 0.08
    assert np.sqrt(np.mean((fc - clean) ** 2)) < 0.01
    r0 = metrics.step_response(t, clean, 0.3, 1.0)
    r1 = metrics.step_response(t, fc, 0.3, 1.0)
    assert abs(r1.rise_time - r0.rise_time) < 0.1 * r0.rise_time
    i50 = lambda y: t[np.argmax(y >= 0.5)]  # noqa: E731
    assert abs(i50(fc) - i50(clean)) <= 2e-3, "zero phase: the 50 % crossing stays"


def test_smooth_and_resample() -> None:
    rng = np.random.default_rng(3)
    t = np.arange(0, 1, 5e-4)
    clean = np.sin(2 * np.pi * 2 * t)
    noisy = clean + rng.normal(0, 0.05, len(t))
    s = smooth(t, noisy, 0.03)
    assert np.sqrt(np.mean((s - clean) ** 2)) < 0.3 * 0.05
    tn, xn = resample(t, clean, 2e-3)
    assert np.allclose(np.diff(tn), 2e-3)
    assert np.max(np.abs(xn - np.sin(2 * np.pi * 2 * tn))) < 1e-3


@pytest.mark.parametrize("tau", [0.005, 0.02, 0.05])
def test_rise_and_settling_time_of_first_order_response(tau: float) -> None:
    t = np.arange(0, 1.2, 1e-4)
    u = np.where(t < 0.1, 0.0, 1.0)
    y = first_order(t, 0.1, tau, 2.0, 5.0)
    m = metrics.compute(t, y, y + 0.01, u=u)
    assert len(m.steps) == 1
    st = m.steps[0]
    assert abs(st.t_step - 0.1) < 2e-4
    yf_expected = 5.0 + (2.0 - 5.0) * np.mean(np.exp(-(t[(t >= 1.2 - 0.22) & (t <= 1.2)] - 0.1) / tau))
    assert st.measured.yf == pytest.approx(yf_expected, abs=1e-6)
    assert st.measured.rise_time == pytest.approx(tau * np.log(9), rel=0.01, abs=2e-4)
    assert st.measured.settling_time == pytest.approx(tau * np.log(50), rel=0.01, abs=2e-4)
    assert st.steady_state_error == pytest.approx(0.01, abs=1e-9)
    assert m.rms == pytest.approx(0.01) and m.max == pytest.approx(0.01)
    assert m.integral_sq == pytest.approx(1e-4 * 1.2, rel=1e-3)


def test_sensor_dynamics_delay_and_lag() -> None:
    t = np.arange(0, 0.5, 1e-4)
    x = np.where(t < 0.1, 0.0, 1.0)
    lag = first_order_lag(t, x, 0.01)
    # sampled, the step is a ramp over the sample before 0.1 s: a step at its midpoint
    ana = first_order(t, 0.1 - 0.5e-4, 0.01)
    assert np.max(np.abs(lag - ana)[t > 0.1002]) < 2e-4
    s = Sensor("lvdt", gain=2.0, offset=0.5, delay=0.004)
    y = s.forward(t, x)
    assert y[np.searchsorted(t, 0.1035)] == pytest.approx(0.5)
    assert y[np.searchsorted(t, 0.1045)] == pytest.approx(2.5)
    np.testing.assert_allclose(s.static_inverse(y), s.dynamics(t, x))
    # delay estimate and alignment on a smooth signal
    sig = np.sin(2 * np.pi * 3 * t) + 0.3 * np.sin(2 * np.pi * 11 * t)
    late = np.interp(t - 0.0037, t, sig, left=sig[0])
    d = estimate_delay(t, sig, late, 0.02)
    assert d == pytest.approx(0.0037, abs=2e-4)
    back = align(t, late, d)
    assert np.max(np.abs(back - sig)[(t > 0.01) & (t < 0.49)]) < 5e-3
    with pytest.raises(ValueError, match="gain"):
        Sensor("lvdt", gain=0.0)
