"""D1FB valve FMU alone on fixed loads through fmpy (d1fb_characteristics):
flow vs command monotonic with the configured overlap, square-root law
around 5 bar per metering edge, saturation at the E01H flow limit. The
Rust tests (fmu-core components::tests::d1fb_*) check the same physics in
more detail; these check it through the built FMU's C interface."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from axial_piston_fmus import d1fb_characteristics as dc
from axial_piston_fmus.units import BAR
from conftest import FMU_DIR


@pytest.mark.parametrize("overlap_mm", [0.0, 0.3, -0.1])
@pytest.mark.parametrize("shape", ["circular", "square"])
def test_flow_vs_command_is_monotonic_and_opens_after_the_overlap(overlap_mm: float, shape: str) -> None:
    c = dc.flow_vs_command(overlap_mm, shape, "signal", n=41, fmu_dir=FMU_DIR)
    assert np.all(np.diff(c.q_a) >= -1e-12), "flow must not fall with a rising command"
    # full command: the nominal flow at 5 bar per edge, both directions
    assert c.q_a[-1] == pytest.approx(c.q_nom, rel=3e-3)
    assert c.q_a[0] == pytest.approx(-c.q_nom, rel=3e-3)
    # threshold from the data alone: overlap / (overlap + hole size); the
    # hole size follows from Q_nom at 5 bar (2 circular holes or 2 squares)
    area_full = c.q_nom / (0.7 * np.sqrt(2 * 5 * BAR / 870.0)) * (1 + (0.2 / 5) ** 2) ** 0.25
    size = np.sqrt(4 * area_full / (2 * np.pi)) if shape == "circular" else np.sqrt(area_full / 2)
    th = max(overlap_mm * 1e-3, 0.0) / (overlap_mm * 1e-3 + size)
    assert c.threshold == pytest.approx(th, abs=1e-9)
    leak = 2 * 2e-14 * 5 * BAR
    closed = np.abs(c.command) < th - 1e-9
    if overlap_mm > 0:
        assert closed.sum() >= 3
        assert np.all(np.abs(c.q_a[closed]) <= leak * 1.01), "only leakage inside the overlap"
    opened = c.command > th + 0.05
    assert np.all(c.q_a[opened] > 50 * leak)
    if overlap_mm < 0:
        # underlap: flow changes at once around the centre
        k = np.argmin(np.abs(c.command))
        assert c.q_a[k + 1] - c.q_a[k - 1] > 0.05 * c.q_nom


def test_flow_follows_the_square_root_law_and_saturates_at_the_e01h_limit() -> None:
    c = dc.flow_vs_dp(fmu_dir=FMU_DIR)
    law = c.q_nom * np.sqrt(c.dp / c.dp_nom)
    lim = dc.table_limit(c, c.dp)
    leak = 2e-14 * c.dp
    around = (c.dp >= 2 * BAR) & (c.dp <= 10 * BAR)
    assert around.sum() >= 5
    np.testing.assert_allclose(c.q[around], law[around], rtol=3e-3)
    limited = lim < law
    assert limited.sum() >= 10, "the sweep reaches the limit"
    np.testing.assert_allclose(c.q[limited] - leak[limited], lim[limited], rtol=1e-6)
    assert np.all(c.q - leak <= np.minimum(law, lim) * (1 + 3e-3))
    # the limit makes the flow fall again at high pressure drop (table shape)
    assert c.q[-1] < 0.8 * c.q.max()


def test_script_writes_its_plots(tmp_path: Path) -> None:
    rc = dc.main(["--fmu-dir", str(FMU_DIR), "--out", str(tmp_path), "--overlap", "0", "--shape", "square"])
    assert rc == 0
    for n in ("d1fb_flow_vs_command.png", "d1fb_flow_vs_dp.png"):
        assert (tmp_path / n).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
