"""Tuned parameters as a description file the packer (fmu-export) accepts.

The output is the library description (e.g. machines/pvplus_360.json) with
the tuned values replaced: value in the unit the file writes for that entry
(SI when the file has none), provenance ``derived`` (one of the packer's
thesis / catalogue / derived / assumed), note "tuned by <method> against
<files>, objective ...". The pulsation tables and other resources are copied
into ``resources/`` beside it, so ``fmu-export build-one <file>`` finds them.
Also returned: the equivalent ``--set NAME=VALUE`` arguments (SI units).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

# SI per unit, for the units a description may write for tuned parameters
_UNIT = {"N.m.s/rad": 1.0, "N.m": 1.0, "1": 1.0, "%": 0.01, "kN.m": 1e3}


def write_description(
    library_file: str | Path,
    out_dir: str | Path,
    values: dict[str, float],
    note: str,
    model_identifier: str | None = None,
    provenance: dict[str, str] | None = None,
    notes: dict[str, str] | None = None,
) -> tuple[Path, list[str]]:
    """The library description with ``values`` (SI) written in; provenance 'derived' and ``note``
    unless ``provenance`` / ``notes`` give another for a parameter (an unidentifiable one is
    'assumed' with a note that says why). Returns (file written, --set arguments in file units)."""
    provenance = provenance or {}
    notes = notes or {}
    src = Path(library_file)
    if not src.is_file():
        raise FileNotFoundError(f"description file {src} not found (give --description)")
    d = json.loads(src.read_text())
    params = d.setdefault("parameters", {})
    sets = []
    for name, v in values.items():
        e = params.get(name)
        unit = (e or {}).get("unit")
        if unit is None:
            unit = {"friction.viscous": "N.m.s/rad", "friction.coulomb": "N.m", "friction.stiction": "N.m"}.get(name)
        f = _UNIT.get(unit or "1")
        if f is None:
            raise ValueError(f"{src}: parameter {name} is written in '{unit}', which this writer cannot convert")
        entry = {"value": float(f"{v / f:.6g}")}
        if unit and unit != "1":
            entry["unit"] = unit
        entry["provenance"] = provenance.get(name, "derived")
        entry["note"] = notes.get(name, note)
        params[name] = entry
        sets.append(f"--set {name}={v / f:.6g}" + ("" if unit in (None, "1") else unit))
    if model_identifier:
        d["model_identifier"] = model_identifier
        d["title"] = d.get("title", "") + " (tuned)"
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    dst = out / f"{(model_identifier or d['model_identifier']).lower()}.json"
    dst.write_text(json.dumps(d, indent=2, ensure_ascii=False) + "\n")
    res_src = src.parent / "resources"
    for r in d.get("resources", []):
        (out / "resources" / r).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(res_src / r, out / "resources" / r)
    return dst, sets
