"""Shared command-line pieces: loading tests, preprocessing options, errors."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

from ..paths import fmu_dir
from .data import DataError, check_rating, read_test
from .preprocess import PreprocessReport, PreprocessSettings, preprocess
from .simulate import SimSetup, build_setup, fmu_path


def default_fmu_dir() -> Path:
    return fmu_dir()


def add_data_options(ap: argparse.ArgumentParser) -> None:
    ap.add_argument(
        "tests", nargs="+", type=Path, metavar="CSV", help="measured-data files (format: docs/measured-data.md)"
    )
    ap.add_argument(
        "--preset",
        choices=["pvplus", "c24_d1fb"],
        default=None,
        help="validation setup; default: the file's '# preset:' line",
    )
    ap.add_argument(
        "--fmu-dir",
        type=Path,
        default=default_fmu_dir(),
        help="folder with the machine (and controller) FMUs (default: $FMU_DIR or build/fmus)",
    )
    ap.add_argument(
        "--fmu",
        type=Path,
        default=None,
        help="machine FMU to use instead of the preset's one in --fmu-dir (e.g. a build-one result)",
    )
    ap.add_argument(
        "--dt",
        type=float,
        default=1e-3,
        help="resampling step = communication step of the simulation [s] (default 1e-3)",
    )
    ap.add_argument(
        "--cutoff",
        type=float,
        default=40.0,
        help="zero-phase low-pass cut-off [Hz] for every channel; 0 = off (default 40). The "
        "simulated target gets the same filter as the measured one before the comparison",
    )
    ap.add_argument(
        "--cutoff-input",
        type=float,
        default=150.0,
        help="cut-off [Hz] for the step channel (compensator pressure or solenoid command), the "
        "input whose steps drive the test: a low cut-off rounds its steps and that changes the "
        "excitation itself (default 150; 0 = no filter)",
    )
    ap.add_argument(
        "--cutoff-channel",
        action="append",
        default=[],
        metavar="CHANNEL=HZ",
        help="cut-off for one channel (0 = no filter), overrides the two above (repeat)",
    )
    ap.add_argument("--order", type=int, default=4, help="Butterworth order of the low-pass (default 4)")
    ap.add_argument(
        "--smooth", type=float, default=0.0, help="Savitzky-Golay smoothing window [s]; 0 = off (default 0)"
    )
    ap.add_argument(
        "--gap-samples",
        type=int,
        default=10,
        help="the change report lists gaps in the data longer than this many samples (default 10)",
    )
    ap.add_argument(
        "--pulsation",
        choices=["off", "mean", "table", "pistons"],
        default="mean",
        help="pulsation torque module: 'mean' (period mean, fast; default), the full 'table', or 'pistons' "
        "(every displacement chamber resolved; some 10x slower than mean)",
    )
    ap.add_argument("--tolerance", type=float, default=1e-6, help="FMU relative tolerance (default 1e-6)")
    ap.add_argument(
        "--from-time",
        type=float,
        default=0.0,
        help="the objective and the metrics count from this time [s] (default 0)",
    )
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="FMU parameter or start value (SI) for every simulation, e.g. friction.stick_band=0.01 (repeat)",
    )


def parse_sets(items: list[str]) -> dict[str, float]:
    out = {}
    for it in items:
        if "=" not in it:
            raise SystemExit(f"error: --set '{it}' is not NAME=VALUE")
        k, v = it.split("=", 1)
        try:
            out[k.strip()] = float(v)
        except ValueError:
            raise SystemExit(f"error: --set '{it}': '{v}' is not a number (SI units)") from None
    return out


def load(args: argparse.Namespace) -> list[tuple[SimSetup, PreprocessReport]]:
    extra = parse_sets(args.set)
    over = {}
    for it in args.cutoff_channel:
        if "=" not in it:
            raise SystemExit(f"error: --cutoff-channel '{it}' is not CHANNEL=HZ")
        k, v = it.split("=", 1)
        try:
            over[k.strip()] = float(v) or None
        except ValueError:
            raise SystemExit(f"error: --cutoff-channel '{it}': '{v}' is not a number") from None
    out = []
    for p in args.tests:
        test = read_test(p, args.preset)
        fmu = Path(args.fmu) if args.fmu else fmu_path(args.fmu_dir, test.preset.fmu)
        if fmu.is_file():
            check_variables(fmu, list(extra) + list(parse_sets(getattr(args, "param", []) or [])), "--set/--param")
            rated = extra.get("machine.pressure_rated", fmu_start_values(fmu).get("machine.pressure_rated"))
            if rated:
                check_rating(test, rated, fmu.name)
        per = {test.preset.step_channel: args.cutoff_input or None, **over}
        settings = PreprocessSettings(
            dt=args.dt,
            cutoff=args.cutoff or None,
            order=args.order,
            smooth_window=args.smooth or None,
            cutoff_per_channel=tuple(per.items()),
            gap_samples=args.gap_samples,
        )
        tp, rep = preprocess(test, settings)
        s = build_setup(
            tp,
            args.fmu_dir,
            pulsation=args.pulsation,
            tolerance=args.tolerance,
            extra_start_values=extra,
            weight_start=args.from_time,
            fmu=args.fmu,
        )
        out.append((s, rep))
    return out


def check_variables(fmu: str | Path, names: list[str], option: str) -> None:
    """ValueError naming every one of ``names`` that is no variable of the FMU, with "did you mean"."""
    import difflib

    from fmpy import read_model_description

    known = [v.name for v in read_model_description(str(fmu), validate=False).modelVariables]
    bad = []
    for n in names:
        if n not in known:
            close = difflib.get_close_matches(n, known, n=2, cutoff=0.75)
            bad.append(f"'{n}'" + (" (did you mean " + " or ".join(f"'{c}'" for c in close) + "?)" if close else ""))
    if bad:
        raise ValueError(f"{option}: {Path(fmu).name} has no variable {', '.join(bad)}")


def fmu_start_values(fmu: str | Path) -> dict[str, float]:
    """Start values of the FMU's Real, Integer and Enumeration parameters (SI), by name."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu), validate=False)
    out = {}
    for v in md.modelVariables:
        if v.causality == "parameter" and v.start is not None and v.type in ("Real", "Integer", "Enumeration"):
            try:
                out[v.name] = float(v.start)
            except ValueError:
                pass
    return out


def run_main(main: Callable[[], int]) -> None:
    """Exit 1 with a one-line message on a data/FMU/usage problem, no traceback."""
    try:
        sys.exit(main())
    except (DataError, FileNotFoundError, ValueError, KeyError) as e:
        print(f"error: {e.args[0] if e.args else e}", file=sys.stderr)
        sys.exit(1)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        sys.exit(130)
