//! One FMU instance: its life cycle (setup, initialization, steps,
//! termination, reset) and status queries.
//!
//! - [`call_sequence`](super::call_sequence): the states and per-function
//!   masks (re-exported here as [`State`] and [`mask`]);
//! - [`values`]: `fmi2Get*` / `fmi2Set*` through the registry;
//! - [`snapshots`]: the FMU states the instance owns.
//!
//! Every operation returns `Result<Fmi2Status, String>`; the wrapper in
//! [`functions`](super::functions) logs an `Err` as
//! `"fmi2Xxx: <message>"`, returns `fmi2Error` and moves the instance to the
//! error state, as FMI 2.0 section 2.1.3 demands for every `fmi2Error`.

use std::collections::HashSet;
use std::ffi::{CStr, CString};

use super::fmu_state::FmuState;
use super::logger::FmiLogger;
use super::types::*;
use crate::registry::Store;
use crate::slave::{Category, SimModel, StepOutcome};

pub use super::call_sequence::{mask, State};

pub mod snapshots;
pub mod values;

/// Instance-level values that are part of an FMU state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    /// Current communication point.
    pub time: f64,
    /// `startTime` of `fmi2SetupExperiment`.
    pub start_time: f64,
    /// `stopTime`, if defined.
    pub stop_time: Option<f64>,
    /// `fmi2SetupExperiment` was called (else it is done implicitly with
    /// the defaults on entering initialization mode).
    pub setup_done: bool,
    /// The last step was discarded; `fmi2GetBooleanStatus(fmi2Terminated)`.
    pub terminate_requested: bool,
    /// Values were set since the last `update_initial`.
    pub dirty: bool,
}

impl Default for Clock {
    fn default() -> Self {
        Clock {
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            setup_done: false,
            terminate_requested: false,
            dirty: true,
        }
    }
}

/// Marks a live instance; cleared on free so that a double
/// `fmi2FreeInstance` or a stale pointer is caught in most cases.
pub const MAGIC: u64 = 0x4150_464d_4932_2e30; // "APFMI2.0"

/// One FMU instance (`fmi2Component` points to it).
pub struct Instance {
    /// [`MAGIC`] while alive.
    pub magic: u64,
    /// Call-sequence state.
    pub state: State,
    /// The model.
    pub model: Box<dyn SimModel>,
    /// Logger of this instance.
    pub log: FmiLogger,
    /// The FMU's GUID (checked in `fmi2Instantiate`, stamped on
    /// serialized states).
    pub guid: String,
    /// Time and experiment setup.
    pub clock: Clock,
    /// Strings handed out by the last `fmi2GetString`; valid until the next
    /// call of it.
    strings: Vec<CString>,
    /// FMU states allocated by this instance (addresses), so foreign or
    /// freed pointers are refused instead of dereferenced.
    fmu_states: HashSet<usize>,
    /// Inputs clamped to their range since their last in-range value
    /// (value references): each is logged once until it is back in range.
    pub(crate) clamped: HashSet<u32>,
}

impl Drop for Instance {
    fn drop(&mut self) {
        self.magic = 0;
        for p in self.fmu_states.drain() {
            // SAFETY: every address in the set came from Box::into_raw and
            // is removed from the set when freed.
            drop(unsafe { Box::from_raw(p as *mut FmuState) });
        }
    }
}

impl Instance {
    /// A fresh instance in state `instantiated`.
    pub fn new(model: Box<dyn SimModel>, guid: String, log: FmiLogger) -> Instance {
        Instance {
            magic: MAGIC,
            state: State::Instantiated,
            model,
            log,
            guid,
            clock: Clock::default(),
            strings: Vec::new(),
            clamped: HashSet::new(),
            fmu_states: HashSet::new(),
        }
    }

    /// Record an `fmi2Error` (the state machine's `error` state); `fatal`
    /// stays `fatal`.
    pub fn enter_error(&mut self) {
        if self.state != State::Fatal {
            self.state = State::Error;
        }
    }

    // ----- logging control ------------------------------------------------

    /// `fmi2SetDebugLogging`. Unknown or NULL category names are errors.
    ///
    /// # Safety
    /// Every non-NULL pointer in `categories` must be a NUL-terminated string.
    pub unsafe fn set_debug_logging(
        &mut self,
        on: bool,
        categories: &[Fmi2String],
    ) -> Result<Fmi2Status, String> {
        let mut cats = Vec::with_capacity(categories.len());
        for (i, &p) in categories.iter().enumerate() {
            if p.is_null() {
                return Err(format!("categories[{i}] is NULL"));
            }
            let name = CStr::from_ptr(p).to_string_lossy();
            match Category::from_name(&name) {
                Some(c) => cats.push(c),
                None => {
                    let allowed: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
                    return Err(format!(
                        "categories[{i}] = '{name}' is not a log category of this FMU; allowed: {}",
                        allowed.join(", ")
                    ));
                }
            }
        }
        self.log.set_debug_logging(on, &cats);
        Ok(Fmi2Status::Ok)
    }

    // ----- life cycle -----------------------------------------------------

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Fmi2Status, String> {
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(format!("tolerance = {tol} must be finite and > 0"));
            }
        }
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} must be finite"));
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return Err(format!(
                    "stopTime = {stop} must be finite and >= startTime = {start_time}"
                ));
            }
        }
        self.model.setup_experiment(tolerance, start_time);
        self.clock.start_time = start_time;
        self.clock.time = start_time;
        self.clock.stop_time = stop_time;
        self.clock.setup_done = true;
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2EnterInitializationMode`: computes initial values from what has
    /// been set so far (the model's `update_initial`).
    pub fn enter_initialization_mode(&mut self) -> Result<Fmi2Status, String> {
        if !self.clock.setup_done {
            // FMI 2.0 requires fmi2SetupExperiment first; be lenient and use
            // the defaults (model tolerance, start time 0).
            self.model.setup_experiment(None, self.clock.start_time);
            self.clock.time = self.clock.start_time;
            self.clock.setup_done = true;
        }
        self.state = State::InitializationMode;
        self.update_initial()?;
        Ok(Fmi2Status::Ok)
    }

    fn update_initial(&mut self) -> Result<(), String> {
        self.model
            .update_initial(&mut self.log)
            .map_err(|e| format!("computing initial values failed: {e}"))?;
        self.clock.dirty = false;
        self.check_outputs("after computing initial values")
    }

    /// `fmi2ExitInitializationMode`: the model's `exit_initialization`.
    pub fn exit_initialization_mode(&mut self) -> Result<Fmi2Status, String> {
        self.model
            .exit_initialization(&mut self.log)
            .map_err(|e| format!("initialization failed: {e}"))?;
        self.clock.dirty = false;
        self.check_outputs("after initialization")?;
        self.state = State::StepComplete;
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<Fmi2Status, String> {
        self.state = State::Terminated;
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2Reset`: start values, time 0, state `instantiated`. Logging
    /// settings and FMU states survive.
    pub fn reset(&mut self) -> Result<Fmi2Status, String> {
        self.model.reset();
        self.clock = Clock::default();
        self.strings.clear();
        self.clamped.clear();
        self.state = State::Instantiated;
        Ok(Fmi2Status::Ok)
    }

    /// Error if a Real output is NaN or infinite: such a value must never
    /// reach a master.
    fn check_outputs(&self, when: &str) -> Result<(), String> {
        let vals = self.model.values();
        for v in self.model.registry().outputs() {
            if v.var_type.store() == Store::Real {
                let x = vals.reals.get(v.slot).copied().unwrap_or(f64::NAN);
                if !x.is_finite() {
                    return Err(format!(
                        "output '{}' (vr {}) is {x} {when} at t = {}",
                        v.name, v.value_reference, self.clock.time
                    ));
                }
            }
        }
        Ok(())
    }

    // ----- stepping ---------------------------------------------------------

    /// `fmi2DoStep`. The step starts at the instance's own time; the
    /// master's `current` must agree with it up to floating-point drift.
    pub fn do_step(&mut self, current: f64, h: f64) -> Result<Fmi2Status, String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "communicationStepSize = {h} must be finite and > 0"
            ));
        }
        let now = self.clock.time;
        let tol = 1e-9 * now.abs().max(1.0) + 1e-12;
        if !current.is_finite() || (current - now).abs() > tol {
            return Err(format!(
                "currentCommunicationPoint = {current} does not match the FMU's time {now} \
                 (difference {:e}, tolerance {tol:e}); a step must start where the previous one ended",
                current - now
            ));
        }
        if let Some(stop) = self.clock.stop_time {
            let end = now + h;
            if end > stop + 1e-9 * stop.abs().max(1.0) + 1e-12 {
                return Err(format!(
                    "step to t = {end} goes past stopTime = {stop} set in fmi2SetupExperiment"
                ));
            }
        }
        let outcome = self
            .model
            .do_step(now, h, &mut self.log)
            .map_err(|e| format!("step from t = {now} by {h} failed: {e}"))?;
        // The step computed the outputs from the current inputs.
        self.clock.dirty = false;
        match outcome {
            StepOutcome::Ok | StepOutcome::Warning => {
                self.clock.time = now + h;
                self.check_outputs("after the step")?;
                Ok(if outcome == StepOutcome::Ok {
                    Fmi2Status::Ok
                } else {
                    Fmi2Status::Warning
                })
            }
            StepOutcome::Discard {
                last_successful_time: ts,
            } => {
                if !(ts.is_finite() && ts >= now && ts <= now + h) {
                    return Err(format!(
                        "internal: the model discarded the step from t = {now} by {h} at t = {ts}, outside the step"
                    ));
                }
                self.clock.time = ts;
                self.clock.terminate_requested = true;
                self.state = State::StepFailed;
                self.check_outputs("after the discarded step")?;
                self.log.warning(&format!(
                    "fmi2DoStep: step from t = {now} to {} stopped early at t = {ts} (fmi2Discard); \
                     fmi2GetRealStatus(fmi2LastSuccessfulTime) gives that time",
                    now + h
                ));
                Ok(Fmi2Status::Discard)
            }
        }
    }

    // ----- status -------------------------------------------------------------

    fn status_kind_name(kind: Fmi2StatusKind) -> Result<&'static str, String> {
        match kind {
            FMI2_DO_STEP_STATUS => Ok("fmi2DoStepStatus"),
            FMI2_PENDING_STATUS => Ok("fmi2PendingStatus"),
            FMI2_LAST_SUCCESSFUL_TIME => Ok("fmi2LastSuccessfulTime"),
            FMI2_TERMINATED => Ok("fmi2Terminated"),
            k => Err(format!(
                "status kind {k} is not an fmi2StatusKind (0 fmi2DoStepStatus, 1 fmi2PendingStatus, \
                 2 fmi2LastSuccessfulTime, 3 fmi2Terminated)"
            )),
        }
    }

    /// The status kinds `fname` cannot deliver: `fmi2Discard` with a message.
    pub fn status_unavailable(
        &self,
        fname: &str,
        kind: Fmi2StatusKind,
    ) -> Result<Fmi2Status, String> {
        let name = Self::status_kind_name(kind)?;
        let why = match kind {
            FMI2_DO_STEP_STATUS | FMI2_PENDING_STATUS => {
                " (fmi2DoStep never returns fmi2Pending, so there is no asynchronous step)"
            }
            _ => "",
        };
        self.log.warning(&format!(
            "{fname}: no status of kind {name} is available{why}"
        ));
        Ok(Fmi2Status::Discard)
    }

    /// A status function that knows one kind: `value` for it, else
    /// [`status_unavailable`](Self::status_unavailable).
    fn one_status<T>(
        &self,
        fname: &str,
        kind: Fmi2StatusKind,
        known: Fmi2StatusKind,
        out: &mut T,
        value: T,
    ) -> Result<Fmi2Status, String> {
        if kind == known {
            *out = value;
            return Ok(Fmi2Status::Ok);
        }
        self.status_unavailable(fname, kind)
    }

    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the current time.
    pub fn get_real_status(
        &self,
        kind: Fmi2StatusKind,
        out: &mut f64,
    ) -> Result<Fmi2Status, String> {
        let t = self.clock.time;
        self.one_status("fmi2GetRealStatus", kind, FMI2_LAST_SUCCESSFUL_TIME, out, t)
    }

    /// `fmi2GetBooleanStatus`: `fmi2Terminated` after a discarded step.
    pub fn get_boolean_status(
        &self,
        kind: Fmi2StatusKind,
        out: &mut Fmi2Boolean,
    ) -> Result<Fmi2Status, String> {
        let term = if self.clock.terminate_requested {
            FMI2_TRUE
        } else {
            FMI2_FALSE
        };
        self.one_status("fmi2GetBooleanStatus", kind, FMI2_TERMINATED, out, term)
    }
}
