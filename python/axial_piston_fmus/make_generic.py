"""Write machines/generic.json: the Generic machine FMU's description.

It starts as the base machine (PVplus 360) and carries the parameters of every
module of the reference machines listed below, so that the module.*
Enumeration parameters can transform it into any of them without rebuilding.
Parameters a setting piston B module needs but no reference machine gives for
piston B are copied from the same module's piston A values (marked as such).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

# Heights and inclinations that change sign when a piston A module is
# mirrored below the swivel axis to serve as piston B.
MIRRORED = {"dl2s", "Lact", "Lact1", "Lact2", "alpha"}

REFERENCES = ["pvplus_360.json", "p2_105.json", "vp1_075.json", "c24_195.json", "v14_110.json", "v12_060.json"]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--machines", type=Path, default=Path("machines"), help="folder of the description files")
    a = ap.parse_args(argv)
    refs = [json.loads((a.machines / r).read_text()) for r in REFERENCES if (a.machines / r).exists()]
    base = json.loads(json.dumps(refs[0]))
    params = base["parameters"]
    for r in refs[1:]:
        for k, v in r["parameters"].items():
            if k not in params:
                e = dict(v)
                e["note"] = f"from {r['title']}: " + (v.get("note") or "")
                params[k] = e
    # piston B variants of piston A modules
    for k, v in list(params.items()):
        if k.startswith("setting_piston_A.") and k not in ("setting_piston_A.d_bias", "setting_piston_A.stroke"):
            kb = "setting_piston_B." + k.split(".", 1)[1]
            if kb not in params:
                e = dict(v)
                field = k.split(".", 1)[1]
                if field in MIRRORED and isinstance(e["value"], (int, float)):
                    # piston B acts from the other side of the swivel axis
                    e["value"] = -e["value"]
                    e["note"] = "piston A's value mirrored below the swivel axis as a starting point: " + (
                        v.get("note") or ""
                    )
                else:
                    e["note"] = "copied from piston A as a starting point: " + (v.get("note") or "")
                params[kb] = e
    for k in [k for k in params if k.startswith("chamber_A.")]:
        kb = "chamber_B." + k.split(".", 1)[1]
        params.setdefault(kb, dict(params[k]))
    # every pulsation table of the library, so the string parameters
    # pulsation.table(_motor) can name any machine's tables
    tables = list(base.get("resources", []))
    for f in sorted(a.machines.glob("*.json")):
        if f.name == "generic.json":
            continue
        for r in json.loads(f.read_text()).get("resources", []):
            if r not in tables:
                tables.append(r)
    base["resources"] = tables
    base.update(
        {
            "model_identifier": "Generic",
            "title": "Generic axial piston machine",
            "description": "Generic machine: every module's parameters are in the FMU; the module.* Enumeration parameters "
            "choose the mechanisms at initialization (starts as a PVplus 360).",
            "series": "Generic",
            "size": "generic",
            "generic": True,
            "parameters": dict(sorted(params.items())),
        }
    )
    out = a.machines / "generic.json"
    out.write_text(json.dumps(base, indent=2) + "\n")
    print(f"wrote {out} ({len(params)} parameters from {len(refs)} reference machines)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
