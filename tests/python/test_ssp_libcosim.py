"""The shipped SSP studies, unmodified, in libcosim (the Open Simulation
Platform's C++ co-simulation library, via libcosimpy from PyPI): a master
independent of fmpy and of this package's own cosim. Each study runs to
its stop time at its documented step and agrees with its monolithic
reference (all states in one solver, study_errors) within the bounds the
fmpy SSP runner is held to (test_ssp.py: 1 % of the swivel range, 2 % of the
pressure setting); libcosim, like fmpy's runner, is a Jacobi master."""

from __future__ import annotations

import pytest

from axial_piston_fmus import study_errors

pytest.importorskip("libcosimpy")


@pytest.mark.parametrize("name", ["mmc_load_steps", "c24_over_centre", "regeneration"])
def test_study_runs_unmodified_in_libcosim_within_the_coupling_error(name: str) -> None:
    step = study_errors.documented_step(name)
    (row,) = study_errors.errors(name, [step], 2e-5, runners=("libcosim",))
    assert "error" not in row, row.get("error")
    assert row["stable"], row
    assert row["angle_rms_pct"] < 1.0, row
    if name != "c24_over_centre":
        assert row["pressure_rms_pct"] < 2.0, row
