"""Energy regeneration study (studies/regeneration.json, regeneration)
through fmpy's SSP runner at its documented step (2e-4 s): the flywheel
accelerates while the C24 motors, the C24 goes over centre with the sign of
its flow at A changing, the flywheel decelerates while the accumulator takes
the energy back, and the energy balance from the FMUs' loss and storage
outputs closes within 1 % of the energy put in."""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pytest

from axial_piston_fmus import regeneration as rg
from axial_piston_fmus import run_ssp, study_errors
from axial_piston_fmus.units import BAR, DEG


@functools.cache
def result() -> dict:
    return run_ssp.run("regeneration")


def test_flywheel_accelerates_then_brakes_over_centre() -> None:
    r = result()
    t, w, a, q = r["time"], r["fly.speed"], r["motor.swivel_angle"], r["motor.Q_A"]
    drive = (t > 0.2) & (t < rg.T_BRAKE)
    assert np.all(np.diff(w[drive]) > 0), "accelerates while the C24 motors"
    assert np.all(q[drive] > 0) and np.all(a[drive] > 39 * DEG), "oil into A at +40 deg"
    k = np.where((a[:-1] > 0) & (a[1:] <= 0))[0]
    assert len(k) == 1 and rg.T_BRAKE < t[k[0]] < rg.T_BRAKE + 0.2, "one crossing of zero angle"
    brake = t > rg.T_BRAKE + 0.3
    assert np.all(np.diff(w[brake]) < 0), "decelerates while the C24 pumps"
    assert np.all(q[brake] < 0), "oil out of A into the accumulator"
    p = r["acc.pressure"]
    assert np.all(np.diff(p[brake]) > 0), "the accumulator charges while braking"
    assert r["pump.swivel_angle"][brake].max() < 0.5 * DEG, "the MMC has destroked the pump above its setting"
    # before braking the MMC holds the accumulator near its 200 bar setting
    held = (t > 1.5) & (t < rg.T_BRAKE)
    assert np.all(np.abs(p[held] - 200 * BAR) < 5 * BAR)


def test_energy_balance_closes_within_one_percent() -> None:
    b = rg.balance(result())
    assert b.e_in > 100e3
    assert abs(b.residual) < 0.01 * b.e_in, [(n, v / 1e3) for n, v in b.rows()]
    # every loss is a loss; the storages changed as the physics says
    assert min(b.loss_pump, b.loss_motor, b.loss_fly, b.control) > 0
    assert b.kinetic_given > 50e3 and 0.5 * b.kinetic_given < b.recovered < b.kinetic_given


def test_energy_terms_agree_with_the_monolithic_reference() -> None:
    """The monolithic reference (both machines, accumulator, controllers,
    flywheel and prime mover in one solver) books the same energies as the
    co-simulated FMUs: its own balance closes, and the co-simulation's energy
    in, recovered energy and peak speed agree with it."""
    ref = study_errors.monolithic("regeneration")
    m = rg.balance(ref)
    assert abs(m.residual) < 1e-4 * m.e_in, [(n, v / 1e3) for n, v in m.rows()]
    # the reference's exact loss integrals (solver states) against the
    # trapezoidal integrals of its sampled loss outputs
    assert ref["ref.energy.machine_loss"][-1] == pytest.approx(m.loss_pump + m.loss_motor, rel=1e-3)
    assert ref["ref.energy.setting_circuits"][-1] == pytest.approx(m.control, rel=1e-2)
    b = rg.balance(result())
    assert b.e_in == pytest.approx(m.e_in, rel=0.01)
    assert b.recovered == pytest.approx(m.recovered, rel=0.01)
    assert b.speed_peak == pytest.approx(m.speed_peak, rel=0.005)


def test_pump_motor_against_an_ideal_motor_and_an_ideal_pump() -> None:
    """Thesis appendix B: with the swivel held, the C24 behaves as an ideal
    motor (at +40 deg) or an ideal pump (at -15 deg) of the same displacement,
    short of its losses: torque and flow differ from the ideal by a few
    percent, in the direction the losses give, and the flywheel's
    acceleration follows the delivered torque exactly."""
    r = result()
    t = r["time"]
    w, disp = r["fly.speed"], r["motor.displacement"]
    dp = r["acc.pressure"] - 1 * BAR  # port A (accumulator) over port B (tank)
    t_ideal = disp * dp / (2 * math.pi)  # torque an ideal machine gives the shaft (motor > 0)
    q_ideal = disp * w / (2 * math.pi)  # flow into A of an ideal machine
    torque = -r["motor.shaft_torque"]  # torque the C24 applies to the flywheel
    motor = (t > 0.5) & (t < rg.T_BRAKE - 0.05)
    pump = t > rg.T_BRAKE + 0.4
    # the pulsation torque (motoring on A) pulls the yoke off +40 deg by the
    # angle controller's steady offset (0.06 deg measured)
    assert np.all(np.abs(r["motor.swivel_angle"][motor] - 40 * DEG) < 0.1 * DEG), "held at +40 deg"
    assert np.all(np.abs(r["motor.swivel_angle"][pump] + 15 * DEG) < 0.2 * DEG), "held at -15 deg"
    # motor: less torque than ideal, more flow than ideal (friction, leakage)
    eff_m = torque[motor] / t_ideal[motor]
    vol_m = q_ideal[motor] / r["motor.Q_A"][motor]
    assert np.all((eff_m > 0.9) & (eff_m < 1.0)), (eff_m.min(), eff_m.max())
    assert np.all((vol_m > 0.9) & (vol_m < 1.0)), (vol_m.min(), vol_m.max())
    # pump: more torque absorbed than ideal, less flow delivered into A
    eff_p = t_ideal[pump] / torque[pump]  # both negative: braking torque
    vol_p = r["motor.Q_A"][pump] / q_ideal[pump]
    assert np.all((eff_p > 0.9) & (eff_p < 1.0)), (eff_p.min(), eff_p.max())
    assert np.all((vol_p > 0.85) & (vol_p < 1.0)), (vol_p.min(), vol_p.max())
    # the flywheel: J dw/dt = torque - bearing friction
    j = 8.0
    acc = np.gradient(w, t)
    fric = r["fly.power.loss"] / np.maximum(w, 1e-6)
    sel = motor | pump
    np.testing.assert_allclose(j * acc[sel], torque[sel] - fric[sel], rtol=0.02, atol=5.0)


def test_script_prints_the_balance(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert rg.main(["--stop", "2.8", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "residual" in out and "accumulator gained" in out
    assert (tmp_path / "regeneration.png").read_bytes()[:4] == b"\x89PNG"
    assert rg.main(["--runner", "ssp", "--stop", "2.8", "--out", str(tmp_path / "s")]) == 0
    assert "ssp [kJ]" in capsys.readouterr().out
