//! The harness: up to [`SLOTS`] live instances, a shared table of FMU state
//! pointers and saved serialized states, and [`Harness::run`], which sends
//! one [`Op`] and checks what came back. The calls themselves are in
//! `calls_*.rs`, one file per group of FMI functions.

use std::ptr;

use axial_piston_fmu::fmi2::instance::{Instance, State};
use axial_piston_fmu::fmi2::*;

use crate::input::{Callbacks, FmuType, Guid, Name, Op, Real, Uri};
use crate::models::{env, Model};
use crate::sink::Sink;

/// Instances alive at once.
pub const SLOTS: usize = 2;
/// Entries of the FMU state table.
pub const STATES: usize = 6;
/// Serialized states kept for deserialization.
pub const BLOBS: usize = 4;
/// Simulated time per input [s]: steps beyond it are not sent, so that one
/// input stays fast (a 10 s step of the machine takes about 1 s natively,
/// ending in the model's step budget and fmi2Discard).
const SIM_BUDGET: f64 = 12.0;
/// Longest array per call.
pub const MAX_ARRAY: usize = 12;

/// One live instance.
pub struct Slot {
    pub c: Fmi2Component,
    /// Index into [`env`]'s models.
    pub model: usize,
    pub sink: Box<Sink>,
    /// Set to a deserialized FMU state since the last reset (its values
    /// are not validated by fmu-core yet).
    pub tainted: bool,
}

pub struct Harness {
    pub slots: [Option<Slot>; SLOTS],
    /// FMU state pointers, shared by all instances: an entry may belong to
    /// any instance, or be stale (its instance freed); fmu-core must refuse
    /// those without dereferencing them.
    pub states: [Fmi2FmuState; STATES],
    /// The state in the entry came from fmi2DeSerializeFMUstate (or from an
    /// instance that was set to such a state).
    pub from_bytes: [bool; STATES],
    pub blobs: Vec<Vec<u8>>,
    /// `APFMU_FUZZ_STRICT_STATES=1`: check tainted instances as well.
    pub strict: bool,
    /// Simulated time left for this input [s].
    pub budget: f64,
}

/// The status must be one of fmi2OK ..= fmi2Fatal.
pub fn status_ok(name: &str, s: Fmi2Status) {
    let code = s as i32;
    assert!(
        (0..=4).contains(&code),
        "{name} returned {code}, not an fmi2Status in fmi2OK ..= fmi2Fatal"
    );
}

impl Harness {
    pub fn new() -> Harness {
        Harness {
            slots: [None, None],
            states: [ptr::null_mut(); STATES],
            from_bytes: [false; STATES],
            blobs: Vec::new(),
            strict: std::env::var_os("APFMU_FUZZ_STRICT_STATES").is_some_and(|v| v == "1"),
            budget: SIM_BUDGET,
        }
    }

    /// One call of the input, and the checks after it.
    pub fn run(&mut self, op: Op) {
        match op {
            op @ Op::Instantiate { .. } => self.instantiate(op),
            Op::Free { slot } => self.free_slot(slot as usize % SLOTS),
            Op::SetDebugLogging {
                slot,
                on,
                cats,
                null_array,
            } => self.set_debug_logging(slot, on, &cats, null_array),
            Op::Setup {
                slot,
                tol_defined,
                tol,
                start,
                stop_defined,
                stop,
            } => self.setup(slot, (tol_defined, tol), start, (stop_defined, stop)),
            Op::Enter { slot } => self.call(
                slot,
                "fmi2EnterInitializationMode",
                fmi2EnterInitializationMode,
            ),
            Op::Exit { slot } => self.call(
                slot,
                "fmi2ExitInitializationMode",
                fmi2ExitInitializationMode,
            ),
            Op::Terminate { slot } => self.call(slot, "fmi2Terminate", fmi2Terminate),
            Op::Reset { slot } => self.reset(slot),
            Op::DoStep {
                slot,
                t,
                h,
                no_prior,
            } => self.do_step(slot, t, h, no_prior),
            Op::Steps { slot, n, h } => self.steps(slot, n, h),
            Op::SetInputs { slot, vals } => self.set_inputs(slot, &vals),
            Op::GetReal(a) => self.get_real(&a),
            Op::GetInteger(a) => self.get_only(&a, 0, "fmi2GetInteger", fmi2GetInteger),
            Op::GetBoolean(a) => self.get_only(&a, 0, "fmi2GetBoolean", fmi2GetBoolean),
            Op::GetString(a) => self.get_string(&a),
            Op::SetReal(a) => self.set(&a, "fmi2SetReal", fmi2SetReal, |x| x.get()),
            Op::SetInteger(a) => self.set(&a, "fmi2SetInteger", fmi2SetInteger, |&x| x),
            Op::SetBoolean(a) => self.set(&a, "fmi2SetBoolean", fmi2SetBoolean, |&x| x),
            Op::SetString(a) => self.set_string(&a),
            Op::GetState { slot, st, null } => self.get_state(slot, st, null),
            Op::SetState { slot, st } => self.set_state(slot, st),
            Op::FreeState { slot, st, null } => self.free_state(slot, st, null),
            Op::StateSize { slot, st, null } => self.state_size(slot, st, null),
            Op::Serialize {
                slot,
                st,
                size,
                null_buf,
            } => self.serialize(slot, st, size, null_buf),
            Op::Deserialize {
                slot,
                blob,
                st,
                null_slot,
            } => self.deserialize(slot, blob, st, null_slot),
            Op::Status {
                slot,
                which,
                kind,
                null,
            } => self.status(slot, which, kind, null),
            Op::Unsupported { slot, which, n } => self.unsupported(slot, which, n),
            Op::NullComponent { which } => Self::null_component(which),
        }
    }

    pub fn free_slot(&mut self, i: usize) {
        if let Some(s) = self.slots[i].take() {
            unsafe { fmi2FreeInstance(s.c) };
            Self::check_sink(&s.sink, "fmi2FreeInstance");
        }
    }

    pub fn check_sink(sink: &Sink, name: &str) {
        if let Some(p) = sink.problem.borrow_mut().take() {
            panic!("after {name}: {p}");
        }
    }

    pub fn inst(c: Fmi2Component) -> &'static Instance {
        // SAFETY: c is a live instance returned by fmi2Instantiate, and no
        // FMI call runs while the reference is used.
        unsafe { &*(c as *const Instance) }
    }

    /// The common checks after a call on slot `i`.
    pub fn after(&self, i: usize, name: &str, s: Fmi2Status) {
        status_ok(name, s);
        if let Some(slot) = &self.slots[i] {
            Self::check_sink(&slot.sink, name);
            if s == Fmi2Status::Error {
                let st = Self::inst(slot.c).state;
                assert!(
                    matches!(st, State::Error | State::Fatal),
                    "{name} returned fmi2Error but the instance is in state {}",
                    st.name()
                );
            }
        }
    }

    /// After an OK or Warning step: every Real output readable and finite.
    pub fn check_outputs(&self, i: usize, what: &str) {
        let slot = self.slots[i].as_ref().unwrap();
        let m = &env().models[slot.model];
        let mut out = vec![f64::NAN; m.real_outputs.len()];
        let s =
            unsafe { fmi2GetReal(slot.c, m.real_outputs.as_ptr(), out.len(), out.as_mut_ptr()) };
        assert_eq!(s, Fmi2Status::Ok, "fmi2GetReal(outputs) after {what}");
        for (vr, x) in m.real_outputs.iter().zip(&out) {
            assert!(x.is_finite(), "output vr {vr} is {x} after {what}");
        }
    }

    /// The instance in slot `i` (modulo [`SLOTS`]), if there is one: its
    /// index, pointer and model.
    pub fn slot(&self, i: u8) -> Option<(usize, Fmi2Component, &'static Model)> {
        let i = i as usize % SLOTS;
        self.slots[i]
            .as_ref()
            .map(|s| (i, s.c, &env().models[s.model]))
    }

    /// Whether the instance in slot `i` was set to a deserialized state.
    pub fn tainted(&self, i: usize) -> bool {
        self.slots[i].as_ref().is_some_and(|s| s.tainted)
    }

    /// A state-table entry as the op asks for it: NULL, or a pointer to
    /// entry `k`.
    pub fn state_slot(&mut self, k: usize, null: bool) -> *mut Fmi2FmuState {
        if null {
            ptr::null_mut()
        } else {
            &mut self.states[k] as *mut Fmi2FmuState
        }
    }
}

impl Drop for Harness {
    fn drop(&mut self) {
        for i in 0..SLOTS {
            self.free_slot(i);
        }
    }
}

/// `p`, or NULL if `null`.
pub fn or_null<T>(null: bool, p: *const T) -> *const T {
    if null {
        ptr::null()
    } else {
        p
    }
}

/// `p`, or NULL if `null`.
pub fn or_null_mut<T>(null: bool, p: *mut T) -> *mut T {
    if null {
        ptr::null_mut()
    } else {
        p
    }
}

/// The first byte of an input: a head start, so that the fuzzer reaches the
/// stepping states at once. Bit 0: instantiate slot 0, bits 1-2: which
/// model (0 lag, 1 PVplus 360, 2 Generic, 3 PVplus 360), bit 3: initialize
/// it; bits 4-7: the same for slot 1.
pub fn preamble(h: &mut Harness, b: u8) {
    for (slot, bits) in [(0u8, b), (1u8, b >> 4)] {
        if bits & 1 == 0 {
            continue;
        }
        let model = match (bits >> 1) & 3 {
            3 => 1,
            m => m,
        };
        h.run(Op::Instantiate {
            slot,
            model,
            guid: Guid::Right,
            uri: Uri::File3,
            name: Name::Percent,
            fmu_type: FmuType::CoSimulation,
            callbacks: Callbacks::Logger,
            logging_on: false,
            visible: false,
        });
        if bits & 8 != 0 {
            h.run(Op::Setup {
                slot,
                tol_defined: false,
                tol: Real::Zero,
                start: Real::Zero,
                stop_defined: false,
                stop: Real::Zero,
            });
            h.run(Op::Enter { slot });
            h.run(Op::Exit { slot });
            let (i, c, _) = h.slot(slot).expect("instantiated");
            let st = Harness::inst(c).state;
            assert_eq!(
                st,
                State::StepComplete,
                "initialization of slot {i} with defaults failed"
            );
        }
    }
}
