"""Energy regeneration with the C24 as a pump-motor (thesis appendix A 12.2 and appendix B),
study studies/regeneration.json (also build/ssp/regeneration.ssp).

A prime mover drives the PVplus 360 (MMC, 200 bar) into a gas accumulator,
the system's pressure node. The C24-195 (D1FB + angle controller) motors at
+40 deg and accelerates a flywheel; at 2.5 s it goes over centre to -15 deg
and, turning on in the same direction, pumps into the accumulator and brakes
the flywheel. The run goes through cosim (exchange iterated within
each step).

Energy balance from the FMUs' own loss and storage outputs (all in kJ over
the run, trapezoidal integrals of the recorded powers):

  in:       prime mover, pm.energy.delivered
  stored:   accumulator (acc.energy.stored), flywheel (fly.energy.stored), changes
  lost:     pump and C24 friction and leakage (power.loss), flywheel bearing
            (fly.power.loss), the two setting circuits and swivels
            (p_supply Q_supply - p_tank Q_tank + power.swivel: metering,
            chamber leakage, swivel friction, the swivel's work), and
            the power the circuit returns to the 1 bar tank (p_tank times the
            net flow into the tank)
  residual: in - stored - lost, as a percent of the energy in

Also: energy recovered into the accumulator during braking against the
kinetic energy the flywheel gave up. `--runner ssp` runs the study through
fmpy's SSP runner instead; `--monolithic` prints the same balance of the
monolithic reference (every state in one solver) beside it. Writes
build/studies/regeneration.png and .csv. --help explains every option.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import run_ssp
from .paths import OUT_DIR
from .plots import pyplot, save, write_columns

P_TANK = 1e5
T_BRAKE = 2.5


def _int(t: np.ndarray, y: np.ndarray) -> float:
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)))


@dataclass
class Balance:
    e_in: float
    d_acc: float
    d_fly: float
    loss_pump: float
    loss_motor: float
    loss_fly: float
    control: float
    tank: float
    recovered: float  # accumulator energy gained from T_BRAKE to the end [J]
    kinetic_given: float  # flywheel energy lost from its peak to the end [J]
    speed_peak: float  # [rad/s]

    @property
    def residual(self) -> float:
        return (
            self.e_in
            - self.d_acc
            - self.d_fly
            - self.loss_pump
            - self.loss_motor
            - self.loss_fly
            - self.control
            - self.tank
        )

    def rows(self) -> list[tuple[str, float]]:
        return [
            ("energy in (prime mover)", self.e_in),
            ("accumulator, change", self.d_acc),
            ("flywheel, change", self.d_fly),
            ("pump friction and leakage", self.loss_pump),
            ("C24 friction and leakage", self.loss_motor),
            ("flywheel bearing", self.loss_fly),
            ("setting circuits and swivels (pump + C24)", self.control),
            ("net into the 1 bar tank", self.tank),
            ("residual", self.residual),
        ]


def balance(r: dict[str, np.ndarray], p_tank: float = P_TANK) -> Balance:
    t, p = r["time"], r["acc.pressure"]
    e_in = r["pm.energy.delivered"][-1] - r["pm.energy.delivered"][0]
    ctl = (
        p * r["pump.valve.Q_supply"]
        - p_tank * r["pump.valve.Q_tank"]
        + p * r["motor.valve.Q_supply"]
        - p_tank * r["motor.valve.Q_tank"]
        + r["pump.power.swivel"]
        + r["motor.power.swivel"]
    )
    # flows into the tank: the pump's suction (Q_A into the pump) and case drain, the C24's port B and case,
    # the setting circuits' tank flows
    q_tank = (
        -(r["pump.Q_A"] + r["pump.Q_case"])
        - (r["motor.Q_B"] + r["motor.Q_case"])
        + r["pump.valve.Q_tank"]
        + r["motor.valve.Q_tank"]
    )
    brake = t >= T_BRAKE
    k_peak = int(np.argmax(r["fly.speed"]))
    return Balance(
        e_in=e_in,
        d_acc=r["acc.energy.stored"][-1] - r["acc.energy.stored"][0],
        d_fly=r["fly.energy.stored"][-1] - r["fly.energy.stored"][0],
        loss_pump=_int(t, r["pump.power.loss"]),
        loss_motor=_int(t, r["motor.power.loss"]),
        loss_fly=_int(t, r["fly.power.loss"]),
        control=_int(t, ctl),
        tank=_int(t, p_tank * q_tank),
        recovered=r["acc.energy.stored"][-1] - r["acc.energy.stored"][brake][0],
        kinetic_given=r["fly.energy.stored"][k_peak] - r["fly.energy.stored"][-1],
        speed_peak=float(r["fly.speed"][k_peak]),
    )


def plot(r: dict[str, np.ndarray], path: Path) -> None:
    plt = pyplot()

    t = r["time"]
    fig, ax = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    ax[0].plot(t, r["fly.speed"] * 60 / (2 * math.pi))
    ax[0].set_ylabel("flywheel [rpm]")
    ax[1].plot(t, r["acc.pressure"] / 1e5)
    ax[1].set_ylabel("accumulator [bar]")
    ax[2].plot(t, np.degrees(r["motor.swivel_angle"]), label="C24")
    ax[2].plot(t, np.degrees(r["pump.swivel_angle"]), label="PVplus 360")
    ax[2].axhline(0, color="grey", lw=0.5)
    ax[2].set_ylabel("swivel angle [deg]")
    ax[2].legend(fontsize=8)
    ax[3].plot(t, (r["acc.energy.stored"] - r["acc.energy.stored"][0]) / 1e3, label="accumulator (change)")
    ax[3].plot(t, r["fly.energy.stored"] / 1e3, label="flywheel")
    ax[3].plot(t, r["pm.energy.delivered"] / 1e3, label="delivered by the prime mover")
    ax[3].set_ylabel("energy [kJ]")
    ax[3].set_xlabel("time [s]")
    ax[3].legend(fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
        a.axvline(T_BRAKE, color="k", lw=0.6, ls=":")
    fig.suptitle("Regeneration: PVplus 360 + MMC, C24-195 pump-motor with D1FB, flywheel, accumulator", fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save(fig, path, dpi=110)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--step", type=float, default=2e-4, help="communication step in s (default: %(default)s)")
    ap.add_argument("--stop", type=float, default=5.0, help="stop time in s (default: %(default)s)")
    ap.add_argument("--out", type=Path, default=OUT_DIR, help="folder for the PNG and CSV (default: %(default)s)")
    ap.add_argument(
        "--runner",
        choices=("cosim", "ssp"),
        default="cosim",
        help="co-simulation master: cosim (exchange iterated at each communication point) "
        "or fmpy's SSP runner on build/ssp/regeneration.ssp (default: %(default)s)",
    )
    ap.add_argument(
        "--monolithic",
        action="store_true",
        help="also print the balance of the monolithic reference (fmu-core's reference module "
        "through cargo, rtol 1e-8, the full 5 s)",
    )
    a = ap.parse_args(argv)
    if a.stop <= T_BRAKE + 0.1:
        ap.error(f"--stop must be after the braking starts at {T_BRAKE} s")
    try:
        if a.runner == "ssp":
            r = run_ssp.run("regeneration", a.step, a.stop)
        else:
            r = run_ssp.run_cosim("regeneration", a.step, a.stop)
        ref = None
        if a.monolithic:
            from . import study_errors

            ref = balance(study_errors.monolithic("regeneration"))
    except (RuntimeError, FileNotFoundError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    b = balance(r)
    head = f"{'energy':42s} {a.runner + ' [kJ]':>12s}"
    print(head + (f" {'monolithic [kJ]':>16s}" if ref else ""))
    for (n, v), w in zip(b.rows(), ref.rows() if ref else [(None, None)] * len(b.rows())):
        print(f"{n:42s} {v / 1e3:12.2f}" + (f" {w[1] / 1e3:16.2f}" if ref else ""))
    print(f"residual {100 * b.residual / b.e_in:+.3f} % of the energy in")
    print(
        f"flywheel peak {b.speed_peak * 60 / (2 * math.pi):.0f} rpm; braking: flywheel gave up {b.kinetic_given / 1e3:.1f} kJ, "
        f"accumulator gained {b.recovered / 1e3:.1f} kJ ({100 * b.recovered / b.kinetic_given:.1f} %)"
    )
    write_columns(a.out / "regeneration.csv", {k: v[::10] for k, v in r.items()})  # every 10th row
    plot(r, a.out / "regeneration.png")
    print(f"wrote {a.out / 'regeneration.png'} and .csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
