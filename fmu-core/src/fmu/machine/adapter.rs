//! The machine behind a machine FMU: [`MachineModel`] implements
//! [`SimModel`] over a [`Machine`]: value store and I/O slots, the
//! communication step with events and the Karnopp stick band, warnings for
//! inputs outside the rated range, state snapshots and serialization.

use std::path::Path;
use std::sync::Arc;

use crate::description::Description;
use crate::fmu::machine::build::{build, read_table, ValueLookup};
use crate::fmu::machine::declarations::{
    output_names, parameter_specs, write_outputs, Choice, OutputCtx,
};
use crate::model::machine::{Inputs, LeverSlice, Machine, Tables};
use crate::model::swivel::{at_rest_mode, SwivelMode};
use crate::registry::{Registry, Values};
use crate::sim::coupled::CoupledMachineModel;
use crate::sim::machine_piece::{
    forces_at, piston_count, snap_to_stops, state_dim, Piece, IB, IP, IPHI, IPIST, IQA, IQB, IV, NP,
};
use crate::sim::{
    communication_step, relative_tolerance, Integrator, State, StepEnd, DEFAULT_RTOL, NMAX,
};
use crate::slave::{Category, Logger, ModelError, Severity, SimModel, StepOutcome};

/// Port pressure (absolute) below which a warning is logged [Pa].
pub const LOW_PRESSURE_WARNING: f64 = 0.8e5;

/// Layout of a machine's serialized state: 2 since the displacement
/// chambers of `pistons` mode (20 states; layout 1 had 10).
const STATE_LAYOUT: u32 = 2;

/// The likely mistake behind a shaft speed above the rated speed: a speed
/// in rpm where rad/s is expected.
fn rpm_hint(w: f64, w_rated: f64) -> String {
    let as_rpm = w.abs() * std::f64::consts::TAU / 60.0;
    if as_rpm <= 1.05 * w_rated {
        format!(
            " - did you pass rpm? shaft_speed is in rad/s ({:.0} rpm = {:.1} rad/s)",
            w.abs(),
            as_rpm
        )
    } else {
        String::new()
    }
}

/// The likely mistake behind a tiny port pressure: a value in bar where
/// pascals (absolute) are expected, or a master's connector still at 0.
fn bar_hint(p: f64, p_rated: f64) -> String {
    if p == 0.0 {
        " (a master that starts its connectors at 0 sends this at the start)".into()
    } else if p > 0.0 && p <= 1e3 && p * 1e5 <= 1.5 * p_rated {
        format!(
            " - did you pass bar? pressures are absolute in Pa ({p} bar = {:.3e} Pa)",
            p * 1e5
        )
    } else {
        String::new()
    }
}

/// Dynamic state of a machine instance.
#[derive(Debug, Clone)]
struct Dynamic {
    time: f64,
    /// The states (layout of `sim::machine_piece`; the first [`NMAX`]
    /// unless `pistons`).
    y: State<NP>,
    mode: SwivelMode,
    integrator: Integrator,
    /// The integrator of a piston-resolved machine.
    integrator_p: Integrator<NP>,
    /// Length of the last communication step [s] (0 before the first):
    /// the delivered volumes over it give the step-mean port flows.
    last_h: f64,
    /// The step-mean port flows (A, B) [m3/s] of the last communication
    /// step, the outputs `Q_A_step`, `Q_B_step`: kept while inputs change
    /// between steps (no direct feed-through).
    q_step: [f64; 2],
    warned_pressure: bool,
    warned_speed: bool,
    /// Low-pressure warning given for port A, port B (until it recovers).
    warned_low_pressure: [bool; 2],
    last_op_mode: i32,
    /// `table` mode's lever for the current step's inputs (a buffer
    /// reused from step to step; not state: remade at every step).
    lever: LeverSlice,
}

/// Slots the hot path uses.
#[derive(Debug, Clone)]
struct IoSlots {
    w: usize,
    pa: usize,
    pb: usize,
    pcase: usize,
    p_meas: [Option<usize>; 2],
    a_p: [Option<usize>; 2],
    a_t: [Option<usize>; 2],
    p_sup: usize,
    p_tank: usize,
    outputs: Vec<usize>,
    swivel_state: usize,
    operating_mode: usize,
    displacement_max: usize,
    stroke: usize,
    beta_start: usize,
    velocity_start: usize,
    p_start: [Option<usize>; 2],
}

impl IoSlots {
    fn new(r: &Registry, choice: &Choice) -> Result<IoSlots, String> {
        let s = |n: &str| {
            r.slot(n)
                .ok_or_else(|| format!("internal: no variable {n}"))
        };
        let o = |n: String| r.slot(&n);
        Ok(IoSlots {
            w: s("shaft_speed")?,
            pa: s("p_A")?,
            pb: s("p_B")?,
            pcase: s("p_case")?,
            p_meas: [
                o("chamber_A.p_measured".into()),
                o("chamber_B.p_measured".into()),
            ],
            a_p: [o("valve.area_PA".into()), o("valve.area_PB".into())],
            a_t: [o("valve.area_AT".into()), o("valve.area_BT".into())],
            p_sup: s("valve.p_supply")?,
            p_tank: s("valve.p_tank")?,
            outputs: output_names(choice)
                .iter()
                .map(|n| s(n))
                .collect::<Result<_, _>>()?,
            swivel_state: s("swivel_state")?,
            operating_mode: s("operating_mode")?,
            displacement_max: s("machine.displacement_max")?,
            stroke: s("setting_piston_A.stroke")?,
            beta_start: s("swivel.beta_start")?,
            velocity_start: s("swivel.velocity_start")?,
            p_start: [o("chamber_A.p_start".into()), o("chamber_B.p_start".into())],
        })
    }
}

/// The machine behind a machine FMU.
#[derive(Clone)]
pub struct MachineModel {
    registry: Arc<Registry>,
    choice: Choice,
    slots: Arc<IoSlots>,
    tables: Tables,
    /// Names of the loaded pulsation tables (pump, motor), and where to load
    /// others from when the importer names other files (Generic FMU).
    table_names: (String, String),
    resource_dir: Option<std::path::PathBuf>,
    start: Values,
    values: Values,
    /// Shared so that the per-step code can hold it without copying.
    /// Set through [`MachineModel::install`] only.
    machine: Option<Arc<Machine>>,
    /// Setting piston A's stroke [m] of `machine` (the output
    /// `setting_piston_A.stroke`): two closure solves, so computed once
    /// per assembly rather than at every communication point.
    stroke: f64,
    rtol: f64,
    start_time: f64,
    dynamic: Dynamic,
}

impl MachineModel {
    pub fn new(desc: &Description, resource_dir: Option<&Path>) -> Result<MachineModel, String> {
        let b = build(desc, resource_dir)?;
        let slots = IoSlots::new(&b.registry, &b.choice)?;
        let values = b.registry.start_values();
        let mut m = MachineModel {
            registry: Arc::new(b.registry),
            choice: b.choice,
            slots: Arc::new(slots),
            tables: b.tables,
            table_names: (String::new(), String::new()),
            resource_dir: resource_dir.map(|p| p.to_path_buf()),
            start: values.clone(),
            values,
            machine: None,
            stroke: 0.0,
            rtol: DEFAULT_RTOL,
            start_time: 0.0,
            dynamic: Dynamic {
                time: 0.0,
                y: [0.0; NP],
                mode: SwivelMode::Stuck,
                integrator: Integrator::new(1e-3),
                integrator_p: Integrator::new(1e-3),
                last_h: 0.0,
                q_step: [0.0; 2],
                warned_pressure: false,
                warned_speed: false,
                warned_low_pressure: [false; 2],
                last_op_mode: 0,
                lever: LeverSlice::default(),
            },
        };
        m.init_state().map_err(|e| e.0)?;
        Ok(m)
    }

    /// Load the pulsation tables the string parameters name, if they are not
    /// the ones loaded (the Generic FMU carries the tables of every machine).
    fn load_named_tables(&mut self) -> Result<(), ModelError> {
        let name = |n: &str| {
            self.registry
                .by_name(n)
                .map(|v| self.values.strings[v.slot].clone())
                .unwrap_or_default()
        };
        let wanted = (name("pulsation.table"), name("pulsation.table_motor"));
        if self.table_names.0.is_empty() && self.table_names.1.is_empty() {
            // first call: what build() loaded is what the start values name
            self.table_names = wanted.clone();
        }
        if wanted == self.table_names {
            return Ok(());
        }
        let dir = self
            .resource_dir
            .clone()
            .ok_or_else(|| ModelError("no resource folder to load pulsation tables from".into()))?;
        let mut errors = Vec::new();
        let pump = if wanted.0.is_empty() {
            None
        } else {
            read_table(&dir, &wanted.0, &mut errors)
        };
        let motor = if wanted.1.is_empty() {
            pump.clone()
        } else {
            read_table(&dir, &wanted.1, &mut errors)
        };
        if !errors.is_empty() {
            return Err(ModelError(format!(
                "pulsation.table / pulsation.table_motor: {}",
                errors.join("; ")
            )));
        }
        self.tables = Tables { pump, motor };
        self.table_names = wanted;
        Ok(())
    }

    /// Internal steps, rejected steps and right-hand-side evaluations of
    /// the integrator in use since initialization (benchmarks).
    pub fn integrator_counts(&self) -> (u64, u64, u64) {
        let d = &self.dynamic;
        let (a, b) = (&d.integrator, &d.integrator_p);
        (
            a.steps + b.steps,
            a.rejected + b.rejected,
            a.rhs_evals + b.rhs_evals,
        )
    }

    /// The assembled machine (after initialization).
    pub fn machine(&self) -> Option<&Machine> {
        self.machine.as_deref()
    }

    fn inputs(&self) -> Inputs {
        let r = &self.values.reals;
        let s = &self.slots;
        let opt = |k: Option<usize>| k.map(|k| r[k]).unwrap_or(0.0);
        Inputs {
            w: r[s.w],
            pa: r[s.pa],
            pb: r[s.pb],
            pcase: r[s.pcase],
            p_meas: [opt(s.p_meas[0]), opt(s.p_meas[1])],
            a_p: [opt(s.a_p[0]), opt(s.a_p[1])],
            a_t: [opt(s.a_t[0]), opt(s.a_t[1])],
            p_sup: r[s.p_sup],
            p_tank: r[s.p_tank],
        }
    }

    fn init_state(&mut self) -> Result<(), ModelError> {
        // The module choice may have been changed by the importer (fixed
        // Enumeration parameters): resolve the variables it uses.
        let choice = ValueLookup {
            reg: &self.registry,
            values: &self.values,
        }
        .module_choice()
        .map_err(ModelError)?;
        let missing: Vec<String> = parameter_specs(&choice)
            .into_iter()
            .map(|p| p.name)
            .filter(|n| self.registry.by_name(n).is_none())
            .collect();
        if !missing.is_empty() {
            return Err(ModelError(format!(
                "the module choice needs parameters this FMU does not have ({}); use an FMU built for that choice, or the Generic FMU",
                missing.join(", ")
            )));
        }
        if choice != self.choice {
            self.slots = Arc::new(IoSlots::new(&self.registry, &choice).map_err(ModelError)?);
            self.choice = choice;
        }
        self.load_named_tables()?;
        let m =
            Machine::from_values(&self.registry, &self.values, &self.tables).map_err(ModelError)?;
        let r = &self.values.reals;
        let s = &self.slots;
        let mut y = [0.0; NP];
        y[IB] = r[s.beta_start];
        y[IV] = r[s.velocity_start];
        let inp = self.inputs();
        for c in 0..m.chambers.len() {
            y[IP + c] = if m.valve_mode {
                // no void at the start: a start below the release pressure
                // starts filled at it
                m.fluid.pressure(s.p_start[c].map(|k| r[k]).unwrap_or(1e5))
            } else {
                inp.p_meas[c]
            };
        }
        let np = piston_count(&m);
        m.piston_start(&inp, 0.0, &mut y[IPIST..IPIST + np]);
        let f = forces_at(&m, &inp, &y, y[IV]);
        let mode = if y[IV] != 0.0 {
            SwivelMode::Free {
                dir: y[IV].signum(),
            }
        } else {
            at_rest_mode(
                y[IB],
                m.beta_min,
                m.beta_max,
                f.active(),
                &m.friction_at(&inp, y[IB], &f),
            )
        };
        self.dynamic.time = self.start_time;
        self.dynamic.y = y;
        self.dynamic.mode = mode;
        self.dynamic.integrator = Integrator::new(1e-3);
        self.dynamic.integrator_p = Integrator::new(1e-3);
        self.dynamic.last_h = 0.0;
        self.install(m);
        self.write_outputs_at(true);
        Ok(())
    }

    /// Make `m` the instance's machine, with what is derived from it once.
    fn install(&mut self, m: Machine) {
        self.stroke = m.stroke();
        self.machine = Some(Arc::new(m));
    }

    /// Write the outputs at the current state and inputs (the step-mean
    /// flows as they were at the end of the last step).
    pub(crate) fn write_outputs(&mut self) {
        self.write_outputs_at(false)
    }

    /// Write the outputs; at the end of a step (`step_end`) the step-mean
    /// flows too: in `pistons` mode the delivered volumes over the step,
    /// otherwise (and at the start) the instantaneous flows.
    fn write_outputs_at(&mut self, step_end: bool) {
        let Some(m) = self.machine.clone() else {
            return;
        };
        let d = &self.dynamic;
        let inp = self.inputs();
        let mut ctx = OutputCtx::new(&m, inp, d.y, d.mode, d.q_step);
        if step_end {
            ctx.q_step = if piston_count(&m) > 0 && d.last_h > 0.0 {
                [d.y[IQA] / d.last_h, d.y[IQB] / d.last_h]
            } else {
                [ctx.pr.q_a, ctx.pr.q_b]
            };
            self.dynamic.q_step = ctx.q_step;
        }
        let s = self.slots.clone();
        write_outputs(&ctx, &s.outputs, &mut self.values.reals);
        self.values.reals[s.displacement_max] = m.v_max;
        self.values.reals[s.stroke] = self.stroke;
        self.values.integers[s.swivel_state] = self.dynamic.mode.code();
        // the geometric flow of the ports at this point (every mode's
        // ports carry the steady operating point's `q_geo`)
        let hyd = ctx.pr.q_geo * (inp.pb - inp.pa);
        self.values.integers[s.operating_mode] = if hyd > 0.0 {
            1
        } else if hyd < 0.0 {
            -1
        } else {
            0
        };
    }

    fn check_inputs(&mut self, m: &Machine, log: &mut dyn Logger) -> bool {
        let inp = self.inputs();
        let mut warned = false;
        let mut warn = |flag: &mut bool, cond: bool, msg: &dyn Fn() -> String| {
            if cond {
                if !*flag {
                    log.log(Severity::Warning, Category::Warning, &msg());
                    *flag = true;
                    warned = true;
                }
            } else {
                *flag = false;
            }
        };
        let rpm = 60.0 / std::f64::consts::TAU;
        let pmax = inp.pa.max(inp.pb);
        warn(&mut self.dynamic.warned_pressure, pmax > m.p_rated, &|| {
            format!(
                "port pressure {:.1} bar is above the rated pressure {:.1} bar (machine.pressure_rated); simulating anyway",
                pmax / 1e5,
                m.p_rated / 1e5
            )
        });
        let fast = inp.w.abs() > m.w_rated;
        let slow = inp.w < m.w_min;
        warn(&mut self.dynamic.warned_speed, fast || slow, &|| {
            if fast {
                format!(
                    "shaft speed {:.0} rpm is above the rated speed {:.0} rpm (machine.speed_rated); simulating anyway{}",
                    inp.w * rpm,
                    m.w_rated * rpm,
                    rpm_hint(inp.w, m.w_rated)
                )
            } else {
                format!(
                    "shaft speed {:.0} rpm is below the rated minimum {:.0} rpm (machine.speed_min: reverse rotation is not rated for this machine); simulating anyway",
                    inp.w * rpm,
                    m.w_min * rpm
                )
            }
        });
        let flags = &mut self.dynamic.warned_low_pressure;
        for ((flag, port), p) in flags.iter_mut().zip(["A", "B"]).zip([inp.pa, inp.pb]) {
            warn(flag, p < LOW_PRESSURE_WARNING, &|| {
                format!(
                    "port {port} pressure {:.2} bar (absolute) is below {:.1} bar: the inlet may cavitate, which this model does not represent; simulating anyway (logged once until it recovers){}",
                    p / 1e5,
                    LOW_PRESSURE_WARNING / 1e5,
                    bar_hint(p, m.p_rated)
                )
            });
        }
        warned
    }

    /// Integrate the machine over the communication step `[t, t + h]`
    /// (the piston-resolved machine on its larger state, with its delivered
    /// volumes counted from zero).
    fn advance(
        &mut self,
        m: &Machine,
        inp: &Inputs,
        t: f64,
        h: f64,
        log: &mut dyn Logger,
    ) -> StepEnd {
        let (d, rtol) = (&mut self.dynamic, self.rtol);
        if piston_count(m) > 0 {
            d.y[IQA] = 0.0;
            d.y[IQB] = 0.0;
            let mut piece = Piece::<NP> {
                m,
                inp,
                mode: d.mode,
                rtol,
                lever: None,
            };
            let end =
                communication_step(&mut piece, &mut d.y, &mut d.integrator_p, t, h, rtol, log);
            d.mode = piece.mode;
            return end;
        }
        // the inputs are held over the step: table mode's lever is read
        // at their pressure difference and speed once (`LeverSlice`)
        let sliced = m.lever_slice(inp, &mut d.lever);
        let mut piece = Piece::<NMAX> {
            m,
            inp,
            mode: d.mode,
            rtol,
            lever: sliced.then_some(&d.lever),
        };
        let mut y = [0.0; NMAX];
        y.copy_from_slice(&d.y[..NMAX]);
        let end = communication_step(&mut piece, &mut y, &mut d.integrator, t, h, rtol, log);
        d.y[..NMAX].copy_from_slice(&y);
        d.mode = piece.mode;
        end
    }

    fn discard(&mut self, t: f64) -> StepOutcome {
        self.dynamic.time = t;
        self.write_outputs_at(true);
        StepOutcome::Discard {
            last_successful_time: t,
        }
    }
}

impl MachineModel {
    /// Number of the machine's own states.
    pub fn machine_dim(&self) -> usize {
        self.machine.as_ref().map_or(0, |m| state_dim(m))
    }

    /// Write the inputs a coupled circuit set, so outputs and a later
    /// stand-alone step see them.
    fn set_inputs(&mut self, inp: &Inputs) {
        let s = self.slots.clone();
        let r = &mut self.values.reals;
        r[s.w] = inp.w;
        r[s.pa] = inp.pa;
        r[s.pb] = inp.pb;
        r[s.pcase] = inp.pcase;
        for c in 0..2 {
            for (slot, v) in [
                (s.p_meas[c], inp.p_meas[c]),
                (s.a_p[c], inp.a_p[c]),
                (s.a_t[c], inp.a_t[c]),
            ] {
                if let Some(k) = slot {
                    r[k] = v;
                }
            }
        }
        r[s.p_sup] = inp.p_sup;
        r[s.p_tank] = inp.p_tank;
    }
}

impl CoupledMachineModel for MachineModel {
    fn assembled(&self) -> Option<Arc<Machine>> {
        self.machine.clone()
    }
    fn held_inputs(&self) -> Inputs {
        self.inputs()
    }
    fn motion(&self) -> (&State<NP>, SwivelMode) {
        (&self.dynamic.y, self.dynamic.mode)
    }
    fn motion_mut(&mut self) -> (&mut State<NP>, &mut SwivelMode) {
        (&mut self.dynamic.y, &mut self.dynamic.mode)
    }
    fn end_coupled_step(&mut self, inputs: &Inputs, t_end: f64) {
        self.set_inputs(inputs);
        self.dynamic.time = t_end;
        self.write_outputs_at(true);
    }
}

impl SimModel for MachineModel {
    crate::slave::sim_model_basics!();
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.rtol = relative_tolerance(tolerance);
        self.start_time = start_time;
        self.dynamic.time = start_time;
    }
    fn update_initial(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        self.init_state()
    }
    fn exit_initialization(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        self.init_state()
    }
    fn parameters_changed(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        let m =
            Machine::from_values(&self.registry, &self.values, &self.tables).map_err(ModelError)?;
        self.install(m);
        self.write_outputs();
        Ok(())
    }

    fn update_outputs(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        self.write_outputs();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Logger) -> Result<StepOutcome, ModelError> {
        let Some(m) = self.machine.clone() else {
            return Err(ModelError("machine is not initialized".into()));
        };
        let warned = self.check_inputs(&m, log);
        let inp = self.inputs();
        let t_end = t + h;
        self.dynamic.y[IPHI] = self.dynamic.y[IPHI].rem_euclid(std::f64::consts::TAU);
        let end = self.advance(&m, &inp, t, h, log);
        self.dynamic.last_h = match end {
            StepEnd::Reached => h,
            StepEnd::Discarded(t_stop) => t_stop - t,
        };
        if let StepEnd::Discarded(t_stop) = end {
            return Ok(self.discard(t_stop));
        }
        snap_to_stops(&m, &mut self.dynamic.y);
        self.dynamic.time = t_end;
        self.write_outputs_at(true);
        let op = self.values.integers[self.slots.operating_mode];
        if op != self.dynamic.last_op_mode && op != 0 {
            log.log(
                Severity::Info,
                Category::Events,
                &format!(
                    "t = {t_end:.6} s: operating as {}",
                    if op > 0 { "pump" } else { "motor" }
                ),
            );
            self.dynamic.last_op_mode = op;
        }
        Ok(StepOutcome::reached(warned))
    }

    fn reset(&mut self) {
        self.values = self.start.clone();
        self.rtol = DEFAULT_RTOL;
        self.start_time = 0.0;
        self.dynamic.warned_pressure = false;
        self.dynamic.warned_speed = false;
        self.dynamic.warned_low_pressure = [false; 2];
        self.dynamic.last_op_mode = 0;
        let _ = self.init_state();
    }

    fn serialize_state(&self) -> Vec<u8> {
        let mut w = crate::state_bytes::Writer::new("machine");
        w.u32(STATE_LAYOUT);
        w.values(&self.values);
        w.f64(self.rtol);
        w.f64(self.start_time);
        w.f64(self.dynamic.time);
        w.f64s(&self.dynamic.y);
        let (code, dir) = match self.dynamic.mode {
            SwivelMode::Free { dir } => (0, dir),
            m => (m.code(), 0.0),
        };
        w.i32(code);
        w.f64(dir);
        w.f64(self.dynamic.integrator.h);
        w.f64(self.dynamic.integrator_p.h);
        w.f64(self.dynamic.last_h);
        w.f64s(&self.dynamic.q_step);
        w.i32(self.dynamic.last_op_mode);
        w.finish()
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = crate::state_bytes::Reader::new(bytes, "machine")?;
        let layout = r.u32()?;
        if layout != STATE_LAYOUT {
            return Err(ModelError(format!(
                "serialized FMU state has machine state layout {layout}; this library reads layout {STATE_LAYOUT} (a state saved by another version)"
            )));
        }
        let values = r.checked_values(&self.registry, &self.values)?;
        let rtol = r.f64()?;
        let start_time = r.f64()?;
        let time = r.f64()?;
        let yv = r.f64s(NP)?;
        let code = r.i32()?;
        let dir = r.f64()?;
        let h = r.f64()?;
        let h_p = r.f64()?;
        let last_h = r.f64()?;
        let q_step = r.f64s(2)?;
        let op = r.i32()?;
        r.end()?;
        let mode = match code {
            0 => SwivelMode::Free {
                dir: if dir < 0.0 { -1.0 } else { 1.0 },
            },
            1 => SwivelMode::Stuck,
            2 => SwivelMode::AtMin,
            3 => SwivelMode::AtMax,
            _ => {
                return Err(ModelError(
                    "serialized FMU state has an unknown swivel mode".into(),
                ))
            }
        };
        if !(rtol.is_finite() && time.is_finite() && yv.iter().all(|v| v.is_finite())) {
            return Err(ModelError(
                "serialized FMU state holds non-finite numbers".into(),
            ));
        }
        let machine =
            Machine::from_values(&self.registry, &values, &self.tables).map_err(ModelError)?;
        self.values = values;
        self.rtol = rtol;
        self.start_time = start_time;
        self.dynamic.time = time;
        self.dynamic.y.copy_from_slice(&yv);
        self.dynamic.mode = mode;
        self.dynamic.integrator = Integrator::new(1e-3);
        self.dynamic.integrator.h = h;
        self.dynamic.integrator_p = Integrator::new(1e-3);
        self.dynamic.integrator_p.h = h_p;
        self.dynamic.last_h = last_h;
        self.dynamic.q_step = [q_step[0], q_step[1]];
        self.dynamic.last_op_mode = op;
        self.install(machine);
        Ok(())
    }
}
