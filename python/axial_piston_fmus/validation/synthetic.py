"""Synthetic tests (clearly labelled synthetic): profiles like the thesis's
PVplus 360 test 1, simulated by the model with known parameters, read by a
sensor model, with noise. Used by the twin experiment, the examples and the
benchmark. Nothing here is rig data.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..units import BAR, RPM
from .data import write_test
from .presets import PVPLUS
from .sensors import Sensor

# Known friction of the twin experiment (provenance: assumed; chosen near the
# library defaults so the stick phases of the profile occur)
TRUE_FRICTION = {"friction.viscous": 3.0, "friction.coulomb": 12.0, "friction.stiction": 20.0}


def pvplus_test1_profile(t_end: float = 2.4, ramp: float = 0.012) -> tuple[np.ndarray, np.ndarray]:
    """Compensator pressure (t, p) points: start at max displacement, steps
    down to ~0.1 of max (about 2 deg), steps back up (both directions), hold
    phases (the swash plate sticks), and a slow ramp at the end (breakaway from
    stick: what makes stiction visible). Pressures for the PVplus 360 library
    machine at 200 bar (assumed rig settings)."""
    levels = [(0.00, 48.0), (0.15, 57.5), (0.45, 61.0), (0.75, 64.5), (1.05, 66.7), (1.35, 62.0), (1.65, 58.0)]
    pts = []
    prev = None
    for t0, p in levels:
        if prev is not None:
            pts.append((t0, prev))
        pts.append((t0 + (ramp if prev is not None else 0.0), p))
        prev = p
    # hold, then a slow ramp down (up-stroke through breakaway) and hold
    pts += [(1.95, 58.0), (2.25, 55.5), (t_end, 55.5)]
    t = np.array([q[0] for q in pts])
    p = np.array([q[1] for q in pts]) * BAR
    return t, p


_ANCHORS: dict[tuple[str, float, float], tuple[float, float]] = {}


def compensator_anchors(fmu: str | Path, p_high: float, speed: float = 1500 * RPM) -> tuple[float, float]:
    """(p_leave, p_low_angle) [Pa]: the compensator pressures at which the swivel leaves the max stop
    and reaches 2 deg, at high pressure ``p_high``, from a slow friction-free ramp (8 s, 20 -> 140
    bar; quasi-static: the swivel follows the force balance). Cached per FMU, pressure and speed."""
    key = (str(fmu), float(p_high), float(speed))
    if key in _ANCHORS:
        return _ANCHORS[key]
    from fmpy import read_model_description, simulate_fmu

    from .simulate import full_input_array

    t = np.array([0.0, 8.0])
    sig = full_input_array(
        read_model_description(str(fmu)),
        t,
        {
            "chamber_A.p_measured": np.array([20.0, 140.0]) * BAR,
            "p_B": np.full(2, p_high),
            "shaft_speed": np.full(2, speed),
        },
    )
    r = simulate_fmu(
        str(fmu),
        stop_time=t[-1],
        output_interval=2e-3,
        input=sig,
        start_values={
            **PVPLUS.start_values,
            "module.pulsation": 2,
            "friction.coulomb": 0.0,
            "friction.stiction": 0.0,
            "friction.mu_coulomb": 0.0,
            "friction.mu_stiction": 0.0,
        },
        output=["swivel_angle", "chamber_A.p_measured"],
        validate=False,
    )
    a, p = r["swivel_angle"], r["chamber_A.p_measured"]
    leave = np.flatnonzero(a < a.max() - np.radians(0.05))
    low = np.flatnonzero(a < np.radians(2.0))
    if not leave.size or not low.size:
        raise RuntimeError(f"{fmu}: the ramp 20 -> 140 bar at {p_high / BAR:g} bar does not stroke the swivel to 2 deg")
    _ANCHORS[key] = (float(p[leave[0]]), float(p[low[0]]))
    return _ANCHORS[key]


# Compensator levels of ``scaled_profile``: (start time [s], level, transition time [s]), the level a
# fraction of the span between leaving the max stop (0) and 2 deg (1), quasi-static and friction-free.
# Start at max; steps down (12 ms: viscous and Coulomb friction), holds where the swivel sticks, and
# slow ramps in both directions after a hold, the last ones reversing the motion (breakaway: what
# makes the stiction visible). Assumed, like the test-1-like profile above.
SCALED_LEVELS = [
    (0.00, -0.6, 0.0),
    (0.15, 0.35, 0.012),
    (0.40, 0.65, 0.012),
    (0.65, 0.95, 0.15),
    (1.00, 0.55, 0.012),
    (1.25, 0.30, 0.20),
    (1.65, 0.75, 0.20),
    (2.05, 0.15, 0.25),
]


def scaled_profile(
    fmu: str | Path, p_high: float, speed: float = 1500 * RPM, t_end: float = 2.4
) -> tuple[np.ndarray, np.ndarray]:
    """Compensator pressure (t, p) points at any high pressure: the levels ``SCALED_LEVELS`` mapped
    through this machine's ``compensator_anchors`` at ``p_high``, so the swivel strokes over the same
    angles at every pressure level."""
    p0, p1 = compensator_anchors(fmu, p_high, speed)
    pts: list[tuple[float, float]] = []
    prev = None
    for t0, f, ramp in SCALED_LEVELS:
        p = p0 + f * (p1 - p0)
        if prev is not None:
            pts.append((t0, prev))
        pts.append((t0 + ramp, p))
        prev = p
    pts.append((t_end, prev))
    return np.array([q[0] for q in pts]), np.array([q[1] for q in pts])


def simulate_truth(
    fmu: str | Path,
    params: dict[str, float],
    dt: float = 5e-4,
    t_end: float = 2.4,
    p_high: float = 200 * BAR,
    speed: float = 1500 * RPM,
    pulsation: int = 2,
    profile: tuple[np.ndarray, np.ndarray] | None = None,
) -> np.ndarray:
    """The model's response to a compensator profile ((t, p) points; default the test-1-like profile
    at 200 bar) with ``params`` set (start values over the preset's); ``pulsation`` is the
    ``module.pulsation`` value (1 off, 2 mean, 3 table, 4 pistons)."""
    from fmpy import read_model_description, simulate_fmu

    from .simulate import full_input_array

    tp, pp = pvplus_test1_profile(t_end) if profile is None else profile
    t = np.arange(0.0, t_end + dt / 2, dt)
    sig = np.zeros(
        len(t),
        dtype=[
            ("time", np.float64),
            ("chamber_A.p_measured", np.float64),
            ("p_B", np.float64),
            ("shaft_speed", np.float64),
        ],
    )
    sig["time"] = t
    sig["chamber_A.p_measured"] = np.interp(t, tp, pp)
    sig["p_B"] = p_high
    sig["shaft_speed"] = speed
    full = full_input_array(read_model_description(str(fmu)), t, {n: sig[n] for n in sig.dtype.names if n != "time"})
    r = simulate_fmu(
        str(fmu),
        stop_time=t_end,
        output_interval=dt,
        input=full,
        relative_tolerance=1e-6,
        start_values={"module.pulsation": pulsation, **PVPLUS.start_values, **params},
        output=["swivel_angle", "setting_piston_A.position", "swivel_state"],
        validate=False,
    )
    out = np.zeros(len(t), dtype=sig.dtype.descr + [(n, np.float64) for n in r.dtype.names if n != "time"])
    for n in sig.dtype.names:
        out[n] = sig[n]
    for n in r.dtype.names:
        if n != "time":
            out[n] = np.interp(t, r["time"], r[n])
    return out


def make_pvplus_test(
    path: str | Path,
    fmu: str | Path,
    params: dict[str, float] | None = None,
    seed: int = 1,
    dt: float = 5e-4,
    t_end: float = 2.4,
    noise_lvdt: float = 0.03e-3,
    noise_p: float = 0.05 * BAR,
    sensor: Sensor | None = None,
    p_high: float = 200 * BAR,
    delay_p_control: float = 0.0,
    label: str = "synthetic PVplus 360 test-1-like profile",
    pulsation: int = 2,
    profile: tuple[np.ndarray, np.ndarray] | None = None,
) -> Path:
    """Write a synthetic measured-data file: model output read by the LVDT model + noise.
    ``pulsation`` and ``profile`` as in ``simulate_truth`` (the file's metadata names the
    pulsation module that made it)."""
    params = dict(TRUE_FRICTION if params is None else params)
    sensor = sensor or Sensor("lvdt", gain=1.02, offset=0.4e-3, delay=2e-3, time_constant=1.5e-3)
    r = simulate_truth(fmu, params, dt=dt, t_end=t_end, p_high=p_high, pulsation=pulsation, profile=profile)
    rng = np.random.default_rng(seed)
    t = r["time"]
    n = len(t)
    lvdt = sensor.forward(t, r["setting_piston_A.position"]) + rng.normal(0, noise_lvdt, n)
    pc = r["chamber_A.p_measured"]
    if delay_p_control:
        pc = np.interp(t - delay_p_control, t, pc, left=pc[0])
    chans = {
        "shaft_speed": r["shaft_speed"] + rng.normal(0, 2 * RPM, n),
        "p_control": pc + rng.normal(0, noise_p, n),
        "p_high": r["p_B"] + rng.normal(0, 2 * noise_p, n),
        "lvdt": lvdt,
    }
    meta = {
        "test": label,
        "synthetic": f"yes - generated by the model with {', '.join(f'{k}={v:g}' for k, v in params.items())} "
        f"(SI), module.pulsation {pulsation}, noise seed {seed}; NOT rig data",
        "source": "axial_piston_fmus.validation.synthetic",
        "sensor.lvdt.gain": f"{sensor.gain:g}",
        "sensor.lvdt.offset": f"{sensor.offset * 1e3:g} mm",
        "sensor.lvdt.delay": f"{sensor.delay * 1e3:g} ms",
        "sensor.lvdt.time_constant": f"{sensor.time_constant * 1e3:g} ms",
    }
    if delay_p_control:
        meta["delay.p_control"] = f"{delay_p_control * 1e3:g} ms"
    return write_test(
        path,
        PVPLUS,
        t,
        chans,
        {"time": "s", "shaft_speed": "rpm", "p_control": "bar(a)", "p_high": "bar(a)", "lvdt": "mm"},
        meta,
        fmt="%.7g",
    )
