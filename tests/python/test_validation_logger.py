"""The Evaluator's FMU logger and fmpy's process-wide logger proxy.

fmpy's native proxy (``fmpy.logging.addLoggerProxy``, which formats the
variadic message) keeps one target per process: each call replaces it with the
logger of the struct it is given, and every FMU instantiated with a proxied
struct logs through that one target -- fmpy's default callbacks (used by
``simulate_ssp`` and ``FMU2Slave.instantiate()``) among them. An Evaluator that
registered a logger of its own which died with it left that target dangling:
the next message of any FMU in the process (study 1 warns once in its first
``fmi2DoStep``) jumped into freed memory. That was the segfault in
``simulate_ssp`` after the twin tests.

Checked here, in a child process (a crash fails the test instead of ending the
run), with Python's debug allocator (freed memory is overwritten, so a dangling
callback crashes every time instead of now and then): an Evaluator is created,
closed and collected, then an FMU with fmpy's default callbacks logs an error;
the child must survive and fmpy's printer must show that message. And while
two Evaluators live, each one's messages land in its own log, not on stdout.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

from conftest import FMU_DIR

CHILD = textwrap.dedent(
    """
    import gc, sys
    from types import SimpleNamespace

    import numpy as np
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    from axial_piston_fmus.validation.simulate import Evaluator

    fmu = sys.argv[1]
    BAD = 987654321  # no FMU has this value reference: fmi2SetReal logs an error naming it

    def setup():
        return SimpleNamespace(fmu=fmu, controller_fmu=None, time=np.array([0.0, 0.1]), inputs={})

    def log_error(slave, vr):
        try:
            slave.setReal([vr], [1.0])
        except Exception:
            pass

    a, b = Evaluator(setup()), Evaluator(setup())
    log_error(a.fmu, BAD)
    log_error(b.fmu, BAD + 1)
    print("A", [m for _, m in a.log], flush=True)
    print("B", [m for _, m in b.log], flush=True)
    a.close(); b.close()
    del a, b
    gc.collect()
    junk = [bytearray(256) for _ in range(50000)]  # reuse what was freed

    d = extract(fmu)
    md = read_model_description(d, validate=False)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="plain")
    s.instantiate()  # fmpy's default callbacks, as simulate_ssp uses them
    log_error(s, BAD + 2)
    s.freeInstance()
    print("SURVIVED", flush=True)
    """
)


def test_fmu_messages_after_an_evaluator_is_gone_do_not_crash_the_process(tmp_path: Path) -> None:
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    env = {**os.environ, "PYTHONMALLOC": "debug", "PYTHONFAULTHANDLER": "1"}
    r = subprocess.run(
        [sys.executable, str(script), str(FMU_DIR / "Volume.fmu")],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    out = r.stdout
    assert r.returncode == 0, f"child ended with {r.returncode}\nstdout:\n{out}\nstderr:\n{r.stderr[-3000:]}"
    assert "SURVIVED" in out
    lines = out.splitlines()
    a = next(ln for ln in lines if ln.startswith("A "))
    b = next(ln for ln in lines if ln.startswith("B "))
    # each Evaluator kept its own messages (the FMU names the value reference it refused)
    assert "987654321" in a and "987654322" not in a, a
    assert "987654322" in b and "987654321" not in b, b
    # the plain FMU's error reached fmpy's printer ("[ERROR] ..."); the Evaluators' did not
    printed = [ln for ln in lines if ln.startswith("[ERROR]")]
    assert len(printed) == 1 and "987654323" in printed[0], out
