//! `fmi2Get*` and `fmi2Set*` for Real, Integer (and Enumeration), Boolean and
//! String variables.
//!
//! The eight functions share two frames: [`get_call`] and [`set_call`] check
//! the state and turn the C arrays into slices; the typed work is in
//! [`Instance`]'s `get_*` / `set_*`.

use super::{in_slice, log_values, out_slice, with_instance};
use crate::fmi2::instance::{mask, Instance};
use crate::fmi2::types::*;

/// The frame of the getters: `vr[nvr]` in, `value[nvr]` out.
unsafe fn get_call<T>(
    c: Fmi2Component,
    name: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: impl FnOnce(&mut Instance, &[u32], &mut [T]) -> Result<Fmi2Status, String>,
) -> Fmi2Status {
    with_instance(
        c,
        name,
        mask::GET,
        || format!("nvr={nvr}"),
        |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let out = out_slice(value, nvr, "value[]")?;
            get(inst, vrs, out)
        },
    )
}

/// The frame of the setters: `vr[nvr]` and `value[nvr]` in.
unsafe fn set_call<T>(
    c: Fmi2Component,
    name: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
    set: impl FnOnce(&mut Instance, &[u32], &[T]) -> Result<Fmi2Status, String>,
) -> Fmi2Status {
    with_instance(
        c,
        name,
        mask::SET,
        || format!("nvr={nvr}"),
        |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let vals = in_slice(value, nvr, "value[]")?;
            set(inst, vrs, vals)
        },
    )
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
    set_call(c, "fmi2SetReal", vr, nvr, value, |inst, vrs, vals| {
        log_values(inst, "fmi2SetReal", vrs, vals);
        inst.set_real(vrs, vals)
    })
}

/// `fmi2SetInteger` (Integer and Enumeration variables).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    set_call(c, "fmi2SetInteger", vr, nvr, value, |inst, vrs, vals| {
        log_values(inst, "fmi2SetInteger", vrs, vals);
        inst.set_integer(vrs, vals)
    })
}

/// `fmi2SetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    set_call(c, "fmi2SetBoolean", vr, nvr, value, |inst, vrs, vals| {
        log_values(inst, "fmi2SetBoolean", vrs, vals);
        inst.set_boolean(vrs, vals)
    })
}

/// `fmi2SetString` (the values are not logged under `logCalls`: they are
/// pointers until checked).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    set_call(c, "fmi2SetString", vr, nvr, value, |inst, vrs, vals| {
        inst.set_string(vrs, vals)
    })
}
