"""Import a DAQ export (a test rig's CSV or text file) into the measured-data format.

Maps source columns to the preset's channels, detects the delimiter (',' ';' tab '|' blanks)
and a decimal comma, reads units from the header cells ('p_high [bar(g)]') or a unit row,
skips comment lines (#, //, %) and a free-text preamble, handles NaN cells and repeated
timestamps by the policies given, and reports every problem of the file in one pass. The
change report lists what was done and every gap longer than --gap-samples samples; the gaps
are written into the output file, so validate and tune report them again. Format of the
output: docs/measured-data.md.

Examples:
  import_daq rig_export.txt --preset pvplus --out test1.csv \\
      --map "Time [s]=time" --map "n_shaft=shaft_speed" --map "P_ctrl=p_control" \\
      --map "P_HD=p_high" --map "LVDT_1=lvdt" --nan interpolate
  import_daq rig_export.txt --preset pvplus --map-file rig3.map --out test1.csv

A mapping file has one 'SOURCE = CHANNEL [UNIT]' per line ('#' starts a comment):
  Time [s]  = time
  P_ctrl    = p_control bar(g)
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .validation.cli import run_main
from .validation.daq import DELIMITERS, import_daq, parse_map
from .validation.presets import PRESETS


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="import_daq", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("source", type=Path, help="the DAQ export (CSV or text)")
    ap.add_argument("--preset", required=True, choices=list(PRESETS), help="validation setup the test belongs to")
    ap.add_argument("--out", type=Path, required=True, help="measured-data file to write")
    ap.add_argument(
        "--map",
        action="append",
        default=[],
        metavar="SOURCE=CHANNEL",
        help="source column (header cell, with or without its [unit]) -> channel (repeat); without any map, "
        "columns named like a channel are taken",
    )
    ap.add_argument("--map-file", type=Path, default=None, help="mapping file: 'SOURCE = CHANNEL [UNIT]' per line")
    ap.add_argument(
        "--unit",
        action="append",
        default=[],
        metavar="CHANNEL=UNIT",
        help="unit of a channel, over the header's (repeat), e.g. p_high=bar(g); a pressure must say (g) or (a)",
    )
    ap.add_argument(
        "--delimiter",
        default="auto",
        choices=["auto", *DELIMITERS],
        help="field delimiter (default: detected)",
    )
    ap.add_argument("--decimal", default="auto", choices=["auto", ".", ","], help="decimal mark (default: detected)")
    ap.add_argument(
        "--nan",
        default="fail",
        choices=["fail", "drop", "interpolate"],
        help="NaN cells: fail (default: report every one), drop the rows, or interpolate linearly in time "
        "(rows at the start or end without a value are dropped)",
    )
    ap.add_argument(
        "--duplicates",
        default="fail",
        choices=["fail", "first", "last", "mean"],
        help="rows with a repeated time: fail (default), keep the first or last, or their mean",
    )
    ap.add_argument(
        "--gap-samples",
        type=int,
        default=10,
        help="report gaps (missing times, interpolated NaN runs) longer than this many samples (default 10)",
    )
    ap.add_argument(
        "--meta",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="metadata line for the output, e.g. sensor.lvdt.gain=1.02 or test='PVplus 360 test 1' (repeat)",
    )
    a = ap.parse_args(argv)
    cmap, cunit = parse_map(a.map, a.map_file)
    for it in a.unit:
        if "=" not in it:
            raise SystemExit(f"error: --unit '{it}' is not CHANNEL=UNIT")
        k, v = it.split("=", 1)
        cunit[k.strip()] = v.strip()
    meta = {}
    for it in a.meta:
        if "=" not in it:
            raise SystemExit(f"error: --meta '{it}' is not KEY=VALUE")
        k, v = it.split("=", 1)
        meta[k.strip()] = v.strip()
    rep = import_daq(
        a.source,
        a.preset,
        a.out,
        column_map=cmap,
        channel_units=cunit,
        delimiter=a.delimiter,
        decimal=a.decimal,
        nan=a.nan,
        duplicates=a.duplicates,
        gap_samples=a.gap_samples,
        meta=meta,
    )
    print(rep.table())
    print(f"wrote {a.out}")
    return 0


def cli() -> None:
    """Console entry point: main() with one-line errors (exit 1), no traceback."""
    run_main(main)


if __name__ == "__main__":
    cli()
