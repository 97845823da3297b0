"""Command-line tools: exit status and message on bad data, the tuned description file, sweeps."""

from __future__ import annotations

import json
import os
import shlex
import subprocess
from pathlib import Path

import numpy as np
import pytest

from axial_piston_fmus.paths import EXAMPLES_DIR, ROOT
from conftest import command

EXAMPLE = EXAMPLES_DIR / "pvplus_360_synthetic_test1.csv"


def run(args: list[str], fmu_dir: Path) -> subprocess.CompletedProcess:
    """Run a console command of the package (args[0]) with FMU_DIR set."""
    env = {**os.environ, "FMU_DIR": str(fmu_dir)}
    return subprocess.run(
        [*command(args[0]), *args[1:]], capture_output=True, text=True, env=env, cwd=ROOT, timeout=300
    )


@pytest.mark.parametrize("script", ["validate", "tune", "appendix_a_sweeps", "bench_ga"])
def test_help_explains_options(script: str, pv360: Path) -> None:
    r = run([script, "--help"], pv360.parent)
    assert r.returncode == 0
    assert "--out" in r.stdout or "--workers" in r.stdout


def test_bad_file_exits_1_with_the_place(tmp_path: Path, pv360: Path) -> None:
    bad = tmp_path / "bad.csv"
    lines = EXAMPLE.read_text().splitlines()
    i = next(k for k, line in enumerate(lines) if line.startswith("time,"))
    lines[i + 5] = lines[i + 5].replace(lines[i + 5].split(",")[0], "0", 1)  # time goes back
    bad.write_text("\n".join(lines) + "\n")
    r = run(["validate", str(bad), "--out", str(tmp_path / "o")], pv360.parent)
    assert r.returncode == 1
    assert f"line {i + 6}" in r.stderr and "column 1 (time)" in r.stderr and "Traceback" not in r.stderr


def test_validate_writes_report(tmp_path: Path, pv360: Path) -> None:
    r = run(["validate", str(EXAMPLE), "--out", str(tmp_path)], pv360.parent)
    assert r.returncode == 0, r.stderr
    html = (tmp_path / "report.html").read_text()
    assert html.count("data:image/png;base64,") == 3
    assert "rise" in r.stdout and "RMS error" in r.stdout


def test_tune_small_ga_writes_description_the_packer_accepts(tmp_path: Path, pv360: Path) -> None:
    r = run(
        [
            "tune",
            str(EXAMPLE),
            "--method",
            "ga",
            "--pop",
            "8",
            "--generations",
            "2",
            "--seeds",
            "1",
            "--out",
            str(tmp_path),
        ],
        pv360.parent,
    )
    assert r.returncode == 0, r.stderr
    assert "gen   2/2" in r.stdout and "evals/s" in r.stdout
    out = json.loads((tmp_path / "tuned.json").read_text())
    x = out["result"]["x"]
    desc = json.loads((tmp_path / "pvplus_360_tuned.json").read_text())
    lib = json.loads((ROOT / "machines" / "pvplus_360.json").read_text())
    assert desc["model_identifier"] == "PVplus_360_tuned"
    assert set(desc) == set(lib)  # no field the packer does not know
    ident = dict(zip(out["sensitivity"]["names"], out["sensitivity"]["identifiable"]))
    for name in ("friction.viscous", "friction.coulomb", "friction.stiction"):
        e = desc["parameters"][name]
        assert set(e) <= {"value", "unit", "provenance", "note"}
        assert "tuned by ga against" in e["note"]
        if ident[name]:
            assert e["provenance"] == "derived" and "NOT IDENTIFIABLE" not in e["note"]
        else:  # never 'derived' without saying so
            assert e["provenance"] == "assumed" and "NOT IDENTIFIABLE" in e["note"]
        assert e["unit"] == lib["parameters"][name]["unit"]
        assert e["value"] == pytest.approx(x[name], rel=1e-5)
    untouched = [k for k in lib["parameters"] if not k.startswith("friction.")]
    assert all(desc["parameters"][k] == lib["parameters"][k] for k in untouched)
    for res in desc["resources"]:
        assert (tmp_path / "resources" / res).is_file()
    assert "--set friction.coulomb=" in r.stdout
    assert "sensitivity" in r.stdout
    # the packer builds an FMU from the tuned description, and that FMU
    # carries the tuned values as its start values
    exe = ROOT / "target" / "release" / "fmu-export"
    if not exe.exists():
        pytest.skip("fmu-export binary not built")
    b = subprocess.run(
        [str(exe), "build-one", str(tmp_path / "pvplus_360_tuned.json"), "--out", str(tmp_path / "fmu")],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert b.returncode == 0, b.stderr
    from fmpy import read_model_description

    fmu = next((tmp_path / "fmu").glob("*.fmu"))
    starts = {v.name: v.start for v in read_model_description(str(fmu)).modelVariables}
    for name in ("friction.viscous", "friction.coulomb", "friction.stiction"):
        assert float(starts[name]) == pytest.approx(x[name], rel=1e-5)


def test_mass_sweep_is_linear_and_orifice_sweep_follows_the_orifice_area(tmp_path: Path, pv360: Path) -> None:
    r = run(["appendix_a_sweeps", "mass", "--fmu", str(pv360), "--out", str(tmp_path)], pv360.parent)
    assert r.returncode == 0, r.stderr
    d = np.loadtxt(tmp_path / "mass.csv", delimiter=",", skiprows=1)
    slope, icpt = np.polyfit(d[:, 0], d[:, 1], 1)
    assert np.max(np.abs(d[:, 1] - (slope * d[:, 0] + icpt))) < 1e-6 * np.max(np.abs(d[:, 1]))
    assert abs(icpt) < 1e-6 * np.max(np.abs(d[:, 1])), "inertia torque proportional to the piston mass"
    assert (tmp_path / "mass.png").stat().st_size > 1000
    # setting time vs lubrication orifice diameter: the chamber drains through
    # the orifice alone, so the time falls with the area (about 1/d^2 while the
    # orifice dominates the small laminar clearance leakage)
    from axial_piston_fmus import appendix_a_sweeps as sw

    ds = [0.7, 1.0, 1.4, 2.0]
    ts = np.array(sw.study_orifice(pv360, tmp_path, ds))
    assert np.all(np.isfinite(ts)) and np.all(np.diff(ts) < 0), ts
    ta = ts * np.array(ds) ** 2
    assert np.ptp(ta) < 0.25 * ta.mean(), f"t d^2 = {ta}"
    assert (tmp_path / "orifice.png").is_file()


def _fmu_starts(fmu: Path) -> tuple[str, dict[str, str]]:
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    return md.guid, {v.name: v.start for v in md.modelVariables if v.causality == "parameter"}


def test_validate_report_states_the_fmu_its_guid_and_every_parameter(tmp_path: Path, pv360: Path) -> None:
    r = run(["validate", str(EXAMPLE), "--out", str(tmp_path), "--param", "friction.coulomb=13.5"], pv360.parent)
    assert r.returncode == 0, r.stderr
    guid, starts = _fmu_starts(pv360)
    html = (tmp_path / "report.html").read_text()
    assert guid in r.stdout and guid in html and str(pv360) in html
    rows = {line.split()[0]: line.split() for line in html.splitlines() if line.split() and line.split()[0] in starts}
    assert set(rows) == set(starts), set(starts) - set(rows)
    assert float(rows["friction.coulomb"][1]) == 13.5 and "--param" in rows["friction.coulomb"][-1]
    assert float(rows["friction.viscous"][1]) == pytest.approx(float(starts["friction.viscous"]))


def test_tune_starts_from_the_fmu_values_and_its_packer_command_works_pasted(tmp_path: Path, pv360: Path) -> None:
    r = run(["tune", str(EXAMPLE), "--method", "trf", "--max-iter", "3", "--out", str(tmp_path)], pv360.parent)
    assert r.returncode == 0, r.stderr
    _, starts = _fmu_starts(pv360)
    out = json.loads((tmp_path / "tuned.json").read_text())
    names = ("friction.viscous", "friction.coulomb", "friction.stiction")
    for n in names:  # the search starts at the FMU's own values, not at the middle of the bounds
        assert out["start"][n] == pytest.approx(float(starts[n]))
        assert out["before_after"]["start"][n] == pytest.approx(float(starts[n]))
    assert out["history"][0]["x"] == pytest.approx([float(starts[n]) for n in names])
    ba = out["before_after"]
    assert ba["objective_tuned"] <= ba["objective_start"] and not ba["worse"]
    # the before/after table with units, on the terminal and in report.html
    html = (tmp_path / "report.html").read_text()
    for text in (r.stdout, html):
        assert "before" in text and "tuned" in text
        assert "N.m.s/rad" in text and "rad^2 s" in text and "RMS error" in text
        line = next(x for x in text.splitlines() if x.strip().startswith("friction.coulomb ") and "N.m" in x)
        assert f"{float(starts['friction.coulomb']):g}" in line.split()
    # the printed packer command, pasted, builds an FMU named as asked with the tuned values
    line = next(x for x in r.stdout.splitlines() if x.startswith("equivalent packer arguments: "))
    argv = shlex.split(line.split(": ", 1)[1])
    assert argv[0] == "fmu-export" and "--out" in argv and "--id" in argv
    exe = ROOT / "target" / "release" / "fmu-export"
    if not exe.exists():
        pytest.skip("fmu-export binary not built")
    b = subprocess.run([str(exe), *argv[1:]], capture_output=True, text=True, cwd=ROOT)
    assert b.returncode == 0, b.stderr
    out_dir = Path(argv[argv.index("--out") + 1])
    out_dir = out_dir if out_dir.is_absolute() else ROOT / out_dir
    fmu = out_dir / f"{argv[argv.index('--id') + 1]}.fmu"
    assert fmu.is_file() and "_custom" not in fmu.name and fmu.name.count("_tuned") == 1
    _, tuned_starts = _fmu_starts(fmu)
    for n in names:
        assert float(tuned_starts[n]) == pytest.approx(out["result"]["x"][n], rel=1e-5)


def test_tune_refuses_a_result_worse_than_before_unless_forced(tmp_path: Path, pv360: Path) -> None:
    # the data's own friction set as the values before tuning, the viscous bounds exclude its value 3:
    # any tuned point fits worse than the values before tuning
    common = [
        "tune",
        str(EXAMPLE),
        "--method",
        "trf",
        "--max-iter",
        "2",
        "--params",
        "friction.viscous",
        "--bounds",
        "friction.viscous=8:20",
        "--set",
        "friction.viscous=3",
        "--set",
        "friction.coulomb=12",
        "--set",
        "friction.stiction=20",
    ]
    r = run([*common, "--out", str(tmp_path / "a")], pv360.parent)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "WORSE" in r.stderr and "--force" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "a" / "pvplus_360_tuned.json").exists()
    out = json.loads((tmp_path / "a" / "tuned.json").read_text())
    assert out["before_after"]["worse"] and out["before_after"]["start"]["friction.viscous"] == 3.0
    assert out["result"]["x"]["friction.viscous"] >= 8.0
    f = run([*common, "--force", "--out", str(tmp_path / "b")], pv360.parent)
    assert f.returncode == 0, f.stderr
    e = json.loads((tmp_path / "b" / "pvplus_360_tuned.json").read_text())["parameters"]["friction.viscous"]
    assert "WORSE than the values before tuning" in e["note"]


def test_misspelt_set_and_param_names_are_refused_with_did_you_mean(tmp_path: Path, pv360: Path) -> None:
    r = run(
        [
            "validate",
            str(EXAMPLE),
            "--set",
            "friction.coulmb=12",
            "--param",
            "friction.stiktion=30",
            "--out",
            str(tmp_path),
        ],
        pv360.parent,
    )
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert "'friction.coulmb' (did you mean 'friction.coulomb'" in r.stderr
    assert "'friction.stiktion' (did you mean 'friction.stiction'" in r.stderr
    assert not (tmp_path / "report.html").exists()


def test_unqualified_pressure_in_a_file_stops_validate_with_the_fix(tmp_path: Path, pv360: Path) -> None:
    bad = tmp_path / "bar.csv"
    bad.write_text(EXAMPLE.read_text().replace("s,rpm,bar(a),bar(a),mm", "s,rpm,bar,bar,mm"))
    r = run(["validate", str(bad), "--out", str(tmp_path / "o")], pv360.parent)
    assert r.returncode == 1 and "does not say whether the pressure is gauge or absolute" in r.stderr
    assert "s,rpm,bar(g),bar(g),mm" in r.stderr


def test_control_pressure_above_the_rating_stops_validate(tmp_path: Path, pv360: Path) -> None:
    # the example's control pressure reaches about 67 bar: above a rating of 50 bar
    r = run(
        ["validate", str(EXAMPLE), "--set", "machine.pressure_rated=5e6", "--out", str(tmp_path)],
        pv360.parent,
    )
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert "channel 'p_control'" in r.stderr and "above the rated pressure 50 bar of PVplus_360.fmu" in r.stderr
