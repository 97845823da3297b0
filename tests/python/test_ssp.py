"""System studies as SSP 1.0 files (built by `cargo xtask build-fmus` from
studies/*.json) run through fmpy's SSP runner (run_ssp):
schema-valid, self-contained, and the physics of each study as numbers;
the co-simulation error at the documented step against a fine-step
reference (study_errors)."""

from __future__ import annotations

import csv
import functools
import json
import zipfile
from pathlib import Path

import numpy as np
import pytest

from axial_piston_fmus import run_ssp, study_errors
from axial_piston_fmus.paths import ROOT, SSP_DIR
from axial_piston_fmus.units import BAR, DEG, LPM
from conftest import FMU_DIR

STUDIES = sorted(p.stem for p in (ROOT / "studies").glob("*.json"))


@functools.cache
def ssp_run(name: str) -> dict:
    return run_ssp.run(name, ssp_dir=SSP_DIR)


@pytest.mark.parametrize("name", STUDIES)
def test_ssp_is_schema_valid_and_self_contained(name: str) -> None:
    from fmpy.ssp.ssd import read_ssd

    ssp = SSP_DIR / f"{name}.ssp"
    ssd = read_ssd(str(ssp), validate=True)  # raises on a schema violation
    study = run_ssp.load_study(name)
    with zipfile.ZipFile(ssp) as z:
        names = set(z.namelist())
        for _inst, model in study["components"].items():
            entry = f"resources/{model}.fmu"
            assert entry in names
            # the FMU inside is the one the build wrote
            assert z.read(entry) == (FMU_DIR / f"{model}.fmu").read_bytes()
    comps = {c.name: c.source for c in ssd.system.elements}
    assert comps == {i: f"resources/{m}.fmu" for i, m in study["components"].items()}
    ps = run_ssp.parameter_set(ssd)
    got = {p.name: float(p.value) for p in ps.parameters}
    assert got == pytest.approx({k: float(v) for k, v in study["parameters"].items()}, rel=1e-12)
    n_links = len(study["connections"]) + sum(len(i["to"]) for i in study.get("inputs", {}).values())
    assert len(ssd.system.connections) == n_links


def test_mmc_load_steps_through_the_ssp_runner() -> None:
    r = ssp_run("mmc_load_steps")
    t, p = r["time"], r["line.pressure"]
    held = (t > 0.25) & (t < 0.35)
    assert p[held].min() > 199 * BAR and p[held].max() < 202 * BAR, "steady within the MMC band"
    up = (t > 0.35) & (t < 0.5)
    assert p[up].min() < 195 * BAR, "pressure dips when the load opens"
    assert np.all(np.abs(p[(t > 0.6) & (t < 0.7)] - 200 * BAR) < 4 * BAR), "recovered within 2 % by 0.6 s"
    down = (t > 0.7) & (t < 0.85)
    assert p[down].max() > 205 * BAR, "pressure overshoots when the load closes"
    assert np.all(np.abs(p[t > 1.0] - 200 * BAR) < 4 * BAR)
    # steady: the pump delivers what the load takes plus the control oil
    q_pump = -r["pump.Q_B"][held].mean()
    assert q_pump == pytest.approx(r["load.Q"][held].mean(), rel=0.02)


def test_c24_over_centre_through_the_ssp_runner() -> None:
    r = ssp_run("c24_over_centre")
    t, a, q = r["time"], r["c24.swivel_angle"], r["c24.Q_A"]
    k = np.where((a[:-1] > 0) & (a[1:] <= 0))[0]
    assert len(k) >= 1, "crosses zero angle"
    assert q[t < 0.05].mean() > 250 * LPM and q[t > 0.7].mean() < -50 * LPM, "flow at A changes sign"
    assert abs(a[t > 0.7].mean() + 10 * DEG) < 0.1 * DEG


def test_coupling_error_at_the_documented_steps() -> None:
    """Study 1 at its documented step (1e-4 s) within 1 % of the swivel range
    and 2 % of the pressure setting against the monolithic reference (all
    states in one solver); the co-simulation converges to it at first order
    (Jacobi coupling: halving the step about halves the error). Studies 2 and
    3 at their documented steps against theirs."""
    rows = study_errors.errors("mmc_load_steps", [5e-5, 1e-4, 2e-4], 2e-5)
    ssp = {r["step"]: r for r in rows if r["runner"] == "ssp"}
    cos = {r["step"]: r for r in rows if r["runner"] == "cosim"}
    assert ssp[1e-4]["angle_rms_pct"] < 1.0 and ssp[1e-4]["pressure_rms_pct"] < 2.0
    for r in (ssp, cos):
        for a, b in ((5e-5, 1e-4), (1e-4, 2e-4)):
            ratio = r[a]["angle_rms_pct"] / r[b]["angle_rms_pct"]
            assert 0.35 < ratio < 0.65, f"error ratio {ratio:.2f} between {a} and {b} s: not first order"
    rows = study_errors.errors("c24_over_centre", [1e-4], 2e-5)  # against its monolithic reference
    assert all(r["angle_rms_pct"] < 2.0 for r in rows)
    assert next(r for r in rows if r["runner"] == "ssp")["angle_rms_pct"] < 1.0
    # study 3 (two machines) at its documented step against its monolithic reference
    rows = study_errors.errors("regeneration", [2e-4], 2e-5)
    ssp = next(r for r in rows if r["runner"] == "ssp")
    assert ssp["angle_rms_pct"] < 1.0 and ssp["pressure_rms_pct"] < 2.0
    assert all(r["stable"] for r in rows)


def test_a_study_of_your_own_as_docs_studies_md_describes(tmp_path: Path) -> None:
    """docs/studies.md, step by step: a copy of the C24 study with another set
    point, built by fmu-export build-ssp and run by run_ssp from folders of
    its own; the C24 settles at the new set point, pumping into A."""
    import subprocess

    exe = ROOT / "target" / "release" / "fmu-export"
    if not exe.exists():
        pytest.skip("fmu-export binary not built")
    study = json.loads((ROOT / "studies" / "c24_over_centre.json").read_text())
    study["name"] = "c24_to_minus5"
    for p in study["inputs"]["angle_set"]["signal"][2:]:
        p[1] = -5 * DEG
    d = tmp_path / "my_studies"
    d.mkdir()
    (d / "c24_to_minus5.json").write_text(json.dumps(study, indent=2))
    out = subprocess.run(
        [str(exe), "build-ssp", str(d / "c24_to_minus5.json"), "--fmu-dir", str(FMU_DIR), "--out", str(d / "ssp")],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    assert (
        run_ssp.main(
            [
                "c24_to_minus5",
                "--study-dir",
                str(d),
                "--ssp-dir",
                str(d / "ssp"),
                "--stop",
                "0.6",
                "--out",
                str(d / "out"),
            ]
        )
        == 0
    )
    with (d / "out" / "c24_to_minus5_ssp.csv").open() as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["time"]) for r in rows])
    a = np.array([float(r["c24.swivel_angle"]) for r in rows])
    q = np.array([float(r["c24.Q_A"]) for r in rows])
    end = t > 0.5
    assert np.all(np.abs(a[end] + 5 * DEG) < 0.2 * DEG), a[end].min() / DEG
    assert np.all(q[end] < 0), "pumping into A below zero angle"


def test_study_script_names_the_studies_when_given_a_wrong_one() -> None:
    import subprocess

    r = subprocess.run(["bash", str(ROOT / "scripts" / "study.sh"), "no_such_study"], capture_output=True, text=True)
    assert r.returncode == 2
    assert "no_such_study" in r.stderr and all(
        n in r.stderr for n in ("mmc_load_steps", "c24_over_centre", "regeneration")
    )
    r = subprocess.run(["bash", str(ROOT / "scripts" / "study.sh"), "--help"], capture_output=True, text=True)
    assert r.returncode == 2 and "STUDY" in r.stdout


def test_study_errors_redraws_its_plot_from_a_csv(tmp_path: Path) -> None:
    csv_path = tmp_path / "e.csv"
    csv_path.write_text(
        "study,runner,step,angle_rms_pct,pressure_rms_pct,stable,wall_s,error\n"
        "mmc_load_steps,ssp,0.0001,0.48,0.25,True,1.0,\n"
        "mmc_load_steps,ssp,0.002,28,16,False,1.0,\n"
        "c24_over_centre,cosim,0.0001,1.4,nan,True,1.0,\n"
    )
    assert study_errors.main(["--from-csv", str(csv_path)]) == 0
    assert (tmp_path / "e.png").read_bytes()[:4] == b"\x89PNG"
    (tmp_path / "bad.csv").write_text("a,b\n1,2\n")
    assert study_errors.main(["--from-csv", str(tmp_path / "bad.csv")]) == 1


def test_run_ssp_cli_writes_csv_and_png(tmp_path: Path) -> None:
    assert run_ssp.main(["c24_over_centre", "--stop", "0.1", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "c24_over_centre_ssp.png").read_bytes()[:4] == b"\x89PNG"
    head = (tmp_path / "c24_over_centre_ssp.csv").read_text().splitlines()[0].split(",")
    assert "time" in head and "c24.swivel_angle" in head
    assert run_ssp.main(["no_such_study", "--out", str(tmp_path)]) == 1


def test_study_files_name_their_errors(tmp_path: Path) -> None:
    """A wrong study description is refused by the packer with the entry named."""
    import subprocess

    bad = json.loads((ROOT / "studies" / "c24_over_centre.json").read_text())
    bad["connections"].append("c24.no_such_output -> valve.p_T")
    bad["connections"].append("ctl.error -> valve.command")  # valve.command is already fed by ctl.command
    bad["parameters"]["valve.metering.holes"] = 2.5
    d = tmp_path / "studies"
    d.mkdir()
    (d / "bad.json").write_text(json.dumps(bad))
    exe = ROOT / "target" / "release" / "fmu-export"
    if not exe.exists():
        pytest.skip("fmu-export binary not built")
    out = subprocess.run(
        [str(exe), "build-ssp", str(d / "bad.json"), "--fmu-dir", str(FMU_DIR), "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
    )
    assert out.returncode != 0
    assert "no_such_output" in out.stderr and "bad.json" in out.stderr
    assert "valve.command" in out.stderr and "fed twice" in out.stderr
    assert "metering.holes" in out.stderr and "integer" in out.stderr
    assert not (tmp_path / "o").exists(), "nothing written"
