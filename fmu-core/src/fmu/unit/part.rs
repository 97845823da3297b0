//! A controller inside a unit FMU: any [`Component`] behind one object-safe
//! trait, with its own registry and parameter values, so the unit can hold
//! parts of different kinds in one list and integrate them in one solver.

use std::sync::Arc;

use crate::components::framework::{registry, Component, ParamValues};
use crate::description::{BuildError, Description};
use crate::registry::{Registry, Values};
use crate::sim::NEVENT;

/// Most inputs of one part inside a unit (fixed arrays on the hot path).
pub const MAX_U: usize = 8;
/// Most outputs of one part inside a unit.
pub const MAX_Y: usize = 24;

/// A component as a part of a unit FMU.
pub trait CircuitPart: Send + Sync {
    /// The part's own variables (names without the part prefix).
    fn registry(&self) -> &Registry;
    fn values(&self) -> &Values;
    fn values_mut(&mut self) -> &mut Values;
    /// Build the component from the current parameter values; the error
    /// names the parameter and the rule.
    fn rebuild(&mut self) -> Result<(), String>;
    /// Names of the inputs and outputs, in the order of `u` and `y`.
    fn input_names(&self) -> Vec<String>;
    fn output_names(&self) -> Vec<String>;
    fn calculated_names(&self) -> Vec<String>;
    /// Number of inputs and outputs (cached: used on every right-hand side).
    fn n_inputs(&self) -> usize;
    fn n_outputs(&self) -> usize;
    /// Values of the calculated parameters (after `rebuild`).
    fn calculated(&self) -> Vec<f64>;
    fn n_states(&self) -> usize;
    /// Initial state from the inputs at the start time.
    fn init(&self, u: &[f64], x: &mut [f64]);
    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]);
    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]);
    /// Typical magnitude of state `i` (absolute tolerance `rtol` times it).
    fn state_scale(&self, i: usize) -> f64;
    /// How many event functions the part uses at this state (a unit holds
    /// only parts without events).
    fn event_count(&self, u: &[f64], x: &[f64]) -> usize;
    /// Warnings about legal but unusual operation, (id < 16, message).
    fn warnings(&self, u: &[f64], x: &[f64]) -> Vec<(usize, String)>;
    fn kind(&self) -> &'static str;
    fn box_clone(&self) -> Box<dyn CircuitPart>;
}

/// A component of kind `C` with its registry and values.
#[derive(Clone)]
struct Part<C: Component> {
    registry: Arc<Registry>,
    values: Values,
    comp: Option<C>,
    nu: usize,
    ny: usize,
}

fn names(specs: Vec<crate::registry::VarSpec>) -> Vec<String> {
    specs.into_iter().map(|v| v.name).collect()
}

impl<C: Component> CircuitPart for Part<C> {
    fn registry(&self) -> &Registry {
        &self.registry
    }
    fn values(&self) -> &Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut Values {
        &mut self.values
    }
    fn rebuild(&mut self) -> Result<(), String> {
        self.comp = Some(C::build(&ParamValues::new(&self.registry, &self.values))?);
        Ok(())
    }
    fn input_names(&self) -> Vec<String> {
        names(C::inputs())
    }
    fn output_names(&self) -> Vec<String> {
        names(C::outputs())
    }
    fn calculated_names(&self) -> Vec<String> {
        names(C::calculated_params())
    }
    fn n_inputs(&self) -> usize {
        self.nu
    }
    fn n_outputs(&self) -> usize {
        self.ny
    }
    fn calculated(&self) -> Vec<f64> {
        self.comp
            .as_ref()
            .map(|c| c.calculated())
            .unwrap_or_default()
    }
    fn n_states(&self) -> usize {
        C::n_states()
    }
    fn init(&self, u: &[f64], x: &mut [f64]) {
        if let Some(c) = &self.comp {
            c.init(u, x)
        }
    }
    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        if let Some(c) = &self.comp {
            c.rhs(u, x, dx)
        }
    }
    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]) {
        if let Some(c) = &self.comp {
            c.outputs_at(u, x, y)
        }
    }
    fn state_scale(&self, i: usize) -> f64 {
        self.comp.as_ref().map_or(1.0, |c| c.state_scale(i))
    }
    fn event_count(&self, u: &[f64], x: &[f64]) -> usize {
        let mut g = [0.0; NEVENT];
        self.comp.as_ref().map_or(0, |c| c.events(u, x, &mut g))
    }
    fn warnings(&self, u: &[f64], x: &[f64]) -> Vec<(usize, String)> {
        self.comp
            .as_ref()
            .map(|c| c.warnings(u, x))
            .unwrap_or_default()
    }
    fn kind(&self) -> &'static str {
        C::KIND
    }
    fn box_clone(&self) -> Box<dyn CircuitPart> {
        Box::new(self.clone())
    }
}

impl Clone for Box<dyn CircuitPart> {
    fn clone(&self) -> Self {
        self.box_clone()
    }
}

/// A part of kind `C` from its description, built from its start values.
fn part_of<C: Component>(desc: &Description) -> Result<Box<dyn CircuitPart>, BuildError> {
    let (nu, ny) = (C::inputs().len(), C::outputs().len());
    if nu > MAX_U || ny > MAX_Y {
        return Err(BuildError::other(format!(
            "a {} has more inputs or outputs than a unit part may ({MAX_U}, {MAX_Y})",
            C::KIND
        )));
    }
    let reg = registry::<C>(desc)?;
    let values = reg.start_values();
    let mut p = Part::<C> {
        registry: Arc::new(reg),
        values,
        comp: None,
        nu,
        ny,
    };
    p.rebuild().map_err(BuildError::other)?;
    Ok(Box::new(p))
}

macro_rules! unit_kinds {
    ($($t:ty),* $(,)?) => {
        /// Component kinds a unit FMU can hold: those with time-independent
        /// outputs (controllers and the circuit elements without events).
        pub const UNIT_KINDS: &[&str] = &[$(<$t as Component>::KIND),*];

        /// The part a component description builds.
        pub fn build_part(desc: &Description) -> Result<Box<dyn CircuitPart>, BuildError> {
            $(if desc.kind == <$t as Component>::KIND {
                return part_of::<$t>(desc);
            })*
            Err(BuildError::other(format!(
                "field 'kind': a unit cannot hold a '{}'; allowed: machine (one) and {}",
                desc.kind,
                UNIT_KINDS.join(", ")
            )))
        }
    };
}

use crate::components::{angle_controller, d1fb, hp, mmc, orifice, relief_valve};

unit_kinds!(
    mmc::Mmc,
    d1fb::D1fb,
    hp::Hp,
    angle_controller::AngleController,
    orifice::Orifice,
    relief_valve::ReliefValve,
);
