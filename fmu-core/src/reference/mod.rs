//! Monolithic references of the system studies: the same models as the
//! FMUs, with every state of the circuit in one solver
//! ([`CoupledSolver`](crate::sim::coupled::CoupledSolver)), so the
//! co-simulation error of a study can be measured against a solution
//! without coupling error.
//!
//! The study's parameters and input signals are read from its description
//! file (`studies/<name>.json`), the models from `machines/`; the circuit
//! topology is the one of the study's connections, which each study
//! compares with the file (`study::check_connections`). One file per study
//! (`mmc.rs`, `c24.rs`, `regeneration.rs`); `study.rs` holds what they
//! share: the study file, the models it names, the sampled run.

mod c24;
mod mmc;
mod regeneration;
pub(crate) mod study;

#[cfg(test)]
mod damping_tests;
#[cfg(test)]
mod tests;

pub use c24::{c24_over_centre, C24Circuit, C24_RECORD};
pub use mmc::{mmc_load_steps, mmc_load_steps_with, MmcCircuit, MMC_RECORD};
pub use regeneration::{regeneration, RegenerationCircuit, REGEN_RECORD};
pub use study::{signal_at, Row};
