//! `fmi2DoStep`, `fmi2CancelStep` and the status queries.

use super::with_instance;
use crate::fmi2::instance::mask;
use crate::fmi2::types::*;

// ----- stepping and status -------------------------------------------------------

/// `fmi2DoStep`: synchronous; returns fmi2OK, fmi2Warning, fmi2Discard
/// (see `fmi2GetRealStatus(fmi2LastSuccessfulTime)`) or fmi2Error.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2DoStep",
        mask::DO_STEP,
        || {
            format!(
                "currentCommunicationPoint={current_communication_point}, \
                 communicationStepSize={communication_step_size}, \
                 noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior_to_current_point}"
            )
        },
        |inst| inst.do_step(current_communication_point, communication_step_size),
    )
}

/// `fmi2CancelStep`: legal only while an asynchronous step runs, which
/// never happens here.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, "fmi2CancelStep", mask::CANCEL_STEP, String::new, |_| {
        Err("no asynchronous step is running".into())
    })
}

/// `fmi2GetStatus`: no kind is available (no asynchronous steps):
/// fmi2Discard.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2GetStatus",
        mask::GET_STATUS,
        || format!("s={kind}"),
        |inst| {
            if value.is_null() {
                return Err("value is NULL".into());
            }
            inst.status_unavailable("fmi2GetStatus", kind)
        },
    )
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` gives the time reached.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2GetRealStatus",
        mask::GET_STATUS,
        || format!("s={kind}"),
        |inst| {
            let out = value.as_mut().ok_or("value is NULL")?;
            inst.get_real_status(kind, out)
        },
    )
}

/// `fmi2GetIntegerStatus`: no kind available: fmi2Discard.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2GetIntegerStatus",
        mask::GET_STATUS,
        || format!("s={kind}"),
        |inst| {
            if value.is_null() {
                return Err("value is NULL".into());
            }
            inst.status_unavailable("fmi2GetIntegerStatus", kind)
        },
    )
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is true after a discarded step.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2GetBooleanStatus",
        mask::GET_STATUS,
        || format!("s={kind}"),
        |inst| {
            let out = value.as_mut().ok_or("value is NULL")?;
            inst.get_boolean_status(kind, out)
        },
    )
}

/// `fmi2GetStringStatus`: no kind available (no pending step): fmi2Discard.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2GetStringStatus",
        mask::GET_STATUS,
        || format!("s={kind}"),
        |inst| {
            if value.is_null() {
                return Err("value is NULL".into());
            }
            inst.status_unavailable("fmi2GetStringStatus", kind)
        },
    )
}
