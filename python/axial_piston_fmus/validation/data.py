"""The measured-data format and its parser (see docs/measured-data.md).

A test is one CSV file (comma separated, UTF-8, '.' as decimal point):

    # axial-piston-measured-data: 1
    # preset: pvplus
    # test: PVplus 360 test 1
    # sensor.lvdt.delay: 2 ms
    # delay.p_control: 1 ms
    time,shaft_speed,p_control,p_high,lvdt
    s,rpm,bar,bar,mm
    0.0000,1500,48.1,200.3,0.02
    ...

Metadata lines ``# key: value`` come first, then the channel-name row, the
unit row and the data rows. Every mistake raises ``DataError`` naming the
file, the line (and column and channel where there is one) and what is
allowed.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import units
from .presets import Channel, Preset, get_preset
from .sensors import Sensor

FORMAT_KEY = "axial-piston-measured-data"
FORMAT_VERSION = "1"
SENSOR_FIELDS = {"gain": None, "offset": "target", "delay": "time", "time_constant": "time"}
KNOWN_KEYS = {
    FORMAT_KEY,
    "preset",
    "test",
    "description",
    "synthetic",
    "source",
    "date",
    "machine",
    "high_pressure_port",
    "nominal_current",
}


class DataError(ValueError):
    """A measured-data file that cannot be used; the message names the place and what is allowed."""


@dataclass
class MeasuredTest:
    path: Path
    preset: Preset
    meta: dict[str, str]
    time: np.ndarray  # s
    channels: dict[str, np.ndarray]  # SI, aligned (channel delays removed)
    units: dict[str, str]  # the units the file wrote
    sensor: Sensor  # target sensor
    delays: dict[str, float] = field(default_factory=dict)  # s, per channel, removed by alignment
    high_pressure_port: str = "B"
    nominal_current: float | None = None  # A
    preprocessing: object | None = None  # PreprocessSettings applied (None: raw)

    @property
    def name(self) -> str:
        return self.meta.get("test") or self.path.stem

    @property
    def target(self) -> np.ndarray:
        return self.channels[self.preset.target]

    def copy_with(self, time: np.ndarray, channels: dict[str, np.ndarray]) -> MeasuredTest:
        return MeasuredTest(
            self.path,
            self.preset,
            dict(self.meta),
            time,
            channels,
            dict(self.units),
            self.sensor,
            dict(self.delays),
            self.high_pressure_port,
            self.nominal_current,
        )


def _err(path: Path, line: int | None, msg: str) -> DataError:
    where = f"{path}" + (f": line {line}" if line is not None else "")
    return DataError(f"{where}: {msg}")


def _range_text(ch: Channel, unit: str) -> str:
    if ch.quantity == "command" and unit in ("A", "mA"):
        return f"{ch.plausible[0]:g} .. {ch.plausible[1]:g} x nominal_current"
    lo, hi = (units.from_si(v, ch.quantity, unit) for v in ch.plausible)
    return f"{lo:g} .. {hi:g} {unit}"


def read_test(path: str | Path, preset: str | Preset | None = None, allow_nan: bool = False) -> MeasuredTest:
    """Parse and check one measured-data file; returns SI arrays with channel delays removed.

    ``preset`` overrides the file's ``# preset:`` line. ``allow_nan`` is
    never set by the tools (kept for a user's own scripts: NaNs are then
    interpolated over, and reported).
    """
    path = Path(path)
    if not path.is_file():
        raise DataError(f"{path}: file does not exist")
    text = path.read_text(encoding="utf-8-sig", errors="strict").splitlines()
    meta: dict[str, str] = {}
    meta_line: dict[str, int] = {}
    i = 0
    while i < len(text) and (text[i].startswith("#") or not text[i].strip()):
        s = text[i].lstrip("#").strip()
        if s:
            if ":" not in s:
                raise _err(path, i + 1, f"metadata line '{text[i]}' is not '# key: value'")
            k, v = s.split(":", 1)
            k = k.strip()
            if k in meta:
                raise _err(path, i + 1, f"metadata key '{k}' repeats line {meta_line[k]}")
            meta[k] = v.strip()
            meta_line[k] = i + 1
        i += 1
    if FORMAT_KEY not in meta:
        raise _err(path, 1, f"first lines must carry '# {FORMAT_KEY}: {FORMAT_VERSION}' (the format marker)")
    if meta[FORMAT_KEY] != FORMAT_VERSION:
        raise _err(
            path,
            meta_line[FORMAT_KEY],
            f"format version '{meta[FORMAT_KEY]}' unknown; this reader reads version {FORMAT_VERSION}",
        )
    if preset is None:
        if "preset" not in meta:
            raise _err(path, None, "no '# preset:' line and no preset given; presets: pvplus, c24_d1fb")
        try:
            pre = get_preset(meta["preset"])
        except KeyError as e:
            raise _err(path, meta_line["preset"], str(e.args[0])) from None
    else:
        pre = preset if isinstance(preset, Preset) else get_preset(preset)
    if i >= len(text):
        raise _err(path, i, "no channel-name row after the metadata")
    name_line = i + 1
    names = [n.strip() for n in next(csv.reader([text[i]]))]
    if i + 1 >= len(text):
        raise _err(path, name_line + 1, "no unit row after the channel-name row")
    unit_line = name_line + 1
    unit_row = [u.strip() for u in next(csv.reader([text[i + 1]]))]
    allowed_names = ["time"] + [c.name for c in pre.channels]
    for col, n in enumerate(names, 1):
        if not n:
            raise _err(path, name_line, f"column {col} has no channel name")
        if n not in allowed_names:
            raise _err(
                path,
                name_line,
                f"column {col}: channel '{n}' is not a channel of preset '{pre.name}' "
                f"(channels: {', '.join(allowed_names)})",
            )
        if names.index(n) != col - 1:
            raise _err(path, name_line, f"column {col}: channel '{n}' repeats column {names.index(n) + 1}")
    if "time" not in names:
        raise _err(path, name_line, "no 'time' column (the time column must be named 'time')")
    for n in pre.required:
        if n not in names:
            raise _err(
                path,
                name_line,
                f"channel '{n}' missing ({pre.channel(n).description}); preset "
                f"'{pre.name}' needs {', '.join(['time'] + pre.required)} "
                f"(the file has {', '.join(names)})",
            )
    if len(unit_row) != len(names):
        raise _err(path, unit_line, f"unit row has {len(unit_row)} entries, the channel-name row {len(names)}")
    quantity = {n: ("time" if n == "time" else pre.channel(n).quantity) for n in names}
    for col, (n, u) in enumerate(zip(names, unit_row), 1):
        if u not in units.allowed_units(quantity[n]):
            raise _err(
                path,
                unit_line,
                f"column {col} (channel '{n}'): unit '{u}' not allowed for a "
                f"{quantity[n]}; allowed: {', '.join(units.allowed_units(quantity[n]))}",
            )
    # data rows
    rows: list[list[float]] = []
    lines: list[int] = []
    for j in range(i + 2, len(text)):
        raw = text[j]
        if not raw.strip():
            continue
        cells = next(csv.reader([raw]))
        if len(cells) != len(names):
            raise _err(path, j + 1, f"{len(cells)} values, the header has {len(names)} columns ({', '.join(names)})")
        vals = []
        for col, c in enumerate(cells, 1):
            try:
                x = float(c)
            except ValueError:
                raise _err(
                    path, j + 1, f"column {col} (channel '{names[col - 1]}'): '{c.strip()}' is not a number"
                ) from None
            if not math.isfinite(x) and not (allow_nan and math.isnan(x) and col > 1):
                raise _err(
                    path,
                    j + 1,
                    f"column {col} (channel '{names[col - 1]}'): {c.strip()} - every value "
                    f"must be a finite number (cut or fill gaps before)",
                )
            vals.append(x)
        rows.append(vals)
        lines.append(j + 1)
    if len(rows) < 3:
        raise _err(path, None, f"{len(rows)} data rows; at least 3 are needed")
    data = np.array(rows)
    t_col = names.index("time")
    t = units.to_si(data[:, t_col], "time", unit_row[t_col])
    dt = np.diff(t)
    bad = np.flatnonzero(dt <= 0)
    if bad.size:
        k = int(bad[0]) + 1
        if dt[k - 1] == 0:
            raise _err(
                path,
                lines[k],
                f"column {t_col + 1} (time): time {data[k, t_col]:g} {unit_row[t_col]} "
                f"repeats the time of line {lines[k - 1]}; times must increase strictly",
            )
        raise _err(
            path,
            lines[k],
            f"column {t_col + 1} (time): time {data[k, t_col]:g} {unit_row[t_col]} is "
            f"earlier than {data[k - 1, t_col]:g} {unit_row[t_col]} on line {lines[k - 1]}; "
            f"rows must be sorted by time, times increasing strictly",
        )
    chans: dict[str, np.ndarray] = {}
    for col, n in enumerate(names):
        if n == "time":
            continue
        x = data[:, col]
        if allow_nan and np.isnan(x).any():
            ok = ~np.isnan(x)
            x = np.interp(t, t[ok], x[ok])
        ch = pre.channel(n)
        si = units.to_si(x, ch.quantity, unit_row[col])
        if ch.quantity == "command" and unit_row[col] in ("A", "mA"):
            if "nominal_current" not in meta:
                raise _err(
                    path,
                    unit_line,
                    f"column {col + 1} (channel '{n}') is a current in {unit_row[col]}: "
                    f"the file needs '# nominal_current: VALUE A' to normalise it",
                )
            try:
                inom = units.parse_quantity_value(meta["nominal_current"], "current")
            except ValueError as e:
                raise _err(path, meta_line["nominal_current"], f"nominal_current: {e}") from None
            if not inom > 0:
                raise _err(path, meta_line["nominal_current"], "nominal_current must be > 0")
            si = si / inom
        lo, hi = ch.plausible
        out = np.flatnonzero((si < lo) | (si > hi))
        if out.size:
            k = int(out[0])
            raise _err(
                path,
                lines[k],
                f"column {col + 1} (channel '{n}'): {x[k]:g} {unit_row[col]} is outside "
                f"the plausible range {_range_text(ch, unit_row[col])}"
                f" ({ch.description}); is the unit right? allowed units: "
                f"{', '.join(units.allowed_units(ch.quantity))}",
            )
        chans[n] = si
    # metadata: sensor and delays
    sensor = pre.sensor
    sensor_kw: dict[str, float] = {}
    delays: dict[str, float] = {}
    for k, v in meta.items():
        ln = meta_line[k]
        if k.startswith("sensor."):
            parts = k.split(".")
            if len(parts) != 3 or parts[1] != pre.target or parts[2] not in SENSOR_FIELDS:
                raise _err(
                    path,
                    ln,
                    f"metadata key '{k}': expected sensor.{pre.target}.FIELD with FIELD one of "
                    f"{', '.join(SENSOR_FIELDS)}",
                )
            q = SENSOR_FIELDS[parts[2]]
            try:
                if q is None:
                    val = float(v)
                elif q == "target":
                    val = units.parse_quantity_value(v, pre.channel(pre.target).quantity)
                else:
                    val = units.parse_quantity_value(v, "time")
            except ValueError as e:
                raise _err(path, ln, f"metadata '{k}': {e}") from None
            sensor_kw[parts[2]] = val
        elif k.startswith("delay."):
            ch = k[len("delay.") :]
            if ch not in chans:
                raise _err(
                    path, ln, f"metadata key '{k}': no channel '{ch}' in this file (channels: {', '.join(chans)})"
                )
            try:
                d = units.parse_quantity_value(v, "time")
            except ValueError as e:
                raise _err(path, ln, f"metadata '{k}': {e}") from None
            if not 0 <= d < (t[-1] - t[0]) / 2:
                raise _err(path, ln, f"metadata '{k}': delay {v} must be >= 0 and shorter than half the test")
            if ch == pre.target:
                raise _err(
                    path,
                    ln,
                    f"metadata '{k}': the target's delay is part of its sensor; write "
                    f"'sensor.{pre.target}.delay' instead",
                )
            delays[ch] = d
        elif k not in KNOWN_KEYS:
            raise _err(
                path,
                ln,
                f"unknown metadata key '{k}'; keys: {', '.join(sorted(KNOWN_KEYS))}, "
                f"sensor.{pre.target}.{{{','.join(SENSOR_FIELDS)}}}, delay.CHANNEL",
            )
    try:
        sensor = sensor.with_(**sensor_kw)
    except ValueError as e:
        raise _err(path, None, str(e)) from None
    hp = meta.get("high_pressure_port", pre.high_pressure_port).strip().upper()
    if hp not in ("A", "B"):
        raise _err(path, meta_line.get("high_pressure_port"), f"high_pressure_port '{hp}' must be A or B")
    from .sensors import align

    for ch, d in delays.items():
        chans[ch] = align(t, chans[ch], d)
    inom = None
    if "nominal_current" in meta:
        inom = units.parse_quantity_value(meta["nominal_current"], "current")
    return MeasuredTest(path, pre, meta, t, chans, dict(zip(names, unit_row)), sensor, delays, hp, inom)


def write_test(
    path: str | Path,
    preset: Preset,
    time: np.ndarray,
    channels: dict[str, np.ndarray],
    file_units: dict[str, str],
    meta: dict[str, str],
    fmt: str = "%.6g",
) -> Path:
    """Write SI arrays as a measured-data file in ``file_units`` (channel -> unit)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    names = ["time"] + [c.name for c in preset.channels if c.name in channels]
    cols = [units.from_si(np.asarray(time), "time", file_units.get("time", "s"))]
    for n in names[1:]:
        ch = preset.channel(n)
        cols.append(units.from_si(np.asarray(channels[n]), ch.quantity, file_units[n]))
    with path.open("w", encoding="utf-8") as f:
        f.write(f"# {FORMAT_KEY}: {FORMAT_VERSION}\n# preset: {preset.name}\n")
        for k, v in meta.items():
            f.write(f"# {k}: {v}\n")
        f.write(",".join(names) + "\n")
        f.write(",".join(file_units.get(n, "s") for n in names) + "\n")
        for row in zip(*cols):
            f.write(",".join(fmt % x for x in row) + "\n")
    return path
