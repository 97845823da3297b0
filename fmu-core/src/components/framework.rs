//! The component framework: a controller or circuit component is a struct
//! implementing [`Component`] (its parameters, inputs, outputs, states and
//! equations); here its registry is built from the specs and the start
//! values of the description file. [`ComponentModel<C>`]
//! (`fmu/component.rs`) turns it into a
//! [`SimModel`](crate::slave::SimModel) behind the generic FMI layer.
//!
//! A component sees only SI numbers in slices ordered as it declared them:
//! `u` the inputs (`Component::inputs`), `x` the states, `y` the outputs
//! (`Component::outputs`). It never touches the registry.

use std::path::Path;

use crate::description::{BuildError, Description, DescriptionError, DescriptionErrors};
use crate::params::{Lookup, ParamReader, ParamSpec};
use crate::registry::{
    Causality, Provenance, Registry, Start, Store, Values, VarSpec, Variability,
};
use crate::sim::{NEVENT, NMAX};
use crate::units;

pub use crate::fmu::component::ComponentModel;

/// Group of the input start values in the parameter listing.
pub const G_INPUT_START: &str = "input start values";

/// Parameter values by name (SI), for [`Component::build`].
pub struct ParamValues<'a> {
    reg: &'a Registry,
    values: &'a Values,
}

impl<'a> ParamValues<'a> {
    /// A view of the parameter values held in `values`.
    pub fn new(reg: &'a Registry, values: &'a Values) -> ParamValues<'a> {
        ParamValues { reg, values }
    }

    /// The SI value of a parameter (integer parameters as f64). A name the
    /// component did not declare gives NaN, which `build` must reject.
    pub fn get(&self, name: &str) -> f64 {
        match self.reg.by_name(name) {
            Some(v) if v.var_type.store() == Store::Real => self.values.reals[v.slot],
            Some(v) if v.var_type.store() == Store::Integer => self.values.integers[v.slot] as f64,
            _ => f64::NAN,
        }
    }
}

impl Lookup for ParamValues<'_> {
    fn get(&self, name: &str) -> f64 {
        ParamValues::get(self, name)
    }
}

/// A controller or circuit component.
///
/// Sign conventions shared by every component: pressures absolute [Pa];
/// a flow is positive *into* the component at the port it is named after;
/// `power.loss` [W] is the power the component dissipates (>= 0) and
/// `energy.stored` [J] the energy it holds, so a circuit's energy balance
/// closes: power in at the ports = sum of losses + d/dt sum of stored energy.
pub trait Component: Clone + Send + Sync + 'static {
    /// Model kind as written in the description file's `kind` field.
    const KIND: &'static str;

    /// Parameters (read from the description file, with units, ranges and
    /// defaults with provenance).
    fn params() -> Vec<ParamSpec>;

    /// Real inputs with their start values (SI). A description-file
    /// parameter entry with an input's name overrides its start value.
    fn inputs() -> Vec<VarSpec>;

    /// Real outputs; `depends` lists the inputs with direct feed-through.
    fn outputs() -> Vec<VarSpec>;

    /// The inputs [`Component::init`] reads: the initial state, and so
    /// every output in Initialization Mode, depends on them besides the
    /// parameters (each output's `InitialUnknowns` dependencies). Default:
    /// none (the initial state comes from the parameters alone).
    fn init_inputs() -> Vec<&'static str> {
        Vec::new()
    }

    /// Calculated parameters (Real, fixed), filled by [`Component::calculated`].
    fn calculated_params() -> Vec<VarSpec> {
        Vec::new()
    }

    /// Number of continuous states (<= NMAX).
    fn n_states() -> usize;

    /// HTML fragment with the equations for the FMU's documentation.
    fn equations_html() -> String;

    /// Build from parameter values; errors name the parameter and the rule.
    fn build(p: &ParamValues) -> Result<Self, String>;

    /// Values of the calculated parameters, in `calculated_params` order.
    fn calculated(&self) -> Vec<f64> {
        Vec::new()
    }

    /// Initial state from the parameters and the inputs at the start time.
    fn init(&self, u: &[f64], x: &mut [f64]);

    /// State derivatives with the inputs held.
    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]);

    /// Outputs at a state and inputs.
    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]);

    /// Outputs at time `t` [s], a state and inputs: for components whose
    /// outputs are a function of time (a signal source). Default: the
    /// time-independent [`Component::outputs_at`].
    fn outputs_at_time(&self, _t: f64, u: &[f64], x: &[f64], y: &mut [f64]) {
        self.outputs_at(u, x, y);
    }

    /// Typical magnitude of each state: the absolute tolerance is
    /// `rtol * scale`.
    fn state_scale(&self, i: usize) -> f64;

    /// Event functions (an event happens where one goes from <= 0 to > 0);
    /// returns how many are in use (<= NEVENT). Default: none.
    fn events(&self, _u: &[f64], _x: &[f64], _g: &mut [f64; NEVENT]) -> usize {
        0
    }

    /// Handle event `k` located at `t`: change the state (a reset, a mode
    /// flag held in a state with zero derivative). Returns a log line.
    fn on_event(&self, _k: usize, _u: &[f64], _x: &mut [f64], _t: f64) -> Option<String> {
        None
    }

    /// Legal but unusual operation at the start of a step: (id < 16,
    /// message) pairs. Each id is logged once per instance as a warning and
    /// makes the step return fmi2Warning.
    fn warnings(&self, _u: &[f64], _x: &[f64]) -> Vec<(usize, String)> {
        Vec::new()
    }
}

/// Input specs with the start values the description file gives.
fn input_specs<C: Component>(reader: &mut ParamReader) -> Vec<VarSpec> {
    let mut out = Vec::new();
    for mut v in C::inputs() {
        let start = match v.start {
            Some(Start::Real(x)) => x,
            _ => 0.0,
        };
        let unit = v.unit.unwrap_or("1");
        let mut spec = ParamSpec::new(&v.name, unit, G_INPUT_START, &v.description).default(
            start,
            Provenance::Assumed,
            "start value of the input",
        );
        spec.min = v.min;
        spec.max = v.max;
        let (x, pv) = reader.read(&spec);
        v.start = Some(Start::Real(x));
        if v.provenance.is_none() {
            v.provenance = pv.provenance;
            v.provenance_note = pv.provenance_note;
        }
        out.push(v);
    }
    out
}

/// The registry of a component description.
pub fn registry<C: Component>(desc: &Description) -> Result<Registry, BuildError> {
    let mut errors = Vec::new();
    if !desc.modules.is_empty() {
        errors.push(DescriptionError::Other(format!(
            "field 'modules': a {} has no module slots (found {})",
            C::KIND,
            desc.modules.keys().cloned().collect::<Vec<_>>().join(", ")
        )));
    }
    if desc.generic {
        errors.push(DescriptionError::Other(format!(
            "field 'generic': a {} cannot be generic",
            C::KIND
        )));
    }
    let mut reader = ParamReader::new(desc);
    let mut specs = Vec::new();
    for p in C::params() {
        let (_, v) = reader.read(&p);
        specs.push(v);
    }
    let inputs = input_specs::<C>(&mut reader);
    reader.check_unused();
    errors.extend(reader.into_errors());
    for mut c in C::calculated_params() {
        c.causality = Causality::CalculatedParameter;
        c.variability = Variability::Fixed;
        specs.push(c);
    }
    specs.extend(inputs);
    let init_inputs = C::init_inputs();
    specs.extend(
        C::outputs()
            .into_iter()
            .map(|o| o.initial_depends(&init_inputs)),
    );
    if !errors.is_empty() {
        return Err(DescriptionErrors(errors).into());
    }
    for v in &specs {
        if matches!(v.causality, Causality::Input | Causality::Output)
            && v.var_type.store() != Store::Real
        {
            return Err(BuildError::other(format!(
                "internal: component input/output '{}' must be Real",
                v.name
            )));
        }
        if let Some(u) = v.unit {
            if units::lookup(u).is_none() {
                return Err(BuildError::other(format!(
                    "internal: '{}' has unknown unit '{u}'",
                    v.name
                )));
            }
        }
    }
    if C::n_states() > NMAX {
        return Err(BuildError::other(format!(
            "internal: {} has {} states, at most {NMAX}",
            C::KIND,
            C::n_states()
        )));
    }
    let reg = Registry::build(specs, Vec::new())?;
    // Consistency rules that need several values.
    let values = reg.start_values();
    C::build(&ParamValues {
        reg: &reg,
        values: &values,
    })
    .map_err(|e| BuildError::other(format!("inconsistent parameters: {e}")))?;
    Ok(reg)
}

/// Documentation fragment of a component: its equations and sign convention.
pub fn documentation_html<C: Component>(_desc: &Description, _dir: Option<&Path>) -> String {
    let mut s = String::new();
    s += "<h2>Sign convention</h2><p>Pressures are absolute. A flow is positive <em>into</em> the component at the port it is named after. \
          <code>power.loss</code> is the power the component dissipates (&ge; 0), <code>energy.stored</code> the energy it holds: \
          over a circuit, the power entering at the ports equals the sum of the losses plus the rate of change of the stored energies. \
          A description-file parameter entry named like an input sets that input's start value.</p>";
    s += &C::equations_html();
    s
}
