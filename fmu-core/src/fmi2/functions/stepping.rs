//! `fmi2DoStep`, `fmi2CancelStep` and the status queries.

use super::with_instance;
use crate::fmi2::instance::{mask, Instance};
use crate::fmi2::types::*;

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

/// The frame of the `fmi2Get*Status` functions: `value` must not be NULL.
unsafe fn status_call<T>(
    c: Fmi2Component,
    name: &'static str,
    kind: Fmi2StatusKind,
    value: *mut T,
    body: impl FnOnce(&mut Instance, *mut T) -> Result<Fmi2Status, String>,
) -> Fmi2Status {
    with_instance(
        c,
        name,
        mask::GET_STATUS,
        || format!("s={kind}"),
        |inst| {
            if value.is_null() {
                return Err("value is NULL".into());
            }
            body(inst, value)
        },
    )
}

/// A status function none of whose kinds is available: `fmi2Discard`
/// (after the checks of [`status_call`]).
unsafe fn unavailable_status<T>(
    c: Fmi2Component,
    name: &'static str,
    kind: Fmi2StatusKind,
    value: *mut T,
) -> Fmi2Status {
    status_call(c, name, kind, value, |inst, _| {
        inst.status_unavailable(name, kind)
    })
}

/// A status function some kinds of which `get` delivers (after the checks
/// of [`status_call`]).
unsafe fn known_status<T>(
    c: Fmi2Component,
    name: &'static str,
    kind: Fmi2StatusKind,
    value: *mut T,
    get: fn(&Instance, Fmi2StatusKind, &mut T) -> Result<Fmi2Status, String>,
) -> Fmi2Status {
    status_call(c, name, kind, value, |inst, v| get(inst, kind, &mut *v))
}

/// `fmi2GetStatus`: no kind is available (no asynchronous steps):
/// fmi2Discard.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    unavailable_status(c, "fmi2GetStatus", kind, value)
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` gives the time reached.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    known_status(
        c,
        "fmi2GetRealStatus",
        kind,
        value,
        Instance::get_real_status,
    )
}

/// `fmi2GetIntegerStatus`: no kind available: fmi2Discard.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    unavailable_status(c, "fmi2GetIntegerStatus", kind, value)
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is true after a discarded step.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    known_status(
        c,
        "fmi2GetBooleanStatus",
        kind,
        value,
        Instance::get_boolean_status,
    )
}

/// `fmi2GetStringStatus`: no kind available (no pending step): fmi2Discard.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status {
    unavailable_status(c, "fmi2GetStringStatus", kind, value)
}
