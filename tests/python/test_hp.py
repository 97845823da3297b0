"""HP hydraulic proportional control on the V14-110 in co-simulation
(cosim, hp_characteristics), thesis 6.3.

Stated conditions (docs/controllers.md): supply
200 bar at port B, 1500 rpm motoring, case 1 bar, communication step 1e-4 s,
pilot pressure in 1 bar levels held 0.12 s, module.pulsation = mean.
Limits: breakpoints within +/-1 bar of the threshold and of threshold +
range; linearity within 2 % of the maximum displacement; flat at maximum
below the threshold and at the geometric minimum beyond; curves move as the
parameters are changed."""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pytest

from axial_piston_fmus import hp_characteristics as hc
from axial_piston_fmus.units import BAR
from conftest import FMU_DIR

SETTINGS = [(15 * BAR, 25 * BAR), (10 * BAR, 35 * BAR)]
# the V14-110 stops (machines/v14_110.json): displacement ~ sin(beta) for a bent-axis machine
D_MIN = math.sin(math.radians(6.5)) / math.sin(math.radians(35.0))


@functools.cache
def curve(p_th: float, p_range: float) -> hc.Characteristic:
    return hc.characteristic(p_th, p_range, fmu_dir=FMU_DIR)


@pytest.mark.parametrize("p_th,p_range", SETTINGS, ids=["15+25bar", "10+35bar"])
def test_displacement_vs_pilot_pressure(p_th: float, p_range: float) -> None:
    c = curve(p_th, p_range)
    assert abs(c.p_break_1 - p_th) <= 1 * BAR, f"first breakpoint {c.p_break_1 / BAR:.2f} bar"
    assert abs(c.p_break_2 - (p_th + p_range)) <= 1 * BAR, f"second breakpoint {c.p_break_2 / BAR:.2f} bar"
    assert c.linearity <= 0.02, f"linearity {100 * c.linearity:.2f} %"
    below = c.pilot < p_th - 1 * BAR
    beyond = c.pilot > p_th + p_range + 1 * BAR
    assert below.sum() >= 5 and beyond.sum() >= 5
    np.testing.assert_allclose(c.disp[below], 1.0, atol=1e-3)  # held on the max stop
    np.testing.assert_allclose(c.disp[beyond], D_MIN, rtol=1e-3)  # on the min stop
    # monotonic on the way up (small stick-slip steps allowed: 0.2 %)
    assert np.all(np.diff(c.disp[c.up]) <= 2e-3)
    assert c.hysteresis < 0.02


def test_changing_threshold_and_range_moves_the_curve_as_set() -> None:
    a, b = curve(*SETTINGS[0]), curve(*SETTINGS[1])
    d_th = SETTINGS[1][0] - SETTINGS[0][0]
    d_end = sum(SETTINGS[1]) - sum(SETTINGS[0])
    assert (b.p_break_1 - a.p_break_1) == pytest.approx(d_th, abs=0.5 * BAR)
    assert (b.p_break_2 - a.p_break_2) == pytest.approx(d_end, abs=0.5 * BAR)
    # the slope is the displacement span over the range
    assert a.slope * SETTINGS[0][1] == pytest.approx(-(1 - D_MIN), rel=0.03)
    assert b.slope * SETTINGS[1][1] == pytest.approx(-(1 - D_MIN), rel=0.03)


def test_fit_finds_known_breakpoints_of_an_exact_piecewise_line() -> None:
    # the evaluation itself, on a synthetic characteristic with known corners
    p = np.arange(0, 51) * BAR
    d = np.clip(1 - (p - 12.3 * BAR) / (27.1 * BAR) * 0.8, 0.2, 1.0)
    c = hc.fit(p, d, np.ones_like(p, dtype=bool), 12.3 * BAR, 27.1 * BAR)
    assert c.p_break_1 == pytest.approx(12.3 * BAR, abs=1e-6 * BAR)
    assert c.p_break_2 == pytest.approx(39.4 * BAR, abs=1e-6 * BAR)
    assert c.linearity < 1e-9


def test_script_writes_plot_and_csv(tmp_path: Path) -> None:
    rc = hc.main(
        ["--fmu-dir", str(FMU_DIR), "--out", str(tmp_path), "--setting", "20:10", "--level-step", "2", "--hold", "0.1"]
    )
    assert rc == 0
    assert (tmp_path / "hp_displacement_vs_pilot.png").read_bytes()[:4] == b"\x89PNG"
    rows = (tmp_path / "hp_displacement_vs_pilot.csv").read_text().splitlines()
    assert len(rows) > 30
