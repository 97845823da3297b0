"""C24 + D1FB preset: data mapping and the co-simulation (D1FB.fmu is built by `cargo xtask build-fmus`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from axial_piston_fmus.validation.data import read_test
from axial_piston_fmus.validation.preprocess import PreprocessSettings, preprocess
from axial_piston_fmus.validation.simulate import Evaluator, build_setup, compare, machine_inputs
from conftest import FMU_DIR

C24_FILE = """# axial-piston-measured-data: 1
# preset: c24_d1fb
# test: SYNTHETIC input profile (no measurement): command step 0 -> 0.8 at 0.05 s
# nominal_current: 800 mA
# sensor.yoke_angle.offset: 0.5 deg
time,solenoid_current,shaft_speed,p_high,p_low,yoke_angle
s,mA,rpm,bar(a),bar(a),deg
"""


def c24_file(tmp_path: Path) -> Path:
    t = np.arange(0, 0.3, 1e-3)
    cur = np.where(t < 0.05, 0.0, 640.0)
    rows = "".join(f"{a:.4f},{c:.1f},1000,250,20,{40.5:.2f}\n" for a, c in zip(t, cur))
    p = tmp_path / "c24.csv"
    p.write_text(C24_FILE + rows)
    return p


def test_c24_mapping_to_fmu_inputs(tmp_path: Path) -> None:
    t = read_test(c24_file(tmp_path))
    ins = machine_inputs(t)
    # high pressure on port A by default (motor at +40 deg, pump below zero with A high)
    np.testing.assert_allclose(ins["p_A"], 250e5)
    np.testing.assert_allclose(ins["p_B"], 20e5)
    np.testing.assert_allclose(ins["valve.p_supply"], 250e5)  # default: the high pressure
    np.testing.assert_allclose(ins["valve.p_tank"], 1e5)
    np.testing.assert_allclose(ins["_command"][-1], 0.8)  # 640 mA of 800 mA
    assert "chamber_A.p_measured" not in ins
    np.testing.assert_allclose(t.sensor.static_inverse(t.target)[-1], np.radians(40.0), atol=1e-12)


def test_c24_d1fb_cosimulation(tmp_path: Path) -> None:
    assert (FMU_DIR / "D1FB.fmu").is_file(), f"D1FB.fmu not in FMU_DIR ({FMU_DIR}); run 'cargo xtask build-fmus'"
    t, _ = preprocess(read_test(c24_file(tmp_path)), PreprocessSettings(dt=1e-3, cutoff=None))
    s = build_setup(t, FMU_DIR)
    assert s.start_values["module.control_mode"] == 2
    c = compare(s, Evaluator(s).simulate({}))
    assert np.all(np.isfinite(c.angle_simulated))
    assert np.ptp(c.angle_simulated) > 0, "the command step must move the yoke"
