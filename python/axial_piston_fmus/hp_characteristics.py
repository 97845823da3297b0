"""HP hydraulic proportional control on the V14-110 motor (thesis 6.3, Figures 6-18 and 6-20).

Circuit (two FMUs in cosim; the machine owns its setting chamber):

    V14_110 (control_mode = valve, motoring: p_B = supply, reverse shaft speed)
        chamber_A.pressure, setting_piston_A.position --> HP (p_A, x_piston)
        HP valve.area_PA / valve.area_AT              --> V14_110 (valve.area_PA / AT)

The pilot pressure at X5 goes up in steps and back down; at each level the
motor settles and the displacement fraction is averaged over the end of the
hold. A straight line fitted to the points of the modulating range gives the
two breakpoints (where it meets the flat maximum and the flat minimum) and
the linearity (largest deviation of a point from the line, percent of the
maximum displacement). Expected: flat at maximum up to the threshold, linear
over the modulating range, flat at minimum beyond (control.p_threshold and
control.p_range of the HP FMU; pilot pressures over case pressure).

Writes a PNG (and a CSV of the levels) into build/studies/ and prints a
table. The functions are used by tests/python/test_hp.py. --help explains
every option.
"""

from __future__ import annotations

import argparse
import csv
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .cosim import CoSim
from .paths import FMU_DIR, OUT_DIR
from .plots import pyplot, save
from .units import BAR, RPM

PULSATION = {"off": 1, "mean": 2, "table": 3}
P_CASE = 1 * BAR

CONNECTIONS = [
    "motor.chamber_A.pressure -> hp.p_A",
    "motor.setting_piston_A.position -> hp.x_piston",
    "hp.valve.area_PA -> motor.valve.area_PA",
    "hp.valve.area_AT -> motor.valve.area_AT",
]


@dataclass
class Characteristic:
    """Displacement vs pilot pressure, with the fitted breakpoints."""

    p_threshold_set: float  # HP parameter [Pa]
    p_range_set: float  # HP parameter [Pa]
    pilot: np.ndarray  # pilot pressure over case at each level [Pa] (up, then down)
    disp: np.ndarray  # displacement fraction at each level
    up: np.ndarray  # True for the rising part
    d_max: float  # flat maximum (mean of the points below the threshold)
    d_min: float  # flat minimum
    slope: float  # of the fitted line [1/Pa]
    p_break_1: float  # line meets d_max [Pa]
    p_break_2: float  # line meets d_min [Pa]
    linearity: float  # largest deviation from the line / d_max
    hysteresis: float  # largest |up - down| at the same level / d_max
    time: np.ndarray = field(default_factory=lambda: np.zeros(0))
    trace: dict = field(default_factory=dict)
    wall: float = 0.0


def characteristic(
    p_threshold: float = 15 * BAR,
    p_range: float = 25 * BAR,
    supply: float = 200 * BAR,
    speed_rpm: float = 1500.0,
    step: float = 1e-4,
    hold: float = 0.12,
    level_step: float = 1 * BAR,
    p_top: float | None = None,
    pulsation: str = "mean",
    fmu_dir: Path = FMU_DIR,
    tolerance: float = 1e-6,
) -> Characteristic:
    """Pilot pressure (over case) in steps of `level_step` from 0 to `p_top`
    and back; each level held `hold` seconds; displacement averaged over the
    last quarter of each hold."""
    p_top = p_top if p_top is not None else p_threshold + p_range + 10 * BAR
    n = int(round(p_top / level_step))
    levels = [k * level_step for k in range(n + 1)]
    levels = levels + levels[-2::-1]
    params = {
        "motor.module.control_mode": 2,  # valve
        "motor.module.pulsation": PULSATION[pulsation],
        "motor.shaft_speed": -speed_rpm * RPM,  # motoring with port B at supply pressure
        "motor.p_B": supply,
        "motor.p_A": P_CASE,
        "motor.p_case": P_CASE,
        "motor.valve.p_supply": supply,
        "motor.valve.p_tank": P_CASE,
        "hp.control.p_threshold": p_threshold,
        "hp.control.p_range": p_range,
        "hp.p_supply": supply,
        "hp.p_tank": P_CASE,
        "hp.p_pilot": P_CASE + levels[0],
    }
    fmus = {"motor": fmu_dir / "V14_110.fmu", "hp": fmu_dir / "HP.fmu"}

    def pilot(t: float) -> float:
        k = min(int(t / hold), len(levels) - 1)
        return P_CASE + levels[k]

    rec = [
        "motor.displacement_fraction",
        "motor.chamber_A.pressure",
        "hp.spool.position",
        "motor.setting_piston_A.position",
        "hp.control.piston_target",
    ]
    t0 = time.perf_counter()
    with CoSim(fmus, CONNECTIONS, params, step=step, tolerance=tolerance) as sim:
        r = sim.run(hold * len(levels) - 0.5 * step, rec, inputs={"hp.p_pilot": pilot})
    wall = time.perf_counter() - t0
    t = np.asarray(r["time"])
    d = np.asarray(r["motor.displacement_fraction"])
    disp = np.empty(len(levels))
    for k in range(len(levels)):
        m = (t > (k + 0.75) * hold) & (t <= (k + 1) * hold)
        disp[k] = d[m].mean()
    pilot_levels = np.asarray(levels, dtype=float)
    up = np.arange(len(levels)) <= n
    c = fit(pilot_levels, disp, up, p_threshold, p_range)
    c.time = t
    c.trace = {k: np.asarray(v) for k, v in r.items()}
    c.wall = wall
    return c


def fit(pilot: np.ndarray, disp: np.ndarray, up: np.ndarray, p_threshold: float, p_range: float) -> Characteristic:
    """Breakpoints and linearity from the measured levels alone: the flat
    parts are the points more than 2 bar outside the modulating range the
    data shows (where the displacement is within 0.5 % of its extremes); the
    line is a least-squares fit to the points between 10 % and 90 % of the
    drop."""
    d_hi, d_lo = disp.max(), disp.min()
    span = d_hi - d_lo
    if span < 0.05:
        raise RuntimeError(f"the displacement did not change with the pilot pressure (span {span:.4f})")
    flat_hi = disp > d_hi - 0.005 * d_hi
    flat_lo = disp < d_lo + 0.005 * d_hi
    d_max = disp[flat_hi].mean()
    d_min = disp[flat_lo].mean()
    mid = (disp < d_max - 0.1 * span) & (disp > d_min + 0.1 * span)
    if mid.sum() < 3:
        raise RuntimeError("fewer than 3 levels in the modulating range; use a smaller --level-step")
    slope, icpt = np.polyfit(pilot[mid], disp[mid], 1)
    p1 = (d_max - icpt) / slope
    p2 = (d_min - icpt) / slope
    lin = np.max(np.abs(disp[mid] - (slope * pilot[mid] + icpt))) / d_max
    hyst = 0.0
    for p in np.unique(pilot):
        a, b = disp[(pilot == p) & up], disp[(pilot == p) & ~up]
        if len(a) and len(b):
            hyst = max(hyst, abs(a[0] - b[0]) / d_max)
    return Characteristic(p_threshold, p_range, pilot, disp, up, d_max, d_min, slope, p1, p2, lin, hyst)


def plot(cs: list[Characteristic], path: Path) -> None:
    plt = pyplot()

    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for c in cs:
        lab = f"threshold {c.p_threshold_set / BAR:.0f} bar, range {c.p_range_set / BAR:.0f} bar"
        (line,) = ax.plot(c.pilot[c.up] / BAR, 100 * c.disp[c.up], "o-", ms=3, label=lab + " (rising)")
        ax.plot(
            c.pilot[~c.up] / BAR,
            100 * c.disp[~c.up],
            "x--",
            ms=4,
            color=line.get_color(),
            alpha=0.7,
            label=lab + " (falling)",
        )
        for p in (c.p_threshold_set, c.p_threshold_set + c.p_range_set):
            ax.axvline(p / BAR, color=line.get_color(), lw=0.6, ls=":")
    ax.set_xlabel("pilot pressure at X5 over case [bar]")
    ax.set_ylabel("displacement [% of maximum]")
    ax.set_title("HP control on the V14-110: displacement vs pilot pressure")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save(fig, path, dpi=120)


def write_csv(cs: list[Characteristic], path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["p_threshold [bar]", "p_range [bar]", "direction", "pilot over case [bar]", "displacement [1]"])
        for c in cs:
            for p, d, u in zip(c.pilot, c.disp, c.up):
                w.writerow(
                    [
                        c.p_threshold_set / BAR,
                        c.p_range_set / BAR,
                        "rising" if u else "falling",
                        f"{p / BAR:.3f}",
                        f"{d:.6f}",
                    ]
                )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument(
        "--fmu-dir", type=Path, default=FMU_DIR, help="folder with V14_110.fmu and HP.fmu (default: %(default)s)"
    )
    ap.add_argument("--out", type=Path, default=OUT_DIR, help="folder for the PNG and CSV (default: %(default)s)")
    ap.add_argument(
        "--setting",
        action="append",
        metavar="THRESHOLD:RANGE",
        help="threshold and modulating range in bar, e.g. 15:25; repeat for several curves (default: 15:25 and 10:35)",
    )
    ap.add_argument(
        "--supply", type=float, default=200.0, help="supply (high) pressure at port B in bar (default: %(default)s)"
    )
    ap.add_argument("--speed", type=float, default=1500.0, help="shaft speed in rpm, motoring (default: %(default)s)")
    ap.add_argument("--step", type=float, default=1e-4, help="communication step in s (default: %(default)s)")
    ap.add_argument(
        "--hold", type=float, default=0.12, help="time each pilot level is held in s (default: %(default)s)"
    )
    ap.add_argument(
        "--level-step", type=float, default=1.0, help="pilot pressure increment in bar (default: %(default)s)"
    )
    ap.add_argument(
        "--pulsation",
        choices=sorted(PULSATION),
        default="mean",
        help="the motor's pulsation module (default: %(default)s; 'table' is slower)",
    )
    a = ap.parse_args(argv)
    settings = a.setting or ["15:25", "10:35"]
    cs = []
    for s in settings:
        try:
            th, rg = (float(x) for x in s.split(":"))
        except ValueError:
            ap.error(f"--setting '{s}': expected THRESHOLD:RANGE in bar, e.g. 15:25")
        if th <= 0 or rg <= 0:
            ap.error(f"--setting '{s}': threshold and range must be positive")
        print(f"threshold {th:g} bar, range {rg:g} bar ...", flush=True)
        try:
            c = characteristic(
                th * BAR,
                rg * BAR,
                a.supply * BAR,
                a.speed,
                a.step,
                a.hold,
                a.level_step * BAR,
                pulsation=a.pulsation,
                fmu_dir=a.fmu_dir,
            )
        except (RuntimeError, FileNotFoundError) as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
        cs.append(c)
        print(
            f"  breakpoints {c.p_break_1 / BAR:6.2f} bar (set {th:g}), {c.p_break_2 / BAR:6.2f} bar (set {th + rg:g}); "
            f"max {100 * c.d_max:.2f} %, min {100 * c.d_min:.2f} %; linearity {100 * c.linearity:.2f} % of max; "
            f"hysteresis {100 * c.hysteresis:.2f} %; {c.wall:.1f} s wall",
            flush=True,
        )
    plot(cs, a.out / "hp_displacement_vs_pilot.png")
    write_csv(cs, a.out / "hp_displacement_vs_pilot.csv")
    print(f"wrote {a.out / 'hp_displacement_vs_pilot.png'} and .csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
