//! The component framework: a controller or circuit component is a struct
//! implementing [`Component`] (its parameters, inputs, outputs, states and
//! equations); [`ComponentModel<C>`] turns it into a [`SimModel`] behind the
//! generic FMI layer: registry from the specs, start values from the
//! description file, Rosenbrock integration with the FMU's tolerance, inputs
//! held over a communication step, events, state snapshots and
//! serialization, reset, and direct feed-through of the outputs.
//!
//! A component sees only SI numbers in slices ordered as it declared them:
//! `u` the inputs (`Component::inputs`), `x` the states, `y` the outputs
//! (`Component::outputs`). It never touches the registry.

use std::any::Any;
use std::marker::PhantomData;
use std::path::Path;
use std::sync::Arc;

use crate::description::{BuildError, Description, DescriptionError, DescriptionErrors};
use crate::params::{Lookup, ParamReader, ParamSpec};
use crate::registry::{
    Causality, Provenance, Registry, Start, Store, Values, VarSpec, Variability,
};
use crate::sim::{Advance, Integrator, OdeSystem, State, NEVENT, NMAX};
use crate::slave::{Category, Logger, ModelError, Severity, SimModel, StepOutcome};
use crate::units;

/// Default relative tolerance when the importer gives none.
pub const DEFAULT_RTOL: f64 = 1e-6;

/// Internal steps allowed in one communication step (then fmi2Discard).
pub const STEP_BUDGET: u64 = 200_000;

/// Events allowed in one communication step (then fmi2Discard).
pub const EVENT_BUDGET: u32 = 10_000;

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

/// Slots of a component's variables in the value store.
#[derive(Debug, Clone)]
struct Slots {
    inputs: Vec<usize>,
    outputs: Vec<usize>,
    calculated: Vec<usize>,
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
    specs.extend(C::outputs());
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

/// The generic model behind every component FMU.
#[derive(Clone)]
pub struct ComponentModel<C: Component> {
    registry: Arc<Registry>,
    slots: Arc<Slots>,
    start: Values,
    values: Values,
    comp: Option<C>,
    x: State,
    time: f64,
    start_time: f64,
    rtol: f64,
    integrator: Integrator,
    /// Warning ids already logged (bit set).
    warned: u32,
    _kind: PhantomData<C>,
}

/// The ODE of one smooth piece, inputs held.
struct Piece<'a, C: Component> {
    c: &'a C,
    u: &'a [f64],
    atol: State,
}

impl<C: Component> OdeSystem for Piece<'_, C> {
    fn dim(&self) -> usize {
        C::n_states()
    }
    fn rhs(&self, y: &State, dy: &mut State) {
        let n = C::n_states();
        *dy = [0.0; NMAX];
        self.c.rhs(self.u, &y[..n], &mut dy[..n]);
    }
    fn events(&self, y: &State, g: &mut [f64; NEVENT]) -> usize {
        self.c.events(self.u, &y[..C::n_states()], g)
    }
    fn atol(&self) -> State {
        self.atol
    }
}

impl<C: Component> ComponentModel<C> {
    pub fn new(desc: &Description) -> Result<ComponentModel<C>, String> {
        let reg = registry::<C>(desc)?;
        let slot = |n: &str| {
            reg.slot(n)
                .ok_or_else(|| format!("internal: no variable {n}"))
        };
        let slots = Slots {
            inputs: C::inputs()
                .iter()
                .map(|v| slot(&v.name))
                .collect::<Result<_, _>>()?,
            outputs: C::outputs()
                .iter()
                .map(|v| slot(&v.name))
                .collect::<Result<_, _>>()?,
            calculated: C::calculated_params()
                .iter()
                .map(|v| slot(&v.name))
                .collect::<Result<_, _>>()?,
        };
        let values = reg.start_values();
        let mut m = ComponentModel {
            registry: Arc::new(reg),
            slots: Arc::new(slots),
            start: values.clone(),
            values,
            comp: None,
            x: [0.0; NMAX],
            time: 0.0,
            start_time: 0.0,
            rtol: DEFAULT_RTOL,
            integrator: Integrator::new(1e-3),
            warned: 0,
            _kind: PhantomData,
        };
        m.init_state().map_err(|e| e.0)?;
        Ok(m)
    }

    /// The component (after initialization).
    pub fn component(&self) -> Option<&C> {
        self.comp.as_ref()
    }

    /// The state vector.
    pub fn state(&self) -> &[f64] {
        &self.x[..C::n_states()]
    }

    /// Current input values in declaration order.
    pub fn inputs(&self) -> Vec<f64> {
        self.slots
            .inputs
            .iter()
            .map(|&s| self.values.reals[s])
            .collect()
    }

    fn build_component(&self) -> Result<C, ModelError> {
        C::build(&ParamValues {
            reg: &self.registry,
            values: &self.values,
        })
        .map_err(ModelError)
    }

    fn init_state(&mut self) -> Result<(), ModelError> {
        let c = self.build_component()?;
        let u = self.inputs();
        let mut x = [0.0; NMAX];
        c.init(&u, &mut x[..C::n_states()]);
        if x.iter().any(|v| !v.is_finite()) {
            return Err(ModelError(format!(
                "the initial state of the {} is not finite",
                C::KIND
            )));
        }
        for (slot, v) in self.slots.calculated.iter().zip(c.calculated()) {
            self.values.reals[*slot] = v;
        }
        self.x = x;
        self.time = self.start_time;
        self.integrator = Integrator::new(1e-3);
        self.comp = Some(c);
        self.write_outputs();
        Ok(())
    }

    fn write_outputs(&mut self) {
        let Some(c) = &self.comp else { return };
        let u = self.inputs();
        let mut y = vec![0.0; self.slots.outputs.len()];
        c.outputs_at(&u, &self.x[..C::n_states()], &mut y);
        for (slot, v) in self.slots.outputs.iter().zip(y) {
            self.values.reals[*slot] = v;
        }
    }

    fn atol(&self, c: &C) -> State {
        let mut a = [1.0; NMAX];
        for (i, ai) in a.iter_mut().enumerate().take(C::n_states()) {
            *ai = self.rtol * c.state_scale(i);
        }
        a
    }

    fn discard(&mut self, t: f64) -> StepOutcome {
        self.time = t;
        self.write_outputs();
        StepOutcome::Discard {
            last_successful_time: t,
        }
    }
}

impl<C: Component> SimModel for ComponentModel<C> {
    fn registry(&self) -> &Registry {
        &self.registry
    }
    fn values(&self) -> &Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut Values {
        &mut self.values
    }
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.rtol = tolerance.unwrap_or(DEFAULT_RTOL).clamp(1e-12, 1e-2);
        self.start_time = start_time;
        self.time = start_time;
    }
    fn update_initial(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        self.init_state()
    }
    fn exit_initialization(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        self.init_state()
    }
    fn parameters_changed(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        let c = self.build_component()?;
        self.comp = Some(c);
        self.write_outputs();
        Ok(())
    }
    fn update_outputs(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        self.write_outputs();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Logger) -> Result<StepOutcome, ModelError> {
        let Some(c) = self.comp.clone() else {
            return Err(ModelError(format!("the {} is not initialized", C::KIND)));
        };
        let u = self.inputs();
        let mut warned = false;
        for (id, msg) in c.warnings(&u, &self.x[..C::n_states()]) {
            warned = true;
            let bit = 1u32 << (id.min(15));
            if self.warned & bit == 0 {
                self.warned |= bit;
                log.log(
                    Severity::Warning,
                    Category::Warning,
                    &format!("t = {t:.6} s: {msg}"),
                );
            }
        }
        let t_end = t + h;
        let mut tt = t;
        let atol = self.atol(&c);
        let steps_at_start = self.integrator.steps;
        let mut events = 0u32;
        while tt < t_end && C::n_states() > 0 {
            let piece = Piece { c: &c, u: &u, atol };
            let mut y = self.x;
            let mut integ = std::mem::take(&mut self.integrator);
            integ.h_max = h.max(1e-9);
            let budget = STEP_BUDGET.saturating_sub(integ.steps - steps_at_start);
            let r = integ.advance_budget(&piece, &mut y, tt, t_end, self.rtol, budget);
            self.integrator = integ;
            match r {
                Ok((t_reached, Advance::Done)) => {
                    self.x = y;
                    tt = t_reached;
                }
                Ok((t_reached, Advance::Event(k))) => {
                    self.x = y;
                    tt = t_reached;
                    if let Some(msg) = c.on_event(k, &u, &mut self.x[..C::n_states()], tt) {
                        log.log(
                            Severity::Info,
                            Category::Events,
                            &format!("t = {tt:.6} s: {msg}"),
                        );
                    }
                    events += 1;
                    if events > EVENT_BUDGET {
                        log.log(
                            Severity::Warning,
                            Category::Events,
                            &format!("more than {EVENT_BUDGET} events in one communication step at t = {tt:.6} s; step discarded"),
                        );
                        return Ok(self.discard(tt));
                    }
                }
                Ok((t_reached, Advance::Budget)) => {
                    self.x = y;
                    log.log(
                        Severity::Warning,
                        Category::Warning,
                        &format!(
                            "the communication step of {h} s needs more than {STEP_BUDGET} internal steps; stopped at t = {t_reached:.6} s"
                        ),
                    );
                    return Ok(self.discard(t_reached));
                }
                Err(e) => {
                    log.log(Severity::Error, Category::Error, &e.0);
                    return Ok(self.discard(tt));
                }
            }
        }
        self.time = t_end;
        self.write_outputs();
        Ok(if warned {
            StepOutcome::Warning
        } else {
            StepOutcome::Ok
        })
    }

    fn reset(&mut self) {
        self.values = self.start.clone();
        self.rtol = DEFAULT_RTOL;
        self.start_time = 0.0;
        self.warned = 0;
        let _ = self.init_state();
    }

    fn snapshot(&self) -> Box<dyn SimModel> {
        Box::new(self.clone())
    }

    fn restore(&mut self, from: &dyn SimModel) -> Result<(), ModelError> {
        match from.as_any().downcast_ref::<ComponentModel<C>>() {
            Some(m) if m.registry.variables.len() == self.registry.variables.len() => {
                *self = m.clone();
                Ok(())
            }
            _ => Err(ModelError("FMU state belongs to another model".into())),
        }
    }

    fn serialize_state(&self) -> Vec<u8> {
        let mut w = crate::state_bytes::Writer::new(C::KIND);
        w.values(&self.values);
        w.f64(self.rtol);
        w.f64(self.start_time);
        w.f64(self.time);
        w.f64s(&self.x);
        w.f64(self.integrator.h);
        w.u32(self.warned);
        w.finish()
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = crate::state_bytes::Reader::new(bytes, C::KIND)?;
        let values = r.values(&self.values)?;
        self.registry
            .validate_values(&values)
            .map_err(|e| ModelError(format!("serialized FMU state rejected: {e}")))?;
        let rtol = r.f64()?;
        let start_time = r.f64()?;
        let time = r.f64()?;
        let xv = r.f64s(NMAX)?;
        let h = r.f64()?;
        let warned = r.u32()?;
        r.end()?;
        if !(rtol.is_finite()
            && rtol > 0.0
            && time.is_finite()
            && start_time.is_finite()
            && h.is_finite()
            && xv.iter().all(|v| v.is_finite()))
        {
            return Err(ModelError(
                "serialized FMU state holds non-finite numbers".into(),
            ));
        }
        let comp = C::build(&ParamValues {
            reg: &self.registry,
            values: &values,
        })
        .map_err(ModelError)?;
        self.values = values;
        self.rtol = rtol;
        self.start_time = start_time;
        self.time = time;
        self.x.copy_from_slice(&xv);
        self.integrator = Integrator::new(1e-3);
        self.integrator.h = h;
        self.warned = warned;
        self.comp = Some(comp);
        Ok(())
    }

    fn as_any(&self) -> &dyn Any {
        self
    }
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
