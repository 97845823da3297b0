//! `fmi2Get*` and `fmi2Set*` for Real, Integer (and Enumeration), Boolean and
//! String variables.
//!
//! The eight functions share one frame, [`vr_call`] (state check, `vr[]`),
//! with [`get_call`] and [`set_call`] for the value arrays (the latter also
//! logs the values); the typed work is in [`Instance`]'s `get_*` / `set_*`.

use super::{in_slice, log_values, out_slice, with_instance};
use crate::fmi2::instance::{mask, Instance};
use crate::fmi2::types::*;

/// The frame of the getters and setters: state mask `allowed`, `vr[nvr]`.
unsafe fn vr_call(
    c: Fmi2Component,
    name: &'static str,
    allowed: u32,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    body: impl FnOnce(&mut Instance, &[u32]) -> Result<Fmi2Status, String>,
) -> Fmi2Status {
    with_instance(
        c,
        name,
        allowed,
        || format!("nvr={nvr}"),
        |inst| body(inst, in_slice(vr, nvr, "vr[]")?),
    )
}

/// The frame of the getters: `vr[nvr]` in, `value[nvr]` out.
unsafe fn get_call<T>(
    c: Fmi2Component,
    name: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: impl FnOnce(&mut Instance, &[u32], &mut [T]) -> Result<Fmi2Status, String>,
) -> Fmi2Status {
    vr_call(c, name, mask::GET, vr, nvr, |inst, vrs| {
        get(inst, vrs, out_slice(value, nvr, "value[]")?)
    })
}

/// The frame of the Real, Integer and Boolean setters: `vr[nvr]` and
/// `value[nvr]` in, the values logged under `logCalls`.
unsafe fn set_call<T: std::fmt::Display>(
    c: Fmi2Component,
    name: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
    set: impl FnOnce(&mut Instance, &[u32], &[T]) -> Result<Fmi2Status, String>,
) -> Fmi2Status {
    vr_call(c, name, mask::SET, vr, nvr, |inst, vrs| {
        let vals = in_slice(value, nvr, "value[]")?;
        log_values(inst, name, vrs, vals);
        set(inst, vrs, vals)
    })
}

/// `fmi2GetReal`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    get_call(c, "fmi2GetReal", vr, nvr, value, Instance::get_real)
}

/// `fmi2GetInteger` (Integer and Enumeration variables).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    get_call(c, "fmi2GetInteger", vr, nvr, value, Instance::get_integer)
}

/// `fmi2GetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    get_call(c, "fmi2GetBoolean", vr, nvr, value, Instance::get_boolean)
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
    get_call(c, "fmi2GetString", vr, nvr, value, Instance::get_string)
}

/// `fmi2SetReal`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    set_call(c, "fmi2SetReal", vr, nvr, value, Instance::set_real)
}

/// `fmi2SetInteger` (Integer and Enumeration variables).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    set_call(c, "fmi2SetInteger", vr, nvr, value, Instance::set_integer)
}

/// `fmi2SetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    set_call(c, "fmi2SetBoolean", vr, nvr, value, Instance::set_boolean)
}

/// `fmi2SetString` (the values are not logged under `logCalls`: they are
/// pointers until checked, in [`Instance::set_string`]).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    vr_call(c, "fmi2SetString", mask::SET, vr, nvr, |inst, vrs| {
        inst.set_string(vrs, in_slice(value, nvr, "value[]")?)
    })
}
