"""Preprocessing of measured channels, with a report of what each step changed.

Steps (each optional, in this order):
  1. resample   onto a uniform grid of step ``dt`` (linear interpolation;
                with a coarser grid than the file, an anti-alias zero-phase
                low-pass at 0.4/dt runs first)
  2. lowpass    zero-phase Butterworth low-pass (``scipy.signal.sosfiltfilt``,
                order ``order``, cut-off ``cutoff`` Hz): no phase lag, so step
                times are kept
  3. smooth     Savitzky-Golay smoothing (window ``smooth_window`` s,
                polynomial order 3): keeps edges better than a moving mean

The change report gives, per channel and step, the RMS and maximum change
(in SI and in % of the channel's range max - min), the change of the range
itself and, for the step channel and the target, the change of the 10-90 %
rise time of the largest step. A shape kept means: small RMS change, small
max change away from the edges, rise time unchanged within a few samples.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import signal

from .data import MeasuredTest


@dataclass(frozen=True)
class PreprocessSettings:
    dt: float | None = 1e-3  # s, uniform grid; None keeps the file's times
    cutoff: float | None = 40.0  # Hz, zero-phase low-pass; None = off
    order: int = 4
    smooth_window: float | None = None  # s, Savitzky-Golay window; None = off
    channels: tuple[str, ...] | None = None  # channels to filter/smooth (default: all)
    cutoff_per_channel: tuple[tuple[str, float | None], ...] = ()  # (channel, Hz or None = no low-pass) overrides
    gap_samples: int = 10  # gaps in the file's time longer than this many samples are reported

    def cutoff_of(self, channel: str) -> float | None:
        for c, f in self.cutoff_per_channel:
            if c == channel:
                return f
        return self.cutoff

    def describe(self) -> str:
        over = "".join(f", {c} {'off' if f is None else f'{f:g} Hz'}" for c, f in self.cutoff_per_channel)
        parts = [
            f"resample dt = {self.dt:g} s" if self.dt else "no resampling",
            (
                f"zero-phase Butterworth low-pass order {self.order} at {self.cutoff:g} Hz"
                if self.cutoff
                else "no low-pass"
            )
            + over,
            f"Savitzky-Golay smoothing over {self.smooth_window:g} s" if self.smooth_window else "no smoothing",
        ]
        return "; ".join(parts)


@dataclass
class StepChange:
    step: str
    channel: str
    rms: float  # SI
    max: float  # SI
    range: float  # SI, channel range before the step
    range_after: float

    @property
    def rms_pct(self) -> float:
        return 100 * self.rms / self.range if self.range > 0 else 0.0

    @property
    def max_pct(self) -> float:
        return 100 * self.max / self.range if self.range > 0 else 0.0


@dataclass
class PreprocessReport:
    settings: PreprocessSettings
    changes: list[StepChange] = field(default_factory=list)
    rise_times: dict[str, tuple[float, float]] = field(default_factory=dict)  # channel -> (before, after) [s]
    gaps: list[str] = field(default_factory=list)  # gaps longer than settings.gap_samples (resampling bridges them)

    def table(self) -> str:
        lines = [
            f"preprocessing: {self.settings.describe()}",
            f"  {'step':9s} {'channel':18s} {'RMS change':>12s} {'% range':>8s} {'max change':>12s} "
            f"{'% range':>8s} {'range kept':>10s}",
        ]
        for c in self.changes:
            kept = 100 * c.range_after / c.range if c.range > 0 else 100.0
            lines.append(
                f"  {c.step:9s} {c.channel:18s} {c.rms:12.4g} {c.rms_pct:8.3f} {c.max:12.4g} "
                f"{c.max_pct:8.3f} {kept:9.2f}%"
            )
        for ch, (a, b) in self.rise_times.items():
            lines.append(
                f"  10-90 % rise time of the largest step of {ch}: {a * 1e3:.2f} ms before, {b * 1e3:.2f} ms after"
            )
        lines.append(
            f"  gaps longer than {self.settings.gap_samples} samples: " + (str(len(self.gaps)) if self.gaps else "none")
        )
        lines += [f"    {g}" for g in self.gaps]
        return "\n".join(lines)


def lowpass(t: np.ndarray, x: np.ndarray, cutoff: float, order: int = 4) -> np.ndarray:
    """Zero-phase Butterworth low-pass on a uniform grid."""
    dt = _uniform_dt(t)
    nyq = 0.5 / dt
    if not 0 < cutoff < nyq:
        raise ValueError(f"low-pass cut-off {cutoff:g} Hz must be between 0 and the Nyquist frequency {nyq:g} Hz")
    sos = signal.butter(order, cutoff / nyq, output="sos")
    padlen = min(len(x) - 1, 3 * (2 * len(sos) + 1) * 10)
    # pad by reflecting about the end values (odd extension keeps the level at the ends)
    return signal.sosfiltfilt(sos, x, padtype="odd", padlen=padlen)


def smooth(t: np.ndarray, x: np.ndarray, window: float, polyorder: int = 3) -> np.ndarray:
    dt = _uniform_dt(t)
    n = int(round(window / dt)) | 1
    if n <= polyorder + 1:
        raise ValueError(f"smoothing window {window:g} s is {n} samples; it needs more than {polyorder + 1}")
    return signal.savgol_filter(x, n, polyorder, mode="interp")


def resample(t: np.ndarray, x: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    n = int(np.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    tn = t[0] + dt * np.arange(n)
    file_dt = float(np.median(np.diff(t)))
    xs = x
    if dt > 1.5 * file_dt and _is_uniform(t):  # anti-alias before going coarser
        xs = lowpass(t, x, 0.4 / dt)
    return tn, np.interp(tn, t, xs)


def _is_uniform(t: np.ndarray) -> bool:
    d = np.diff(t)
    return bool(np.allclose(d, d[0], rtol=1e-6, atol=1e-12))


def _uniform_dt(t: np.ndarray) -> float:
    if not _is_uniform(t):
        raise ValueError("this step needs a uniform time grid: resample first (set dt)")
    return float(t[1] - t[0])


def rise_time_of_largest_step(t: np.ndarray, x: np.ndarray, window: float = 0.05) -> float:
    """10-90 % rise time around the steepest change of x (for the shape check)."""
    dt = float(np.median(np.diff(t)))
    k = int(np.argmax(np.abs(np.gradient(x, t))))
    w = int(round(window / dt))
    a, b = max(0, k - w), min(len(x), k + w)
    seg = x[a:b]
    lo, hi = np.median(x[a : a + max(1, w // 5)]), np.median(x[b - max(1, w // 5) : b])
    if hi == lo:
        return float("nan")
    f = (seg - lo) / (hi - lo)
    i10 = np.argmax(f >= 0.1)
    i90 = np.argmax(f >= 0.9)
    return float((i90 - i10) * dt)


def _change(step: str, ch: str, before: np.ndarray, after: np.ndarray) -> StepChange:
    d = after - before
    return StepChange(
        step, ch, float(np.sqrt(np.mean(d**2))), float(np.max(np.abs(d))), float(np.ptp(before)), float(np.ptp(after))
    )


def apply_target_filter(t: np.ndarray, x: np.ndarray, settings: PreprocessSettings | None, target: str) -> np.ndarray:
    """The filtering the target channel got, applied to a simulated target: both then carry the same
    (zero-phase) smoothing, so the filter does not show up as a model error."""
    if settings is None:
        return x
    fc = settings.cutoff_of(target)
    if fc:
        x = lowpass(t, x, fc, settings.order)
    if settings.smooth_window:
        x = smooth(t, x, settings.smooth_window)
    return x


def preprocess(test: MeasuredTest, settings: PreprocessSettings) -> tuple[MeasuredTest, PreprocessReport]:
    """Returns the preprocessed test (new arrays) and the change report."""
    rep = PreprocessReport(settings)
    t = test.time
    from .daq import time_gaps

    rep.gaps = [f"{g}: bridged by linear interpolation" for _, g in time_gaps(t, settings.gap_samples)]
    if test.meta.get("gaps"):
        rep.gaps += [f"{g.strip()} (recorded by the import)" for g in test.meta["gaps"].split(";") if g.strip()]
    chans = {k: v.copy() for k, v in test.channels.items()}
    which = settings.channels or tuple(chans)
    for c in which:
        if c not in chans:
            raise ValueError(f"preprocess: channel '{c}' not in the test (channels: {', '.join(chans)})")
    shape_channels = [c for c in (test.preset.step_channel, test.preset.target) if c in chans]
    rise_before = {c: rise_time_of_largest_step(t, chans[c]) for c in shape_channels}
    if settings.dt:
        tn = None
        for k, v in chans.items():
            tn, xn = resample(t, v, settings.dt)
            back = np.interp(t, tn, xn)  # compare on the file's times
            rep.changes.append(_change("resample", k, v, back))
            chans[k] = xn
        t = tn
    for k in which:
        fc = settings.cutoff_of(k)
        if fc:
            y = lowpass(t, chans[k], fc, settings.order)
            rep.changes.append(_change("lowpass", k, chans[k], y))
            chans[k] = y
    if settings.smooth_window:
        for k in which:
            y = smooth(t, chans[k], settings.smooth_window)
            rep.changes.append(_change("smooth", k, chans[k], y))
            chans[k] = y
    for c in shape_channels:
        rep.rise_times[c] = (rise_before[c], rise_time_of_largest_step(t, chans[c]))
    out = test.copy_with(t, chans)
    out.preprocessing = settings
    return out, rep
