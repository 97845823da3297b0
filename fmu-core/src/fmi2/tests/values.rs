//! Getters and setters: start values, round trips, what may be set when, ranges.

use std::ffi::CStr;
use std::os::raw::{c_char, c_int};
use std::ptr;

use super::kit::*;
use super::probe::*;
use crate::fmi2::instance::State;
use crate::fmi2::*;

#[test]
fn defaults_read_back_as_start_values() {
    let fmu = Fmu::new("defaults");
    let h = lag(&fmu);
    assert_eq!(h.setup(), Fmi2Status::Ok);
    assert_eq!(h.enter(), Fmi2Status::Ok);
    assert_eq!(h.real(TAU), 0.1);
    assert_eq!(h.real(Y0), 0.0);
    assert_eq!(h.real(U), 1.0);
    assert_eq!(h.real(Y), 0.0);
    // Several at once.
    let vrs = [TAU, Y0, U, Y];
    let mut out = [f64::NAN; 4];
    assert_eq!(
        unsafe { fmi2GetReal(h.c, vrs.as_ptr(), 4, out.as_mut_ptr()) },
        Fmi2Status::Ok
    );
    assert_eq!(out, [0.1, 0.0, 1.0, 0.0]);
    let p = probe_in(State::InitializationMode);
    assert_eq!(p.gi(pvr::N), (Fmi2Status::Ok, 3));
    assert_eq!(p.gi(pvr::MODE), (Fmi2Status::Ok, 1));
    assert_eq!(p.gb(pvr::FLAG), (Fmi2Status::Ok, FMI2_TRUE));
    assert_eq!(p.gs(pvr::LABEL), (Fmi2Status::Ok, "abc".into()));
    assert_eq!(p.gr(pvr::K2), (Fmi2Status::Ok, 0.2));
    assert_eq!(p.gr(pvr::C0), (Fmi2Status::Ok, 7.0));
}

#[test]
fn set_get_round_trips() {
    let fmu = Fmu::new("roundtrip");
    let h = lag(&fmu);
    assert_eq!(h.sr(TAU, 0.25), Fmi2Status::Ok); // instantiated
    assert_eq!(h.setup(), Fmi2Status::Ok);
    assert_eq!(h.enter(), Fmi2Status::Ok);
    let vrs = [Y0, U];
    let vals = [0.5, -3.0];
    assert_eq!(
        unsafe { fmi2SetReal(h.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        Fmi2Status::Ok
    );
    assert_eq!((h.real(TAU), h.real(Y0), h.real(U)), (0.25, 0.5, -3.0));

    let p = probe_in(State::Instantiated);
    assert_eq!(p.si(pvr::N, 7), Fmi2Status::Ok);
    assert_eq!(p.si(pvr::MODE, 3), Fmi2Status::Ok);
    assert_eq!(p.sb(pvr::FLAG, 42), Fmi2Status::Ok); // any non-zero is true
    assert_eq!(p.ss(pvr::LABEL, "grüße 100%"), Fmi2Status::Ok);
    assert_eq!(p.setup(), Fmi2Status::Ok);
    assert_eq!(p.enter(), Fmi2Status::Ok);
    assert_eq!(p.gi(pvr::N), (Fmi2Status::Ok, 7));
    assert_eq!(p.gi(pvr::MODE), (Fmi2Status::Ok, 3));
    assert_eq!(p.gb(pvr::FLAG), (Fmi2Status::Ok, FMI2_TRUE));
    assert_eq!(p.sb(pvr::FLAG, 0), Fmi2Status::Ok);
    assert_eq!(p.gb(pvr::FLAG), (Fmi2Status::Ok, FMI2_FALSE));
    assert_eq!(p.gs(pvr::LABEL), (Fmi2Status::Ok, "grüße 100%".into()));
}

#[test]
fn get_string_pointers_stay_valid_until_the_next_call() {
    let p = probe_in(State::InitializationMode);
    let vrs = [pvr::LABEL, pvr::LABEL];
    let mut out = [ptr::null::<c_char>(); 2];
    assert_eq!(
        unsafe { fmi2GetString(p.c, vrs.as_ptr(), 2, out.as_mut_ptr()) },
        Fmi2Status::Ok
    );
    // Other calls in between do not invalidate them.
    assert_eq!(p.gr(pvr::Y).0, Fmi2Status::Ok);
    assert_eq!(p.sr(pvr::U, 3.0), Fmi2Status::Ok);
    unsafe {
        assert_eq!(CStr::from_ptr(out[0]).to_str().unwrap(), "abc");
        assert_eq!(CStr::from_ptr(out[1]).to_str().unwrap(), "abc");
    }
}

#[test]
fn nan_and_inf_are_refused_naming_the_variable() {
    let fmu = Fmu::new("nan");
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let h = lag(&fmu);
        h.init();
        assert_eq!(h.sr(U, bad), Fmi2Status::Error);
        h.assert_logged_error(&["fmi2SetReal", "'u'", "finite"]);
        assert_eq!(h.state(), State::Error);
        assert_eq!(h.real(U), 1.0, "nothing written");
    }
}

#[test]
fn a_failing_set_writes_nothing() {
    let p = probe_in(State::InitializationMode);
    let vrs = [pvr::U, pvr::TAU, pvr::Y];
    let vals = [5.0, 0.3, 1.0];
    assert_eq!(
        unsafe { fmi2SetReal(p.c, vrs.as_ptr(), 3, vals.as_ptr()) },
        Fmi2Status::Error
    );
    assert!(p.logged_error(&["'y'", "output"]));
    assert_eq!(p.gr(pvr::U), (Fmi2Status::Ok, 1.0));
    assert_eq!(p.gr(pvr::TAU), (Fmi2Status::Ok, 0.1));
}

#[test]
fn bad_value_references_types_and_pointers() {
    let fmu = Fmu::new("badvr");
    let h = lag(&fmu);
    h.init();
    assert_eq!(h.gr(99).0, Fmi2Status::Error);
    h.assert_logged_error(&["fmi2GetReal", "value reference 99", "valid: 0 .. 4"]);
    h.reset();
    h.init();
    assert_eq!(h.sr(1234, 1.0), Fmi2Status::Error);
    assert!(h.logged_error(&["fmi2SetReal", "value reference 1234"]));
    h.reset();
    h.init();
    assert_eq!(h.gi(TAU).0, Fmi2Status::Error);
    h.assert_logged_error(&["fmi2GetInteger", "'tau'", "Real", "use fmi2GetReal"]);
    h.reset();
    h.init();
    assert_eq!(h.si(U, 1), Fmi2Status::Error);
    assert!(h.logged_error(&["fmi2SetInteger", "'u'", "use fmi2SetReal"]));
    // nvr == 0: nothing to do, NULL arrays fine.
    h.reset();
    h.init();
    unsafe {
        assert_eq!(
            fmi2GetReal(h.c, ptr::null(), 0, ptr::null_mut()),
            Fmi2Status::Ok
        );
        assert_eq!(
            fmi2SetReal(h.c, ptr::null(), 0, ptr::null()),
            Fmi2Status::Ok
        );
        assert_eq!(
            fmi2GetString(h.c, ptr::null(), 0, ptr::null_mut()),
            Fmi2Status::Ok
        );
    }
    // NULL arrays with nvr > 0.
    unsafe {
        assert_eq!(
            fmi2GetReal(h.c, ptr::null(), 1, &mut 0.0),
            Fmi2Status::Error
        );
        assert!(h.logged_error(&["fmi2GetReal", "vr[] is NULL"]));
        h.reset();
        h.init();
        assert_eq!(fmi2SetReal(h.c, &U, 1, ptr::null()), Fmi2Status::Error);
        assert!(h.logged_error(&["fmi2SetReal", "value[] is NULL"]));
    }
    let p = probe_in(State::InitializationMode);
    let np: Fmi2String = ptr::null();
    assert_eq!(
        unsafe { fmi2SetString(p.c, &pvr::LABEL, 1, &np) },
        Fmi2Status::Error
    );
    assert!(p.logged_error(&["fmi2SetString", "value[0]", "NULL"]));
}

#[test]
fn ranges_are_errors_for_parameters_and_inputs() {
    let p = probe_in(State::InitializationMode);
    assert_eq!(p.sr(pvr::TAU, -1.0), Fmi2Status::Error);
    p.assert_logged_error(&["'tau'", "-1 s", "allowed 0.000001 .. 1000000 s"]);
    // Inputs outside their declared min/max are errors too (a negative
    // absolute pressure is no operating point), and nothing is written.
    let p = probe_in(State::StepComplete);
    assert_eq!(p.sr(pvr::U, 250.0), Fmi2Status::Error);
    p.assert_logged_error(&["'u' = 250", "-100 .. 100"]);
    let p = probe_in(State::Instantiated);
    assert_eq!(p.si(pvr::N, 11), Fmi2Status::Error);
    assert!(p.logged_error(&["'n' = 11", "allowed 1 .. 10"]));
    let p = probe_in(State::StepComplete);
    assert_eq!(p.si(pvr::FAULT, 9), Fmi2Status::Error);
}

/// `fmu.input_range = clamp` (every FMU has it): an input outside its
/// range takes the nearest bound, the call returns fmi2Warning, the getter
/// reads the clamped value, one log line names the variable, the value and
/// the bound until the input is back in range; NaN stays an error, and a
/// parameter out of range too.
#[test]
fn clamp_policy_clamps_inputs_and_logs_once_per_excursion() {
    let p = probe_in(State::Instantiated);
    let policy = p
        .inst()
        .model
        .registry()
        .by_name(crate::registry::INPUT_RANGE)
        .unwrap()
        .value_reference;
    let fresh = probe_in(State::InitializationMode);
    assert_eq!(
        fresh.gi(policy),
        (Fmi2Status::Ok, 1),
        "the default is error"
    );
    assert_eq!(p.si(policy, 2), Fmi2Status::Ok);
    p.init();
    assert_eq!(p.gi(policy), (Fmi2Status::Ok, 2));
    let clamp_lines = |p: &H| {
        p.msgs()
            .iter()
            .filter(|m| m.text.contains("'u' = ") && m.text.contains("clamped to"))
            .count()
    };
    assert_eq!(p.sr(pvr::U, 250.0), Fmi2Status::Warning);
    assert_eq!(p.real(pvr::U), 100.0);
    assert!(p.logged(&["'u' = 250", "-100 .. 100", "clamped to 100"]));
    assert_eq!(p.sr(pvr::U, 300.0), Fmi2Status::Warning);
    assert_eq!(p.real(pvr::U), 100.0);
    assert_eq!(clamp_lines(&p), 1, "logged once while out of range");
    assert_eq!(p.sr(pvr::U, -1e3), Fmi2Status::Warning);
    assert_eq!(p.real(pvr::U), -100.0);
    assert_eq!(clamp_lines(&p), 1, "still the same excursion");
    assert_eq!(p.sr(pvr::U, 5.0), Fmi2Status::Ok);
    assert_eq!(p.sr(pvr::U, -150.0), Fmi2Status::Warning);
    assert_eq!(clamp_lines(&p), 2, "a new excursion is logged again");
    assert_eq!(p.sr(pvr::U, f64::NAN), Fmi2Status::Error);
    assert!(p.logged_error(&["'u'", "finite"]));
    let p = probe_in(State::Instantiated);
    assert_eq!(p.si(policy, 2), Fmi2Status::Ok);
    assert_eq!(
        p.sr(pvr::TAU, -1.0),
        Fmi2Status::Error,
        "parameters are not clamped"
    );
}

#[test]
fn enumerations_must_name_an_item() {
    for bad in [0, 4, -1] {
        let p = probe_in(State::Instantiated);
        assert_eq!(p.si(pvr::MODE, bad), Fmi2Status::Error);
        p.assert_logged_error(&["'mode'", "enumeration 'Mode'", "1 = a, 2 = b, 3 = c"]);
    }
    let p = probe_in(State::Instantiated);
    assert_eq!(p.si(pvr::MODE, 2), Fmi2Status::Ok);
}

#[test]
fn what_can_be_set_when() {
    use State::*;
    // (vr, settable in instantiated, initializationMode, stepComplete)
    let cases: [(u32, [bool; 3]); 8] = [
        (pvr::TAU, [true, true, false]),  // fixed parameter
        (pvr::GAIN, [true, true, true]),  // tunable parameter
        (pvr::U, [true, true, true]),     // input
        (pvr::Y, [false, false, false]),  // output
        (pvr::K2, [false, false, false]), // calculated parameter
        (pvr::C0, [false, false, false]), // constant
        (pvr::N, [true, true, false]),    // fixed integer parameter
        (pvr::FAULT, [true, true, true]), // integer input
    ];
    for (vr, ok) in cases {
        for (i, state) in [Instantiated, InitializationMode, StepComplete]
            .into_iter()
            .enumerate()
        {
            let p = probe_in(state);
            let s = if vr == pvr::N || vr == pvr::FAULT {
                p.si(vr, 1)
            } else {
                let x = if vr == pvr::GAIN { 2.0 } else { 0.5 };
                p.sr(vr, x)
            };
            let name = p.inst().model.registry().by_vr(vr).unwrap().name.clone();
            if ok[i] {
                assert_eq!(
                    s,
                    Fmi2Status::Ok,
                    "{name} in {}: {:?}",
                    state.name(),
                    p.msgs()
                );
            } else {
                assert_eq!(s, Fmi2Status::Error, "{name} in {}", state.name());
                p.assert_logged_error(&[&format!("'{name}'"), "cannot be set"]);
            }
        }
    }
    // A tunable parameter set after initialization reaches the model.
    let p = probe_in(StepComplete);
    assert_eq!(probe_model(&p).changed, 0);
    assert_eq!(p.sr(pvr::GAIN, 2.0), Fmi2Status::Ok);
    assert_eq!(probe_model(&p).changed, 1);
    assert_eq!(p.sr(pvr::U, 2.0), Fmi2Status::Ok);
    assert_eq!(
        probe_model(&p).changed,
        1,
        "inputs do not trigger parameters_changed"
    );
}

#[test]
fn update_initial_keeps_getters_consistent_in_initialization_mode() {
    let fmu = Fmu::new("update");
    let h = lag(&fmu);
    h.setup();
    h.enter();
    assert_eq!(h.real(Y), 0.0);
    assert_eq!(h.sr(Y0, 2.5), Fmi2Status::Ok);
    assert_eq!(h.real(Y), 2.5, "y follows y0 before exit");
    h.exit();
    assert_eq!(h.real(Y), 2.5);
    let p = probe_in(State::InitializationMode);
    let n = probe_model(&p).updates;
    p.gr(pvr::K2);
    assert_eq!(probe_model(&p).updates, n, "no recompute without a set");
    p.sr(pvr::TAU, 0.3);
    assert_eq!(p.gr(pvr::K2), (Fmi2Status::Ok, 0.6));
    assert_eq!(probe_model(&p).updates, n + 1);
}

#[test]
fn setup_experiment_checks_its_arguments() {
    for (tol, start, stop, needle) in [
        (0.0, 0.0, None, "tolerance = 0"),
        (f64::NAN, 0.0, None, "tolerance = NaN"),
        (1e-6, f64::INFINITY, None, "startTime = inf"),
        (1e-6, 1.0, Some(0.5), "stopTime = 0.5"),
    ] {
        let p = probe();
        let s = unsafe {
            fmi2SetupExperiment(
                p.c,
                1,
                tol,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        assert_eq!(s, Fmi2Status::Error);
        p.assert_logged_error(&["fmi2SetupExperiment", needle]);
    }
    // Start time and stop time are honoured.
    let p = probe();
    assert_eq!(
        unsafe { fmi2SetupExperiment(p.c, 1, 1e-6, 2.0, 1, 2.02) },
        Fmi2Status::Ok
    );
    p.enter();
    p.exit();
    assert_eq!(p.time(), 2.0);
    assert_eq!(p.step(0.01), Fmi2Status::Ok);
    assert_eq!(p.step(0.01), Fmi2Status::Ok);
    assert_eq!(p.step(0.01), Fmi2Status::Error);
    assert!(p.logged_error(&["past stopTime = 2.02"]));
}
