//! Monolithic references of the system studies: the same models as the
//! FMUs, with every state of the circuit in one solver
//! ([`MachineModel::do_step_coupled`]), so the co-simulation error of a study
//! can be measured against a solution without coupling error.
//!
//! The study's parameters and input signals are read from its description
//! file (`studies/<name>.json`), the models from `machines/`; the circuit
//! topology is the one of the study's connections, which
//! [`check_connections`] compares with the file.

use std::collections::BTreeMap;
use std::path::Path;

use crate::components::angle_controller::AngleController;
use crate::components::d1fb::D1fb;
use crate::components::framework::ComponentModel;
use crate::components::mmc::Mmc;
use crate::components::orifice::Orifice;
use crate::components::volume::{Volume, PORTS};
use crate::components::Component;
use crate::description::Description;
use crate::model::machine::{Circuit, CoupledFlows, Inputs, MachineModel, MachineView};
use crate::registry::Store;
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

    fn signal(&self, input: &str) -> Vec<[f64; 2]> {
        self.inputs
            .get(input)
            .map(|i| i.signal.clone())
            .unwrap_or_default()
    }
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

    fn machine_inputs(&self, base: &Inputs, x: &[f64], m: &MachineView) -> Inputs {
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

    fn rhs(&self, x: &[f64], m: &CoupledFlows, dx: &mut [f64]) {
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
    let file = root.join("studies").join("mmc_load_steps.json");
    let text = std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
    let s: StudyFile =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", file.display()))?;
    check_connections(&file, &s.connections, MMC_CONNECTIONS)?;
    let machines = root.join("machines");
    let id = |inst: &str| {
        s.components
            .get(inst)
            .cloned()
            .ok_or_else(|| format!("{}: no component '{inst}'", file.display()))
    };
    let (pd, _) = description_of(&machines, &id("pump")?)?;
    let mut pump = MachineModel::new(&pd, Some(&machines.join("resources")))?;
    pump.setup_experiment(Some(rtol), 0.0);
    apply(&mut pump, "pump", &s.parameters)?;
    let (volume, x_vol) =
        component::<Volume>(&machines, &id("line")?, "line", &s.parameters, &[], rtol)?;
    let (orifice, _) =
        component::<Orifice>(&machines, &id("load")?, "load", &s.parameters, &[], rtol)?;
    let p0 = x_vol[0];
    let chamber0 = pump
        .registry()
        .by_name("chamber_A.p_start")
        .map(|v| pump.values().reals[v.slot])
        .unwrap_or(1e5);
    let (mmc, x_mmc) = component::<Mmc>(
        &machines,
        &id("mmc")?,
        "mmc",
        &s.parameters,
        &[("p_sys", p0), ("p_A", chamber0)],
        rtol,
    )?;
    let reg_of_mmc = |n: &str| -> Result<f64, String> {
        let (d, _) = description_of(&machines, &id("mmc")?)?;
        let m = ComponentModel::<Mmc>::new(&d)?;
        let v = m.registry().by_name(n).ok_or(format!("MMC: no {n}"))?;
        Ok(s.parameters
            .get(&format!("mmc.{n}"))
            .copied()
            .unwrap_or(m.values().reals[v.slot]))
    };
    let p_ref = reg_of_mmc("p_ref")?;
    let p_tank = reg_of_mmc("p_tank")?;
    let signal = s
        .inputs
        .get("load_area")
        .map(|i| i.signal.clone())
        .unwrap_or_default();
    let area0 = s.parameters.get("load.area").copied().unwrap_or(0.0);
    let mut circuit = MmcCircuit {
        mmc,
        volume,
        orifice,
        p_ref,
        p_tank,
        area: area0,
    };
    // the pump's inputs the circuit sets, at the start
    {
        let s_pb = pump.registry().by_name("p_B").ok_or("no p_B")?.slot;
        pump.values_mut().reals[s_pb] = p0;
    }
    pump.exit_initialization(&mut NullLogger).map_err(|e| e.0)?;
    let mut x = vec![p0, x_mmc[0], x_mmc[1]];
    let stop = stop.unwrap_or(1.05);
    let n = (stop / dt).round() as usize;
    let rec = |pump: &MachineModel, c: &MmcCircuit, x: &[f64], t: f64| -> Row {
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
    let mut rows = vec![rec(&pump, &circuit, &x, 0.0)];
    for k in 0..n {
        let t = k as f64 * dt;
        if !signal.is_empty() {
            circuit.area = signal_at(&signal, t);
        }
        pump.do_step_coupled(t, dt, &circuit, &mut x, &mut NullLogger)
            .map_err(|e| format!("monolithic step at t = {t} s: {}", e.0))?;
        rows.push(rec(&pump, &circuit, &x, t + dt));
    }
    Ok(rows)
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

    fn valve_inputs(&self, command: f64, m: &MachineView) -> [f64; 5] {
        [
            command,
            self.p_supply,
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

    fn machine_inputs(&self, base: &Inputs, x: &[f64], m: &MachineView) -> Inputs {
        let u = self.valve_inputs(self.command(x, m), m);
        let mut y = [0.0; 12];
        self.valve.outputs_at(&u, &x[0..2], &mut y);
        let mut inp = *base;
        inp.a_p = [y[0], y[2]];
        inp.a_t = [y[1], y[3]];
        inp
    }

    fn rhs(&self, x: &[f64], m: &CoupledFlows, dx: &mut [f64]) {
        let u = self.valve_inputs(self.command(x, &m.view), &m.view);
        self.valve.rhs(&u, &x[0..2], &mut dx[0..2]);
        self.ctl
            .rhs(&[self.angle_set, m.view.beta], &x[2..4], &mut dx[2..4]);
    }

    fn atol(&self, i: usize, rtol: f64) -> f64 {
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
    let beta0 = get(&c24, "swivel_angle");
    let pa0 = get(&c24, "chamber_A.pressure");
    let pb0 = get(&c24, "chamber_B.pressure");
    let p_supply = s.value(&machines, &file, "valve", "p_P")?;
    let p_tank = s.value(&machines, &file, "valve", "p_T")?;
    let signal = s.signal("angle_set");
    let set0 = if signal.is_empty() {
        beta0
    } else {
        signal_at(&signal, 0.0)
    };
    let (ctl, x_ctl) = component::<AngleController>(
        &machines,
        &s.id(&file, "ctl")?,
        "ctl",
        &s.parameters,
        &[("angle_set", set0), ("angle", beta0)],
        rtol,
    )?;
    let mut c = C24Circuit {
        valve: component::<D1fb>(
            &machines,
            &s.id(&file, "valve")?,
            "valve",
            &s.parameters,
            &[],
            rtol,
        )?
        .0,
        ctl,
        p_supply,
        p_tank,
        angle_set: set0,
    };
    // the valve starts at rest at the controller's start command
    let view = MachineView {
        beta: beta0,
        dbeta: 0.0,
        p_chamber: [pa0, pb0],
    };
    let cmd0 = c.command(&[0.0, 0.0, x_ctl[0], x_ctl[1]], &view);
    let x0 = c.valve.target(cmd0);
    let mut x = vec![x0, 0.0, x_ctl[0], x_ctl[1]];
    let stop = stop.unwrap_or(0.8);
    let n = (stop / dt).round() as usize;
    let rec = |m: &MachineModel, c: &C24Circuit, x: &[f64], t: f64| -> Row {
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
    let mut rows = vec![rec(&c24, &c, &x, 0.0)];
    for k in 0..n {
        let t = k as f64 * dt;
        if !signal.is_empty() {
            c.angle_set = signal_at(&signal, t);
        }
        c24.do_step_coupled(t, dt, &c, &mut x, &mut NullLogger)
            .map_err(|e| format!("monolithic step at t = {t} s: {}", e.0))?;
        rows.push(rec(&c24, &c, &x, t + dt));
    }
    Ok(rows)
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
        fn machine_inputs(&self, base: &Inputs, x: &[f64], _m: &MachineView) -> Inputs {
            let mut i = *base;
            i.pb = x[0];
            i
        }
        fn rhs(&self, _x: &[f64], _m: &CoupledFlows, dx: &mut [f64]) {
            dx[0] = 0.0;
        }
        fn atol(&self, _i: usize, rtol: f64) -> f64 {
            rtol * 1e5
        }
    }

    #[test]
    fn coupled_stepping_reproduces_the_stand_alone_machine() {
        // the same step response (with stick phases and stop contacts) once
        // as the FMU steps it and once through do_step_coupled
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
        let (mut a, mut b) = (mk(), mk());
        let mut x = [200e5];
        let pm = a.registry().by_name("chamber_A.p_measured").unwrap().slot;
        let sa = a.registry().by_name("swivel_angle").unwrap().slot;
        let st = a.registry().by_name("swivel_state").unwrap().slot;
        let mut max_diff: f64 = 0.0;
        for k in 0..4000 {
            let t = k as f64 * 1e-4;
            let p = if t < 0.05 {
                20e5
            } else if t < 0.2 {
                60e5
            } else {
                45e5
            };
            a.values_mut().reals[pm] = p;
            b.values_mut().reals[pm] = p;
            a.do_step(t, 1e-4, &mut NullLogger).unwrap();
            b.do_step_coupled(t, 1e-4, &HeldOutlet, &mut x, &mut NullLogger)
                .unwrap();
            max_diff = max_diff.max((a.values().reals[sa] - b.values().reals[sa]).abs());
        }
        assert!(max_diff < 1e-7, "swivel angles differ by {max_diff} rad");
        assert_eq!(a.values().integers[st], b.values().integers[st]);
        assert_eq!(x[0], 200e5);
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
