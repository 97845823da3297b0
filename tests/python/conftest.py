"""Shared fixtures: the FMUs built by `cargo xtask build-fmus`."""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

import pytest

from axial_piston_fmus.paths import fmu_dir

FMU_DIR = fmu_dir()


def command(name: str) -> list[str]:
    """The argv prefix of a console command of the package, as installed in
    this venv by `pip install -e .` (so a test of it also tests the entry point)."""
    exe = Path(sys.executable).parent / name
    if not exe.is_file():
        raise RuntimeError(f"console command {name} is not installed in {exe.parent}; run 'pip install -e .'")
    return [str(exe)]


def all_fmus() -> list[Path]:
    fmus = sorted(FMU_DIR.glob("*.fmu"))
    if not fmus:
        raise RuntimeError(f"no FMUs in {FMU_DIR}; run 'cargo xtask build-fmus' first")
    return fmus


@pytest.fixture(scope="session")
def pv360() -> Path:
    p = FMU_DIR / "PVplus_360.fmu"
    assert p.exists(), f"{p} missing; run 'cargo xtask build-fmus'"
    return p


@pytest.fixture()
def unzipped(pv360: Path):
    from fmpy import extract

    d = tempfile.mkdtemp(prefix="fmu test ünï %20 ")
    extract(str(pv360), d)
    yield Path(d)
    shutil.rmtree(d, ignore_errors=True)


# With `pytest -n N --dist loadfile` (scripts/test.sh) the run ends when its
# last file does: start the longest files first (measured: the GA twin
# experiment ~6 min, the SSP coupling errors ~5 min, joint tuning ~2.5 min on
# a loaded 2-core machine). Only the order changes; the order within a file
# is kept.
SLOW_FIRST = [
    "test_validation_twin.py",
    "test_ssp.py",
    "test_validation_joint.py",
    "test_validation_twin_model_form.py",
    "test_validation_twin_operating.py",
    "test_hp.py",
    "test_regeneration.py",
    "test_fmus.py",
    "test_mmc.py",
]


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    rank = {name: i for i, name in enumerate(SLOW_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))
