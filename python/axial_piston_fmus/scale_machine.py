"""Derive a machine description of another size from a reference size by
geometric similarity, marking every scaled value `derived`.

Rules (domain brief): lengths ~ V^(1/3), areas ~ V^(2/3), masses and torques
~ V, inertias ~ V^(5/3), spring rates ~ V^(1/3) (force ~ area, deflection ~
length), gap leakage coefficients ~ V^(1/3), seal viscous coefficients
[N.s/m] ~ V^(2/3) (keeps the damping ratio of the setting chamber-swivel
resonance: k ~ V, J ~ V^(5/3), lever ~ V^(1/3), so c = 2 zeta sqrt(k J) /
lever^2 ~ V^(2/3); the film shear mu pi d L / h with the film h held alike);
angles, pressures, speeds, coefficients without dimension unchanged.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

# exponent of (V / V_ref) per unit
EXPONENT = {
    "m": 1 / 3,
    "mm": 1 / 3,
    "m2": 2 / 3,
    "mm2": 2 / 3,
    "m3": 1.0,
    "cm3": 1.0,
    "kg": 1.0,
    "kg.m2": 5 / 3,
    "N.m": 1.0,
    "N.m.s/rad": 1.0,
    "N.s/m": 2 / 3,
    "N/m": 1 / 3,
    "N/mm": 1 / 3,
    "m3/(s.Pa)": 1 / 3,
}


def scale(ref: dict, size: str, displacement_cm3: float) -> dict:
    v_ref = ref["parameters"]["machine.displacement_catalogue"]["value"]
    ratio = displacement_cm3 / v_ref
    out = json.loads(json.dumps(ref))
    out["size"] = size
    out["model_identifier"] = f"{ref['series']}_{size}"
    out["title"] = f"{ref['series']} {size}"
    out["description"] = ref["description"].replace(ref["size"], size)
    ref_name = f"{ref['series']} {ref['size']}"
    for name, p in out["parameters"].items():
        if name == "machine.displacement_catalogue":
            p["value"] = displacement_cm3
            p["provenance"] = "catalogue"
            p["note"] = f"size designation {size} (cm3/rev)"
            continue
        e = EXPONENT.get(p.get("unit") or "", None)
        if name == "swivel.velocity_start":
            e = None
        if e is None or not isinstance(p["value"], (int, float)):
            continue
        p["value"] = float(f"{p['value'] * ratio**e:.6g}")
        p["provenance"] = "derived"
        p["note"] = f"scaled from {ref_name} by geometric similarity (V ratio {ratio:.4g}, exponent {e:.3g})"
    out["resources"] = [r.replace(ref["size"], size) for r in ref.get("resources", [])]
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("reference", type=Path, help="reference description file, e.g. machines/pvplus_360.json")
    ap.add_argument("size", help="size designation of the new machine, e.g. 016")
    ap.add_argument("displacement", type=float, help="catalogue displacement of the new size [cm3/rev]")
    ap.add_argument("-o", "--output", type=Path, required=True, help="description file to write")
    a = ap.parse_args(argv)
    ref = json.loads(a.reference.read_text())
    out = scale(ref, a.size, a.displacement)
    a.output.write_text(json.dumps(out, indent=2) + "\n")
    print(f"wrote {a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
