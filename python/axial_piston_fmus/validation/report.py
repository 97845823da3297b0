"""Comparison report: PNG figures (matplotlib, Agg) and one self-contained HTML page.

Figures per test: inputs; measured vs simulated swivel angle with the error
curve; the individual torques on the swivel (setting piston, servo spring,
pumping group, pulsation, friction, stop reaction, resultant).
"""

from __future__ import annotations

import base64
import html
from pathlib import Path

import numpy as np

from ..plots import pyplot, save
from .metrics import Metrics
from .preprocess import PreprocessReport
from .simulate import TORQUES, Comparison, SimSetup

DEG = 180 / np.pi


def figures(setup: SimSetup, comp: Comparison, out: Path, stem: str) -> list[Path]:
    plt = pyplot()
    out.mkdir(parents=True, exist_ok=True)
    t = comp.time
    paths = []
    fig, ax = plt.subplots(len(setup.inputs), 1, figsize=(9, 1.6 * len(setup.inputs) + 1), sharex=True)
    ax = np.atleast_1d(ax)
    for a, (k, v) in zip(ax, setup.inputs.items()):
        scale, unit = (
            (1e-5, "bar")
            if k.startswith("p") or "p_" in k
            else ((60 / (2 * np.pi), "rpm") if k == "shaft_speed" else (1.0, "-"))
        )
        a.plot(t, v * scale, lw=0.8)
        a.set_ylabel(f"{k}\n[{unit}]", fontsize=8)
        a.grid(True)
    ax[0].set_title(f"{setup.test_name}: inputs (preprocessed)", fontsize=9)
    ax[-1].set_xlabel("time [s]")
    fig.tight_layout()
    p = out / f"{stem}_inputs.png"
    save(fig, p, dpi=100)
    paths.append(p)
    fig, ax = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True, gridspec_kw={"height_ratios": [2.2, 1]})
    ax[0].plot(t, comp.angle_measured * DEG, "k", lw=1.0, label="measured")
    ax[0].plot(t, comp.angle_simulated * DEG, "r--", lw=1.0, label="simulated")
    ax[0].set_ylabel("swivel angle [deg]")
    ax[0].legend()
    ax[0].grid(True)
    ax[0].set_title(f"{setup.test_name}: measured vs simulated", fontsize=9)
    ax[1].plot(t, comp.error * DEG, "b", lw=0.8)
    ax[1].set_ylabel("error sim - meas [deg]")
    ax[1].set_xlabel("time [s]")
    ax[1].grid(True)
    fig.tight_layout()
    p = out / f"{stem}_angle.png"
    save(fig, p, dpi=100)
    paths.append(p)
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for n in TORQUES:
        if n in comp.result.dtype.names:
            ax.plot(t, comp.result[n], lw=0.8, label=n.split(".")[1])
    ax.set_ylabel("torque on the swivel [N m]")
    ax.set_xlabel("time [s]")
    ax.legend(fontsize=8, ncol=4)
    ax.grid(True)
    ax.set_title(f"{setup.test_name}: individual torques (simulated)", fontsize=9)
    fig.tight_layout()
    p = out / f"{stem}_torques.png"
    save(fig, p, dpi=100)
    paths.append(p)
    return paths


def metrics_table(m: Metrics) -> str:
    lines = [
        f"RMS error {m.rms * DEG:.4f} deg, max error {m.max * DEG:.4f} deg, integral of the squared error "
        f"{m.integral_sq:.4g} rad^2 s",
        f"  {'step':>4s} {'t [s]':>7s} {'final meas':>10s} {'final sim':>10s} {'ss err':>8s} "
        f"{'rise meas':>9s} {'rise sim':>9s} {'settle meas':>11s} {'settle sim':>10s}",
        f"  {'':4s} {'':7s} {'[deg]':>10s} {'[deg]':>10s} {'[deg]':>8s} {'[ms]':>9s} {'[ms]':>9s} "
        f"{'[ms]':>11s} {'[ms]':>10s}",
    ]
    for s in m.steps:
        lines.append(
            f"  {s.index:4d} {s.t_step:7.3f} {s.measured.yf * DEG:10.3f} {s.simulated.yf * DEG:10.3f} "
            f"{s.steady_state_error * DEG:8.3f} {s.measured.rise_time * 1e3:9.1f} "
            f"{s.simulated.rise_time * 1e3:9.1f} {s.measured.settling_time * 1e3:11.1f} "
            f"{s.simulated.settling_time * 1e3:10.1f}"
        )
    return "\n".join(lines)


def fmu_parameters(setup: SimSetup, params: dict[str, float] | None = None) -> tuple[str, str, list[tuple]]:
    """(FMU path, GUID, rows) - rows (name, value, unit, source) of every parameter of the FMU with
    the value the simulation used: ``params`` (tuned or --param) over the setup's start values
    (preset, --set) over the FMU's own start values."""
    from fmpy import read_model_description

    md = read_model_description(setup.fmu, validate=False)
    params = params or {}
    rows = []
    for v in md.modelVariables:
        if v.causality != "parameter":
            continue
        if v.name in params:
            val, src = params[v.name], "tuned / --param"
        elif v.name in setup.start_values:
            val, src = setup.start_values[v.name], "preset / --set"
        else:
            val, src = v.start, "FMU start value"
        unit = getattr(v, "unit", None) or (getattr(v.declaredType, "unit", None) if v.declaredType else None) or ""
        rows.append((v.name, val, unit, src))
    return setup.fmu, md.guid, rows


def fmu_section(setup: SimSetup, params: dict[str, float] | None = None, heading: str = "") -> tuple[str, str, list]:
    """Report section: the FMU, its GUID and every parameter value used (SI)."""
    path, guid, rows = fmu_parameters(setup, params)
    lines = [f"FMU {path}", f"GUID {guid}", "", f"{'parameter':40s} {'value':>16s} {'unit':12s} source"]
    for name, val, unit, src in rows:
        try:
            txt = f"{float(val):16.8g}"
        except (TypeError, ValueError):
            txt = f"{val!s:>16s}"
        lines.append(f"{name:40s} {txt} {unit:12s} {src}")
    return (heading or f"{setup.test_name}: FMU and every parameter value used", "\n".join(lines), [])


def before_after_table(
    names: list[str],
    units_of: list[str],
    start: list[float],
    tuned: list[float],
    notes: list[str],
    errors: list[tuple[str, str, float, float]],
) -> str:
    """Parameters (before tuning, tuned, change, note) and errors (label, unit, before, tuned) side by side."""
    lines = [
        f"  {'parameter':22s} {'unit':10s} {'before':>11s} {'tuned':>11s} {'change':>9s}  note",
    ]
    for n, u, a, b, note in zip(names, units_of, start, tuned, notes):
        ch = f"{100 * (b - a) / a:+8.1f}%" if a else f"{'':>9s}"
        lines.append(f"  {n:22s} {u:10s} {a:11.5g} {b:11.5g} {ch}  {note}")
    lines.append(f"  {'error':34s} {'unit':8s} {'before':>11s} {'tuned':>11s} {'change':>9s}")
    for label, u, a, b in errors:
        ch = f"{100 * (b - a) / a:+8.1f}%" if a else f"{'':>9s}"
        lines.append(f"  {label:34s} {u:8s} {a:11.5g} {b:11.5g} {ch}")
    return "\n".join(lines)


def html_page(path: Path, title: str, sections: list[tuple[str, str, list[Path]]]) -> Path:
    """sections: (heading, preformatted text, PNGs embedded as base64)."""
    parts = [
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>",
        "<style>body{font-family:sans-serif;max-width:1000px;margin:auto}pre{background:#f4f4f4;padding:8px;"
        "overflow-x:auto;font-size:12px}img{max-width:100%}</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
    ]
    for head, text, pngs in sections:
        parts.append(f"<h2>{html.escape(head)}</h2>")
        if text:
            parts.append(f"<pre>{html.escape(text)}</pre>")
        for p in pngs:
            b = base64.b64encode(Path(p).read_bytes()).decode()
            parts.append(f"<p><img alt='{html.escape(Path(p).name)}' src='data:image/png;base64,{b}'></p>")
    parts.append("</body></html>")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(parts), encoding="utf-8")
    return path


def test_section(
    setup: SimSetup, comp: Comparison, m: Metrics, prep: PreprocessReport | None, out: Path, stem: str
) -> tuple[str, str, list[Path]]:
    text = metrics_table(m)
    if prep is not None:
        text = prep.table() + "\n\n" + text
    return (setup.test_name, text, figures(setup, comp, out, stem))
