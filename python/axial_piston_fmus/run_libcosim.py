"""Run a study's SSP, unmodified, in libcosim (the Open Simulation Platform's
C++ co-simulation library, through libcosimpy from PyPI): an SSP master
independent of fmpy, a fixed-step Jacobi master that starts every
connection from the FMUs' initial outputs.

The SSP is extracted to a scratch folder (libcosim reads the
SystemStructure.ssd there), the execution created with the study's step,
and the recorded variables read from a last-value observer after every
step: each row holds the values at the end of its step, labelled with that
time (like run_ssp.run).

    .venv/bin/run_libcosim c24_over_centre
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np

from .paths import SSP_DIR
from .paths import STUDIES_DIR as STUDY_DIR


def run(
    name: str,
    step: float | None = None,
    stop: float | None = None,
    ssp_dir: Path = SSP_DIR,
    study_dir: Path = STUDY_DIR,
    record: list[str] | None = None,
) -> dict[str, np.ndarray]:
    """Simulate `ssp_dir/<name>.ssp` in libcosim at `step` [s] (default: the
    study's) to `stop` [s]; {`instance.variable`: array, "time": array} of
    the study's recorded variables (or `record`)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    study = json.loads((study_dir / f"{name}.json").read_text())
    exp = study["default_experiment"]
    step = step or exp["step_size"]
    stop = stop or exp["stop_time"]
    record = record or study["record"]
    ssp = ssp_dir / f"{name}.ssp"
    if not ssp.is_file():
        raise FileNotFoundError(f"{ssp} does not exist; run 'cargo xtask build-fmus'")
    log_output_level(CosimLogLevel.ERROR)
    with tempfile.TemporaryDirectory(prefix=f"libcosim-{name}-") as tmp:
        with zipfile.ZipFile(ssp) as z:
            z.extractall(tmp)
        ex = CosimExecution.from_ssp_file(ssp_path=tmp, step_size=int(round(step * 1e9)))
        obs = CosimObserver.create_last_value()
        ex.add_observer(observer=obs)
        index = {s.name.decode(): s.index for s in ex.slave_infos()}
        refs = []
        for key in record:
            inst, var = key.split(".", 1)
            if inst not in index:
                raise KeyError(f"{name}.ssp: libcosim has no instance '{inst}' (has: {', '.join(sorted(index))})")
            vrs = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=index[inst])}
            if var not in vrs:
                raise KeyError(f"{name}.ssp: libcosim registers no variable '{var}' of '{inst}'")
            refs.append((index[inst], vrs[var]))
        n = int(round(stop / step))
        rows = np.empty((n, len(record)))
        for k in range(n):
            if not ex.step():
                raise RuntimeError(f"{name}.ssp: libcosim failed the step at t = {k * step:g} s")
            for j, (i, vr) in enumerate(refs):
                rows[k, j] = obs.last_real_values(slave_index=i, variable_references=[vr])[0]
    out = {key: rows[:, j] for j, key in enumerate(record)}
    out["time"] = (np.arange(n) + 1) * step
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        description="Run a study's SSP file, unmodified, in libcosim (a C++ SSP master, via libcosimpy) "
        "and print the recorded variables at the stop time."
    )
    ap.add_argument("name", help="study name (studies/<name>.json; the SSP in build/ssp/<name>.ssp)")
    ap.add_argument("--step", type=float, default=None, help="communication step [s] (default: the study's)")
    ap.add_argument("--stop", type=float, default=None, help="stop time [s] (default: the study's)")
    ap.add_argument("--ssp-dir", type=Path, default=SSP_DIR, help="folder of the SSP files (default build/ssp)")
    a = ap.parse_args(argv)
    r = run(a.name, a.step, a.stop, a.ssp_dir)
    for k, v in r.items():
        if k != "time":
            print(f"{k} = {v[-1]:.6g} at t = {r['time'][-1]:g} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
