"""DAQ import adapter: hand-written exports with known content -> the measured-data format."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from axial_piston_fmus.paths import ROOT
from axial_piston_fmus.validation.daq import detect_delimiter, import_daq, parse_map
from axial_piston_fmus.validation.data import DataError, read_test
from axial_piston_fmus.validation.preprocess import PreprocessSettings, preprocess
from conftest import command

MAP = {"Time [s]": "time", "n_shaft": "shaft_speed", "P_ctrl": "p_control", "P_HD": "p_high", "LVDT_1": "lvdt"}

# German-style export: ';' delimiter, decimal comma, units in the header cells, a free preamble,
# comment lines, an unmapped column, one empty cell and one NaN
RIG = """Test bench 3 - export
Operator: A. Smith; date 2026-12-01
# channel list follows
Time [s];n_shaft [rpm];P_ctrl [bar(g)];P_HD [bar(g)];LVDT_1 [mm];Temp [°C]
0,000;1500,1;47,0;199,0;0,40;45,0
0,001;1500,0;47,0;199,0;0,41;45,0
0,002;1500,2;;199,0;0,42;45,0
// marker
0,003;1500,1;48,0;199,0;NaN;45,0
0,004;1500,1;48,0;199,0;0,44;45,0
0,005;1500,1;48,0;199,0;0,45;45,0
"""


def write(tmp_path: Path, text: str, name: str = "rig.txt") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_semicolon_decimal_comma_header_units_preamble_and_interpolation(tmp_path: Path) -> None:
    src = write(tmp_path, RIG)
    rep = import_daq(src, "pvplus", tmp_path / "o.csv", column_map=MAP, nan="interpolate", gap_samples=0)
    assert (rep.delimiter, rep.decimal, rep.preamble, rep.comments, rep.rows) == (";", ",", 2, 2, 6)
    assert rep.ignored == ["Temp [°C]"]
    assert rep.interpolated == {"p_control": 1, "lvdt": 1}
    t = read_test(tmp_path / "o.csv")
    np.testing.assert_allclose(t.time, [0, 0.001, 0.002, 0.003, 0.004, 0.005])
    # gauge: 101325 Pa added; the empty cell at 2 ms interpolated between 47 and 48 bar(g)
    np.testing.assert_allclose(t.channels["p_control"], np.array([47, 47, 47.5, 48, 48, 48]) * 1e5 + 101325)
    np.testing.assert_allclose(t.channels["lvdt"], np.array([0.40, 0.41, 0.42, 0.43, 0.44, 0.45]) * 1e-3)
    np.testing.assert_allclose(t.channels["shaft_speed"][0], 1500.1 * 2 * np.pi / 60)
    assert "p_control 0.002 .. 0.002 s (1 samples interpolated" in t.meta["gaps"]


def test_nan_policies(tmp_path: Path) -> None:
    src = write(tmp_path, RIG)
    with pytest.raises(DataError) as e:
        import_daq(src, "pvplus", tmp_path / "o.csv", column_map=MAP)
    msg = str(e.value)
    assert "2 problems" in msg and "line 7: column 'P_ctrl [bar(g)]' (channel 'p_control'): NaN" in msg
    assert "line 9: column 'LVDT_1 [mm]' (channel 'lvdt'): NaN" in msg and "--nan" in msg
    assert not (tmp_path / "o.csv").exists()
    rep = import_daq(src, "pvplus", tmp_path / "d.csv", column_map=MAP, nan="drop")
    assert rep.dropped == 2 and rep.rows_written == 4
    np.testing.assert_allclose(read_test(tmp_path / "d.csv").time, [0, 0.001, 0.004, 0.005])


def test_comma_file_with_unit_row_and_named_columns(tmp_path: Path) -> None:
    text = "time,shaft_speed,p_control,p_high,lvdt\nms,rpm,MPa(a),bar(a),mm\n" + "".join(
        f"{k},1500,4.8,200,0.1\n" for k in range(5)
    )
    rep = import_daq(write(tmp_path, text, "a.csv"), "pvplus", tmp_path / "o.csv")
    assert rep.delimiter == "," and rep.decimal == "."
    t = read_test(tmp_path / "o.csv")
    np.testing.assert_allclose(t.time, np.arange(5) * 1e-3)
    np.testing.assert_allclose(t.channels["p_control"], 4.8e6)


def test_tab_delimited_with_unit_override_and_duplicates(tmp_path: Path) -> None:
    rows = ["0.000\t1500\t48\t200\t0.1", "0.001\t1500\t48\t200\t0.2", "0.001\t1500\t50\t200\t0.4"]
    rows += [f"0.00{k}\t1500\t48\t200\t0.3" for k in range(2, 6)]
    text = "t\tn\tpc\tph\tx\n" + "\n".join(rows) + "\n"
    src = write(tmp_path, text, "tab.txt")
    cmap = {"t": "time", "n": "shaft_speed", "pc": "p_control", "ph": "p_high", "x": "lvdt"}
    units = {"time": "s", "shaft_speed": "rpm", "p_control": "bar(a)", "p_high": "bar(a)", "lvdt": "mm"}
    with pytest.raises(DataError, match=r"line 4: column 't' \(time\): time 0.001 repeats line 3"):
        import_daq(src, "pvplus", tmp_path / "o.csv", column_map=cmap, channel_units=units)
    for policy, pc, x in (("first", 48, 0.2), ("last", 50, 0.4), ("mean", 49, 0.3)):
        rep = import_daq(
            src, "pvplus", tmp_path / f"{policy}.csv", column_map=cmap, channel_units=units, duplicates=policy
        )
        assert rep.delimiter == "\t" and rep.duplicates == 1
        t = read_test(tmp_path / f"{policy}.csv")
        assert len(t.time) == 6
        assert t.channels["p_control"][1] == pytest.approx(pc * 1e5)
        assert t.channels["lvdt"][1] == pytest.approx(x * 1e-3)


def test_unqualified_pressure_unit_in_the_header_is_refused_with_the_fix(tmp_path: Path) -> None:
    text = RIG.replace("P_ctrl [bar(g)]", "P_ctrl [bar]").replace("P_HD [bar(g)]", "P_HD [bar]")
    with pytest.raises(DataError) as e:
        import_daq(write(tmp_path, text), "pvplus", tmp_path / "o.csv", column_map=MAP, nan="drop")
    msg = str(e.value)
    assert "column 'P_ctrl [bar]' (channel 'p_control'): unit 'bar' does not say whether" in msg
    assert "fix: --unit p_control=bar(g)" in msg and "fix: --unit p_high=bar(g)" in msg
    # the fix, as given
    rep = import_daq(
        write(tmp_path, text),
        "pvplus",
        tmp_path / "o.csv",
        column_map=MAP,
        channel_units={"p_control": "bar(g)", "p_high": "bar(g)"},
        nan="drop",
    )
    assert ("P_ctrl [bar]", "p_control", "bar(g)") in rep.mapped


def test_every_problem_in_one_pass_and_did_you_mean(tmp_path: Path) -> None:
    text = (
        "Time [s];n_shaft [rpm];P_ctrl [bar(g)];P_HD [bar(g)];LVDT [mm]\n"
        "0,000;1500;47,0;199;0,1\n0,001;1500;x;199;0,1\n0,002;1500;47;199\n0,001;1500;47;199;0,1\n"
        "0,004;abc;47;199;0,1\n"
    )
    with pytest.raises(DataError) as e:
        import_daq(write(tmp_path, text), "pvplus", tmp_path / "o.csv", column_map=MAP)
    msg = str(e.value)
    assert "mapped column 'LVDT_1' is not in the header (did you mean 'LVDT'?)" in msg
    assert "no column for channel(s) lvdt" in msg
    assert "line 3: column 'P_ctrl [bar(g)]' (channel 'p_control'): 'x' is not a number" in msg
    assert "line 4: 4 fields, the header has 5" in msg
    assert "line 6: column 'n_shaft [rpm]' (channel 'shaft_speed'): 'abc' is not a number" in msg
    with pytest.raises(DataError, match=r"channel 'p_contrl' .* \(did you mean 'p_control'\?\)"):
        import_daq(write(tmp_path, text), "pvplus", tmp_path / "o.csv", column_map={**MAP, "P_ctrl": "p_contrl"})


def test_time_gap_in_the_import_and_the_change_report(tmp_path: Path) -> None:
    times = [k * 1e-3 for k in range(20)] + [0.05 + k * 1e-3 for k in range(20)]  # 30 samples missing
    text = "time [s],shaft_speed [rpm],p_control [bar(a)],p_high [bar(a)],lvdt [mm]\n" + "".join(
        f"{t:.3f},1500,48,200,0.1\n" for t in times
    )
    rep = import_daq(write(tmp_path, text, "g.csv"), "pvplus", tmp_path / "o.csv", gap_samples=10)
    assert len(rep.gaps) == 1 and "time 0.019 .. 0.05 s (30 samples missing" in rep.gaps[0]
    t = read_test(tmp_path / "o.csv")
    _, pr = preprocess(t, PreprocessSettings(dt=1e-3, cutoff=None, gap_samples=10))
    table = pr.table()
    assert "bridged by linear interpolation" in table and "recorded by the import" in table
    _, pr = preprocess(t, PreprocessSettings(dt=1e-3, cutoff=None, gap_samples=40))
    assert not any("bridged" in g for g in pr.gaps)  # 30 missing samples are not longer than 40


def test_mapping_file_and_delimiter_detection(tmp_path: Path) -> None:
    mf = write(tmp_path, "# rig 3\nTime [s] = time\nP_ctrl = p_control bar(g)\n\n", "rig.map")
    cmap, cunit = parse_map(["n=shaft_speed"], mf)
    assert cmap == {"n": "shaft_speed", "Time [s]": "time", "P_ctrl": "p_control"}
    assert cunit == {"p_control": "bar(g)"}
    with pytest.raises(DataError, match="line 2: not SOURCE=CHANNEL"):
        parse_map([], write(tmp_path, "a = time\nbroken\n", "bad.map"))
    assert detect_delimiter(["a|b|c", "1|2|3", "4|5|6"]) == "|"
    assert detect_delimiter(["a b  c", "1 2 3"]) == " "
    assert detect_delimiter(["1,5;2,5;3", "1,0;2,0;3"]) == ";"


def test_command_line(tmp_path: Path) -> None:
    src = write(tmp_path, RIG)
    args = [*command("import_daq"), str(src), "--preset", "pvplus", "--out", str(tmp_path / "o.csv")]
    args += [f"--map={k}={v}" for k, v in MAP.items()]
    env = {**os.environ}
    r = subprocess.run(args, capture_output=True, text=True, cwd=ROOT, env=env, timeout=120)
    assert r.returncode == 1 and "Traceback" not in r.stderr and "NaN" in r.stderr
    r = subprocess.run(
        [*args, "--nan", "interpolate", "--meta", "sensor.lvdt.gain=1.02"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    assert "delimiter ';', decimal ','" in r.stdout and "interpolated" in r.stdout
    assert read_test(tmp_path / "o.csv").sensor.gain == 1.02
    h = subprocess.run([*command("import_daq"), "--help"], capture_output=True, text=True, timeout=60)
    assert h.returncode == 0 and "--map" in h.stdout and "--nan" in h.stdout
