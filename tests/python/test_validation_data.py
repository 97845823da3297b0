"""Measured-data format: good files parse into SI, every bad file gets an error naming the place."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from axial_piston_fmus.validation.data import DataError, read_test

HEAD = "# axial-piston-measured-data: 1\n# preset: pvplus\n"
COLS = "time,shaft_speed,p_control,p_high,lvdt\n"
UNITS = "s,rpm,bar,bar,mm\n"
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
        + "time,shaft_speed,p_control,p_high,lvdt\nms,rad/s,MPa,bar(g),m\n"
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
            HEAD + "time,shaft_speed,p_high,lvdt\ns,rpm,bar,mm\n0,1500,200,0\n0.1,1500,200,0\n0.2,1500,200,0\n",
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
            HEAD + COLS + "s,rpm,psig,bar,mm\n" + ROWS,
            ["line 4", "column 3 (channel 'p_control')", "unit 'psig' not allowed", "bar", "MPa"],
        ),
        (
            HEAD + COLS + "s,rpm,bar,MPa,mm\n" + ROWS,
            ["line 5", "column 4 (channel 'p_high')", "200 MPa", "plausible range 0 .. 100 MPa", "is the unit right"],
        ),
        (
            HEAD + COLS + "s,rpm,bar,bar,mm\n" + ROWS.replace("0.2\n", "900\n"),
            ["line 7", "column 5 (channel 'lvdt')", "900 mm", "plausible range"],
        ),
        (HEAD + COLS + UNITS + "0.000,1500,48,200\n" + ROWS, ["line 5", "4 values", "5 columns"]),
        (
            HEAD + COLS + UNITS + "0.000,1500,abc,200,0\n" + ROWS,
            ["line 5", "column 3 (channel 'p_control')", "'abc' is not a number"],
        ),
        (
            HEAD + "time,shaft_speed,p_control,p_high,lvdt,flow\ns,rpm,bar,bar,mm,L/min\n" + ROWS,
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
    cols = "time,solenoid_current,shaft_speed,p_high,yoke_angle\ns,mA,rpm,bar,deg\n"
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
