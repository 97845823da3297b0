#!/usr/bin/env python3
"""Numerical soundness of the system studies: the error of the co-simulation
at several communication steps against a fine-step reference.

For each study (studies/<name>.json) and each communication step the study
runs (a) through fmpy's SSP runner (scripts/run_ssp.py: Jacobi, every output
reaches its inputs one step later) and (b) through scripts/cosim.py (the
exchange iterated within a step). Reference: the monolithic run (every state
of the circuit in one solver, fmu-core's `reference` module through the
example `monolithic`, rtol 1e-8) for every study: mmc_load_steps,
c24_over_centre and regeneration (both machines, the accumulator, the
controllers, the flywheel and the prime mover in one solver). `--ref-step`
(default 1e-5 s) is the step of a fine co-simulation (scripts/cosim.py) used
instead for a study without one.
Reported: RMS error of the swivel angle (percent of the machine's swivel
range) and of the system pressure (percent of the pressure setting) over the
run; a run that fails (fmi2Discard, error) or whose error exceeds 10 % marks
the step unstable.

Prints a table and writes build/studies/study_errors.csv. --help explains
every option.
"""
from __future__ import annotations

import argparse
import csv
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_ssp  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "build" / "studies" / "study_errors.csv"
DEG = math.pi / 180

# per study: (swivel-angle variable, its range [rad], pressure variable or None, pressure scale [Pa])
METRICS = {
    "mmc_load_steps": ("pump.swivel_angle", 20 * DEG, "line.pressure", 200e5),
    "c24_over_centre": ("c24.swivel_angle", 80 * DEG, None, 1.0),
    "regeneration": ("motor.swivel_angle", 80 * DEG, "acc.pressure", 200e5),
}


def rms_error(t_ref: np.ndarray, y_ref: np.ndarray, t: np.ndarray, y: np.ndarray) -> float:
    """RMS of y - y_ref on the run's own grid (the reference interpolated)."""
    return float(np.sqrt(np.mean((y - np.interp(t, t_ref, y_ref)) ** 2)))


MONOLITHIC = {"mmc_load_steps", "c24_over_centre", "regeneration"}


def monolithic(name: str, dt: float = 1e-4, rtol: float = 1e-8) -> dict[str, np.ndarray]:
    """The study's monolithic reference (built by cargo if needed)."""
    import subprocess
    import tempfile
    exe = ROOT / "target" / "release" / "examples" / "monolithic"
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "ref.csv"
        args = [name, str(out), repr(dt), repr(rtol)]
        if exe.exists():
            cmd = [str(exe), *args]
        else:
            cmd = ["cargo", "run", "--release", "--quiet", "-p", "fmu-core", "--example", "monolithic", "--", *args]
        r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"monolithic reference of {name} failed: {r.stderr.strip()}")
        data = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    return {k: np.asarray(data[k]) for k in data.dtype.names}


def reference(name: str, ref_step: float) -> tuple[dict[str, np.ndarray], str]:
    if name in MONOLITHIC:
        return monolithic(name), "monolithic (one solver, rtol 1e-8)"
    return run_ssp.run_cosim(name, ref_step), f"cosim.py at {ref_step:g} s"


def errors(name: str, steps: list[float], ref_step: float) -> list[dict]:
    ang, ang_range, pv, p_scale = METRICS[name]
    ref, what = reference(name, ref_step)
    print(f"  {name}: reference {what}", flush=True)
    rows = []
    for h in steps:
        for runner in ("ssp", "cosim"):
            t0 = time.perf_counter()
            row = {"study": name, "runner": runner, "step": h}
            try:
                r = run_ssp.run(name, h) if runner == "ssp" else run_ssp.run_cosim(name, h)
                e_a = rms_error(ref["time"], ref[ang], r["time"], r[ang]) / ang_range
                e_p = rms_error(ref["time"], ref[pv], r["time"], r[pv]) / p_scale if pv else math.nan
                row.update(angle_rms_pct=100 * e_a, pressure_rms_pct=100 * e_p,
                           stable=bool(e_a < 0.1 and not (e_p >= 0.1)))
            except Exception as ex:  # a failed run marks the step unstable
                row.update(angle_rms_pct=math.nan, pressure_rms_pct=math.nan, stable=False, error=str(ex)[:120])
            row["wall_s"] = time.perf_counter() - t0
            rows.append(row)
            print(f"  {name:16s} {runner:5s} h = {h:8.1e} s: angle RMS {row['angle_rms_pct']:7.3f} % of range, "
                  f"pressure RMS {row['pressure_rms_pct']:7.3f} % of setting, "
                  f"{'stable' if row['stable'] else 'UNSTABLE'} ({row['wall_s']:.1f} s)", flush=True)
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--study", action="append", choices=sorted(METRICS),
                    help="study to evaluate; repeat (default: all)")
    ap.add_argument("--steps", default="5e-5,1e-4,2e-4,5e-4,1e-3,2e-3",
                    help="comma-separated communication steps in s (default: %(default)s)")
    ap.add_argument("--ref-step", type=float, default=1e-5, help="step of the fine co-simulation used as reference for a study without a monolithic one, in s (default: %(default)s)")
    ap.add_argument("--out", type=Path, default=OUT, help="CSV file to write (default: %(default)s)")
    a = ap.parse_args(argv)
    try:
        steps = [float(x) for x in a.steps.split(",")]
    except ValueError:
        ap.error("--steps: comma-separated numbers, e.g. 1e-4,2e-4")
    if any(h <= 0 for h in steps) or a.ref_step <= 0:
        ap.error("steps must be > 0")
    rows = []
    for name in a.study or sorted(METRICS):
        rows += errors(name, steps, a.ref_step)
        stable = [r["step"] for r in rows if r["study"] == name and r["runner"] == "ssp" and r["stable"]]
        print(f"{name}: largest stable step through the SSP runner {max(stable) if stable else 'none'} s")
    a.out.parent.mkdir(parents=True, exist_ok=True)
    keys = ["study", "runner", "step", "angle_rms_pct", "pressure_rms_pct", "stable", "wall_s", "error"]
    with a.out.open("w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in keys})
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
