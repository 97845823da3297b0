"""Figures of the piston-resolved machine (``module.pulsation = pistons``),
simulated through the FMUs (fmpy, the package's co-simulation master):

- ``pistons_ripple.png``: port-B delivery and shaft torque over two
  revolutions of the PVplus 360 (9 pistons) and of the same machine with 8
  pistons (``pumping_group.z = 8``, a variant: no such machine is sold), at
  its max stop, 200 bar, 1500 rpm; the odd piston count's ripple is the
  smaller one at twice the frequency.
- ``pistons_volume_ripple.png``: the PVplus 360 at its max stop delivering
  into a 1 L volume with a load orifice to tank (pump ``Q_B_step`` into the
  volume, the volume's pressure back to port B, Gauss-Seidel), the port
  pressure over the last revolutions and its spectrum with the ``z n``
  lines.

Each figure's numbers (mean, peak-to-peak, the largest lines) are printed.
PNG files go to ``--out`` (default ``docs/``).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from .cosim import CoSim
from .paths import ROOT, fmu_dir
from .plots import pyplot, save

RPM = 1500.0
W = RPM * 2.0 * math.pi / 60.0
PUMP = {
    "module.pulsation": 4,
    "shaft_speed": W,
    "p_A": 1e5,
    "p_case": 1e5,
    # no control pressure: the servo spring holds the swivel at its max stop
    "chamber_A.p_measured": 1e5,
}


def pump_fmu() -> Path:
    p = fmu_dir() / "PVplus_360.fmu"
    if not p.is_file():
        raise SystemExit(f"error: {p} does not exist: build the FMUs with `cargo xtask build-fmus`")
    return p


def ripple(z: int, step: float, revs: int) -> dict[str, np.ndarray]:
    """Port-B delivery [L/min] (step means) and shaft torque [N.m] over
    ``revs`` revolutions after one to settle, at 200 bar."""
    params = {f"pump.{k}": v for k, v in PUMP.items()}
    params["pump.p_B"] = 201e5
    params["pump.pumping_group.z"] = z
    with CoSim({"pump": pump_fmu()}, [], parameters=params, step=step) as cs:
        period = 2.0 * math.pi / W
        out = cs.run((revs + 1) * period, record=["pump.Q_B_step", "pump.shaft_torque", "pump.shaft_angle"])
    t = np.array(out["time"])
    keep = t >= period - 1e-12
    return {
        "angle": (t[keep] - t[keep][0]) * W * 180.0 / math.pi,
        "delivery": -np.array(out["pump.Q_B_step"])[keep] * 6e4,
        "torque": np.array(out["pump.shaft_torque"])[keep],
    }


def ripple_figure(out: Path, step: float) -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    for z, color in ((9, "tab:blue"), (8, "tab:orange")):
        r = ripple(z, step, 2)
        d, tq = r["delivery"], r["torque"]
        print(
            f"z = {z}: delivery mean {d.mean():.1f} L/min, peak-to-peak {np.ptp(d):.2f} L/min "
            f"({100 * np.ptp(d) / d.mean():.2f} %); torque mean {tq.mean():.1f} N.m, "
            f"peak-to-peak {np.ptp(tq):.1f} N.m"
        )
        label = "PVplus 360, 9 pistons" if z == 9 else "same with 8 pistons (variant)"
        ax[0].plot(r["angle"], d, color=color, label=label)
        ax[1].plot(r["angle"], tq, color=color, label=label)
    ax[0].set_ylabel("delivery at B [L/min]")
    ax[1].set_ylabel("shaft torque [N.m]")
    ax[1].set_xlabel("shaft angle [deg]")
    ax[0].set_title(f"pistons mode: port flow and shaft torque, max stop, 200 bar, {RPM:.0f} rpm")
    ax[0].legend(fontsize=8)
    fig.tight_layout()
    return save(fig, out / "pistons_ripple.png")


def volume_run(step: float, revs: int, area: float) -> dict[str, np.ndarray]:
    """The pump into a 1 L volume with a load orifice of ``area`` [m2] to
    tank; the volume's pressure over the last ``revs`` revolutions."""
    fmus = {"pump": pump_fmu(), "line": fmu_dir() / "Volume.fmu", "load": fmu_dir() / "Orifice.fmu"}
    params = {f"pump.{k}": v for k, v in PUMP.items()}
    params.update(
        {
            "pump.p_B": 200e5,
            "line.volume.V": 1e-3,
            "line.volume.p_start": 200e5,
            "load.p_2": 1e5,
            "load.area": area,
        }
    )
    conns = [
        "-pump.Q_B_step -> line.Q_in_1",
        "load.Q -> line.Q_out_1",
        "line.pressure -> pump.p_B",
        "line.pressure -> load.p_1",
    ]
    period = 2.0 * math.pi / W
    settle = 6
    with CoSim(fmus, conns, parameters=params, step=step, order=["pump", "line", "load"]) as cs:
        out = cs.run((settle + revs) * period, record=["line.pressure"])
    t = np.array(out["time"])
    keep = t >= settle * period - 1e-12
    p = np.array(out["line.pressure"])[keep][:-1]  # whole revolutions
    return {"t": t[keep][:-1] - t[keep][0], "p": p / 1e5}


def volume_figure(out: Path, step: float) -> Path:
    plt = pyplot()
    revs, z = 4, 9
    r = volume_run(step, revs, 5.5e-5)
    p = r["p"]
    spec = np.abs(np.fft.rfft(p - p.mean())) * 2.0 / len(p)
    f = np.fft.rfftfreq(len(p), d=step)
    zn = z * RPM / 60.0
    top = sorted(zip(spec, f), reverse=True)[:3]
    print(
        f"1 L volume: mean {p.mean():.2f} bar, peak-to-peak {np.ptp(p):.3f} bar; largest lines "
        + ", ".join(f"{a:.4f} bar at {fr:.1f} Hz" for a, fr in top)
    )
    fig, ax = plt.subplots(2, 1, figsize=(8, 6))
    ax[0].plot(r["t"] * 1e3, p, color="tab:red")
    ax[0].set_xlabel("time [ms]")
    ax[0].set_ylabel("pressure [bar]")
    ax[0].set_title("PVplus 360 (pistons) into a 1 L volume with a load orifice, 1500 rpm")
    ax[1].stem(f, spec, markerfmt=" ", basefmt=" ")
    for k in range(1, 6):
        ax[1].axvline(k * zn, color="grey", ls=":", lw=0.8)
    ax[1].set_xlim(0, 6 * zn)
    ax[1].set_xlabel(f"frequency [Hz] (dotted: multiples of z n = {zn:.0f} Hz)")
    ax[1].set_ylabel("amplitude [bar]")
    fig.tight_layout()
    return save(fig, out / "pistons_volume_ripple.png")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=ROOT / "docs", help="folder of the PNG files (default: docs/)")
    ap.add_argument(
        "--step",
        type=float,
        default=1e-5,
        help="communication step [s] (default 1e-5: the 1 L volume against the open ports needs it)",
    )
    a = ap.parse_args(argv)
    print(f"wrote {ripple_figure(a.out, a.step)}")
    print(f"wrote {volume_figure(a.out, a.step)}")


if __name__ == "__main__":
    main()
