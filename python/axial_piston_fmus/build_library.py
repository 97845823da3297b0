"""Write the description files of every size of a machine series from one
reference description and a frame table (machines/families/<series>.json).

Sizes that share a housing (a frame) share their geometry; between frames the
geometry is scaled from the reference machine by geometric similarity
(lengths ~ V^(1/3), areas ~ V^(2/3), masses and torques ~ V, inertias ~
V^(5/3); see scale_machine). Within a frame a smaller size has a smaller
maximum swivel angle, chosen so its displacement is the catalogue value:
tan(beta_max) = (V / V_frame) tan(beta_max,frame). Every value carries its
provenance and a note saying how it was obtained.

After writing, regenerate the pulsation tables and snapshots:
  cargo run --release -p fmu-export -- pulsation-table --all
  cargo xtask build-fmus
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from .scale_machine import scale


def angle_deg(p: dict) -> float:
    unit = p.get("unit") or "rad"
    return p["value"] if unit == "deg" else math.degrees(p["value"])


def build(family_file: Path, machines: Path) -> list[Path]:
    fam = json.loads(family_file.read_text())
    ref = json.loads((machines / fam["reference"]).read_text())
    ref_name = f"{ref['series']} {ref['size']}"
    written = []
    for frame in fam["frames"]:
        v_frame = float(frame["reference_size"])
        frame_desc = scale(ref, frame["reference_size"], v_frame)
        if frame["reference_size"] == ref["size"]:
            frame_desc = json.loads(json.dumps(ref))
        beta_ref = angle_deg(frame_desc["parameters"]["swivel.beta_max"])
        for size in frame["sizes"]:
            if size == ref["size"]:
                continue  # the reference itself is written by hand
            v = float(size)
            d = json.loads(json.dumps(frame_desc))
            d["size"] = size
            d["model_identifier"] = f"{ref['series']}_{size}"
            d["title"] = f"{ref['series']} {size}"
            d["description"] = ref["description"].replace(ref["size"], size)
            d["resources"] = [r.replace(ref["size"], size) for r in ref.get("resources", [])]
            p = d["parameters"]
            p["machine.displacement_catalogue"] = {
                "value": v,
                "unit": "cm3",
                "provenance": "catalogue",
                "note": f"size designation {size} (cm3/rev)"
                if size != ref["size"]
                else ref["parameters"]["machine.displacement_catalogue"].get("note", ""),
            }
            if size != frame["reference_size"]:
                b = math.degrees(math.atan(v / v_frame * math.tan(math.radians(beta_ref))))
                b = float(f"{b:.4f}")
                note = (
                    f"{frame['name']} (sizes {', '.join(frame['sizes'])}) shares the geometry of size {frame['reference_size']}; "
                    f"max angle chosen so that the displacement is {size} cm3: tan(beta_max) = {v:g}/{v_frame:g} tan({beta_ref:g} deg)"
                )
                p["swivel.beta_max"] = {"value": b, "unit": "deg", "provenance": "derived", "note": note}
                p["swivel.beta_start"] = {
                    "value": b,
                    "unit": "deg",
                    "provenance": "assumed",
                    "note": "starts at full displacement",
                }
            elif size != ref["size"]:
                for k in ("swivel.beta_max",):
                    p[k]["note"] = f"as {ref_name}: {p[k].get('note', '')}"
            if size != ref["size"]:
                for e in p.values():
                    if e.get("provenance") == "derived" and "geometric similarity" in (e.get("note") or ""):
                        e["note"] = f"{frame['name']}: " + e["note"]
            out = machines / f"{ref['series'].lower()}_{size}.json"
            out.write_text(json.dumps(d, indent=2) + "\n")
            written.append(out)
    return written


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("family", type=Path, help="frame table, e.g. machines/families/pvplus.json")
    ap.add_argument(
        "--machines", type=Path, default=Path("machines"), help="folder of the description files (default: machines)"
    )
    a = ap.parse_args(argv)
    for p in build(a.family, a.machines):
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
