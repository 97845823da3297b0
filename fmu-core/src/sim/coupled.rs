//! Machines and a circuit integrated together in one solver: a monolithic
//! system, the reference against which the co-simulation studies measure
//! their coupling error (`reference/`), not used by the FMI layer.

use crate::fmu::machine::MachineModel;
use crate::model::losses::PortResult;
use crate::model::machine::{Inputs, Machine};
use crate::model::swivel::{SwivelMode, STOP_TOLERANCE};
use crate::sim::machine_piece::{pstate, Piece, IB, IPHI, IV};
use crate::sim::{Advance, Integrator, OdeSystem, State, NEVENT, NMAX, STEP_BUDGET};
use crate::slave::{Logger, ModelError};

/// State dimension of a monolithic reference: the machines' states followed
/// by the circuit's (study 3: machines of 4 and 5 states and a 14-state
/// circuit, 23 in all).
pub const NREF: usize = 24;
/// Most machines one monolithic system couples (three event functions each,
/// within `NEVENT`).
pub const MAX_COUPLED: usize = 2;

/// A circuit integrated in the same solver as one or more machines: a
/// monolithic system, the reference against which co-simulation studies
/// measure their coupling error. Its states follow the machines' in the
/// state vector.
pub trait Circuit {
    /// Number of circuit states (machine states + these <= `NREF`).
    fn dim(&self) -> usize;
    /// The inputs of machine `k` at a state: `base` holds what the circuit
    /// does not set, `x` the circuit states, `views` what a controller reads
    /// of each machine's state (swivel angle, chamber pressures).
    fn machine_inputs(&self, k: usize, base: &Inputs, x: &[f64], views: &[MachineView]) -> Inputs;
    /// Circuit state derivatives with the machines' flows at that state.
    fn rhs(&self, x: &[f64], machines: &[CoupledFlows], dx: &mut [f64]);
    /// Absolute tolerance of circuit state `i` at relative tolerance `rtol`.
    fn atol(&self, i: usize, rtol: f64) -> f64;
}

/// The machine's states a circuit's controllers read.
#[derive(Debug, Clone, Copy, Default)]
pub struct MachineView {
    /// Swivel angle [rad] and its rate [rad/s].
    pub beta: f64,
    pub dbeta: f64,
    /// Chamber pressures [Pa] (0 for a chamber the machine lacks).
    pub p_chamber: [f64; 2],
}

impl MachineView {
    fn of(y: &State, mode: SwivelMode) -> MachineView {
        MachineView {
            beta: y[IB],
            dbeta: if matches!(mode, SwivelMode::Free { .. }) {
                y[IV]
            } else {
                0.0
            },
            p_chamber: pstate(y),
        }
    }
}

/// What a circuit sees of a machine at a state.
#[derive(Debug, Clone, Copy, Default)]
pub struct CoupledFlows {
    /// The machine's state as controllers read it.
    pub view: MachineView,
    /// Port flows (into the machine) and shaft torque.
    pub ports: PortResult,
    /// Flow drawn from the control supply and returned to tank (valve mode) [m3/s].
    pub q_supply: f64,
    pub q_tank: f64,
    /// Chamber pressures [Pa].
    pub p_chamber: [f64; 2],
}

/// One machine of a coupled system: its model, the inputs the circuit does
/// not set, its mode over the piece and where its states sit.
struct CoupledMachine<'a> {
    m: &'a Machine,
    base: Inputs,
    mode: SwivelMode,
    offset: usize,
}

impl CoupledMachine<'_> {
    fn dim(&self) -> usize {
        3 + self.m.chambers.len()
    }

    /// The machine's own states, at the indices its piece uses.
    fn local(&self, y: &State<NREF>) -> State {
        let mut l = [0.0; NMAX];
        l[..self.dim()].copy_from_slice(&y[self.offset..self.offset + self.dim()]);
        l
    }
}

/// Machines and a circuit as one ODE piece (the modes held).
struct CoupledSystem<'a> {
    machines: &'a [CoupledMachine<'a>],
    circuit: &'a dyn Circuit,
    /// Index of the first circuit state.
    x0: usize,
    rtol: f64,
}

impl<'a> CoupledSystem<'a> {
    fn new(
        machines: &'a [CoupledMachine<'a>],
        circuit: &'a dyn Circuit,
        x0: usize,
        rtol: f64,
    ) -> CoupledSystem<'a> {
        CoupledSystem {
            machines,
            circuit,
            x0,
            rtol,
        }
    }

    fn circuit_states<'y>(&self, y: &'y State<NREF>) -> &'y [f64] {
        &y[self.x0..self.x0 + self.circuit.dim()]
    }

    /// Local states, views and inputs of every machine at `y`.
    fn at(&self, y: &State<NREF>) -> [(State, Inputs); MAX_COUPLED] {
        let mut views = [MachineView::default(); MAX_COUPLED];
        let mut out = [([0.0; NMAX], Inputs::default()); MAX_COUPLED];
        for (k, cm) in self.machines.iter().enumerate() {
            out[k].0 = cm.local(y);
            views[k] = MachineView::of(&out[k].0, cm.mode);
        }
        let n = self.machines.len();
        for (k, cm) in self.machines.iter().enumerate() {
            out[k].1 =
                self.circuit
                    .machine_inputs(k, &cm.base, self.circuit_states(y), &views[..n]);
        }
        out
    }

    /// Event functions of machine `k` at `y`, and how many are in use.
    fn machine_events(&self, k: usize, y: &State<NREF>) -> ([f64; NEVENT], usize) {
        let (yl, inp) = self.at(y)[k];
        let mut g = [0.0; NEVENT];
        let ne = self.piece(&self.machines[k], &inp).events(&yl, &mut g);
        (g, ne)
    }

    /// How many event functions each machine contributes (in order) to
    /// [`OdeSystem::events`].
    fn event_counts(&self, y: &State<NREF>) -> [usize; MAX_COUPLED] {
        let mut c = [0; MAX_COUPLED];
        for (k, n) in c.iter_mut().enumerate().take(self.machines.len()) {
            *n = self.machine_events(k, y).1;
        }
        c
    }

    fn piece<'b>(&self, cm: &'b CoupledMachine<'_>, inp: &'b Inputs) -> Piece<'b> {
        Piece {
            m: cm.m,
            inp,
            mode: cm.mode,
            rtol: self.rtol,
        }
    }
}

impl OdeSystem<NREF> for CoupledSystem<'_> {
    fn dim(&self) -> usize {
        self.x0 + self.circuit.dim()
    }

    /// The reference's ~20 states: with the RMS norm a setting chamber's
    /// error was diluted so much that at rtol 1e-6 the over-centre swing of
    /// the C24 took another branch (studies 2 and 3).
    fn max_error_norm(&self) -> bool {
        true
    }

    fn rhs(&self, y: &State<NREF>, dy: &mut State<NREF>) {
        let at = self.at(y);
        let mut flows = [CoupledFlows::default(); MAX_COUPLED];
        for (k, cm) in self.machines.iter().enumerate() {
            let (yl, inp) = &at[k];
            let mut dl = [0.0; NMAX];
            self.piece(cm, inp).rhs(yl, &mut dl);
            dy[cm.offset..cm.offset + cm.dim()].copy_from_slice(&dl[..cm.dim()]);
            let view = MachineView::of(yl, cm.mode);
            let f = cm.m.forces(inp, yl[IB], view.dbeta, yl[IPHI], pstate(yl));
            flows[k] = CoupledFlows {
                view,
                ports: cm.m.ports(inp, yl[IB]),
                q_supply: f.q_sup,
                q_tank: f.q_tank,
                p_chamber: f.p_ch,
            };
        }
        let nc = self.circuit.dim();
        let mut dx = [0.0; NREF];
        self.circuit.rhs(
            self.circuit_states(y),
            &flows[..self.machines.len()],
            &mut dx[..nc],
        );
        dy[self.x0..self.x0 + nc].copy_from_slice(&dx[..nc]);
    }

    fn events(&self, y: &State<NREF>, g: &mut [f64; NEVENT]) -> usize {
        let at = self.at(y);
        let mut n = 0;
        for (k, cm) in self.machines.iter().enumerate() {
            let (yl, inp) = &at[k];
            let mut gl = [0.0; NEVENT];
            let ne = self.piece(cm, inp).events(yl, &mut gl);
            g[n..n + ne].copy_from_slice(&gl[..ne]);
            n += ne;
        }
        n
    }

    fn atol(&self) -> State<NREF> {
        let mut a = [1.0; NREF];
        let inp = Inputs::default();
        for cm in self.machines {
            let al = self.piece(cm, &inp).atol();
            a[cm.offset..cm.offset + cm.dim()].copy_from_slice(&al[..cm.dim()]);
        }
        for i in 0..self.circuit.dim() {
            a[self.x0 + i] = self.circuit.atol(i, self.rtol);
        }
        a
    }
}

/// Integrates machines and a circuit together (monolithic), keeping the
/// solver's step-size memory between calls.
#[derive(Debug, Clone)]
pub struct CoupledSolver {
    integrator: Integrator<NREF>,
    /// Relative tolerance of every state.
    pub rtol: f64,
}

impl CoupledSolver {
    pub fn new(rtol: f64) -> CoupledSolver {
        CoupledSolver {
            integrator: Integrator::new(1e-3),
            rtol,
        }
    }

    /// Advance `machines` and `circuit` together from `t` to `t + h` in one
    /// solver: the circuit states `x` and the machine inputs they set change
    /// continuously within the step, with every machine's events (stops,
    /// stick and slip) located as in a stand-alone step. The inputs the
    /// circuit does not set are held. Used as the reference of the
    /// co-simulation studies, not by the FMI layer.
    pub fn step(
        &mut self,
        machines: &mut [&mut MachineModel],
        t: f64,
        h: f64,
        circuit: &dyn Circuit,
        x: &mut [f64],
        log: &mut dyn Logger,
    ) -> Result<(), ModelError> {
        let mut models = Vec::with_capacity(machines.len());
        for mm in machines.iter() {
            match mm.machine.clone() {
                Some(m) => models.push(m),
                None => return Err(ModelError("machine is not initialized".into())),
            }
        }
        let dims: Vec<usize> = models.iter().map(|m| 3 + m.chambers.len()).collect();
        let x0: usize = dims.iter().sum();
        let nc = circuit.dim();
        let n = machines.len();
        let problem = if n == 0 || n > MAX_COUPLED {
            format!("{n} machines given, 1 to {MAX_COUPLED} allowed")
        } else if x0 + nc > NREF {
            format!("{x0} machine states + {nc} circuit states, at most {NREF} together")
        } else if x.len() != nc {
            format!("{} circuit states given, the circuit has {nc}", x.len())
        } else {
            String::new()
        };
        if !problem.is_empty() {
            return Err(ModelError(format!("coupled system: {problem}")));
        }
        let offsets: Vec<usize> = dims
            .iter()
            .scan(0, |o, d| {
                let at = *o;
                *o += d;
                Some(at)
            })
            .collect();
        let bases: Vec<Inputs> = machines.iter().map(|m| m.inputs()).collect();
        let mut y = [0.0; NREF];
        for (k, mm) in machines.iter_mut().enumerate() {
            mm.dynamic.y[IPHI] = mm.dynamic.y[IPHI].rem_euclid(std::f64::consts::TAU);
            y[offsets[k]..offsets[k] + dims[k]].copy_from_slice(&mm.dynamic.y[..dims[k]]);
        }
        y[x0..x0 + nc].copy_from_slice(x);
        let parts_of = |modes: &[SwivelMode]| -> Vec<CoupledMachine<'_>> {
            (0..modes.len())
                .map(|k| CoupledMachine {
                    m: &models[k],
                    base: bases[k],
                    mode: modes[k],
                    offset: offsets[k],
                })
                .collect()
        };
        let modes_of = |machines: &[&mut MachineModel]| {
            machines.iter().map(|m| m.dynamic.mode).collect::<Vec<_>>()
        };
        let rtol = self.rtol;
        // the machines' local states and inputs at `y` with the modes as
        // they are now
        let inputs_now = |machines: &[&mut MachineModel], y: &State<NREF>| {
            CoupledSystem::new(&parts_of(&modes_of(machines)), circuit, x0, rtol).at(y)
        };
        // the machines' states (changed by their mode logic) back into `y`
        let sync = |machines: &[&mut MachineModel], y: &mut State<NREF>| {
            for (k, mm) in machines.iter().enumerate() {
                y[offsets[k]..offsets[k] + dims[k]].copy_from_slice(&mm.dynamic.y[..dims[k]]);
            }
        };
        // a held swivel may be released by the inputs at the start
        for k in 0..machines.len() {
            let inp = inputs_now(machines, &y)[k].1;
            machines[k].settle_mode(&models[k], &inp, log, t);
        }
        let t_end = t + h;
        let mut tt = t;
        let mut events = 0u32;
        while tt < t_end {
            let modes = modes_of(machines);
            let parts = parts_of(&modes);
            let sys = CoupledSystem::new(&parts, circuit, x0, rtol);
            self.integrator.h_max = h.max(1e-9);
            let (t_reached, adv) = self
                .integrator
                .advance_budget(&sys, &mut y, tt, t_end, self.rtol, STEP_BUDGET)
                .map_err(|e| ModelError(e.0))?;
            tt = t_reached;
            // which machine the located event belongs to, by the counts the
            // piece's event functions had
            let counts = sys.event_counts(&y);
            // each machine's mode logic works on its own states
            for (k, mm) in machines.iter_mut().enumerate() {
                mm.dynamic.y[..dims[k]].copy_from_slice(&y[offsets[k]..offsets[k] + dims[k]]);
            }
            match adv {
                Advance::Done => {
                    for k in 0..machines.len() {
                        let inp = inputs_now(machines, &y)[k].1;
                        machines[k].stick_band(&models[k], &inp, tt, log);
                        sync(machines, &mut y);
                    }
                }
                Advance::Event(e) => {
                    let mut first_event = 0;
                    let mut handled = machines.len();
                    for (k, ne) in counts.iter().enumerate().take(machines.len()) {
                        if e < first_event + ne {
                            let inp = inputs_now(machines, &y)[k].1;
                            machines[k].handle_event(&models[k], &inp, e - first_event, tt, log);
                            sync(machines, &mut y);
                            handled = k;
                            break;
                        }
                        first_event += ne;
                    }
                    // An event of another machine at the same instant (within
                    // the location tolerance) is past its threshold here and
                    // would not be seen as a crossing by the next piece.
                    for k in (0..machines.len()).filter(|&k| k != handled) {
                        let parts = parts_of(&modes_of(machines));
                        let (g, ne) =
                            CoupledSystem::new(&parts, circuit, x0, rtol).machine_events(k, &y);
                        if let Some(q) = (0..ne).find(|&q| g[q] > 0.0) {
                            let inp = inputs_now(machines, &y)[k].1;
                            machines[k].handle_event(&models[k], &inp, q, tt, log);
                            sync(machines, &mut y);
                        }
                    }
                    events += 1;
                    if events > 10_000 {
                        return Err(ModelError(format!(
                            "more than 10000 swivel events in one step at t = {tt} s"
                        )));
                    }
                }
                Advance::Budget => {
                    return Err(ModelError(format!("step budget exhausted at t = {tt} s")));
                }
            }
        }
        x.copy_from_slice(&y[x0..x0 + nc]);
        let at = inputs_now(machines, &y);
        for (k, mm) in machines.iter_mut().enumerate() {
            let m = &models[k];
            let b = mm.dynamic.y[IB];
            if b > m.beta_max + STOP_TOLERANCE || b < m.beta_min - STOP_TOLERANCE {
                mm.dynamic.y[IB] = b.clamp(m.beta_min, m.beta_max);
            }
            mm.set_inputs(&at[k].1);
            mm.dynamic.time = t_end;
            mm.write_outputs();
        }
        Ok(())
    }
}
