//! What the studies share: the study description file and the models it
//! names (machines, components with the study's parameters), the input
//! signals, and the run that steps the coupled solver and samples rows.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::components::{Component, ComponentModel};
use crate::description::Description;
use crate::fmu::machine::MachineModel;
use crate::registry::Store;
use crate::sim::coupled::{Circuit, CoupledSolver, MachineView};
use crate::slave::{NullLogger, SimModel};

/// One recorded sample: time and the values of a study's record list.
pub type Row = Vec<f64>;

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
pub(super) fn check_connections(file: &Path, have: &[String], want: &[&str]) -> Result<(), String> {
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

pub(crate) fn description_of(machines: &Path, id: &str) -> Result<(Description, PathBuf), String> {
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

/// A study description file, loaded and checked, with the folder of the
/// models it names.
pub(super) struct Study {
    pub(super) file: PathBuf,
    machines: PathBuf,
    s: StudyFile,
}

impl Study {
    /// `studies/<name>.json` under the workspace `root`, whose connections
    /// must be `want` (the ones the reference implements).
    pub(super) fn load(root: &Path, name: &str, want: &[&str]) -> Result<Study, String> {
        let file = root.join("studies").join(format!("{name}.json"));
        let text =
            std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        let s: StudyFile =
            serde_json::from_str(&text).map_err(|e| format!("{}: {e}", file.display()))?;
        check_connections(&file, &s.connections, want)?;
        Ok(Study {
            file,
            machines: root.join("machines"),
            s,
        })
    }

    /// Override or add study parameters (`inst.var`, SI; Integer variables
    /// by their number).
    pub(super) fn set(&mut self, set: &[(&str, f64)]) {
        for (n, v) in set {
            self.s.parameters.insert((*n).to_string(), *v);
        }
    }

    fn id(&self, inst: &str) -> Result<String, String> {
        self.s
            .components
            .get(inst)
            .cloned()
            .ok_or_else(|| format!("{}: no component '{inst}'", self.file.display()))
    }

    /// The machine instance `inst` with the study's parameters, not yet
    /// initialized (the caller sets the inputs its circuit drives).
    pub(super) fn machine(&self, inst: &str, rtol: f64) -> Result<MachineModel, String> {
        let (d, _) = description_of(&self.machines, &self.id(inst)?)?;
        let mut m = MachineModel::new(&d, Some(&self.machines.join("resources")))?;
        m.setup_experiment(Some(rtol), 0.0);
        apply(&mut m, inst, &self.s.parameters)?;
        Ok(m)
    }

    /// The component instance `inst` with the study's parameters and the
    /// input values `inputs` at the start, initialized; and its start state.
    pub(super) fn component<C: Component>(
        &self,
        inst: &str,
        inputs: &[(&str, f64)],
        rtol: f64,
    ) -> Result<(C, Vec<f64>), String> {
        let id = self.id(inst)?;
        let (d, _) = description_of(&self.machines, &id)?;
        let mut m = ComponentModel::<C>::new(&d)?;
        m.setup_experiment(Some(rtol), 0.0);
        apply(&mut m, inst, &self.s.parameters)?;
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

    /// A study parameter, or the start value of the variable in the
    /// instance's description.
    pub(super) fn value(&self, inst: &str, var: &str) -> Result<f64, String> {
        if let Some(v) = self.s.parameters.get(&format!("{inst}.{var}")) {
            return Ok(*v);
        }
        let (d, _) = description_of(&self.machines, &self.id(inst)?)?;
        let reg = crate::models::registry_for(&d, Some(&self.machines.join("resources")))?;
        let v = reg
            .by_name(var)
            .ok_or(format!("{inst}: no variable {var}"))?;
        Ok(reg.start_values().reals[v.slot])
    }

    /// The points of the study's input signal `input` (none if absent).
    pub(super) fn signal(&self, input: &str) -> Vec<[f64; 2]> {
        self.s
            .inputs
            .get(input)
            .map(|i| i.signal.clone())
            .unwrap_or_default()
    }

    /// Set a machine's Real inputs (before initialization).
    pub(super) fn set_inputs(
        &self,
        m: &mut MachineModel,
        set: &[(&str, f64)],
    ) -> Result<(), String> {
        for (var, v) in set {
            let slot = m
                .registry()
                .by_name(var)
                .ok_or(format!(
                    "{}: the machine has no variable {var}",
                    self.file.display()
                ))?
                .slot;
            m.values_mut().reals[slot] = *v;
        }
        Ok(())
    }
}

/// How a reference run is sampled and driven.
pub(super) struct Run<'a> {
    pub(super) dt: f64,
    pub(super) stop: f64,
    pub(super) rtol: f64,
    /// The study's input signal, set into the circuit at each step's start.
    pub(super) signal: &'a [[f64; 2]],
}

impl Run<'_> {
    /// Step `machines` and circuit `c` (states `x`) every `dt` to `stop`;
    /// `set` puts the signal's value into the circuit, `rec` samples a row
    /// at the start and after every step.
    pub(super) fn march<C: Circuit>(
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

/// A machine's Real variable `n` (NaN if it has none).
pub(super) fn get(m: &MachineModel, n: &str) -> f64 {
    m.registry()
        .by_name(n)
        .map(|v| m.values().reals[v.slot])
        .unwrap_or(f64::NAN)
}

/// What a controller reads of a machine, from its outputs (at rest).
pub(super) fn view_of(m: &MachineModel) -> MachineView {
    MachineView {
        beta: get(m, "swivel_angle"),
        dbeta: 0.0,
        p_chamber: [get(m, "chamber_A.pressure"), get(m, "chamber_B.pressure")],
    }
}
