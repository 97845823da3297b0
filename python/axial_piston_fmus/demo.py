"""Demo: simulate a machine FMU with fmpy and show the swivel angle.

Runs the PVplus 360 FMU on its built-in defaults through a setting-chamber
pressure step at a system pressure of 200 bar and 1500 rpm, as in the
thesis's validation tests: the pump starts at full displacement and strokes
down. Every input of the FMU is given (shaft speed, port and case pressures,
the measured chamber pressure; the valve inputs are unused in the default
control mode and held at their idle values). Prints the swivel angle and the
delivery at a few times and writes a CSV and a PNG with the swivel angle and
the individual torques on the swash plate (thesis Figure 7-5).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from .paths import BUILD_DIR, fmu_dir
from .plots import pyplot, save, write_columns
from .units import BAR, DEG, LPM, RPM
from .validation.simulate import TORQUES  # numpy only: no validation extras needed


def inputs(p_system: float, p_before: float, p_after: float, t_step: float, stop: float, speed: float) -> np.ndarray:
    """The FMU's inputs as fmpy's structured signal array (SI units): a step of
    the setting-chamber pressure at ``t_step``, everything else held."""
    t = np.array([0.0, t_step, t_step, stop])
    held = {
        "shaft_speed": speed,
        "p_A": 1 * BAR,  # inlet
        "p_B": p_system,
        "p_case": 1 * BAR,
        "valve.area_PA": 0.0,
        "valve.area_AT": 0.0,
        "valve.p_supply": p_system,
        "valve.p_tank": 1 * BAR,
    }
    cols = {"time": t, "chamber_A.p_measured": np.array([p_before, p_before, p_after, p_after])}
    cols.update({k: np.full(4, v) for k, v in held.items()})
    sig = np.zeros(4, dtype=[(k, np.float64) for k in cols])
    for k, v in cols.items():
        sig[k] = v
    return sig


def run(fmu: Path, signals: np.ndarray, stop: float, step: float) -> np.ndarray:
    from fmpy import simulate_fmu

    outputs = ["swivel_angle", "setting_piston_A.position", *TORQUES, "Q_B", "shaft_torque"]
    return simulate_fmu(str(fmu), stop_time=stop, step_size=step, output_interval=step, input=signals, output=outputs)


def plot(r: np.ndarray, title: str, path: Path) -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    ax[0].plot(r["time"], r["swivel_angle"] / DEG, "k")
    ax[0].set_ylabel("swivel angle [deg]")
    ax[0].grid(True)
    ax[0].set_title(title, fontsize=10)
    for n in TORQUES:
        ax[1].plot(r["time"], r[n], label=n.split(".")[1], lw=0.8)
    ax[1].set_ylabel("torque on the swash plate [N m]")
    ax[1].set_xlabel("time [s]")
    ax[1].legend(fontsize=8, ncol=4)
    ax[1].grid(True)
    fig.tight_layout()
    return save(fig, path)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="demo", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", type=Path, default=fmu_dir() / "PVplus_360.fmu", help="machine FMU (default: %(default)s)")
    ap.add_argument(
        "--out", type=Path, default=BUILD_DIR / "demo", help="folder for the PNG and CSV (default: %(default)s)"
    )
    ap.add_argument("--p-system", type=float, default=200.0, help="system pressure at port B [bar] (default 200)")
    ap.add_argument("--p-before", type=float, default=30.0, help="setting chamber pressure before the step [bar]")
    ap.add_argument("--p-after", type=float, default=64.0, help="setting chamber pressure after the step [bar]")
    ap.add_argument("--speed", type=float, default=1500.0, help="shaft speed [rpm] (default 1500)")
    ap.add_argument("--t-step", type=float, default=0.05, help="time of the pressure step [s]")
    ap.add_argument("--stop", type=float, default=0.4, help="stop time [s]")
    ap.add_argument("--step", type=float, default=1e-4, help="communication step [s]")
    a = ap.parse_args(argv)
    if not a.fmu.exists():
        print(f"error: FMU {a.fmu} not found; build it with 'cargo xtask build-fmus'", file=sys.stderr)
        return 2
    sig = inputs(a.p_system * BAR, a.p_before * BAR, a.p_after * BAR, a.t_step, a.stop, a.speed * RPM)
    r = run(a.fmu, sig, a.stop, a.step)
    what = f"setting chamber pressure step {a.p_before:g} -> {a.p_after:g} bar at {a.t_step:g} s"
    print(f"{a.fmu.name}: {what}, p_B = {a.p_system:g} bar, {a.speed:g} rpm")
    print("   time [s]   swivel angle [deg]   delivery at B [L/min]")
    for tq in np.linspace(0, a.stop, 9):
        i = int(np.argmin(abs(r["time"] - tq)))
        print(f"   {r['time'][i]:8.3f}   {r['swivel_angle'][i] / DEG:18.3f}   {-r['Q_B'][i] / LPM:21.1f}")
    csv = write_columns(a.out / f"{a.fmu.stem}_step.csv", {n: r[n] for n in r.dtype.names})
    png = plot(r, f"{a.fmu.stem}: {what}, p_B = {a.p_system:g} bar", a.out / f"{a.fmu.stem}_step.png")
    print(f"wrote {png} and {csv}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
