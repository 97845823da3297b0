"""Tune the friction coefficients (and optionally the force scaling factors) against measured tests.

Minimises J = sum over tests of the integral of the squared swivel-angle
error + penalty weight x (bound violations)^2 (docs/validation.md) with a
genetic algorithm (pymoo; defaults: 50 individuals, reproduction ratio 75 %,
22 generations, mutation probability 25 %, amplitude 0.3, seeds 1 2 3) or a
gradient method (scipy: trf least squares, L-BFGS-B or SLSQP with parallel
finite differences). Evaluations run on dask.distributed: a local cluster of
--workers processes, or an existing cluster with --scheduler. Several tests
are tuned jointly; --leave-one-out tunes on all but one and checks the fit
on the one left out, for each test in turn.

Writes in --out: tuned.json (values, objective, history), a description
file <id>_tuned.json for the packer (the library description with the tuned
values, provenance 'derived') with its resources, the equivalent --set
arguments, a sensitivity report (which parameters the data identifies) and
report.html with the measured vs simulated curves at the tuned point.

Example:
  tune examples/pvplus_360_synthetic_test1.csv \\
      --method ga --out build/tuning
"""

from __future__ import annotations

import argparse
import difflib
import json
import sys
from pathlib import Path

import numpy as np

from .paths import ROOT
from .plots import pyplot, save
from .validation import metrics
from .validation.cli import add_data_options, fmu_start_values, load, run_main
from .validation.crosscheck import leave_one_out
from .validation.paramfile import write_description
from .validation.report import before_after_table, fmu_section, html_page, test_section
from .validation.sensitivity import sensitivity_at
from .validation.simulate import Evaluator, compare
from .validation.tuning import (
    FRICTION,
    OPERATING_FRICTION,
    SCALES,
    GASettings,
    ParamSpec,
    Pool,
    Progress,
    TuneResult,
    check_bounds,
    run_ga,
    run_gradient,
    run_multistart,
)


def parse_bounds(items: list[str], specs: list[ParamSpec]) -> list[ParamSpec]:
    by = {s.name: s for s in specs}
    for it in items:
        try:
            name, rng = it.split("=", 1)
            lo, hi = (float(v) for v in rng.split(":"))
        except ValueError:
            raise SystemExit(f"error: --bounds '{it}' is not NAME=LOWER:UPPER") from None
        if name not in by:
            raise SystemExit(f"error: --bounds: '{name}' is not a tuned parameter ({', '.join(by)})")
        if not lo < hi:
            raise SystemExit(f"error: --bounds '{it}': lower must be < upper")
        by[name] = ParamSpec(name, lo, hi, by[name].unit)
    return [by[s.name] for s in specs]


def tune(pool: Pool, a: argparse.Namespace, progress: Progress) -> TuneResult:
    if a.method == "ga":
        st = GASettings(
            pop_size=a.pop,
            reproduction_ratio=a.reproduction,
            generations=a.generations,
            mutation_prob=a.mutation_prob,
            mutation_amplitude=a.mutation_amplitude,
            seeds=tuple(a.seeds),
            mutation_per=a.mutation_per,
            amplitude_final=a.amplitude_final,
        )
        progress.line(
            f"GA: {st.pop_size} individuals, {st.n_offsprings} offspring per generation, "
            f"{st.generations} generations, seeds {st.seeds}: {st.evaluations_per_seed()} evaluations "
            f"per seed on {pool.n_workers} workers"
        )
        return run_ga(pool, st, progress, start=np.array([a.start_point[n] for n in pool.names]))

    def point(d: dict[str, float]) -> np.ndarray:
        for k in d:
            if k not in pool.names:
                raise SystemExit(f"error: --extra-start: '{k}' is not a tuned parameter ({', '.join(pool.names)})")
        return np.array([d.get(n, a.start_point[n]) for n in pool.names])

    starts = [point({})]
    for e in a.extra_start:
        try:
            starts.append(point({k.strip(): float(v) for k, v in (kv.split("=", 1) for kv in e.split(","))}))
        except ValueError:
            raise SystemExit(f"error: --extra-start '{e}' is not NAME=V,NAME=V,...") from None
    for x0 in starts:
        progress.line(f"{a.method} from " + ", ".join(f"{n}={v:g}" for n, v in zip(pool.names, x0)))
    if len(starts) == 1:
        return run_gradient(pool, starts[0], a.method, fd_step=a.fd_step, max_iter=a.max_iter, progress=progress)
    return run_multistart(pool, starts, a.method, fd_step=a.fd_step, max_iter=a.max_iter, progress=progress)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="tune", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_data_options(ap)
    g = ap.add_argument_group("tuning")
    g.add_argument(
        "--method",
        choices=["ga", "trf", "L-BFGS-B", "SLSQP"],
        default="ga",
        help="ga (pymoo genetic algorithm, default) or a gradient method: trf (least squares, "
        "trust-region reflective), L-BFGS-B, SLSQP",
    )
    g.add_argument(
        "--params",
        default="friction.viscous,friction.coulomb,friction.stiction",
        help="comma-separated parameters to tune (default: the three friction coefficients; also "
        "tunable: the bearing's load coefficients friction.mu_coulomb, friction.mu_stiction, "
        "friction.stribeck_speed and the seal's setting_piston_A.seal_coulomb, seal_stiction, seal_viscous); "
        "a parameter marked unidentifiable may be left out, it keeps the FMU value or --set",
    )
    g.add_argument(
        "--scales",
        action="store_true",
        help="also tune the force scaling factors scale.setting_piston, servo_spring, pumping_group, "
        "pulsation within 0.97 .. 1.03 (+/-3 %%)",
    )
    g.add_argument(
        "--bounds",
        action="append",
        default=[],
        metavar="NAME=LOWER:UPPER",
        help="bounds of a tuned parameter in SI (repeat); defaults: viscous 0:20 N.m.s/rad, "
        "coulomb 0:60 N.m, stiction 0:90 N.m, scales 0.97:1.03",
    )
    g.add_argument(
        "--penalty-weight",
        type=float,
        default=1.0,
        help="weight w of the squared bound violations (fractions of the range) and of "
        "coulomb > stiction, in rad^2 s (default 1)",
    )
    g.add_argument("--pop", type=int, default=50, help="GA: individuals per generation (default 50)")
    g.add_argument("--generations", type=int, default=22, help="GA: generations (default 22)")
    g.add_argument(
        "--reproduction",
        type=float,
        default=0.75,
        help="GA: reproduction ratio, offspring per generation / population (default 0.75)",
    )
    g.add_argument(
        "--mutation-prob",
        type=float,
        default=0.25,
        help="GA: probability that a variable of an offspring mutates (default 0.25)",
    )
    g.add_argument(
        "--mutation-amplitude",
        type=float,
        default=0.3,
        help="GA: standard deviation of a mutation as a fraction of the range (default 0.3)",
    )
    g.add_argument(
        "--mutation-per",
        choices=["individual", "variable"],
        default="individual",
        help="GA: 'individual' (default): an offspring mutates with --mutation-prob, then all its "
        "variables; 'variable': every variable of every offspring mutates with --mutation-prob",
    )
    g.add_argument(
        "--amplitude-final",
        type=float,
        default=1.0,
        help="GA: mutation amplitude at the last generation as a fraction of the first, falling "
        "linearly (default 1 = constant, as in the thesis; e.g. 0.05 refines the end)",
    )
    g.add_argument(
        "--seeds", type=int, nargs="+", default=[1, 2, 3], help="GA: one run per seed, the best wins (default 1 2 3)"
    )
    g.add_argument(
        "--start",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="start value (SI) of a tuned parameter (repeat); default: the FMU's own value (or --set). "
        "The gradient methods start there; the GA has it in its first generation",
    )
    g.add_argument(
        "--extra-start",
        action="append",
        default=[],
        metavar="NAME=V,NAME=V,...",
        help="gradient method: another start point (repeat); every start runs, the lowest objective "
        "wins (multi-start: the Karnopp friction makes the objective multimodal)",
    )
    g.add_argument(
        "--fd-step",
        type=float,
        default=0.01,
        help="gradient method and sensitivity: finite-difference step as a fraction of the range "
        "(default 0.01; the Karnopp friction makes the objective rough at smaller steps)",
    )
    g.add_argument("--max-iter", type=int, default=30, help="gradient method: max iterations (default 30)")
    g.add_argument(
        "--rse-limit",
        type=float,
        default=0.05,
        help="sensitivity: relative standard error above which a parameter counts as unidentifiable (default 0.05)",
    )
    g.add_argument(
        "--leave-one-out",
        action="store_true",
        help="tune on all tests but one and report the fit on the one left out, for each test",
    )
    d = ap.add_argument_group("cluster and output")
    d.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="dask scheduler of an existing cluster (tcp://host:8786); default: a local cluster",
    )
    d.add_argument("--workers", type=int, default=2, help="local cluster: worker processes (default 2)")
    d.add_argument(
        "--snapshot",
        action="store_true",
        help="start every evaluation from an FMU state saved after the warm-up (the hold before the "
        "first step), when the warm-up is checked not to depend on the tuned parameters",
    )
    d.add_argument(
        "--description",
        type=Path,
        default=None,
        help="library description file to patch (default machines/<fmu id in lower case>.json)",
    )
    d.add_argument("--id", default=None, help="model identifier of the tuned description (default <id>_tuned)")
    d.add_argument("--out", type=Path, default=Path("build/tuning"), help="output folder (default build/tuning)")
    d.add_argument(
        "--force",
        action="store_true",
        help="write the tuned description file even when the tuned point fits worse than the start "
        "(by default it is then refused and the command exits with status 1)",
    )
    a = ap.parse_args(argv)
    start_over: dict[str, float] = {}
    for it in a.start:
        if "=" not in it:
            raise SystemExit(f"error: --start '{it}' is not NAME=VALUE")
        k, v = it.split("=", 1)
        try:
            start_over[k.strip()] = float(v)
        except ValueError:
            raise SystemExit(f"error: --start '{it}': '{v}' is not a number (SI units)") from None
    names = [n.strip() for n in a.params.split(",") if n.strip()]
    known = {s.name: s for s in FRICTION + OPERATING_FRICTION + SCALES}
    for n in names:
        if n not in known:
            raise SystemExit(
                f"error: --params: '{n}' is not tunable here{_did_you_mean(n, known)} ({', '.join(known)})"
            )
    specs = [known[n] for n in names] + ([s for s in SCALES if s.name not in names] if a.scales else [])
    specs = parse_bounds(a.bounds, specs)
    for k in start_over:
        if k not in [s.name for s in specs]:
            raise SystemExit(
                f"error: --start: '{k}' is not a tuned parameter{_did_you_mean(k, [s.name for s in specs])} "
                f"({', '.join(s.name for s in specs)})"
            )
    loaded = load(a)
    setups = [s for s, _ in loaded]
    fmu_values = fmu_start_values(setups[0].fmu)
    used = {**fmu_values, **setups[0].start_values}  # what a simulation without tuning uses
    specs, notes = check_bounds(specs, used)
    for n in notes:
        print(f"note: {n}")
    a.start_point, start_src, baseline = {}, {}, {}
    for sp in specs:
        if sp.name in start_over:
            v, src = start_over[sp.name], "--start"
        elif sp.name in setups[0].start_values:
            v, src = setups[0].start_values[sp.name], "--set"
        elif sp.name in fmu_values:
            v, src = fmu_values[sp.name], f"{Path(setups[0].fmu).name} start value"
        else:
            v, src = 0.5 * (sp.lower + sp.upper), "middle of the bounds (the FMU has no such parameter)"
        # the value before tuning (FMU or --set, not --start): the reference of "better" and "worse"
        baseline[sp.name] = used.get(sp.name, v)
        if not sp.lower <= v <= sp.upper:
            c = min(max(v, sp.lower), sp.upper)
            print(
                f"note: start {sp.name} = {v:g} {sp.unit} ({src}) lies outside {sp.lower:g} .. {sp.upper:g}; "
                f"the search starts at {c:g}"
            )
            v = c
        a.start_point[sp.name] = v
        start_src[sp.name] = src
    ij = ("friction.coulomb", "friction.stiction")
    if all(n in a.start_point for n in ij) and a.start_point[ij[1]] < a.start_point[ij[0]]:
        print(
            f"note: start stiction {a.start_point[ij[1]]:g} N.m < Coulomb {a.start_point[ij[0]]:g} N.m; "
            "the search starts with stiction = Coulomb (stiction >= Coulomb is a hard constraint)"
        )
        a.start_point[ij[1]] = a.start_point[ij[0]]
    print(
        "start: "
        + ", ".join(f"{n} = {a.start_point[n]:g} {sp.unit} ({start_src[n]})" for n, sp in zip(a.start_point, specs))
    )
    a.out.mkdir(parents=True, exist_ok=True)
    prog = Progress()
    summary: dict = {
        "method": a.method,
        "tests": [str(p) for p in a.tests],
        "fmu": setups[0].fmu,
        "params": [s.name for s in specs],
        "bounds": {s.name: [s.lower, s.upper] for s in specs},
        "start": dict(a.start_point),
        "start_source": start_src,
        "penalty_weight": a.penalty_weight,
    }
    with Pool(
        setups, specs, penalty_weight=a.penalty_weight, scheduler=a.scheduler, n_workers=a.workers, snapshot=a.snapshot
    ) as pool:
        res = tune(pool, a, prog)
        print(
            f"\n{res.message}\nbest J = {res.objective:.6g} rad^2 s after {res.evaluations} evaluations in "
            f"{res.wall_time:.1f} s ({res.evaluations / res.wall_time:.1f} evals/s)"
        )
        if pool.failures:
            print(f"  {len(pool.failures)} evaluations failed (counted as J = 1e3), first: {pool.failures[0]}")
        sens = sensitivity_at(pool, res.x, fd_step=a.fd_step, rse_limit=a.rse_limit)
        print(sens.table())
        summary.update(
            result={
                "x": res.as_dict(),
                "objective": res.objective,
                "evaluations": res.evaluations,
                "wall_time": res.wall_time,
                "message": res.message,
                "per_seed": [(sd, x.tolist(), f) for sd, x, f in res.per_seed],
            },
            history=res.history,
            sensitivity={
                "names": sens.names,
                "rse": sens.rse.tolist(),
                "normalized": sens.normalized.tolist(),
                "identifiable": sens.identifiable,
                "reasons": sens.reasons,
                "correlation": sens.correlation.tolist(),
                "condition": sens.condition,
            },
        )
        (a.out / "sensitivity.txt").write_text(sens.table() + "\n")
    loo = []
    if a.leave_one_out and len(setups) > 1:
        ccs = leave_one_out(
            setups,
            specs,
            lambda pl: tune(pl, a, Progress(label="  ")),
            dict(penalty_weight=a.penalty_weight, scheduler=a.scheduler, n_workers=a.workers, snapshot=a.snapshot),
            prog.line,
        )
        loo = [
            {
                "left_out": c.left_out,
                "x": c.params,
                "objective_train": c.objective_train,
                "rms_left_out_deg": float(np.degrees(c.metrics.rms)),
                "max_left_out_deg": float(np.degrees(c.metrics.max)),
                "integral_sq_left_out": c.metrics.integral_sq,
            }
            for c in ccs
        ]
        summary["leave_one_out"] = loo
    elif a.leave_one_out:
        print("warning: --leave-one-out needs at least two tests; skipped")
    # before / after: every test simulated at the start and at the tuned point
    tuned = res.as_dict()
    start = baseline
    sections = []
    errors: list[tuple[str, str, float, float]] = []
    j_start = j_tuned = 0.0
    for k, (s, rep) in enumerate(loaded):
        ev = Evaluator(s)
        u = s.inputs.get("chamber_A.p_measured", s.inputs.get("_command"))
        ms = []
        for prm in (start, tuned):
            c = compare(s, ev.simulate(prm))
            ms.append((c, metrics.compute(s.time, c.angle_measured, c.angle_simulated, u=u, t_from=s.weight_start)))
        ev.close()
        (_, m0), (c1, m1) = ms
        j_start += m0.integral_sq
        j_tuned += m1.integral_sq
        tag = f"test {k + 1}" if len(loaded) > 1 else "test"
        errors += [
            (f"{tag} RMS error", "deg", float(np.degrees(m0.rms)), float(np.degrees(m1.rms))),
            (f"{tag} max error", "deg", float(np.degrees(m0.max)), float(np.degrees(m1.max))),
            (f"{tag} integral sq. error", "rad^2 s", m0.integral_sq, m1.integral_sq),
        ]
        sections.append(test_section(s, c1, m1, rep, a.out, f"tuned_test{k + 1}"))
        sections.append(fmu_section(s, tuned, f"{s.test_name}: FMU and every parameter value used (tuned point)"))
    errors.insert(0, ("objective J (all tests)", "rad^2 s", j_start, j_tuned))
    ident = dict(zip(sens.names, sens.identifiable))
    why = dict(zip(sens.names, sens.reasons))
    pnotes = [
        ("identifiable" if ident.get(n, True) else f"NOT IDENTIFIABLE: {why[n]}")
        + ("" if n not in used else f"; before: {'--set' if n in setups[0].start_values else 'FMU start value'}")
        for n in res.names
    ]
    table = before_after_table(
        res.names, [sp.unit for sp in specs], [start[n] for n in res.names], list(res.x), pnotes, errors
    )
    worse = j_tuned > j_start * (1 + 1e-9)
    verdict = (
        f"the tuned point fits WORSE than the values before tuning (J {j_tuned:.4g} > {j_start:.4g} rad^2 s)"
        if worse
        else f"the tuned point fits at least as well as the values before tuning (J {j_tuned:.4g} <= {j_start:.4g} rad^2 s)"
    )
    print(
        "\nbefore and after tuning ('before' = the values a simulation without tuning uses: the FMU's, or --set):\n"
        + table
        + f"\n{verdict}"
    )
    summary["before_after"] = {
        "start": start,
        "tuned": tuned,
        "objective_start": j_start,
        "objective_tuned": j_tuned,
        "errors": [{"label": e[0], "unit": e[1], "start": e[2], "tuned": e[3]} for e in errors],
        "worse": worse,
    }
    sections.insert(0, ("Before and after", table + "\n" + verdict, []))
    sections.append(("Sensitivity and identifiability", sens.table(), []))
    if loo:
        sections.append(("Leave-one-out cross-check", json.dumps(loo, indent=2), []))
    _history_png(res, a.out / "history.png")
    sections.append(("Convergence", "", [a.out / "history.png"]))
    # parameter file for the packer
    desc = a.description or (ROOT / "machines" / f"{Path(setups[0].fmu).stem.lower()}.json")
    note = (
        f"tuned by {a.method} against {', '.join(p.name for p in a.tests)}, objective integral of the squared "
        f"swivel-angle error = {j_tuned:.4g} rad^2 s (before tuning {j_start:.4g})"
    )
    if worse:
        note += "; WORSE than the values before tuning, written with --force"
    prov, notes = {}, {}
    for n in res.names:
        if not ident.get(n, True):
            prov[n] = "assumed"
            notes[n] = (
                f"{note}; NOT IDENTIFIABLE from this data ({why[n]}): the data does not pin the value down, "
                f"so it is marked 'assumed', not 'derived'"
            )
    written = None
    rc = 0
    if worse and not a.force:
        print(
            f"error: {verdict}; no description file written (the values before tuning fit better; --force writes "
            "it anyway; or start elsewhere with --start, widen --bounds, or use --method ga)",
            file=sys.stderr,
        )
        rc = 1
    else:
        try:
            lib_id = json.loads(Path(desc).read_text())["model_identifier"] if Path(desc).is_file() else None
            new_id = a.id or f"{lib_id or Path(setups[0].fmu).stem}_tuned"
            dst, file_sets = write_description(desc, a.out, tuned, note, new_id, provenance=prov, notes=notes)
            written = dst
            print(f"wrote {dst} (build it: fmu-export build-one {dst} --out {a.out / 'fmu'} --id {new_id})")
            machine = lib_id if Path(desc).resolve().parent == (ROOT / "machines").resolve() else str(desc)
            cmd = f"fmu-export build-one {machine} --out {a.out / 'fmu'} --id {new_id} " + " ".join(file_sets)
            print(f"equivalent packer arguments: {cmd}")
            summary["packer_command"] = cmd
            summary["packer_set_arguments"] = " ".join(file_sets)
        except (FileNotFoundError, KeyError) as e:
            print(f"warning: {e}; no description file written")
    summary["description_written"] = str(written) if written else None
    html_page(a.out / "report.html", f"Tuning report ({a.method})", sections)
    (a.out / "tuned.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"wrote {a.out / 'tuned.json'}, {a.out / 'report.html'}, {a.out / 'sensitivity.txt'}")
    return rc


def _did_you_mean(name: str, choices: list[str] | dict) -> str:
    close = difflib.get_close_matches(name, list(choices), n=1)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _history_png(res: TuneResult, path: Path) -> None:
    plt = pyplot()

    fig, ax = plt.subplots(figsize=(8, 4))
    h = res.history
    if h:
        ax.semilogy([r["evaluations"] for r in h], [r["best"] for r in h], "o-", ms=3)
    ax.set_xlabel("evaluations (per run)")
    ax.set_ylabel("best objective [rad^2 s]")
    ax.grid(True, which="both")
    ax.set_title(res.message, fontsize=8)
    fig.tight_layout()
    save(fig, path, dpi=100)


def cli() -> None:
    """Console entry point: main() with one-line errors (exit 1), no traceback."""
    run_main(main)


if __name__ == "__main__":
    cli()
