"""Simulation of a machine FMU against a measured test (fmpy).

``build_setup`` turns a preprocessed test into a picklable ``SimSetup``: the
FMU, the input signals as an fmpy input array (structured, 'time' + one field
per FMU input, SI), the start values, the communication step (= output
interval, co-simulation) and the measured target converted to the swivel
angle. ``Evaluator`` keeps one FMU instance per process and runs it again
with other parameters (fmi2Reset between runs) - the expensive part of
loading is done once. With ``snapshot=True`` the evaluator stores the FMU
state at the end of the warm-up (the hold before the first step) and starts
later runs from it, after checking that the warm-up does not depend on the
tuned parameters.

The swivel-angle objective needs the measured target as an angle. The angle
sensor (C24) gives it directly; the LVDT (PVplus) gives the setting-piston
travel, converted through the machine's own kinematics: ``kinematic_map``
strokes the FMU slowly from max to min once and tabulates travel vs angle.
"""

from __future__ import annotations

import itertools
import os
import shutil
import tempfile
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .data import MeasuredTest
from .presets import Preset
from .sensors import Sensor

TORQUES = [
    "torque.setting_piston",
    "torque.servo_spring",
    "torque.pumping_group",
    "torque.pulsation",
    "torque.friction",
    "torque.stop_reaction",
    "torque.resultant",
]
PULSATION = {"off": 1, "mean": 2, "table": 3, "pistons": 4}


class SimulationError(RuntimeError):
    pass


@dataclass
class SimSetup:
    fmu: str
    preset: Preset
    test_name: str
    time: np.ndarray  # output grid (uniform), s
    inputs: dict[str, np.ndarray]  # FMU input name -> SI values on ``time``
    start_values: dict[str, float]
    step: float
    tolerance: float
    sensor: Sensor
    target_measured: np.ndarray  # target in its physical unit (sensor static inverse applied), on ``time``
    angle_measured: np.ndarray | None  # measured swivel angle [rad] on ``time`` (None until the map is known)
    kin_map: tuple[np.ndarray, np.ndarray] | None = None  # (travel [m], angle [rad]) sorted by travel
    controller_fmu: str | None = None
    weight_start: float = 0.0  # s, objective counts from here
    preprocessing: object | None = (
        None  # PreprocessSettings of the data: the same target filter is applied to the simulation
    )
    outputs: list[str] = field(default_factory=list)

    @property
    def stop(self) -> float:
        return float(self.time[-1])

    def input_array(self) -> np.ndarray:
        dt = [("time", np.float64)] + [(k, np.float64) for k in self.inputs]
        a = np.zeros(len(self.time), dtype=dt)
        a["time"] = self.time
        for k, v in self.inputs.items():
            a[k] = v
        return a


def full_input_array(md: Any, time: np.ndarray, inputs: dict[str, np.ndarray]) -> np.ndarray:
    """fmpy input array with every Real input of the FMU: the given signals, the
    others held at their start values (so fmpy does not warn about them)."""
    names = [v.name for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
    a = np.zeros(len(time), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    a["time"] = time
    for v in md.modelVariables:
        if v.name in names:
            a[v.name] = inputs[v.name] if v.name in inputs else float(v.start or 0.0)
    return a


def fmu_path(fmu_dir: str | Path, name: str) -> Path:
    p = Path(fmu_dir) / name
    if not p.is_file():
        raise FileNotFoundError(
            f"FMU {p} not found (FMU_DIR = {fmu_dir}); build it with 'cargo xtask build-fmus' "
            f"or point FMU_DIR / --fmu-dir at a folder that has it"
        )
    return p


def machine_inputs(test: MeasuredTest) -> dict[str, np.ndarray]:
    """FMU input signals of the machine from a test's channels (SI)."""
    pre, c = test.preset, test.channels
    n = len(test.time)

    def get(name: str) -> np.ndarray:
        if name in c:
            return c[name]
        d = pre.channel(name).default
        return np.full(n, d if d is not None else np.nan)

    high, low = get("p_high"), get("p_low")
    ins = {"shaft_speed": get("shaft_speed"), "p_case": get("p_case")}
    if test.high_pressure_port == "B":
        ins["p_B"], ins["p_A"] = high, low
    else:
        ins["p_A"], ins["p_B"] = high, low
    if pre.name == "pvplus":
        ins["chamber_A.p_measured"] = get("p_control")
    elif pre.name == "c24_d1fb":
        ins["valve.p_supply"] = c["p_supply"] if "p_supply" in c else high
        ins["valve.p_tank"] = get("p_tank")
        ins["_command"] = c["solenoid_current"]  # the D1FB's 'command' (normalised), not a machine input
    return ins


def build_setup(
    test: MeasuredTest,
    fmu_dir: str | Path,
    pulsation: str = "mean",
    tolerance: float = 1e-6,
    extra_start_values: dict[str, float] | None = None,
    weight_start: float = 0.0,
    fmu: str | Path | None = None,
) -> SimSetup:
    """A simulation of ``test`` (already preprocessed onto a uniform grid)."""
    d = np.diff(test.time)
    if not np.allclose(d, d[0], rtol=1e-6, atol=1e-12):
        raise ValueError(f"{test.path}: the time grid is not uniform; preprocess (resample) first")
    pre = test.preset
    path = Path(fmu) if fmu else fmu_path(fmu_dir, pre.fmu)
    if not path.is_file():
        raise FileNotFoundError(f"FMU {path} not found")
    sv = dict(pre.start_values)
    if pulsation not in PULSATION:
        raise ValueError(f"pulsation '{pulsation}' unknown; choose {', '.join(PULSATION)}")
    sv["module.pulsation"] = PULSATION[pulsation]
    sv.update(extra_start_values or {})
    target = test.sensor.static_inverse(test.target)
    ctrl = None
    if pre.controller_fmu:
        ctrl = str(fmu_path(Path(fmu_dir) if fmu_dir else path.parent, pre.controller_fmu))
    s = SimSetup(
        str(path),
        pre,
        test.name,
        test.time - test.time[0],
        machine_inputs(test),
        sv,
        float(d[0]),
        tolerance,
        test.sensor,
        target,
        None,
        None,
        ctrl,
        weight_start,
        test.preprocessing,
    )
    s.outputs = ["swivel_angle", "swivel_velocity", "setting_piston_A.position", "swivel_state"] + TORQUES
    if pre.target_output == "swivel_angle":
        s.angle_measured = target
    else:
        s.kin_map = kinematic_map(str(path), sv)
        s.angle_measured = travel_to_angle(s.kin_map, target)
    if pre.name == "pvplus":
        # start where the measurement starts (max angle unless the LVDT says otherwise)
        a0 = float(np.median(s.angle_measured[: max(1, int(0.01 / s.step))]))
        bmax = s.kin_map[1].max() if s.kin_map else None
        if bmax is not None and abs(a0 - bmax) > 0.005 * np.ptp(s.kin_map[1]):
            s.start_values.setdefault("swivel.beta_start", a0)
    return s


_KIN_CACHE: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}


def kinematic_map(fmu: str, start_values: dict[str, float]) -> tuple[np.ndarray, np.ndarray]:
    """Setting-piston travel vs swivel angle of the machine, from a slow stroke max -> min.

    Only geometry matters (quasi-static, no pulsation): the travel and the
    angle are read at the same instants. Cached per FMU.
    """
    key = (fmu, tuple(sorted((k, v) for k, v in start_values.items() if not k.startswith(("friction", "scale")))))
    if key in _KIN_CACHE:
        return _KIN_CACHE[key]
    from fmpy import read_model_description, simulate_fmu

    t = np.array([0.0, 4.0])
    sig = full_input_array(
        read_model_description(fmu),
        t,
        {"chamber_A.p_measured": np.array([1e5, 400e5]), "p_B": np.array([200e5, 200e5])},
    )
    sv = {
        k: v
        for k, v in start_values.items()
        if k.startswith(("module.control_mode", "swivel.", "setting_piston")) and k != "swivel.beta_start"
    }
    sv["module.pulsation"] = 1
    r = simulate_fmu(
        fmu,
        stop_time=t[-1],
        output_interval=2e-3,
        input=sig,
        start_values=sv,
        output=["swivel_angle", "setting_piston_A.position"],
        relative_tolerance=1e-8,
    )
    x, a = r["setting_piston_A.position"], r["swivel_angle"]
    o = np.argsort(x)
    x, a = x[o], a[o]
    keep = np.concatenate([[True], np.diff(x) > 1e-9])
    x, a = x[keep], a[keep]
    if np.ptp(a) < 0.01 or np.any(np.diff(a) > 1e-9) and np.any(np.diff(a) < -1e-9):
        raise SimulationError(
            f"{fmu}: the travel-angle map from a slow stroke is not monotonic or does not span "
            f"the angle range ({np.degrees(a.min()):.2f} .. {np.degrees(a.max()):.2f} deg)"
        )
    _KIN_CACHE[key] = (x, a)
    return x, a


def travel_to_angle(kin: tuple[np.ndarray, np.ndarray], travel: np.ndarray) -> np.ndarray:
    x, a = kin
    lo, hi = x[0], x[-1]
    span = hi - lo
    y = np.asarray(travel, float)
    if np.any(y < lo - 0.05 * span) or np.any(y > hi + 0.05 * span):
        warnings.warn(
            f"measured travel {y.min() * 1e3:.2f} .. {y.max() * 1e3:.2f} mm reaches beyond the machine's "
            f"stroke {lo * 1e3:.2f} .. {hi * 1e3:.2f} mm by more than 5 %: check the LVDT gain/offset",
            stacklevel=2,
        )
    # linear extrapolation at the ends (the noise around the end stops)
    sl0 = (a[1] - a[0]) / (x[1] - x[0])
    sl1 = (a[-1] - a[-2]) / (x[-1] - x[-2])
    out = np.interp(y, x, a)
    out = np.where(y < lo, a[0] + sl0 * (y - lo), out)
    return np.where(y > hi, a[-1] + sl1 * (y - hi), out)


# ------------------------------------------------------------------ evaluator
# fmpy's native logger proxy (fmpy.logging.addLoggerProxy: it formats the FMU's variadic message)
# keeps ONE target per process: each call replaces it with the logger of the struct it is given,
# and every FMU instantiated with a proxied struct logs through that target -- fmpy's default
# callbacks (FMU2Slave.instantiate(), simulate_ssp) among them. A logger thunk per Evaluator left
# that target dangling once the Evaluator was collected (a reference cycle through its closure made
# that happen at some later gc), and the next message of any FMU in the process jumped into freed
# memory: the segfault in fmi2DoStep of simulate_ssp after the twin tests. So the process has one
# dispatcher, created once and never freed: it gives each Evaluator's messages to that Evaluator's
# log (found by the componentEnvironment it instantiated with) and the rest to fmpy's printer.
_LOGS: dict[int, list[tuple[int, str]]] = {}  # componentEnvironment -> the live Evaluator's log
_LOG_KEYS = itertools.count(1)  # never 0: fmpy's default callbacks pass a NULL environment
_LOGGER: Any = None  # the dispatcher's ctypes thunk; module-level, so it lives as long as the process


def _process_logger() -> Any:
    global _LOGGER
    if _LOGGER is None:
        from fmpy.fmi1 import printLogMessage
        from fmpy.fmi2 import fmi2CallbackLoggerTYPE

        def _dispatch(env: int | None, instance: bytes, status: int, category: bytes, message: bytes) -> None:
            log = _LOGS.get(env or 0)
            if log is None:  # an FMU that is not an Evaluator's: what fmpy's proxy did before
                printLogMessage(env, instance, status, category, message)
                return
            log.append((int(status), message.decode("utf-8", "replace")))
            del log[:-50]

        _LOGGER = fmi2CallbackLoggerTYPE(_dispatch)
    return _LOGGER


class Evaluator:
    """One FMU instance, run again and again with other parameters."""

    def __init__(self, setup: SimSetup, snapshot: bool = False):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.setup = setup
        self.runs = 0
        if setup.controller_fmu:
            self.fmu = None  # co-simulation path: CoSim per run
            self.snapshot_enabled = False
            return
        self.tmp = tempfile.mkdtemp(prefix="valid_")
        self.unzip = extract(setup.fmu, self.tmp)
        self.md = read_model_description(self.unzip, validate=False)
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzip,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=f"eval{os.getpid()}",
        )
        self.log: list[tuple[int, str]] = []  # FMU log messages (status, text), last 50
        self.fmu.instantiate(callbacks=self._callbacks())
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.input = full_input_array(self.md, setup.time, setup.inputs)
        self._fresh = True
        self.snapshot_enabled = snapshot
        self._state = None
        self._t_snap = None

    def _callbacks(self):
        """FMU logger that keeps the messages instead of printing them (the FMU reports
        discarded steps as warnings; they are kept in ``self.log`` and counted). The logger
        is the process's one dispatcher (``_process_logger``); the instance is told apart by
        the ``componentEnvironment`` the FMU passes back with each message."""
        from ctypes import byref

        from fmpy.fmi2 import (
            calloc,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            free,
        )
        from fmpy.logging import addLoggerProxy

        self._env = next(_LOG_KEYS)
        _LOGS[self._env] = self.log
        cb = fmi2CallbackFunctions()
        cb.logger = _process_logger()
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        cb.componentEnvironment = self._env
        addLoggerProxy(byref(cb))  # fmpy's process-wide proxy target becomes the dispatcher (never freed)
        self._cb = cb  # keep alive
        return cb

    def close(self) -> None:
        if getattr(self, "fmu", None) is not None:
            try:
                if self._state is not None:
                    self.fmu.freeFMUState(self._state)
                self.fmu.freeInstance()
            except Exception:
                pass
            self.fmu = None
            _LOGS.pop(getattr(self, "_env", None), None)
            shutil.rmtree(self.tmp, ignore_errors=True)

    def __del__(self):
        self.close()

    def _run_fmpy(
        self, start_values: dict[str, float], t0: float, stop: float, state: Any = None, terminate: bool = True
    ) -> Any:
        from fmpy import simulate_fmu

        s = self.setup
        kw = dict(
            model_description=self.md,
            fmu_instance=self.fmu,
            start_time=t0,
            stop_time=stop,
            output_interval=s.step,
            input=self.input,
            output=s.outputs,
            relative_tolerance=s.tolerance,
            validate=False,
            terminate=terminate,
            set_stop_time=terminate,
        )
        if state is None:
            if not self._fresh:
                self.fmu.reset()
            self._fresh = False
            return simulate_fmu(self.unzip, start_values=start_values, **kw)
        # the instance stays in step mode (never terminated): restore the state, set the tunable parameters
        self.fmu.setFMUstate(state)
        names = list(start_values)
        self.fmu.setReal([self.vr[n] for n in names], [float(start_values[n]) for n in names])
        return simulate_fmu(self.unzip, initialize=False, **kw)

    def _warmup_end(self) -> float | None:
        """End of the hold before the first change of the step channel's input."""
        s = self.setup
        x = next(iter(v for k, v in s.inputs.items() if k in ("chamber_A.p_measured",)), None)
        if x is None:
            return None
        thr = 0.02 * np.ptp(x)
        k = np.flatnonzero(np.abs(x - x[0]) > thr)
        if not k.size:
            return None
        t = s.time[k[0]] - 0.02
        n = int(np.floor(t / s.step))
        return n * s.step if n > 10 else None

    def _prepare_snapshot(self, params: dict[str, float]) -> None:
        self.snapshot_enabled = False
        tw = self._warmup_end()
        if tw is None:
            return
        s = self.setup
        tunable = [n for n in params]
        ref = None
        for scale in (1.0, 1.7):
            sv = {**s.start_values, **{k: v * scale for k, v in params.items()}}
            r = self._run_fmpy(sv, 0.0, tw)
            y = np.array([r[n][-1] for n in ("swivel_angle", "swivel_velocity")])
            if ref is None:
                ref = y
            elif np.max(np.abs(y - ref)) > 1e-9:
                return  # warm-up depends on the parameters: run every evaluation from t = 0
        # state at tw with any parameters; keep it (instance left in step mode)
        r = self._run_fmpy({**s.start_values, **params}, 0.0, tw, terminate=False)
        self._head = r
        self._state = self.fmu.getFMUstate()
        self._t_snap = tw
        self.snapshot_enabled = bool(tunable)

    def simulate(self, params: dict[str, float]) -> np.ndarray:
        """Structured array of the outputs on the setup's grid with ``params`` (SI) set."""
        s = self.setup
        self.runs += 1
        if s.controller_fmu:
            return simulate_with_controller(s, params)
        try:
            if self.snapshot_enabled and self._state is None:
                self._prepare_snapshot(params)
            if self._state is not None and self.snapshot_enabled:
                tail = self._run_fmpy(params, self._t_snap, s.stop, state=self._state, terminate=False)
                r = np.concatenate([self._head[:-1], tail])
            else:
                r = self._run_fmpy({**s.start_values, **params}, 0.0, s.stop)
        except Exception as e:
            raise SimulationError(
                f"{Path(s.fmu).name} on '{s.test_name}' with {', '.join(f'{k}={v:g}' for k, v in params.items())}: {e}"
            ) from e
        if len(r) != len(s.time):
            r2 = np.zeros(len(s.time), dtype=r.dtype)
            for n in r.dtype.names:
                r2[n] = np.interp(s.time, r["time"], r[n])
            r = r2
        return r


def simulate_with_controller(s: SimSetup, params: dict[str, float]) -> np.ndarray:
    """C24 + D1FB through cosim's CoSim (valve areas -> machine, chamber pressures -> valve)."""
    from scipy.interpolate import interp1d

    from ..cosim import CoSim

    conns = [f"valve.valve.area_{e} -> machine.valve.area_{e}" for e in ("PA", "AT", "PB", "BT")]
    conns += ["machine.chamber_A.pressure -> valve.p_A", "machine.chamber_B.pressure -> valve.p_B"]
    pars = {f"machine.{k}": v for k, v in {**s.start_values, **params}.items()}
    t = s.time
    fn = {}
    for k, v in s.inputs.items():
        fn[f"machine.{k}"] = interp1d(t, v, bounds_error=False, fill_value=(v[0], v[-1]))
    fn["valve.command"] = interp1d(
        t, s.inputs["_command"], bounds_error=False, fill_value=(s.inputs["_command"][0], s.inputs["_command"][-1])
    )
    fn["valve.p_P"] = fn["machine.valve.p_supply"]
    fn["valve.p_T"] = fn["machine.valve.p_tank"]
    fn.pop("machine._command")
    rec = [f"machine.{o}" for o in s.outputs]
    with CoSim({"machine": s.fmu, "valve": s.controller_fmu}, conns, pars, step=s.step, tolerance=s.tolerance) as sim:
        res = sim.run(s.stop, record=rec, inputs={k: (lambda tt, f=f: float(f(tt))) for k, f in fn.items()})
    out = np.zeros(len(res["time"]), dtype=[("time", np.float64)] + [(o, np.float64) for o in s.outputs])
    out["time"] = res["time"]
    for o in s.outputs:
        out[o] = res[f"machine.{o}"]
    if len(out) != len(t):
        o2 = np.zeros(len(t), dtype=out.dtype)
        for n in out.dtype.names:
            o2[n] = np.interp(t, out["time"], out[n])
        out = o2
    return out


@dataclass
class Comparison:
    time: np.ndarray
    angle_measured: np.ndarray  # rad
    angle_simulated: np.ndarray  # rad, through the sensor dynamics
    error: np.ndarray  # simulated - measured, rad
    target_measured: np.ndarray  # physical unit of the target (m or rad)
    target_simulated: np.ndarray
    result: np.ndarray  # raw FMU outputs


def compare(setup: SimSetup, result: np.ndarray) -> Comparison:
    t = setup.time
    out = setup.preset.target_output
    from .preprocess import apply_target_filter

    sim_target = apply_target_filter(t, setup.sensor.dynamics(t, result[out]), setup.preprocessing, setup.preset.target)
    if setup.kin_map is not None:
        ang = travel_to_angle(setup.kin_map, sim_target)
    else:
        ang = sim_target
    return Comparison(
        t, setup.angle_measured, ang, ang - setup.angle_measured, setup.target_measured, sim_target, result
    )
