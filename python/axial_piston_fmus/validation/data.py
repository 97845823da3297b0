"""The measured-data format and its parser (see docs/measured-data.md).

A test is one CSV file (comma separated, UTF-8, '.' as decimal point):

    # axial-piston-measured-data: 1
    # preset: pvplus
    # test: PVplus 360 test 1
    # sensor.lvdt.delay: 2 ms
    # delay.p_control: 1 ms
    time,shaft_speed,p_control,p_high,lvdt
    s,rpm,bar(g),bar(g),mm
    0.0000,1500,48.1,200.3,0.02
    ...

Metadata lines ``# key: value`` come first, then the channel-name row, the
unit row and the data rows. Every mistake raises ``DataError`` naming the
file, the line (and column and channel where there is one) and what is
allowed.
"""

from __future__ import annotations

import csv
import difflib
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
    "gaps",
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


class Problems:
    """Every problem of one file, collected so that one run reports them all.

    ``add`` records a problem; ``cells`` groups the same problem of one column
    over many lines into one message (first line, then the other lines); ``check``
    raises one DataError with all of them (no-op when there are none)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.items: list[tuple[int, str]] = []  # (line or 0, message with the place)
        self._cells: dict[tuple[int, str], list[tuple[int, str]]] = {}

    def add(self, line: int | None, msg: str) -> None:
        where = f"{self.path}" + (f": line {line}" if line is not None else "")
        self.items.append((line or 0, f"{where}: {msg}"))

    def cells(self, col: int, kind: str, line: int, msg: str) -> None:
        self._cells.setdefault((col, kind), []).append((line, msg))

    def _flush(self) -> None:
        for hits in self._cells.values():
            line, msg = hits[0]
            if len(hits) > 1:
                more = [str(h[0]) for h in hits[1:11]]
                rest = len(hits) - 1 - len(more)
                msg += f" (the same on line{'s' if len(hits) > 2 else ''} {', '.join(more)}" + (
                    f" and {rest} more lines)" if rest else ")"
                )
            self.add(line, msg)
        self._cells.clear()

    def __len__(self) -> int:
        return len(self.items) + len(self._cells)

    def check(self) -> None:
        self._flush()
        if not self.items:
            return
        items = [m for _, m in sorted(self.items, key=lambda it: it[0])]
        if len(items) == 1:
            raise DataError(items[0])
        raise DataError(f"{self.path}: {len(items)} problems, all listed:\n" + "\n".join(items))


def _range_text(ch: Channel, unit: str) -> str:
    if ch.quantity == "command" and unit in ("A", "mA"):
        return f"{ch.plausible[0]:g} .. {ch.plausible[1]:g} x nominal_current"
    lo, hi = (units.from_si(v, ch.quantity, unit) for v in ch.plausible)
    return f"{lo:g} .. {hi:g} {unit}"


def _reference(unit: str) -> str:
    return unit[unit.index("(") :] if "(" in unit else ""


def plausible_units(raw: np.ndarray, ch: Channel, unit: str) -> list[str]:
    """Other units of the channel's quantity in which every value of ``raw`` would be plausible
    (same gauge/absolute reference for a pressure): what the magnitude suggests."""
    out = []
    for u in units.allowed_units(ch.quantity):
        if u == unit or (ch.quantity == "pressure" and _reference(u) != _reference(unit)):
            continue
        if ch.quantity == "command" and (u in ("A", "mA")) != (unit in ("A", "mA")):
            continue
        si = units.to_si(raw, ch.quantity, u)
        lo = max(ch.plausible[0], 0.5e5) if ch.quantity == "pressure" else ch.plausible[0]
        if np.all(si <= ch.plausible[1]) and np.all(si >= ch.plausible[0]) and np.max(si) >= lo:
            out.append(u)
    if ch.quantity == "pressure":  # most plausible first: a maximum nearest 100 bar
        out.sort(key=lambda u: abs(math.log10(max(float(np.max(units.to_si(raw, "pressure", u))), 1.0) / 1e7)))
    return out


def plausibility(raw: np.ndarray, si: np.ndarray, ch: Channel, unit: str) -> tuple[int, str] | None:
    """The first implausible value of a channel: (row index, message), or None."""
    lo, hi = ch.plausible
    if ch.quantity == "pressure":
        neg = np.flatnonzero(si < 0)
        if neg.size:
            k = int(neg[0])
            hint = (
                f"a gauge reading written as absolute? then write '{unit.replace('(a)', '(g)')}'"
                if unit.endswith("(a)")
                else "a gauge pressure cannot fall below -1.013 bar(g) either: a sensor offset or a wrong unit?"
            )
            return k, (
                f"{raw[k]:g} {unit} is {si[k] / 1e5:.4g} bar absolute, below 0 bar absolute "
                f"({ch.description}): impossible; {hint}"
                + (f" ({len(neg)} values below 0 bar absolute)" if len(neg) > 1 else "")
            )
    out = np.flatnonzero((si < lo) | (si > hi))
    if not out.size:
        return None
    k = int(out[0])
    alt = plausible_units(raw, ch, unit)
    sugg = f"; the magnitude suggests {' or '.join(repr(u) for u in alt)}" if alt else ""
    return k, (
        f"{raw[k]:g} {unit} is outside the plausible range {_range_text(ch, unit)} ({ch.description}); "
        f"is the unit right?{sugg} (allowed units: {', '.join(units.allowed_units(ch.quantity))})"
    )


def _fixed_unit_row(names: list[str], unit_row: list[str], quantity: dict[str, str | None]) -> str:
    fixed = [
        f"{u}(g)" if quantity.get(n) == "pressure" and u in units.UNQUALIFIED_PRESSURE else u
        for n, u in zip(names, unit_row)
    ]
    return ",".join(fixed)


def read_test(path: str | Path, preset: str | Preset | None = None, allow_nan: bool = False) -> MeasuredTest:
    """Parse and check one measured-data file; returns SI arrays with channel delays removed.

    ``preset`` overrides the file's ``# preset:`` line. ``allow_nan`` is
    never set by the tools (kept for a user's own scripts: NaNs are then
    interpolated over, and reported). Every problem of the file is found in
    one pass and raised together as one DataError (one line per problem).
    """
    path = Path(path)
    if not path.is_file():
        raise DataError(f"{path}: file does not exist")
    text = path.read_text(encoding="utf-8-sig", errors="strict").splitlines()
    pb = Problems(path)
    meta: dict[str, str] = {}
    meta_line: dict[str, int] = {}
    i = 0
    while i < len(text) and (text[i].startswith("#") or not text[i].strip()):
        s = text[i].lstrip("#").strip()
        if s:
            if ":" not in s:
                pb.add(i + 1, f"metadata line '{text[i]}' is not '# key: value'")
            else:
                k, v = s.split(":", 1)
                k = k.strip()
                if k in meta:
                    pb.add(i + 1, f"metadata key '{k}' repeats line {meta_line[k]}")
                else:
                    meta[k] = v.strip()
                    meta_line[k] = i + 1
        i += 1
    if FORMAT_KEY not in meta:
        pb.add(1, f"first lines must carry '# {FORMAT_KEY}: {FORMAT_VERSION}' (the format marker)")
    elif meta[FORMAT_KEY] != FORMAT_VERSION:
        pb.add(
            meta_line[FORMAT_KEY],
            f"format version '{meta[FORMAT_KEY]}' unknown; this reader reads version {FORMAT_VERSION}",
        )
    pre: Preset | None = None
    if preset is None:
        if "preset" not in meta:
            pb.add(None, "no '# preset:' line and no preset given; presets: pvplus, c24_d1fb")
        else:
            try:
                pre = get_preset(meta["preset"])
            except KeyError as e:
                pb.add(meta_line["preset"], str(e.args[0]))
    else:
        pre = preset if isinstance(preset, Preset) else get_preset(preset)
    if i >= len(text):
        pb.add(i, "no channel-name row after the metadata")
    elif i + 1 >= len(text):
        pb.add(i + 2, "no unit row after the channel-name row")
    if pre is None or i + 1 >= len(text):
        pb.check()
        raise AssertionError("unreachable")  # pragma: no cover
    name_line = i + 1
    names = [n.strip() for n in next(csv.reader([text[i]]))]
    unit_line = name_line + 1
    unit_row = [u.strip() for u in next(csv.reader([text[i + 1]]))]
    allowed_names = ["time"] + [c.name for c in pre.channels]
    quantity: dict[str, str | None] = {}
    for col, n in enumerate(names, 1):
        if not n:
            pb.add(name_line, f"column {col} has no channel name")
        elif n not in allowed_names:
            close = difflib.get_close_matches(n, allowed_names, n=1)
            pb.add(
                name_line,
                f"column {col}: channel '{n}' is not a channel of preset '{pre.name}' "
                + (f"(did you mean '{close[0]}'?) " if close else "")
                + f"(channels: {', '.join(allowed_names)})",
            )
        elif names.index(n) != col - 1:
            pb.add(name_line, f"column {col}: channel '{n}' repeats column {names.index(n) + 1}")
        else:
            quantity[n] = "time" if n == "time" else pre.channel(n).quantity
    if "time" not in names:
        pb.add(name_line, "no 'time' column (the time column must be named 'time')")
    for n in pre.required:
        if n not in names:
            pb.add(
                name_line,
                f"channel '{n}' missing ({pre.channel(n).description}); preset "
                f"'{pre.name}' needs {', '.join(['time'] + pre.required)} "
                f"(the file has {', '.join(names)})",
            )
    if len(unit_row) != len(names):
        pb.add(unit_line, f"unit row has {len(unit_row)} entries, the channel-name row {len(names)}")
        pb.check()
    good_unit: dict[int, bool] = {}
    unqualified = False
    for col, (n, u) in enumerate(zip(names, unit_row), 1):
        q = quantity.get(n) if names.index(n) == col - 1 else None
        if q is None:
            good_unit[col - 1] = False
            continue
        why = units.unit_problem(u, q)
        good_unit[col - 1] = why is None
        if why is not None:
            unqualified |= q == "pressure" and u in units.UNQUALIFIED_PRESSURE
            pb.add(unit_line, f"column {col} (channel '{n}'): {why}")
    if unqualified:
        pb.add(
            unit_line,
            f"the fix for a gauge reading: write the unit row as '{_fixed_unit_row(names, unit_row, quantity)}'",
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
            pb.cells(
                0,
                "count",
                j + 1,
                f"{len(cells)} values, the header has {len(names)} columns ({', '.join(names)})",
            )
            continue
        vals = []
        for col, c in enumerate(cells, 1):
            try:
                x = float(c)
            except ValueError:
                pb.cells(
                    col, "number", j + 1, f"column {col} (channel '{names[col - 1]}'): '{c.strip()}' is not a number"
                )
                x = math.nan
            else:
                if not math.isfinite(x) and not (allow_nan and math.isnan(x) and col > 1):
                    pb.cells(
                        col,
                        "finite",
                        j + 1,
                        f"column {col} (channel '{names[col - 1]}'): {c.strip()} - every value "
                        f"must be a finite number (cut or fill gaps before, or import the file with "
                        f"import_daq --nan drop|interpolate)",
                    )
            vals.append(x)
        rows.append(vals)
        lines.append(j + 1)
    if len(rows) < 3:
        pb.add(None, f"{len(rows)} data rows; at least 3 are needed")
        pb.check()
    data = np.array(rows)
    if "time" not in quantity or not good_unit[names.index("time")]:
        pb.check()
    t_col = names.index("time")
    t = units.to_si(data[:, t_col], "time", unit_row[t_col])
    dt = np.diff(t)
    for k in np.flatnonzero(dt <= 0) + 1:
        if dt[k - 1] == 0:
            pb.cells(
                t_col + 1,
                "repeat",
                lines[k],
                f"column {t_col + 1} (time): time {data[k, t_col]:g} {unit_row[t_col]} "
                f"repeats the time of line {lines[k - 1]}; times must increase strictly "
                f"(import_daq --duplicates merges repeated times)",
            )
        elif np.isfinite(dt[k - 1]):
            pb.cells(
                t_col + 1,
                "order",
                lines[k],
                f"column {t_col + 1} (time): time {data[k, t_col]:g} {unit_row[t_col]} is "
                f"earlier than {data[k - 1, t_col]:g} {unit_row[t_col]} on line {lines[k - 1]}; "
                f"rows must be sorted by time, times increasing strictly",
            )
    chans: dict[str, np.ndarray] = {}
    inom = None
    if "nominal_current" in meta:
        try:
            inom = units.parse_quantity_value(meta["nominal_current"], "current")
        except ValueError as e:
            pb.add(meta_line["nominal_current"], f"nominal_current: {e}")
        else:
            if not inom > 0:
                pb.add(meta_line["nominal_current"], "nominal_current must be > 0")
                inom = None
    for col, n in enumerate(names):
        if n == "time" or n not in quantity or not good_unit[col] or names.index(n) != col:
            continue
        x = data[:, col]
        if allow_nan and np.isnan(x).any():
            ok = ~np.isnan(x)
            x = np.interp(t, t[ok], x[ok])
        ch = pre.channel(n)
        si = units.to_si(x, ch.quantity, unit_row[col])
        if ch.quantity == "command" and unit_row[col] in ("A", "mA"):
            if "nominal_current" not in meta:
                pb.add(
                    unit_line,
                    f"column {col + 1} (channel '{n}') is a current in {unit_row[col]}: "
                    f"the file needs '# nominal_current: VALUE A' to normalise it",
                )
                continue
            if inom is None:
                continue
            si = si / inom
        fin = np.isfinite(x)
        bad = plausibility(x[fin], si[fin], ch, unit_row[col])
        if bad is not None:
            k = int(np.flatnonzero(fin)[bad[0]])
            pb.add(lines[k], f"column {col + 1} (channel '{n}'): {bad[1]}")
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
                close = difflib.get_close_matches(parts[-1], list(SENSOR_FIELDS), n=1)
                pb.add(
                    ln,
                    f"metadata key '{k}': expected sensor.{pre.target}.FIELD with FIELD one of "
                    f"{', '.join(SENSOR_FIELDS)}"
                    + (f" (did you mean 'sensor.{pre.target}.{close[0]}'?)" if close else ""),
                )
                continue
            q = SENSOR_FIELDS[parts[2]]
            try:
                if q is None:
                    val = float(v)
                elif q == "target":
                    val = units.parse_quantity_value(v, pre.channel(pre.target).quantity)
                else:
                    val = units.parse_quantity_value(v, "time")
            except ValueError as e:
                pb.add(ln, f"metadata '{k}': {e}")
                continue
            sensor_kw[parts[2]] = val
        elif k.startswith("delay."):
            ch = k[len("delay.") :]
            if ch not in names[1:] and ch not in chans:
                pb.add(ln, f"metadata key '{k}': no channel '{ch}' in this file (channels: {', '.join(names)})")
                continue
            try:
                d = units.parse_quantity_value(v, "time")
            except ValueError as e:
                pb.add(ln, f"metadata '{k}': {e}")
                continue
            if not 0 <= d < (t[-1] - t[0]) / 2:
                pb.add(ln, f"metadata '{k}': delay {v} must be >= 0 and shorter than half the test")
            elif ch == pre.target:
                pb.add(
                    ln,
                    f"metadata '{k}': the target's delay is part of its sensor; write "
                    f"'sensor.{pre.target}.delay' instead",
                )
            else:
                delays[ch] = d
        elif k not in KNOWN_KEYS:
            close = difflib.get_close_matches(k, sorted(KNOWN_KEYS), n=1)
            pb.add(
                ln,
                f"unknown metadata key '{k}'; "
                + (f"did you mean '{close[0]}'? " if close else "")
                + f"keys: {', '.join(sorted(KNOWN_KEYS))}, "
                f"sensor.{pre.target}.{{{','.join(SENSOR_FIELDS)}}}, delay.CHANNEL",
            )
    try:
        sensor = sensor.with_(**sensor_kw)
    except ValueError as e:
        pb.add(None, str(e))
    hp = meta.get("high_pressure_port", pre.high_pressure_port).strip().upper()
    if hp not in ("A", "B"):
        pb.add(meta_line.get("high_pressure_port"), f"high_pressure_port '{hp}' must be A or B")
    pb.check()
    from .sensors import align

    for ch, d in delays.items():
        chans[ch] = align(t, chans[ch], d)
    return MeasuredTest(path, pre, meta, t, chans, dict(zip(names, unit_row)), sensor, delays, hp, inom)


def check_rating(test: MeasuredTest, rated_pressure: float, fmu_name: str) -> None:
    """DataError when the control (setting-chamber) pressure exceeds the machine's rated pressure
    ``rated_pressure`` [Pa, a pressure difference: compared with the gauge pressure] - a
    gauge/absolute or unit mistake, or a file of another machine."""
    name = test.preset.step_channel
    ch = test.preset.channel(name)
    if ch.quantity != "pressure" or name not in test.channels:
        return
    pg = test.channels[name] - units.P_ATM
    over = np.flatnonzero(pg > rated_pressure)
    if over.size:
        k = int(np.argmax(pg))
        raise DataError(
            f"{test.path}: channel '{name}' ({ch.description}) reaches {pg[k] / 1e5:.4g} bar(g) at "
            f"t = {test.time[k]:.4g} s, above the rated pressure {rated_pressure / 1e5:.4g} bar of {fmu_name} "
            f"(machine.pressure_rated; {over.size} samples above it): a control pressure cannot exceed the "
            f"machine's rating - check the unit ({test.units.get(name)}) and whether the file belongs to this machine"
        )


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
