"""Measured-data format: good files parse into SI, every bad file gets an error naming the place."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from axial_piston_fmus.validation.data import DataError, read_test

HEAD = "# axial-piston-measured-data: 1\n# preset: pvplus\n"
COLS = "time,shaft_speed,p_control,p_high,lvdt\n"
UNITS = "s,rpm,bar(a),bar(a),mm\n"
ROWS = "0.000,1500,48,200,0.0\n0.001,1500,48,200,0.1\n0.002,1500,49,200,0.2\n0.003,1500,50,200,0.3\n"


def write(tmp_path: Path, text: str, name: str = "t.csv") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def test_good_file_converts_units_and_aligns_delays(tmp_path: Path) -> None:
    p = write(
        tmp_path,
        HEAD
        + "# delay.p_control: 1 ms\n# sensor.lvdt.gain: 1.01\n# sensor.lvdt.offset: 0.2 mm\n"
        + "time,shaft_speed,p_control,p_high,lvdt\nms,rad/s,MPa(a),bar(g),m\n"
        + "0,157,4.8,199,0\n1,157,4.8,199,1e-4\n2,157,5.8,199,2e-4\n3,157,5.8,199,3e-4\n",
    )
    t = read_test(p)
    np.testing.assert_allclose(t.time, [0, 1e-3, 2e-3, 3e-3])
    np.testing.assert_allclose(t.channels["p_high"], 199e5 + 101325)
    # p_control recorded 1 ms late: the step at 2 ms moves to 1 ms
    np.testing.assert_allclose(t.channels["p_control"], [48e5, 58e5, 58e5, 58e5])
    assert t.sensor.gain == 1.01 and abs(t.sensor.offset - 0.2e-3) < 1e-15
    rpm = read_test(write(tmp_path, HEAD + COLS + UNITS + ROWS, "r.csv"))
    np.testing.assert_allclose(rpm.channels["shaft_speed"], 1500 * 2 * np.pi / 60)
    np.testing.assert_allclose(rpm.channels["lvdt"][-1], 0.3e-3)


@pytest.mark.parametrize(
    "text, must",
    [
        (
            HEAD + "time,shaft_speed,p_high,lvdt\ns,rpm,bar(a),mm\n0,1500,200,0\n0.1,1500,200,0\n0.2,1500,200,0\n",
            ["line 3", "channel 'p_control' missing", "compensator"],
        ),
        (
            HEAD + COLS + UNITS + "0.000,1500,48,200,0\n0.002,1500,48,200,0\n0.001,1500,48,200,0\n",
            ["line 7", "column 1 (time)", "earlier than 0.002", "sorted"],
        ),
        (
            HEAD + COLS + UNITS + "0.000,1500,48,200,0\n0.001,1500,48,200,0\n0.001,1500,48,200,0\n",
            ["line 7", "repeats the time of line 6"],
        ),
        (
            HEAD + COLS + UNITS + "0.000,1500,48,200,0\n0.001,1500,nan,200,0\n0.002,1500,48,200,0\n",
            ["line 6", "column 3 (channel 'p_control')", "nan", "finite"],
        ),
        (
            HEAD + COLS + "s,rpm,torr,bar(a),mm\n" + ROWS,
            ["line 4", "column 3 (channel 'p_control')", "unit 'torr' not allowed", "bar(g)", "MPa(a)"],
        ),
        (
            HEAD + COLS + "s,rpm,bar(a),MPa(a),mm\n" + ROWS,
            [
                "line 5",
                "column 4 (channel 'p_high')",
                "200 MPa(a)",
                "plausible range 0 .. 100 MPa(a)",
                "is the unit right",
                "suggests 'bar(a)'",
            ],
        ),
        (
            HEAD + COLS + UNITS + ROWS.replace("0.2\n", "900\n"),
            ["line 7", "column 5 (channel 'lvdt')", "900 mm", "plausible range"],
        ),
        (HEAD + COLS + UNITS + "0.000,1500,48,200\n" + ROWS, ["line 5", "4 values", "5 columns"]),
        (
            HEAD + COLS + UNITS + "0.000,1500,abc,200,0\n" + ROWS,
            ["line 5", "column 3 (channel 'p_control')", "'abc' is not a number"],
        ),
        (
            HEAD + "time,shaft_speed,p_control,p_high,lvdt,flow\ns,rpm,bar(a),bar(a),mm,L/min\n" + ROWS,
            ["line 3", "column 6", "'flow' is not a channel of preset 'pvplus'"],
        ),
        ("# preset: pvplus\n" + COLS + UNITS + ROWS, ["line 1", "axial-piston-measured-data"]),
        (HEAD + "# delay.p_low: 1 ms\n" + COLS + UNITS + ROWS, ["line 3", "delay.p_low", "no channel 'p_low'"]),
        (HEAD + "# sensor.lvdt.gian: 1\n" + COLS + UNITS + ROWS, ["line 3", "sensor.lvdt.gian", "gain"]),
        (HEAD + "# sensor.lvdt.delay: 2 parsecs\n" + COLS + UNITS + ROWS, ["line 3", "sensor.lvdt.delay", "ms"]),
    ],
)
def test_bad_file_error_names_the_place(tmp_path: Path, text: str, must: list[str]) -> None:
    p = write(tmp_path, text)
    with pytest.raises(DataError) as e:
        read_test(p)
    msg = str(e.value)
    assert str(p) in msg
    for m in must:
        assert m in msg, f"'{m}' not in: {msg}"


def test_c24_current_needs_nominal_current(tmp_path: Path) -> None:
    head = "# axial-piston-measured-data: 1\n# preset: c24_d1fb\n"
    cols = "time,solenoid_current,shaft_speed,p_high,yoke_angle\ns,mA,rpm,bar(g),deg\n"
    rows = "0,0,1000,250,40\n0.01,400,1000,250,40\n0.02,400,1000,250,30\n"
    with pytest.raises(DataError) as e:
        read_test(write(tmp_path, head + cols + rows))
    assert "nominal_current" in str(e.value) and "channel 'solenoid_current'" in str(e.value)
    t = read_test(write(tmp_path, head + "# nominal_current: 800 mA\n" + cols + rows, "ok.csv"))
    np.testing.assert_allclose(t.channels["solenoid_current"], [0, 0.5, 0.5])
    np.testing.assert_allclose(t.channels["yoke_angle"][-1], np.radians(30))
    assert t.high_pressure_port == "A"


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="does not exist"):
        read_test(tmp_path / "nope.csv")


def test_unqualified_pressure_unit_is_refused_with_the_choice_and_the_fix(tmp_path: Path) -> None:
    p = write(tmp_path, HEAD + COLS + "s,rpm,bar,bar,mm\n" + ROWS)
    with pytest.raises(DataError) as e:
        read_test(p)
    msg = str(e.value)
    # both columns reported in the same run, and the fixed unit row shown
    assert "column 3 (channel 'p_control'): unit 'bar' does not say whether" in msg
    assert "column 4 (channel 'p_high'): unit 'bar' does not say whether" in msg
    assert "'bar(g)'" in msg and "'bar(a)'" in msg and "gauge" in msg
    assert "s,rpm,bar(g),bar(g),mm" in msg
    assert msg.count("line 4") >= 3


@pytest.mark.parametrize("unit", ["psi", "psi(g)", "psig"])
def test_psi_is_refused_with_the_conversion(tmp_path: Path, unit: str) -> None:
    p = write(tmp_path, HEAD + COLS + f"s,rpm,{unit},bar(a),mm\n" + ROWS)
    with pytest.raises(DataError) as e:
        read_test(p)
    assert f"unit '{unit}' is not accepted" in str(e.value) and "0.0689476 bar" in str(e.value)


def test_gauge_and_absolute_differ_by_one_atmosphere(tmp_path: Path) -> None:
    g = read_test(write(tmp_path, HEAD + COLS + "s,rpm,bar(g),kPa(g),mm\n" + ROWS, "g.csv"))
    a = read_test(write(tmp_path, HEAD + COLS + "s,rpm,bar(a),kPa(a),mm\n" + ROWS, "a.csv"))
    np.testing.assert_allclose(g.channels["p_control"] - a.channels["p_control"], 101325.0)
    np.testing.assert_allclose(a.channels["p_high"], 200e3)  # 200 kPa(a)
    np.testing.assert_allclose(g.channels["p_high"], 200e3 + 101325.0)


def test_every_problem_of_a_file_in_one_pass(tmp_path: Path) -> None:
    rows = "0.000,1500,48,200,0\n0.001,1500,abc,200,0\n0.001,1500,48,200,0\n0.003,1500,48,nan,0\n0.004,1500,48,200\n"
    p = write(tmp_path, HEAD + "# sensor.lvdt.gian: 1\n" + "time,shaft_speed,p_contrl,p_high,lvdt\n" + UNITS + rows)
    with pytest.raises(DataError) as e:
        read_test(p)
    msg = str(e.value)
    assert "problems, all listed" in msg
    for must in [
        "line 3: metadata key 'sensor.lvdt.gian'",
        "did you mean 'sensor.lvdt.gain'",
        "line 4: column 3: channel 'p_contrl' is not a channel of preset 'pvplus' (did you mean 'p_control'?)",
        "channel 'p_control' missing",
        "line 8: column 1 (time): time 0.001 s repeats the time of line 7",
        "line 9: column 4 (channel 'p_high'): nan",
        "line 10: 4 values, the header has 5 columns",
    ]:
        assert must in msg, f"'{must}' not in: {msg}"


def test_same_problem_on_many_lines_is_one_message_with_the_lines(tmp_path: Path) -> None:
    rows = "".join(f"{k / 1000:.3f},1500,{'x' if k % 2 else 48},200,0\n" for k in range(30))
    p = write(tmp_path, HEAD + COLS + UNITS + rows)
    with pytest.raises(DataError) as e:
        read_test(p)
    msg = str(e.value)
    assert msg.count("is not a number") == 1
    assert "line 6: column 3 (channel 'p_control'): 'x' is not a number (the same on lines 8, 10," in msg
    assert "and 4 more lines" in msg  # 15 bad lines: the first, 10 listed, 4 counted


@pytest.mark.parametrize(
    "unit_row, value, must",
    [
        ("s,rpm,bar(a),bar(a),mm", "-0.5", ["-0.5 bar(a) is -0.5 bar absolute", "below 0 bar absolute", "'bar(g)'"]),
        ("s,rpm,bar(g),bar(g),mm", "-1.5", ["-1.5 bar(g) is -0.48", "below 0 bar absolute"]),
        ("s,rpm,bar(g),bar(g),mm", "48000", ["48000 bar(g) is outside the plausible range", "suggests 'kPa(g)'"]),
    ],
)
def test_implausible_pressures(tmp_path: Path, unit_row: str, value: str, must: list[str]) -> None:
    head = "# axial-piston-measured-data: 1\n# preset: pvplus\n"
    rows = ROWS.replace("0.002,1500,49,", f"0.002,1500,{value},")
    p = write(tmp_path, head + COLS + unit_row + "\n" + rows)
    with pytest.raises(DataError) as e:
        read_test(p)
    assert "line 7: column 3 (channel 'p_control')" in str(e.value)
    for m in must:
        assert m in str(e.value), f"'{m}' not in: {e.value}"


def test_inlet_below_vacuum(tmp_path: Path) -> None:
    cols = "time,shaft_speed,p_control,p_high,p_low,lvdt\n"
    rows = "0,1500,48,200,-1.2,0\n0.001,1500,48,200,-1.2,0\n0.002,1500,48,200,-1.2,0\n"
    p = write(tmp_path, HEAD + cols + "s,rpm,bar(g),bar(g),bar(g),mm\n" + rows)
    with pytest.raises(DataError) as e:
        read_test(p)
    assert "column 5 (channel 'p_low')" in str(e.value) and "-1.2 bar(g) is -0.18" in str(e.value)
    assert "(3 values below 0 bar absolute)" in str(e.value)


def test_control_pressure_above_the_rating(tmp_path: Path) -> None:
    from axial_piston_fmus.validation.data import check_rating

    t = read_test(write(tmp_path, HEAD + COLS + "s,rpm,bar(g),bar(g),mm\n" + ROWS))  # p_control up to 50 bar(g)
    check_rating(t, 50.5e5, "X.fmu")  # below the rating: passes
    with pytest.raises(DataError) as e:
        check_rating(t, 49.5e5, "X.fmu")
    msg = str(e.value)
    assert "'p_control'" in msg and "reaches 50 bar(g) at t = 0.003 s" in msg
    assert "rated pressure 49.5 bar of X.fmu" in msg and "1 samples above it" in msg
