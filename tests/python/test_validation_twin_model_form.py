"""Model-form twin (issue 17 part 4): data from the richer model, the fast model tuned on them.

Data: the PVplus 360 test-1-like profile at 200 bar (steps, holds, ramps through breakaway),
generated with ``module.pulsation = pistons`` (every displacement chamber resolved) and the setting
piston's seal friction on (the library's seal damping read from the FMU, plus an assumed Coulomb
150 N / stiction 250 N), swivel friction 3 N.m.s/rad / 12 N.m / 20 N.m (assumed), LVDT model and
noise as in the constant-friction twin. Tuned: the fast model (``mean``, no seal friction: the
preset's setup), viscous, Coulomb and stiction friction by trf from the data model's friction lumped
onto the swivel through the setting piston's lever. Two controls at the same profile and noise seed:
the same-model twin (data from ``mean`` without seal: the residual floor, noise only) and the data
from ``mean`` with the seal (the seal alone is the model-form error: lumping must recover it).

What is asserted is what the physics defends, not a number the run produced: the tuned fast model
fits the richer data better than the lumped values; its residual stays far above the noise floor of
the same-model twin (the ripple's effect cannot be expressed as swivel friction); the tuned values
are finite and inside the bounds; with the seal as the only model-form error the tuned values land
within 5 % of the lumped ones' range over the test's angles (the lever varies with the angle).

Independent of the code it checks: the lumped values come from the seal parameters and the lever of
the machine's travel-angle map (a slow friction-free stroke: geometry, not the friction code); the
noise floor from a separate run of the fast model at its own data. Not independent of the model's
physics (the same FMU in both roles).

Runtime (measured on the shared 2-core machine with the other validation test files beside it, load
average 4-12): 75-93 s for the file (data 41-49 s, most of it the pistons run; trf 25-32 s and 9-11 s).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from axial_piston_fmus.friction_twins import (
    MODEL_FORM_SPECS,
    MODEL_FORM_SWIVEL,
    lumped_friction,
    model_form_setup,
    rms_deg,
    seal_values,
    tune_fast_model,
)
from axial_piston_fmus.validation.tuning import Pool

NAMES = [s.name for s in MODEL_FORM_SPECS]


@pytest.fixture(scope="module")
def data(pv360: Path, tmp_path_factory):
    d = tmp_path_factory.mktemp("model_form")
    setups = {v: model_form_setup(pv360, d, v) for v in ("pistons + seal", "mean + seal", "mean")}
    with Pool([setups["mean"]], MODEL_FORM_SPECS, n_workers=2) as floor:
        yield setups, floor


def _lumped(setup, fmu: str) -> tuple[object, dict[str, float]]:
    lump = lumped_friction(setup, seal_values(fmu), MODEL_FORM_SWIVEL)
    mid = {f"friction.{n}": float(np.mean(getattr(lump, n))) for n in ("viscous", "coulomb", "stiction")}
    return lump, mid


def test_fast_model_tuned_on_pistons_and_seal_data(data) -> None:
    setups, floor = data
    s = setups["pistons + seal"]
    lump, mid = _lumped(s, s.fmu)
    j_floor = float(floor.map(np.array([[MODEL_FORM_SWIVEL[n] for n in NAMES]]))[0][0])
    with Pool([s], MODEL_FORM_SPECS, client=floor.client) as pool:
        j_lumped = float(pool.map(np.array([[mid[n] for n in NAMES]]))[0][0])
        r = tune_fast_model(pool, mid)
    x = np.array([r["tuned"][n] for n in NAMES])
    print("lumped", lump, "tuned", r, "J at lumped", j_lumped, "noise floor", j_floor)
    print("RMS [deg] tuned", r["rms_deg"], "at lumped", rms_deg(s, mid))
    assert np.all(np.isfinite(x))
    assert all(sp.lower <= v <= sp.upper for sp, v in zip(MODEL_FORM_SPECS, x))
    assert r["objective"] < j_lumped, "tuning improves on the lumped values"
    assert r["objective"] > 100 * j_floor, "the model-form error is far above the noise floor"


def test_seal_alone_is_lumped_into_swivel_friction(data) -> None:
    """With the seal as the only model-form error the lumped values are where the fast model's
    objective has its minimum: trf started there stays within 5 % of the lumped range and ends at the
    same-model twin's noise floor (were the lumping wrong, J there would be above the floor and trf
    would move away). Started at 1.2 x the lumped values trf ends in a local minimum of the rough
    Karnopp objective instead (measured: J 2.1e-4 rad^2 s, viscous 8 % low), so the start is stated."""
    setups, floor = data
    s = setups["mean + seal"]
    lump, mid = _lumped(s, s.fmu)
    j_floor = float(floor.map(np.array([[MODEL_FORM_SWIVEL[n] for n in NAMES]]))[0][0])
    with Pool([s], MODEL_FORM_SPECS, client=floor.client) as pool:
        r = tune_fast_model(pool, mid)
    print("lumped", lump, "tuned", r, "noise floor", j_floor)
    for n in ("viscous", "coulomb", "stiction"):
        lo, hi = getattr(lump, n)
        t = r["tuned"][f"friction.{n}"]
        assert 0.95 * lo <= t <= 1.05 * hi, (n, t, lo, hi)
    assert r["objective"] < 2 * j_floor, (r["objective"], j_floor)
