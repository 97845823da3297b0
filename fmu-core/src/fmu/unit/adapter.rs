//! [`UnitModel`]: a machine and its controllers behind one FMU. The unit's
//! value store is what the FMI layer reads and writes; before each call the
//! parameters and inputs go to the parts, after it the outputs come back.
//! A step is one call of the monolithic [`CoupledSolver`].

use std::path::Path;
use std::sync::Arc;

use crate::description::Description;
use crate::fmu::machine::MachineModel;
use crate::fmu::unit::circuit::UnitCircuit;
use crate::fmu::unit::layout::{assemble, Layout, PartId, Source};
use crate::fmu::unit::part::CircuitPart;
use crate::registry::{Registry, Store, Values};
use crate::sim::coupled::CoupledSolver;
use crate::sim::{relative_tolerance, DEFAULT_RTOL};
use crate::slave::{Category, Logger, ModelError, Severity, SimModel, StepOutcome};

/// Layout of a unit's serialized state.
const STATE_LAYOUT: u32 = 1;

/// A machine and its controllers as one FMU.
#[derive(Clone)]
pub struct UnitModel {
    registry: Arc<Registry>,
    layout: Arc<Layout>,
    start: Values,
    values: Values,
    machine: MachineModel,
    parts: Vec<Box<dyn CircuitPart>>,
    /// The components' states, in the layout's order.
    x: Vec<f64>,
    solver: CoupledSolver,
    time: f64,
    start_time: f64,
    rtol: f64,
    /// Warning ids already logged, per component (bit sets).
    warned: Vec<u32>,
}

/// Copy one value between stores.
fn copy(from: &Values, fs: usize, to: &mut Values, ts: usize, store: Store) {
    match store {
        Store::Real => to.reals[ts] = from.reals[fs],
        Store::Integer => to.integers[ts] = from.integers[fs],
        Store::Boolean => to.booleans[ts] = from.booleans[fs],
        Store::String => to.strings[ts].clone_from(&from.strings[fs]),
    }
}

impl UnitModel {
    pub fn new(desc: &Description, resource_dir: Option<&Path>) -> Result<UnitModel, String> {
        let a = assemble(desc, resource_dir).map_err(|e| e.to_string())?;
        let machine = MachineModel::new(&a.machine, resource_dir)?;
        let values = a.registry.start_values();
        let nx = a.layout.nx;
        let n = a.parts.len();
        let mut m = UnitModel {
            registry: Arc::new(a.registry),
            layout: Arc::new(a.layout),
            start: values.clone(),
            values,
            machine,
            parts: a.parts,
            x: vec![0.0; nx],
            solver: CoupledSolver::new(DEFAULT_RTOL),
            time: 0.0,
            start_time: 0.0,
            rtol: DEFAULT_RTOL,
            warned: vec![0; n],
        };
        m.init_state(&mut crate::slave::NullLogger)
            .map_err(|e| e.0)?;
        Ok(m)
    }

    /// The machine part (benchmarks, tests).
    pub fn machine_model(&self) -> &MachineModel {
        &self.machine
    }

    /// Parameters and inputs of the unit into its parts, and the machine
    /// inputs the unit's inputs set.
    fn push(&mut self) {
        for l in self.layout.links.iter().filter(|l| l.to_part) {
            let to = match l.part {
                PartId::Machine => self.machine.values_mut(),
                PartId::Comp(c) => self.parts[c].values_mut(),
            };
            copy(&self.values, l.unit_slot, to, l.part_slot, l.store);
        }
        let r = &self.values.reals;
        for &(slot, s) in &self.layout.machine_sets {
            if let Source::Unit { slot: u, plus } = s {
                self.machine.values_mut().reals[slot] = r[u] + plus.map_or(0.0, |p| r[p]);
            }
        }
    }

    /// Outputs and calculated parameters of the parts into the unit.
    fn pull(&mut self) {
        for l in self.layout.links.iter().filter(|l| !l.to_part) {
            let from = match l.part {
                PartId::Machine => self.machine.values(),
                PartId::Comp(c) => self.parts[c].values(),
            };
            copy(from, l.part_slot, &mut self.values, l.unit_slot, l.store);
        }
    }

    /// The components' outputs at the current state, with the machine's
    /// outputs as they are, into the components' values; the machine inputs
    /// they set into the machine's values.
    fn component_outputs(&mut self) {
        let mvals = self.machine.values().reals.clone();
        let circuit = UnitCircuit {
            layout: &self.layout,
            parts: &self.parts,
            unit: &self.values.reals,
        };
        let io = circuit.outputs(&self.x, &|_, slot| mvals[slot]);
        for &(_, slot, c, o) in &self.layout.machine_feeds {
            self.machine.values_mut().reals[slot] = io.y[c][o];
        }
        for (c, part) in self.parts.iter_mut().enumerate() {
            let reg = part.registry().clone();
            for (o, name) in part.output_names().iter().enumerate() {
                if let Some(s) = reg.slot(name) {
                    part.values_mut().reals[s] = io.y[c][o];
                }
            }
            for (j, name) in part.input_names().iter().enumerate() {
                if let Some(s) = reg.slot(name) {
                    part.values_mut().reals[s] = io.u[c][j];
                }
            }
        }
    }

    /// Build every part from the parameters and the start inputs: the
    /// machine first (its initial state from its own parameters), then the
    /// components in feed-through order, then the machine's outputs with
    /// the inputs the components set.
    fn init_state(&mut self, log: &mut dyn Logger) -> Result<(), ModelError> {
        self.push();
        self.machine.update_initial(log)?;
        self.rebuild_components()?;
        let mvals = self.machine.values().reals.clone();
        let mut x = vec![0.0; self.layout.nx];
        UnitCircuit {
            layout: &self.layout,
            parts: &self.parts,
            unit: &self.values.reals,
        }
        .init(&mut x, &|_, slot| mvals[slot]);
        if x.iter().any(|v| !v.is_finite()) {
            return Err(ModelError(
                "the controllers' initial state is not finite".into(),
            ));
        }
        self.x = x;
        self.time = self.start_time;
        self.solver = CoupledSolver::new(self.rtol);
        self.finish_outputs(log)
    }

    fn rebuild_components(&mut self) -> Result<(), ModelError> {
        for (c, part) in self.parts.iter_mut().enumerate() {
            part.rebuild()
                .map_err(|e| ModelError(format!("part '{}': {e}", self.layout.comp_names[c])))?;
            let reg = part.registry().clone();
            for (name, v) in part.calculated_names().iter().zip(part.calculated()) {
                if let Some(s) = reg.slot(name) {
                    part.values_mut().reals[s] = v;
                }
            }
        }
        Ok(())
    }

    /// Component outputs, the machine's outputs with the inputs they set,
    /// then everything into the unit's values.
    fn finish_outputs(&mut self, log: &mut dyn Logger) -> Result<(), ModelError> {
        self.component_outputs();
        self.machine.update_outputs(log)?;
        // the components again: they read machine outputs that the inputs
        // just set may have moved (valve flows)
        self.component_outputs();
        self.pull();
        Ok(())
    }

    /// Log each component warning once per instance; true if any is new.
    fn warnings(&mut self, log: &mut dyn Logger) -> bool {
        let mut any = false;
        for c in 0..self.parts.len() {
            let (o, n) = (self.layout.offsets[c], self.parts[c].n_states());
            let reg = self.parts[c].registry().clone();
            let u: Vec<f64> = self.parts[c]
                .input_names()
                .iter()
                .map(|nm| {
                    reg.slot(nm)
                        .map_or(0.0, |s| self.parts[c].values().reals[s])
                })
                .collect();
            for (id, msg) in self.parts[c].warnings(&u, &self.x[o..o + n]) {
                let bit = 1u32 << id.min(31);
                if self.warned[c] & bit == 0 {
                    self.warned[c] |= bit;
                    let name = &self.layout.comp_names[c];
                    log.log(
                        Severity::Warning,
                        Category::Warning,
                        &format!("{name}: {msg}"),
                    );
                    any = true;
                }
            }
        }
        any
    }
}

impl SimModel for UnitModel {
    crate::slave::sim_model_basics!();

    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.rtol = relative_tolerance(tolerance);
        self.start_time = start_time;
        self.time = start_time;
        self.machine.setup_experiment(tolerance, start_time);
    }

    fn update_initial(&mut self, log: &mut dyn Logger) -> Result<(), ModelError> {
        self.init_state(log)
    }

    fn exit_initialization(&mut self, log: &mut dyn Logger) -> Result<(), ModelError> {
        self.init_state(log)
    }

    fn parameters_changed(&mut self, log: &mut dyn Logger) -> Result<(), ModelError> {
        self.push();
        self.machine.parameters_changed(log)?;
        self.rebuild_components()?;
        self.finish_outputs(log)
    }

    fn update_outputs(&mut self, log: &mut dyn Logger) -> Result<(), ModelError> {
        self.push();
        self.finish_outputs(log)
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Logger) -> Result<StepOutcome, ModelError> {
        self.push();
        let warned = self.warnings(log);
        let circuit = UnitCircuit {
            layout: &self.layout,
            parts: &self.parts,
            unit: &self.values.reals,
        };
        self.solver.rtol = self.rtol;
        self.solver
            .step(&mut [&mut self.machine], t, h, &circuit, &mut self.x, log)?;
        self.time = t + h;
        self.finish_outputs(log)?;
        Ok(StepOutcome::reached(warned))
    }

    fn reset(&mut self) {
        self.values = self.start.clone();
        self.rtol = DEFAULT_RTOL;
        self.start_time = 0.0;
        self.warned.iter_mut().for_each(|w| *w = 0);
        self.machine.reset();
        let _ = self.init_state(&mut crate::slave::NullLogger);
    }

    fn serialize_state(&self) -> Vec<u8> {
        let mut w = crate::state_bytes::Writer::new("unit");
        w.u32(STATE_LAYOUT);
        w.values(&self.values);
        w.f64(self.rtol);
        w.f64(self.start_time);
        w.f64(self.time);
        w.f64s(&self.x);
        w.f64(self.solver.step_size());
        w.bytes(&self.machine.serialize_state());
        w.finish()
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = crate::state_bytes::Reader::new(bytes, "unit")?;
        let layout = r.u32()?;
        if layout != STATE_LAYOUT {
            return Err(ModelError(format!(
                "serialized FMU state has unit state layout {layout}; this library reads layout {STATE_LAYOUT}"
            )));
        }
        let values = r.checked_values(&self.registry, &self.values)?;
        let (rtol, start_time, time) = (r.f64()?, r.f64()?, r.f64()?);
        let x = r.f64s(self.layout.nx)?;
        let h = r.f64()?;
        let machine_bytes = r.bytes()?;
        r.end()?;
        if !(rtol.is_finite()
            && time.is_finite()
            && h.is_finite()
            && x.iter().all(|v| v.is_finite()))
        {
            return Err(ModelError(
                "serialized FMU state holds non-finite numbers".into(),
            ));
        }
        // on a copy, so a failure leaves the instance as it was
        let mut next = self.clone();
        next.machine.deserialize_state(&machine_bytes)?;
        next.values = values;
        next.push();
        next.rebuild_components()?;
        next.x = x;
        next.rtol = rtol;
        next.start_time = start_time;
        next.time = time;
        next.solver = CoupledSolver::new(rtol);
        next.solver.set_step_size(h);
        *self = next;
        Ok(())
    }
}
