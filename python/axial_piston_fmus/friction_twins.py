"""Two twin experiments of the friction tuning (issue 17, part 4).

``operating``  Friction from the operating point: synthetic PVplus 360 tests
               generated with a load-dependent bearing friction
               (``T_c = T_c0 + mu_c r_b |F_bearing|``, the same for the
               stiction) at several high-pressure levels, tuned back with the
               gradient method (trf) and compared with the known values; and
               the identifiability of ``T_c0`` against ``mu_c`` from ONE
               pressure level against two: the objective along the valley of
               constant friction at the one level's mean bearing load, and the
               correlation of the two estimates in the sensitivity report.
``model-form`` Tuning with model-form error: the data come from the richer
               model (``module.pulsation = pistons``, every displacement
               chamber resolved, and the setting piston's seal friction on:
               the library's seal damping 2000 N.s/m plus an assumed seal
               Coulomb/stiction force), the tuned model is the fast one
               (``mean``, no seal friction: the preset's setup) with the
               swivel's viscous, Coulomb and stiction friction tuned. The
               tuned values are compared with the data model's friction lumped
               onto the swivel through the setting piston's lever
               (``c + c_seal (dx/dbeta)^2``, ``T + F_seal |dx/dbeta|``), the
               lever taken from the machine's own travel-angle map.

Every known value here is chosen (provenance: assumed, stated at its
definition); nothing is rig data. The command writes PNG figures and a
Markdown table into ``--out`` (default build/friction_twins) and prints them.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .paths import BUILD_DIR, fmu_dir
from .units import BAR
from .validation.data import read_test
from .validation.preprocess import PreprocessSettings, preprocess
from .validation.sensitivity import sensitivity_at
from .validation.simulate import Evaluator, SimSetup, build_setup, compare
from .validation.synthetic import TRUE_FRICTION, make_pvplus_test, scaled_profile
from .validation.tuning import GASettings, ParamSpec, Pool, run_ga, run_gradient

# ----------------------------------------------------------- known values
# Operating-point friction of the twin (provenance: assumed - chosen so that, with the FMU's
# bearing radius 0.05 m and the PVplus 360's bearing load of about 37 kN at 100 bar and 108 kN at
# 300 bar, the Coulomb torque is about 10 N.m at 100 bar and 17 N.m at 300 bar, the stiction about
# 16 and 26 N.m: the range of the constant-friction twin's 12 / 20 N.m, with the load-dependent part
# about as large as the base at 100 bar and twice it at 300 bar)
KNOWN_OPERATING = {
    "friction.viscous": 3.0,
    "friction.coulomb": 6.0,
    "friction.stiction": 10.0,
    "friction.mu_coulomb": 0.002,
    "friction.mu_stiction": 0.003,
}
# High-pressure levels of the operating-point twin (assumed rig settings within the PVplus 360's range)
PRESSURES = (100 * BAR, 300 * BAR)
# Bounds: the known values divided and multiplied by 2.5 (as the constant-friction twin's bounds
# around the library values; assumed)
OPERATING_SPECS = [
    ParamSpec("friction.viscous", 1.2, 7.5, "N.m.s/rad"),
    ParamSpec("friction.coulomb", 2.4, 15.0, "N.m"),
    ParamSpec("friction.stiction", 4.0, 25.0, "N.m"),
    ParamSpec("friction.mu_coulomb", 0.0008, 0.005, "1"),
    ParamSpec("friction.mu_stiction", 0.0012, 0.0075, "1"),
]
# trf start: the known values +20 / +15 / +15 / +15 / +15 % (as the constant-friction twin's start)
OPERATING_START = {
    "friction.viscous": 3.6,
    "friction.coulomb": 6.9,
    "friction.stiction": 11.5,
    "friction.mu_coulomb": 0.0023,
    "friction.mu_stiction": 0.00345,
}

# Seal friction of the richer model (provenance: seal_viscous is the library's value of
# machines/pvplus_360.json, read from the FMU's start value; the Coulomb and stiction forces are
# assumed, no data (the library has 0 until measured): through the setting piston's lever of about
# 0.12 m/rad 150 N gives 18 N.m on the swivel, of the order of the swivel's own Coulomb friction)
SEAL_COULOMB = 150.0  # N
SEAL_STICTION = 250.0  # N
# Swivel friction of the richer model: the constant-friction twin's known values (assumed)
MODEL_FORM_SWIVEL = dict(TRUE_FRICTION)
MODEL_FORM_PRESSURE = 200 * BAR
# Bounds of the fast model's tuned friction: the pipeline's default bounds (tuning.FRICTION, assumed),
# which hold the lumped seal (viscous about 33 N.m.s/rad with the library's seal damping) except for
# the viscous upper bound, widened to 60 N.m.s/rad
MODEL_FORM_SPECS = [
    ParamSpec("friction.viscous", 0.0, 60.0, "N.m.s/rad"),
    ParamSpec("friction.coulomb", 0.0, 60.0, "N.m"),
    ParamSpec("friction.stiction", 0.0, 90.0, "N.m"),
]

PRE = PreprocessSettings(dt=1e-3, cutoff=40.0, cutoff_per_channel=(("p_control", 150.0),))


def seal_values(fmu: str | Path) -> dict[str, float]:
    """The richer model's seal friction: the FMU's own seal damping (the library value) plus the
    assumed Coulomb and stiction forces."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu), validate=False)
    c = next(float(v.start) for v in md.modelVariables if v.name == "setting_piston_A.seal_viscous")
    return {
        "setting_piston_A.seal_viscous": c,
        "setting_piston_A.seal_coulomb": SEAL_COULOMB,
        "setting_piston_A.seal_stiction": SEAL_STICTION,
    }


# ------------------------------------------------------------- the data
def operating_setups(fmu: Path, out: Path, pressures: tuple[float, ...] = PRESSURES, seed: int = 11) -> list[SimSetup]:
    """One synthetic test per high-pressure level (noise seeds seed, seed + 1, ...), generated with
    ``KNOWN_OPERATING`` in the fast model (``mean``), preprocessed as the constant-friction twin."""
    out.mkdir(parents=True, exist_ok=True)
    setups = []
    for k, ph in enumerate(pressures):
        f = make_pvplus_test(
            out / f"operating_{ph / BAR:.0f}bar.csv",
            fmu,
            params=KNOWN_OPERATING,
            seed=seed + k,
            p_high=ph,
            profile=scaled_profile(fmu, ph),
            label=f"synthetic PVplus 360 test-1-like profile at {ph / BAR:.0f} bar, operating-point friction",
        )
        setups.append(build_setup(preprocess(read_test(f), PRE)[0], fmu.parent, fmu=fmu))
    return setups


# Variants of the richer model's data: (label, module.pulsation, seal friction on). "pistons + seal" is
# the model-form twin; the other two separate its two model-form errors; "mean" is the same-model twin
# (the residual floor: noise only)
VARIANTS = {
    "pistons + seal": (4, True),
    "pistons": (4, False),
    "mean + seal": (2, True),
    "mean": (2, False),
}


def model_form_setup(fmu: Path, out: Path, variant: str, seed: int = 21) -> SimSetup:
    """The test of ``variant`` at 200 bar (``VARIANTS``), the same profile and noise seed for all: data
    generated with the swivel friction ``MODEL_FORM_SWIVEL`` and, where on, ``seal_values``."""
    out.mkdir(parents=True, exist_ok=True)
    pul, seal = VARIANTS[variant]
    f = make_pvplus_test(
        out / f"model_form_{variant.replace(' + ', '_').replace(' ', '_')}.csv",
        fmu,
        params={**MODEL_FORM_SWIVEL, **(seal_values(fmu) if seal else {})},
        seed=seed,
        p_high=MODEL_FORM_PRESSURE,
        pulsation=pul,
        profile=scaled_profile(fmu, MODEL_FORM_PRESSURE),
        label=f"synthetic PVplus 360 test-1-like profile, data model: {variant}",
    )
    return build_setup(preprocess(read_test(f), PRE)[0], fmu.parent, fmu=fmu)


# ----------------------------------------------------- derived quantities
def mean_bearing_load(setup: SimSetup, params: dict[str, float]) -> float:
    """Mean |bearing load| [N] over the test (the FMU's output ``swivel.bearing_load``)."""
    s = SimSetup(**{**setup.__dict__, "outputs": [*setup.outputs, "swivel.bearing_load"]})
    ev = Evaluator(s)
    try:
        r = ev.simulate(params)
    finally:
        ev.close()
    return float(np.mean(np.abs(r["swivel.bearing_load"])))


def bearing_radius(fmu: str | Path) -> float:
    from fmpy import read_model_description

    md = read_model_description(str(fmu), validate=False)
    return next(float(v.start) for v in md.modelVariables if v.name == "friction.bearing_radius")


def valley_curve(
    pool: Pool, x_true: dict[str, float], load: float, r_b: float, shifts: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Objective along two lines through the known point in (T_c0, mu_c): the valley, where
    ``T_c0 + mu_c r_b load`` stays constant (T_c0 + d, mu_c - d / (r_b load)), and the T_c0 axis
    (T_c0 + d, mu_c fixed). ``pool`` tunes exactly (coulomb, mu_coulomb) with the rest fixed."""
    assert pool.names == ["friction.coulomb", "friction.mu_coulomb"], pool.names
    c0, m0 = x_true["friction.coulomb"], x_true["friction.mu_coulomb"]
    along = np.array([[c0 + d, m0 - d / (r_b * load)] for d in shifts])
    axis = np.array([[c0 + d, m0] for d in shifts])
    j = np.array([f for f, _, _ in pool.map(np.vstack([along, axis]))])
    return j[: len(shifts)], j[len(shifts) :]


@dataclass
class Lumped:
    """The richer model's friction as swivel friction through the setting piston's lever."""

    lever: tuple[float, float]  # |dx/dbeta| range over the test's angles [m/rad]
    viscous: tuple[float, float]
    coulomb: tuple[float, float]
    stiction: tuple[float, float]


def lumped_friction(setup: SimSetup, seal: dict[str, float], swivel: dict[str, float]) -> Lumped:
    """``c + c_seal lever^2``, ``T_c + F_c |lever|``, ``T_s + F_s |lever|`` over the lever range of the
    test's measured angles (5th to 95th percentile of the angles off the max stop), the lever the
    derivative of the machine's travel-angle map (geometry only: a slow friction-free stroke)."""
    x, a = setup.kin_map
    lev = np.gradient(x, a)
    ang = setup.angle_measured
    moving = ang[ang < a.max() - np.radians(0.2)]
    lo, hi = np.percentile(moving, [5, 95]) if moving.size else (a.min(), a.max())
    sel = (a >= lo) & (a <= hi)
    lv = np.abs(lev[sel]) if sel.any() else np.abs(lev)
    lr = (float(lv.min()), float(lv.max()))

    def rng(base: float, per: float, power: int) -> tuple[float, float]:
        v = [base + per * q**power for q in lr]
        return (min(v), max(v))

    return Lumped(
        lr,
        rng(swivel["friction.viscous"], seal["setting_piston_A.seal_viscous"], 2),
        rng(swivel["friction.coulomb"], seal["setting_piston_A.seal_coulomb"], 1),
        rng(swivel["friction.stiction"], seal["setting_piston_A.seal_stiction"], 1),
    )


def rms_deg(setup: SimSetup, params: dict[str, float]) -> float:
    """RMS of the simulated minus measured swivel angle [deg] with ``params``."""
    ev = Evaluator(setup)
    try:
        c = compare(setup, ev.simulate(params))
    finally:
        ev.close()
    return float(np.degrees(np.sqrt(np.mean(c.error**2))))


# ------------------------------------------------------------------ runs
def run_operating(fmu: Path, out: Path, workers: int = 2, ga: GASettings | None = None) -> dict:
    """The operating-point twin: tune on both pressure levels, the valley and the correlations at one
    and at two levels; with ``ga`` also the GA from random individuals, then trf from its result.
    Returns the numbers of the report."""
    t0 = time.time()
    setups = operating_setups(fmu, out)
    names = [s.name for s in OPERATING_SPECS]
    true = np.array([KNOWN_OPERATING[n] for n in names])
    rep: dict = {"known": KNOWN_OPERATING, "pressures_bar": [p / BAR for p in PRESSURES]}
    with Pool(setups, OPERATING_SPECS, n_workers=workers) as pool:
        res = run_gradient(pool, np.array([OPERATING_START[n] for n in names]), "trf")
        rep["tuned"] = res.as_dict()
        rep["errors_percent"] = dict(zip(names, map(float, 100 * (res.x - true) / true)))
        rep["objective"], rep["evaluations"] = res.objective, res.evaluations
        if ga is not None:
            g = run_ga(pool, ga)
            polish = run_gradient(pool, g.x, "trf")
            rep["ga"] = {
                "settings": ga.__dict__,
                "tuned": g.as_dict(),
                "errors_percent": dict(zip(names, map(float, 100 * (g.x - true) / true))),
                "objective": g.objective,
                "evaluations": g.evaluations,
                "polished": polish.as_dict(),
                "polished_errors_percent": dict(zip(names, map(float, 100 * (polish.x - true) / true))),
                "polished_objective": polish.objective,
                "polish_evaluations": polish.evaluations,
            }
        sens2 = sensitivity_at(pool, true)
        one = Pool(setups[:1], OPERATING_SPECS, client=pool.client)
        sens1 = sensitivity_at(one, true)
        i, j = names.index("friction.coulomb"), names.index("friction.mu_coulomb")
        k, m = names.index("friction.stiction"), names.index("friction.mu_stiction")
        rep["corr_two"] = {"coulomb_mu": float(sens2.correlation[i, j]), "stiction_mu": float(sens2.correlation[k, m])}
        rep["corr_one"] = {"coulomb_mu": float(sens1.correlation[i, j]), "stiction_mu": float(sens1.correlation[k, m])}
        rep["sens_one"], rep["sens_two"] = sens1.table(), sens2.table()
        r_b = bearing_radius(fmu)
        loads = [mean_bearing_load(s, KNOWN_OPERATING) for s in setups]
        rep["mean_bearing_load_kN"] = [f / 1e3 for f in loads]
        # shifts up to 3.5 N.m: along the valley mu_c stays positive (it reaches 0 at 3.9 N.m)
        shifts = np.linspace(-3.5, 3.5, 15)
        fixed = {n: v for n, v in KNOWN_OPERATING.items() if n not in ("friction.coulomb", "friction.mu_coulomb")}
        sub = [s for s in OPERATING_SPECS if s.name in ("friction.coulomb", "friction.mu_coulomb")]
        sub = [ParamSpec(s.name, 0.0, s.upper * 10, s.unit) for s in sub]  # the lines may leave the tuning box
        curves = {}
        for label, ss in (("one", setups[:1]), ("two", setups)):
            p = Pool(ss, sub, fixed=fixed, client=pool.client)
            curves[label] = valley_curve(p, KNOWN_OPERATING, loads[0], r_b, shifts)
        rep["valley"] = {"shifts": shifts.tolist(), **{k: [c.tolist() for c in v] for k, v in curves.items()}}
    rep["wall_s"] = time.time() - t0
    plot_valley(out / "operating_valley.png", shifts, curves, loads[0], r_b, PRESSURES[0])
    return rep


def tune_fast_model(pool: Pool, start: dict[str, float]) -> dict:
    """trf on ``pool`` (the fast model, ``MODEL_FORM_SPECS``) from ``start``: tuned values, J, RMS."""
    names = pool.names
    res = run_gradient(pool, np.array([start[n] for n in names]), "trf")
    return {
        "tuned": res.as_dict(),
        "objective": res.objective,
        "evaluations": res.evaluations,
        "rms_deg": rms_deg(pool.setups[0], res.as_dict()),
    }


def run_model_form(fmu: Path, out: Path, workers: int = 2) -> dict:
    """The model-form twin and its decomposition: the fast model tuned on the data of every variant
    (``VARIANTS``), each from the data model's friction lumped onto the swivel (the swivel values
    where the seal is off)."""
    t0 = time.time()
    seal = seal_values(fmu)
    rep: dict = {"swivel": MODEL_FORM_SWIVEL, "seal": seal, "variants": {}}
    client = None
    pools = []
    try:
        for v, (_pul, on) in VARIANTS.items():
            s = model_form_setup(fmu, out, v)
            lump = lumped_friction(s, seal if on else {k: 0.0 for k in seal}, MODEL_FORM_SWIVEL)
            mid = {f"friction.{n}": float(np.mean(getattr(lump, n))) for n in ("viscous", "coulomb", "stiction")}
            pool = Pool([s], MODEL_FORM_SPECS, n_workers=workers, client=client)
            pools.append(pool)
            client = pool.client
            r = tune_fast_model(pool, mid)
            r["lumped"] = lump.__dict__
            r["start"] = mid
            r["J_at_lumped"] = float(pool.map(np.array([[mid[n] for n in pool.names]]))[0][0])
            r["rms_deg_at_lumped"] = rms_deg(s, mid)
            rep["variants"][v] = r
            if v == "pistons + seal":
                plot_model_form(out / "model_form_fit.png", s, r["tuned"], mid)
    finally:
        for p in reversed(pools):
            p.close()
    rep["wall_s"] = time.time() - t0
    return rep


def ripple_effects(fmu: Path, p_control: float = 64 * BAR, p_high: float = MODEL_FORM_PRESSURE) -> dict:
    """What the fast model leaves out, measured: (1) the time the swivel sticks in the model-form
    twin's data in ``mean`` and in ``pistons`` (same swivel friction, no seal); (2) the period mean of
    the pulsation torque and the swivel angle at a constant compensator pressure, dry friction off,
    with the swivel free (viscous 3 N.m.s/rad) and held back by a large viscous friction (1000), in
    ``mean`` and ``pistons`` (means over the last 0.4 s of 1.5 s), and the ripple's peak to peak."""
    from fmpy import read_model_description, simulate_fmu

    from .units import RPM
    from .validation.presets import PVPLUS
    from .validation.simulate import full_input_array
    from .validation.synthetic import simulate_truth

    out: dict = {"stuck_s": {}, "hold": []}
    prof = scaled_profile(fmu, p_high)
    for lab, pul in (("mean", 2), ("pistons", 4)):
        r = simulate_truth(fmu, MODEL_FORM_SWIVEL, p_high=p_high, pulsation=pul, profile=prof)
        out["stuck_s"][lab] = float(np.sum(r["swivel_state"] == 1) * np.diff(r["time"]).mean())
    md = read_model_description(str(fmu), validate=False)
    t = np.array([0.0, 1.5])
    sig = full_input_array(
        md,
        t,
        {
            "chamber_A.p_measured": np.full(2, p_control),
            "p_B": np.full(2, p_high),
            "shaft_speed": np.full(2, 1500 * RPM),
        },
    )
    for visc in (3.0, 1000.0):
        for lab, pul in (("mean", 2), ("pistons", 4)):
            r = simulate_fmu(
                str(fmu),
                stop_time=t[-1],
                output_interval=2e-4,
                input=sig,
                start_values={
                    **PVPLUS.start_values,
                    "module.pulsation": pul,
                    "friction.coulomb": 0.0,
                    "friction.stiction": 0.0,
                    "friction.viscous": visc,
                },
                output=["swivel_angle", "swivel_velocity", "torque.pulsation"],
                validate=False,
            )
            m = r["time"] > 1.1
            out["hold"].append(
                {
                    "viscous": visc,
                    "pulsation": lab,
                    "angle_deg": float(np.degrees(r["swivel_angle"][m].mean())),
                    "angle_pp_deg": float(np.degrees(np.ptp(r["swivel_angle"][m]))),
                    "velocity_rms": float(np.sqrt(np.mean(r["swivel_velocity"][m] ** 2))),
                    "moment_mean": float(r["torque.pulsation"][m].mean()),
                    "moment_pp": float(np.ptp(r["torque.pulsation"][m])),
                }
            )
    return out


# ----------------------------------------------------------------- plots
def plot_valley(path: Path, shifts: np.ndarray, curves: dict, load: float, r_b: float, p_one: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.2))
    for label, style in (("one", "-"), ("two", "--")):
        along, axis = curves[label]
        lv = "1 pressure level" if label == "one" else "2 pressure levels"
        ax.semilogy(shifts, along, "o" + style, color="C0" if label == "one" else "C2", label=f"{lv}: along the valley")
        ax.semilogy(shifts, axis, "s" + style, color="C1" if label == "one" else "C3", label=f"{lv}: T_c0 alone")
    ax.set_xlabel("shift of T_c0 from the known value [N.m]")
    ax.set_ylabel("objective J [rad^2 s]")
    ax.set_title(
        f"valley: T_c0 + mu_c r_b F const (F = {load / 1e3:.1f} kN, the mean load at {p_one / BAR:.0f} bar)",
        fontsize=9,
    )
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_model_form(path: Path, setup: SimSetup, tuned: dict[str, float], lumped: dict[str, float]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    t = setup.time
    a1.plot(t, np.degrees(setup.angle_measured), "k", lw=1, label="data: pistons + seal friction (synthetic)")
    for lab, prm, c in (("mean, tuned", tuned, "C0"), ("mean, lumped friction", lumped, "C1")):
        ev = Evaluator(setup)
        cmp = compare(setup, ev.simulate(prm))
        ev.close()
        a1.plot(t, np.degrees(cmp.angle_simulated), c, lw=1, label=lab)
        a2.plot(t, np.degrees(cmp.error), c, lw=1, label=lab)
    a1.set_ylabel("swivel angle [deg]")
    a2.set_ylabel("error [deg]")
    a2.set_xlabel("time [s]")
    a1.legend(fontsize=8)
    a2.legend(fontsize=8)
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ------------------------------------------------------------------ main
def _table_operating(rep: dict) -> str:
    rows = ["| parameter | known | tuned (trf) | error |", "|---|---|---|---|"]
    for n, v in rep["known"].items():
        rows.append(f"| `{n}` | {v:g} | {rep['tuned'][n]:.4g} | {rep['errors_percent'][n]:+.2f} % |")
    return "\n".join(rows)


def _table_model_form(rep: dict) -> str:
    rows = [
        "| data model | parameter | data model's value lumped onto the swivel (lever range) | tuned fast model "
        "| tuned / lumped mid | J tuned [rad^2 s] | RMS tuned [deg] | RMS at lumped [deg] |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for v, r in rep["variants"].items():
        for k, n in enumerate(("viscous", "coulomb", "stiction")):
            lo, hi = r["lumped"][n]
            t = r["tuned"]["friction." + n]
            mid = r["start"]["friction." + n]
            tail = (
                f"| {r['objective']:.3g} | {r['rms_deg']:.3f} | {r['rms_deg_at_lumped']:.3f} |" if k == 0 else "| | | |"
            )
            rows.append(
                f"| {v if k == 0 else ''} | `friction.{n}` | {lo:.3g} .. {hi:.3g} | {t:.4g} | {t / mid:.2f} {tail}"
            )
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(
        prog="friction_twins",
        description="Twin experiments of the friction tuning: 'operating' (operating-point friction from two "
        "pressure levels, tuned back; one level vs two) and 'model-form' (data from the pistons model with seal "
        "friction, tuned fast model). Synthetic data only; writes PNG, a Markdown table and JSON into --out.",
    )
    ap.add_argument(
        "which",
        choices=["operating", "model-form", "ripple", "all"],
        help="which twin to run; 'ripple' measures what the fast model leaves out of the pistons model "
        "(stick time, the period-mean swivel moment with the swivel free and held back)",
    )
    ap.add_argument("--fmu", type=Path, default=None, help="PVplus_360.fmu (default: FMU_DIR/PVplus_360.fmu)")
    ap.add_argument("--out", type=Path, default=BUILD_DIR / "friction_twins", help="output folder")
    ap.add_argument("--workers", type=int, default=2, help="dask worker processes (default 2)")
    ap.add_argument(
        "--ga",
        action="store_true",
        help="operating twin: also the GA (population --pop, --generations, one seed, amplitude falling to "
        "0.05 x 0.3) and a trf polish from its result",
    )
    ap.add_argument("--pop", type=int, default=30, help="GA population with --ga (default 30)")
    ap.add_argument("--generations", type=int, default=20, help="GA generations with --ga (default 20)")
    a = ap.parse_args(argv)
    fmu = a.fmu or fmu_dir() / "PVplus_360.fmu"
    a.out.mkdir(parents=True, exist_ok=True)
    if a.which in ("operating", "all"):
        ga = GASettings(pop_size=a.pop, generations=a.generations, seeds=(1,), amplitude_final=0.05) if a.ga else None
        rep = run_operating(fmu, a.out, a.workers, ga)
        (a.out / "operating.json").write_text(json.dumps(rep, indent=1))
        md = _table_operating(rep)
        (a.out / "operating.md").write_text(md + "\n")
        print(md)
        if "ga" in rep:
            g = rep["ga"]
            for lab, e, j, k in (
                ("GA", g["errors_percent"], g["objective"], g["evaluations"]),
                ("trf from the GA", g["polished_errors_percent"], g["polished_objective"], g["polish_evaluations"]),
            ):
                errs = ", ".join(f"{n.split('.')[-1]} {v:+.2f}" for n, v in e.items())
                print(f"{lab} ({k} evaluations, J {j:.4g} rad^2 s): errors % {errs}")
        print(
            f"correlation T_c0 / mu_c: one level {rep['corr_one']['coulomb_mu']:+.3f}, "
            f"two levels {rep['corr_two']['coulomb_mu']:+.3f}"
        )
        print(
            f"correlation T_s0 / mu_s: one level {rep['corr_one']['stiction_mu']:+.3f}, "
            f"two levels {rep['corr_two']['stiction_mu']:+.3f}"
        )
        print(
            f"mean bearing loads {', '.join(f'{f:.1f}' for f in rep['mean_bearing_load_kN'])} kN; "
            f"J {rep['objective']:.4g} rad^2 s, {rep['evaluations']} evaluations, {rep['wall_s']:.0f} s"
        )
    if a.which in ("model-form", "all"):
        rep = run_model_form(fmu, a.out, a.workers)
        (a.out / "model_form.json").write_text(json.dumps(rep, indent=1))
        md = _table_model_form(rep)
        (a.out / "model_form.md").write_text(md + "\n")
        print(md)
        print(f"wall time {rep['wall_s']:.0f} s")
    if a.which in ("ripple", "all"):
        rep = ripple_effects(fmu)
        (a.out / "ripple.json").write_text(json.dumps(rep, indent=1))
        print(
            f"stuck time in the model-form data: mean {rep['stuck_s']['mean']:.3f} s, "
            f"pistons {rep['stuck_s']['pistons']:.3f} s (of 2.4 s)"
        )
        print(
            "| swivel viscous [N.m.s/rad] | pulsation | angle [deg] | angle p-p [deg] | swivel rate RMS [rad/s] "
            "| mean pulsation torque [N.m] | its p-p [N.m] |"
        )
        print("|---|---|---|---|---|---|---|")
        for h in rep["hold"]:
            print(
                f"| {h['viscous']:g} | {h['pulsation']} | {h['angle_deg']:.2f} | {h['angle_pp_deg']:.3f} | "
                f"{h['velocity_rms']:.3f} | {h['moment_mean']:.1f} | {h['moment_pp']:.0f} |"
            )


if __name__ == "__main__":
    main()
