"""MMC constant-pressure compensator on the PVplus 360 in co-simulation
(cosim, mmc_characteristics): the thesis 6.1 behaviour
as numbers that would fail if the physics or the coupling were wrong.

Stated limits (docs/controllers.md):
- below the setting the delivery is flat within 3 % (0.35 .. 0.95 of the
  setting; the drop is the pump's leakage);
- cut-off (delivery at 90 % of full flow) within +/-2 bar of the setting;
- steady regulation band: setting -1 bar .. +2 bar (deadhead included);
- load steps 100 <-> 350 L/min: a dip below the setting on the upstroke, an
  overshoot on the downstroke, back within +/-2 % of the setting in 150 ms
  (upstroke) and 300 ms (downstroke).
Communication step 2e-4 s; the machine runs with module.pulsation = mean.
Each limit is checked twice: the pump and the MMC as two FMUs coupled by the
master ("cosim"), and as the unit FMU PVplus_360_MMC ("unit": one solver).
"""

from __future__ import annotations

import csv
import functools
import math
import subprocess
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

from axial_piston_fmus import mmc_characteristics as mc
from axial_piston_fmus.cosim import CoSim, parse_connection, piecewise_linear
from axial_piston_fmus.units import BAR, LPM
from conftest import command

SETTINGS = [100 * BAR, 200 * BAR, 300 * BAR]
BAND = (-1 * BAR, 2 * BAR)
H = 2e-4


MODES = ["cosim", "unit"]


@functools.cache
def sweep(p_set: float, mode: str = "cosim") -> mc.Sweep:
    return mc.sweep(p_set, H, unit=mode == "unit")


@functools.cache
def steps(p_set: float, h: float = H, mode: str = "cosim") -> mc.Steps:
    return mc.steps(p_set, h, unit=mode == "unit")


def each_setting_and_mode(f: Callable[..., None]) -> Callable[..., None]:
    """Parametrize a test over the settings and both circuits."""
    f = pytest.mark.parametrize("mode", MODES)(f)
    return pytest.mark.parametrize("p_set", SETTINGS, ids=lambda p: f"{p / BAR:.0f}bar")(f)


@functools.cache
def pump_data() -> dict:
    """Parameters of the PVplus 360 FMU (start values of its XML)."""
    md = read_model_description(str(mc.FMU_DIR / "PVplus_360.fmu"))
    return {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}


def leakage(p_b: float, p_a: float = 1e5, p_case: float = 1e5) -> float:
    """Volumetric loss at port B from the machine's own parameters [m3/s]:
    cross-port laminar leakage, compression loss, external leakage."""
    d = pump_data()
    w = d["shaft_speed"]
    return (
        d["losses.leak_internal"] * (p_b - p_a)
        + d["losses.compression_volume"] * (p_b - p_a) / d["fluid.K_oil"] * abs(w) / (2 * math.pi)
        + d["losses.leak_external"] * (p_b - p_case)
    )


@each_setting_and_mode
def test_flow_is_flat_below_the_setting_and_cuts_off_at_it(p_set: float, mode: str) -> None:
    s = sweep(p_set, mode)
    assert s.flatness < 0.03, f"delivery varies by {100 * s.flatness:.2f} % below the setting"
    # the flat part is the displacement flow less the leakage at that pressure
    d = pump_data()
    q_geo_max = d["machine.displacement_catalogue"] * d["shaft_speed"] / (2 * math.pi)
    t, p, q = s.data["time"], s.data["line.pressure"], -s.data["pump.Q_B"]
    m = (p > 0.4 * p_set) & (p < 0.9 * p_set) & (t < 0.75)
    expected = q_geo_max - leakage(p[m])
    assert np.max(np.abs(q[m] - expected)) < 0.003 * q_geo_max, "full-stroke delivery = displacement flow - leakage"
    err = s.p_cut - p_set
    assert abs(err) <= 2 * BAR, f"cut-off at {s.p_cut / BAR:.2f} bar for a setting of {p_set / BAR:.0f} bar"
    # vertical: below 10 % of full flow the pressure is still within the band
    low = (q < 0.1 * s.q_full) & (t > 0.75)
    assert low.any()
    assert np.all(p[low] > p_set + BAND[0]) and np.all(p[low] < p_set + BAND[1] + 1 * BAR)


@each_setting_and_mode
def test_deadhead_holds_the_band_and_the_pump_delivers_only_its_leakage(p_set: float, mode: str) -> None:
    s = sweep(p_set, mode)
    lo, hi = s.p_dead_span
    assert p_set + BAND[0] <= lo and hi <= p_set + BAND[1], (
        f"deadhead pressure {lo / BAR:.2f} .. {hi / BAR:.2f} bar, band {p_set / BAR - 1:.0f} .. {p_set / BAR + 2:.0f} bar"
    )
    leak = leakage(s.p_dead)
    assert abs(s.q_geo_dead - leak) < 0.5 * LPM, (
        f"displacement flow {s.q_geo_dead / LPM:.2f} L/min vs leakage {leak / LPM:.2f} L/min at {s.p_dead / BAR:.1f} bar"
    )
    assert abs(s.q_b_dead) < 0.5 * LPM, f"net delivery {-s.q_b_dead / LPM:.2f} L/min at deadhead"
    assert 0.002 < s.disp_dead < 0.04, "held at a small angle, not on the stop"


@each_setting_and_mode
def test_orifice_steps_dip_on_upstroke_overshoot_on_downstroke_and_recover(p_set: float, mode: str) -> None:
    s = steps(p_set, mode=mode)
    for name, p in (("before", s.p_before), ("after upstroke", s.p_up_final), ("after downstroke", s.p_down_final)):
        assert p_set + BAND[0] <= p <= p_set + BAND[1], f"{name}: {p / BAR:.2f} bar"
    assert s.undershoot > 10 * BAR, f"upstroke dips only {s.undershoot / BAR:.1f} bar"
    assert s.p_min_up > 0.5 * p_set, "the pressure must not collapse"
    assert s.overshoot > 10 * BAR, f"downstroke overshoots only {s.overshoot / BAR:.1f} bar"
    assert s.p_max_down < p_set + 60 * BAR
    assert s.settle_up < 0.15, f"upstroke settles in {1e3 * s.settle_up:.0f} ms"
    assert s.settle_down < 0.30, f"downstroke settles in {1e3 * s.settle_down:.0f} ms"
    # the pump follows the load: full flow demanded, delivered after the step
    d = s.data
    q = -d["pump.Q_B"]
    after = (d["time"] > s.t_up + 0.2) & (d["time"] < s.t_down)
    assert abs(q[after].mean() - 350 * LPM) < 5 * LPM


def test_step_response_does_not_depend_on_the_communication_step() -> None:
    a, b = steps(200 * BAR), steps(200 * BAR, 1e-4)
    assert abs(a.undershoot - b.undershoot) < 2 * BAR, (a.undershoot, b.undershoot)
    assert abs(a.overshoot - b.overshoot) < 2 * BAR, (a.overshoot, b.overshoot)
    t = np.arange(0.3, 1.0, 1e-3)
    pa = np.interp(t, a.data["time"], a.data["line.pressure"])
    pb = np.interp(t, b.data["time"], b.data["line.pressure"])
    assert np.sqrt(np.mean((pa - pb) ** 2)) < 1.5 * BAR


def test_the_unit_fmu_and_the_coupled_pair_give_the_same_load_steps() -> None:
    """The unit integrates pump and MMC in one solver; the pair is coupled
    by the master at 2e-4 s: two computations of one circuit, which agree
    within the coupling error the step test above allows (1.5 bar RMS)."""
    a, b = steps(200 * BAR), steps(200 * BAR, mode="unit")
    assert abs(a.undershoot - b.undershoot) < 2 * BAR, (a.undershoot, b.undershoot)
    assert abs(a.overshoot - b.overshoot) < 2 * BAR, (a.overshoot, b.overshoot)
    t = np.arange(0.3, 1.0, 1e-3)
    pa = np.interp(t, a.data["time"], a.data["line.pressure"])
    pb = np.interp(t, b.data["time"], b.data["line.pressure"])
    assert np.sqrt(np.mean((pa - pb) ** 2)) < 1.5 * BAR


def test_circuit_energy_balance_closes() -> None:
    """Shaft power = machine loss + orifice loss + d(line energy)/dt + power
    to tank + control power, over the step test at 200 bar."""
    p_set = 200 * BAR
    area = piecewise_linear(
        [
            (0, mc.area_for(100 * LPM, p_set)),
            (0.1, mc.area_for(100 * LPM, p_set)),
            (0.1, mc.area_for(350 * LPM, p_set)),
            (0.25, mc.area_for(350 * LPM, p_set)),
            (0.25, mc.area_for(100 * LPM, p_set)),
        ]
    )
    rec = [
        "pump.shaft_torque",
        "pump.Q_A",
        "pump.Q_case",
        "pump.power.loss",
        "pump.power.swivel",
        "pump.valve.Q_supply",
        "line.pressure",
        "line.energy.stored",
        "load.power.loss",
        "load.Q",
    ]
    with mc.circuit(p_set, H, area0=area(0)) as sim:
        r = {k: np.asarray(v) for k, v in sim.run(0.4, rec, inputs={"load.area": area}).items()}
        w, p_low = sim.get("pump.shaft_speed"), sim.get("pump.p_A")
    t = r["time"]
    # power the machine sends into the line: shaft + suction and case ports - its losses - what its swivel side takes
    p_machine = (
        r["pump.shaft_torque"] * w
        + p_low * (r["pump.Q_A"] + r["pump.Q_case"])
        - r["pump.power.loss"]
        - r["pump.power.swivel"]
    )
    p_sinks = r["load.power.loss"] + p_low * r["load.Q"] + r["line.pressure"] * r["pump.valve.Q_supply"]
    m = t > 0.05  # after the start-up transient
    e_in = np.trapezoid(p_machine[m], t[m])
    e_out = np.trapezoid(p_sinks[m], t[m]) + r["line.energy.stored"][m][-1] - r["line.energy.stored"][m][0]
    assert e_in > 1e4, e_in
    assert abs(e_in - e_out) < 1e-3 * e_in, f"machine {e_in:.0f} J vs orifice + line + control {e_out:.0f} J"


def test_mmc_fmu_reports_the_control_position_of_its_force_balance(tmp_path: Path) -> None:
    with CoSim({"mmc": mc.FMU_DIR / "MMC.fmu"}, [], {"mmc.p_sys": 190 * BAR}) as sim:
        sim.initialize()
        g = sim.get
        a_s = math.pi * g("mmc.spool.d") ** 2 / 4
        x_c = (g("mmc.control.dp") * a_s - g("mmc.spring1.preload")) / g("mmc.spring1.k")
        assert g("mmc.spool.x_control") == pytest.approx(x_c, rel=1e-12)
        assert g("mmc.p_ref") == 200 * BAR
        # 190 bar < 200 - 15 + F1/A_s: on the neutral stop, A->T open, P->A leakage only
        assert abs(g("mmc.spool.position")) < 1e-6
        assert g("mmc.valve.area_AT") > 1e-5 > 1e-8 > g("mmc.valve.area_PA")


def test_cosim_cli_explains_its_options_and_writes_csv(tmp_path: Path) -> None:
    h = subprocess.run([*command("cosim"), "--help"], capture_output=True, text=True, check=True).stdout
    for opt in (
        "--fmu",
        "--connect",
        "--connections",
        "--set",
        "--input",
        "--start",
        "--stop",
        "--step",
        "--tolerance",
        "--record",
        "--every",
        "--output",
    ):
        assert opt in h, opt
    out = tmp_path / "run.csv"
    args = [
        *command("cosim"),
        "--fmu",
        f"line={mc.FMU_DIR / 'Volume.fmu'}",
        "--fmu",
        f"load={mc.FMU_DIR / 'Orifice.fmu'}",
        "--set",
        "line.volume.p_start=100bar",
        "--connect",
        "line.pressure -> load.p_1",
        "--connect",
        "-load.Q -> line.Q_in_1",
        "--input",
        "load.area=0:10mm2,0.05:10mm2,0.05:20mm2",
        "--stop",
        "0.1",
        "--step",
        "1e-3",
        "--output",
        str(out),
    ]
    subprocess.run(args, capture_output=True, text=True, check=True)
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 101
    assert set(rows[0]) == {"time", "line.pressure", "load.p_1", "load.Q", "line.Q_in_1", "load.area"}
    p = np.array([float(r["line.pressure"]) for r in rows])
    assert p[0] == 100 * BAR and np.all(np.diff(p) < 0), "the volume empties through the orifice"
    q = np.array([float(r["load.Q"]) for r in rows])
    qin = np.array([float(r["line.Q_in_1"]) for r in rows])
    np.testing.assert_array_equal(qin, -q)
    bad = subprocess.run(
        args[:-2] + ["--connect", "load.Q -> line.pressure", "--output", str(out)], capture_output=True, text=True
    )
    assert bad.returncode != 0 and "not an input" in bad.stderr
    with pytest.raises(ValueError):
        parse_connection("line.pressure load.p_1")
