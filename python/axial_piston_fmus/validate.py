"""Simulate a machine FMU against measured tests and write a comparison report.

For each test file: parse and check it, preprocess (resample, zero-phase
low-pass, smoothing) with a change report, simulate with the inputs as fmpy
input signals, and compare the swivel angle: RMS and max error, steady-state
error, rise (10-90 %) and settling (2 %) time of each step. Writes, in --out,
per test a PNG of the inputs, one of measured vs simulated angle with the
error curve, one of the individual torques on the swivel, and one
self-contained HTML page (report.html) with everything.

Example (synthetic example data shipped with the repository):
  validate examples/pvplus_360_synthetic_test1.csv \\
      --out build/validation
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .validation import metrics
from .validation.cli import add_data_options, load, parse_sets, run_main
from .validation.report import fmu_parameters, fmu_section, html_page, metrics_table, test_section
from .validation.simulate import Evaluator, compare


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="validate", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_data_options(ap)
    ap.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="model parameter (SI) to simulate with, e.g. a tuned friction.coulomb=12.3 (repeat); same as --set",
    )
    ap.add_argument(
        "--out",
        type=Path,
        default=Path("build/validation"),
        help="folder for the PNGs and report.html (default build/validation)",
    )
    a = ap.parse_args(argv)
    params = parse_sets(a.param)
    sections = []
    for k, (s, rep) in enumerate(load(a)):
        ev = Evaluator(s)
        r = ev.simulate(params)
        ev.close()
        c = compare(s, r)
        u = s.inputs.get("chamber_A.p_measured", s.inputs.get("_command"))
        m = metrics.compute(s.time, c.angle_measured, c.angle_simulated, u=u, t_from=s.weight_start)
        fmu, guid, rows = fmu_parameters(s, params)
        print(f"== {s.test_name} ({a.tests[k]})")
        print(f"FMU {fmu}, GUID {guid}, {len(rows)} parameters (every value used: report.html)")
        print(rep.table())
        print(metrics_table(m))
        sections.append(test_section(s, c, m, rep, a.out, f"test{k + 1}"))
        sections.append(fmu_section(s, params))
    page = html_page(a.out / "report.html", "Validation report", sections)
    print(f"wrote {page} and {3 * len(sections)} PNGs in {a.out}")
    return 0


def cli() -> None:
    """Console entry point: main() with one-line errors (exit 1), no traceback."""
    run_main(main)


if __name__ == "__main__":
    cli()
