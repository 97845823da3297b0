//! The call-sequence state machine: every function in every reachable state.

use std::ptr;

use super::kit::*;
use super::probe::*;
use crate::fmi2::instance::State;
use crate::fmi2::*;

#[test]
fn getters_before_initialization_mode_are_errors() {
    let fmu = Fmu::new("early_get");
    let h = lag(&fmu);
    let (s, _) = h.gr(TAU);
    assert_eq!(s, Fmi2Status::Error);
    h.assert_logged_error(&["fmi2GetReal: illegal call sequence in state instantiated"]);
    assert_eq!(h.state(), State::Error);
    // After an error only reset (or free) brings it back.
    assert_eq!(h.setup(), Fmi2Status::Error);
    assert_eq!(h.reset(), Fmi2Status::Ok);
    h.init();
    assert_eq!(h.real(TAU), 0.1);
}

#[test]
fn do_step_before_exit_initialization_is_an_error() {
    let fmu = Fmu::new("early_step");
    let h = lag(&fmu);
    assert_eq!(h.step(0.01), Fmi2Status::Error);
    assert!(h.logged_error(&["fmi2DoStep: illegal call sequence in state instantiated"]));
    h.reset();
    h.setup();
    h.enter();
    assert_eq!(h.step(0.01), Fmi2Status::Error);
    assert!(h.logged_error(&["fmi2DoStep: illegal call sequence in state initializationMode"]));
}

/// `f` run with the instance's state set to `stepComplete` for the time,
/// so that FMU-state calls are legal whatever state the test is in.
fn as_if_step_complete<T>(h: &H, f: impl FnOnce() -> T) -> T {
    let saved = h.state();
    h.inst().state = State::StepComplete;
    let r = f();
    h.inst().state = saved;
    r
}

/// Every state an instance can be brought into (the asynchronous ones are
/// never entered), fatal last.
const REACHABLE: [State; 7] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
    State::Fatal,
];
/// Every reachable state but fatal.
const ALL_LIVE: &[State] = REACHABLE.split_at(6).0;

type Call = Box<dyn Fn(&H, Fmi2FmuState, &[u8]) -> Fmi2Status>;
/// (name, allowed states, status when allowed, message when allowed, call)
type Row = (
    &'static str,
    &'static [State],
    Fmi2Status,
    &'static str,
    Call,
);

/// The Model Exchange functions of [`call_table`].
const ME_NAMES: [&str; 10] = [
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// Every FMI 2.0 function but version, platform, instantiate and free, with
/// valid arguments, and the states the standard allows it in (written out
/// from the standard, independently of the implementation's masks).
fn call_table() -> Vec<Row> {
    use State::*;
    const GETTERS: &[State] = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    const SETTERS: &[State] = &[Instantiated, InitializationMode, StepComplete];
    const STATUS: &[State] = &[StepComplete, StepFailed, Terminated];

    let mut table: Vec<Row> = Vec::new();
    macro_rules! row {
        ($name:literal, $allowed:expr, $want:expr, $note:literal, $f:expr) => {
            table.push(($name, $allowed, $want, $note, Box::new($f)))
        };
    }
    use Fmi2Status as S;
    row!(
        "fmi2SetDebugLogging",
        ALL_LIVE,
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2SetDebugLogging(h.c, 0, 0, ptr::null()) }
    );
    row!(
        "fmi2SetupExperiment",
        &[Instantiated],
        S::Ok,
        "",
        |h, _, _| h.setup()
    );
    row!(
        "fmi2EnterInitializationMode",
        &[Instantiated],
        S::Ok,
        "",
        |h, _, _| h.enter()
    );
    row!(
        "fmi2ExitInitializationMode",
        &[InitializationMode],
        S::Ok,
        "",
        |h, _, _| h.exit()
    );
    row!(
        "fmi2Terminate",
        &[StepComplete, StepFailed],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2Terminate(h.c) }
    );
    row!("fmi2Reset", ALL_LIVE, S::Ok, "", |h, _, _| h.reset());
    row!("fmi2GetReal", GETTERS, S::Ok, "", |h, _, _| h.gr(pvr::Y).0);
    row!("fmi2GetInteger", GETTERS, S::Ok, "", |h, _, _| h
        .gi(pvr::N)
        .0);
    row!("fmi2GetBoolean", GETTERS, S::Ok, "", |h, _, _| h
        .gb(pvr::FLAG)
        .0);
    row!("fmi2GetString", GETTERS, S::Ok, "", |h, _, _| h
        .gs(pvr::LABEL)
        .0);
    row!("fmi2SetReal", SETTERS, S::Ok, "", |h, _, _| h
        .sr(pvr::U, 2.0));
    row!("fmi2SetInteger", SETTERS, S::Ok, "", |h, _, _| h
        .si(pvr::FAULT, 0));
    row!("fmi2SetBoolean", SETTERS, S::Ok, "", |h, _, _| h
        .sb(pvr::FLAG, 1));
    row!("fmi2SetString", SETTERS, S::Ok, "", |h, _, _| h
        .ss(pvr::LABEL, "z"));
    row!("fmi2GetFMUstate", ALL_LIVE, S::Ok, "", |h, _, _| {
        let mut s = ptr::null_mut();
        unsafe { fmi2GetFMUstate(h.c, &mut s) }
    });
    row!("fmi2SetFMUstate", ALL_LIVE, S::Ok, "", |h, st, _| unsafe {
        fmi2SetFMUstate(h.c, st)
    });
    row!("fmi2FreeFMUstate", ALL_LIVE, S::Ok, "", |h, st, _| {
        let mut st = st;
        unsafe { fmi2FreeFMUstate(h.c, &mut st) }
    });
    row!(
        "fmi2SerializedFMUstateSize",
        ALL_LIVE,
        S::Ok,
        "",
        |h, st, _| unsafe { fmi2SerializedFMUstateSize(h.c, st, &mut 0) }
    );
    row!("fmi2SerializeFMUstate", ALL_LIVE, S::Ok, "", |h, st, _| {
        let mut buf = vec![0 as Fmi2Byte; 4096];
        unsafe { fmi2SerializeFMUstate(h.c, st, buf.as_mut_ptr(), buf.len()) }
    });
    row!(
        "fmi2DeSerializeFMUstate",
        ALL_LIVE,
        S::Ok,
        "",
        |h, _, bytes| {
            let mut s = ptr::null_mut();
            h.deserialize(bytes, &mut s)
        }
    );
    row!(
        "fmi2GetDirectionalDerivative",
        GETTERS,
        S::Error,
        "not supported",
        |h, _, _| unsafe {
            let mut d = 0.0;
            fmi2GetDirectionalDerivative(h.c, &pvr::Y, 1, &pvr::U, 1, &1.0, &mut d)
        }
    );
    row!(
        "fmi2SetRealInputDerivatives",
        SETTERS,
        S::Error,
        "not supported",
        |h, _, _| unsafe { fmi2SetRealInputDerivatives(h.c, &pvr::U, 1, &1, &1.0) }
    );
    row!(
        "fmi2GetRealOutputDerivatives",
        &[StepComplete, StepFailed, Terminated, Error],
        S::Error,
        "not supported",
        |h, _, _| unsafe { fmi2GetRealOutputDerivatives(h.c, &pvr::Y, 1, &1, &mut 0.0) }
    );
    row!("fmi2DoStep", &[StepComplete], S::Ok, "", |h, _, _| h
        .step(0.01));
    row!("fmi2CancelStep", &[], S::Ok, "", |h, _, _| unsafe {
        fmi2CancelStep(h.c)
    });
    row!(
        "fmi2GetStatus",
        STATUS,
        S::Discard,
        "no asynchronous step",
        |h, _, _| {
            let mut v = Fmi2Status::Ok;
            unsafe { fmi2GetStatus(h.c, FMI2_DO_STEP_STATUS, &mut v) }
        }
    );
    row!("fmi2GetRealStatus", STATUS, S::Ok, "", |h, _, _| unsafe {
        fmi2GetRealStatus(h.c, FMI2_LAST_SUCCESSFUL_TIME, &mut 0.0)
    });
    row!(
        "fmi2GetIntegerStatus",
        STATUS,
        S::Discard,
        "no status of kind",
        |h, _, _| unsafe { fmi2GetIntegerStatus(h.c, FMI2_LAST_SUCCESSFUL_TIME, &mut 0) }
    );
    row!(
        "fmi2GetBooleanStatus",
        STATUS,
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2GetBooleanStatus(h.c, FMI2_TERMINATED, &mut 0) }
    );
    row!(
        "fmi2GetStringStatus",
        STATUS,
        S::Discard,
        "no asynchronous step",
        |h, _, _| {
            let mut p: Fmi2String = ptr::null();
            unsafe { fmi2GetStringStatus(h.c, FMI2_PENDING_STATUS, &mut p) }
        }
    );
    // Model Exchange: never legal on a Co-Simulation instance.
    row!("fmi2EnterEventMode", &[], S::Ok, "", |h, _, _| unsafe {
        fmi2EnterEventMode(h.c)
    });
    row!("fmi2NewDiscreteStates", &[], S::Ok, "", |h, _, _| unsafe {
        let mut e = std::mem::zeroed::<Fmi2EventInfo>();
        fmi2NewDiscreteStates(h.c, &mut e)
    });
    row!(
        "fmi2EnterContinuousTimeMode",
        &[],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2EnterContinuousTimeMode(h.c) }
    );
    row!(
        "fmi2CompletedIntegratorStep",
        &[],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2CompletedIntegratorStep(h.c, 1, &mut 0, &mut 0) }
    );
    row!("fmi2SetTime", &[], S::Ok, "", |h, _, _| unsafe {
        fmi2SetTime(h.c, 0.0)
    });
    row!(
        "fmi2SetContinuousStates",
        &[],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2SetContinuousStates(h.c, &0.0, 1) }
    );
    row!("fmi2GetDerivatives", &[], S::Ok, "", |h, _, _| unsafe {
        fmi2GetDerivatives(h.c, &mut 0.0, 1)
    });
    row!("fmi2GetEventIndicators", &[], S::Ok, "", |h, _, _| unsafe {
        fmi2GetEventIndicators(h.c, &mut 0.0, 1)
    });
    row!(
        "fmi2GetContinuousStates",
        &[],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2GetContinuousStates(h.c, &mut 0.0, 1) }
    );
    row!(
        "fmi2GetNominalsOfContinuousStates",
        &[],
        S::Ok,
        "",
        |h, _, _| unsafe { fmi2GetNominalsOfContinuousStates(h.c, &mut 0.0, 1) }
    );
    table
}

/// Every function, with valid arguments, against the FMI 2.0 Co-Simulation
/// call-sequence table. The allowed sets are written out here from the
/// standard, independently of the implementation's masks.
#[test]
fn call_sequence_matrix() {
    use State::*;
    let table = call_table();
    let me = "Model Exchange is not supported";
    assert_eq!(
        table.len() + 4,
        44,
        "every FMI 2.0 function but version, platform, instantiate, free"
    );

    let mut cells = 0;
    for (name, allowed, want, note, call) in &table {
        for state in REACHABLE {
            // A fresh instance per cell: an illegal call moves it to `error`.
            let h = probe_in(state);
            // A state to set/serialize, taken by a sibling instance would be
            // foreign, so take it here when legal, else smuggle one in.
            let st = as_if_step_complete(&h, || h.get_state());
            let bytes = as_if_step_complete(&h, || h.serialize(st));
            h.clear();
            let got = call(&h, st, &bytes);
            let msgs = h.msgs();
            let is_me = ME_NAMES.contains(name);
            if allowed.contains(&state) {
                assert_eq!(got, *want, "{name} in {}: {msgs:?}", state.name());
                assert!(
                    !msgs
                        .iter()
                        .any(|m| m.text.contains("illegal call sequence")),
                    "{name} in {}: {msgs:?}",
                    state.name()
                );
                if !note.is_empty() {
                    assert!(
                        msgs.iter().any(|m| m.text.contains(note)),
                        "{name} in {}: {msgs:?}",
                        state.name()
                    );
                }
            } else if is_me && state != Fatal {
                assert_eq!(got, Fmi2Status::Error, "{name} in {}", state.name());
                assert!(
                    h.logged_error(&[name, me]),
                    "{name} in {}: {msgs:?}",
                    state.name()
                );
                assert_eq!(h.state(), Error);
            } else {
                assert_eq!(got, Fmi2Status::Error, "{name} in {}", state.name());
                let line = format!("{name}: illegal call sequence in state {}", state.name());
                assert!(
                    h.logged_error(&[&line]),
                    "{name} in {}: {msgs:?}",
                    state.name()
                );
                assert_eq!(
                    h.state(),
                    if state == Fatal { Fatal } else { Error },
                    "{name}"
                );
            }
            cells += 1;
        }
    }
    assert_eq!(cells, table.len() * REACHABLE.len());
}

#[test]
fn free_instance_is_safe_in_every_state_and_with_null() {
    unsafe { fmi2FreeInstance(ptr::null_mut()) };
    for s in REACHABLE {
        let mut h = probe_in(s);
        if s != State::Fatal {
            h.get_state(); // owned states are freed with the instance
        }
        unsafe { fmi2FreeInstance(h.c) };
        h.c = ptr::null_mut();
    }
}

#[test]
fn null_component_is_an_error_everywhere() {
    let c = ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            Fmi2Status::Error
        );
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Error);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Error);
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, 0), Fmi2Status::Error);
        assert_eq!(fmi2GetReal(c, &0, 1, &mut 0.0), Fmi2Status::Error);
        assert_eq!(fmi2SetReal(c, &0, 1, &0.0), Fmi2Status::Error);
        assert_eq!(fmi2Reset(c), Fmi2Status::Error);
        assert_eq!(fmi2Terminate(c), Fmi2Status::Error);
        assert_eq!(fmi2SetDebugLogging(c, 1, 0, ptr::null()), Fmi2Status::Error);
        assert_eq!(fmi2GetFMUstate(c, &mut ptr::null_mut()), Fmi2Status::Error);
        assert_eq!(fmi2GetDerivatives(c, &mut 0.0, 1), Fmi2Status::Error);
        assert_eq!(
            fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut 0.0),
            Fmi2Status::Error
        );
    }
}

#[test]
fn getters_stay_legal_after_terminate_and_error() {
    let h = probe_in(State::Terminated);
    assert_eq!(h.gr(pvr::Y).0, Fmi2Status::Ok);
    assert_eq!(h.gs(pvr::LABEL), (Fmi2Status::Ok, "abc".to_string()));
    let h = probe_in(State::Error);
    assert_eq!(h.gr(pvr::TAU), (Fmi2Status::Ok, 0.1));
}
