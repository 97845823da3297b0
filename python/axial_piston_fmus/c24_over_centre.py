"""C24-195 + D1FB + swivel-angle controller going over centre (thesis 7.6 test 2).

Circuit (three FMUs in cosim; the machine owns its two setting
chambers, the D1FB sends the four metering areas, the angle controller
closes the loop on the swivel angle):

    AngleController --command--> D1FB --valve.area_PA/AT/PB/BT--> C24_195 (control_mode = valve)
          ^ angle                  ^ p_A, p_B (chamber pressures)      |
          +------------------------+-----------------------------------+

Port A of the C24 is held at the high pressure and port B low, the shaft
turns forwards at a fixed speed. At +40 deg the C24 motors (oil into A); the
angle set point steps to -10 deg; the yoke goes over centre and the C24
rests as a pump delivering into A: the flow at A and the shaft torque change
sign at zero angle. The servo supply of the D1FB is the high pressure.

Writes build/studies/c24_over_centre.png and .csv; prints the crossing time,
the final angle and the flows. Used by tests/python/test_c24_over_centre.py.
--help explains every option.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from .cosim import CoSim, piecewise_linear
from .paths import FMU_DIR, OUT_DIR
from .plots import pyplot, save, write_columns
from .units import BAR, DEG, LPM, RPM

PULSATION = {"off": 1, "mean": 2, "table": 3}

CONNECTIONS = [
    "c24.swivel_angle -> ctl.angle",
    "ctl.command -> valve.command",
    "c24.chamber_A.pressure -> valve.p_A",
    "c24.chamber_B.pressure -> valve.p_B",
    "valve.valve.area_PA -> c24.valve.area_PA",
    "valve.valve.area_AT -> c24.valve.area_AT",
    "valve.valve.area_PB -> c24.valve.area_PB",
    "valve.valve.area_BT -> c24.valve.area_BT",
]
RECORD = [
    "c24.swivel_angle",
    "c24.Q_A",
    "c24.shaft_torque",
    "c24.chamber_A.pressure",
    "c24.chamber_B.pressure",
    "ctl.command",
    "valve.spool.position",
    "c24.displacement",
]


def run(
    angle_from: float = 40 * DEG,
    angle_to: float = -10 * DEG,
    t_step: float = 0.05,
    t_end: float = 0.6,
    p_high: float = 200 * BAR,
    p_low: float = 5 * BAR,
    speed_rpm: float = 1500.0,
    step: float = 1e-4,
    pulsation: str = "mean",
    fmu_dir: Path = FMU_DIR,
) -> dict[str, np.ndarray]:
    params = {
        "c24.module.control_mode": 2,  # valve
        "c24.module.pulsation": PULSATION[pulsation],
        "c24.shaft_speed": speed_rpm * RPM,
        "c24.p_A": p_high,
        "c24.p_B": p_low,
        "c24.p_case": 1 * BAR,
        "c24.valve.p_supply": p_high,
        "c24.valve.p_tank": 1 * BAR,
        "c24.swivel.beta_start": angle_from,
        "valve.p_P": p_high,
        "valve.p_T": 1 * BAR,
        "ctl.angle_set": angle_from,
        "ctl.angle": angle_from,
    }
    fmus = {"c24": fmu_dir / "C24_195.fmu", "valve": fmu_dir / "D1FB.fmu", "ctl": fmu_dir / "AngleController.fmu"}
    sp = piecewise_linear([(0.0, angle_from), (t_step, angle_from), (t_step, angle_to)])
    with CoSim(fmus, CONNECTIONS, params, step=step, tolerance=1e-6) as sim:
        r = sim.run(t_end, RECORD, inputs={"ctl.angle_set": sp})
    out = {k: np.asarray(v) for k, v in r.items()}
    out["angle_set"] = np.array([sp(t) for t in out["time"]])
    return out


def crossing_time(r: dict[str, np.ndarray]) -> float:
    a = r["c24.swivel_angle"]
    k = np.where((a[:-1] > 0) & (a[1:] <= 0))[0]
    return float(r["time"][k[0] + 1]) if len(k) else math.nan


def plot(r: dict[str, np.ndarray], path: Path) -> None:
    plt = pyplot()

    t = r["time"]
    fig, ax = plt.subplots(3, 1, figsize=(8, 7.5), sharex=True)
    ax[0].plot(t, r["c24.swivel_angle"] / DEG, label="swivel angle")
    ax[0].plot(t, r["angle_set"] / DEG, "k--", lw=0.8, label="set point")
    ax[0].axhline(0, color="grey", lw=0.5)
    ax[0].set_ylabel("angle [deg]")
    ax[0].legend(fontsize=8)
    ax[1].plot(t, r["c24.Q_A"] / LPM, label="Q_A (into the C24 at A)")
    ax[1].axhline(0, color="grey", lw=0.5)
    ax1b = ax[1].twinx()
    ax1b.plot(t, r["c24.shaft_torque"], color="tab:red", lw=0.8, label="shaft torque")
    ax1b.set_ylabel("shaft torque [N.m]", color="tab:red")
    ax[1].set_ylabel("flow [L/min]")
    ax[1].legend(fontsize=8, loc="upper left")
    ax[2].plot(t, r["c24.chamber_A.pressure"] / BAR, label="chamber A")
    ax[2].plot(t, r["c24.chamber_B.pressure"] / BAR, label="chamber B")
    ax2b = ax[2].twinx()
    ax2b.plot(t, r["ctl.command"] * 100, color="k", lw=0.7, label="command")
    ax2b.set_ylabel("command [%]")
    ax[2].set_ylabel("pressure [bar]")
    ax[2].set_xlabel("time [s]")
    ax[2].legend(fontsize=8, loc="upper right")
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("C24-195 + D1FB + angle controller: motor at +40 deg over centre to a pump")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save(fig, path, dpi=120)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument(
        "--fmu-dir",
        type=Path,
        default=FMU_DIR,
        help="folder with C24_195, D1FB and AngleController FMUs (default: %(default)s)",
    )
    ap.add_argument("--out", type=Path, default=OUT_DIR, help="folder for the PNG and CSV (default: %(default)s)")
    ap.add_argument("--from-angle", type=float, default=40.0, help="start angle in deg (default: %(default)s)")
    ap.add_argument(
        "--to-angle", type=float, default=-10.0, help="set point after the step in deg (default: %(default)s)"
    )
    ap.add_argument(
        "--p-high", type=float, default=200.0, help="pressure at port A and servo supply in bar (default: %(default)s)"
    )
    ap.add_argument("--p-low", type=float, default=5.0, help="pressure at port B in bar (default: %(default)s)")
    ap.add_argument("--speed", type=float, default=1500.0, help="shaft speed in rpm (default: %(default)s)")
    ap.add_argument("--step", type=float, default=1e-4, help="communication step in s (default: %(default)s)")
    ap.add_argument("--stop", type=float, default=0.6, help="stop time in s (default: %(default)s)")
    ap.add_argument(
        "--pulsation",
        choices=sorted(PULSATION),
        default="mean",
        help="the C24's pulsation module (default: %(default)s)",
    )
    a = ap.parse_args(argv)
    if not -40 <= a.to_angle <= 40 or not -40 <= a.from_angle <= 40:
        ap.error("angles must lie within the C24's stops, -40 .. 40 deg")
    try:
        r = run(
            a.from_angle * DEG,
            a.to_angle * DEG,
            0.05,
            a.stop,
            a.p_high * BAR,
            a.p_low * BAR,
            a.speed,
            a.step,
            a.pulsation,
            a.fmu_dir,
        )
    except (RuntimeError, FileNotFoundError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    t = r["time"]
    tc = crossing_time(r)
    end = t > t[-1] - 0.05
    print(f"crossed zero angle at t = {tc:.4f} s ({1e3 * (tc - 0.05):.1f} ms after the set-point step)")
    print(f"final angle {np.mean(r['c24.swivel_angle'][end]) / DEG:.3f} deg (set {a.to_angle:g} deg)")
    print(
        f"Q_A {r['c24.Q_A'][t < 0.05].mean() / LPM:.1f} L/min before, {r['c24.Q_A'][end].mean() / LPM:.1f} L/min after"
    )
    write_columns(a.out / "c24_over_centre.csv", {k: r[k] for k in ["time", "angle_set", *RECORD]})
    plot(r, a.out / "c24_over_centre.png")
    print(f"wrote {a.out / 'c24_over_centre.png'} and .csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
