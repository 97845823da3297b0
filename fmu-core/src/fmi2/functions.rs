//! The exported FMI 2.0 functions (`fmi2Functions.h`), grouped as in the
//! standard: [`life_cycle`] (inquiry, logging, instantiation,
//! initialization, termination, reset), [`values`] (getters and setters),
//! [`snapshots`] (FMU states), [`stepping`] (`fmi2DoStep` and status), and
//! [`unsupported`] (not provided, Model Exchange). This file holds the frame
//! they all share.
//!
//! Each function: checks the component pointer (NULL: `fmi2Error`, nothing
//! can be logged), checks the call-sequence state against its mask (illegal:
//! log "fmi2Xxx: illegal call sequence in state Y", `fmi2Error`), checks
//! every pointer argument, then calls into [`Instance`]. The whole body runs
//! inside `catch_unwind`: a panic becomes `fmi2Fatal` (NULL for
//! `fmi2Instantiate`) with a log line, never an unwind into C.
//!
//! # Safety
//!
//! These are C entry points; their contract is the FMI 2.0 standard: the
//! component is one returned by `fmi2Instantiate` and not yet freed, arrays
//! hold at least the given number of elements, strings are NUL-terminated,
//! and one instance is not called from two threads at once. NULL pointers
//! and wrong states are detected and reported, not trusted.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::any::Any;
use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::instance::{Instance, State, MAGIC};
use super::types::*;
use crate::slave::Category;

pub mod life_cycle;
pub mod snapshots;
pub mod stepping;
pub mod unsupported;
pub mod values;

pub use life_cycle::*;
pub use snapshots::*;
pub use stepping::*;
pub use unsupported::*;
pub use values::*;

// ----- helpers ----------------------------------------------------------------

fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// After a caught panic: the instance may be half-updated, so it goes to
/// `fatal`; log if possible.
unsafe fn on_panic(inst: *mut Instance, name: &str, payload: Box<dyn Any + Send>) -> Fmi2Status {
    let _ = catch_unwind(AssertUnwindSafe(move || {
        let msg = panic_message(&*payload);
        let inst = &mut *inst;
        inst.state = State::Fatal;
        inst.log.emit(
            Fmi2Status::Fatal,
            Category::Error,
            &format!("{name}: internal error (panic: {msg}); this instance cannot be used any more, free it"),
        );
    }));
    Fmi2Status::Fatal
}

/// The common frame of every function taking an `fmi2Component`.
///
/// `args` formats the arguments for the `logCalls` category (only called if
/// that is enabled; it must not dereference pointers). `body` runs if the
/// state is in `allowed`; its `Err` is logged, and any `fmi2Error` moves the
/// instance to the error state.
unsafe fn with_instance(
    c: Fmi2Component,
    name: &'static str,
    allowed: u32,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance) -> Result<Fmi2Status, String>,
) -> Fmi2Status {
    if c.is_null() {
        return Fmi2Status::Error;
    }
    let p = c as *mut Instance;
    let r = catch_unwind(AssertUnwindSafe(|| {
        let inst = &mut *p;
        if inst.magic != MAGIC {
            // Freed or foreign pointer: nothing in it can be trusted, not
            // even the logger.
            return Fmi2Status::Error;
        }
        if inst.log.enabled(Category::Calls) {
            inst.log
                .info(Category::Calls, &format!("{name}({})", args()));
        }
        if inst.state.bit() & allowed == 0 {
            inst.log.error(&format!(
                "{name}: illegal call sequence in state {}",
                inst.state.name()
            ));
            inst.enter_error();
            return Fmi2Status::Error;
        }
        match body(inst) {
            Ok(s) => {
                if s == Fmi2Status::Error {
                    inst.enter_error();
                }
                s
            }
            Err(msg) => {
                inst.log.error(&format!("{name}: {msg}"));
                inst.enter_error();
                Fmi2Status::Error
            }
        }
    }));
    r.unwrap_or_else(|payload| on_panic(p, name, payload))
}

/// `n` elements at `p` as a slice; NULL is an error unless `n == 0`.
unsafe fn in_slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(p.is_null(), n, std::mem::size_of::<T>(), what)?;
    Ok(std::slice::from_raw_parts(p, n))
}

/// Mutable variant of [`in_slice`] for output arrays.
unsafe fn out_slice<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(p.is_null(), n, std::mem::size_of::<T>(), what)?;
    Ok(std::slice::from_raw_parts_mut(p, n))
}

fn check_array(null: bool, n: usize, size: usize, what: &str) -> Result<(), String> {
    if null {
        return Err(format!("{what} is NULL but its length is {n}"));
    }
    match n.checked_mul(size.max(1)) {
        Some(b) if b <= isize::MAX as usize => Ok(()),
        _ => Err(format!("{what} has an impossible length {n}")),
    }
}

/// Owned copy of a C string (lossy UTF-8); None for NULL.
unsafe fn c_string(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        Some(CStr::from_ptr(p).to_string_lossy().into_owned())
    }
}

/// A C string argument for the `logCalls` log: quoted, or NULL.
fn quoted(s: &Option<String>) -> String {
    match s {
        Some(s) => format!("\"{s}\""),
        None => "NULL".into(),
    }
}

/// Log the values of a setter call under `logCalls`.
fn log_values<T: std::fmt::Display>(inst: &Instance, name: &str, vrs: &[u32], vals: &[T]) {
    if inst.log.enabled(Category::Calls) {
        let reg = inst.model.registry();
        let items: Vec<String> = vrs
            .iter()
            .zip(vals)
            .map(|(&vr, x)| match reg.by_vr(vr) {
                Some(v) => format!("{} (vr {vr}) = {x}", v.name),
                None => format!("vr {vr} = {x}"),
            })
            .collect();
        inst.log
            .info(Category::Calls, &format!("{name}: {}", items.join(", ")));
    }
}
