"""Appendix A internal studies as parameter sweeps of the PVplus 360 FMU, with plots.

  chain     chain length setting_piston_A.lchain vs the setting-piston torque
            (torque.setting_piston at a fixed setting-chamber pressure, over
            the swivel angle range: a slow stroke from max to min)
  mass      pumping-piston mass pumping_group.mp vs the pumping-group inertia
            torque (torque.pumping_group at max angle and rated speed); the
            closed form is linear in the mass: the slope and R^2 of a line
            fit are printed
  orifice   setting time vs lubrication orifice diameter (chamber_A.lubrication_d,
            valve mode: after P->A closes the chamber drains through the
            orifice alone and the servo spring strokes the pump back up)

Each study writes <out>/<study>.png and <out>/<study>.csv and prints a table.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from .paths import fmu_dir
from .plots import pyplot, save
from .units import BAR


def _sim(
    fmu: Path,
    start: dict[str, float],
    points: dict[str, tuple[list[float], list[float]]],
    stop: float,
    out: list[str],
    dt: float = 1e-3,
) -> np.ndarray:
    from fmpy import read_model_description, simulate_fmu

    from .validation.simulate import full_input_array

    t = np.arange(0.0, stop + dt / 2, dt)
    ins = {k: np.interp(t, *v) for k, v in points.items()}
    sig = full_input_array(read_model_description(str(fmu)), t, ins)
    return simulate_fmu(
        str(fmu), stop_time=stop, output_interval=dt, input=sig, start_values=start, output=out, validate=False
    )


def study_chain(fmu: Path, out: Path, values_mm: list[float]) -> None:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    rows = []
    for length in values_mm:
        # slow stroke: the servo spring and the chamber move the plate from max to min; the setting
        # piston torque is read against the angle (quasi-static)
        r = _sim(
            fmu,
            {"setting_piston_A.lchain": length * 1e-3, "module.pulsation": 1},
            {"chamber_A.p_measured": ([0, 3], [40 * BAR, 90 * BAR]), "p_B": ([0, 3], [200 * BAR] * 2)},
            3.0,
            ["swivel_angle", "setting_piston_A.torque", "setting_piston_A.force"],
        )
        ang = np.degrees(r["swivel_angle"])
        arm = np.where(
            np.abs(r["setting_piston_A.force"]) > 1,
            r["setting_piston_A.torque"] / np.where(r["setting_piston_A.force"] == 0, 1, r["setting_piston_A.force"]),
            np.nan,
        )
        m = (ang < ang.max() - 0.05) & (ang > ang.min() + 0.05)
        ax.plot(ang[m], 1e3 * np.abs(arm[m]), label=f"lchain = {length:g} mm")
        for a in (2, 10, 18):
            i = np.argmin(np.abs(ang[m] - a)) if m.any() else 0
            rows.append(
                (length, a, float(ang[m][i]), float(1e3 * abs(arm[m][i])), float(r["setting_piston_A.torque"][m][i]))
            )
    ax.set_xlabel("swivel angle [deg]")
    ax.set_ylabel("lever arm |torque / force| of the setting piston [mm]")
    ax.set_title("chain length vs setting-piston torque (lever arm; chamber pressure ramp)")
    ax.grid(True)
    ax.legend()
    fig.tight_layout()
    save(fig, out / "chain.png", dpi=100)
    with (out / "chain.csv").open("w") as f:
        f.write("lchain_mm,angle_target_deg,angle_deg,lever_arm_mm,torque_Nm\n")
        for row in rows:
            f.write(",".join(f"{x:.6g}" for x in row) + "\n")
    print(" lchain [mm]  angle [deg]  lever arm [mm]  torque [N m]")
    for length, _, a, arm_, tq in rows:
        print(f" {length:11.1f}  {a:11.2f}  {arm_:14.3f}  {tq:12.2f}")
    print(f"wrote {out / 'chain.png'}, {out / 'chain.csv'}")


def study_mass(fmu: Path, out: Path, masses: list[float], speed_rpm: float) -> tuple[float, float]:
    plt = pyplot()
    w = speed_rpm * 2 * np.pi / 60
    tq = []
    for mp in masses:
        r = _sim(
            fmu,
            {"pumping_group.mp": mp, "module.pulsation": 1},
            {
                "chamber_A.p_measured": ([0, 0.2], [1 * BAR] * 2),
                "p_B": ([0, 0.2], [1 * BAR] * 2),
                "shaft_speed": ([0, 0.2], [w, w]),
            },
            0.2,
            ["torque.pumping_group", "swivel_angle"],
        )
        tq.append(float(np.mean(r["torque.pumping_group"][-50:])))
    x, y = np.array(masses), np.array(tq)
    slope, icpt = np.polyfit(x, y, 1)
    yfit = slope * x + icpt
    ss = np.sum((y - y.mean()) ** 2)
    r2 = 1 - np.sum((y - yfit) ** 2) / ss if ss > 0 else float("nan")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(x * 1e3, y, "o", label="FMU")
    ax.plot(x * 1e3, yfit, "-", label=f"line: {slope:.4g} N m/kg, R^2 = {r2:.6f}")
    ax.set_xlabel("piston mass with slipper mp [g]")
    ax.set_ylabel("pumping-group inertia torque [N m]")
    ax.set_title(f"pumping-piston mass vs inertia torque at max angle, {speed_rpm:g} rpm")
    ax.grid(True)
    ax.legend()
    fig.tight_layout()
    save(fig, out / "mass.png", dpi=100)
    with (out / "mass.csv").open("w") as f:
        f.write("mp_kg,torque_pumping_group_Nm\n")
        for a, b in zip(x, y):
            f.write(f"{a:.6g},{b:.6g}\n")
    print(" mp [g]   torque [N m]")
    for a, b in zip(x, y):
        print(f" {a * 1e3:6.1f}   {b:12.4f}")
    print(f"linear fit: slope {slope:.6g} N m/kg, intercept {icpt:.4g} N m, R^2 = {r2:.8f}")
    print(f"wrote {out / 'mass.png'}, {out / 'mass.csv'}")
    return slope, r2


class MissingParameter(RuntimeError):
    pass


def study_orifice(fmu: Path, out: Path, diameters_mm: list[float]) -> list[float]:
    """Setting time vs lubrication orifice diameter (thesis appendix A): the
    machine in valve mode starts destroked with its setting chamber fed from
    the 200 bar line through P->A; at 0.05 s P->A closes (A->T stays shut)
    and the chamber drains only through the lubrication orifice
    `chamber_A.lubrication_d` to the case, so the servo spring strokes the
    pump back up. Setting time: until the swivel angle stays within 2 % of
    its final value."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    names = {v.name for v in md.modelVariables}
    par = "chamber_A.lubrication_d"
    if par not in names:
        have = sorted(n for n in names if n.startswith("chamber_A."))
        raise MissingParameter(f"{fmu.name} has no parameter '{par}' (chamber_A parameters: {', '.join(have)})")
    plt = pyplot()
    from .validation.metrics import step_response

    ts = []
    t_end = 6.0
    for d in diameters_mm:
        r = _sim(
            fmu,
            {
                par: d * 1e-3,
                "module.pulsation": 1,
                "module.control_mode": 2,
                "swivel.beta_start": 0.0,
                "chamber_A.p_start": 150 * BAR,
            },
            {
                "valve.area_PA": ([0, 0.05, 0.0501, t_end], [2e-6, 2e-6, 0.0, 0.0]),
                "valve.p_supply": ([0, t_end], [200 * BAR] * 2),
                "p_B": ([0, t_end], [200 * BAR] * 2),
            },
            t_end,
            ["swivel_angle"],
        )
        st = step_response(r["time"], r["swivel_angle"], 0.05, t_end).settling_time
        if st >= t_end - 0.05 - 1e-9:
            st = float("nan")  # did not settle within the run
        ts.append(st)
        print(f"  lubrication orifice {d:.2f} mm: setting time {1e3 * st:.1f} ms", flush=True)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(diameters_mm, np.array(ts) * 1e3, "o-")
    ax.set_xlabel("lubrication orifice diameter [mm]")
    ax.set_ylabel("setting time (2 %) [ms]")
    ax.set_title("PVplus 360: stroke-up through the lubrication orifice alone (200 bar)")
    ax.grid(True)
    fig.tight_layout()
    save(fig, out / "orifice.png", dpi=100)
    print(f"wrote {out / 'orifice.png'}")
    return ts


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="appendix_a_sweeps", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("study", choices=["chain", "mass", "orifice", "all"], help="which study to run")
    ap.add_argument(
        "--fmu", type=Path, default=fmu_dir() / "PVplus_360.fmu", help="machine FMU (default $FMU_DIR/PVplus_360.fmu)"
    )
    ap.add_argument("--out", type=Path, default=Path("build/appendix_a"), help="output folder")
    ap.add_argument(
        "--lchain",
        type=float,
        nargs="+",
        default=[50, 55, 60, 65, 70],
        help="chain lengths [mm] (default 50 55 60 65 70; library value 60 mm, assumed)",
    )
    ap.add_argument(
        "--mp",
        type=float,
        nargs="+",
        default=[0.10, 0.15, 0.20, 0.25, 0.30, 0.35],
        help="piston masses [kg] (default 0.10 .. 0.35; library value 0.25 kg, assumed)",
    )
    ap.add_argument("--speed", type=float, default=1500.0, help="mass study: shaft speed [rpm] (default 1500)")
    ap.add_argument(
        "--diameters",
        type=float,
        nargs="+",
        default=[0.5, 0.7, 1.0, 1.5, 2.0],
        help="orifice study: lubrication orifice diameters [mm]",
    )
    a = ap.parse_args(argv)
    if not a.fmu.is_file():
        print(f"error: FMU {a.fmu} not found (set FMU_DIR or --fmu)", file=sys.stderr)
        return 1
    a.out.mkdir(parents=True, exist_ok=True)
    rc = 0
    for st in ["chain", "mass", "orifice"] if a.study == "all" else [a.study]:
        print(f"== {st}")
        try:
            if st == "chain":
                study_chain(a.fmu, a.out, a.lchain)
            elif st == "mass":
                study_mass(a.fmu, a.out, a.mp, a.speed)
            else:
                study_orifice(a.fmu, a.out, a.diameters)
        except MissingParameter as e:
            print(f"error: {e}", file=sys.stderr)
            rc = 1
    return rc


if __name__ == "__main__":
    sys.exit(main())
