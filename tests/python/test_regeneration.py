"""Energy regeneration study (studies/regeneration.json, scripts/regeneration.py)
through fmpy's SSP runner at its documented step (2e-4 s): the flywheel
accelerates while the C24 motors, the C24 goes over centre with the sign of
its flow at A changing, the flywheel decelerates while the accumulator takes
the energy back, and the energy balance from the FMUs' loss and storage
outputs closes within 1 % of the energy put in."""
from __future__ import annotations

import functools
import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import regeneration as rg  # noqa: E402
import run_ssp  # noqa: E402

BAR, DEG = 1e5, math.pi / 180


@functools.lru_cache(maxsize=None)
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


def test_script_prints_the_balance(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert rg.main(["--stop", "2.8", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "residual" in out and "accumulator gained" in out
    assert (tmp_path / "regeneration.png").read_bytes()[:4] == b"\x89PNG"
