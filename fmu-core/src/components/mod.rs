//! Controllers and circuit components as FMUs (MMC; volumes, orifices,
//! relief valves, accumulators, loads, prime movers; a signal source). Each kind is a struct
//! implementing [`framework::Component`]; [`framework::ComponentModel`] makes
//! it a `SimModel` behind the same FMI layer as the machines.
//!
//! Adding a kind: write the struct and its `Component` impl in its own file,
//! add the file below and one line to the `kinds!` list.

use std::path::Path;

use crate::description::{BuildError, Description};
use crate::registry::Registry;
use crate::slave::SimModel;

pub mod accumulator;
pub mod angle_controller;
pub mod d1fb;
pub mod framework;
pub mod hp;
pub mod metering;
pub mod mmc;
pub mod orifice;
pub mod prime_mover;
pub mod relief_valve;
pub mod rotary_load;
pub mod signal_source;
pub mod volume;

#[cfg(test)]
mod mmc_tests;
#[cfg(test)]
pub(crate) mod tests;

pub use framework::{Component, ComponentModel, ParamValues};

macro_rules! kinds {
    ($($t:ty),* $(,)?) => {
        /// Kinds handled here.
        pub const KINDS: &[&str] = &[$(<$t as Component>::KIND),*];

        /// The registry of a component description.
        pub fn registry(desc: &Description, _resource_dir: Option<&Path>) -> Result<Registry, BuildError> {
            $(if desc.kind == <$t as Component>::KIND {
                return framework::registry::<$t>(desc);
            })*
            Err(BuildError::other(unknown(desc)))
        }

        /// A fresh component instance.
        pub fn instantiate(
            desc: &Description,
            _resource_dir: Option<&Path>,
        ) -> Result<Box<dyn SimModel>, String> {
            $(if desc.kind == <$t as Component>::KIND {
                return Ok(Box::new(ComponentModel::<$t>::new(desc)?));
            })*
            Err(unknown(desc))
        }

        /// Documentation fragment (equations) of a component.
        pub fn documentation_html(
            desc: &Description,
            resource_dir: Option<&Path>,
        ) -> Result<String, String> {
            $(if desc.kind == <$t as Component>::KIND {
                framework::registry::<$t>(desc)?;
                return Ok(framework::documentation_html::<$t>(desc, resource_dir));
            })*
            Err(unknown(desc))
        }
    };
}

kinds!(
    volume::Volume,
    orifice::Orifice,
    mmc::Mmc,
    d1fb::D1fb,
    hp::Hp,
    angle_controller::AngleController,
    relief_valve::ReliefValve,
    accumulator::Accumulator,
    rotary_load::RotaryLoad,
    prime_mover::PrimeMover,
    signal_source::SignalSource,
);

fn unknown(desc: &Description) -> String {
    format!(
        "field 'kind': '{}' is not a component kind; allowed: {}",
        desc.kind,
        KINDS.join(", ")
    )
}
