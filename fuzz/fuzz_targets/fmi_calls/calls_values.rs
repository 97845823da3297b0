//! `fmi2Get*` and `fmi2Set*` with up to [`MAX_ARRAY`] value references of
//! any kind and, if the op says so, NULL arrays.

use std::ffi::{CStr, CString};
use std::ptr;

use axial_piston_fmu::fmi2::*;

use crate::harness::{or_null, or_null_mut, Harness, MAX_ARRAY};
use crate::input::{Get, Set, Str, Vr};

/// `fmi2GetReal`, `fmi2GetInteger`, ...
pub type GetFn<T> =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *mut T) -> Fmi2Status;
/// `fmi2SetReal`, `fmi2SetInteger`, ...
pub type SetFn<T> =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2ValueReference, usize, *const T) -> Fmi2Status;

/// What a getter read: slot index, value references, values, status.
type Got<T> = (usize, Vec<u32>, Vec<T>, Fmi2Status);

impl Harness {
    /// `fmi2GetReal`: if OK, every value must be finite (on an instance set
    /// to a deserialized state only in strict mode).
    pub fn get_real(&mut self, a: &Get) {
        let got = self.get(a, f64::NAN, "fmi2GetReal", fmi2GetReal);
        let Some((i, v, out, s)) = got else { return };
        if s == Fmi2Status::Ok && (self.strict || !self.tainted(i)) {
            for (vr, x) in v.iter().zip(&out) {
                assert!(x.is_finite(), "fmi2GetReal returned OK with vr {vr} = {x}");
            }
        }
    }

    /// `fmi2GetString`: if OK, every string must be readable.
    pub fn get_string(&mut self, a: &Get) {
        let got = self.get(a, ptr::null(), "fmi2GetString", fmi2GetString);
        let Some((_, _, out, s)) = got else { return };
        if s == Fmi2Status::Ok && !a.null_val {
            for p in &out {
                assert!(!p.is_null(), "fmi2GetString returned OK with a NULL string");
                // read it: ASan flags a dangling pointer
                let _ = unsafe { CStr::from_ptr(*p) }.to_bytes().len();
            }
        }
    }

    /// `fmi2SetString`; the strings live in `owned` until after the call.
    pub fn set_string(&mut self, a: &Set<Str>) {
        let owned: Vec<(Vr, Option<CString>)> = a
            .items
            .iter()
            .take(MAX_ARRAY)
            .map(|(vr, s)| (*vr, s.get()))
            .collect();
        let a = Set {
            slot: a.slot,
            items: owned,
            null_vr: a.null_vr,
            null_val: a.null_val,
        };
        self.set(&a, "fmi2SetString", fmi2SetString, |o| {
            o.as_ref().map_or(ptr::null(), |s| s.as_ptr())
        });
    }

    /// A getter `f` (named `name`) on the op's slot: the first
    /// [`MAX_ARRAY`] value references, an output array filled with `fill`,
    /// each array NULL if the op says so; then the common checks. None if
    /// the slot is empty.
    pub fn get<T: Clone>(&mut self, a: &Get, fill: T, name: &str, f: GetFn<T>) -> Option<Got<T>> {
        let (i, c, m) = self.slot(a.slot)?;
        let v: Vec<u32> = a.vrs.iter().take(MAX_ARRAY).map(|x| x.get(m)).collect();
        let mut out = vec![fill; v.len()];
        let s = unsafe {
            f(
                c,
                or_null(a.null_vr, v.as_ptr()),
                v.len(),
                or_null_mut(a.null_val, out.as_mut_ptr()),
            )
        };
        self.after(i, name, s);
        Some((i, v, out, s))
    }

    /// A getter with nothing to check beyond the common checks.
    pub fn get_only<T: Clone>(&mut self, a: &Get, fill: T, name: &str, f: GetFn<T>) {
        self.get(a, fill, name, f);
    }

    /// A setter `f` (named `name`) on the op's slot: the first
    /// [`MAX_ARRAY`] items, their values through `value`, each array NULL
    /// if the op says so; then the common checks.
    pub fn set<V, T>(&mut self, a: &Set<V>, name: &str, f: SetFn<T>, value: impl Fn(&V) -> T) {
        let Some((i, c, m)) = self.slot(a.slot) else {
            return;
        };
        let v: Vec<u32> = a.items.iter().take(MAX_ARRAY).map(|x| x.0.get(m)).collect();
        let x: Vec<T> = a
            .items
            .iter()
            .take(MAX_ARRAY)
            .map(|x| value(&x.1))
            .collect();
        let s = unsafe {
            f(
                c,
                or_null(a.null_vr, v.as_ptr()),
                v.len(),
                or_null(a.null_val, x.as_ptr()),
            )
        };
        self.after(i, name, s);
    }
}
