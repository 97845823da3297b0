//! Unit FMUs: a machine and its controllers as sold (a PVplus with its MMC
//! compensator, a C24 with its D1FB valve and angle controller, a V14 with
//! its HP control) in one FMU, integrated in one solver.
//!
//! A unit is a description file (`kind: "unit"`) listing its parts (each a
//! description file of its own, inlined by the packer), the internal
//! connections (the syntax of the system studies) and the unit's own
//! inputs. `layout` resolves it (registry, wiring, ModelStructure through
//! the connections, feed-through loops refused), `circuit` makes the
//! controllers the circuit of the monolithic `CoupledSolver`, `adapter`
//! is the `SimModel`.

pub mod adapter;
pub mod circuit;
pub mod docs;
pub mod inline;
pub mod layout;
pub mod part;
pub mod signals;
pub mod sizing;

#[cfg(test)]
mod tests;

pub use adapter::UnitModel;
pub use layout::assemble;

/// Folder of the unit description files, in the machines' folder.
pub const UNITS_DIR: &str = "units";
