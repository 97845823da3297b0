//! Physics layer: pure Rust, no FFI, no `unsafe`.
//!
//! Force sources (setting piston, servo spring, pumping group, pressure
//! pulsation, friction) act on the swivel inertia through connection
//! mechanisms (`mechanism/`). A machine is a choice of modules plus parameter
//! values (`machine.rs`), both read from its description file.

pub mod chamber;
pub mod displacement_chamber;
pub mod fluid;
pub mod losses;
pub mod machine;
pub mod mechanism;
pub mod modules;
pub mod piston_bank;
pub mod pulsation;
pub mod pulsation_derive;
pub mod pulsation_grid;
pub mod pumping_group;
pub mod swivel;
pub mod valve_plate;
