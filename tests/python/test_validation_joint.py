"""Joint tuning of two synthetic tests and the leave-one-out cross-check.

Test A: the twin-experiment profile (noise seed 2). Test B: the same profile
at another noise seed (3), with the compensator-pressure channel recorded
3 ms late (declared in the file, removed by the alignment). Joint tuning:
gradient method trf from the stated start point (viscous 3.6, Coulomb 13.8,
stiction 23). Leave-one-out folds (one test each, less information, more
local optima): trf from that point and from the library values (2, 15, 25),
the better fit wins.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from axial_piston_fmus.validation.crosscheck import evaluate, leave_one_out
from axial_piston_fmus.validation.data import read_test
from axial_piston_fmus.validation.preprocess import PreprocessSettings, preprocess
from axial_piston_fmus.validation.simulate import build_setup
from axial_piston_fmus.validation.synthetic import TRUE_FRICTION, make_pvplus_test
from axial_piston_fmus.validation.tuning import ParamSpec, Pool, run_gradient, run_multistart

# the twin experiment's bounds (library friction /x 2.5)
SPECS = [
    ParamSpec("friction.viscous", 0.8, 5.0, "N.m.s/rad"),
    ParamSpec("friction.coulomb", 6.0, 37.5, "N.m"),
    ParamSpec("friction.stiction", 10.0, 62.5, "N.m"),
]
TRUE = np.array([TRUE_FRICTION[s.name] for s in SPECS])
START = np.array([3.6, 13.8, 23.0])
LIBRARY = {"friction.viscous": 2.0, "friction.coulomb": 15.0, "friction.stiction": 25.0}  # machines/pvplus_360.json


@pytest.fixture(scope="module")
def setups(pv360: Path, tmp_path_factory):
    d = tmp_path_factory.mktemp("joint")
    files = [
        make_pvplus_test(d / "a.csv", pv360, seed=2, label="synthetic test A"),
        make_pvplus_test(d / "b.csv", pv360, seed=3, delay_p_control=3e-3, label="synthetic test B"),
    ]
    st = PreprocessSettings(dt=1e-3, cutoff=40.0, cutoff_per_channel=(("p_control", 150.0),))
    return [build_setup(preprocess(read_test(f), st)[0], pv360.parent, fmu=pv360) for f in files]


def test_joint_tuning_and_leave_one_out(setups) -> None:
    with Pool(setups, SPECS, n_workers=2) as pool:
        joint = run_gradient(pool, START, "trf")
    err = 100 * (joint.x - TRUE) / TRUE
    print("joint", joint.as_dict(), "errors %", err)
    # Viscous and Coulomb within 5 %; stiction within 7.5 % (measured -7.1 % since the pulsation tables
    # are derived from the piston model: see test_validation_twin's GA test).
    assert np.all(np.abs(err[:2]) < 5.0), err
    assert abs(err[2]) < 7.5, err
    lib = np.array([LIBRARY[s.name] for s in SPECS])
    ccs = leave_one_out(setups, SPECS, lambda pl: run_multistart(pl, [START, lib], "trf"), dict(n_workers=2), print)
    assert len(ccs) == 2
    for cc, s in zip(ccs, setups):
        ref = evaluate(s, LIBRARY)
        # the parameters tuned on the other test predict this one far better than the library values,
        # and to within the noise-level error (0.05 deg RMS)
        assert cc.metrics.rms < ref.rms / 3, (cc.metrics.rms, ref.rms)
        assert np.degrees(cc.metrics.rms) < 0.05, np.degrees(cc.metrics.rms)
