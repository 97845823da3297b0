"""The one place for the repository's folders.

The package runs from a checkout (``pip install -e .``): the repository root
is two folders above this file, or ``AXIAL_PISTON_ROOT`` when set. FMU_DIR
overrides the FMU folder, as the Rust tests and the shell scripts accept it.
"""

from __future__ import annotations

import os
from pathlib import Path


def _root() -> Path:
    env = os.environ.get("AXIAL_PISTON_ROOT")
    root = Path(env) if env else Path(__file__).resolve().parents[2]
    if not (root / "machines").is_dir():
        raise RuntimeError(
            f"{root} is not a checkout of the repository (no machines/ folder); "
            "install the package with 'pip install -e .' from the checkout or set AXIAL_PISTON_ROOT"
        )
    return root


ROOT: Path = _root()
"""Repository root (holds machines/, studies/, build/)."""
MACHINES_DIR: Path = ROOT / "machines"
"""Description files of machines, controllers and circuit components."""
STUDIES_DIR: Path = ROOT / "studies"
"""Study files (studies/*.json) that `cargo xtask build-fmus` packs into SSP files."""
BUILD_DIR: Path = ROOT / "build"
SSP_DIR: Path = BUILD_DIR / "ssp"
"""SSP files written by `cargo xtask build-fmus`."""
OUT_DIR: Path = BUILD_DIR / "studies"
"""Default output folder of the study scripts (CSV, PNG)."""
EXAMPLES_DIR: Path = ROOT / "examples"
"""Example measured-data files."""


def fmu_dir() -> Path:
    """The FMU folder: $FMU_DIR, else build/fmus (read at call time)."""
    return Path(os.environ.get("FMU_DIR", BUILD_DIR / "fmus"))


FMU_DIR: Path = fmu_dir()
"""FMU folder at import time ($FMU_DIR or build/fmus)."""
