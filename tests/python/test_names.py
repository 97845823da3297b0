"""Misspelt names in study files, --set overrides and cosim references get "did you mean"."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest

from axial_piston_fmus.cosim import CoSim, did_you_mean
from axial_piston_fmus.run_ssp import check_names, load_study
from conftest import FMU_DIR


@pytest.mark.parametrize("name", ["mmc_load_steps", "c24_over_centre", "regeneration"])
def test_the_shipped_studies_name_only_existing_variables(name: str) -> None:
    check_names(load_study(name), fmu_dir=FMU_DIR)


def test_misspelt_study_names_are_all_reported_with_did_you_mean() -> None:
    study = copy.deepcopy(load_study("mmc_load_steps"))
    study["record"].append("pump.swivel_angel")
    study["parameters"]["mmc.p_reff"] = 2e7
    study["connections"].append("line.presure -> pump.p_B")
    with pytest.raises(ValueError) as e:
        check_names(study, {"pmp.module.pulsation": 1}, fmu_dir=FMU_DIR)
    msg = str(e.value)
    assert "4 unknown name(s)" in msg
    assert (
        "record: 'pump.swivel_angel': PVplus_360.fmu has no variable 'swivel_angel' (did you mean 'swivel_angle'" in msg
    )
    assert "parameters: 'mmc.p_reff': MMC.fmu has no variable 'p_reff' (did you mean 'p_ref'" in msg
    assert "'line.presure': Volume.fmu has no variable 'presure' (did you mean 'pressure'" in msg
    assert "--set: 'pmp.module.pulsation': no instance 'pmp' (did you mean 'pump'?)" in msg


def test_cosim_reference_did_you_mean(pv360: Path) -> None:
    with CoSim({"m": pv360}, [], {}, step=1e-3) as sim:
        with pytest.raises(KeyError, match=r"has no variable 'friction.coulmb' \(did you mean 'friction.coulomb'"):
            sim.var("m.friction.coulmb")
        with pytest.raises(KeyError, match=r"no FMU instance 'n' \(did you mean 'm'\?\)|no FMU instance 'n'"):
            sim.var("n.friction.coulomb")
    assert did_you_mean("zzz", ["a", "b"]) == ""
