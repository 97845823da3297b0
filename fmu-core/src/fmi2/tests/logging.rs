//! Logging control: categories, logCalls, loggingOn.

use std::os::raw::c_int;
use std::ptr;

use super::kit::*;
use super::probe::*;
use crate::fmi2::instance::State;
use crate::fmi2::*;

#[test]
fn debug_logging_categories() {
    let fmu = Fmu::new("logging");
    let h = lag(&fmu);
    // Unknown category: error naming it and the allowed ones.
    let cats = [c"logEvents".as_ptr(), c"logNonsense".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 1, 2, cats.as_ptr()) },
        Fmi2Status::Error
    );
    assert!(h.logged_error(&[
        "categories[1] = 'logNonsense'",
        "logEvents, logStatusWarning, logStatusError, logCalls"
    ]));
    let h = lag(&fmu);
    let np: Fmi2String = ptr::null();
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 1, 1, &np) },
        Fmi2Status::Error
    );
    // logCalls on: every call is logged (Info status, its category).
    let h = lag(&fmu);
    let cats = [c"logCalls".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 1, 1, cats.as_ptr()) },
        Fmi2Status::Ok
    );
    h.init();
    h.sr(U, 0.25);
    h.step(0.01);
    let calls: Vec<Msg> = h
        .msgs()
        .into_iter()
        .filter(|m| m.category == "logCalls")
        .collect();
    assert!(calls.iter().all(|m| m.status == Fmi2Status::Ok as c_int));
    for needle in [
        "fmi2SetupExperiment(",
        "fmi2EnterInitializationMode(",
        "fmi2ExitInitializationMode(",
        "u (vr 2) = 0.25",
        "fmi2DoStep(currentCommunicationPoint=0, communicationStepSize=0.01",
    ] {
        assert!(
            calls.iter().any(|m| m.text.contains(needle)),
            "{needle}: {calls:?}"
        );
    }
    // Logging off: no info, errors still come through.
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 0, 0, ptr::null()) },
        Fmi2Status::Ok
    );
    h.clear();
    h.step(0.01);
    assert!(h.msgs().is_empty());
    h.sr(U, f64::NAN);
    assert!(h.logged_error(&["'u'"]));
    // loggingOn at instantiation enables everything.
    let v = instantiate("verbose", FMI2_CO_SIMULATION, &fmu.guid, &fmu.uri1, true);
    assert!(!v.c.is_null());
    v.init();
    assert!(
        v.logged(&["fmi2Instantiate(instanceName=\"verbose\", fmuType=1"]),
        "{:?}",
        v.msgs()
    );
    assert!(v.logged(&["fmi2ExitInitializationMode()"]));
}

#[test]
fn model_info_messages_respect_categories() {
    let p = probe_in(State::StepComplete);
    p.si(pvr::FAULT, FAULT_DISCARD);
    p.step(0.01);
    assert!(
        !p.logged(&["stopping half way"]),
        "Info suppressed with logging off"
    );
    let p = probe_in(State::StepComplete);
    let cats = [c"logEvents".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(p.c, 1, 1, cats.as_ptr()) },
        Fmi2Status::Ok
    );
    p.si(pvr::FAULT, FAULT_DISCARD);
    p.step(0.01);
    assert!(p
        .msgs()
        .iter()
        .any(|m| m.category == "logEvents" && m.text == "probe: stopping half way"));
    assert!(
        !p.msgs().iter().any(|m| m.category == "logCalls"),
        "only the chosen category"
    );
}
