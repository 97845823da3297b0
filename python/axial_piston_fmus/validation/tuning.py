"""Auto-tuning of friction coefficients (and optionally force scaling factors).

Objective (documented in docs/validation.md):

    J(x) = sum over tests of  integral (beta_sim(t) - beta_meas(t))^2 dt   [rad^2 s]
           + w * sum_i v_i(x)^2

beta_sim is the simulated swivel angle through the target sensor's dynamics,
beta_meas the measured one (sensor static inverse, LVDT travel -> angle with
the machine's kinematics), integrated from ``weight_start`` (trapezoidal on
the data grid). ``v_i`` are the bound violations, each as a fraction of its
parameter's range (x below lower or above upper bound). The model is
evaluated at the point clipped into the bounds. The Karnopp condition
stiction >= Coulomb is a hard constraint: the GA repairs every individual
(``enforce_karnopp``), the gradient methods search over the stiction's excess
over the Coulomb friction (``UnitBox``), and ``check_bounds`` narrows the
bounds to where it can hold; the penalty term (coulomb - stiction) / range
of the stiction stays in J for points given from outside.
``w`` = ``penalty_weight`` (default 1.0 rad^2 s): one full range outside
costs as much as a 1 rad error for 1 s, far above any fit. A failed
simulation counts J = FAIL_VALUE (1e3 rad^2 s) + penalty.

Methods:
  ga        pymoo single-objective GA: population 50, offspring per
            generation 75 % of it (reproduction ratio; (mu+lambda) survival of
            the best 50), 22 generations, Gaussian mutation with probability
            25 % per variable and standard deviation 0.3 x the range, SBX
            crossover (p = 0.9, eta = 15), tournament selection; run for each
            of 3 seeds, the best run wins.
  trf       scipy.optimize.least_squares (trust-region reflective, bounds),
            a Gauss-Newton method on the residual vector, finite-difference
            Jacobian evaluated in parallel.
  L-BFGS-B, SLSQP  scipy.optimize.minimize on J with the gradient 2 J_r^T r
            from the same parallel finite-difference Jacobian.
Variables are normalised to [0, 1] over their bounds inside the optimisers.

Evaluations run on a dask.distributed cluster: a LocalCluster (processes,
one thread each) unless a scheduler address is given. Each worker keeps one
FMU instance per test (``simulate.Evaluator``), created on first use.
"""

from __future__ import annotations

import hashlib
import math
import pickle
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from .simulate import Evaluator, SimSetup, SimulationError, compare

FAIL_VALUE = 1e3


@dataclass(frozen=True)
class ParamSpec:
    name: str
    lower: float
    upper: float
    unit: str

    @property
    def range(self) -> float:
        return self.upper - self.lower


# Bounds (SI; provenance: assumed - wide ranges around the library's assumed
# friction of the PVplus 360: viscous 2 N.m.s/rad, Coulomb 15 N.m, stiction 25 N.m)
FRICTION = [
    ParamSpec("friction.viscous", 0.0, 20.0, "N.m.s/rad"),
    ParamSpec("friction.coulomb", 0.0, 60.0, "N.m"),
    ParamSpec("friction.stiction", 0.0, 90.0, "N.m"),
]
# Friction from the operating point and the setting piston's seal (assumed 0
# in the library until measured or tuned; bounds assumed, of the PVplus 360's
# order: a bearing load of some 50 kN on a 0.05 m radius)
OPERATING_FRICTION = [
    ParamSpec("friction.mu_coulomb", 0.0, 0.05, "1"),
    ParamSpec("friction.mu_stiction", 0.0, 0.05, "1"),
    ParamSpec("friction.stribeck_speed", 0.0, 0.5, "rad/s"),
    ParamSpec("setting_piston_A.seal_coulomb", 0.0, 500.0, "N"),
    ParamSpec("setting_piston_A.seal_stiction", 0.0, 800.0, "N"),
    ParamSpec("setting_piston_A.seal_viscous", 0.0, 5000.0, "N.s/m"),
]
SCALES = [
    ParamSpec(f"scale.{n}", 0.97, 1.03, "1") for n in ("setting_piston", "servo_spring", "pumping_group", "pulsation")
]


@dataclass
class GASettings:
    pop_size: int = 50
    reproduction_ratio: float = 0.75
    generations: int = 22
    mutation_prob: float = 0.25
    mutation_amplitude: float = 0.3
    seeds: tuple[int, ...] = (1, 2, 3)
    crossover_prob: float = 0.9
    crossover_eta: float = 15.0
    mutation_per: str = "individual"  # "individual": an offspring mutates with mutation_prob, then every variable;
    #                                   "variable": each variable of every offspring mutates with mutation_prob
    amplitude_final: float = 1.0  # amplitude at the last generation / at the first (1 = constant)

    @property
    def n_offsprings(self) -> int:
        return max(1, int(round(self.reproduction_ratio * self.pop_size)))

    def evaluations_per_seed(self) -> int:
        return self.pop_size + (self.generations - 1) * self.n_offsprings


@dataclass
class TuneResult:
    method: str
    names: list[str]
    x: np.ndarray  # SI
    objective: float
    evaluations: int
    wall_time: float
    history: list[dict] = field(default_factory=list)
    per_seed: list[tuple[int, np.ndarray, float]] = field(default_factory=list)
    start: np.ndarray | None = None
    message: str = ""

    def as_dict(self) -> dict[str, float]:
        return dict(zip(self.names, map(float, self.x)))


# ------------------------------------------------------------ the objective
def penalty_terms(x: np.ndarray, specs: Sequence[ParamSpec]) -> np.ndarray:
    v = []
    for xi, s in zip(x, specs):
        v.append((max(0.0, s.lower - xi) + max(0.0, xi - s.upper)) / s.range)
    names = [s.name for s in specs]
    if "friction.coulomb" in names and "friction.stiction" in names:
        c, st = x[names.index("friction.coulomb")], x[names.index("friction.stiction")]
        v.append(max(0.0, c - st) / specs[names.index("friction.stiction")].range)
    return np.array(v)


def karnopp_indices(names: Sequence[str]) -> tuple[int, int] | None:
    """(index of friction.coulomb, index of friction.stiction) when both are tuned, else None."""
    if "friction.coulomb" in names and "friction.stiction" in names:
        return list(names).index("friction.coulomb"), list(names).index("friction.stiction")
    return None


def enforce_karnopp(x: np.ndarray, names: Sequence[str]) -> np.ndarray:
    """The point with stiction >= Coulomb (the hard constraint of the Karnopp friction): a
    stiction below the Coulomb friction is raised to it. Rows of a 2-D array each."""
    ij = karnopp_indices(names)
    x = np.array(x, float, copy=True)
    if ij is not None:
        c, st = ij
        x[..., st] = np.maximum(x[..., st], x[..., c])
    return x


class UnitBox:
    """Map between the optimiser's variables u in [0, 1]^n and the parameters x, such that
    every u gives a point within the bounds with stiction >= Coulomb.

    x_i = lower_i + range_i u_i, except for the stiction when the Coulomb friction is tuned too:
    stiction = clip(coulomb + u_s (upper_s - lower_c), lower_s, upper_s) - a stiction excess over
    the Coulomb friction, never negative (needs upper_c <= upper_s, which ``check_bounds`` ensures).
    """

    def __init__(self, specs: Sequence[ParamSpec]) -> None:
        self.lo = np.array([s.lower for s in specs])
        self.hi = np.array([s.upper for s in specs])
        self.rg = self.hi - self.lo
        self.ij = karnopp_indices([s.name for s in specs])

    def to_x(self, u: np.ndarray) -> np.ndarray:
        x = self.lo + self.rg * np.asarray(u, float)
        if self.ij is not None:
            c, st = self.ij
            span = self.hi[st] - self.lo[c]
            x[st] = min(max(x[c] + u[st] * span, self.lo[st]), self.hi[st])
        return x

    def to_u(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, float)
        u = np.clip((x - self.lo) / self.rg, 0.0, 1.0)
        if self.ij is not None:
            c, st = self.ij
            xc = self.lo[c] + self.rg[c] * u[c]
            span = self.hi[st] - self.lo[c]
            u[st] = np.clip((x[st] - xc) / span, 0.0, 1.0) if span > 0 else 0.0
        return u


def check_bounds(
    specs: Sequence[ParamSpec], fixed: dict[str, float] | None = None
) -> tuple[list[ParamSpec], list[str]]:
    """Bounds narrowed to where stiction >= Coulomb can hold, with a note per change.

    Both tuned: Coulomb upper <= stiction upper, stiction lower >= Coulomb lower. One tuned, the
    other fixed at ``fixed[name]``: stiction lower >= the fixed Coulomb, or Coulomb upper <= the
    fixed stiction. ValueError when nothing is left."""
    fixed = fixed or {}
    by = {s.name: s for s in specs}
    notes = []

    def narrow(name: str, lower: float | None = None, upper: float | None = None, why: str = "") -> None:
        s = by[name]
        lo = s.lower if lower is None else max(s.lower, lower)
        hi = s.upper if upper is None else min(s.upper, upper)
        if (lo, hi) == (s.lower, s.upper):
            return
        if not lo < hi:
            raise ValueError(
                f"bounds of {name} ({s.lower:g} .. {s.upper:g} {s.unit}) leave no room for stiction >= Coulomb "
                f"({why}); widen them with --bounds"
            )
        notes.append(f"{name} bounds {s.lower:g} .. {s.upper:g} narrowed to {lo:g} .. {hi:g} {s.unit}: {why}")
        by[name] = ParamSpec(name, lo, hi, s.unit)

    c, st = "friction.coulomb", "friction.stiction"
    if c in by and st in by:
        narrow(c, upper=by[st].upper, why="a Coulomb friction above the largest stiction is infeasible")
        narrow(st, lower=by[c].lower, why="a stiction below the smallest Coulomb friction is infeasible")
    elif st in by and c in fixed:
        narrow(st, lower=fixed[c], why=f"stiction >= the fixed Coulomb friction {fixed[c]:g} N.m")
    elif c in by and st in fixed:
        narrow(c, upper=fixed[st], why=f"Coulomb friction <= the fixed stiction {fixed[st]:g} N.m")
    return [by[s.name] for s in specs], notes


def residuals_of(setups: Sequence[SimSetup], evaluators: Sequence[Evaluator], params: dict[str, float]) -> np.ndarray:
    """sqrt(trapezoid weights) * angle error of every test, concatenated: sum of squares = integral."""
    out = []
    for s, ev in zip(setups, evaluators):
        c = compare(s, ev.simulate(params))
        m = s.time >= s.weight_start
        t, e = s.time[m], c.error[m]
        w = np.zeros(len(t))
        dt = np.diff(t)
        w[:-1] += dt / 2
        w[1:] += dt / 2
        out.append(np.sqrt(w) * e)
    return np.concatenate(out)


# worker-side cache: problem key -> evaluators
_CACHE: dict[str, list[Evaluator]] = {}


def _evaluators(key: str, setups: Sequence[SimSetup], snapshot: bool) -> list[Evaluator]:
    ev = _CACHE.get(key)
    if ev is None:
        for old in _CACHE.values():
            for e in old:
                e.close()
        _CACHE.clear()
        ev = [Evaluator(s, snapshot=snapshot) for s in setups]
        _CACHE[key] = ev
    return ev


def evaluate_point(
    key: str,
    setups: Sequence[SimSetup],
    names: Sequence[str],
    specs: Sequence[ParamSpec],
    x: np.ndarray,
    fixed: dict[str, float],
    penalty_weight: float,
    snapshot: bool,
    want_residuals: bool,
) -> tuple[float, np.ndarray | None, str]:
    """(J, residuals or None, error message) at x (SI). Runs on a worker."""
    x = np.asarray(x, float)
    pen = penalty_weight * float(np.sum(penalty_terms(x, specs) ** 2))
    xc = np.clip(x, [s.lower for s in specs], [s.upper for s in specs])
    params = {**fixed, **dict(zip(names, map(float, xc)))}
    try:
        r = residuals_of(setups, _evaluators(key, setups, snapshot), params)
    except SimulationError as e:
        return FAIL_VALUE + pen, None, str(e)
    j = float(r @ r) + pen
    return j, (r if want_residuals else None), ""


class Pool:
    """Parallel evaluation of objective points on dask.distributed."""

    def __init__(
        self,
        setups: Sequence[SimSetup],
        specs: Sequence[ParamSpec],
        fixed: dict[str, float] | None = None,
        penalty_weight: float = 1.0,
        scheduler: str | None = None,
        n_workers: int = 2,
        snapshot: bool = False,
        client: Any = None,
        quiet: bool = False,
    ):
        from dask.distributed import Client, LocalCluster

        self.setups = list(setups)
        self.specs = list(specs)
        self.names = [s.name for s in specs]
        self.fixed = dict(fixed or {})
        self.penalty_weight = penalty_weight
        self.snapshot = snapshot
        self.evaluations = 0
        self.failures: list[str] = []
        self._own = client is None
        self.cluster = None
        if client is not None:
            self.client = client
        elif scheduler:
            self.client = Client(scheduler)
            _upload_package(self.client)
        else:
            self.cluster = LocalCluster(
                n_workers=n_workers, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=40
            )
            self.client = Client(self.cluster)
        self.key = (
            hashlib.sha1(pickle.dumps((self.setups, self.names, sorted(self.fixed.items()), snapshot))).hexdigest()[:16]
            + f"{time.time_ns()}"
        )
        self._setups_f = self.client.scatter(self.setups, broadcast=True)
        self.n_workers = len(self.client.scheduler_info().get("workers", {})) or n_workers

    def map(self, X: np.ndarray, want_residuals: bool = False) -> list[tuple[float, np.ndarray | None, str]]:
        futs = self.client.map(
            evaluate_point,
            [self.key] * len(X),
            [self._setups_f] * len(X),
            [self.names] * len(X),
            [self.specs] * len(X),
            list(np.asarray(X, float)),
            [self.fixed] * len(X),
            [self.penalty_weight] * len(X),
            [self.snapshot] * len(X),
            [want_residuals] * len(X),
            pure=False,
        )
        out = self.client.gather(futs)
        self.evaluations += len(X)
        for _, _, msg in out:
            if msg:
                self.failures.append(msg)
        return out

    def close(self) -> None:
        if self._own:
            self.client.close()
            if self.cluster is not None:
                self.cluster.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _upload_package(client: Any) -> None:
    """Make this package importable on the workers of an external cluster."""
    import tempfile
    import zipfile

    pkg = Path(__file__).resolve().parents[1]
    z = Path(tempfile.mkdtemp()) / f"{pkg.name}.zip"
    with zipfile.ZipFile(z, "w") as f:
        for p in pkg.rglob("*.py"):
            f.write(p, Path(pkg.name) / p.relative_to(pkg))
    client.upload_file(str(z))


# --------------------------------------------------------------- progress
class Progress:
    def __init__(self, stream: TextIO = sys.stdout, label: str = "") -> None:
        self.stream = stream
        self.t0 = time.time()
        self.label = label

    def line(self, text: str) -> None:
        print(f"{self.label}{text}", file=self.stream, flush=True)


# -------------------------------------------------------------------- GA
def run_ga(
    pool: Pool,
    settings: GASettings = GASettings(),
    progress: Progress | None = None,
    start: np.ndarray | None = None,
) -> TuneResult:
    """The GA; ``start`` (SI), when given, is one individual of the first generation, so the
    elitist survival can never end worse than it. Every individual is repaired to stiction >=
    Coulomb before it is evaluated (a hard constraint, not a penalty): where the Coulomb friction
    is the larger, the two values swap."""
    from pymoo.algorithms.soo.nonconvex.ga import GA
    from pymoo.core.callback import Callback
    from pymoo.core.problem import Problem
    from pymoo.core.repair import Repair
    from pymoo.core.sampling import Sampling
    from pymoo.operators.crossover.sbx import SBX
    from pymoo.operators.mutation.gauss import GaussianMutation
    from pymoo.operators.sampling.rnd import FloatRandomSampling
    from pymoo.optimize import minimize

    specs = pool.specs
    xl = np.array([s.lower for s in specs])
    xu = np.array([s.upper for s in specs])
    names = pool.names

    class _Karnopp(Repair):
        # reflection about the line stiction = Coulomb (swap the two where Coulomb is larger):
        # the infeasible triangle maps onto the feasible one, so the population keeps its spread
        # (a projection onto the line would crowd it there)
        def _do(self, problem: Any, X: np.ndarray, **kwargs: Any) -> np.ndarray:
            X = np.array(X, float, copy=True)
            ij = karnopp_indices(names)
            if ij is not None:
                c, st = ij
                bad = X[:, c] > X[:, st]
                X[bad, c], X[bad, st] = X[bad, st], X[bad, c]
            return enforce_karnopp(np.clip(X, xl, xu), names)

    class _WithStart(Sampling):
        def _do(self, problem: Any, n_samples: int, **kwargs: Any) -> np.ndarray:
            X = FloatRandomSampling()._do(problem, n_samples, **kwargs)
            if start is not None:
                X[0] = np.clip(np.asarray(start, float), xl, xu)
            return X

    class _P(Problem):
        def __init__(self):
            super().__init__(n_var=len(specs), n_obj=1, xl=xl, xu=xu)

        def _evaluate(self, X: np.ndarray, out: dict, *args: Any, **kwargs: Any) -> None:
            out["F"] = np.array([[j] for j, _, _ in pool.map(X)])

    t0 = time.time()
    history: list[dict] = []
    per_seed = []
    best_x, best_f = None, math.inf
    ev0 = pool.evaluations
    for seed in settings.seeds:
        ts = time.time()
        e_start = pool.evaluations

        class _CB(Callback):
            # this seed's start time and evaluation count, bound now
            def __init__(self, seed: int = seed, ts: float = ts, e_start: int = e_start) -> None:
                super().__init__()
                self.seed, self.ts, self.e_start = seed, ts, e_start

            def notify(self, algorithm: Any) -> None:
                seed = self.seed
                opt = algorithm.opt[0]
                el = time.time() - self.ts
                n = pool.evaluations - self.e_start
                rec = {
                    "seed": seed,
                    "generation": algorithm.n_gen,
                    "evaluations": n,
                    "best": float(opt.F[0]),
                    "x": opt.X.tolist(),
                    "wall": el,
                }
                history.append(rec)
                if progress:
                    xs = "  ".join(f"{nm.split('.')[-1]}={v:.4g}" for nm, v in zip(pool.names, opt.X))
                    progress.line(
                        f"seed {seed} gen {algorithm.n_gen:3d}/{settings.generations}  evals {n:5d}  "
                        f"best J = {opt.F[0]:.5g} rad^2 s  ({xs})  {n / max(el, 1e-9):.1f} evals/s"
                    )

        if settings.mutation_per == "individual":
            mut = GaussianMutation(sigma=settings.mutation_amplitude, prob=settings.mutation_prob, prob_var=1.0)
        else:
            mut = GaussianMutation(sigma=settings.mutation_amplitude, prob=1.0, prob_var=settings.mutation_prob)
        alg = GA(
            pop_size=settings.pop_size,
            n_offsprings=settings.n_offsprings,
            crossover=SBX(prob=settings.crossover_prob, eta=settings.crossover_eta),
            mutation=mut,
            sampling=_WithStart(),
            repair=_Karnopp(),
            eliminate_duplicates=True,
        )
        cb = _CB()
        if settings.amplitude_final != 1.0:
            base_notify = cb.notify

            def notify(algorithm: Any, _base: Any = base_notify) -> None:
                _base(algorithm)
                frac = min(1.0, algorithm.n_gen / max(1, settings.generations - 1))
                from pymoo.core.variable import Real

                # the algorithm works on a copy of the operators: change the one it uses
                algorithm.mating.mutation.sigma = Real(
                    settings.mutation_amplitude * (1 + (settings.amplitude_final - 1) * frac),
                    bounds=(0.0, 1.0),
                    strict=(0.0, 1.0),
                )

            cb.notify = notify
        res = minimize(_P(), alg, ("n_gen", settings.generations), seed=seed, callback=cb, verbose=False)
        f = float(res.F[0])
        per_seed.append((seed, enforce_karnopp(np.array(res.X, float), names), f))
        if f < best_f:
            best_x, best_f = enforce_karnopp(np.array(res.X, float), names), f
    return TuneResult(
        "ga",
        pool.names,
        best_x,
        best_f,
        pool.evaluations - ev0,
        time.time() - t0,
        history,
        per_seed,
        message=f"GA {settings.pop_size} x {settings.generations}, offspring {settings.n_offsprings}/gen, "
        f"mutation p = {settings.mutation_prob:g} per {settings.mutation_per}, sigma = "
        f"{settings.mutation_amplitude:g} range (x {settings.amplitude_final:g} at the end), "
        f"seeds {', '.join(map(str, settings.seeds))}",
    )


# --------------------------------------------------------------- gradient
def fd_jacobian(
    pool: Pool, z: np.ndarray, r0: np.ndarray | None, h: float, to_x: Any = None
) -> tuple[np.ndarray, np.ndarray, float]:
    """Forward (backward at the upper bound) differences in normalised variables, all points in parallel.

    ``to_x`` maps the normalised variables to parameters (default: linear over the bounds).
    Returns (residuals at z, Jacobian dr/dz, J at z)."""
    specs = pool.specs
    lo = np.array([s.lower for s in specs])
    rg = np.array([s.range for s in specs])
    if to_x is None:

        def to_x(p: np.ndarray) -> np.ndarray:
            return lo + rg * p

    pts = [z]
    steps = []
    for j in range(len(z)):
        hj = h if z[j] + h <= 1.0 else -h
        zj = z.copy()
        zj[j] += hj
        pts.append(zj)
        steps.append(hj)
    res = pool.map(np.array([to_x(p) for p in pts]), want_residuals=True)
    if res[0][1] is None:
        raise SimulationError(f"simulation failed at the current point: {res[0][2]}")
    r0 = res[0][1]
    jac = np.zeros((len(r0), len(z)))
    for j, (_f, rj, msg) in enumerate(res[1:]):
        if rj is None:
            raise SimulationError(f"simulation failed in the finite-difference step of {pool.names[j]}: {msg}")
        jac[:, j] = (rj - r0) / steps[j]
    return r0, jac, res[0][0]


def run_gradient(
    pool: Pool,
    x0: np.ndarray,
    method: str = "trf",
    fd_step: float = 0.01,
    max_iter: int = 30,
    progress: Progress | None = None,
) -> TuneResult:
    from scipy.optimize import least_squares, minimize

    box = UnitBox(pool.specs)
    z0 = box.to_u(enforce_karnopp(np.asarray(x0, float), pool.names))
    t0 = time.time()
    ev0 = pool.evaluations
    history: list[dict] = []
    cache: dict[bytes, tuple[np.ndarray, np.ndarray, float]] = {}

    def at(z: np.ndarray):
        k = np.round(z, 12).tobytes()
        if k not in cache:
            cache.clear()
            cache[k] = fd_jacobian(pool, np.array(z, float), None, fd_step, to_x=box.to_x)
            r, jac, f = cache[k]
            history.append(
                {
                    "iteration": len(history),
                    "evaluations": pool.evaluations - ev0,
                    "best": f,
                    "x": box.to_x(z).tolist(),
                    "wall": time.time() - t0,
                }
            )
            if progress:
                xs = "  ".join(f"{nm.split('.')[-1]}={v:.4g}" for nm, v in zip(pool.names, box.to_x(z)))
                el = time.time() - t0
                progress.line(
                    f"{method} step {len(history):3d}  evals {pool.evaluations - ev0:5d}  J = {f:.5g} "
                    f"rad^2 s  ({xs})  {(pool.evaluations - ev0) / max(el, 1e-9):.1f} evals/s"
                )
        return cache[k]

    if method == "trf":
        res = least_squares(
            lambda z: at(z)[0],
            z0,
            jac=lambda z: at(z)[1],
            bounds=(0.0, 1.0),
            method="trf",
            x_scale=1.0,
            max_nfev=max_iter,
            xtol=1e-4,
            ftol=1e-6,
            gtol=1e-8,
        )
        z, msg = res.x, res.message
    elif method in ("L-BFGS-B", "SLSQP"):
        cons = ()
        res = minimize(
            lambda z: (at(z)[2], 2 * at(z)[1].T @ at(z)[0]),
            z0,
            jac=True,
            method=method,
            bounds=[(0.0, 1.0)] * len(z0),
            constraints=cons,
            options={"maxiter": max_iter} | ({"ftol": 1e-12} if method == "SLSQP" else {"ftol": 1e-10}),
        )
        z, msg = res.x, str(res.message)
    else:
        raise ValueError(f"gradient method '{method}' unknown; choose trf, L-BFGS-B, SLSQP")
    x = box.to_x(z)
    f = float(pool.map(np.array([x]))[0][0])
    return TuneResult(
        method,
        pool.names,
        x,
        f,
        pool.evaluations - ev0,
        time.time() - t0,
        history,
        start=np.asarray(x0, float),
        message=f"{method}: {msg}",
    )


def run_multistart(
    pool: Pool,
    starts: Sequence[np.ndarray],
    method: str = "trf",
    fd_step: float = 0.01,
    max_iter: int = 30,
    progress: Progress | None = None,
) -> TuneResult:
    """The gradient method from each start point; the lowest objective wins (a local method made
    more global: the Karnopp friction makes J multimodal). ``per_seed`` lists (start index, x, J)."""
    t0 = time.time()
    ev0 = pool.evaluations
    runs = [run_gradient(pool, np.asarray(x0, float), method, fd_step, max_iter, progress) for x0 in starts]
    k_best = int(np.argmin([r.objective for r in runs]))
    best = runs[k_best]
    best.per_seed = [(k, r.x, r.objective) for k, r in enumerate(runs)]
    best.evaluations = pool.evaluations - ev0
    best.wall_time = time.time() - t0
    best.message = f"{method} from {len(starts)} start points, best from start {k_best + 1}: {best.message}"
    return best
