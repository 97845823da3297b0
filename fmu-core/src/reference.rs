//! Monolithic references of the system studies: the same models as the
//! FMUs, with every state of the circuit in one solver
//! ([`CoupledSolver`]), so the co-simulation error of a study
//! can be measured against a solution without coupling error.
//!
//! The study's parameters and input signals are read from its description
//! file (`studies/<name>.json`), the models from `machines/`; the circuit
//! topology is the one of the study's connections, which
//! [`check_connections`] compares with the file.

use std::collections::BTreeMap;
use std::path::Path;

use crate::components::accumulator::Accumulator;
use crate::components::angle_controller::AngleController;
use crate::components::d1fb::D1fb;
use crate::components::framework::ComponentModel;
use crate::components::mmc::Mmc;
use crate::components::orifice::Orifice;
use crate::components::prime_mover::PrimeMover;
use crate::components::rotary_load::RotaryLoad;
use crate::components::volume::{Volume, PORTS};
use crate::components::Component;
use crate::description::Description;
use crate::fmu::machine::MachineModel;
use crate::model::machine::Inputs;
use crate::registry::Store;
use crate::sim::coupled::{Circuit, CoupledFlows, CoupledSolver, MachineView};
use crate::slave::{NullLogger, SimModel};

/// One recorded sample: time and the values of [`MMC_RECORD`].
pub type Row = Vec<f64>;

/// Variables the MMC study's reference records (the study's names).
pub const MMC_RECORD: &[&str] = &[
    "line.pressure",
    "pump.swivel_angle",
    "pump.Q_B",
    "load.Q",
    "mmc.spool.position",
    "pump.chamber_A.pressure",
];

/// The connections the MMC reference implements.
const MMC_CONNECTIONS: &[&str] = &[
    "line.pressure -> pump.p_B",
    "line.pressure -> pump.valve.p_supply",
    "pump.Q_B -> line.Q_out_1",
    "load.Q -> line.Q_out_2",
    "pump.valve.Q_supply -> line.Q_out_3",
    "line.pressure -> load.p_1",
    "line.pressure -> mmc.p_sys",
    "pump.chamber_A.pressure -> mmc.p_A",
    "mmc.valve.area_PA -> pump.valve.area_PA",
    "mmc.valve.area_AT -> pump.valve.area_AT",
];

/// Variables the C24 study's reference records (the study's names).
pub const C24_RECORD: &[&str] = &[
    "c24.swivel_angle",
    "c24.Q_A",
    "c24.shaft_torque",
    "c24.chamber_A.pressure",
    "c24.chamber_B.pressure",
    "ctl.command",
];

/// The connections the C24 reference implements.
const C24_CONNECTIONS: &[&str] = &[
    "c24.swivel_angle -> ctl.angle",
    "ctl.command -> valve.command",
    "c24.chamber_A.pressure -> valve.p_A",
    "c24.chamber_B.pressure -> valve.p_B",
    "valve.valve.area_PA -> c24.valve.area_PA",
    "valve.valve.area_AT -> c24.valve.area_AT",
    "valve.valve.area_PB -> c24.valve.area_PB",
    "valve.valve.area_BT -> c24.valve.area_BT",
];

/// Study description fields the reference reads.
#[derive(Debug, serde::Deserialize)]
struct StudyFile {
    components: BTreeMap<String, String>,
    connections: Vec<String>,
    #[serde(default)]
    parameters: BTreeMap<String, f64>,
    #[serde(default)]
    inputs: BTreeMap<String, StudyInput>,
}

#[derive(Debug, serde::Deserialize)]
struct StudyInput {
    #[serde(default)]
    signal: Vec<[f64; 2]>,
}

/// The study's connections must be the ones the reference implements.
fn check_connections(file: &Path, have: &[String], want: &[&str]) -> Result<(), String> {
    let norm = |c: &str| c.split_whitespace().collect::<String>();
    let mut a: Vec<String> = have.iter().map(|c| norm(c)).collect();
    let mut b: Vec<String> = want.iter().map(|c| norm(c)).collect();
    a.sort();
    b.sort();
    if a != b {
        return Err(format!(
            "{}: the connections differ from the ones the monolithic reference implements ({})",
            file.display(),
            want.join("; ")
        ));
    }
    Ok(())
}

/// A piecewise-linear signal through (t, value) points; a repeated time is
/// a step that takes its new value at its time (as scripts/cosim.py).
pub fn signal_at(points: &[[f64; 2]], t: f64) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    if t < points[0][0] {
        return points[0][1];
    }
    for w in points.windows(2).rev() {
        let ([t0, v0], [t1, v1]) = (w[0], w[1]);
        if t0 <= t && t <= t1 {
            if t1 == t0 || t == t1 {
                return v1;
            }
            return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
        }
    }
    points[points.len() - 1][1]
}

fn description_of(machines: &Path, id: &str) -> Result<(Description, std::path::PathBuf), String> {
    let rd = std::fs::read_dir(machines).map_err(|e| format!("{}: {e}", machines.display()))?;
    for e in rd.flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "json") {
            let text = std::fs::read_to_string(&p).map_err(|e| format!("{}: {e}", p.display()))?;
            if let Ok(d) = Description::parse(&text) {
                if d.model_identifier == id {
                    return Ok((d, p));
                }
            }
        }
    }
    Err(format!(
        "no description with model identifier '{id}' in {}",
        machines.display()
    ))
}

/// Set `inst.var` values of the study on one model (parameters and input
/// start values), Real or Integer by the registry.
fn apply(
    model: &mut dyn SimModel,
    inst: &str,
    params: &BTreeMap<String, f64>,
) -> Result<(), String> {
    for (name, value) in params {
        let Some(var) = name.strip_prefix(inst).and_then(|r| r.strip_prefix('.')) else {
            continue;
        };
        let v = model
            .registry()
            .by_name(var)
            .ok_or_else(|| format!("parameter '{name}': no variable '{var}'"))?
            .clone();
        match v.var_type.store() {
            Store::Real => model.values_mut().reals[v.slot] = *value,
            Store::Integer => model.values_mut().integers[v.slot] = *value as i32,
            _ => return Err(format!("parameter '{name}': not numeric")),
        }
    }
    Ok(())
}

fn component<C: Component>(
    machines: &Path,
    id: &str,
    inst: &str,
    params: &BTreeMap<String, f64>,
    inputs: &[(&str, f64)],
    rtol: f64,
) -> Result<(C, Vec<f64>), String> {
    let (d, _) = description_of(machines, id)?;
    let mut m = ComponentModel::<C>::new(&d)?;
    m.setup_experiment(Some(rtol), 0.0);
    apply(&mut m, inst, params)?;
    for (n, x) in inputs {
        let s = m
            .registry()
            .by_name(n)
            .ok_or(format!("{id}: no input {n}"))?
            .slot;
        m.values_mut().reals[s] = *x;
    }
    m.exit_initialization(&mut NullLogger).map_err(|e| e.0)?;
    let c = m.component().ok_or("component not initialized")?.clone();
    Ok((c, m.state().to_vec()))
}

fn load_study(
    root: &Path,
    name: &str,
    want: &[&str],
) -> Result<(std::path::PathBuf, StudyFile), String> {
    let file = root.join("studies").join(format!("{name}.json"));
    let text = std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
    let s: StudyFile =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", file.display()))?;
    check_connections(&file, &s.connections, want)?;
    Ok((file, s))
}

impl StudyFile {
    fn id(&self, file: &Path, inst: &str) -> Result<String, String> {
        self.components
            .get(inst)
            .cloned()
            .ok_or_else(|| format!("{}: no component '{inst}'", file.display()))
    }

    /// The machine instance `inst` with the study's parameters, not yet
    /// initialized (the caller sets the inputs its circuit drives).
    fn machine(
        &self,
        file: &Path,
        machines: &Path,
        inst: &str,
        rtol: f64,
    ) -> Result<MachineModel, String> {
        let (d, _) = description_of(machines, &self.id(file, inst)?)?;
        let mut m = MachineModel::new(&d, Some(&machines.join("resources")))?;
        m.setup_experiment(Some(rtol), 0.0);
        apply(&mut m, inst, &self.parameters)?;
        Ok(m)
    }

    /// The component instance `inst` with the study's parameters and the
    /// input values `inputs` at the start, initialized; and its start state.
    fn component<C: Component>(
        &self,
        file: &Path,
        machines: &Path,
        inst: &str,
        inputs: &[(&str, f64)],
        rtol: f64,
    ) -> Result<(C, Vec<f64>), String> {
        component::<C>(
            machines,
            &self.id(file, inst)?,
            inst,
            &self.parameters,
            inputs,
            rtol,
        )
    }

    /// A study parameter, or the start value of the variable in the
    /// instance's description.
    fn value(&self, machines: &Path, file: &Path, inst: &str, var: &str) -> Result<f64, String> {
        if let Some(v) = self.parameters.get(&format!("{inst}.{var}")) {
            return Ok(*v);
        }
        let (d, _) = description_of(machines, &self.id(file, inst)?)?;
        let reg = crate::models::registry_for(&d, Some(&machines.join("resources")))?;
        let v = reg
            .by_name(var)
            .ok_or(format!("{inst}: no variable {var}"))?;
        Ok(reg.start_values().reals[v.slot])
    }

    /// The D1FB (`valve`) and angle controller (`ctl`) of `motor` (initialized)
    /// at supply pressure `p_supply`, and their start states: the controller
    /// from the set point and the angle at the start, the valve at rest at
    /// the controller's start command.
    fn d1fb_controls(
        &self,
        file: &Path,
        machines: &Path,
        motor: &MachineModel,
        p_supply: f64,
        signal: &[[f64; 2]],
        rtol: f64,
    ) -> Result<(C24Circuit, [f64; 4]), String> {
        let view = MachineView {
            beta: get(motor, "swivel_angle"),
            dbeta: 0.0,
            p_chamber: [
                get(motor, "chamber_A.pressure"),
                get(motor, "chamber_B.pressure"),
            ],
        };
        let set0 = if signal.is_empty() {
            view.beta
        } else {
            signal_at(signal, 0.0)
        };
        let (ctl, x_ctl) = self.component::<AngleController>(
            file,
            machines,
            "ctl",
            &[("angle_set", set0), ("angle", view.beta)],
            rtol,
        )?;
        let (valve, _) = self.component::<D1fb>(file, machines, "valve", &[], rtol)?;
        let c = C24Circuit {
            valve,
            ctl,
            p_supply,
            p_tank: self.value(machines, file, "valve", "p_T")?,
            angle_set: set0,
        };
        let cmd0 = c.command(&[0.0, 0.0, x_ctl[0], x_ctl[1]], &view);
        let x0 = [c.valve.target(cmd0), 0.0, x_ctl[0], x_ctl[1]];
        Ok((c, x0))
    }

    fn signal(&self, input: &str) -> Vec<[f64; 2]> {
        self.inputs
            .get(input)
            .map(|i| i.signal.clone())
            .unwrap_or_default()
    }
}

/// How a reference run is sampled and driven.
struct Run<'a> {
    dt: f64,
    stop: f64,
    rtol: f64,
    /// The study's input signal, set into the circuit at each step's start.
    signal: &'a [[f64; 2]],
}

impl Run<'_> {
    /// Step `machines` and circuit `c` (states `x`) every `dt` to `stop`;
    /// `set` puts the signal's value into the circuit, `rec` samples a row
    /// at the start and after every step.
    fn march<C: Circuit>(
        &self,
        machines: &mut [&mut MachineModel],
        c: &mut C,
        x: &mut [f64],
        set: impl Fn(&mut C, f64),
        rec: impl Fn(&[&mut MachineModel], &C, &[f64], f64) -> Row,
    ) -> Result<Vec<Row>, String> {
        let n = (self.stop / self.dt).round() as usize;
        let mut rows = vec![rec(machines, c, x, 0.0)];
        let mut solver = CoupledSolver::new(self.rtol);
        for k in 0..n {
            let t = k as f64 * self.dt;
            if !self.signal.is_empty() {
                set(c, signal_at(self.signal, t));
            }
            solver
                .step(machines, t, self.dt, c, x, &mut NullLogger)
                .map_err(|e| format!("monolithic step at t = {t} s: {}", e.0))?;
            rows.push(rec(machines, c, x, t + self.dt));
        }
        Ok(rows)
    }
}

/// Set a machine's Real input `var` (before initialization).
fn set_input(m: &mut MachineModel, file: &Path, var: &str, v: f64) -> Result<(), String> {
    let slot = m
        .registry()
        .by_name(var)
        .ok_or(format!(
            "{}: the machine has no variable {var}",
            file.display()
        ))?
        .slot;
    m.values_mut().reals[slot] = v;
    Ok(())
}

fn get(m: &MachineModel, n: &str) -> f64 {
    m.registry()
        .by_name(n)
        .map(|v| m.values().reals[v.slot])
        .unwrap_or(f64::NAN)
}

/// PVplus 360 + MMC + line volume + load orifice as one circuit: states
/// `[line pressure, MMC spool position, MMC spool velocity]`.
pub struct MmcCircuit {
    pub mmc: Mmc,
    pub volume: Volume,
    pub orifice: Orifice,
    pub p_ref: f64,
    pub p_tank: f64,
    /// Load orifice area, held over a call [m2].
    pub area: f64,
}

impl MmcCircuit {
    fn mmc_inputs(&self, p_line: f64, p_chamber: f64) -> [f64; 4] {
        [p_line, self.p_ref, self.p_tank, p_chamber]
    }
}

impl Circuit for MmcCircuit {
    fn dim(&self) -> usize {
        1 + Mmc::n_states()
    }

    fn machine_inputs(&self, _k: usize, base: &Inputs, x: &[f64], v: &[MachineView]) -> Inputs {
        let m = &v[0];
        let p = x[0].max(0.0);
        let mut y = [0.0; 12];
        self.mmc
            .outputs_at(&self.mmc_inputs(p, m.p_chamber[0]), &x[1..3], &mut y);
        let mut inp = *base;
        inp.pb = p;
        inp.p_sup = p;
        inp.a_p[0] = y[0];
        inp.a_t[0] = y[1];
        inp
    }

    fn rhs(&self, x: &[f64], f: &[CoupledFlows], dx: &mut [f64]) {
        let m = &f[0];
        let p = x[0].max(0.0);
        let q_load = self.orifice.flow(self.area, p, self.p_tank);
        let mut u = [0.0; 2 * PORTS];
        u[PORTS] = m.ports.q_b;
        u[PORTS + 1] = q_load;
        u[PORTS + 2] = m.q_supply;
        self.volume.rhs(&u, &x[..1], &mut dx[..1]);
        self.mmc.rhs(
            &self.mmc_inputs(p, m.view.p_chamber[0]),
            &x[1..3],
            &mut dx[1..3],
        );
    }

    fn atol(&self, i: usize, rtol: f64) -> f64 {
        rtol * if i == 0 {
            1e5
        } else {
            self.mmc.state_scale(i - 1)
        }
    }
}

/// Monolithic run of the study `mmc_load_steps`: samples of [`MMC_RECORD`]
/// every `dt` seconds up to `stop` (the study's stop time if `None`), relative
/// tolerance `rtol`. `root` is the workspace (studies/, machines/).
pub fn mmc_load_steps(
    root: &Path,
    dt: f64,
    stop: Option<f64>,
    rtol: f64,
) -> Result<Vec<Row>, String> {
    let (file, s) = load_study(root, "mmc_load_steps", MMC_CONNECTIONS)?;
    let machines = root.join("machines");
    let mut pump = s.machine(&file, &machines, "pump", rtol)?;
    let (volume, x_vol) = s.component::<Volume>(&file, &machines, "line", &[], rtol)?;
    let (orifice, _) = s.component::<Orifice>(&file, &machines, "load", &[], rtol)?;
    let p0 = x_vol[0];
    let chamber0 = get(&pump, "chamber_A.p_start");
    let (mmc, x_mmc) = s.component::<Mmc>(
        &file,
        &machines,
        "mmc",
        &[("p_sys", p0), ("p_A", chamber0)],
        rtol,
    )?;
    let signal = s.signal("load_area");
    let mut circuit = MmcCircuit {
        mmc,
        volume,
        orifice,
        p_ref: s.value(&machines, &file, "mmc", "p_ref")?,
        p_tank: s.value(&machines, &file, "mmc", "p_tank")?,
        area: s.value(&machines, &file, "load", "area")?,
    };
    // the pump's inputs the circuit sets, at the start
    set_input(&mut pump, &file, "p_B", p0)?;
    pump.exit_initialization(&mut NullLogger).map_err(|e| e.0)?;
    let mut x = vec![p0, x_mmc[0], x_mmc[1]];
    let rec = |ms: &[&mut MachineModel], c: &MmcCircuit, x: &[f64], t: f64| -> Row {
        let pump = &*ms[0];
        let g = |n: &str| {
            pump.registry()
                .by_name(n)
                .map(|v| pump.values().reals[v.slot])
                .unwrap_or(f64::NAN)
        };
        vec![
            t,
            x[0].max(0.0),
            g("swivel_angle"),
            g("Q_B"),
            c.orifice.flow(c.area, x[0].max(0.0), c.p_tank),
            x[1],
            g("chamber_A.pressure"),
        ]
    };
    let run = Run {
        dt,
        stop: stop.unwrap_or(1.05),
        rtol,
        signal: &signal,
    };
    run.march(
        &mut [&mut pump],
        &mut circuit,
        &mut x,
        |c, v| c.area = v,
        rec,
    )
}

/// C24 + D1FB + angle controller as one circuit: states `[D1FB spool
/// position, velocity, controller integral, controller measurement filter]`.
pub struct C24Circuit {
    pub valve: D1fb,
    pub ctl: AngleController,
    pub p_supply: f64,
    pub p_tank: f64,
    /// Angle set point, held over a call [rad].
    pub angle_set: f64,
}

impl C24Circuit {
    fn command(&self, x: &[f64], m: &MachineView) -> f64 {
        let mut y = [0.0; 4];
        self.ctl
            .outputs_at(&[self.angle_set, m.beta], &x[2..4], &mut y);
        y[0]
    }

    fn valve_inputs(&self, command: f64, p_supply: f64, m: &MachineView) -> [f64; 5] {
        [
            command,
            p_supply,
            self.p_tank,
            m.p_chamber[0],
            m.p_chamber[1],
        ]
    }
}

impl Circuit for C24Circuit {
    fn dim(&self) -> usize {
        D1fb::n_states() + AngleController::n_states()
    }

    fn machine_inputs(&self, _k: usize, base: &Inputs, x: &[f64], v: &[MachineView]) -> Inputs {
        let m = &v[0];
        let mut inp = *base;
        self.set_areas(&mut inp, self.p_supply, x, m);
        inp
    }

    fn rhs(&self, x: &[f64], f: &[CoupledFlows], dx: &mut [f64]) {
        let m = &f[0];
        self.spool_rhs(self.p_supply, x, &m.view, dx);
    }

    fn atol(&self, i: usize, rtol: f64) -> f64 {
        self.spool_atol(i, rtol)
    }
}

impl C24Circuit {
    /// The D1FB's edge areas into the machine's inputs, at supply pressure
    /// `p_supply` and states `x` (spool, controller).
    fn set_areas(&self, inp: &mut Inputs, p_supply: f64, x: &[f64], m: &MachineView) {
        let u = self.valve_inputs(self.command(x, m), p_supply, m);
        let mut y = [0.0; 12];
        self.valve.outputs_at(&u, &x[0..2], &mut y);
        inp.a_p = [y[0], y[2]];
        inp.a_t = [y[1], y[3]];
    }

    /// Derivatives of the spool and controller states.
    fn spool_rhs(&self, p_supply: f64, x: &[f64], m: &MachineView, dx: &mut [f64]) {
        let u = self.valve_inputs(self.command(x, m), p_supply, m);
        self.valve.rhs(&u, &x[0..2], &mut dx[0..2]);
        self.ctl
            .rhs(&[self.angle_set, m.beta], &x[2..4], &mut dx[2..4]);
    }

    fn spool_atol(&self, i: usize, rtol: f64) -> f64 {
        rtol * if i < 2 {
            self.valve.state_scale(i)
        } else {
            self.ctl.state_scale(i - 2)
        }
    }
}

/// Monolithic run of the study `c24_over_centre`: samples of
/// [`C24_RECORD`] every `dt` seconds up to `stop` (default 0.8 s).
pub fn c24_over_centre(
    root: &Path,
    dt: f64,
    stop: Option<f64>,
    rtol: f64,
) -> Result<Vec<Row>, String> {
    let (file, s) = load_study(root, "c24_over_centre", C24_CONNECTIONS)?;
    let machines = root.join("machines");
    let mut c24 = s.machine(&file, &machines, "c24", rtol)?;
    c24.exit_initialization(&mut NullLogger).map_err(|e| e.0)?;
    let p_supply = s.value(&machines, &file, "valve", "p_P")?;
    let signal = s.signal("angle_set");
    let (mut c, x0) = s.d1fb_controls(&file, &machines, &c24, p_supply, &signal, rtol)?;
    let mut x = x0.to_vec();
    let rec = |ms: &[&mut MachineModel], c: &C24Circuit, x: &[f64], t: f64| -> Row {
        let m = &*ms[0];
        let view = MachineView {
            beta: get(m, "swivel_angle"),
            dbeta: 0.0,
            p_chamber: [get(m, "chamber_A.pressure"), get(m, "chamber_B.pressure")],
        };
        vec![
            t,
            view.beta,
            get(m, "Q_A"),
            get(m, "shaft_torque"),
            view.p_chamber[0],
            view.p_chamber[1],
            c.command(x, &view),
        ]
    };
    let run = Run {
        dt,
        stop: stop.unwrap_or(0.8),
        rtol,
        signal: &signal,
    };
    run.march(&mut [&mut c24], &mut c, &mut x, |c, v| c.angle_set = v, rec)
}

/// Variables the regeneration study's reference records: the study's names
/// (as `scripts/regeneration.py` reads them), then the reference's exact
/// energy integrals (`ref.*`, integrated as states of the solver).
pub const REGEN_RECORD: &[&str] = &[
    "acc.pressure",
    "acc.energy.stored",
    "fly.speed",
    "fly.energy.stored",
    "fly.power.loss",
    "motor.swivel_angle",
    "motor.Q_A",
    "motor.Q_B",
    "motor.Q_case",
    "motor.shaft_torque",
    "motor.power.loss",
    "motor.valve.Q_supply",
    "motor.valve.Q_tank",
    "motor.chamber_A.pressure",
    "motor.chamber_B.pressure",
    "pump.Q_A",
    "pump.Q_B",
    "pump.Q_case",
    "pump.power.loss",
    "pump.valve.Q_supply",
    "pump.valve.Q_tank",
    "pump.swivel_angle",
    "pm.energy.delivered",
    "ctl.command",
    "ref.energy.machine_loss",
    "ref.energy.setting_circuits",
    "ref.energy.tank",
    "ref.energy.flywheel_loss",
];

/// The connections the regeneration reference implements.
const REGEN_CONNECTIONS: &[&str] = &[
    "pm.speed -> pump.shaft_speed",
    "pump.shaft_torque -> pm.torque_load",
    "acc.pressure -> pump.p_B",
    "acc.pressure -> pump.valve.p_supply",
    "pump.Q_B -> acc.Q_out_1",
    "pump.valve.Q_supply -> acc.Q_out_2",
    "acc.pressure -> mmc.p_sys",
    "pump.chamber_A.pressure -> mmc.p_A",
    "mmc.valve.area_PA -> pump.valve.area_PA",
    "mmc.valve.area_AT -> pump.valve.area_AT",
    "acc.pressure -> motor.p_A",
    "motor.Q_A -> acc.Q_out_3",
    "acc.pressure -> motor.valve.p_supply",
    "motor.valve.Q_supply -> acc.Q_out_4",
    "acc.pressure -> valve.p_P",
    "motor.chamber_A.pressure -> valve.p_A",
    "motor.chamber_B.pressure -> valve.p_B",
    "valve.valve.area_PA -> motor.valve.area_PA",
    "valve.valve.area_AT -> motor.valve.area_AT",
    "valve.valve.area_PB -> motor.valve.area_PB",
    "valve.valve.area_BT -> motor.valve.area_BT",
    "motor.swivel_angle -> ctl.angle",
    "ctl.command -> valve.command",
    "fly.speed -> motor.shaft_speed",
    "motor.shaft_torque -> fly.torque_load",
];

/// Circuit states of [`RegenerationCircuit`]: accumulator pressure, MMC
/// spool (2), D1FB spool (2), angle controller (2), flywheel speed, prime
/// mover (speed, energy delivered), then the energy integrals.
const RX_ACC: usize = 0;
const RX_MMC: usize = 1;
const RX_D1FB: usize = 3;
const RX_FLY: usize = 7;
const RX_PM: usize = 8;
const RX_ENERGY: usize = 10;
/// Energy integrals: machine friction and leakage, setting circuits, power
/// into the tank, flywheel bearing [J].
const N_ENERGY: usize = 4;

/// PVplus 360 + MMC (machine 0) and C24 + D1FB + angle controller
/// (machine 1) on one accumulator, with the prime mover and the flywheel.
pub struct RegenerationCircuit {
    pub mmc: Mmc,
    pub mmc_p_ref: f64,
    pub mmc_p_tank: f64,
    pub acc: Accumulator,
    /// The C24's D1FB and angle controller (its `p_supply` unused: the
    /// valve is fed from the accumulator).
    pub c24: C24Circuit,
    pub fly: RotaryLoad,
    pub pm: PrimeMover,
    pub pm_speed_set: f64,
    /// Pressure the setting circuits and the machines return to [Pa].
    pub p_tank: f64,
}

impl RegenerationCircuit {
    fn p_acc(x: &[f64]) -> f64 {
        x[RX_ACC].max(0.0)
    }

    fn mmc_inputs(&self, p: f64, p_chamber: f64) -> [f64; 4] {
        [p, self.mmc_p_ref, self.mmc_p_tank, p_chamber]
    }
}

impl Circuit for RegenerationCircuit {
    fn dim(&self) -> usize {
        RX_ENERGY + N_ENERGY
    }

    fn machine_inputs(&self, k: usize, base: &Inputs, x: &[f64], v: &[MachineView]) -> Inputs {
        let p = Self::p_acc(x);
        let mut inp = *base;
        inp.p_sup = p;
        if k == 0 {
            let mut y = [0.0; 12];
            self.mmc.outputs_at(
                &self.mmc_inputs(p, v[0].p_chamber[0]),
                &x[RX_MMC..RX_MMC + 2],
                &mut y,
            );
            inp.w = x[RX_PM];
            inp.pb = p;
            inp.a_p[0] = y[0];
            inp.a_t[0] = y[1];
        } else {
            inp.w = x[RX_FLY];
            inp.pa = p;
            self.c24
                .set_areas(&mut inp, p, &x[RX_D1FB..RX_D1FB + 4], &v[1]);
        }
        inp
    }

    fn rhs(&self, x: &[f64], f: &[CoupledFlows], dx: &mut [f64]) {
        let p = Self::p_acc(x);
        let (pump, motor) = (&f[0], &f[1]);
        let u_acc = [
            0.0,
            0.0,
            pump.ports.q_b,
            pump.q_supply,
            motor.ports.q_a,
            motor.q_supply,
        ];
        self.acc
            .rhs(&u_acc, &x[RX_ACC..RX_ACC + 1], &mut dx[RX_ACC..RX_ACC + 1]);
        self.mmc.rhs(
            &self.mmc_inputs(p, pump.view.p_chamber[0]),
            &x[RX_MMC..RX_MMC + 2],
            &mut dx[RX_MMC..RX_MMC + 2],
        );
        self.c24.spool_rhs(
            p,
            &x[RX_D1FB..RX_D1FB + 4],
            &motor.view,
            &mut dx[RX_D1FB..RX_D1FB + 4],
        );
        let u_fly = [0.0, motor.ports.torque];
        self.fly
            .rhs(&u_fly, &x[RX_FLY..RX_FLY + 1], &mut dx[RX_FLY..RX_FLY + 1]);
        self.pm.rhs(
            &[self.pm_speed_set, pump.ports.torque],
            &x[RX_PM..RX_PM + 2],
            &mut dx[RX_PM..RX_PM + 2],
        );
        // exact energy integrals, as scripts/regeneration.py books them
        let mut y_fly = [0.0; 5];
        self.fly
            .outputs_at(&u_fly, &x[RX_FLY..RX_FLY + 1], &mut y_fly);
        let pt = self.p_tank;
        let q_tank = -(pump.ports.q_a + pump.ports.q_case) - (motor.ports.q_b + motor.ports.q_case)
            + pump.q_tank
            + motor.q_tank;
        let e = &mut dx[RX_ENERGY..RX_ENERGY + N_ENERGY];
        e[0] = pump.ports.loss_total() + motor.ports.loss_total();
        e[1] = p * (pump.q_supply + motor.q_supply) - pt * (pump.q_tank + motor.q_tank);
        e[2] = pt * q_tank;
        e[3] = y_fly[2];
    }

    fn atol(&self, i: usize, rtol: f64) -> f64 {
        rtol * match i {
            RX_ACC => 1e5,
            RX_MMC | 2 => self.mmc.state_scale(i - RX_MMC),
            3..=6 => self.c24.spool_atol(i - RX_D1FB, 1.0),
            RX_FLY => self.fly.state_scale(0),
            8 | 9 => self.pm.state_scale(i - RX_PM),
            _ => 1e3,
        }
    }
}

/// Monolithic run of the study `regeneration`: samples of
/// [`REGEN_RECORD`] every `dt` seconds up to `stop` (default 5 s): both
/// machines, the accumulator, the controllers, the flywheel and the prime
/// mover in one solver, with each machine's swivel events located.
pub fn regeneration(
    root: &Path,
    dt: f64,
    stop: Option<f64>,
    rtol: f64,
) -> Result<Vec<Row>, String> {
    let (file, s) = load_study(root, "regeneration", REGEN_CONNECTIONS)?;
    let machines = root.join("machines");
    let (acc, x_acc) = s.component::<Accumulator>(&file, &machines, "acc", &[], rtol)?;
    let p0 = x_acc[0];
    let (pm, x_pm) = s.component::<PrimeMover>(&file, &machines, "pm", &[], rtol)?;
    let (fly, x_fly) = s.component::<RotaryLoad>(&file, &machines, "fly", &[], rtol)?;
    // the machines' inputs the circuit sets, at the start
    let mut pump = s.machine(&file, &machines, "pump", rtol)?;
    for (var, v) in [
        ("p_B", p0),
        ("valve.p_supply", p0),
        ("shaft_speed", x_pm[0]),
    ] {
        set_input(&mut pump, &file, var, v)?;
    }
    pump.exit_initialization(&mut NullLogger).map_err(|e| e.0)?;
    let mut motor = s.machine(&file, &machines, "motor", rtol)?;
    for (var, v) in [
        ("p_A", p0),
        ("valve.p_supply", p0),
        ("shaft_speed", x_fly[0]),
    ] {
        set_input(&mut motor, &file, var, v)?;
    }
    motor
        .exit_initialization(&mut NullLogger)
        .map_err(|e| e.0)?;
    let (mmc, x_mmc) = s.component::<Mmc>(
        &file,
        &machines,
        "mmc",
        &[("p_sys", p0), ("p_A", get(&pump, "chamber_A.pressure"))],
        rtol,
    )?;
    let signal = s.signal("angle_set");
    let (c24, x_c24) = s.d1fb_controls(&file, &machines, &motor, p0, &signal, rtol)?;
    let mut c = RegenerationCircuit {
        mmc,
        mmc_p_ref: s.value(&machines, &file, "mmc", "p_ref")?,
        mmc_p_tank: s.value(&machines, &file, "mmc", "p_tank")?,
        acc,
        c24,
        fly,
        pm,
        pm_speed_set: s.value(&machines, &file, "pm", "speed_set")?,
        p_tank: s.value(&machines, &file, "valve", "p_T")?,
    };
    let mut x = vec![0.0; c.dim()];
    x[RX_ACC] = p0;
    x[RX_MMC..RX_MMC + 2].copy_from_slice(&x_mmc[..2]);
    x[RX_D1FB..RX_D1FB + 4].copy_from_slice(&x_c24);
    x[RX_FLY] = x_fly[0];
    x[RX_PM..RX_PM + 2].copy_from_slice(&x_pm[..2]);
    let rec = |ms: &[&mut MachineModel], c: &RegenerationCircuit, x: &[f64], t: f64| -> Row {
        let (pump, motor) = (&*ms[0], &*ms[1]);
        let p = RegenerationCircuit::p_acc(x);
        let mut y_acc = [0.0; 4];
        c.acc
            .outputs_at(&[0.0; 6], &x[RX_ACC..RX_ACC + 1], &mut y_acc);
        let u_fly = [0.0, get(motor, "shaft_torque")];
        let mut y_fly = [0.0; 5];
        c.fly.outputs_at(&u_fly, &x[RX_FLY..RX_FLY + 1], &mut y_fly);
        let view = MachineView {
            beta: get(motor, "swivel_angle"),
            dbeta: 0.0,
            p_chamber: [
                get(motor, "chamber_A.pressure"),
                get(motor, "chamber_B.pressure"),
            ],
        };
        let mut row = vec![t, p, y_acc[2], x[RX_FLY], y_fly[1], y_fly[2]];
        for n in [
            "swivel_angle",
            "Q_A",
            "Q_B",
            "Q_case",
            "shaft_torque",
            "power.loss",
            "valve.Q_supply",
            "valve.Q_tank",
            "chamber_A.pressure",
            "chamber_B.pressure",
        ] {
            row.push(get(motor, n));
        }
        for n in [
            "Q_A",
            "Q_B",
            "Q_case",
            "power.loss",
            "valve.Q_supply",
            "valve.Q_tank",
            "swivel_angle",
        ] {
            row.push(get(pump, n));
        }
        row.push(x[RX_PM + 1]);
        row.push(c.c24.command(&x[RX_D1FB..RX_D1FB + 4], &view));
        row.extend_from_slice(&x[RX_ENERGY..RX_ENERGY + N_ENERGY]);
        row
    };
    let run = Run {
        dt,
        stop: stop.unwrap_or(5.0),
        rtol,
        signal: &signal,
    };
    run.march(
        &mut [&mut pump, &mut motor],
        &mut c,
        &mut x,
        |c, v| c.c24.angle_set = v,
        rec,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root() -> std::path::PathBuf {
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
    }

    #[test]
    fn signal_steps_take_their_new_value_at_their_time() {
        let s = [[0.0, 1.0], [0.35, 1.0], [0.35, 3.0], [0.7, 3.0]];
        assert_eq!(signal_at(&s, 0.349_999), 1.0);
        assert_eq!(signal_at(&s, 0.35), 3.0);
        assert_eq!(signal_at(&s, 2.0), 3.0);
        assert_eq!(signal_at(&[[0.0, 0.0], [1.0, 2.0]], 0.25), 0.5);
    }

    #[test]
    fn monolithic_mmc_study_regulates_and_conserves_volume_flow() {
        // 0.3 s at 1e-4: the line is pressurised to the MMC setting and held
        let rows = mmc_load_steps(&root(), 1e-4, Some(0.3), 1e-7).unwrap();
        let last = rows.last().unwrap();
        let p = last[1];
        assert!((p - 200e5).abs() < 2e5, "regulated at {} bar", p * 1e-5);
        // steady: the pump's delivery is the load flow plus the control oil
        // (within the MMC's small remaining motion)
        let q_pump = -last[3];
        assert!(
            (q_pump / last[4] - 1.0).abs() < 0.03,
            "{q_pump} vs {}",
            last[4]
        );
    }

    /// A circuit that only holds the outlet pressure in a state.
    struct HeldOutlet;
    impl Circuit for HeldOutlet {
        fn dim(&self) -> usize {
            1
        }
        fn machine_inputs(
            &self,
            _k: usize,
            base: &Inputs,
            x: &[f64],
            _v: &[MachineView],
        ) -> Inputs {
            let mut i = *base;
            i.pb = x[0];
            i
        }
        fn rhs(&self, _x: &[f64], _f: &[CoupledFlows], dx: &mut [f64]) {
            dx[0] = 0.0;
        }
        fn atol(&self, _i: usize, rtol: f64) -> f64 {
            rtol * 1e5
        }
    }

    #[test]
    fn coupled_stepping_reproduces_the_stand_alone_machines() {
        // the same step responses (with stick phases and stop contacts) once
        // as the FMU steps them and once through the coupled solver: one
        // machine alone, and two machines whose events fall at different
        // times in one solver (the second machine's events dispatched to it),
        // and two whose events fall at the same instant
        let machines = root().join("machines");
        let (d, _) = description_of(&machines, "PVplus_360").unwrap();
        let res = machines.join("resources");
        let mk = || {
            let mut m = MachineModel::new(&d, Some(&res)).unwrap();
            m.setup_experiment(Some(1e-9), 0.0);
            m.exit_initialization(&mut NullLogger).unwrap();
            let s = m.registry().by_name("p_B").unwrap().slot;
            m.values_mut().reals[s] = 200e5;
            m
        };
        let profile = |t: f64, shift: f64| {
            if t < 0.05 + shift {
                20e5
            } else if t < 0.2 + shift {
                60e5
            } else {
                45e5
            }
        };
        let pm = mk()
            .registry()
            .by_name("chamber_A.p_measured")
            .unwrap()
            .slot;
        let sa = mk().registry().by_name("swivel_angle").unwrap().slot;
        let st = mk().registry().by_name("swivel_state").unwrap().slot;
        for (n, shift) in [(1usize, 0.037), (2, 0.037), (2, 0.0)] {
            let mut alone: Vec<MachineModel> = (0..n).map(|_| mk()).collect();
            let mut coupled: Vec<MachineModel> = (0..n).map(|_| mk()).collect();
            let mut x = [200e5];
            let mut max_diff: f64 = 0.0;
            let mut solver = CoupledSolver::new(1e-9);
            for k in 0..4000 {
                let t = k as f64 * 1e-4;
                for i in 0..n {
                    let p = profile(t, shift * i as f64);
                    alone[i].values_mut().reals[pm] = p;
                    coupled[i].values_mut().reals[pm] = p;
                    alone[i].do_step(t, 1e-4, &mut NullLogger).unwrap();
                }
                let mut refs: Vec<&mut MachineModel> = coupled.iter_mut().collect();
                solver
                    .step(&mut refs, t, 1e-4, &HeldOutlet, &mut x, &mut NullLogger)
                    .unwrap();
                for i in 0..n {
                    let diff = alone[i].values().reals[sa] - coupled[i].values().reals[sa];
                    max_diff = max_diff.max(diff.abs());
                }
            }
            assert!(
                max_diff < 1e-7,
                "{n} machines, shift {shift} s: swivel angles differ by {max_diff} rad"
            );
            for i in 0..n {
                assert_eq!(
                    alone[i].values().integers[st],
                    coupled[i].values().integers[st]
                );
            }
            assert_eq!(x[0], 200e5);
        }
    }

    #[test]
    fn monolithic_reference_converges_with_the_tolerance() {
        let a = mmc_load_steps(&root(), 1e-3, Some(0.5), 1e-6).unwrap();
        let b = mmc_load_steps(&root(), 1e-3, Some(0.5), 1e-9).unwrap();
        let rms = |i: usize| {
            (a.iter()
                .zip(&b)
                .map(|(x, y)| (x[i] - y[i]).powi(2))
                .sum::<f64>()
                / a.len() as f64)
                .sqrt()
        };
        // swivel angle within 0.05 % of the 20 deg range, pressure 0.05 % of 200 bar
        assert!(rms(2) < 5e-4 * 20f64.to_radians(), "angle {}", rms(2));
        assert!(rms(1) < 5e-4 * 200e5, "pressure {}", rms(1));
    }

    #[test]
    fn monolithic_c24_goes_over_centre_and_settles_without_a_limit_cycle() {
        let rows = c24_over_centre(&root(), 1e-4, None, 1e-8).unwrap();
        let deg = std::f64::consts::PI / 180.0;
        let crossing = rows
            .windows(2)
            .find(|w| w[0][1] > 0.0 && w[1][1] <= 0.0)
            .map(|w| w[1][0]);
        assert!(
            matches!(crossing, Some(t) if t > 0.05 && t < 0.2),
            "{crossing:?}"
        );
        let end: Vec<f64> = rows.iter().filter(|r| r[0] > 0.7).map(|r| r[1]).collect();
        let (lo, hi) = end
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        assert!(
            hi - lo < 0.05 * deg,
            "limit cycle of {} deg",
            (hi - lo) / deg
        );
        assert!((end[end.len() - 1] + 10.0 * deg).abs() < 0.1 * deg);
        // flow into A changes sign with the angle (motor -> pump)
        assert!(rows[10][2] > 0.0 && rows[rows.len() - 1][2] < 0.0);
    }

    #[test]
    fn monolithic_regeneration_closes_its_energy_balance_and_converges() {
        let col = |n: &str| REGEN_RECORD.iter().position(|r| *r == n).unwrap() + 1;
        let a = regeneration(&root(), 1e-3, None, 1e-7).unwrap();
        let (first, last) = (&a[0], &a[a.len() - 1]);
        let d = |n: &str| last[col(n)] - first[col(n)];
        // energy in = storage changes + the exact integrals of every loss
        // output: the models' loss and storage outputs account for all of it
        let e_in = d("pm.energy.delivered");
        let residual = e_in
            - d("acc.energy.stored")
            - d("fly.energy.stored")
            - [
                "ref.energy.machine_loss",
                "ref.energy.setting_circuits",
                "ref.energy.tank",
                "ref.energy.flywheel_loss",
            ]
            .iter()
            .map(|n| d(n))
            .sum::<f64>();
        assert!(e_in > 1e5, "{e_in} J in");
        assert!(
            residual.abs() < 1e-5 * e_in,
            "residual {residual} J of {e_in} J"
        );
        // the flywheel accelerates while the C24 motors, then brakes after
        // the set point goes over centre at 2.5 s
        let speed: Vec<f64> = a.iter().map(|r| r[col("fly.speed")]).collect();
        let k_peak = (0..speed.len())
            .max_by(|&i, &j| speed[i].total_cmp(&speed[j]))
            .unwrap();
        let t_peak = a[k_peak][0];
        assert!((2.5..2.8).contains(&t_peak), "peak speed at {t_peak} s");
        assert!(speed[speed.len() - 1] < 0.5 * speed[k_peak]);
        let beta = col("motor.swivel_angle");
        let crossing = a
            .windows(2)
            .find(|w| w[0][beta] > 0.0 && w[1][beta] <= 0.0)
            .map(|w| w[1][0]);
        assert!(
            matches!(crossing, Some(t) if t > 2.5 && t < 2.7),
            "{crossing:?}"
        );
        // motoring takes oil from the accumulator, pumping returns it
        let q_a = col("motor.Q_A");
        assert!(a[2000][q_a] > 0.0 && last[q_a] < 0.0);
        let e_acc = col("acc.energy.stored");
        assert!(last[e_acc] > a[2500][e_acc] + 5e4, "energy recovered");
        // converged: a tighter tolerance changes the energy in and the peak
        // speed by less than 0.05 %
        let b = regeneration(&root(), 1e-3, None, 1e-8).unwrap();
        let rel = |x: f64, y: f64| ((x - y) / y).abs();
        let db = b[b.len() - 1][col("pm.energy.delivered")];
        assert!(rel(last[col("pm.energy.delivered")], db) < 5e-4);
        let peak_b = b.iter().map(|r| r[col("fly.speed")]).fold(0.0, f64::max);
        assert!(rel(speed[k_peak], peak_b) < 5e-4);
    }

    #[test]
    fn a_coupled_system_of_wrong_size_is_refused_with_the_reason() {
        let machines = root().join("machines");
        let (d, _) = description_of(&machines, "PVplus_360").unwrap();
        let mk = || {
            let mut m = MachineModel::new(&d, Some(&machines.join("resources"))).unwrap();
            m.exit_initialization(&mut NullLogger).unwrap();
            m
        };
        let (mut a, mut b, mut c) = (mk(), mk(), mk());
        let mut solver = CoupledSolver::new(1e-6);
        let mut step = |ms: &mut [&mut MachineModel], x: &mut [f64]| {
            solver
                .step(ms, 0.0, 1e-4, &HeldOutlet, x, &mut NullLogger)
                .unwrap_err()
                .0
        };
        let e = step(&mut [&mut a, &mut b, &mut c], &mut [1e5]);
        assert!(e.contains("3 machines given, 1 to 2"), "{e}");
        let e = step(&mut [], &mut [1e5]);
        assert!(e.contains("0 machines given"), "{e}");
        let e = step(&mut [&mut a], &mut [1e5, 1e5]);
        assert!(
            e.contains("2 circuit states given, the circuit has 1"),
            "{e}"
        );
    }

    #[test]
    fn monolithic_c24_reference_stays_on_its_branch_at_a_loose_tolerance() {
        // the over-centre swing passes through a moment with chamber A at
        // 0 bar absolute; with the RMS error norm the swing took another
        // branch at rtol 1e-6 (a bounce back to 36 deg, 40 deg off), with the
        // max norm the loose and the tight solution stay together
        let a = c24_over_centre(&root(), 1e-4, None, 1e-6).unwrap();
        let b = c24_over_centre(&root(), 1e-4, None, 1e-9).unwrap();
        let d: Vec<f64> = a.iter().zip(&b).map(|(x, y)| (x[1] - y[1]).abs()).collect();
        let max = d.iter().cloned().fold(0.0, f64::max);
        let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
        let deg = std::f64::consts::PI / 180.0;
        assert!(
            max < 2.0 * deg && rms < 0.3 * deg,
            "max {} deg, RMS {} deg",
            max / deg,
            rms / deg
        );
    }

    #[test]
    fn a_study_with_other_connections_is_refused() {
        let e = check_connections(
            Path::new("x.json"),
            &["a.b -> c.d".to_string()],
            MMC_CONNECTIONS,
        )
        .unwrap_err();
        assert!(
            e.contains("x.json") && e.contains("connections differ"),
            "{e}"
        );
    }
}
