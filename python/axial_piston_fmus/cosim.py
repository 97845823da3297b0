"""A small fixed-step co-simulation master for FMI 2.0 Co-Simulation FMUs (fmpy).

FMUs are wired by variable name: a connection ``pump.Q_B -> line.Q_in_1``
copies an output of one FMU instance to an input of another at every
communication point. A source may carry a gain (``-pump.Q_B``,
``0.5*pump.Q_B``); several connections into the same input are added.

Algorithm (per communication step of fixed size h, inputs held over a step):
  1. time-dependent inputs given by the caller are set;
  2. exchange: every connection is evaluated and the destination inputs set,
     repeated until no value changes (outputs with direct feed-through follow
     their inputs, so chains through several FMUs settle; at most one pass
     per FMU plus one - an algebraic loop that does not settle is reported);
  3. every FMU does fmi2DoStep(t, h): Jacobi (default) all with the inputs
     of time t; Gauss-Seidel (``order=[...]``) one after the other in the
     given order, each with the outputs at t + h of those stepped before it
     in this step (exchanged as in 2, into the FMUs not yet stepped) and at
     t of the others;
  4. recorded variables are read at t + h.

Use it from Python (``CoSim``) or from the command line (``--help``).
"""

from __future__ import annotations

import argparse
import difflib
import math
import re
import shutil
import sys
import tempfile
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from .plots import write_csv

__all__ = ["CoSim", "Connection", "parse_connection", "piecewise_linear", "main"]

_SOURCE = re.compile(r"^\s*(?P<sign>[-+])?\s*(?:(?P<gain>[0-9.eE+-]+)\s*\*\s*)?(?P<ref>[A-Za-z_][\w]*\.[^\s]+)\s*$")


@dataclass(frozen=True)
class Connection:
    """``gain * src_fmu.src_var -> dst_fmu.dst_var``."""

    src_fmu: str
    src_var: str
    dst_fmu: str
    dst_var: str
    gain: float = 1.0

    def __str__(self) -> str:
        g = "" if self.gain == 1.0 else ("-" if self.gain == -1.0 else f"{self.gain}*")
        return f"{g}{self.src_fmu}.{self.src_var} -> {self.dst_fmu}.{self.dst_var}"


def did_you_mean(name: str, choices: Iterable[str]) -> str:
    """' (did you mean 'x'?)' for the closest of ``choices`` (difflib), or variables that end the
    same way; '' when nothing is close."""
    choices = list(choices)
    close = difflib.get_close_matches(name, choices, n=3, cutoff=0.75)
    if not close:
        tail = name.split(".")[-1]
        close = [c for c in choices if c.split(".")[-1] == tail][:3]
    if not close:
        return ""
    return " (did you mean " + " or ".join(f"'{c}'" for c in close) + "?)"


def _split_ref(ref: str) -> tuple[str, str]:
    fmu, _, var = ref.strip().partition(".")
    if not fmu or not var:
        raise ValueError(f"'{ref}' is not INSTANCE.VARIABLE")
    return fmu, var


def parse_connection(text: str) -> Connection:
    """Parse ``[-|GAIN*]src.var -> dst.var``."""
    if "->" not in text:
        raise ValueError(f"connection '{text}' has no '->' (expected 'src.var -> dst.var')")
    left, right = text.split("->", 1)
    m = _SOURCE.match(left)
    if not m:
        raise ValueError(f"connection source '{left.strip()}' is not [-|GAIN*]INSTANCE.VARIABLE")
    gain = float(m.group("gain")) if m.group("gain") else 1.0
    if m.group("sign") == "-":
        gain = -gain
    sf, sv = _split_ref(m.group("ref"))
    df, dv = _split_ref(right)
    return Connection(sf, sv, df, dv, gain)


def piecewise_linear(points: Sequence[tuple[float, float]]) -> Callable[[float], float]:
    """A function of time through (t, value) points, held before the first
    and after the last; two points at the same time make a step."""
    pts = sorted(points, key=lambda p: p[0])  # stable: equal times keep their order
    if not pts:
        raise ValueError("piecewise_linear needs at least one point")

    def f(t: float) -> float:
        if t < pts[0][0]:
            return pts[0][1]
        # last segment containing t (so a step takes its new value at its time)
        for (t0, v0), (t1, v1) in zip(reversed(pts[:-1]), reversed(pts[1:])):
            if t0 <= t <= t1:
                if t1 == t0 or t == t1:
                    return v1
                return v0 + (v1 - v0) * (t - t0) / (t1 - t0)
        return pts[-1][1]

    return f


@dataclass
class _Instance:
    name: str
    path: Path
    md: object
    slave: FMU2Slave
    unzip: str
    vars: dict = field(default_factory=dict)


class CoSim:
    """Fixed-step co-simulation of several FMU instances, Jacobi or
    Gauss-Seidel.

    ``fmus``: instance name -> FMU path. ``connections``: Connection objects
    or strings ``"[-|k*]a.x -> b.y"``. ``parameters``: ``"inst.var"`` ->
    value, set before initialization (parameters, start values of inputs,
    Enumeration items by number). ``step``: communication step [s].
    ``tolerance``: relative tolerance passed to fmi2SetupExperiment.
    ``order``: None for Jacobi, or every instance name once: the
    Gauss-Seidel order in which they step.
    """

    def __init__(
        self,
        fmus: dict[str, str | Path],
        connections: Iterable[Connection | str],
        parameters: dict[str, float] | None = None,
        step: float = 2e-4,
        tolerance: float | None = 1e-6,
        start_time: float = 0.0,
        max_passes: int | None = None,
        order: Sequence[str] | None = None,
    ):
        if step <= 0 or not math.isfinite(step):
            raise ValueError(f"step = {step} must be finite and > 0")
        self.step = float(step)
        self.tolerance = tolerance
        self.time = float(start_time)
        self.start_time = float(start_time)
        self.connections = [c if isinstance(c, Connection) else parse_connection(c) for c in connections]
        self.parameters = dict(parameters or {})
        self.inst: dict[str, _Instance] = {}
        self._tmp = tempfile.mkdtemp(prefix="cosim_")
        self.unsettled = 0  # exchanges that hit max_passes
        try:
            for name, path in fmus.items():
                self._load(name, Path(path))
            self._check()
        except Exception:
            self.close()
            raise
        self.max_passes = max_passes or len(self.inst) + 1
        if order is not None and sorted(order) != sorted(self.inst):
            self.close()
            raise ValueError(
                f"Gauss-Seidel order {list(order)} must name every instance once ({', '.join(sorted(self.inst))})"
            )
        self.order = list(order) if order is not None else None
        self._initialized = False

    # ---------------------------------------------------------------- set-up
    def _load(self, name: str, path: Path) -> None:
        if not path.is_file():
            raise FileNotFoundError(f"FMU '{path}' for instance '{name}' does not exist")
        md = read_model_description(str(path))
        if md.coSimulation is None:
            raise ValueError(f"{path}: not a Co-Simulation FMU")
        unzip = extract(str(path), str(Path(self._tmp) / name))
        slave = FMU2Slave(
            guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name
        )
        inst = _Instance(name, path, md, slave, unzip, {v.name: v for v in md.modelVariables})
        self.inst[name] = inst

    def var(self, ref: str) -> Any:
        fmu, var = _split_ref(ref)
        if fmu not in self.inst:
            raise KeyError(
                f"'{ref}': no FMU instance '{fmu}'{did_you_mean(fmu, self.inst)} (instances: {', '.join(self.inst)})"
            )
        v = self.inst[fmu].vars.get(var)
        if v is None:
            raise KeyError(
                f"'{ref}': {self.inst[fmu].path.name} has no variable '{var}'{did_you_mean(var, self.inst[fmu].vars)}"
            )
        return v

    def _check(self) -> None:
        for c in self.connections:
            s = self.var(f"{c.src_fmu}.{c.src_var}")
            d = self.var(f"{c.dst_fmu}.{c.dst_var}")
            if d.causality != "input":
                raise ValueError(f"connection '{c}': {c.dst_fmu}.{c.dst_var} is a {d.causality}, not an input")
            if s.type != "Real" or d.type != "Real":
                raise ValueError(f"connection '{c}': only Real variables can be connected")
        # group by destination FMU for batched set calls
        self._by_dst: dict[str, dict[int, list[tuple[str, int, float]]]] = {}
        self._src_vrs: dict[str, list[int]] = {}
        for c in self.connections:
            svr = self.var(f"{c.src_fmu}.{c.src_var}").valueReference
            dvr = self.var(f"{c.dst_fmu}.{c.dst_var}").valueReference
            self._by_dst.setdefault(c.dst_fmu, {}).setdefault(dvr, []).append((c.src_fmu, svr, c.gain))
            lst = self._src_vrs.setdefault(c.src_fmu, [])
            if svr not in lst:
                lst.append(svr)
        self._last: dict[tuple[str, int], float] = {}

    # ------------------------------------------------------------ value access
    def set(self, ref: str, value: float | int | bool | str) -> None:
        v = self.var(ref)
        s = self.inst[_split_ref(ref)[0]].slave
        if v.type == "Real":
            s.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            s.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            s.setBoolean([v.valueReference], [bool(value)])
        else:
            s.setString([v.valueReference], [str(value)])
        if v.causality == "input" and v.type == "Real":
            self._last[(_split_ref(ref)[0], v.valueReference)] = float(value)

    def get(self, ref: str) -> float:
        v = self.var(ref)
        s = self.inst[_split_ref(ref)[0]].slave
        if v.type == "Real":
            return s.getReal([v.valueReference])[0]
        if v.type in ("Integer", "Enumeration"):
            return s.getInteger([v.valueReference])[0]
        if v.type == "Boolean":
            return s.getBoolean([v.valueReference])[0]
        return s.getString([v.valueReference])[0]

    def get_many(self, refs: Sequence[str]) -> list[float]:
        """Values of Real, Integer and Enumeration variables (as floats), read
        with one call per FMU and type."""
        by_fmu: dict[tuple[str, bool], list[tuple[int, int]]] = {}
        for i, r in enumerate(refs):
            fmu, _ = _split_ref(r)
            v = self.var(r)
            if v.type not in ("Real", "Integer", "Enumeration"):
                raise ValueError(
                    f"recorded variable '{r}' is {v.type}; only Real, Integer and Enumeration variables are recorded"
                )
            by_fmu.setdefault((fmu, v.type == "Real"), []).append((i, v.valueReference))
        out = [0.0] * len(refs)
        for (fmu, real), items in by_fmu.items():
            s = self.inst[fmu].slave
            vrs = [vr for _, vr in items]
            vals = s.getReal(vrs) if real else s.getInteger(vrs)
            for (i, _), x in zip(items, vals):
                out[i] = float(x)
        return out

    def exchange(self, into: set[str] | None = None) -> int:
        """Evaluate every connection (into the instances `into`, default all)
        until nothing changes; returns passes."""
        for p in range(1, self.max_passes + 1):
            src = {f: dict(zip(vrs, self.inst[f].slave.getReal(vrs))) for f, vrs in self._src_vrs.items()}
            changed = False
            for dst, m in self._by_dst.items():
                if into is not None and dst not in into:
                    continue
                vrs, vals = [], []
                for dvr, sources in m.items():
                    x = sum(g * src[f][svr] for f, svr, g in sources)
                    if self._last.get((dst, dvr)) != x:
                        self._last[(dst, dvr)] = x
                        vrs.append(dvr)
                        vals.append(x)
                if vrs:
                    changed = True
                    self.inst[dst].slave.setReal(vrs, vals)
            if not changed:
                return p
        self.unsettled += 1
        return self.max_passes

    # ------------------------------------------------------------- life cycle
    def initialize(self) -> None:
        for i in self.inst.values():
            i.slave.instantiate()
            i.slave.setupExperiment(tolerance=self.tolerance, startTime=self.start_time)
        for ref, val in self.parameters.items():
            self.set(ref, val)
        for i in self.inst.values():
            i.slave.enterInitializationMode()
        self.exchange()
        for i in self.inst.values():
            i.slave.exitInitializationMode()
        self._last.clear()
        self.exchange()
        self._initialized = True

    def do_step(self, inputs: dict[str, Callable[[float], float]] | None = None) -> None:
        """One communication step from self.time."""
        t = self.time
        for ref, f in (inputs or {}).items():
            self.set(ref, f(t))
        self.exchange()
        names = self.order or list(self.inst)
        for k, name in enumerate(names):
            i = self.inst[name]
            try:  # fmpy raises on fmi2Discard, fmi2Error and fmi2Fatal
                i.slave.doStep(currentCommunicationPoint=t, communicationStepSize=self.step)
            except Exception as e:
                raise RuntimeError(f"{i.name}: fmi2DoStep at t = {t} s failed: {e}") from e
            if self.order is not None and k + 1 < len(names):
                self.exchange(set(names[k + 1 :]))  # its outputs at t + h reach those still to step
        # integer count of steps keeps the time grid free of drift
        n = round((t - self.start_time) / self.step) + 1
        self.time = self.start_time + n * self.step

    def run(
        self,
        stop_time: float,
        record: Sequence[str] = (),
        inputs: dict[str, Callable[[float], float]] | None = None,
        every: int = 1,
    ) -> dict[str, list[float]]:
        """Step until ``stop_time``; returns {'time': [...], ref: [...]} with
        the values at the start and after every ``every``-th step."""
        if not self._initialized:
            self.initialize()
        out: dict[str, list[float]] = {"time": []}
        for r in record:
            out[r] = []

        def sample():
            for ref, f in (inputs or {}).items():  # inputs valid at this time
                self.set(ref, f(self.time))
            self.exchange()
            out["time"].append(self.time)
            for r, x in zip(record, self.get_many(record)):
                out[r].append(x)

        sample()
        k = 0
        while self.time < stop_time - 1e-9 * self.step:
            self.do_step(inputs)
            k += 1
            if k % every == 0:
                sample()
        return out

    def close(self) -> None:
        for i in getattr(self, "inst", {}).values():
            try:
                i.slave.terminate()
            except Exception:
                pass
            try:
                i.slave.freeInstance()
            except Exception:
                pass
        self.inst = {}
        shutil.rmtree(getattr(self, "_tmp", ""), ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


# -------------------------------------------------------------------- CLI
def _value(text: str) -> float:
    t = text.strip()
    for unit, f in (("bar", 1e5), ("mm2", 1e-6), ("rpm", 2 * math.pi / 60)):
        if t.endswith(unit):
            return float(t[: -len(unit)]) * f
    return float(t)


def _parse_kv(items: Sequence[str], what: str) -> list[tuple[str, str]]:
    out = []
    for it in items:
        if "=" not in it:
            raise SystemExit(f"{what} '{it}' is not NAME=VALUE")
        k, v = it.split("=", 1)
        out.append((k.strip(), v.strip()))
    return out


def _parse_points(text: str) -> list[tuple[float, float]]:
    pts = []
    for pair in text.split(","):
        if ":" not in pair:
            raise SystemExit(f"input point '{pair}' is not TIME:VALUE")
        t, v = pair.split(":", 1)
        pts.append((float(t), _value(v)))
    return pts


HELP_EPILOG = """\
connections:
  'SRC -> DST' where DST is INSTANCE.INPUT and SRC is [-|GAIN*]INSTANCE.OUTPUT,
  e.g.  'line.pressure -> pump.p_B'   '-pump.Q_B -> line.Q_in_1'   '0.5*a.y -> b.u'.
  Several connections into one input are added. Only Real variables connect.

values:
  plain SI numbers, or with a suffix bar, mm2 or rpm (200bar, 50mm2, 1500rpm).

example (PVplus 360 with the MMC on a line volume and a load orifice):
  cosim --fmu pump=build/fmus/PVplus_360.fmu --fmu mmc=build/fmus/MMC.fmu \\
    --fmu line=build/fmus/Volume.fmu --fmu load=build/fmus/Orifice.fmu \\
    --set pump.module.control_mode=2 --set mmc.p_ref=200bar \\
    --connect 'line.pressure -> pump.p_B' --connect 'line.pressure -> pump.valve.p_supply' \\
    --connect '-pump.Q_B -> line.Q_in_1' --connect '-load.Q -> line.Q_in_2' \\
    --connect '-pump.valve.Q_supply -> line.Q_in_3' --connect 'line.pressure -> load.p_1' \\
    --connect 'line.pressure -> mmc.p_sys' --connect 'pump.chamber_A.pressure -> mmc.p_A' \\
    --connect 'mmc.valve.area_PA -> pump.valve.area_PA' --connect 'mmc.valve.area_AT -> pump.valve.area_AT' \\
    --input 'load.area=0:100mm2,0.3:100mm2,0.3:20mm2' --stop 0.6 --step 2e-4 \\
    --record line.pressure,pump.Q_B,pump.swivel_angle --output build/cosim.csv
"""


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="cosim",
        description="Fixed-step co-simulation of FMI 2.0 Co-Simulation FMUs wired by variable name; writes a CSV.",
        epilog=HELP_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ap.add_argument(
        "--fmu",
        action="append",
        default=[],
        metavar="NAME=PATH",
        required=True,
        help="an FMU instance: its name in connections and the path of the .fmu (repeat for each instance)",
    )
    ap.add_argument(
        "--connect",
        action="append",
        default=[],
        metavar="'SRC -> DST'",
        help="a connection (repeat); see 'connections' below",
    )
    ap.add_argument(
        "--connections",
        metavar="FILE",
        help="a file with one connection per line (blank lines and lines starting with # are skipped)",
    )
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="INSTANCE.VAR=VALUE",
        help="set a parameter or an input's start value before initialization (repeat); "
        "Enumeration parameters take the item number (module.control_mode=2 is valve)",
    )
    ap.add_argument(
        "--input",
        action="append",
        default=[],
        metavar="INSTANCE.VAR=T:V,T:V,...",
        help="drive an input with a piecewise-linear function of time through TIME:VALUE points "
        "(held outside them; two points at one time make a step)",
    )
    ap.add_argument("--start", type=float, default=0.0, help="start time [s] (default 0)")
    ap.add_argument("--stop", type=float, required=True, help="stop time [s]")
    ap.add_argument(
        "--step",
        type=float,
        default=2e-4,
        help="communication step [s] (default 2e-4; the machine and controller FMUs integrate internally)",
    )
    ap.add_argument(
        "--tolerance",
        type=float,
        default=1e-6,
        help="relative tolerance given to every FMU in fmi2SetupExperiment (default 1e-6)",
    )
    ap.add_argument(
        "--order",
        default="",
        metavar="A,B,...",
        help="Gauss-Seidel: step the instances one after the other in this order (every instance once), "
        "each with the outputs at the step's end of those before it (default: Jacobi)",
    )
    ap.add_argument(
        "--record",
        default="",
        metavar="A.X,B.Y,...",
        help="variables to write (default: every connected variable and every driven input)",
    )
    ap.add_argument(
        "--every", type=int, default=1, metavar="N", help="write every N-th communication point (default 1)"
    )
    ap.add_argument(
        "--output",
        required=True,
        metavar="CSV",
        help="CSV file to write: a 'time' column and one column per recorded variable (SI units)",
    )
    a = ap.parse_args(argv)

    fmus = dict(_parse_kv(a.fmu, "--fmu"))
    conns = list(a.connect)
    if a.connections:
        for line in Path(a.connections).read_text().splitlines():
            if line.strip() and not line.strip().startswith("#"):
                conns.append(line.strip())
    try:
        parsed = [parse_connection(c) for c in conns]
    except ValueError as e:
        raise SystemExit(f"error: {e}") from None
    params = {k: _value(v) for k, v in _parse_kv(a.set, "--set")}
    inputs = {k: piecewise_linear(_parse_points(v)) for k, v in _parse_kv(a.input, "--input")}
    if a.record:
        record = [r.strip() for r in a.record.split(",") if r.strip()]
    else:
        record = []
        for c in parsed:
            for r in (f"{c.src_fmu}.{c.src_var}", f"{c.dst_fmu}.{c.dst_var}"):
                if r not in record:
                    record.append(r)
        record += [r for r in inputs if r not in record]
    try:
        order = [o.strip() for o in a.order.split(",") if o.strip()] or None
        sim = CoSim(fmus, parsed, params, step=a.step, tolerance=a.tolerance, start_time=a.start, order=order)
    except (KeyError, ValueError, FileNotFoundError) as e:
        raise SystemExit(f"error: {e}") from None
    with sim:
        res = sim.run(a.stop, record=record, inputs=inputs, every=a.every)
    out = Path(a.output)
    cols = ["time", *record]
    write_csv(out, cols, ([repr(float(x)) for x in row] for row in zip(*(res[c] for c in cols))))
    print(
        f"wrote {out} ({len(res['time'])} rows, {len(record)} variables)"
        + (f"; {sim.unsettled} exchanges did not settle (algebraic loop?)" if sim.unsettled else "")
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
