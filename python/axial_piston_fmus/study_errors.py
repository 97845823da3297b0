"""Numerical soundness of the system studies: the error of the co-simulation
at several communication steps against a fine-step reference.

For each study (studies/<name>.json) and each communication step the study
runs (a) through fmpy's SSP runner (run_ssp: Jacobi, every output
reaches its inputs one step later), (b) through cosim, Jacobi (the
exchange iterated within a step) and (c) through cosim, Gauss-Seidel in
the study's recommended order (`default_experiment.gauss_seidel_order`).
fmpy's runner labels each row with the start of its step but holds the
values at its end: run_ssp relabels the rows with the end, so each run is
compared with the reference at the time its values belong to. Reference: the monolithic run (every state
of the circuit in one solver, fmu-core's `reference` module through the
example `monolithic`, rtol 1e-8) for every study: mmc_load_steps,
c24_over_centre and regeneration (both machines, the accumulator, the
controllers, the flywheel and the prime mover in one solver). `--ref-step`
(default 1e-5 s) is the step of a fine co-simulation (cosim) used
instead for a study without one.
Reported: RMS error of the swivel angle (percent of the machine's swivel
range) and of the system pressure (percent of the pressure setting) over the
run; a run that fails (fmi2Discard, error) or whose error exceeds 10 % marks
the step unstable.

Prints a table and writes build/studies/study_errors.csv and a PNG of the
errors against the communication step (log-log, one panel per study, the
documented step and the study-1 bounds marked); `--from-csv` redraws the PNG
from an earlier CSV without running anything. --help explains every option.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from . import run_ssp
from .paths import OUT_DIR, ROOT
from .paths import STUDIES_DIR as STUDIES
from .plots import pyplot, save
from .units import DEG

OUT = OUT_DIR / "study_errors.csv"

# per study: (swivel-angle variable, its range [rad], pressure variable or None, pressure scale [Pa])
METRICS = {
    "mmc_load_steps": ("pump.swivel_angle", 20 * DEG, "line.pressure", 200e5),
    "c24_over_centre": ("c24.swivel_angle", 80 * DEG, None, 1.0),
    "regeneration": ("motor.swivel_angle", 80 * DEG, "acc.pressure", 200e5),
}


def rms_error(t_ref: np.ndarray, y_ref: np.ndarray, t: np.ndarray, y: np.ndarray) -> float:
    """RMS of y - y_ref on the run's own grid (the reference interpolated)."""
    return float(np.sqrt(np.mean((y - np.interp(t, t_ref, y_ref)) ** 2)))


# fmpy's SSP runner (Jacobi), cosim Jacobi, cosim Gauss-Seidel; libcosim
# (a C++ SSP master, Jacobi) on request (--runner libcosim)
RUNNERS = ("ssp", "cosim", "cosim-gs")
ALL_RUNNERS = (*RUNNERS, "libcosim")
LABELS = {
    "ssp": "SSP runner (Jacobi)",
    "cosim": "cosim, Jacobi",
    "cosim-gs": "cosim, Gauss-Seidel",
    "libcosim": "libcosim (C++, Jacobi)",
}

MONOLITHIC = {"mmc_load_steps", "c24_over_centre", "regeneration"}


def monolithic(name: str, dt: float = 1e-4, rtol: float = 1e-8) -> dict[str, np.ndarray]:
    """The study's monolithic reference (built by cargo if needed)."""
    import shutil
    import subprocess
    import tempfile

    exe = ROOT / "target" / "release" / "examples" / "monolithic"
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "ref.csv"
        args = [name, str(out), repr(dt), repr(rtol)]
        # cargo rebuilds the example when the sources changed (a stale binary
        # would give an old reference); the binary alone serves without cargo
        cargo = shutil.which("cargo")
        if cargo:
            cmd = [cargo, "run", "--release", "--quiet", "-p", "fmu-core", "--example", "monolithic", "--", *args]
        elif exe.exists():
            cmd = [str(exe), *args]
        else:
            raise RuntimeError(f"monolithic reference of {name}: neither cargo nor {exe} found")
        r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"monolithic reference of {name} failed: {r.stderr.strip()}")
        data = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    return {k: np.asarray(data[k]) for k in data.dtype.names}


def reference(name: str, ref_step: float) -> tuple[dict[str, np.ndarray], str]:
    if name in MONOLITHIC:
        return monolithic(name), "monolithic (one solver, rtol 1e-8)"
    return run_ssp.run_cosim(name, ref_step), f"cosim at {ref_step:g} s"


def errors(name: str, steps: list[float], ref_step: float, runners: Sequence[str] = RUNNERS) -> list[dict]:
    ang, ang_range, pv, p_scale = METRICS[name]
    ref, what = reference(name, ref_step)
    print(f"  {name}: reference {what}", flush=True)
    rows = []
    for h in steps:
        for runner in runners:
            t0 = time.perf_counter()
            row = {"study": name, "runner": runner, "step": h}
            try:
                if runner == "ssp":
                    r = run_ssp.run(name, h)
                elif runner == "libcosim":
                    from . import run_libcosim

                    r = run_libcosim.run(name, h, record=[ang] + ([pv] if pv else []))
                else:
                    r = run_ssp.run_cosim(name, h, gauss_seidel=runner == "cosim-gs")
                e_a = rms_error(ref["time"], ref[ang], r["time"], r[ang]) / ang_range
                e_p = rms_error(ref["time"], ref[pv], r["time"], r[pv]) / p_scale if pv else math.nan
                row.update(
                    angle_rms_pct=100 * e_a, pressure_rms_pct=100 * e_p, stable=bool(e_a < 0.1 and not (e_p >= 0.1))
                )
            except Exception as ex:  # a failed run marks the step unstable
                row.update(angle_rms_pct=math.nan, pressure_rms_pct=math.nan, stable=False, error=str(ex)[:120])
            row["wall_s"] = time.perf_counter() - t0
            rows.append(row)
            print(
                f"  {name:16s} {runner:8s} h = {h:8.1e} s: angle RMS {row['angle_rms_pct']:7.3f} % of range, "
                f"pressure RMS {row['pressure_rms_pct']:7.3f} % of setting, "
                f"{'stable' if row['stable'] else 'UNSTABLE'} ({row['wall_s']:.1f} s)",
                flush=True,
            )
    return rows


def documented_step(name: str) -> float:
    """The communication step the study is documented for (its default experiment)."""
    import json

    return float(json.loads((STUDIES / f"{name}.json").read_text())["default_experiment"]["step_size"])


def plot(rows: list[dict], path: Path) -> None:
    """RMS errors against the communication step, one panel per study."""
    plt = pyplot()

    names = sorted({r["study"] for r in rows})
    fig, axes = plt.subplots(1, len(names), figsize=(4.6 * len(names), 4.2), squeeze=False)
    for ax, name in zip(axes[0], names):
        for runner, color in zip(ALL_RUNNERS, ("C0", "C1", "C2", "C3")):
            rr = sorted((r for r in rows if r["study"] == name and r["runner"] == runner), key=lambda r: r["step"])
            if not rr:
                continue
            h = np.array([r["step"] for r in rr])
            ok = np.array([bool(r["stable"]) for r in rr])
            for key, ls, what in (("angle_rms_pct", "-", "angle"), ("pressure_rms_pct", "--", "pressure")):
                e = np.array([r[key] for r in rr], dtype=float)
                if np.all(np.isnan(e)):
                    continue
                label = f"{LABELS[runner]}, {what}"
                ax.loglog(h, e, ls, color=color, marker="o", ms=3.5, lw=1.2, label=label)
                bad = ~ok & np.isfinite(e)
                if bad.any():
                    ax.loglog(h[bad], e[bad], "x", color="red", ms=8, mew=2)
        ax.axvline(documented_step(name), color="k", lw=0.8, ls=":", label="documented step")
        if name == "mmc_load_steps":
            ax.axhline(1.0, color="0.4", lw=0.8, ls=":", label="bound: 1 % of swivel range")
            ax.axhline(2.0, color="0.4", lw=0.8, ls="-.", label="bound: 2 % of pressure setting")
        ax.set_title(name)
        ax.set_xlabel("communication step [s]")
        ax.set_ylabel("RMS error vs monolithic [% of range / setting]")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle("Co-simulation error against the monolithic reference (red x: unstable)", fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save(fig, path, dpi=110)


def read_csv(path: Path) -> list[dict]:
    """Rows of a CSV this script wrote."""
    rows = []
    with path.open(newline="") as f:
        for r in csv.DictReader(f):
            rows.append(
                {
                    "study": r["study"],
                    "runner": r["runner"],
                    "step": float(r["step"]),
                    "angle_rms_pct": float(r["angle_rms_pct"] or "nan"),
                    "pressure_rms_pct": float(r["pressure_rms_pct"] or "nan"),
                    "stable": r["stable"] == "True",
                }
            )
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument(
        "--study", action="append", choices=sorted(METRICS), help="study to evaluate; repeat (default: all)"
    )
    ap.add_argument(
        "--runner",
        action="append",
        choices=ALL_RUNNERS,
        help="ssp (fmpy's SSP runner, Jacobi), cosim (Jacobi), cosim-gs (Gauss-Seidel) or libcosim (a C++ SSP master, Jacobi; needs libcosimpy); repeat (default: the first three)",
    )
    ap.add_argument(
        "--steps",
        default="5e-5,1e-4,2e-4,5e-4,1e-3,2e-3",
        help="comma-separated communication steps in s (default: %(default)s)",
    )
    ap.add_argument(
        "--ref-step",
        type=float,
        default=1e-5,
        help="step of the fine co-simulation used as reference for a study without a monolithic one, in s (default: %(default)s)",
    )
    ap.add_argument("--out", type=Path, default=OUT, help="CSV file to write (default: %(default)s)")
    ap.add_argument("--png", type=Path, default=None, help="plot to write (default: the CSV's path with .png)")
    ap.add_argument(
        "--from-csv",
        type=Path,
        default=None,
        metavar="CSV",
        help="only redraw the plot from a CSV an earlier run wrote",
    )
    a = ap.parse_args(argv)
    png = a.png or (a.from_csv or a.out).with_suffix(".png")
    if a.from_csv is not None:
        if not a.from_csv.is_file():
            ap.error(f"--from-csv: {a.from_csv} is not a file")
        try:
            rows = read_csv(a.from_csv)
        except (KeyError, ValueError) as e:
            print(f"error: {a.from_csv}: not a CSV of this script ({e})", file=sys.stderr)
            return 1
        plot(rows, png)
        print(f"wrote {png}")
        return 0
    try:
        steps = [float(x) for x in a.steps.split(",")]
    except ValueError:
        ap.error("--steps: comma-separated numbers, e.g. 1e-4,2e-4")
    if any(h <= 0 for h in steps) or a.ref_step <= 0:
        ap.error("steps must be > 0")
    rows = []
    for name in a.study or sorted(METRICS):
        rows += errors(name, steps, a.ref_step, a.runner or RUNNERS)
        stable = [r["step"] for r in rows if r["study"] == name and r["runner"] == "ssp" and r["stable"]]
        print(f"{name}: largest stable step through the SSP runner {max(stable) if stable else 'none'} s")
    a.out.parent.mkdir(parents=True, exist_ok=True)
    keys = ["study", "runner", "step", "angle_rms_pct", "pressure_rms_pct", "stable", "wall_s", "error"]
    with a.out.open("w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in keys})
    plot(rows, png)
    print(f"wrote {a.out} and {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
