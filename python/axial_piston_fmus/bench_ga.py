"""Benchmark: wall time of a full GA run of the thesis's size on this machine.

Generates a synthetic PVplus 360 test-1-like profile (start at max, steps
down to ~0.1 of max (about 2 deg) and back up, hold phases, a slow ramp;
2.4 s; model output with known friction read by an LVDT model, with noise -
not rig data), preprocesses it like tune (1 ms grid, 40 Hz zero-phase
low-pass, 150 Hz on the compensator pressure) and runs the GA with the thesis's settings (50 individuals,
reproduction ratio 75 %, 22 generations, mutation probability 25 %,
amplitude 0.3) on a dask LocalCluster of --workers processes. Prints a
progress line per generation, then wall time, evaluations and evaluations/s.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

from .paths import fmu_dir
from .validation.data import read_test
from .validation.preprocess import PreprocessSettings, preprocess
from .validation.simulate import build_setup
from .validation.synthetic import TRUE_FRICTION, make_pvplus_test
from .validation.tuning import FRICTION, GASettings, Pool, Progress, run_ga


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="bench_ga", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "--fmu", type=Path, default=fmu_dir() / "PVplus_360.fmu", help="machine FMU (default $FMU_DIR/PVplus_360.fmu)"
    )
    ap.add_argument("--workers", type=int, default=2, help="dask worker processes (default 2)")
    ap.add_argument("--scheduler", default=None, help="use an existing dask scheduler instead of a local cluster")
    ap.add_argument("--pop", type=int, default=50, help="individuals per generation (default 50)")
    ap.add_argument("--generations", type=int, default=22, help="generations (default 22)")
    ap.add_argument(
        "--seeds",
        type=int,
        nargs="+",
        default=[1],
        help="GA runs (one per seed; default 1: one full run; the tuner's default is 1 2 3)",
    )
    ap.add_argument(
        "--amplitude-final",
        type=float,
        default=1.0,
        help="mutation amplitude at the last generation / first (default 1: constant, thesis)",
    )
    ap.add_argument("--pulsation", choices=["mean", "table"], default="mean", help="pulsation module (default mean)")
    ap.add_argument("--snapshot", action="store_true", help="start evaluations from the warm-up FMU state")
    a = ap.parse_args(argv)
    if not a.fmu.is_file():
        print(f"error: FMU {a.fmu} not found (set FMU_DIR or --fmu)", file=sys.stderr)
        return 1
    d = Path(tempfile.mkdtemp(prefix="bench_ga_"))
    p = make_pvplus_test(d / "synthetic_test1.csv", a.fmu)
    tp, _ = preprocess(
        read_test(p), PreprocessSettings(dt=1e-3, cutoff=40.0, cutoff_per_channel=(("p_control", 150.0),))
    )
    s = build_setup(tp, a.fmu.parent, pulsation=a.pulsation, fmu=a.fmu)
    st = GASettings(pop_size=a.pop, generations=a.generations, seeds=tuple(a.seeds), amplitude_final=a.amplitude_final)
    print(
        f"synthetic profile {s.stop:.2f} s on a {s.step * 1e3:g} ms grid; known friction "
        + ", ".join(f"{k}={v:g}" for k, v in TRUE_FRICTION.items())
    )
    print(
        f"GA {st.pop_size} x {st.generations}, {st.n_offsprings} offspring/generation, seeds {st.seeds}: "
        f"{st.evaluations_per_seed() * len(st.seeds)} evaluations planned"
    )
    t0 = time.time()
    with Pool([s], FRICTION, scheduler=a.scheduler, n_workers=a.workers, snapshot=a.snapshot) as pool:
        t_cluster = time.time() - t0
        res = run_ga(pool, st, Progress())
        workers = pool.n_workers
    wall = res.wall_time
    print(
        f"\nBENCHMARK: GA {st.pop_size} x {st.generations} x {len(st.seeds)} seed(s) on {workers} dask workers "
        f"({os.cpu_count()} CPUs): wall time {wall:.1f} s, {res.evaluations} evaluations, "
        f"{res.evaluations / wall:.1f} evaluations/s (cluster start {t_cluster:.1f} s not included)"
    )
    print("best: " + ", ".join(f"{n}={v:.4g}" for n, v in res.as_dict().items()) + f", J = {res.objective:.4g} rad^2 s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
