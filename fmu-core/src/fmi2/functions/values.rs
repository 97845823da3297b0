//! `fmi2Get*` and `fmi2Set*` for Real, Integer (and Enumeration), Boolean and
//! String variables.

use super::{in_slice, log_values, out_slice, with_instance};
use crate::fmi2::instance::mask;
use crate::fmi2::types::*;

// ----- getters and setters ------------------------------------------------------

/// `fmi2GetReal`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2GetReal",
        mask::GET,
        || format!("nvr={nvr}"),
        |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let out = out_slice(value, nvr, "value[]")?;
            inst.get_real(vrs, out)
        },
    )
}

/// `fmi2GetInteger` (Integer and Enumeration variables).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2GetInteger",
        mask::GET,
        || format!("nvr={nvr}"),
        |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let out = out_slice(value, nvr, "value[]")?;
            inst.get_integer(vrs, out)
        },
    )
}

/// `fmi2GetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2GetBoolean",
        mask::GET,
        || format!("nvr={nvr}"),
        |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let out = out_slice(value, nvr, "value[]")?;
            inst.get_boolean(vrs, out)
        },
    )
}

/// `fmi2GetString`: pointers valid until the next `fmi2GetString`, reset
/// or free of this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2GetString",
        mask::GET,
        || format!("nvr={nvr}"),
        |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let out = out_slice(value, nvr, "value[]")?;
            inst.get_string(vrs, out)
        },
    )
}

/// `fmi2SetReal`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2SetReal",
        mask::SET,
        || format!("nvr={nvr}"),
        |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let vals = in_slice(value, nvr, "value[]")?;
            log_values(inst, "fmi2SetReal", vrs, vals);
            inst.set_real(vrs, vals)
        },
    )
}

/// `fmi2SetInteger` (Integer and Enumeration variables).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2SetInteger",
        mask::SET,
        || format!("nvr={nvr}"),
        |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let vals = in_slice(value, nvr, "value[]")?;
            log_values(inst, "fmi2SetInteger", vrs, vals);
            inst.set_integer(vrs, vals)
        },
    )
}

/// `fmi2SetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2SetBoolean",
        mask::SET,
        || format!("nvr={nvr}"),
        |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let vals = in_slice(value, nvr, "value[]")?;
            log_values(inst, "fmi2SetBoolean", vrs, vals);
            inst.set_boolean(vrs, vals)
        },
    )
}

/// `fmi2SetString`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    with_instance(
        c,
        "fmi2SetString",
        mask::SET,
        || format!("nvr={nvr}"),
        |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let vals = in_slice(value, nvr, "value[]")?;
            inst.set_string(vrs, vals)
        },
    )
}
