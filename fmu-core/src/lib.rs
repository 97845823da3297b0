//! Generic simulation model of hydraulic axial piston machines, exported
//! through the FMI 2.0 Co-Simulation C ABI.
//!
//! Layers, each unaware of the one above:
//! - [`error`]: the model error type and the logger interface;
//! - [`model`]: physics (force sources, connection mechanisms, swivel inertia);
//! - [`sim`]: integrator with step control and events, the ODE piece of a
//!   machine, the monolithic coupled solver of the studies;
//! - [`fmu`]: what an FMU of each kind exposes (declarations, build from a
//!   description, the [`slave::SimModel`] adapter);
//! - [`fmi2`]: the `extern "C"` FMI functions, state machine, dispatch.
//!
//! All quantities are SI inside: rad, rad/s, Pa (absolute), m, m3/s, N.m.

pub mod components;
pub mod description;
pub mod error;
pub mod fmi2;
pub mod fmu;
#[cfg(test)]
mod initial_unknowns_tests;
pub mod model;
pub mod models;
pub mod params;
pub mod reference;
pub mod registry;
pub mod sim;
pub mod slave;
pub mod state_bytes;
pub mod suggest;
pub mod test_lag;
pub mod units;
