//! The generic model behind every component FMU: [`ComponentModel<C>`]
//! turns a [`Component`] into a [`SimModel`]: registry from its
//! declarations, start values from the description file, the communication
//! step of the shared driver (inputs held, events, budgets) with the FMU's
//! tolerance, state snapshots and serialization, reset, and direct
//! feed-through of the outputs.

use std::marker::PhantomData;
use std::sync::Arc;

use crate::components::framework::{registry, Component, ParamValues};
use crate::description::Description;
use crate::registry::{Registry, Values};
use crate::sim::{
    communication_step, relative_tolerance, Integrator, OdeSystem, Piecewise, State, StepEnd,
    DEFAULT_RTOL, NEVENT, NMAX,
};
use crate::slave::{Category, Logger, ModelError, Severity, SimModel, StepOutcome};

/// Slots of a component's variables in the value store.
#[derive(Debug, Clone)]
struct Slots {
    inputs: Vec<usize>,
    outputs: Vec<usize>,
    calculated: Vec<usize>,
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

impl<C: Component> Piecewise for Piece<'_, C> {
    const EVENTS: &'static str = "events";

    fn event(&mut self, y: &mut State, k: usize, t: f64, log: &mut dyn Logger) {
        if let Some(msg) = self.c.on_event(k, self.u, &mut y[..C::n_states()], t) {
            log.log(
                Severity::Info,
                Category::Events,
                &format!("t = {t:.6} s: {msg}"),
            );
        }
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
        C::build(&ParamValues::new(&self.registry, &self.values)).map_err(ModelError)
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
        c.outputs_at_time(self.time, &u, &self.x[..C::n_states()], &mut y);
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
    crate::slave::sim_model_basics!();
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.rtol = relative_tolerance(tolerance);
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
        let mut piece = Piece {
            c: &c,
            u: &u,
            atol: self.atol(&c),
        };
        let end = communication_step(
            &mut piece,
            &mut self.x,
            &mut self.integrator,
            t,
            h,
            self.rtol,
            log,
        );
        if let StepEnd::Discarded(t_stop) = end {
            return Ok(self.discard(t_stop));
        }
        self.time = t_end;
        self.write_outputs();
        Ok(StepOutcome::reached(warned))
    }

    fn reset(&mut self) {
        self.values = self.start.clone();
        self.rtol = DEFAULT_RTOL;
        self.start_time = 0.0;
        self.warned = 0;
        let _ = self.init_state();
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
        let values = r.checked_values(&self.registry, &self.values)?;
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
        let comp = C::build(&ParamValues::new(&self.registry, &values)).map_err(ModelError)?;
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
}
