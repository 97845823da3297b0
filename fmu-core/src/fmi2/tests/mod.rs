//! Tests of the FMI 2.0 layer, calling the exported functions directly.
//!
//! Two models: the crate's `test_lag` (through `fmi2Instantiate`, with a
//! real `resources/model.json` in a directory whose path holds spaces,
//! non-ASCII characters and '%'), and `Probe`, defined here and placed in an
//! [`Instance`](crate::fmi2::instance::Instance) directly, which has every variable type and can be told to
//! discard, warn, fail, panic or output NaN, so that every reachable state
//! of the state machine can be entered.
//!
//! The logger: C variadic functions cannot be defined in stable Rust, so the
//! capturing logger is a 5-argument `extern "C"` fn transmuted to the
//! variadic type; see [`Fmi2CallbackLogger`](crate::fmi2::Fmi2CallbackLogger) for why that is sound here. The
//! message arrives printf-escaped; the capture undoes `%%` to compare text.
//!
//! Files: `kit.rs` (the capturing logger, the test_lag FMU on disk, the
//! instance handle `H`), `probe.rs` (the Probe model), then one file per
//! area: instantiation, call sequence, values, stepping, FMU states,
//! concurrency, logging.
#![allow(clippy::undocumented_unsafe_blocks)]

mod kit;
mod probe;

mod call_sequence;
mod concurrency;
mod fmu_states;
mod instantiation;
mod logging;
mod stepping;
mod values;
