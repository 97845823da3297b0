"""Import adapter: a DAQ export (as a test rig writes it) -> the measured-data format.

What it takes (docs/measured-data.md#importing-a-daq-export):

- a column map, source column -> channel: ``--map "Time [s]=time"`` (repeat) or a mapping
  file with one ``SOURCE = CHANNEL [UNIT]`` per line; without a map, columns named like a
  channel are taken;
- the delimiter (``,`` ``;`` tab ``|`` or blanks) and a decimal comma, detected (or given);
- units in the header cell (``p_high [bar(g)]``), in a unit row under the header, or given
  (``--unit p_high=bar(g)``); a pressure must say gauge or absolute, as in the format;
- free comment lines (``#``, ``//``, ``%``) anywhere and a free-text preamble before the header;
- NaN cells (empty, ``nan``, ``NA``, ``-``, ...) by policy: ``fail`` (default), ``drop``
  the rows, or ``interpolate`` over them (linear in time; leading and trailing rows dropped);
- repeated timestamps by policy: ``fail`` (default), keep the ``first`` or ``last`` row, or the
  ``mean`` of the rows.

Every problem of the file is reported in one pass (one DataError, one line per problem). The
change report lists what was done, and every gap longer than ``gap_samples`` samples (missing
times, interpolated NaN runs); the gaps go into the written file's ``# gaps:`` line, so the
preprocessing change report of validate and tune lists them again.
"""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import units
from .data import FORMAT_KEY, FORMAT_VERSION, DataError, Problems, read_test
from .presets import Preset, get_preset

DELIMITERS = {",": ",", ";": ";", "tab": "\t", "|": "|", "space": " "}
NAN_TOKENS = {"", "nan", "na", "n/a", "#n/a", "-", "null", "none", "inf", "-inf", "+inf"}
COMMENT_PREFIXES = ("#", "//", "%")
# units as DAQ software writes them -> the format's units
UNIT_ALIASES = {"U/min": "rpm", "1/s": "rad/s", "°": "deg", "sec": "s", "µm": "um", "μm": "um", "msec": "ms"}
_HEADER_UNIT = re.compile(r"^(?P<name>.*?)\s*\[(?P<unit>[^\[\]]*)\]\s*$")


@dataclass
class ImportReport:
    """What the import did, for the terminal and the written file."""

    source: Path
    encoding: str = "utf-8"
    delimiter: str = ","
    decimal: str = "."
    preamble: int = 0  # free-text lines before the header, skipped
    comments: int = 0  # comment lines skipped
    rows: int = 0  # data rows read
    mapped: list[tuple[str, str, str]] = field(default_factory=list)  # (source column, channel, unit)
    ignored: list[str] = field(default_factory=list)  # source columns not mapped
    nan_cells: dict[str, int] = field(default_factory=dict)  # channel -> NaN cells found
    dropped: int = 0  # rows dropped (NaN policy)
    interpolated: dict[str, int] = field(default_factory=dict)  # channel -> cells interpolated
    duplicates: int = 0  # rows merged into another with the same time
    gaps: list[str] = field(default_factory=list)  # gaps longer than gap_samples
    rows_written: int = 0

    def table(self) -> str:
        delim = {"\t": "tab", " ": "blanks"}.get(self.delimiter, self.delimiter)
        lines = [
            f"import of {self.source}: encoding {self.encoding}, delimiter '{delim}', decimal '{self.decimal}'",
            f"  {self.preamble} preamble line(s) before the header and {self.comments} comment line(s) skipped; "
            f"{self.rows} data rows read, {self.rows_written} written",
        ]
        for src, ch, u in self.mapped:
            lines.append(f"  column '{src}' -> channel '{ch}' [{u}]")
        if self.ignored:
            lines.append(f"  columns not mapped (ignored): {', '.join(self.ignored)}")
        for ch, n in self.nan_cells.items():
            lines.append(f"  {ch}: {n} NaN cell(s)")
        if self.dropped:
            lines.append(f"  {self.dropped} row(s) dropped (NaN policy)")
        for ch, n in self.interpolated.items():
            lines.append(f"  {ch}: {n} cell(s) interpolated (NaN policy)")
        if self.duplicates:
            lines.append(f"  {self.duplicates} row(s) with a repeated time merged (duplicates policy)")
        lines.append(
            "  gaps: " + ("; ".join(self.gaps) if self.gaps else "none longer than the limit"),
        )
        return "\n".join(lines)


def parse_map(items: list[str], map_file: Path | None) -> tuple[dict[str, str], dict[str, str]]:
    """(source column -> channel, channel -> unit) from --map items and a mapping file."""
    pairs: list[tuple[str, str, int | None]] = [(it, "--map", None) for it in items]
    if map_file is not None:
        if not map_file.is_file():
            raise DataError(f"{map_file}: mapping file does not exist")
        for k, line in enumerate(map_file.read_text(encoding="utf-8-sig").splitlines(), 1):
            if line.strip() and not line.lstrip().startswith("#"):
                pairs.append((line, str(map_file), k))
    cmap: dict[str, str] = {}
    cunit: dict[str, str] = {}
    for text, where, line in pairs:
        place = f"{where}: line {line}" if line else f"{where} '{text}'"
        if "=" not in text:
            raise DataError(f"{place}: not SOURCE=CHANNEL (e.g. 'Time [s]=time' or 'P_ctrl = p_control bar(g)')")
        src, rhs = (x.strip() for x in text.rsplit("=", 1))
        parts = rhs.split()
        if not src or not parts or len(parts) > 2:
            raise DataError(f"{place}: not SOURCE=CHANNEL [UNIT]")
        if src in cmap:
            raise DataError(f"{place}: column '{src}' is mapped twice")
        cmap[src] = parts[0]
        if len(parts) == 2:
            cunit[parts[0]] = parts[1]
    return cmap, cunit


def _is_comment(line: str) -> bool:
    s = line.lstrip()
    return s.startswith(COMMENT_PREFIXES)


def _split(line: str, delim: str) -> list[str]:
    if delim == " ":
        return line.split()
    import csv

    return [c.strip() for c in next(csv.reader([line], delimiter=delim))]


def detect_delimiter(lines: list[str]) -> str:
    """The delimiter that splits most lines into the same number (>= 2) of fields."""
    best, best_score = " ", -1
    for d in (";", "\t", ",", "|", " "):
        counts = [len(_split(x, d)) for x in lines]
        if not counts:
            continue
        vals, freq = np.unique(counts, return_counts=True)
        k = int(np.argmax(freq))
        if vals[k] >= 2 and freq[k] > best_score:
            best, best_score = d, int(freq[k])
    return best


def time_gaps(t: np.ndarray, gap_samples: int, step: float | None = None) -> list[tuple[int, str]]:
    """(index before the gap, description) of every gap in ``t`` [s] longer than ``gap_samples``
    samples of the median step (or ``step``)."""
    if len(t) < 3:
        return []
    dt = np.diff(t)
    med = float(np.median(dt)) if step is None else step
    if not med > 0:
        return []
    missing = np.rint(dt / med).astype(int) - 1
    return [
        (int(k), f"time {t[k]:.6g} .. {t[k + 1]:.6g} s ({missing[k]} samples missing)")
        for k in np.flatnonzero(missing > gap_samples)
    ]


def _number(cell: str, decimal: str) -> float | None:
    """float of a cell, NaN for a NaN token, None when it is no number."""
    c = cell.strip().strip('"')
    if c.lower() in NAN_TOKENS:
        return math.nan
    if decimal == ",":
        c = c.replace(",", ".")
    try:
        return float(c)
    except ValueError:
        return None


def import_daq(
    path: str | Path,
    preset: str | Preset,
    out: str | Path,
    column_map: dict[str, str] | None = None,
    channel_units: dict[str, str] | None = None,
    delimiter: str = "auto",
    decimal: str = "auto",
    nan: str = "fail",
    duplicates: str = "fail",
    gap_samples: int = 10,
    meta: dict[str, str] | None = None,
) -> ImportReport:
    """Read a DAQ export, check it, write it as a measured-data file ``out``; returns the report.

    Raises DataError with every problem of the file (and then writes nothing)."""
    path = Path(path)
    pre = preset if isinstance(preset, Preset) else get_preset(preset)
    column_map = dict(column_map or {})
    channel_units = dict(channel_units or {})
    if nan not in ("fail", "drop", "interpolate"):
        raise ValueError(f"NaN policy '{nan}' unknown; choose fail, drop, interpolate")
    if duplicates not in ("fail", "first", "last", "mean"):
        raise ValueError(f"duplicates policy '{duplicates}' unknown; choose fail, first, last, mean")
    if not path.is_file():
        raise DataError(f"{path}: file does not exist")
    rep = ImportReport(path)
    raw = path.read_bytes()
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        text, rep.encoding = raw.decode("cp1252", errors="replace"), "cp1252 (not UTF-8)"
    pb = Problems(path)
    allowed = ["time"] + [c.name for c in pre.channels]
    for ch in list(column_map.values()) + list(channel_units):
        if ch not in allowed:
            close = difflib.get_close_matches(ch, allowed, n=1)
            pb.add(
                None,
                f"channel '{ch}' (in the column map or --unit) is not a channel of preset '{pre.name}'"
                + (f" (did you mean '{close[0]}'?)" if close else "")
                + f"; channels: {', '.join(allowed)}",
            )
    pb.check()
    all_lines = text.splitlines()
    body = [(k + 1, x) for k, x in enumerate(all_lines) if x.strip() and not _is_comment(x)]
    rep.comments = sum(1 for x in all_lines if x.strip() and _is_comment(x))
    if not body:
        raise DataError(f"{path}: no header and no data (only comment or blank lines)")
    delim = DELIMITERS.get(delimiter) if delimiter != "auto" else detect_delimiter([x for _, x in body[-200:]])
    if delim is None:
        raise ValueError(f"delimiter '{delimiter}' unknown; choose auto, {', '.join(DELIMITERS)}")
    rep.delimiter = delim
    width = int(np.bincount([len(_split(x, delim)) for _, x in body[-200:]]).argmax())
    # header: the first line of the data's width that names the mapped columns (or any channel)
    header_at = None
    for idx, (_, x) in enumerate(body):
        cells = _split(x, delim)
        if len(cells) != width:
            continue
        names = [_HEADER_UNIT.match(c).group("name") if _HEADER_UNIT.match(c) else c for c in cells]
        wanted = set(column_map) if column_map else set(allowed)
        if any(c in wanted or n in wanted for c, n in zip(cells, names)) or all(_number(c, ".") is None for c in cells):
            header_at = idx
            break
    if header_at is None:
        raise DataError(
            f"{path}: no header row found (a row of {width} column names"
            + (f" with {', '.join(repr(c) for c in column_map)}" if column_map else "")
            + ")"
        )
    rep.preamble = header_at
    h_line, h_text = body[header_at]
    cells = _split(h_text, delim)
    hname, hunit = [], []
    for c in cells:
        m = _HEADER_UNIT.match(c)
        hname.append(m.group("name").strip() if m else c)
        hunit.append(m.group("unit").strip() if m else None)
    # which column feeds which channel
    cols: dict[str, int] = {}
    if column_map:
        for src, ch in column_map.items():
            k = next((i for i, c in enumerate(cells) if c == src), None)
            k = k if k is not None else next((i for i, n in enumerate(hname) if n == src), None)
            k = k if k is not None else next((i for i, n in enumerate(hname) if n.lower() == src.lower()), None)
            if k is None:
                close = difflib.get_close_matches(src, cells + hname, n=1)
                pb.add(
                    h_line,
                    f"mapped column '{src}' is not in the header"
                    + (f" (did you mean '{close[0]}'?)" if close else "")
                    + f"; the header has {', '.join(repr(c) for c in cells)}",
                )
            elif ch in cols:
                pb.add(h_line, f"channel '{ch}' is fed by two columns ('{cells[cols[ch]]}' and '{cells[k]}')")
            else:
                cols[ch] = k
    else:
        for k, n in enumerate(hname):
            if n in allowed and n not in cols:
                cols[n] = k
    missing = [n for n in ["time"] + pre.required if n not in cols]
    if missing:
        pb.add(
            h_line,
            f"no column for channel(s) {', '.join(missing)} (preset '{pre.name}' needs "
            f"{', '.join(['time'] + pre.required)}); map them with --map 'SOURCE=CHANNEL'",
        )
    rep.ignored = [cells[k] for k in range(len(cells)) if k not in cols.values()]
    rows = body[header_at + 1 :]
    # a unit row: the mapped cells of the next line are no numbers
    unit_row: list[str] | None = None
    if rows and cols:
        nxt = _split(rows[0][1], delim)
        if len(nxt) == width and all(_number(nxt[k], ",") is None for k in cols.values()):
            unit_row = nxt
            rows = rows[1:]
    # decimal comma
    dec = decimal
    if dec == "auto":
        dec = "."
        if delim != ",":
            sample = [c for _, x in rows[:200] for c in _split(x, delim)]
            if any(re.fullmatch(r"[-+]?\d*,\d+([eE][-+]?\d+)?", c) for c in sample):
                dec = ","
    elif dec not in (".", ","):
        raise ValueError(f"decimal '{decimal}' unknown; choose auto, '.', ','")
    if dec == "," and delim == ",":
        pb.add(None, "decimal comma with ',' as the delimiter cannot be read; give --delimiter ';' or tab")
    rep.decimal = dec
    # units
    unit_of: dict[str, str] = {}
    for ch, k in cols.items():
        q = "time" if ch == "time" else pre.channel(ch).quantity
        u = channel_units.get(ch) or hunit[k] or (unit_row[k].strip().strip("[]") if unit_row else None)
        if not u:
            pb.add(
                h_line,
                f"column '{cells[k]}' (channel '{ch}'): no unit; write it in the header cell "
                f"('{hname[k]} [{units.allowed_units(q)[0]}]'), in a unit row, or give --unit {ch}=UNIT "
                f"(allowed: {', '.join(units.allowed_units(q))})",
            )
            continue
        u = UNIT_ALIASES.get(u, u)
        why = units.unit_problem(u, q)
        if why:
            fix = f"{u}(g)" if q == "pressure" and u in units.UNQUALIFIED_PRESSURE else "UNIT"
            pb.add(h_line, f"column '{cells[k]}' (channel '{ch}'): {why}; fix: --unit {ch}={fix}")
            continue
        unit_of[ch] = u
    rep.mapped = [(cells[k], ch, unit_of.get(ch, "?")) for ch, k in cols.items()]
    # data
    names = list(cols)
    data, lines = [], []
    for ln, x in rows:
        cs = _split(x, delim)
        if len(cs) != width:
            pb.cells(0, "width", ln, f"{len(cs)} fields, the header has {width}")
            continue
        vals = []
        for ch in names:
            v = _number(cs[cols[ch]], dec)
            if v is None:
                pb.cells(
                    cols[ch] + 1,
                    "number",
                    ln,
                    f"column '{cells[cols[ch]]}' (channel '{ch}'): '{cs[cols[ch]]}' is not a number"
                    + (" (decimal comma? give --decimal ,)" if re.fullmatch(r"[-+]?\d+,\d+", cs[cols[ch]]) else ""),
                )
                v = math.nan
            vals.append(v)
        data.append(vals)
        lines.append(ln)
    rep.rows = len(data)
    if len(data) < 3:
        pb.add(None, f"{len(data)} data rows; at least 3 are needed")
    pb.check()
    arr = np.array(data, float)
    ln_arr = np.array(lines)
    it = names.index("time")
    # NaN
    bad_time = np.flatnonzero(np.isnan(arr[:, it]))
    for k in bad_time:
        if nan != "drop":
            pb.cells(it + 1, "nan-time", int(ln_arr[k]), f"column '{cells[cols['time']]}' (time): no time value")
    for j, ch in enumerate(names):
        if ch == "time":
            continue
        n = int(np.isnan(arr[:, j]).sum())
        if n:
            rep.nan_cells[ch] = n
            if nan == "fail":
                for k in np.flatnonzero(np.isnan(arr[:, j])):
                    pb.cells(
                        cols[ch] + 1,
                        "nan",
                        int(ln_arr[k]),
                        f"column '{cells[cols[ch]]}' (channel '{ch}'): NaN (empty or no value); "
                        f"--nan drop or --nan interpolate handle it",
                    )
    pb.check()
    if nan == "drop":
        keep = ~np.isnan(arr).any(axis=1)
        rep.dropped = int((~keep).sum())
        arr, ln_arr = arr[keep], ln_arr[keep]
    t = units.to_si(arr[:, it], "time", unit_of["time"])
    # order and duplicates
    dt = np.diff(t)
    for k in np.flatnonzero(dt < 0) + 1:
        pb.cells(
            it + 1,
            "order",
            int(ln_arr[k]),
            f"column '{cells[cols['time']]}' (time): time {arr[k, it]:g} is earlier than {arr[k - 1, it]:g} "
            f"on line {ln_arr[k - 1]}; rows must be sorted by time",
        )
    rep_t = np.flatnonzero(dt == 0) + 1
    if duplicates == "fail":
        for k in rep_t:
            pb.cells(
                it + 1,
                "dup",
                int(ln_arr[k]),
                f"column '{cells[cols['time']]}' (time): time {arr[k, it]:g} repeats line {ln_arr[k - 1]}; "
                f"--duplicates first|last|mean merges such rows",
            )
    pb.check()
    if rep_t.size:
        groups = np.split(np.arange(len(t)), np.flatnonzero(np.diff(t) != 0) + 1)
        merged = []
        for g in groups:
            if duplicates == "first":
                merged.append(arr[g[0]])
            elif duplicates == "last":
                merged.append(arr[g[-1]])
            else:
                with np.errstate(invalid="ignore"):
                    merged.append(np.nanmean(arr[g], axis=0) if len(g) > 1 else arr[g[0]])
        rep.duplicates = len(t) - len(groups)
        ln_arr = np.array([ln_arr[g[0]] for g in groups])
        arr = np.array(merged)
        t = units.to_si(arr[:, it], "time", unit_of["time"])
    # time gaps
    if len(t) > 2:
        med = float(np.median(np.diff(t)))
        rep.gaps += [f"{g} (after line {ln_arr[k]})" for k, g in time_gaps(t, gap_samples, med)]
    # interpolation of NaN runs
    if nan == "interpolate":
        ok_all = np.ones(len(t), bool)
        for j, ch in enumerate(names):
            if ch == "time":
                continue
            bad = np.isnan(arr[:, j])
            if not bad.any():
                continue
            good = np.flatnonzero(~bad)
            if good.size < 2:
                pb.add(None, f"channel '{ch}': fewer than 2 values, nothing to interpolate from")
                continue
            inner = bad.copy()
            inner[: good[0]] = False
            inner[good[-1] + 1 :] = False
            ok_all[: good[0]] = False
            ok_all[good[-1] + 1 :] = False
            arr[inner, j] = np.interp(t[inner], t[good], arr[good, j])
            if inner.any():
                rep.interpolated[ch] = int(inner.sum())
            starts = np.flatnonzero(np.diff(np.concatenate([[0], inner.astype(int), [0]])) == 1)
            ends = np.flatnonzero(np.diff(np.concatenate([[0], inner.astype(int), [0]])) == -1)
            for a, b in zip(starts, ends):
                if b - a > gap_samples:
                    rep.gaps.append(
                        f"{ch} {t[a]:.6g} .. {t[b - 1]:.6g} s ({b - a} samples interpolated, lines {ln_arr[a]}-"
                        f"{ln_arr[b - 1]})"
                    )
        pb.check()
        rep.dropped += int((~ok_all).sum())
        arr, t = arr[ok_all], t[ok_all]
    rep.rows_written = len(t)
    # write
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    md = {"test": f"{path.name} (imported)", "source": f"import_daq from {path.name}"}
    md.update(meta or {})
    if rep.gaps:
        md["gaps"] = "; ".join(rep.gaps)
    with out.open("w", encoding="utf-8") as f:
        f.write(f"# {FORMAT_KEY}: {FORMAT_VERSION}\n# preset: {pre.name}\n")
        for k, v in md.items():
            f.write(f"# {k}: {v}\n")
        f.write(",".join(names) + "\n")
        f.write(",".join(unit_of[n] for n in names) + "\n")
        for row in arr:
            f.write(",".join(f"{v:.10g}" for v in row) + "\n")
    try:
        read_test(out)
    except DataError as e:
        out.unlink()
        raise DataError(f"{path}: imported, but the result does not pass the measured-data checks:\n{e}") from None
    return rep
