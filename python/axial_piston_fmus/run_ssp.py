"""Run a system study (an SSP 1.0 file written by `cargo xtask build-fmus` into
build/ssp/) through fmpy's SSP runner `fmpy.ssp.simulation.simulate_ssp`, with
an explicit communication step (by default the one in the SSP's experiment
annotation) and the parameter set of the SSP's parameter bindings: fmpy
0.3.32's bare runner applies no binding of the SSD itself, and would call
int() on an `ssv:Enumeration` value, so `parameter_set` reads every
component's bindings and maps Enumeration item names to the values the
component's FMU declares.

The SSP is validated against the SSP 1.0 schema when it is read. It carries
everything the study needs: the set-point and load steps are signal-source
FMUs inside it. The variables to plot come from the description file
`studies/<name>.json`. fmpy's runner is a Jacobi master that passes every
output to its inputs one communication step later, and labels each row with
the start of its step although it holds the values at the end of it
(`run` relabels them with the end); `cosim` iterates the exchange within a
step instead, or steps in a Gauss-Seidel order. `tests/python/test_ssp.py`
compares them.

Writes <out>/<name>_ssp.csv (every connector) and <out>/<name>_ssp.png (the recorded
variables). --help explains every option.
"""

from __future__ import annotations

import argparse
import io
import json
import math
import sys
import time
import xml.etree.ElementTree as ET
import zipfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from .cosim import did_you_mean, piecewise_linear
from .paths import FMU_DIR, OUT_DIR, SSP_DIR
from .paths import STUDIES_DIR as STUDY_DIR
from .plots import DisplayUnit, axis_label, display_units, pyplot, save, write_columns


def load_study(name: str, study_dir: Path = STUDY_DIR) -> dict:
    p = study_dir / f"{name}.json"
    if not p.is_file():
        raise FileNotFoundError(
            f"study description {p} does not exist (studies: "
            f"{', '.join(sorted(q.stem for q in study_dir.glob('*.json')))})"
        )
    return json.loads(p.read_text())


def check_names(study: dict, overrides: dict[str, float] | None = None, fmu_dir: Path = FMU_DIR) -> None:
    """ValueError listing every INSTANCE.VARIABLE of the study (connections, parameters, inputs'
    targets, record) and of ``overrides`` that names no instance or no variable of its FMU, each
    with "did you mean". Instances whose FMU is not in ``fmu_dir`` are checked by instance only."""
    from fmpy import read_model_description

    comps = study.get("components", {})
    names: dict[str, set[str] | None] = {}
    for inst, model in comps.items():
        fmu = fmu_dir / f"{model}.fmu"
        names[inst] = {v.name for v in read_model_description(str(fmu)).modelVariables} if fmu.is_file() else None
    refs: list[tuple[str, str]] = []
    for c in study.get("connections", []):
        for side in c.split("->"):
            refs.append((side.strip().split("*")[-1].lstrip("-").strip(), f"connection '{c}'"))
    refs += [(k, "parameters") for k in study.get("parameters", {})]
    refs += [(t, f"input '{n}'") for n, i in study.get("inputs", {}).items() for t in i.get("to", [])]
    refs += [(r, "record") for r in study.get("record", []) if r not in study.get("inputs", {})]
    refs += [(k, "--set") for k in (overrides or {})]
    bad = []
    for ref, where in refs:
        inst, _, var = ref.partition(".")
        if inst not in names:
            bad.append(
                f"{where}: '{ref}': no instance '{inst}'{did_you_mean(inst, names)} (instances: {', '.join(names)})"
            )
        elif names[inst] is not None and var not in names[inst]:
            bad.append(f"{where}: '{ref}': {comps[inst]}.fmu has no variable '{var}'{did_you_mean(var, names[inst])}")
    if bad:
        name = study.get("name", "study")
        raise ValueError(f"study '{name}': {len(bad)} unknown name(s):\n  " + "\n  ".join(bad))


EXPERIMENT_ANNOTATION = "org.axial-piston-fmus.experiment"
_NS = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
}


def _enumeration_items(fmu_bytes: bytes) -> dict[str, dict[str, int]]:
    """{variable: {item name: value}} of the Enumeration variables of an FMU
    (from its modelDescription.xml)."""
    with zipfile.ZipFile(io.BytesIO(fmu_bytes)) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    types: dict[str, dict[str, int]] = {}
    for st in root.iter("SimpleType"):
        e = st.find("Enumeration")
        if e is not None:
            types[st.get("name", "")] = {i.get("name", ""): int(i.get("value", "0")) for i in e.iter("Item")}
    out: dict[str, dict[str, int]] = {}
    for sv in root.iter("ScalarVariable"):
        e = sv.find("Enumeration")
        if e is not None:
            out[sv.get("name", "")] = types.get(e.get("declaredType", ""), {})
    return out


def parameter_set(ssp: Path, ssd: Any, overrides: dict[str, float] | None = None) -> Any:
    """One ParameterSet (names `instance.variable`) from the parameter
    bindings of the system and of every component of the SSP, Enumeration
    item names mapped to the values of the component's FMU, with `overrides`
    replacing or adding values. A binding naming an item the FMU does not
    declare raises ValueError."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    ps = ParameterSet(name="run")

    def add(prefix: str, bindings: list, enums: dict[str, dict[str, int]]) -> None:
        for b in bindings:
            pre = prefix + (b.prefix or "")
            for pv in b.parameterValues:
                for p in pv.parameters:
                    value = p.value
                    if p.type == "Enumeration":
                        items = enums.get(p.name, {})
                        if p.value not in items:
                            raise ValueError(
                                f"{ssp.name}: parameter '{pre}{p.name}' is the Enumeration item '{p.value}', "
                                f"which the FMU does not declare (items: {', '.join(items) or 'none'})"
                            )
                        value = items[p.value]
                    ps.parameters.append(Parameter(name=pre + p.name, type=p.type, value=value))

    add("", ssd.system.parameterBindings, {})
    with zipfile.ZipFile(ssp) as z:
        for c in ssd.system.elements:
            if getattr(c, "parameterBindings", None):
                add(f"{c.name}.", c.parameterBindings, _enumeration_items(z.read(c.source)))
    for name, value in (overrides or {}).items():
        for p in ps.parameters:
            if p.name == name:
                p.value = value
                break
        else:
            ps.parameters.append(Parameter(name=name, type="Real", value=value))
    return ps


@contextmanager
def parameters_by_instance() -> Iterator[None]:
    """While active, fmpy's SSP runner applies a parameter `a.x` to the
    instance named `a` only: fmpy 0.3.32's `set_parameters` matches
    `name.startswith(instance)` without the dot, so `load_area.signal.t_1`
    would go to the instance `load` as `area.signal.t_1`."""
    import fmpy.ssp.simulation as sim

    original = sim.set_parameters

    def set_parameters(component: Any, parameter_set: Any) -> None:
        path, parent = component.name, component.parent
        while parent.parent is not None:
            path, parent = f"{parent.name}.{path}", parent.parent
        for p in parameter_set.parameters:
            if p.name.startswith(path + "."):
                sim.set_value(component, p.name[len(path) + 1 :], p.value)

    sim.set_parameters = set_parameters
    try:
        yield
    finally:
        sim.set_parameters = original


def experiment_step(ssp: Path) -> float | None:
    """The documented communication step of an SSP (its experiment
    annotation in ssd:DefaultExperiment), if it has one."""
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    for a in root.findall("ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation", _NS):
        if a.get("type") == EXPERIMENT_ANNOTATION:
            for e in a:
                if e.get("stepSize"):
                    return float(e.get("stepSize", "nan"))
    return None


def run(
    name: str,
    step: float | None = None,
    stop: float | None = None,
    overrides: dict[str, float] | None = None,
    ssp_dir: Path = SSP_DIR,
    study_dir: Path = STUDY_DIR,
    fmu_dir: Path = FMU_DIR,
) -> dict[str, np.ndarray]:
    """Simulate a study's SSP; returns {column: array} with 'time'. Every name of the study and of
    ``overrides`` is checked against the FMUs in ``fmu_dir`` first (``check_names``). Each row
    holds the values at the end of a step and is labelled with that time (fmpy labels it with
    the step's start)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssd

    study = load_study(name, study_dir)
    ssp = ssp_dir / f"{name}.ssp"
    if not ssp.is_file():
        raise FileNotFoundError(
            f"{ssp} does not exist; run 'cargo xtask build-fmus' (the studies in studies/) "
            f"or 'fmu-export build-ssp <study.json> --out {ssp_dir}' (a study of your own)"
        )
    check_names(study, overrides, fmu_dir)
    ssd = read_ssd(str(ssp), validate=True)
    exp = study["default_experiment"]
    step = step or experiment_step(ssp) or exp["step_size"]
    stop = stop or exp["stop_time"]
    if not (step > 0 and math.isfinite(step)):
        raise ValueError(f"step {step} must be finite and > 0")
    # system-level input connectors (a study of an older build): fed here
    inputs: dict[str, Callable[[float], float]] = {
        n: piecewise_linear([tuple(p) for p in i["signal"]])
        for n, i in study.get("inputs", {}).items()
        if i.get("signal") and any(c.name == n for c in ssd.system.connectors)
    }
    with parameters_by_instance():
        r = simulate_ssp(
            str(ssp),
            start_time=exp.get("start_time", 0.0),
            stop_time=stop,
            step_size=step,
            parameter_set=parameter_set(ssp, ssd, overrides),
            input=inputs,
        )
    out = {k: np.asarray(r[k]) for k in r.dtype.names}
    out["time"] = out["time"] + step  # values at the end of each step
    return out


def run_cosim(
    name: str,
    step: float | None = None,
    stop: float | None = None,
    overrides: dict[str, float] | None = None,
    fmu_dir: Path = FMU_DIR,
    study_dir: Path = STUDY_DIR,
    tolerance: float = 1e-6,
    gauss_seidel: bool = False,
) -> dict[str, np.ndarray]:
    """The same study through cosim (exchange iterated within a
    step, so outputs with direct feed-through reach their inputs in the same
    step); Jacobi, or with `gauss_seidel` in the study's recommended order
    (`default_experiment.gauss_seidel_order`; the study signals are set by
    the master at each step's start, so their signal-source instances are
    left out). Returns the recorded variables."""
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
    order = None
    if gauss_seidel:
        order = [i for i in exp.get("gauss_seidel_order", []) if i in fmus]
        if sorted(order) != sorted(fmus):
            raise ValueError(f"study {name}: default_experiment.gauss_seidel_order does not name every instance")
    with CoSim(fmus, study["connections"], params, step=step, tolerance=tolerance, order=order) as sim:
        r = sim.run(stop, study.get("record", []), inputs=inputs)
    return {k: np.asarray(v) for k, v in r.items()}


def study_units(study: dict, fmu_dir: Path = FMU_DIR) -> dict[str, DisplayUnit]:
    """{"instance.variable": DisplayUnit} of every component of a study, from
    the FMUs' model descriptions (system inputs take their unit from the study)."""
    out: dict[str, DisplayUnit] = {}
    for inst, model in study["components"].items():
        fmu = fmu_dir / f"{model}.fmu"
        if fmu.is_file():
            out.update({f"{inst}.{v}": u for v, u in display_units(fmu).items()})
    for name, i in study.get("inputs", {}).items():
        u = next((out[t] for t in i.get("to", []) if t in out), None)
        if u is not None:
            out[name] = u
    return out


def plot(r: dict[str, np.ndarray], record: list[str], units: dict[str, DisplayUnit], path: Path, title: str) -> Path:
    """One panel per recorded variable, in its display unit (bar, L/min, deg, rpm)."""
    plt = pyplot()
    cols = [c for c in record if c in r]
    fig, axes = plt.subplots(len(cols), 1, figsize=(8, 1.9 * len(cols) + 0.8), sharex=True, squeeze=False)
    for ax, c in zip(axes[:, 0], cols):
        u = units.get(c)
        ax.plot(r["time"], u.show(r[c]) if u else r[c], lw=1)
        ax.set_ylabel(axis_label(c, u).replace(".", ".\n", 1), fontsize=7)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return save(fig, path)


def summary(r: dict[str, np.ndarray], record: list[str], units: dict[str, DisplayUnit]) -> list[str]:
    """A table of the recorded variables: start, end, min, max in display units."""
    rows = [f"  {'variable':34s} {'unit':>7s} {'start':>11s} {'end':>11s} {'min':>11s} {'max':>11s}"]
    for c in (c for c in record if c in r):
        u = units.get(c)
        y = np.asarray(u.show(r[c]) if u else r[c], dtype=float)
        y = np.where(np.abs(y) < 1e-9 * max(np.max(np.abs(y)), 1e-300), 0.0, y)  # no float noise around 0
        rows.append(
            f"  {c:34s} {u.name if u else '1':>7s} {y[0]:11.4g} {y[-1]:11.4g} {np.min(y):11.4g} {np.max(y):11.4g}"
        )
    return rows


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
    csv_path = write_columns(a.out / f"{a.study}_ssp.csv", r)
    units = study_units(study)
    record = study.get("record", [])
    png = plot(r, record, units, a.out / f"{a.study}_ssp.png", study.get("title", a.study))
    step = a.step or study["default_experiment"]["step_size"]
    print(f"{a.study}: {len(r['time'])} steps of {step:g} s to {r['time'][-1]:g} s in {wall:.1f} s wall")
    print("\n".join(summary(r, record, units)))
    print(f"wrote {csv_path} (every connector, SI units) and {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
