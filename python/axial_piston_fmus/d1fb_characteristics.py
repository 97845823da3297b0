"""D1FB proportional directional valve alone on fixed loads (thesis 6.2, Figures 6-12, 6-13, 6-15).

The D1FB FMU is driven through fmpy with its port pressures held (fixed
loads); at each command or pressure level the spool settles and the flow out
of port A (`Q_A`, the orifice law at the four metering areas the valve sends
to a machine) is read.

(a) flow vs command at `--dp` bar across each metering edge (P->A->load->B->T),
    for several spool overlaps (zero lap, overlap, underlap) and both hole
    shapes: the flow is zero inside the overlap (and the deadband of the
    solenoid-current command type), then rises monotonically to the nominal
    flow at full command;
(b) flow vs pressure drop across one metering edge at full command: the
    square-root law `Q = Q_nom sqrt(dp / dp_nom)` (dp_nom = 5 bar) and the
    E01H flow limit (the table `flow_limit.*` of the FMU), which caps it.

Writes build/studies/d1fb_flow_vs_command.png and d1fb_flow_vs_dp.png and
prints a table. The functions are used by tests/python/test_d1fb.py.
--help explains every option.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .cosim import CoSim
from .paths import FMU_DIR, OUT_DIR
from .plots import pyplot, save
from .units import BAR, LPM

P_TANK = 1 * BAR
SHAPES = {"circular": 1, "square": 2}
TYPES = {"signal": 1, "current": 2}


def _valve(params: dict, fmu_dir: Path) -> CoSim:
    return CoSim({"v": fmu_dir / "D1FB.fmu"}, [], {f"v.{k}": x for k, x in params.items()}, step=1e-3, tolerance=1e-8)


def _settle(sim: CoSim, inputs: dict[str, float], t_settle: float = 0.15) -> float:
    for k, x in inputs.items():
        sim.set(f"v.{k}", x)
    sim.run(sim.time + t_settle)
    return sim.get("v.Q_A")


@dataclass
class CommandCurve:
    label: str
    command: np.ndarray
    q_a: np.ndarray  # [m3/s]
    threshold: float  # the FMU's command.opening_threshold
    q_nom: float  # flow.Q_nom [m3/s]


def flow_vs_command(
    overlap_mm: float = 0.0,
    shape: str = "circular",
    ctype: str = "current",
    dp: float = 5 * BAR,
    n: int = 81,
    fmu_dir: Path = FMU_DIR,
) -> CommandCurve:
    """Settled Q_A over commands -1..1 with dp across each metering edge."""
    params = {"metering.overlap": overlap_mm * 1e-3, "metering.hole_shape": SHAPES[shape], "command.type": TYPES[ctype]}
    p_a = P_TANK + dp
    pr = {"p_P": P_TANK + 2 * dp, "p_T": P_TANK, "p_A": p_a, "p_B": p_a}
    cmds = np.linspace(-1.0, 1.0, n)
    q = np.empty(n)
    with _valve(params, fmu_dir) as sim:
        sim.initialize()
        for i, s in enumerate(cmds):
            q[i] = _settle(sim, {**pr, "command": float(s)})
        th = sim.get("v.command.opening_threshold")
        q_nom = sim.get("v.flow.Q_nom")
    label = f"{shape} holes, overlap {overlap_mm:g} mm, {ctype} command"
    return CommandCurve(label, cmds, q, th, q_nom)


@dataclass
class DpCurve:
    dp: np.ndarray  # [Pa] across the P->A edge
    q: np.ndarray  # [m3/s]
    q_nom: float
    dp_nom: float
    table_dp: np.ndarray  # E01H table read from the FMU [Pa]
    table_q: np.ndarray  # [m3/s]


def flow_vs_dp(dp_max: float = 350 * BAR, n: int = 60, fmu_dir: Path = FMU_DIR) -> DpCurve:
    """Settled Q_A at full command over pressure drops across P->A (A at tank)."""
    dps = np.geomspace(1 * BAR, dp_max, n)
    q = np.empty(n)
    with _valve({}, fmu_dir) as sim:
        sim.initialize()
        for i, dp in enumerate(dps):
            q[i] = _settle(sim, {"command": 1.0, "p_P": P_TANK + dp, "p_T": P_TANK, "p_A": P_TANK, "p_B": P_TANK})
        q_nom, dp_nom = sim.get("v.flow.Q_nom"), sim.get("v.flow.dp_nom")
        tdp = np.array([sim.get(f"v.flow_limit.dp_{i}") for i in range(1, 7)])
        tq = np.array([sim.get(f"v.flow_limit.Q_{i}") for i in range(1, 7)])
    return DpCurve(dps, q, q_nom, dp_nom, tdp, tq)


def table_limit(c: DpCurve, dp: np.ndarray) -> np.ndarray:
    """The E01H table as the data sheet states it: no limit below its first
    point, linear between points, the last value beyond."""
    lim = np.interp(dp, c.table_dp, c.table_q)
    return np.where(dp < c.table_dp[0], np.inf, lim)


def plot_command(curves: list[CommandCurve], path: Path) -> None:
    plt = pyplot()

    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for c in curves:
        ax.plot(100 * c.command, c.q_a / LPM, lw=1.4, label=f"{c.label} (opens at {100 * c.threshold:.1f} %)")
    ax.axhline(curves[0].q_nom / LPM, color="k", lw=0.6, ls=":")
    ax.axhline(-curves[0].q_nom / LPM, color="k", lw=0.6, ls=":")
    ax.set_xlabel("command [% of nominal]")
    ax.set_ylabel("flow out of port A [L/min]")
    ax.set_title("D1FB: flow vs command, 5 bar per metering edge")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save(fig, path, dpi=120)


def plot_dp(c: DpCurve, path: Path) -> None:
    plt = pyplot()

    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    law = c.q_nom * np.sqrt(c.dp / c.dp_nom)
    ax.plot(c.dp / BAR, law / LPM, "k:", lw=1, label="Q_nom sqrt(dp / 5 bar)")
    ax.plot(c.table_dp / BAR, c.table_q / LPM, "s--", color="tab:red", ms=4, lw=1, label="E01H flow limit (table)")
    ax.plot(c.dp / BAR, c.q / LPM, "o-", ms=3, color="tab:blue", label="simulated, full command")
    ax.set_xscale("log")
    ax.set_xlabel("pressure drop across the metering edge P->A [bar]")
    ax.set_ylabel("flow [L/min]")
    ax.set_title("D1FB: flow vs pressure drop")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save(fig, path, dpi=120)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu-dir", type=Path, default=FMU_DIR, help="folder with D1FB.fmu (default: %(default)s)")
    ap.add_argument("--out", type=Path, default=OUT_DIR, help="folder for the PNGs (default: %(default)s)")
    ap.add_argument(
        "--overlap",
        type=float,
        action="append",
        metavar="MM",
        help="spool overlap in mm for a flow-vs-command curve (negative: underlap); repeat (default: 0, 0.3 and -0.1)",
    )
    ap.add_argument(
        "--shape",
        choices=sorted(SHAPES),
        action="append",
        help="hole shape for the curves; repeat (default: circular and square)",
    )
    ap.add_argument(
        "--command-type",
        choices=sorted(TYPES),
        default="current",
        help="what the command input is (default: %(default)s)",
    )
    ap.add_argument(
        "--dp", type=float, default=5.0, help="pressure drop per metering edge for (a), bar (default: %(default)s)"
    )
    ap.add_argument(
        "--dp-max", type=float, default=350.0, help="largest pressure drop for (b), bar (default: %(default)s)"
    )
    a = ap.parse_args(argv)
    overlaps = a.overlap if a.overlap is not None else [0.0, 0.3, -0.1]
    shapes = a.shape or ["circular", "square"]
    if a.dp <= 0 or a.dp_max <= 1:
        ap.error("--dp must be > 0 and --dp-max > 1 bar")
    try:
        curves = [
            flow_vs_command(o, s, a.command_type, a.dp * BAR, fmu_dir=a.fmu_dir) for s in shapes for o in overlaps
        ]
        dpc = flow_vs_dp(a.dp_max * BAR, fmu_dir=a.fmu_dir)
    except (RuntimeError, FileNotFoundError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    print(f"{'curve':55s} {'opens at':>9s} {'Q at +100 %':>12s} {'Q at -100 %':>12s}")
    for c in curves:
        print(f"{c.label:55s} {100 * c.threshold:8.1f}% {c.q_a[-1] / LPM:9.2f} L/min {c.q_a[0] / LPM:9.2f} L/min")
    law = dpc.q_nom * np.sqrt(dpc.dp / dpc.dp_nom)
    lim = table_limit(dpc, dpc.dp)
    print(f"\n{'dp [bar]':>9s} {'Q [L/min]':>10s} {'sqrt law':>9s} {'E01H limit':>11s}")
    for d, q, s, li in list(zip(dpc.dp, dpc.q, law, lim))[::6]:
        print(f"{d / BAR:9.2f} {q / LPM:10.2f} {s / LPM:9.2f} {li / LPM if math.isfinite(li) else float('nan'):11.2f}")
    plot_command(curves, a.out / "d1fb_flow_vs_command.png")
    plot_dp(dpc, a.out / "d1fb_flow_vs_dp.png")
    print(f"wrote {a.out / 'd1fb_flow_vs_command.png'} and {a.out / 'd1fb_flow_vs_dp.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
