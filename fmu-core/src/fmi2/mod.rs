//! FMI 2.0 Co-Simulation C ABI.
//!
//! Thin layer between an importer and a [`SimModel`](crate::slave::SimModel):
//!
//! - [`functions`]: every FMI 2.0 function (common, Co-Simulation and Model
//!   Exchange) as `#[no_mangle] extern "C"`; unsupported ones log and return
//!   `fmi2Error`;
//! - [`call_sequence`]: the call-sequence state machine (one allowed state
//!   mask per function, after the FMI 2.0 tables and modelica/Reference-FMUs);
//! - [`instance`]: the instance, its life cycle, value dispatch through the
//!   registry and the FMU states it owns;
//! - [`logger`]: forwarding to the importer's printf-style logger;
//! - [`fmu_state`]: FMU state snapshots and their serialized form;
//! - [`uri`]: `fmuResourceLocation` parsing (and percent-encoding a path).
//!
//! Rules kept here: no global mutable state (every instance owns all it
//! needs, so instances run on different threads independently), no
//! thread-locals, every exported function catches panics, and memory comes
//! from Rust's allocator, never the importer's
//! (`canNotUseMemoryManagementFunctions="true"`).

pub mod call_sequence;
pub mod fmu_state;
pub mod functions;
pub mod instance;
pub mod logger;
pub mod types;
pub mod uri;

pub use functions::*;
pub use types::*;

#[cfg(test)]
mod tests;
