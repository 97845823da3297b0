//! `fmi2Get*` and `fmi2Set*` with up to [`MAX_ARRAY`] value references of
//! any kind and, if the op says so, NULL arrays.

use std::ffi::{CStr, CString};
use std::os::raw::c_char;
use std::ptr;

use axial_piston_fmu::fmi2::*;

use crate::harness::{or_null, or_null_mut, Harness, MAX_ARRAY};
use crate::input::{Op, Vr};

/// `fmi2GetReal`, `fmi2GetInteger`, ...
type GetFn<T> =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *mut T) -> Fmi2Status;
/// `fmi2SetReal`, `fmi2SetInteger`, ...
type SetFn<T> =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *const T) -> Fmi2Status;

/// What a getter op read: slot index, value references, values, status.
type Got<T> = (usize, Vec<u32>, Vec<T>, Fmi2Status);

impl Harness {
    /// A getter op. An OK `fmi2GetReal` must give finite values (on an
    /// instance set to a deserialized state only in strict mode); an OK
    /// `fmi2GetString` must give readable strings.
    pub fn get(&mut self, op: Op) {
        match op {
            Op::GetReal {
                slot,
                vrs,
                null_vr,
                null_val,
            } => {
                let nulls = (null_vr, null_val);
                let call = ("fmi2GetReal", fmi2GetReal as GetFn<f64>);
                let Some((i, v, out, s)) = self.get_values(slot, &vrs, nulls, f64::NAN, call)
                else {
                    return;
                };
                if s == Fmi2Status::Ok && (self.strict || !self.tainted(i)) {
                    for (vr, x) in v.iter().zip(&out) {
                        assert!(x.is_finite(), "fmi2GetReal returned OK with vr {vr} = {x}");
                    }
                }
            }
            Op::GetInteger {
                slot,
                vrs,
                null_vr,
                null_val,
            } => {
                let call = ("fmi2GetInteger", fmi2GetInteger as GetFn<i32>);
                self.get_values(slot, &vrs, (null_vr, null_val), 0, call);
            }
            Op::GetBoolean {
                slot,
                vrs,
                null_vr,
                null_val,
            } => {
                let call = ("fmi2GetBoolean", fmi2GetBoolean as GetFn<i32>);
                self.get_values(slot, &vrs, (null_vr, null_val), 0, call);
            }
            Op::GetString {
                slot,
                vrs,
                null_vr,
                null_val,
            } => {
                let call = ("fmi2GetString", fmi2GetString as GetFn<*const c_char>);
                let nulls = (null_vr, null_val);
                let got = self.get_values(slot, &vrs, nulls, ptr::null(), call);
                let Some((_, _, out, s)) = got else { return };
                if s == Fmi2Status::Ok && !null_val {
                    for p in &out {
                        assert!(!p.is_null(), "fmi2GetString returned OK with a NULL string");
                        // read it: ASan flags a dangling pointer
                        let _ = unsafe { CStr::from_ptr(*p) }.to_bytes().len();
                    }
                }
            }
            _ => unreachable!("run sends only getter ops here"),
        }
    }

    /// A setter op.
    pub fn set(&mut self, op: Op) {
        match op {
            Op::SetReal {
                slot,
                items,
                null_vr,
                null_val,
            } => {
                let call = ("fmi2SetReal", fmi2SetReal as SetFn<f64>);
                self.set_values(slot, &items, (null_vr, null_val), call, |x| x.get());
            }
            Op::SetInteger {
                slot,
                items,
                null_vr,
                null_val,
            } => {
                let call = ("fmi2SetInteger", fmi2SetInteger as SetFn<i32>);
                self.set_values(slot, &items, (null_vr, null_val), call, |&x| x);
            }
            Op::SetBoolean {
                slot,
                items,
                null_vr,
                null_val,
            } => {
                let call = ("fmi2SetBoolean", fmi2SetBoolean as SetFn<i32>);
                self.set_values(slot, &items, (null_vr, null_val), call, |&x| x);
            }
            Op::SetString {
                slot,
                items,
                null_vr,
                null_val,
            } => {
                // The strings live in `owned` until after the call.
                let owned: Vec<(Vr, Option<CString>)> = items
                    .iter()
                    .take(MAX_ARRAY)
                    .map(|(vr, s)| (*vr, s.get()))
                    .collect();
                let call = ("fmi2SetString", fmi2SetString as SetFn<*const c_char>);
                self.set_values(slot, &owned, (null_vr, null_val), call, |o| {
                    o.as_ref().map_or(ptr::null(), |s| s.as_ptr())
                });
            }
            _ => unreachable!("run sends only setter ops here"),
        }
    }

    /// A getter on slot `slot`: the first [`MAX_ARRAY`] value references,
    /// an output array filled with `fill`, each array NULL if `nulls` says
    /// so; then the common checks. None if the slot is empty.
    fn get_values<T: Clone>(
        &mut self,
        slot: u8,
        vrs: &[Vr],
        nulls: (bool, bool),
        fill: T,
        (name, f): (&str, GetFn<T>),
    ) -> Option<Got<T>> {
        let (i, c, m) = self.slot(slot)?;
        let v: Vec<u32> = vrs.iter().take(MAX_ARRAY).map(|x| x.get(m)).collect();
        let mut out = vec![fill; v.len()];
        let s = unsafe {
            f(
                c,
                or_null(nulls.0, v.as_ptr()),
                v.len(),
                or_null_mut(nulls.1, out.as_mut_ptr()),
            )
        };
        self.after(i, name, s);
        Some((i, v, out, s))
    }

    /// A setter on slot `slot`: the first [`MAX_ARRAY`] items, their
    /// values through `value`, each array NULL if `nulls` says so; then the
    /// common checks.
    fn set_values<V, T>(
        &mut self,
        slot: u8,
        items: &[(Vr, V)],
        nulls: (bool, bool),
        (name, f): (&str, SetFn<T>),
        value: impl Fn(&V) -> T,
    ) {
        let Some((i, c, m)) = self.slot(slot) else {
            return;
        };
        let v: Vec<u32> = items.iter().take(MAX_ARRAY).map(|x| x.0.get(m)).collect();
        let x: Vec<T> = items.iter().take(MAX_ARRAY).map(|x| value(&x.1)).collect();
        let s = unsafe {
            f(
                c,
                or_null(nulls.0, v.as_ptr()),
                v.len(),
                or_null(nulls.1, x.as_ptr()),
            )
        };
        self.after(i, name, s);
    }
}
