//! Fuzz target: the fuzz input, read with `arbitrary`, is a sequence of FMI
//! 2.0 calls with random arguments against the exported `extern "C"`
//! functions of the fmu-core rlib, on three models: the `test_lag` model,
//! the PVplus 360 machine and the Generic machine (every module, chosen by
//! Enumeration parameters the fuzzer may set), their descriptions and
//! pulsation tables from `machines/`.
//!
//! Arguments include value references in and out of range, NaN, infinities,
//! negative and huge reals, `nvr = 0`, NULL arrays, step sizes <= 0 and up to
//! 10 s (larger ones are capped so that one input stays fast), wrong
//! communication points, calls in any order and state, FMU state get/set/
//! free/serialize, deserialization of saved, mutated, truncated and random
//! bytes, bad GUIDs and resource locations, NULL components.
//!
//! What counts as a finding (the target panics, which libFuzzer reports as a
//! crash; its panic hook also turns any panic inside fmu-core into a crash,
//! even one the FMI boundary would catch):
//! - a panic anywhere, an AddressSanitizer report, a leak at the end of an
//!   input (every instance is freed then);
//! - a status outside `fmi2OK ..= fmi2Fatal`;
//! - `fmi2Error` returned without the instance entering the error state;
//! - `fmi2DoStep` returning anything but `fmi2Error` outside `stepComplete`;
//! - a NaN or infinite output after an OK (or Warning) step, or in any
//!   `fmi2GetReal` that returned OK (except, for now, on an instance that
//!   was set to a deserialized FMU state: fmu-core does not yet validate the
//!   values inside serialized states, a known bug that
//!   `tests/robustness/fmu_driver.c statecheck` shows; set
//!   `APFMU_FUZZ_STRICT_STATES=1` to check those too);
//! - `fmi2Instantiate` failing for correct arguments;
//! - a log message with a lone `%` (the logger is printf-style), or a
//!   logger call with NULL strings or a bad status.
//!
//! The machines' resources: a temporary directory per process whose path
//! holds a space, 'ü' and '%' (so the URI is percent-encoded), with
//! `model.json` = `machines/<name>.json` and the files its `resources` list
//! names (the pulsation table) beside it. The machines folder is
//! `$APFMU_MACHINES_DIR` or, by default, the one of this checkout (baked in
//! at build time).
//!
//! Files (in `fmi_calls/`): `models.rs` (the models on disk), `sink.rs`
//! (the logger), `input.rs` (the [`Op`](input::Op)s the input decodes to),
//! `harness.rs` (the instances, [`Harness::run`](harness::Harness::run) and
//! the checks every call shares), `calls_*.rs` (the calls by group).
#![no_main]

use std::ptr;

use arbitrary::{Arbitrary, Unstructured};
use libfuzzer_sys::fuzz_target;

use axial_piston_fmu::fmi2::fmi2FreeInstance;

#[path = "fmi_calls/calls_fmu_state.rs"]
mod calls_fmu_state;
#[path = "fmi_calls/calls_life_cycle.rs"]
mod calls_life_cycle;
#[path = "fmi_calls/calls_other.rs"]
mod calls_other;
#[path = "fmi_calls/calls_values.rs"]
mod calls_values;
#[path = "fmi_calls/harness.rs"]
mod harness;
#[path = "fmi_calls/input.rs"]
mod input;
#[path = "fmi_calls/models.rs"]
mod models;
#[path = "fmi_calls/sink.rs"]
mod sink;

use harness::{preamble, Harness};
use input::Op;
use models::env;

/// Most calls per input.
const MAX_OPS: usize = 48;

fuzz_target!(|data: &[u8]| {
    env();
    let mut u = Unstructured::new(data);
    let mut h = Harness::new();
    if let Ok(b) = u.arbitrary::<u8>() {
        preamble(&mut h, b);
    }
    for _ in 0..MAX_OPS {
        if u.is_empty() {
            break;
        }
        match Op::arbitrary(&mut u) {
            Ok(op) => h.run(op),
            Err(_) => break,
        }
    }
    drop(h);
    unsafe { fmi2FreeInstance(ptr::null_mut()) };
});
