//! Value dispatch: `fmi2Get*` / `fmi2Set*` resolved through the registry.
//!
//! A value reference names one variable of the model's registry, which
//! gives its store (Real, Integer, Boolean, String) and slot in the model's
//! values. Getters first bring the outputs up to date with values set since
//! the last computation; setters check every value (type, settable in this
//! state, finite, within min/max, an Enumeration item) before writing any,
//! so a failing call changes nothing.

use std::ffi::{CStr, CString};

use super::{Instance, State};
use crate::fmi2::types::*;
use crate::registry::{
    Causality, Initial, InputRange, Registry, Store, Values, VarType, Variability, Variable,
};

/// Effective `initial` of a variable (FMI 2.0 section 2.2.7 defaults); None
/// for inputs, which have no `initial`.
fn effective_initial(v: &Variable) -> Option<Initial> {
    v.initial.or(match v.causality {
        Causality::Parameter => Some(Initial::Exact),
        Causality::CalculatedParameter => Some(Initial::Calculated),
        Causality::Input => None,
        Causality::Output | Causality::Local => Some(if v.variability == Variability::Constant {
            Initial::Exact
        } else {
            Initial::Calculated
        }),
    })
}

fn type_name(reg: &Registry, t: VarType) -> String {
    match t {
        VarType::Real => "Real".into(),
        VarType::Integer => "Integer".into(),
        VarType::Boolean => "Boolean".into(),
        VarType::String => "String".into(),
        VarType::Enumeration(i) => match reg.enum_types.get(i) {
            Some(e) => format!("Enumeration '{}' (accessed as Integer)", e.name),
            None => "Enumeration (accessed as Integer)".into(),
        },
    }
}

fn store_name(s: Store) -> &'static str {
    match s {
        Store::Real => "Real",
        Store::Integer => "Integer",
        Store::Boolean => "Boolean",
        Store::String => "String",
    }
}

/// The variable with value reference `vr`, which must live in `store`.
/// `dir` is "Get" or "Set", for the hint in the message.
fn lookup<'r>(reg: &'r Registry, vr: u32, store: Store, dir: &str) -> Result<&'r Variable, String> {
    let v = reg.by_vr(vr).ok_or_else(|| match reg.variables.len() {
        0 => format!("value reference {vr} is not a variable of this FMU (it has none)"),
        n => format!(
            "value reference {vr} is not a variable of this FMU (valid: 0 .. {})",
            n - 1
        ),
    })?;
    let have = v.var_type.store();
    if have != store {
        return Err(format!(
            "variable '{}' (vr {vr}) is of type {}, not {}; use fmi2{dir}{}",
            v.name,
            type_name(reg, v.var_type),
            store_name(store),
            store_name(have)
        ));
    }
    Ok(v)
}

fn show_unit(v: &Variable) -> String {
    match v.unit {
        Some(u) if u != "1" => format!(" {u}"),
        _ => String::new(),
    }
}

fn show_bound(x: Option<f64>, neg: bool) -> String {
    match x {
        Some(x) => format!("{x}"),
        None if neg => "-inf".into(),
        None => "inf".into(),
    }
}

/// Message if `x` is outside the variable's min/max, None if inside.
fn range_violation(v: &Variable, x: f64) -> Option<String> {
    let lo = v.min.unwrap_or(f64::NEG_INFINITY);
    let hi = v.max.unwrap_or(f64::INFINITY);
    if x >= lo && x <= hi {
        return None;
    }
    let u = show_unit(v);
    Some(format!(
        "{} '{}' = {x}{u} is out of range; allowed {} .. {}{u}",
        v.causality.as_str(),
        v.name,
        show_bound(v.min, true),
        show_bound(v.max, false),
    ))
}

/// What a set call checks per value: an error stops the call before anything
/// is written, a warning is logged and the value written.
enum Check<T> {
    Ok,
    /// Kept for checks that accept a value with a warning (none at present).
    #[allow(dead_code)]
    Warn(String),
    /// Write this value instead (an input clamped to its range), with the
    /// warning logged once until the input is back in range.
    Clamp(T, String),
}

fn internal_slot(v: &Variable) -> String {
    format!("internal: no storage slot for variable '{}'", v.name)
}

impl Instance {
    // ----- getters ----------------------------------------------------------

    /// Lazy `update_initial` so that getters in initialization mode see
    /// outputs consistent with the values set.
    fn prepare_get(&mut self) -> Result<(), String> {
        if self.state == State::InitializationMode && self.clock.dirty {
            self.update_initial()?;
        } else if self.state == State::StepComplete && self.clock.dirty {
            self.model
                .update_outputs(&mut self.log)
                .map_err(|e| format!("updating the outputs after new inputs failed: {e}"))?;
            self.clock.dirty = false;
            self.check_outputs("after new inputs")?;
        }
        Ok(())
    }

    /// Shared body of the getters but `fmi2GetString`: `read` takes a
    /// variable's value from its slot of the store `store`.
    fn get_values<T>(
        &mut self,
        store: Store,
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&Values, usize) -> Option<T>,
    ) -> Result<Fmi2Status, String> {
        self.prepare_get()?;
        let reg = self.model.registry();
        let vals = self.model.values();
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = lookup(reg, vr, store, "Get")?;
            *o = read(vals, v.slot).ok_or_else(|| internal_slot(v))?;
        }
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Fmi2Status, String> {
        self.get_values(Store::Real, vrs, out, |vals, slot| {
            vals.reals.get(slot).copied()
        })
    }

    /// `fmi2GetInteger` (also Enumeration variables).
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Status, String> {
        self.get_values(Store::Integer, vrs, out, |vals, slot| {
            vals.integers.get(slot).copied()
        })
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(
        &mut self,
        vrs: &[u32],
        out: &mut [Fmi2Boolean],
    ) -> Result<Fmi2Status, String> {
        self.get_values(Store::Boolean, vrs, out, |vals, slot| {
            let b = *vals.booleans.get(slot)?;
            Some(if b { FMI2_TRUE } else { FMI2_FALSE })
        })
    }

    /// `fmi2GetString`: the pointers stay valid until the next
    /// `fmi2GetString` (or reset/free) of this instance.
    pub fn get_string(
        &mut self,
        vrs: &[u32],
        out: &mut [Fmi2String],
    ) -> Result<Fmi2Status, String> {
        self.prepare_get()?;
        let reg = self.model.registry();
        let vals = self.model.values();
        let mut strings = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let v = lookup(reg, vr, Store::String, "Get")?;
            let s = vals.strings.get(v.slot).ok_or_else(|| internal_slot(v))?;
            strings.push(CString::new(s.replace('\0', "?")).unwrap_or_default());
        }
        for (o, s) in out.iter_mut().zip(&strings) {
            *o = s.as_ptr();
        }
        // Moving the CStrings into the Vec does not move their heap buffers,
        // so the pointers written above stay valid.
        self.strings = strings;
        Ok(Fmi2Status::Ok)
    }

    // ----- setters ----------------------------------------------------------

    /// Whether the variable may be set in the current state (FMI 2.0
    /// Co-Simulation table, footnotes on fmi2SetXXX).
    fn check_settable(v: &Variable, state: State) -> Result<(), String> {
        if v.variability == Variability::Constant {
            return Err(format!(
                "variable '{}' is a constant and cannot be set",
                v.name
            ));
        }
        let init = effective_initial(v);
        let input = v.causality == Causality::Input;
        let ok = match state {
            State::Instantiated => input || matches!(init, Some(Initial::Exact | Initial::Approx)),
            State::InitializationMode => input || init == Some(Initial::Exact),
            State::StepComplete => {
                input
                    || (v.causality == Causality::Parameter
                        && v.variability == Variability::Tunable)
            }
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let what = match (v.causality, init) {
            (Causality::Output, _) => "an output, computed by the FMU".to_string(),
            (Causality::CalculatedParameter, _) => {
                "a calculated parameter, computed by the FMU".to_string()
            }
            (_, Some(Initial::Calculated)) => {
                format!("{} with initial=\"calculated\"", v.causality.as_str())
            }
            (Causality::Parameter, _) => format!("a {} parameter", v.variability.as_str()),
            (c, Some(i)) => format!("{} with initial=\"{}\"", c.as_str(), i.as_str()),
            (c, None) => c.as_str().to_string(),
        };
        let rule = match state {
            State::Instantiated => "before initialization only parameters and inputs can be set",
            State::InitializationMode => {
                "in initialization mode only variables with initial=\"exact\" and inputs can be set"
            }
            _ => "after initialization only inputs and tunable parameters can be set",
        };
        Err(format!(
            "variable '{}' is {what} and cannot be set in state {} ({rule})",
            v.name,
            state.name()
        ))
    }

    /// Shared body of the setters: resolve and check every value first (so
    /// a failing call writes nothing), then write, then run the hooks.
    fn set_values<T: Copy>(
        &mut self,
        fname: &str,
        store: Store,
        vrs: &[u32],
        values: &[T],
        check: impl Fn(&Registry, &Variable, T) -> Result<Check<T>, String>,
        write: impl Fn(&mut Values, usize, T) -> bool,
    ) -> Result<Fmi2Status, String> {
        let mut writes = Vec::with_capacity(vrs.len());
        let mut warnings = Vec::new();
        let mut tunable = false;
        let mut clamped = false;
        {
            let reg = self.model.registry();
            for (&vr, &x) in vrs.iter().zip(values) {
                let v = lookup(reg, vr, store, "Set")?;
                Self::check_settable(v, self.state)?;
                let x = match check(reg, v, x)? {
                    Check::Ok => {
                        self.clamped.remove(&vr);
                        x
                    }
                    Check::Warn(w) => {
                        warnings.push(w);
                        x
                    }
                    Check::Clamp(xc, w) => {
                        clamped = true;
                        if self.clamped.insert(vr) {
                            warnings.push(w);
                        }
                        xc
                    }
                };
                tunable |= v.causality == Causality::Parameter;
                writes.push((v.slot, x, vr));
            }
        }
        let vals = self.model.values_mut();
        for (slot, x, vr) in writes {
            if !write(vals, slot, x) {
                return Err(format!(
                    "internal: no storage slot for value reference {vr}"
                ));
            }
        }
        for w in &warnings {
            self.log.warning(&format!("{fname}: {w}"));
        }
        match self.state {
            State::Instantiated | State::InitializationMode => self.clock.dirty = true,
            State::StepComplete => {
                if tunable {
                    self.model.parameters_changed(&mut self.log).map_err(|e| {
                        format!("applying the new tunable parameter values failed: {e}")
                    })?;
                }
                // Outputs with direct feed-through must follow the new inputs
                // before the next getter (ModelStructure declares them).
                self.clock.dirty = true;
            }
            _ => {}
        }
        Ok(if warnings.is_empty() && !clamped {
            Fmi2Status::Ok
        } else {
            Fmi2Status::Warning
        })
    }

    /// `fmi2SetReal`: values must be finite and within min/max; with
    /// `fmu.input_range = clamp` an input outside them takes the nearest
    /// bound instead.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Fmi2Status, String> {
        let clamp = self.model.registry().input_range(self.model.values()) == InputRange::Clamp;
        self.set_values(
            "fmi2SetReal",
            Store::Real,
            vrs,
            values,
            |_, v, x| {
                if !x.is_finite() {
                    return Err(format!(
                        "variable '{}' cannot be set to {x}; values must be finite",
                        v.name
                    ));
                }
                // Declared min/max are hard limits (a negative absolute
                // pressure, a negative area): an error for inputs too, unless
                // the importer chose to clamp inputs. The rated ranges are
                // the model's, which warns at the step.
                match range_violation(v, x) {
                    None => Ok(Check::Ok),
                    Some(m) if clamp && v.causality == Causality::Input => {
                        let lo = v.min.unwrap_or(f64::NEG_INFINITY);
                        let xc = x.clamp(lo, v.max.unwrap_or(f64::INFINITY).max(lo));
                        Ok(Check::Clamp(
                            xc,
                            format!(
                                "{m}: clamped to {xc}{} ({} = clamp; logged once until it is back in range)",
                                show_unit(v),
                                crate::registry::INPUT_RANGE
                            ),
                        ))
                    }
                    Some(m) => Err(m),
                }
            },
            |vals, slot, x| vals.reals.get_mut(slot).map(|r| *r = x).is_some(),
        )
    }

    /// `fmi2SetInteger` (also Enumeration variables, which must name an item).
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Fmi2Status, String> {
        self.set_values(
            "fmi2SetInteger",
            Store::Integer,
            vrs,
            values,
            |reg, v, x| {
                if let VarType::Enumeration(e) = v.var_type {
                    let et = reg.enum_types.get(e).ok_or_else(|| {
                        format!("internal: variable '{}' has no enumeration type", v.name)
                    })?;
                    if x < 1 || x as usize > et.items.len() {
                        let items: Vec<String> = et
                            .items
                            .iter()
                            .enumerate()
                            .map(|(i, (n, _))| format!("{} = {n}", i + 1))
                            .collect();
                        return Err(format!(
                            "variable '{}' = {x} is not an item of enumeration '{}'; allowed: {}",
                            v.name,
                            et.name,
                            items.join(", ")
                        ));
                    }
                    return Ok(Check::Ok);
                }
                match range_violation(v, x as f64) {
                    None => Ok(Check::Ok),
                    Some(m) => Err(m),
                }
            },
            |vals, slot, x| vals.integers.get_mut(slot).map(|r| *r = x).is_some(),
        )
    }

    /// `fmi2SetBoolean`: any non-zero value is true.
    pub fn set_boolean(
        &mut self,
        vrs: &[u32],
        values: &[Fmi2Boolean],
    ) -> Result<Fmi2Status, String> {
        self.set_values(
            "fmi2SetBoolean",
            Store::Boolean,
            vrs,
            values,
            |_, _, _| Ok(Check::Ok),
            |vals, slot, x| vals.booleans.get_mut(slot).map(|r| *r = x != 0).is_some(),
        )
    }

    /// `fmi2SetString`: strings must be non-NULL UTF-8.
    ///
    /// # Safety
    /// Every non-NULL pointer in `values` must be a NUL-terminated string.
    pub unsafe fn set_string(
        &mut self,
        vrs: &[u32],
        values: &[Fmi2String],
    ) -> Result<Fmi2Status, String> {
        let mut owned = Vec::with_capacity(values.len());
        for (i, (&p, &vr)) in values.iter().zip(vrs).enumerate() {
            if p.is_null() {
                return Err(format!("value[{i}] (vr {vr}) is NULL"));
            }
            match CStr::from_ptr(p).to_str() {
                Ok(s) => owned.push(s.to_string()),
                Err(_) => return Err(format!("value[{i}] (vr {vr}) is not valid UTF-8")),
            }
        }
        let idx: Vec<usize> = (0..owned.len()).collect();
        self.set_values(
            "fmi2SetString",
            Store::String,
            vrs,
            &idx,
            |_, _, _| Ok(Check::Ok),
            |vals, slot, i| match (vals.strings.get_mut(slot), owned.get(i)) {
                (Some(r), Some(s)) => {
                    r.clone_from(s);
                    true
                }
                _ => false,
            },
        )
    }
}
