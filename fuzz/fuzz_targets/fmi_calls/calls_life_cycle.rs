//! Life-cycle calls: instantiation, logging control, experiment setup,
//! initialization, termination, reset, steps and the Real inputs.

use std::ffi::CString;
use std::os::raw::{c_char, c_int, c_void};
use std::ptr;

use axial_piston_fmu::fmi2::instance::State;
use axial_piston_fmu::fmi2::*;

use crate::harness::{Harness, Slot, MAX_ARRAY, SLOTS};
use crate::input::{Callbacks, Cat, FmuType, Guid, Name, Op, Real, Step, Str, Time, Uri};
use crate::models::{env, Model};
use crate::sink::{logger_fn, Sink};

impl Harness {
    /// `fmi2Instantiate` into a slot (freeing what was there); it must
    /// succeed for correct arguments.
    pub fn instantiate(&mut self, op: Op) {
        let Op::Instantiate {
            slot,
            model,
            guid,
            uri,
            name,
            fmu_type,
            callbacks,
            logging_on,
            visible,
        } = op
        else {
            unreachable!("run sends only Op::Instantiate here")
        };
        let i = slot as usize % SLOTS;
        self.free_slot(i);
        let e = env();
        let mi = model as usize % e.models.len();
        let m = &e.models[mi];
        let other = &e.models[(mi + 1) % e.models.len()];
        let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        let g = guid_ptr(guid, m, other, &wrong);
        let mut random = CString::default();
        let u = uri_ptr(&uri, m, other, &mut random);
        let n = name_ptr(name);
        let t = type_code(fmu_type);
        let sink = Box::<Sink>::default();
        let cb = callbacks_for(callbacks, &sink);
        let cbp: *const Fmi2CallbackFunctions = match callbacks {
            Callbacks::NullStruct => ptr::null(),
            _ => &cb,
        };
        let c = unsafe { fmi2Instantiate(n, t, g, u, cbp, visible as c_int, logging_on as c_int) };
        Self::check_sink(&sink, "fmi2Instantiate");
        let correct = matches!(guid, Guid::Right)
            && matches!(uri, Uri::File3 | Uri::File1)
            && matches!(name, Name::Normal | Name::Percent)
            && matches!(fmu_type, FmuType::CoSimulation | FmuType::Raw(1))
            && !matches!(callbacks, Callbacks::NullStruct);
        if correct {
            assert!(!c.is_null(), "fmi2Instantiate failed for correct arguments");
        }
        if !c.is_null() {
            assert_eq!(Self::inst(c).state, State::Instantiated);
            self.slots[i] = Some(Slot {
                c,
                model: mi,
                sink,
                tainted: false,
            });
        }
    }

    /// `fmi2SetDebugLogging` with known, unknown and NULL category names.
    pub fn set_debug_logging(&mut self, slot: u8, on: bool, cats: &[Cat], null_array: bool) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let names: Vec<*const c_char> = cats
            .iter()
            .take(MAX_ARRAY)
            .map(|k| match k {
                Cat::Events => c"logEvents".as_ptr(),
                Cat::Warning => c"logStatusWarning".as_ptr(),
                Cat::Error => c"logStatusError".as_ptr(),
                Cat::Calls => c"logCalls".as_ptr(),
                Cat::Unknown => c"log%sUnknown".as_ptr(),
                Cat::Null => ptr::null(),
            })
            .collect();
        let p = if null_array {
            ptr::null()
        } else {
            names.as_ptr()
        };
        let s = unsafe { fmi2SetDebugLogging(c, on as c_int, names.len(), p) };
        self.after(i, "fmi2SetDebugLogging", s);
    }

    /// `fmi2SetupExperiment`; `tol` and `stop` are (defined, value).
    pub fn setup(&mut self, slot: u8, tol: (bool, Real), start: Real, stop: (bool, Real)) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let s = unsafe {
            fmi2SetupExperiment(
                c,
                tol.0 as c_int,
                tol.1.get(),
                start.get(),
                stop.0 as c_int,
                stop.1.get(),
            )
        };
        self.after(i, "fmi2SetupExperiment", s);
    }

    /// A function that takes nothing but the component.
    pub fn call(
        &mut self,
        slot: u8,
        name: &str,
        f: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    ) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let s = unsafe { f(c) };
        self.after(i, name, s);
    }

    /// `fmi2Reset`: legal in every state but fatal (and the never entered
    /// stepInProgress), and back to `instantiated`.
    pub fn reset(&mut self, slot: u8) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let before = Self::inst(c).state;
        let s = unsafe { fmi2Reset(c) };
        self.after(i, "fmi2Reset", s);
        if s == Fmi2Status::Ok {
            assert_eq!(Self::inst(c).state, State::Instantiated);
            self.slots[i].as_mut().unwrap().tainted = false;
        } else {
            assert!(
                matches!(before, State::Fatal | State::StepInProgress),
                "fmi2Reset failed in state {}",
                before.name()
            );
        }
    }

    /// One `fmi2DoStep` at the instance's time, near it or anywhere.
    pub fn do_step(&mut self, slot: u8, t: Time, h: Step, no_prior: bool) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let now = Self::inst(c).clock.time;
        let t = match t {
            Time::Now => now,
            Time::Drift(d) => now + d as f64 * 1e-13 * now.abs().max(1.0),
            Time::Raw(r) => r.get(),
        };
        self.step(i, c, t, h.get(), no_prior);
    }

    /// Up to 64 steps of `h` at the instance's own time, until one is not OK.
    pub fn steps(&mut self, slot: u8, n: u8, h: Step) {
        let Some((i, c, _)) = self.slot(slot) else {
            return;
        };
        let h = h.get();
        for _ in 0..(n % 64) + 1 {
            let now = Self::inst(c).clock.time;
            if self.step(i, c, now, h, true) != Fmi2Status::Ok {
                break;
            }
        }
    }

    /// One fmi2DoStep with the checks; returns its status (`fmi2Pending`
    /// if the step was not sent: the input's simulated-time budget is spent).
    fn step(&mut self, i: usize, c: Fmi2Component, t: f64, h: f64, no_prior: bool) -> Fmi2Status {
        if h > 0.0 && h.is_finite() {
            if h > self.budget {
                return Fmi2Status::Pending;
            }
            self.budget -= h;
        }
        let before = Self::inst(c).state;
        let s = unsafe { fmi2DoStep(c, t, h, no_prior as c_int) };
        self.after(i, "fmi2DoStep", s);
        if before != State::StepComplete {
            assert_eq!(
                s,
                Fmi2Status::Error,
                "fmi2DoStep in state {} returned {s:?}",
                before.name()
            );
        }
        if matches!(s, Fmi2Status::Ok | Fmi2Status::Warning) {
            self.check_outputs(i, &format!("fmi2DoStep(t = {t}, h = {h}) = {s:?}"));
        }
        s
    }

    /// `fmi2SetReal` of the model's Real inputs, in order.
    pub fn set_inputs(&mut self, slot: u8, vals: &[Real]) {
        let Some((i, c, m)) = self.slot(slot) else {
            return;
        };
        let n = vals.len().min(m.real_inputs.len());
        let x: Vec<f64> = vals.iter().take(n).map(|r| r.get()).collect();
        let s = unsafe { fmi2SetReal(c, m.real_inputs.as_ptr(), n, x.as_ptr()) };
        self.after(i, "fmi2SetReal(inputs)", s);
    }
}

/// The fmuGUID: this model's, the other model's, `wrong` or NULL.
fn guid_ptr(guid: Guid, m: &Model, other: &Model, wrong: &CString) -> *const c_char {
    match guid {
        Guid::Right => m.guid.as_ptr(),
        Guid::OtherModel => other.guid.as_ptr(),
        Guid::Wrong => wrong.as_ptr(),
        Guid::Null => ptr::null(),
    }
}

/// The fmuResourceLocation; `random` keeps the string of `Uri::Random`.
fn uri_ptr(uri: &Uri, m: &Model, other: &Model, random: &mut CString) -> *const c_char {
    let http = c"http://example.invalid/resources";
    let missing = c"file:///nonexistent%20folder/%25s/";
    match uri {
        Uri::File3 => m.uri3.as_ptr(),
        Uri::File1 => m.uri1.as_ptr(),
        Uri::Plain => m.plain.as_ptr(),
        Uri::OtherModel => other.uri3.as_ptr(),
        Uri::Http => http.as_ptr(),
        Uri::Missing => missing.as_ptr(),
        Uri::Random(b) => {
            *random = Str::Bytes(b.clone()).get().unwrap_or_default();
            random.as_ptr()
        }
        Uri::Null => ptr::null(),
    }
}

/// The instanceName.
fn name_ptr(name: Name) -> *const c_char {
    match name {
        Name::Normal => c"fuzz".as_ptr(),
        Name::Percent => c"fuzz %s %n 100%".as_ptr(),
        Name::Empty => c"".as_ptr(),
        Name::Null => ptr::null(),
    }
}

/// The fmuType.
fn type_code(fmu_type: FmuType) -> Fmi2Type {
    match fmu_type {
        FmuType::CoSimulation => FMI2_CO_SIMULATION,
        FmuType::ModelExchange => FMI2_MODEL_EXCHANGE,
        FmuType::Raw(x) => x,
    }
}

/// The callbacks, with the capturing logger writing into `sink` or none
/// (`Callbacks::NullStruct` passes NULL instead of these).
fn callbacks_for(callbacks: Callbacks, sink: &Sink) -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        logger: match callbacks {
            Callbacks::NoLogger => None,
            _ => Some(logger_fn()),
        },
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: sink as *const Sink as *mut c_void,
    }
}
