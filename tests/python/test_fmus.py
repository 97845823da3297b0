"""Every FMU validates, simulates on its defaults, and reads back its start values."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import all_fmus


@pytest.mark.parametrize("fmu", all_fmus(), ids=lambda p: p.stem)
def test_fmpy_validate_reports_no_problems(fmu: Path) -> None:
    problems = validate_fmu(str(fmu))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("fmu", all_fmus(), ids=lambda p: p.stem)
def test_simulates_on_defaults_with_finite_outputs(fmu: Path) -> None:
    r = simulate_fmu(str(fmu))  # the DefaultExperiment of the FMU
    assert len(r) > 10
    for name in r.dtype.names:
        assert np.all(np.isfinite(r[name])), name


@pytest.mark.parametrize("fmu", all_fmus(), ids=lambda p: p.stem)
def test_parameters_read_back_as_start_values(fmu: Path, tmp_path: Path) -> None:
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu))
    d = extract(str(fmu), str(tmp_path / "x"))
    s = FMU2Slave(
        guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="defaults"
    )
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    checked = 0
    for v in md.modelVariables:
        if v.causality != "parameter" or v.start is None:
            continue
        if v.type == "Real":
            assert s.getReal([v.valueReference])[0] == float(v.start), v.name
        elif v.type in ("Integer", "Enumeration"):
            assert s.getInteger([v.valueReference])[0] == int(v.start), v.name
        elif v.type == "Boolean":
            assert s.getBoolean([v.valueReference])[0] == (v.start in ("true", "1", True)), v.name
        elif v.type == "String":
            assert s.getString([v.valueReference])[0].decode() == v.start, v.name
        checked += 1
    n_params = sum(1 for v in md.modelVariables if v.causality == "parameter")
    assert checked == n_params > 0, f"{checked} of {n_params} parameters have a start value"
    s.terminate()
    s.freeInstance()


@pytest.mark.parametrize("fmu", all_fmus(), ids=lambda p: p.stem)
def test_illegal_call_sequences_are_refused(fmu: Path, tmp_path: Path) -> None:
    """Calls the FMI 2.0 state machine forbids return an error (fmpy raises)
    on every FMU; after the error (the instance is then in the error state)
    fmi2Reset brings it back and a legal run works."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu))
    d = extract(str(fmu), str(tmp_path / "x"))
    out = next(v for v in md.modelVariables if v.causality == "output" and v.type == "Real")
    fixed = next(
        (v for v in md.modelVariables if v.causality == "parameter" and v.variability == "fixed" and v.type == "Real"),
        None,
    )
    h = 1e-3

    def legal_run(s: FMU2Slave) -> float:
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)
        return s.getReal([out.valueReference])[0]

    def init(s: FMU2Slave) -> None:
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()

    def running(s: FMU2Slave) -> None:
        init(s)
        s.exitInitializationMode()

    def terminated(s: FMU2Slave) -> None:
        running(s)
        s.terminate()

    cases = [
        ("get an output before initialization", lambda s: None, lambda s: s.getReal([out.valueReference])),
        ("doStep before initialization", lambda s: None, lambda s: s.doStep(0.0, h)),
        ("doStep in initialization mode", init, lambda s: s.doStep(0.0, h)),
        ("doStep with a negative step", running, lambda s: s.doStep(0.0, -h)),
        ("doStep after terminate", terminated, lambda s: s.doStep(0.0, h)),
        ("enterInitializationMode twice", init, lambda s: s.enterInitializationMode()),
    ]
    if fixed is not None:
        cases.append(
            (
                "set a fixed parameter after initialization",
                running,
                lambda s: s.setReal([fixed.valueReference], [float(fixed.start or 0.0)]),
            )
        )
    ref = None
    for what, prepare, call in cases:
        s = FMU2Slave(
            guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="seq"
        )
        s.instantiate()
        prepare(s)
        with pytest.raises(FMICallException):
            call(s)
            pytest.fail(f"{fmu.stem}: {what} was accepted")
        s.reset()
        y = legal_run(s)
        assert np.isfinite(y), what
        ref = y if ref is None else ref
        assert y == ref, f"{fmu.stem}: after '{what}' and reset the run differs"
        s.terminate()
        s.freeInstance()


def _bad_parameter_values_are_refused(fmu: Path, md: object, d: str, capfd: pytest.CaptureFixture) -> None:
    """NaN and values beyond the declared max of a Real parameter, set before
    initialization, give fmi2Error naming the parameter."""
    from fmpy.fmi2 import FMU2Slave

    params = [v for v in md.modelVariables if v.causality == "parameter" and v.type == "Real"]
    assert params, f"{fmu.stem} has neither a Real input nor a Real parameter"
    v = next((x for x in params if x.max is not None), params[0])
    for bad in [float("nan")] + ([float(v.max) * 2 + 1] if v.max is not None else []):
        s = FMU2Slave(
            guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad"
        )
        s.instantiate(loggingOn=True)
        capfd.readouterr()
        with pytest.raises(FMICallException):
            s.setReal([v.valueReference], [bad])
        log = capfd.readouterr()
        assert v.name in log.out + log.err, f"{fmu.stem}: the error log must name '{v.name}'"
        s.freeInstance()


@pytest.mark.parametrize("fmu", all_fmus(), ids=lambda p: p.stem)
def test_bad_input_values_are_refused_with_the_variable_named(
    fmu: Path, tmp_path: Path, capfd: pytest.CaptureFixture
) -> None:
    """NaN and values outside an input's declared min/max give fmi2Error with a
    log line naming the variable; the instance recovers after fmi2Reset."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu))
    d = extract(str(fmu), str(tmp_path / "x"))
    inputs = [v for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
    if not inputs:  # a source without inputs (SignalSource): its Real parameters instead
        _bad_parameter_values_are_refused(fmu, md, d, capfd)
        return
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
    s.instantiate(loggingOn=True)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    v = next((x for x in inputs if x.max is not None), inputs[0])
    for bad in [float("nan")] + ([float(v.max) * 2 + 1] if v.max is not None else []):
        capfd.readouterr()
        with pytest.raises(FMICallException):
            s.setReal([v.valueReference], [bad])
        log = capfd.readouterr()
        assert v.name in log.out + log.err, f"{fmu.stem}: the error log must name '{v.name}'"
        s.reset()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    s.terminate()
    s.freeInstance()
