"""MMC constant-pressure compensator on the PVplus 360 (thesis 6.1, Figures 6-4 to 6-7).

Circuit (four FMUs in cosim, design.md "who owns what"):

    PVplus_360 (control_mode = valve)  --Q_B-->  Volume (line)  --p-->  Orifice (load) -> tank
          ^  valve.area_PA/AT                      |  p
          +------------------- MMC <---------------+   (MMC reads the line pressure and
                                                         the machine's chamber_A.pressure)

The machine owns its setting chamber, the volume owns the line pressure; the
volume receives -Q_B (pump delivery), -Q of the load orifice and
-valve.Q_supply (the control oil the MMC takes from the line).

(a) flow vs pressure: the load orifice closes slowly at settings of 100, 200
    and 300 bar; the pump delivers full flow (less its leakage) below the
    setting and cuts off vertically at it (thesis Figure 6-5). Cut-off: the
    line pressure where the delivery has fallen to 90 % of the full flow.
(b) orifice steps at each setting (thesis 6-6, 6-7): the load flow steps
    from 100 to 350 L/min (upstroke: the pressure dips below the setting)
    and back (downstroke: it overshoots); settling = time until the pressure
    stays within +/-2 % of the setting.

With --unit the pump and the MMC are one unit FMU (PVplus_360_MMC, both
integrated in one solver: no coupling error between them); the circuit is
then the unit, the line volume and the load orifice, and every name below
reads as the unit's ("pump.Q_B" is the unit's "pump.Q_B").

Writes PNG plots into build/studies/ and prints a table. --help explains the
options. The functions are used by tests/python/test_mmc.py.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .cosim import CoSim, piecewise_linear
from .paths import FMU_DIR, OUT_DIR
from .plots import pyplot, save
from .units import BAR, LPM

CD, RHO = 0.7, 870.0  # the load orifice (machines/orifice.json)
SETTINGS_BAR = (100, 200, 300)
SETTLING_BAND = 0.02  # +/- 2 % of the setting
PULSATION = {"off": 1, "mean": 2, "table": 3}

CONNECTIONS = [
    "line.pressure -> pump.p_B",
    "line.pressure -> pump.valve.p_supply",
    "-pump.Q_B -> line.Q_in_1",
    "-load.Q -> line.Q_in_2",
    "-pump.valve.Q_supply -> line.Q_in_3",
    "line.pressure -> load.p_1",
    "line.pressure -> mmc.p_sys",
    "pump.chamber_A.pressure -> mmc.p_A",
    "mmc.valve.area_PA -> pump.valve.area_PA",
    "mmc.valve.area_AT -> pump.valve.area_AT",
]

# the same circuit around the unit FMU (instance "unit"): the pump's p_B,
# valve.p_supply and the MMC's p_sys are the unit's p_B; the chamber and
# metering-edge connections are inside the unit
UNIT_CONNECTIONS = [
    "line.pressure -> unit.p_B",
    "-unit.pump.Q_B -> line.Q_in_1",
    "-load.Q -> line.Q_in_2",
    "-unit.pump.valve.Q_supply -> line.Q_in_3",
    "line.pressure -> load.p_1",
]
UNIT_FMU = "PVplus_360_MMC"
P_CASE = 1e5  # the unit's p_case start [Pa]: pressure_setting is above it

RECORD = [
    "line.pressure",
    "pump.Q_B",
    "load.Q",
    "pump.valve.Q_supply",
    "pump.swivel_angle",
    "pump.displacement",
    "pump.chamber_A.pressure",
    "mmc.spool.position",
    "mmc.valve.area_PA",
    "mmc.valve.area_AT",
]


def area_for(q: float, p: float) -> float:
    """Orifice area passing flow q [m3/s] at pressure drop p [Pa]."""
    return q / (CD * math.sqrt(2 * max(p, 1.0) / RHO))


# pump inputs the unit feeds from its own inputs
UNIT_FED = {f"pump.{n}": f"unit.{n}" for n in ("shaft_speed", "p_A", "p_B", "p_case")}


def unit_name(name: str) -> str:
    """A pump or MMC variable of the four-FMU circuit as the unit's."""
    inst, _, var = name.partition(".")
    if name in UNIT_FED:
        return UNIT_FED[name]
    return f"unit.{inst}.{var}" if inst in ("pump", "mmc") else name


class UnitCircuit:
    """The circuit around the unit FMU, read and recorded under the
    four-FMU circuit's names (so the evaluation is the same code)."""

    def __init__(self, sim: CoSim) -> None:
        self.sim = sim

    def __enter__(self) -> UnitCircuit:
        self.sim.__enter__()
        return self

    def __exit__(self, *exc: object) -> None:
        self.sim.__exit__(*exc)

    def get(self, name: str) -> float:
        return self.sim.get(unit_name(name))

    def run(self, stop: float, record: list[str], **kw: object) -> dict:
        r = self.sim.run(stop, [unit_name(n) for n in record], **kw)
        back = {unit_name(n): n for n in record}
        return {back.get(k, k): v for k, v in r.items()}


def circuit(
    p_set: float,
    step: float = 2e-4,
    pulsation: str = "mean",
    fmu_dir: Path = FMU_DIR,
    area0: float = 1e-4,
    extra: dict | None = None,
    unit: bool = False,
) -> CoSim | UnitCircuit:
    """The four-FMU circuit at setting p_set [Pa] (unit: the unit FMU, the
    line and the load)."""
    if unit:
        params = {
            "unit.pump.module.pulsation": PULSATION[pulsation],
            "unit.pressure_setting": p_set - P_CASE,
            "load.area": area0,
        }
        params.update({unit_name(k): v for k, v in (extra or {}).items()})
        fmus = {n: fmu_dir / f"{f}.fmu" for n, f in (("unit", UNIT_FMU), ("line", "Volume"), ("load", "Orifice"))}
        return UnitCircuit(CoSim(fmus, UNIT_CONNECTIONS, params, step=step, tolerance=1e-6))
    params = {
        "pump.module.control_mode": 2,  # valve
        "pump.module.pulsation": PULSATION[pulsation],
        "mmc.p_ref": p_set,
        "load.area": area0,
    }
    params.update(extra or {})
    fmus = {
        n: fmu_dir / f"{f}.fmu"
        for n, f in (("pump", "PVplus_360"), ("mmc", "MMC"), ("line", "Volume"), ("load", "Orifice"))
    }
    return CoSim(fmus, CONNECTIONS, params, step=step, tolerance=1e-6)


def _arrays(r: dict) -> dict:
    return {k: np.asarray(v) for k, v in r.items()}


@dataclass
class Sweep:
    p_set: float
    data: dict
    q_full: float  # delivery at the highest pressure below 0.95 p_set [m3/s]
    flatness: float  # (max - min)/max of the delivery over 0.35 .. 0.95 p_set
    p_cut: float  # line pressure at 90 % of q_full [Pa]
    p_dead: float  # mean line pressure at deadhead [Pa]
    p_dead_span: tuple  # min, max line pressure over the deadhead hold [Pa]
    q_b_dead: float  # mean Q_B at deadhead [m3/s]
    q_geo_dead: float  # displacement flow at deadhead [m3/s]
    q_supply_dead: float  # control oil drawn by the valve at deadhead [m3/s]
    disp_dead: float  # displacement fraction at deadhead

    @property
    def chamber_peak(self) -> float:
        """Highest setting-chamber pressure of the run [Pa]."""
        return float(self.data["pump.chamber_A.pressure"].max())


def sweep(
    p_set: float,
    step: float = 2e-4,
    pulsation: str = "mean",
    fmu_dir: Path = FMU_DIR,
    t_settle: float = 0.15,
    t_rise: float = 0.6,
    t_close: float = 1.5,
    t_hold: float = 0.3,
    extra: dict | None = None,
    unit: bool = False,
) -> Sweep:
    """Close the load orifice slowly: pressure ramp at full flow from 0.3 to
    0.97 p_set, then the area falls linearly to zero, then deadhead."""
    q_est = 530 * LPM
    p0, p1 = 0.3 * p_set, 0.97 * p_set
    a0, a1 = area_for(q_est, p0), area_for(q_est, p1)
    t1 = t_settle + t_rise
    t2 = t1 + t_close

    def area(t: float) -> float:
        if t < t_settle:
            return a0
        if t < t1:
            return area_for(q_est, p0 + (p1 - p0) * (t - t_settle) / t_rise)
        if t < t2:
            return a1 * (t2 - t) / t_close
        return 0.0

    with circuit(p_set, step, pulsation, fmu_dir, area0=a0, extra=extra, unit=unit) as sim:
        r = _arrays(sim.run(t2 + t_hold, RECORD, inputs={"load.area": area}))
        w = sim.get("pump.shaft_speed")
        vmax = sim.get("pump.machine.displacement_max")
    t, p, q = r["time"], r["line.pressure"], -r["pump.Q_B"]
    flat = (t > t_settle) & (t < t1) & (p > 0.35 * p_set) & (p < 0.95 * p_set)
    qf = q[flat]
    below = np.where(flat)[0]
    q_full = q[below[np.argmax(p[below])]]
    flatness = (qf.max() - qf.min()) / qf.max()
    k = np.where((t > t_settle) & (q < 0.9 * q_full))[0][0]  # first sample below 90 %
    f = (0.9 * q_full - q[k - 1]) / (q[k] - q[k - 1])
    p_cut = p[k - 1] + f * (p[k] - p[k - 1])
    dead = t > t2 + 0.5 * t_hold
    return Sweep(
        p_set=p_set,
        data=r,
        q_full=q_full,
        flatness=flatness,
        p_cut=p_cut,
        p_dead=p[dead].mean(),
        p_dead_span=(p[dead].min(), p[dead].max()),
        q_b_dead=r["pump.Q_B"][dead].mean(),
        q_geo_dead=(r["pump.displacement"][dead] * w / (2 * math.pi)).mean(),
        q_supply_dead=r["pump.valve.Q_supply"][dead].mean(),
        disp_dead=(r["pump.displacement"][dead] / vmax).mean(),
    )


@dataclass
class Steps:
    p_set: float
    data: dict
    t_up: float
    t_down: float
    p_before: float  # settled pressure before the upstroke [Pa]
    p_min_up: float  # lowest pressure after the upstroke step [Pa]
    p_up_final: float  # settled pressure after the upstroke [Pa]
    p_max_down: float  # highest pressure after the downstroke step [Pa]
    p_down_final: float
    settle_up: float  # time to stay within +/-2 % of p_set [s] (inf if never)
    settle_down: float

    @property
    def chamber_peak(self) -> float:
        """Highest setting-chamber pressure of the run [Pa]."""
        return float(self.data["pump.chamber_A.pressure"].max())

    @property
    def undershoot(self) -> float:
        return self.p_before - self.p_min_up

    @property
    def overshoot(self) -> float:
        return self.p_max_down - self.p_up_final


def settling_time(t: np.ndarray, p: np.ndarray, t0: float, t1: float, centre: float, band: float) -> float:
    """Time after t0 from which |p - centre| <= band until t1."""
    m = (t >= t0) & (t <= t1)
    tt, pp = t[m], p[m]
    out = np.abs(pp - centre) > band
    if not out.any():
        return 0.0
    last = np.where(out)[0][-1]
    if last == len(tt) - 1:
        return math.inf
    return tt[last + 1] - t0


def steps(
    p_set: float,
    step: float = 2e-4,
    pulsation: str = "mean",
    fmu_dir: Path = FMU_DIR,
    q_low: float = 100 * LPM,
    q_high: float = 350 * LPM,
    t_up: float = 0.35,
    t_hold: float = 0.35,
    extra: dict | None = None,
    unit: bool = False,
) -> Steps:
    """Load-orifice steps: flow q_low -> q_high at t_up (upstroke) and back
    at t_up + t_hold (downstroke); areas sized for the flows at p_set."""
    a_lo, a_hi = area_for(q_low, p_set), area_for(q_high, p_set)
    t_dn = t_up + t_hold
    t_end = t_dn + t_hold
    area = piecewise_linear([(0, a_lo), (t_up, a_lo), (t_up, a_hi), (t_dn, a_hi), (t_dn, a_lo)])
    with circuit(p_set, step, pulsation, fmu_dir, area0=a_lo, extra=extra, unit=unit) as sim:
        r = _arrays(sim.run(t_end, RECORD, inputs={"load.area": area}))
    t, p = r["time"], r["line.pressure"]
    win = 0.05

    def settled(t_a: float) -> float:
        return p[(t > t_a - win) & (t < t_a)].mean()

    band = SETTLING_BAND * p_set
    return Steps(
        p_set=p_set,
        data=r,
        t_up=t_up,
        t_down=t_dn,
        p_before=settled(t_up),
        p_min_up=p[(t >= t_up) & (t < t_dn)].min(),
        p_up_final=settled(t_dn),
        p_max_down=p[t >= t_dn].max(),
        p_down_final=settled(t_end),
        settle_up=settling_time(t, p, t_up, t_dn, p_set, band),
        settle_down=settling_time(t, p, t_dn, t_end, p_set, band),
    )


def plot(sweeps: list[Sweep], step_runs: list[Steps], out: Path) -> list[Path]:
    plt = pyplot()

    out.mkdir(parents=True, exist_ok=True)
    paths = []
    fig, ax = plt.subplots(figsize=(7, 5))
    for s in sweeps:
        ax.plot(s.data["line.pressure"] / BAR, -s.data["pump.Q_B"] / LPM, label=f"setting {s.p_set / BAR:.0f} bar")
        ax.plot(s.p_cut / BAR, 0.9 * s.q_full / LPM, "k.", ms=6)
    ax.set_xlabel("system pressure [bar]")
    ax.set_ylabel("pump delivery -Q_B [L/min]")
    ax.set_title("PVplus 360 + MMC: flow vs pressure (load orifice closing slowly)\ndots: cut-off at 90 % of full flow")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=-10)
    p = out / "mmc_flow_pressure.png"
    fig.tight_layout()
    save(fig, p, dpi=110)
    paths.append(p)

    fig, axs = plt.subplots(3, len(step_runs), figsize=(5 * len(step_runs), 9), sharex=True, squeeze=False)
    for j, s in enumerate(step_runs):
        d = s.data
        t = d["time"]
        a = axs[0][j]
        a.plot(t, d["line.pressure"] / BAR)
        a.axhline(s.p_set / BAR, color="k", lw=0.6)
        for y in (1 - SETTLING_BAND, 1 + SETTLING_BAND):
            a.axhline(y * s.p_set / BAR, color="k", lw=0.4, ls=":")
        a.set_ylabel("system pressure [bar]")
        a.set_title(
            f"setting {s.p_set / BAR:.0f} bar: undershoot {s.undershoot / BAR:.1f} bar, "
            f"overshoot {s.overshoot / BAR:.1f} bar"
        )
        a = axs[1][j]
        a.plot(t, -d["pump.Q_B"] / LPM, label="pump delivery")
        a.plot(t, d["load.Q"] / LPM, label="load orifice")
        a.set_ylabel("flow [L/min]")
        a.legend(loc="upper right")
        a = axs[2][j]
        a.plot(t, np.degrees(d["pump.swivel_angle"]), label="swivel angle [deg]")
        a.plot(t, d["mmc.spool.position"] * 1e3 * 5, label="MMC spool x 5 [mm]")
        a.set_xlabel("time [s]")
        a.legend(loc="upper right")
        for row in axs:
            row[j].grid(alpha=0.3)
    fig.suptitle("PVplus 360 + MMC: load orifice steps (100 -> 350 L/min -> 100 L/min)")
    fig.tight_layout()
    p = out / "mmc_steps.png"
    save(fig, p, dpi=100)
    paths.append(p)
    return paths


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        description="PVplus 360 + MMC + line volume + load orifice: flow-pressure curves and load steps (thesis 6.1)."
    )
    ap.add_argument(
        "--fmus",
        type=Path,
        default=FMU_DIR,
        help="folder with PVplus_360, MMC, Volume and Orifice FMUs "
        "(default build/fmus; build them with `cargo xtask build-fmus`)",
    )
    ap.add_argument("--step", type=float, default=2e-4, help="communication step [s] (default 2e-4)")
    ap.add_argument(
        "--pulsation",
        choices=sorted(PULSATION),
        default="mean",
        help="the machine's module.pulsation: off, mean (default; the period-mean pulsation torque) or table "
        "(the full table: its 450 Hz ripple drives the setting chamber-swivel resonance, damped by the seal friction)",
    )
    ap.add_argument("--settings", default=",".join(map(str, SETTINGS_BAR)), help="settings [bar], comma-separated")
    ap.add_argument(
        "--compare-step",
        type=float,
        default=None,
        metavar="H2",
        help="also run the steps with communication step H2 and print the differences",
    )
    ap.add_argument(
        "--unit",
        action="store_true",
        help=f"the pump and the MMC as one unit FMU ({UNIT_FMU}.fmu: one solver, no coupling between them) "
        "instead of two FMUs coupled by the master",
    )
    ap.add_argument("--out", type=Path, default=OUT_DIR, help="folder for the PNG plots")
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="INST.NAME=SI",
        help="parameter override in SI units, e.g. --set mmc.spool.damping=150 (repeatable)",
    )
    a = ap.parse_args(argv)
    extra = {k: float(v) for k, v in (it.split("=", 1) for it in a.set)}
    settings = [float(x) * BAR for x in a.settings.split(",")]
    sw = [sweep(p, a.step, a.pulsation, a.fmus, extra=extra, unit=a.unit) for p in settings]
    st = [steps(p, a.step, a.pulsation, a.fmus, extra=extra, unit=a.unit) for p in settings]
    what = f"unit FMU {UNIT_FMU}" if a.unit else "PVplus_360 + MMC co-simulated"
    print(f"{what}, communication step {a.step:g} s, pulsation {a.pulsation}" + (f", set {extra}" if extra else ""))
    print("\n(a) flow vs pressure (load orifice closing slowly)")
    print(
        f"{'setting':>8} {'full flow':>10} {'flatness':>9} {'cut-off':>9} {'error':>7} {'deadhead p':>11} "
        f"{'span':>13} {'disp':>6} {'Q_geo':>7} {'leak+ctrl':>9} {'chamber peak':>13}"
    )
    for s in sw:
        print(
            f"{s.p_set / BAR:7.0f}b {s.q_full / LPM:8.1f}Lm {100 * s.flatness:8.2f}% {s.p_cut / BAR:8.2f}b "
            f"{(s.p_cut - s.p_set) / BAR:+6.2f}b {s.p_dead / BAR:10.2f}b "
            f"{s.p_dead_span[0] / BAR:6.2f}-{s.p_dead_span[1] / BAR:6.2f} {100 * s.disp_dead:5.2f}% "
            f"{s.q_geo_dead / LPM:6.2f} {(s.q_geo_dead + s.q_b_dead) / LPM:6.2f}+{s.q_supply_dead / LPM:.2f} "
            f"{s.chamber_peak / BAR:7.1f}b {s.chamber_peak / s.p_set:4.2f}x"
        )
    print(
        "    (Q_geo: displacement flow at deadhead [L/min]; leak+ctrl: leakage Q_geo + Q_B and control oil drawn by the MMC)"
    )
    print(f"\n(b) load steps 100 -> 350 -> 100 L/min; settling into +/-{100 * SETTLING_BAND:.0f} % of the setting")
    print(
        f"{'setting':>8} {'undershoot':>11} {'settle up':>10} {'overshoot':>10} {'settle down':>12} {'final up':>9} {'final down':>11}"
        f" {'chamber peak':>13}"
    )
    for s in st:
        print(
            f"{s.p_set / BAR:7.0f}b {s.undershoot / BAR:9.1f}b {1e3 * s.settle_up:8.1f}ms {s.overshoot / BAR:8.1f}b "
            f"{1e3 * s.settle_down:10.1f}ms {s.p_up_final / BAR:8.2f}b {s.p_down_final / BAR:10.2f}b"
            f" {s.chamber_peak / BAR:7.1f}b {s.chamber_peak / s.p_set:4.2f}x"
        )
    if a.compare_step:
        print(f"\nsame steps with communication step {a.compare_step:g} s (difference to {a.step:g} s)")
        for s in st:
            s2 = steps(s.p_set, a.compare_step, a.pulsation, a.fmus, extra=extra, unit=a.unit)
            print(
                f"{s.p_set / BAR:7.0f}b undershoot {s2.undershoot / BAR:6.2f}b ({(s2.undershoot - s.undershoot) / BAR:+.2f}), "
                f"overshoot {s2.overshoot / BAR:6.2f}b ({(s2.overshoot - s.overshoot) / BAR:+.2f}), "
                f"settle up {1e3 * s2.settle_up:6.1f}ms ({1e3 * (s2.settle_up - s.settle_up):+.1f}), "
                f"settle down {1e3 * s2.settle_down:6.1f}ms ({1e3 * (s2.settle_down - s.settle_down):+.1f})"
            )
    for p in plot(sw, st, a.out):
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
