"""Figures of the piston model behind the pulsation tables: for each machine
given, one revolution of its steady pump cycle at the rated point (from
``fmu-export pulsation-table MACHINE --cycle``) drawn as

- the piston pressure against shaft angle with the cylinder port's opening
  areas onto both kidneys;
- the port flow and the shaft torque of the pistons over two revolutions
  (the ripple at z times the shaft frequency);
- the swivel moment by virtual work from the pistons beside the derived
  table's moment at the same point (a grid node: they agree to the file's
  rounding).

PNG files go to ``--out`` (default ``docs/``), named
``pulsation_<machine>_<figure>.png``.
"""

from __future__ import annotations

import argparse
import csv
import subprocess
import tempfile
from pathlib import Path

from .paths import ROOT
from .plots import pyplot, save


def fmu_export() -> Path:
    """The fmu-export binary of this checkout (built by cargo xtask build-fmus)."""
    p = ROOT / "target" / "release" / "fmu-export"
    if not p.is_file():
        raise SystemExit(f"error: {p} does not exist: build it with `cargo build --release -p fmu-export`")
    return p


def cycle(machine: str) -> dict[str, list[float]]:
    """One revolution of ``machine``'s pump cycle at its rated point, by column."""
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "cycle.csv"
        r = subprocess.run(
            [str(fmu_export()), "pulsation-table", machine, "--cycle", str(out)],
            capture_output=True,
            text=True,
        )
        if r.returncode != 0:
            raise SystemExit(f"error: fmu-export pulsation-table {machine} --cycle failed:\n{r.stderr}")
        with out.open() as f:
            rows = list(csv.DictReader(f))
    return {k: [float(row[k]) for row in rows] for k in rows[0]}


def figures(machine: str, out: Path) -> list[Path]:
    """Write the three figures of ``machine``; returns their paths."""
    plt = pyplot()
    c = cycle(machine)
    th = c["shaft_angle_deg"]
    name = machine.lower()
    paths = []
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(th, c["piston_pressure_bar"], color="tab:red", label="piston pressure")
    ax.set_xlabel("piston shaft angle from BDC [deg]")
    ax.set_ylabel("pressure [bar]")
    ax2 = ax.twinx()
    ax2.plot(th, c["area_B_mm2"], color="tab:blue", label="opening onto kidney B")
    ax2.plot(th, c["area_A_mm2"], color="tab:blue", ls="--", label="opening onto kidney A")
    ax2.set_ylabel("opening area [mm2]")
    ax.set_title(f"{machine}: piston pressure and valve-plate openings, rated point")
    fig.legend(loc="lower center", ncol=3, fontsize=8, bbox_to_anchor=(0.5, 0.12))
    fig.tight_layout()
    paths.append(save(fig, out / f"pulsation_{name}_piston.png"))
    two = th + [t + 360.0 for t in th]
    fig, ax = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    ax[0].plot(two, [-q for q in c["Q_B_Lmin"]] * 2, color="tab:blue")
    ax[0].set_ylabel("delivery at B [L/min]")
    ax[1].plot(two, c["shaft_torque_Nm"] * 2, color="tab:green")
    ax[1].set_ylabel("pistons' shaft torque [N.m]")
    ax[1].set_xlabel("shaft angle [deg]")
    ax[0].set_title(f"{machine}: port flow and shaft torque ripple over two revolutions")
    fig.tight_layout()
    paths.append(save(fig, out / f"pulsation_{name}_ripple.png"))
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(th, c["swivel_moment_Nm"], label="pistons (virtual work)")
    ax.plot(th, c["table_moment_Nm"], ls="--", label="derived table")
    ax.set_xlabel("shaft angle [deg]")
    ax.set_ylabel("swivel moment [N.m]")
    ax.set_title(f"{machine}: pulsation moment on the swivel, rated point")
    ax.legend(fontsize=8)
    fig.tight_layout()
    paths.append(save(fig, out / f"pulsation_{name}_moment.png"))
    return paths


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument(
        "machines", nargs="*", default=["PVplus_360", "C24_195"], help="model identifiers (default: PVplus_360 C24_195)"
    )
    ap.add_argument("--out", type=Path, default=ROOT / "docs", help="folder of the PNG files (default: docs/)")
    a = ap.parse_args(argv)
    for m in a.machines:
        for p in figures(m, a.out):
            print(f"wrote {p}")


if __name__ == "__main__":
    main()
