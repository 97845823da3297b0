"""Run a system study (an SSP 1.0 file written by `cargo xtask build-fmus` into
build/ssp/) through fmpy's SSP runner `fmpy.ssp.simulation.simulate_ssp`, with
an explicit communication step and the parameter set of the SSP's parameter
bindings (fmpy's bare runner applies neither on its own).

The SSP is validated against the SSP 1.0 schema when it is read. The study's
time-dependent system inputs (the load orifice area, the angle set point) and
the variables to plot come from its description file `studies/<name>.json`.
fmpy's runner is a Jacobi master that passes every output to its inputs one
communication step later; `cosim` iterates the exchange within a
step instead. `tests/python/test_ssp.py` compares the two.

Writes <out>/<name>_ssp.csv (every connector) and <out>/<name>_ssp.png (the recorded
variables). --help explains every option.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from .cosim import piecewise_linear
from .paths import FMU_DIR, OUT_DIR, SSP_DIR
from .paths import STUDIES_DIR as STUDY_DIR


def load_study(name: str, study_dir: Path = STUDY_DIR) -> dict:
    p = study_dir / f"{name}.json"
    if not p.is_file():
        raise FileNotFoundError(
            f"study description {p} does not exist (studies: "
            f"{', '.join(sorted(q.stem for q in study_dir.glob('*.json')))})"
        )
    return json.loads(p.read_text())


def parameter_set(ssd, overrides: dict[str, float] | None = None):
    """The ParameterSet of the system's (first) parameter binding, with
    `overrides` (`instance.variable` -> value) replacing or adding values."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    ps = ParameterSet(name="run")
    for b in ssd.system.parameterBindings:
        for pv in b.parameterValues:
            ps.parameters.extend(pv.parameters)
    for name, value in (overrides or {}).items():
        for p in ps.parameters:
            if p.name == name:
                p.value = value
                break
        else:
            ps.parameters.append(Parameter(name=name, type="Real", value=value))
    return ps


def run(
    name: str,
    step: float | None = None,
    stop: float | None = None,
    overrides: dict[str, float] | None = None,
    ssp_dir: Path = SSP_DIR,
    study_dir: Path = STUDY_DIR,
) -> dict[str, np.ndarray]:
    """Simulate a study's SSP; returns {column: array} with 'time'."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssd

    study = load_study(name, study_dir)
    ssp = ssp_dir / f"{name}.ssp"
    if not ssp.is_file():
        raise FileNotFoundError(
            f"{ssp} does not exist; run 'cargo xtask build-fmus' (the studies in studies/) "
            f"or 'fmu-export build-ssp <study.json> --out {ssp_dir}' (a study of your own)"
        )
    ssd = read_ssd(str(ssp), validate=True)
    exp = study["default_experiment"]
    step = step or exp["step_size"]
    stop = stop or exp["stop_time"]
    if not (step > 0 and math.isfinite(step)):
        raise ValueError(f"step {step} must be finite and > 0")
    inputs: dict[str, Callable[[float], float]] = {
        n: piecewise_linear([tuple(p) for p in i["signal"]])
        for n, i in study.get("inputs", {}).items()
        if i.get("signal")
    }
    r = simulate_ssp(
        str(ssp),
        start_time=exp.get("start_time", 0.0),
        stop_time=stop,
        step_size=step,
        parameter_set=parameter_set(ssd, overrides),
        input=inputs,
    )
    return {k: np.asarray(r[k]) for k in r.dtype.names}


def run_cosim(
    name: str,
    step: float | None = None,
    stop: float | None = None,
    overrides: dict[str, float] | None = None,
    fmu_dir: Path = FMU_DIR,
    study_dir: Path = STUDY_DIR,
    tolerance: float = 1e-6,
) -> dict[str, np.ndarray]:
    """The same study through cosim (exchange iterated within a
    step, so outputs with direct feed-through reach their inputs in the same
    step); returns the recorded variables and the system inputs."""
    from .cosim import CoSim

    study = load_study(name, study_dir)
    exp = study["default_experiment"]
    step = step or exp["step_size"]
    stop = stop or exp["stop_time"]
    fmus = {i: fmu_dir / f"{m}.fmu" for i, m in study["components"].items()}
    params = dict(study.get("parameters", {}))
    params.update(overrides or {})
    sig = {
        n: piecewise_linear([tuple(p) for p in i["signal"]])
        for n, i in study.get("inputs", {}).items()
        if i.get("signal")
    }
    inputs = {dst: sig[n] for n, i in study.get("inputs", {}).items() if n in sig for dst in i["to"]}
    with CoSim(fmus, study["connections"], params, step=step, tolerance=tolerance) as sim:
        r = sim.run(stop, study.get("record", []), inputs=inputs)
    return {k: np.asarray(v) for k, v in r.items()}


def plot(name: str, r: dict[str, np.ndarray], record: list[str], path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cols = [c for c in record if c in r]
    fig, axes = plt.subplots(len(cols), 1, figsize=(8, 1.9 * len(cols) + 0.8), sharex=True, squeeze=False)
    for ax, c in zip(axes[:, 0], cols):
        ax.plot(r["time"], r[c], lw=1)
        ax.set_ylabel(c.replace(".", ".\n", 1), fontsize=7)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study", help="study name (studies/<name>.json, build/ssp/<name>.ssp), e.g. mmc_load_steps")
    ap.add_argument("--step", type=float, help="communication step in s (default: the study's documented step)")
    ap.add_argument("--stop", type=float, help="stop time in s (default: the study's)")
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="INSTANCE.VARIABLE=VALUE",
        help="override a parameter or input start value (SI units); repeat",
    )
    ap.add_argument("--ssp-dir", type=Path, default=SSP_DIR, help="folder of the SSP files (default: %(default)s)")
    ap.add_argument(
        "--study-dir",
        type=Path,
        default=STUDY_DIR,
        help="folder of the study description files, for a study of your own (default: %(default)s)",
    )
    ap.add_argument("--out", type=Path, default=OUT_DIR, help="folder for the CSV and PNG (default: %(default)s)")
    a = ap.parse_args(argv)
    overrides = {}
    for s in a.set:
        k, _, v = s.partition("=")
        try:
            overrides[k.strip()] = float(v)
        except ValueError:
            ap.error(f"--set '{s}': expected INSTANCE.VARIABLE=NUMBER")
    try:
        study = load_study(a.study, a.study_dir)
        t0 = time.perf_counter()
        r = run(a.study, a.step, a.stop, overrides, a.ssp_dir, a.study_dir)
        wall = time.perf_counter() - t0
    except (FileNotFoundError, ValueError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except Exception as e:  # fmpy raises its own exception types on FMU errors
        print(f"error: the simulation failed: {e}", file=sys.stderr)
        return 1
    a.out.mkdir(parents=True, exist_ok=True)
    keys = list(r)
    with (a.out / f"{a.study}_ssp.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        for i in range(len(r["time"])):
            w.writerow([f"{r[k][i]:.9g}" for k in keys])
    plot(a.study, r, study.get("record", []), a.out / f"{a.study}_ssp.png", study.get("title", a.study))
    n = len(r["time"])
    print(
        f"{a.study}: {n} steps of {a.step or study['default_experiment']['step_size']:g} s in {wall:.1f} s wall; "
        f"wrote {a.out / (a.study + '_ssp.csv')} and .png"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
