"""The chamber-swivel resonance of a machine's setting system: its frequency
and damping ratio, measured by a ring-down of the FMU, and the seal damping
the design rule asks for.

Ring-down (the check, independent of any parameter formula): the machine in
valve mode with both metering edges closed (the setting chamber trapped, only
its leakage), pulsation off, shaft at 1500 rpm, port B at the system
pressure, port A and case at 1 bar; Coulomb, stiction and the load- and
pressure-dependent friction terms set to zero (they are amplitude-dependent
and stop a small oscillation dead; the viscous terms stay). The chamber
starts at the pressure that holds the swivel at the operating angle (found
from the FMU's torque.active in measured_pressure mode) and the swivel with a
small velocity; the swivel angle then rings down. A damped sinusoid plus a
slow linear drift (leakage) is fitted to it by least squares: frequency and
damping ratio zeta = sigma / sqrt(sigma^2 + omega^2).

Rule (what sets the seal damping, `--rule`): the torsional stiffness of the
trapped chamber at the operating point, k = K_oil A^2 (dx/dbeta)^2 / V
(A from dF/dp of the piston force, dx/dbeta from the piston and swivel
velocities, V = chamber_A.volume, J_eff = swivel_inertia_effective, all read
from the FMU), and the seal viscous coefficient that gives the target damping
ratio together with the swivel's viscous friction c_sw:
c_seal = (2 zeta_t sqrt(k J_eff) - c_sw) / (dx/dbeta)^2.

    .venv/bin/python -m axial_piston_fmus.setting_resonance PVplus_360 --set setting_piston_A.seal_viscous=1800
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from .cosim import CoSim
from .paths import FMU_DIR
from .units import BAR

RPM = 2 * math.pi / 60


@dataclass
class Point:
    """Operating point of the ring-down."""

    p_sys: float = 300 * BAR
    beta_frac: float = 0.5  # swivel angle as a fraction of beta_max
    speed: float = 1500 * RPM
    p_chamber_b: float = 100 * BAR  # a second setting chamber (C24), held
    v0_frac: float = 0.002  # start amplitude as a fraction of beta_max (velocity = amplitude x omega)


def _names(fmu: Path) -> set[str]:
    return {v.name for v in read_model_description(str(fmu)).modelVariables}


def _start(fmu: Path, name: str) -> float:
    for v in read_model_description(str(fmu)).modelVariables:
        if v.name == name:
            return float(v.start)
    raise KeyError(name)


def _friction_off(names: set[str]) -> dict:
    p = {}
    for n in ("friction.coulomb", "friction.stiction", "friction.mu_coulomb", "friction.mu_stiction"):
        if n in names:
            p[n] = 0.0
    for s in ("A", "B"):
        for q in ("seal_coulomb", "seal_stiction", "seal_pressure"):
            n = f"setting_piston_{s}.{q}"
            if n in names:
                p[n] = 0.0
    return p


def _inputs(pt: Point) -> dict:
    return {
        "shaft_speed": pt.speed,
        "p_A": 1 * BAR,
        "p_B": pt.p_sys,
        "p_case": 1 * BAR,
        "valve.p_supply": pt.p_sys,
        "valve.p_tank": 1 * BAR,
        "valve.area_PA": 0.0,
        "valve.area_AT": 0.0,
    }


def _prefixed(d: dict) -> dict:
    return {f"m.{k}": v for k, v in d.items()}


def _initial(fmu: Path, params: dict, record: list[str]) -> list[float]:
    with CoSim({"m": fmu}, [], _prefixed(params), step=1e-5) as sim:
        sim.initialize()
        return sim.get_many([f"m.{r}" for r in record])


def operating_point(fmu: Path, pt: Point, extra: dict | None = None) -> dict:
    """Chamber pressure holding the swivel at the operating angle, and the
    quantities of the rule there. A second chamber (C24) is held at
    `pt.p_chamber_b`; every setting piston with a seal counts in the rule."""
    names = _names(fmu)
    beta = pt.beta_frac * _start(fmu, "swivel.beta_max")
    base = {"module.pulsation": 1, "swivel.beta_start": beta, **_friction_off(names), **_inputs(pt)}
    two = "chamber_B.p_start" in names
    if two:
        base["chamber_B.p_measured"] = pt.p_chamber_b
        base["chamber_B.p_start"] = pt.p_chamber_b
    base.update(extra or {})
    pistons = [s for s in "AB" if f"setting_piston_{s}.seal_viscous" in names]
    meas = {**base, "module.control_mode": 1, "swivel.velocity_start": 1e-3}
    rec = ["torque.active", "swivel_velocity", "swivel_inertia_effective", "setting_piston_A.force"]
    rec += [f"setting_piston_{s}.velocity" for s in pistons]
    p1, p2 = 50 * BAR, 150 * BAR
    t1, _, _, f1, *_ = _initial(fmu, {**meas, "chamber_A.p_measured": p1}, rec)
    t2, vs, j_eff, f2, *vp = _initial(fmu, {**meas, "chamber_A.p_measured": p2}, rec)
    p_eq = p1 - t1 * (p2 - p1) / (t2 - t1)
    levers = {s: v / vs for s, v in zip(pistons, vp)}
    areas = {"A": abs(f2 - f1) / (p2 - p1)}
    if two:  # the second chamber's piston: its face area from its bore
        d = _start(fmu, "setting_piston_B.d_control")
        areas["B"] = math.pi * d * d / 4
    valve = {**base, "module.control_mode": 2, "chamber_A.p_start": p_eq}
    vols = _initial(fmu, valve, [f"chamber_{s}.volume" for s in areas])
    k_oil = _start(fmu, "fluid.K_oil")
    k = sum(k_oil * areas[s] ** 2 * levers[s] ** 2 / v for s, v in zip(areas, vols))
    c_sw = (extra or {}).get("friction.viscous", _start(fmu, "friction.viscous"))
    return {
        "beta": beta,
        "p_eq": p_eq,
        "area": areas["A"],
        "lever": levers["A"],
        "levers": levers,
        "volume": vols[0],
        "j_eff": j_eff,
        "k": k,
        "f_rule": math.sqrt(k / j_eff) / (2 * math.pi),
        "c_swivel": c_sw,
        "base": base,
    }


def seal_for(op: dict, zeta: float) -> float:
    """Seal viscous coefficient [N.s/m] of each setting piston (all alike)
    the rule gives for target zeta."""
    c_total = 2 * zeta * math.sqrt(op["k"] * op["j_eff"])
    return max(0.0, c_total - op["c_swivel"]) / sum(v * v for v in op["levers"].values())


def ring_down(
    fmu: Path, pt: Point = Point(), extra: dict | None = None, t_end: float = 0.03, step: float = 1e-5
) -> tuple[float, float, np.ndarray, np.ndarray, dict]:
    """Ring-down in valve mode; returns (frequency [Hz], zeta, time, angle, operating point)."""
    op = operating_point(fmu, pt, extra)
    beta_max = _start(fmu, "swivel.beta_max")
    params = {**op["base"], "module.control_mode": 2, "chamber_A.p_start": op["p_eq"]}
    params["swivel.velocity_start"] = pt.v0_frac * beta_max * 2 * math.pi * op["f_rule"]
    with CoSim({"m": fmu}, [], _prefixed(params), step=step, tolerance=1e-8) as sim:
        r = sim.run(t_end, ["m.swivel_angle"])
    t = np.asarray(r["time"])
    y = np.asarray(r["m.swivel_angle"])
    f, zeta = fit_damped(t, y, op["f_rule"])
    return f, zeta, t, y, op


def fit_damped(t: np.ndarray, y: np.ndarray, f_guess: float) -> tuple[float, float]:
    """Least-squares fit of a + b t + e^(-sigma t)(c cos wt + s sin wt):
    (frequency [Hz], damping ratio)."""
    from scipy.optimize import least_squares

    # frequency guess refined from the spectrum of the detrended signal
    yd = y - np.polyval(np.polyfit(t, y, 1), t)
    spec = np.abs(np.fft.rfft(yd * np.hanning(len(yd))))
    freqs = np.fft.rfftfreq(len(yd), t[1] - t[0])
    f0 = freqs[1 + np.argmax(spec[1:])] if spec[1:].max() > 0 else f_guess
    amp = np.abs(yd).max()

    def model(q: np.ndarray) -> np.ndarray:
        a, b, c, s, sigma, w = q
        e = np.exp(-sigma * t)
        return a + b * t + e * (c * np.cos(w * t) + s * np.sin(w * t))

    best = None
    for sig0 in (10.0, 100.0, 1000.0):
        q0 = [y.mean(), 0.0, amp, amp, sig0, 2 * math.pi * f0]
        res = least_squares(lambda q: (model(q) - y) / amp, q0, x_scale="jac")
        if best is None or res.cost < best.cost:
            best = res
    _, _, _, _, sigma, w = best.x
    w = abs(w)
    return w / (2 * math.pi), sigma / math.hypot(sigma, w)


def _parse_set(items: list[str]) -> dict:
    out = {}
    for it in items:
        k, v = it.split("=", 1)
        out[k] = float(v)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("machines", nargs="+", help="model identifiers, e.g. PVplus_360")
    ap.add_argument("--fmus", type=Path, default=FMU_DIR)
    ap.add_argument("--p-sys", type=float, default=300.0, help="system pressure at port B [bar] (default 300)")
    ap.add_argument("--beta", type=float, default=0.5, help="swivel angle as a fraction of beta_max (default 0.5)")
    ap.add_argument("--zeta", type=float, default=0.1, help="target damping ratio of the rule (default 0.1)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=SI", help="parameter override (SI)")
    ap.add_argument("--rule-only", action="store_true", help="print the rule's seal damping, no ring-down")
    a = ap.parse_args(argv)
    pt = Point(p_sys=a.p_sys * BAR, beta_frac=a.beta)
    extra = _parse_set(a.set)
    print(
        f"{'machine':>11} {'beta':>6} {'p_eq':>7} {'A':>8} {'dx/db':>7} {'V':>7} {'J_eff':>8} "
        f"{'f_rule':>7} {'c_seal(rule)':>12} {'f_ring':>7} {'zeta_ring':>9}"
    )
    for m in a.machines:
        fmu = a.fmus / f"{m}.fmu"
        op = operating_point(fmu, pt, extra)
        c_rule = seal_for(op, a.zeta)
        if a.rule_only:
            f, z = math.nan, math.nan
        else:
            f, z, *_ = ring_down(fmu, pt, extra)
        print(
            f"{m:>11} {math.degrees(op['beta']):5.2f}d {op['p_eq'] / BAR:6.1f}b {op['area'] * 1e6:6.0f}mm2 "
            f"{op['lever']:7.4f} {op['volume'] * 1e6:5.0f}cc {op['j_eff']:8.5f} {op['f_rule']:6.0f}Hz "
            f"{c_rule:10.0f}Ns/m {f:6.0f}Hz {z:9.4f}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
