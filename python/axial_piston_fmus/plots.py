"""Shared output helpers of the study scripts: matplotlib without a display,
PNG and CSV writing, and display units read from an FMU's model description.
"""

from __future__ import annotations

import csv
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any


def pyplot() -> Any:
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig: Any, path: Path, dpi: int = 110) -> Path:
    """Write ``fig`` as a PNG at ``path`` (folders created) and close it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    pyplot().close(fig)
    return path


def write_csv(path: Path, header: Sequence[str], rows: Iterable[Sequence[Any]]) -> Path:
    """Write a CSV with one header row (folders created); floats as given."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return path


def write_columns(path: Path, columns: dict[str, Sequence[float]], fmt: str = ".9g") -> Path:
    """Write equal-length columns (``{name: values}``) as a CSV."""
    keys = list(columns)
    n = len(columns[keys[0]]) if keys else 0
    return write_csv(path, keys, ([format(columns[k][i], fmt) for k in keys] for i in range(n)))


@dataclass(frozen=True)
class DisplayUnit:
    """How a variable is shown: ``shown = value * factor + offset`` in ``name``."""

    name: str
    factor: float = 1.0
    offset: float = 0.0

    def show(self, value: Any) -> Any:
        return value * self.factor + self.offset


# the display unit a plot uses for an SI unit when the FMU names none
_PREFERRED = {"Pa": "bar", "m3/s": "L/min", "rad": "deg", "rad/s": "rpm", "m": "mm", "m3": "cm3"}


def display_units(fmu: Path) -> dict[str, DisplayUnit]:
    """{variable: DisplayUnit} of an FMU from its modelDescription.xml: the
    variable's displayUnit, else the preferred one of its unit (bar for Pa,
    L/min for m3/s, deg for rad, rpm for rad/s), else the SI unit itself."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu), validate=False)
    table: dict[str, dict[str, DisplayUnit]] = {}
    for u in md.unitDefinitions:
        table[u.name] = {d.name: DisplayUnit(d.name, d.factor, d.offset) for d in u.displayUnits}
    out: dict[str, DisplayUnit] = {}
    for v in md.modelVariables:
        unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None)
        if not unit:
            continue
        shown = v.displayUnit or _PREFERRED.get(unit)
        out[v.name] = table.get(unit, {}).get(shown or "", DisplayUnit(unit))
    return out


def axis_label(name: str, unit: DisplayUnit | None) -> str:
    """``name [unit]`` (``name [1]`` for a plain number)."""
    return f"{name} [{unit.name if unit else '1'}]"
