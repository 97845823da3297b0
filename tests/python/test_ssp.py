"""System studies as SSP 1.0 files (built by `cargo xtask build-fmus` from
studies/*.json) run through fmpy's SSP runner (run_ssp):
schema-valid, self-contained (the signals inside as signal-source FMUs, the
parameters bound on each component, read back here by a reader of this
file's own), every bound value reaching its FMU instance, and the physics of
each study as numbers; the co-simulation error at the documented step
against a fine-step reference (study_errors), Jacobi and Gauss-Seidel."""

from __future__ import annotations

import csv
import functools
import io
import json
import xml.etree.ElementTree as ET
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


NS = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


def module_choices(study: dict) -> dict[str, dict[str, float]]:
    """{instance: {"module.slot": value}}: the module choices the study makes."""
    out: dict[str, dict[str, float]] = {}
    for k, v in study.get("parameters", {}).items():
        inst, var = k.split(".", 1)
        if var.startswith("module."):
            out.setdefault(inst, {})[var] = float(v)
    return out


def variant_of(study: dict, inst: str) -> str:
    """The model identifier of the study variant the SSP carries for an
    instance with module choices: the library FMU's identifier and the
    chosen items in slot order (item names read from the library FMU)."""
    model = study["components"][inst]
    enums = fmu_enumerations((FMU_DIR / f"{model}.fmu").read_bytes())
    items = []
    for var, value in sorted(module_choices(study)[inst].items()):
        (item,) = [i for i, v in enums[var].items() if v == value]
        items.append(item)
    return "_".join([model, *items])


def expected_study(study: dict) -> tuple[dict[str, str], dict[str, float], list[str]]:
    """What the SSP must hold, worked out from the study file alone: each
    signal as an instance of SignalSource named after it (its table as
    signal.n_points, signal.t_k, signal.y_k; its output y feeding the
    inputs); instances, parameters and connections. An instance with module
    choices is a study variant of its FMU (the choices are its own start
    values, so they are not bound)."""
    comps = dict(study["components"])
    choices = module_choices(study)
    for inst in choices:
        comps[inst] = variant_of(study, inst)
    params = {
        k: float(v)
        for k, v in study.get("parameters", {}).items()
        if k.split(".", 1)[0] not in choices or not k.split(".", 1)[1].startswith("module.")
    }
    conns = list(study["connections"])
    for n, i in study.get("inputs", {}).items():
        comps[n] = "SignalSource"
        params[f"{n}.signal.n_points"] = len(i["signal"])
        for k, (t, y) in enumerate(i["signal"], start=1):
            params[f"{n}.signal.t_{k}"] = t
            params[f"{n}.signal.y_{k}"] = y
        conns += [f"{n}.y -> {d}" for d in i["to"]]
    return comps, params, conns


def fmu_enumerations(fmu: bytes) -> dict[str, dict[str, int]]:
    """{variable: {item: value}} from an FMU's modelDescription.xml."""
    with zipfile.ZipFile(io.BytesIO(fmu)) as z:
        md = ET.fromstring(z.read("modelDescription.xml"))
    types = {
        t.get("name"): {i.get("name"): int(i.get("value")) for i in t.iter("Item")}
        for t in md.iter("SimpleType")
        if t.find("Enumeration") is not None
    }
    return {
        v.get("name"): types[v.find("Enumeration").get("declaredType")]
        for v in md.iter("ScalarVariable")
        if v.find("Enumeration") is not None
    }


@pytest.mark.parametrize("name", STUDIES)
def test_ssp_is_schema_valid_and_self_contained(name: str) -> None:
    """Read with xml.etree (not the writer, not fmpy's reader): the SSD has no
    system-level connectors or bindings; every bound value sits in its own
    component's ParameterBindings with the study's value (Enumerations as
    the item name whose FMU value is the study's number, declared in
    ssd:Enumerations); the connections and the experiment step are the
    study's. fmpy validates it against the SSP 1.0 schema."""
    from fmpy.ssp.ssd import read_ssd

    ssp = SSP_DIR / f"{name}.ssp"
    read_ssd(str(ssp), validate=True)  # raises on a schema violation
    study = run_ssp.load_study(name)
    comps, params, conns = expected_study(study)
    with zipfile.ZipFile(ssp) as z:
        for inst, model in comps.items():
            if model == study["components"].get(inst, "SignalSource") or inst not in study["components"]:
                # the FMU inside is the one the build wrote
                assert z.read(f"resources/{model}.fmu") == (FMU_DIR / f"{model}.fmu").read_bytes()
            else:
                # a study variant: the library FMU's binary, the study's
                # module choices as its start values
                base = study["components"][inst]
                variant = z.read(f"resources/{model}.fmu")
                with zipfile.ZipFile(io.BytesIO(variant)) as v, zipfile.ZipFile(FMU_DIR / f"{base}.fmu") as b:
                    assert v.read(f"binaries/linux64/{model}.so") == b.read(f"binaries/linux64/{base}.so")
                    md = ET.fromstring(v.read("modelDescription.xml"))
                assert md.find("CoSimulation").get("modelIdentifier") == model
                starts = {
                    x.get("name"): float(x.find("Enumeration").get("start"))
                    for x in md.iter("ScalarVariable")
                    if x.find("Enumeration") is not None
                }
                for var, value in module_choices(study)[inst].items():
                    assert starts[var] == value, f"{inst}.{var}: start {starts[var]}, study {value}"
        root = ET.fromstring(z.read("SystemStructure.ssd"))
        enums = {m: fmu_enumerations(z.read(f"resources/{m}.fmu")) for m in set(comps.values())}
    system = root.find("ssd:System", NS)
    assert system.find("ssd:Connectors", NS) is None, "no system-level connectors"
    assert system.find("ssd:ParameterBindings", NS) is None, "no system-level bindings"
    declared = {
        e.get("name"): {i.get("name"): int(i.get("value")) for i in e.findall("ssc:Item", NS)}
        for e in root.findall("ssd:Enumerations/ssc:Enumeration", NS)
    }
    got_sources = {}
    bound: dict[str, float] = {}
    for c in system.findall("ssd:Elements/ssd:Component", NS):
        inst = c.get("name")
        got_sources[inst] = c.get("source")
        sets = c.findall("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet", NS)
        assert len(sets) <= 1
        for p in sets[0].findall("ssv:Parameters/ssv:Parameter", NS) if sets else []:
            (v,) = list(p)
            key = f"{inst}.{p.get('name')}"
            assert key not in bound, f"{key} bound twice"
            kind = v.tag.split("}")[1]
            if kind == "Enumeration":
                item = v.get("value")
                assert declared[v.get("name")][item] == enums[comps[inst]][p.get("name")][item]
                bound[key] = enums[comps[inst]][p.get("name")][item]
            else:
                assert kind in ("Real", "Integer"), key
                bound[key] = float(v.get("value"))
    assert got_sources == {i: f"resources/{m}.fmu" for i, m in comps.items()}
    assert bound == pytest.approx(params, rel=1e-15)
    got_conns = sorted(
        f"{c.get('startElement')}.{c.get('startConnector')} -> {c.get('endElement')}.{c.get('endConnector')}"
        for c in system.findall("ssd:Connections/ssd:Connection", NS)
    )
    assert got_conns == sorted(" -> ".join(x.strip() for x in c.split("->")) for c in conns)
    assert all(c.get("startElement") for c in system.findall("ssd:Connections/ssd:Connection", NS))
    exp = root.find("ssd:DefaultExperiment", NS)
    assert float(exp.get("stopTime")) == study["default_experiment"]["stop_time"]
    assert run_ssp.experiment_step(ssp) == study["default_experiment"]["step_size"]


@pytest.mark.parametrize("name", STUDIES)
def test_every_instance_reads_back_every_bound_value(name: str) -> None:
    """The parameter set run_ssp gives fmpy's runner, applied by fmpy's own
    instantiate_fmu to each instance: after initialization every instance
    reads back every value the study binds on it (Enumerations by number),
    and every module choice the study makes (the start values of its
    study variant).
    fmpy's own prefix match would hand `load_area.*` to the instance `load`
    as well: run_ssp.parameters_by_instance makes it exact."""
    from fmpy import extract
    from fmpy.ssp.simulation import get_value, instantiate_fmu
    from fmpy.ssp.ssd import find_components, read_ssd

    ssp = SSP_DIR / f"{name}.ssp"
    ssd = read_ssd(str(ssp))
    study = run_ssp.load_study(name)
    _, params, _ = expected_study(study)
    ps = run_ssp.parameter_set(ssp, ssd)
    assert {p.name for p in ps.parameters} == set(params)
    values = dict(params)
    values.update({f"{i}.{v}": x for i, m in module_choices(study).items() for v, x in m.items()})
    unzip = extract(str(ssp))
    checked = 0
    for c in find_components(ssd.system):
        with run_ssp.parameters_by_instance():
            instantiate_fmu(c, unzip, 0.0, 1.0, ps)
        try:
            for key, value in values.items():
                inst, var = key.split(".", 1)
                if inst == c.name:
                    assert get_value(c, var) == pytest.approx(value, rel=1e-15), key
                    checked += 1
        finally:
            c.fmu.terminate()
            c.fmu.freeInstance()
    assert checked == len(values)


def test_signal_source_steps_at_the_communication_point() -> None:
    """The SignalSource FMU alone under fmpy: at the communication point
    t = t_step (reached by summing steps) the output is the new value, one
    step before it the old; a ramp is linear; held after the last point."""
    from fmpy import simulate_fmu

    table = {"signal.n_points": 5, "signal.t_2": 0.05, "signal.t_3": 0.05, "signal.t_4": 0.08, "signal.t_5": 0.08}
    table.update({"signal.y_1": 1.0, "signal.y_2": 1.0, "signal.y_3": 2.0, "signal.y_4": 5.0, "signal.y_5": 5.0})
    r = simulate_fmu(str(FMU_DIR / "SignalSource.fmu"), stop_time=0.1, step_size=1e-3, start_values=table)
    t, y = r["time"], r["y"]
    k = int(np.argmin(np.abs(t - 0.05)))
    assert y[k - 1] == 1.0 and y[k] == 2.0
    ramp = (t > 0.051) & (t < 0.079)
    assert np.allclose(y[ramp], 2.0 + 3.0 * (t[ramp] - 0.05) / 0.03, atol=1e-12)
    assert np.all(y[t > 0.0805] == 5.0)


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
    rows = study_errors.errors("mmc_load_steps", [5e-5, 1e-4, 2e-4], 2e-5, runners=("ssp", "cosim"))
    ssp = {r["step"]: r for r in rows if r["runner"] == "ssp"}
    cos = {r["step"]: r for r in rows if r["runner"] == "cosim"}
    assert ssp[1e-4]["angle_rms_pct"] < 1.0 and ssp[1e-4]["pressure_rms_pct"] < 2.0
    for r in (ssp, cos):
        for a, b in ((5e-5, 1e-4), (1e-4, 2e-4)):
            ratio = r[a]["angle_rms_pct"] / r[b]["angle_rms_pct"]
            assert 0.35 < ratio < 0.65, f"error ratio {ratio:.2f} between {a} and {b} s: not first order"
    rows = study_errors.errors("c24_over_centre", [1e-4], 2e-5, runners=("ssp", "cosim"))  # vs its monolithic reference
    assert all(r["angle_rms_pct"] < 2.0 for r in rows)
    assert next(r for r in rows if r["runner"] == "ssp")["angle_rms_pct"] < 1.0
    # study 3 (two machines) at its documented step against its monolithic reference
    rows = study_errors.errors("regeneration", [2e-4], 2e-5, runners=("ssp", "cosim"))
    ssp = next(r for r in rows if r["runner"] == "ssp")
    assert ssp["angle_rms_pct"] < 1.0 and ssp["pressure_rms_pct"] < 2.0
    assert all(r["stable"] for r in rows)


def test_gauss_seidel_holds_study_1_where_jacobi_does_not() -> None:
    """Study 1 at 2e-3 s (20 times its documented step) against the
    monolithic reference: Jacobi (fmpy's runner, cosim) is unstable there or
    far off (over 10 % of the swivel range), Gauss-Seidel in the study's
    recommended order (controller, pump, line, load) stays within 2.5 % of
    the swivel range and 1 % of the pressure setting."""
    rows = {r["runner"]: r for r in study_errors.errors("mmc_load_steps", [2e-3], 2e-5)}
    for jacobi in ("ssp", "cosim"):
        assert not rows[jacobi]["stable"], rows[jacobi]
    gs = rows["cosim-gs"]
    assert gs["stable"] and gs["angle_rms_pct"] < 2.5 and gs["pressure_rms_pct"] < 1.0, gs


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
    bad["parameters"]["c24.module.pulsation"] = 5  # items: 1 off, 2 mean, 3 table, 4 pistons
    bad["inputs"]["angle_set"]["signal"][1][0] = bad["inputs"]["angle_set"]["signal"][2][0] = 0.05005
    bad["default_experiment"]["gauss_seidel_order"] = ["c24", "ctl"]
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
    assert "module.pulsation" in out.stderr and "4 = pistons" in out.stderr
    assert "angle_set" in out.stderr and "not on a communication point" in out.stderr
    assert "gauss_seidel_order" in out.stderr and "every instance once" in out.stderr
    assert not (tmp_path / "o").exists(), "nothing written"
