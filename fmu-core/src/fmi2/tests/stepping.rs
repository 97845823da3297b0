//! Steps: time and step-size checks, discard, NaN outputs, model errors, panics, status.

use std::os::raw::c_int;
use std::ptr;

use super::kit::*;
use super::probe::*;
use crate::fmi2::instance::State;
use crate::fmi2::*;

#[test]
fn do_step_checks_time_and_step_size() {
    let fmu = Fmu::new("steps");
    for (t, h, needle) in [
        (0.0, 0.0, "communicationStepSize = 0"),
        (0.0, -0.1, "communicationStepSize = -0.1"),
        (0.0, f64::NAN, "communicationStepSize = NaN"),
        (0.0, f64::INFINITY, "communicationStepSize = inf"),
        (
            0.5,
            0.1,
            "currentCommunicationPoint = 0.5 does not match the FMU's time 0",
        ),
        (-0.1, 0.1, "currentCommunicationPoint = -0.1"),
        (f64::NAN, 0.1, "currentCommunicationPoint = NaN"),
    ] {
        let x = lag(&fmu);
        x.init();
        assert_eq!(unsafe { fmi2DoStep(x.c, t, h, 1) }, Fmi2Status::Error);
        assert!(
            x.logged_error(&["fmi2DoStep", needle]),
            "{needle}: {:?}",
            x.msgs()
        );
    }
    // Drift is tolerated; the FMU's own time is used.
    let x = lag(&fmu);
    x.init();
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(unsafe { fmi2DoStep(x.c, t, 0.001, 1) }, Fmi2Status::Ok);
        t += 0.001; // accumulates rounding differently from a product
    }
    assert_eq!(
        unsafe { fmi2DoStep(x.c, 1.0 + 1e-12, 0.001, 1) },
        Fmi2Status::Ok
    );
    // Going back in time is refused, naming both times.
    assert_eq!(unsafe { fmi2DoStep(x.c, 0.5, 0.001, 1) }, Fmi2Status::Error);
    x.assert_logged_error(&["currentCommunicationPoint = 0.5", "FMU's time 1.00"]);
}

#[test]
fn step_results_follow_the_lag() {
    let fmu = Fmu::new("physics");
    let h = lag(&fmu);
    h.init();
    let ys = h.run(100, 0.01);
    // y(t) = 1 - exp(-t / 0.1) for u = 1 from y = 0.
    let y = f64::from_bits(ys[99]);
    assert!((y - (1.0 - (-10.0f64).exp())).abs() < 1e-12, "{y}");
    let mut t = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(h.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        Fmi2Status::Ok
    );
    assert!((t - 1.0).abs() < 1e-12);
}

#[test]
fn discard_leads_to_step_failed() {
    let p = probe_in(State::StepComplete);
    assert_eq!(p.step(0.1), Fmi2Status::Ok);
    let before = p.get_state();
    assert_eq!(p.si(pvr::FAULT, FAULT_DISCARD), Fmi2Status::Ok);
    assert_eq!(p.step(0.1), Fmi2Status::Discard);
    assert_eq!(p.state(), State::StepFailed);
    assert!(p
        .msgs()
        .iter()
        .any(|m| m.status == Fmi2Status::Warning as c_int
            && m.text.contains("stopped early at t = 0.15")));
    let mut t = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(p.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        Fmi2Status::Ok
    );
    assert_eq!(t, 0.1 + 0.05);
    let mut term = 0;
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(p.c, FMI2_TERMINATED, &mut term) },
        Fmi2Status::Ok
    );
    assert_eq!(term, FMI2_TRUE);
    assert_eq!(
        p.gr(pvr::Y).0,
        Fmi2Status::Ok,
        "outputs readable at the stop time"
    );
    // Back to the state before the discarded step: stepComplete, not terminated.
    assert_eq!(unsafe { fmi2SetFMUstate(p.c, before) }, Fmi2Status::Ok);
    assert_eq!(p.state(), State::StepComplete);
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(p.c, FMI2_TERMINATED, &mut term) },
        Fmi2Status::Ok
    );
    assert_eq!(term, FMI2_FALSE);
    assert_eq!(p.time(), 0.1);
    assert_eq!(p.step(0.05), Fmi2Status::Ok);
    // Or terminate after a discard.
    let p = probe_in(State::StepFailed);
    assert_eq!(unsafe { fmi2Terminate(p.c) }, Fmi2Status::Ok);
}

#[test]
fn nan_output_is_never_published() {
    let p = probe_in(State::StepComplete);
    p.si(pvr::FAULT, FAULT_NAN);
    assert_eq!(p.step(0.01), Fmi2Status::Error);
    p.assert_logged_error(&["fmi2DoStep", "output 'y'", "NaN"]);
    assert_eq!(p.state(), State::Error);
}

#[test]
fn model_errors_and_warnings_are_forwarded() {
    let p = probe_in(State::StepComplete);
    p.si(pvr::FAULT, FAULT_ERROR);
    assert_eq!(p.step(0.01), Fmi2Status::Error);
    p.assert_logged_error(&[
        "fmi2DoStep",
        "step from t = 0",
        "probe refuses: 100% broken",
    ]);
    assert_eq!(p.state(), State::Error);
    let p = probe_in(State::StepComplete);
    p.si(pvr::FAULT, FAULT_WARNING);
    assert_eq!(p.step(0.01), Fmi2Status::Warning);
    assert_eq!(p.state(), State::StepComplete);
    assert!(p
        .msgs()
        .iter()
        .any(|m| m.status == Fmi2Status::Warning as c_int && m.text == "probe: rough step"));
    assert_eq!(p.step(0.01), Fmi2Status::Warning);
}

#[test]
fn a_panic_becomes_fatal_and_never_unwinds() {
    let p = probe_in(State::StepComplete);
    p.si(pvr::FAULT, FAULT_PANIC);
    assert_eq!(p.step(0.01), Fmi2Status::Fatal);
    assert!(p
        .msgs()
        .iter()
        .any(|m| m.status == Fmi2Status::Fatal as c_int
            && m.text
                .contains("fmi2DoStep: internal error (panic: probe panics on purpose)")));
    assert_eq!(p.state(), State::Fatal);
    assert_eq!(p.reset(), Fmi2Status::Error);
    assert_eq!(p.gr(pvr::Y).0, Fmi2Status::Error);
    assert_eq!(p.state(), State::Fatal);
}

#[test]
fn status_kinds() {
    let p = probe_in(State::StepComplete);
    let mut v = Fmi2Status::Ok;
    assert_eq!(
        unsafe { fmi2GetStatus(p.c, FMI2_PENDING_STATUS, &mut v) },
        Fmi2Status::Discard
    );
    assert_eq!(
        unsafe { fmi2GetRealStatus(p.c, FMI2_TERMINATED, &mut 0.0) },
        Fmi2Status::Discard
    );
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(p.c, FMI2_LAST_SUCCESSFUL_TIME, &mut 0) },
        Fmi2Status::Discard
    );
    assert_eq!(
        p.state(),
        State::StepComplete,
        "discard leaves the state alone"
    );
    assert_eq!(
        unsafe { fmi2GetRealStatus(p.c, 17, &mut 0.0) },
        Fmi2Status::Error
    );
    assert!(p.logged_error(&["status kind 17"]));
    let p = probe_in(State::StepComplete);
    assert_eq!(
        unsafe { fmi2GetRealStatus(p.c, FMI2_LAST_SUCCESSFUL_TIME, ptr::null_mut()) },
        Fmi2Status::Error
    );
    assert!(p.logged_error(&["value is NULL"]));
}
