//! Machines and a circuit integrated together in one solver: a monolithic
//! system, the reference against which the co-simulation studies measure
//! their coupling error (`reference/`), and the solver of the unit FMUs
//! (`fmu::unit`: a machine and its controllers in one FMU).

use std::sync::Arc;

use crate::error::{Logger, ModelError};
use crate::model::losses::PortResult;
use crate::model::machine::{Inputs, Machine};
use crate::model::swivel::SwivelMode;
use crate::sim::machine_piece::{
    pstate, snap_to_stops, swivel_event_count, Piece, IB, IPHI, IV, NP,
};
use crate::sim::{Advance, Integrator, OdeSystem, State, EVENT_BUDGET, NEVENT, NMAX, STEP_BUDGET};

/// State dimension of a monolithic reference: the machines' states followed
/// by the circuit's (study 3: machines of 4 and 5 states and a 14-state
/// circuit, 23 in all).
pub const NREF: usize = 24;
/// Most machines one monolithic system couples (up to seven event functions
/// each: three of the swivel, two per setting chamber; within `NEVENT`).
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
    fn of(m: &Machine, y: &State, mode: SwivelMode) -> MachineView {
        let z = pstate(y);
        MachineView {
            beta: y[IB],
            dbeta: if matches!(mode, SwivelMode::Free { .. }) {
                y[IV]
            } else {
                0.0
            },
            p_chamber: [0, 1].map(|c| {
                if c < m.chambers.len() {
                    m.fluid.pressure(z[c])
                } else {
                    0.0
                }
            }),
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
    /// Setting piston travels (A, B) [m].
    pub x_setting: [f64; 2],
    /// Power the swivel side takes from the shaft and the ports beyond the
    /// losses [W] (the machine's `power.swivel`).
    pub power_swivel: f64,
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
            views[k] = MachineView::of(cm.m, &out[k].0, cm.mode);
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
            let view = MachineView::of(cm.m, yl, cm.mode);
            let f = cm.m.forces(inp, yl[IB], view.dbeta, yl[IPHI], pstate(yl));
            let ports = cm.m.ports(inp, (yl[IB], view.dbeta, dl[IV], yl[IPHI]), &f);
            flows[k] = CoupledFlows {
                view,
                ports,
                power_swivel: ports.torque * inp.w
                    + inp.pa * ports.q_a
                    + inp.pb * ports.q_b
                    + inp.pcase * ports.q_case
                    - ports.loss_total(),
                q_supply: f.q_sup,
                q_tank: f.q_tank,
                p_chamber: f.p_ch,
                x_setting: [f.pistons[0].x, f.pistons[1].x],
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

/// A machine instance the coupled solver advances (the machine FMU's model
/// implements it): the solver integrates its states and runs its mode logic,
/// the instance keeps them between steps.
pub trait CoupledMachineModel {
    /// The assembled machine; None before initialization.
    fn assembled(&self) -> Option<Arc<Machine>>;
    /// The inputs held over the step (the circuit overrides those it sets).
    fn held_inputs(&self) -> Inputs;
    /// The machine's states (layout of `sim::machine_piece`) and swivel mode.
    fn motion(&self) -> (&State<NP>, SwivelMode);
    /// Mutable access to the states and the swivel mode.
    fn motion_mut(&mut self) -> (&mut State<NP>, &mut SwivelMode);
    /// At the end of a coupled step: keep the inputs the circuit set (so the
    /// outputs and a later stand-alone step see them), the time reached
    /// [s], and update the outputs.
    fn end_coupled_step(&mut self, inputs: &Inputs, t_end: f64);
}

/// Integrates machines and a circuit together (monolithic), keeping the
/// solver's step-size memory between calls.
#[derive(Debug, Clone)]
pub struct CoupledSolver {
    integrator: Integrator<NREF>,
    /// Relative tolerance of every state.
    pub rtol: f64,
}

/// The machines' swivel modes as they are now.
fn modes_of<M: CoupledMachineModel>(machines: &[&mut M]) -> Vec<SwivelMode> {
    machines.iter().map(|m| m.motion().1).collect()
}

/// The assembled machines, or an error if one is not initialized.
fn assembled<M: CoupledMachineModel>(machines: &[&mut M]) -> Result<Vec<Arc<Machine>>, ModelError> {
    let mut models = Vec::with_capacity(machines.len());
    for mm in machines.iter() {
        match mm.assembled() {
            Some(m) if m.bank.is_some() => {
                return Err(ModelError(
                    "module.pulsation = pistons is not available in a coupled (monolithic) solver; use table or mean there".into(),
                ))
            }
            Some(m) => models.push(m),
            None => return Err(ModelError("machine is not initialized".into())),
        }
    }
    Ok(models)
}

/// One coupled step's fixed data: the machines, the inputs the circuit does
/// not set, where each machine's states sit in the coupled state vector.
struct Coupling<'a> {
    models: &'a [Arc<Machine>],
    bases: Vec<Inputs>,
    dims: Vec<usize>,
    offsets: Vec<usize>,
    /// Index of the first circuit state.
    x0: usize,
    circuit: &'a dyn Circuit,
    rtol: f64,
}

impl<'a> Coupling<'a> {
    /// The layout of `models` and `circuit` with `nx` circuit states given,
    /// or the reason they cannot be coupled.
    fn new<M: CoupledMachineModel>(
        machines: &[&mut M],
        models: &'a [Arc<Machine>],
        circuit: &'a dyn Circuit,
        nx: usize,
        rtol: f64,
    ) -> Result<Coupling<'a>, ModelError> {
        let dims: Vec<usize> = models.iter().map(|m| 3 + m.chambers.len()).collect();
        let x0: usize = dims.iter().sum();
        let nc = circuit.dim();
        let n = machines.len();
        let problem = if n == 0 || n > MAX_COUPLED {
            format!("{n} machines given, 1 to {MAX_COUPLED} allowed")
        } else if x0 + nc > NREF {
            format!("{x0} machine states + {nc} circuit states, at most {NREF} together")
        } else if nx != nc {
            format!("{nx} circuit states given, the circuit has {nc}")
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
        let bases: Vec<Inputs> = machines.iter().map(|m| m.held_inputs()).collect();
        Ok(Coupling {
            models,
            bases,
            dims,
            offsets,
            x0,
            circuit,
            rtol,
        })
    }

    fn parts_of(&self, modes: &[SwivelMode]) -> Vec<CoupledMachine<'_>> {
        (0..modes.len())
            .map(|k| CoupledMachine {
                m: &self.models[k],
                base: self.bases[k],
                mode: modes[k],
                offset: self.offsets[k],
            })
            .collect()
    }

    /// The coupled system with the machines' modes as they are now.
    fn with_modes<M: CoupledMachineModel, R>(
        &self,
        machines: &[&mut M],
        f: impl FnOnce(&CoupledSystem) -> R,
    ) -> R {
        let parts = self.parts_of(&modes_of(machines));
        f(&CoupledSystem::new(
            &parts,
            self.circuit,
            self.x0,
            self.rtol,
        ))
    }

    /// The machines' local states and inputs at `y` with the modes as they
    /// are now.
    fn inputs_now<M: CoupledMachineModel>(
        &self,
        machines: &[&mut M],
        y: &State<NREF>,
    ) -> [(State, Inputs); MAX_COUPLED] {
        self.with_modes(machines, |sys| sys.at(y))
    }

    /// The machines' states (changed by their mode logic) back into `y`.
    fn sync<M: CoupledMachineModel>(&self, machines: &[&mut M], y: &mut State<NREF>) {
        for (k, mm) in machines.iter().enumerate() {
            let (o, d) = (self.offsets[k], self.dims[k]);
            y[o..o + d].copy_from_slice(&mm.motion().0[..d]);
        }
    }

    /// Each machine's own states from `y`, for its mode logic.
    fn load<M: CoupledMachineModel>(&self, machines: &mut [&mut M], y: &State<NREF>) {
        for (k, mm) in machines.iter_mut().enumerate() {
            let (o, d) = (self.offsets[k], self.dims[k]);
            mm.motion_mut().0[..d].copy_from_slice(&y[o..o + d]);
        }
    }

    /// Run `f` on machine `k`'s piece at the current inputs and on its
    /// states, keeping the mode it leaves.
    fn with_piece<M: CoupledMachineModel>(
        &self,
        machines: &mut [&mut M],
        k: usize,
        y: &State<NREF>,
        f: impl FnOnce(&mut Piece<NP>, &mut State<NP>),
    ) {
        let inp = self.inputs_now(machines, y)[k].1;
        let (ym, mode) = machines[k].motion_mut();
        let mut piece = Piece::<NP> {
            m: &self.models[k],
            inp: &inp,
            mode: *mode,
            rtol: self.rtol,
        };
        f(&mut piece, ym);
        *mode = piece.mode;
    }

    /// Event `e` of the coupled system located at `t`: handled by the machine
    /// it belongs to (by the event counts the pieces had), then any other
    /// machine's event at the same instant.
    fn handle_events<M: CoupledMachineModel>(
        &self,
        machines: &mut [&mut M],
        y: &mut State<NREF>,
        e: usize,
        counts: &[usize; MAX_COUPLED],
        t: f64,
        log: &mut dyn Logger,
    ) {
        let mut first_event = 0;
        let mut handled = machines.len();
        for (k, ne) in counts.iter().enumerate().take(machines.len()) {
            if e < first_event + ne {
                self.with_piece(machines, k, y, |p, ym| {
                    p.handle_event(ym, e - first_event, t, log)
                });
                self.sync(machines, y);
                handled = k;
                break;
            }
            first_event += ne;
        }
        // An event of another machine at the same instant (within the
        // location tolerance) is past its threshold here and would not be
        // seen as a crossing by the next piece.
        for k in (0..machines.len()).filter(|&k| k != handled) {
            let (g, ne) = self.with_modes(machines, |sys| sys.machine_events(k, y));
            // swivel events only: a chamber's event function stays > 0 on
            // the far side of the release pressure and changes no mode
            let ne = ne.min(swivel_event_count(machines[k].motion().1));
            if let Some(q) = (0..ne).find(|&q| g[q] > 0.0) {
                self.with_piece(machines, k, y, |p, ym| p.handle_event(ym, q, t, log));
                self.sync(machines, y);
            }
        }
    }
}

impl CoupledSolver {
    pub fn new(rtol: f64) -> CoupledSolver {
        CoupledSolver {
            integrator: Integrator::new(1e-3),
            rtol,
        }
    }

    /// The solver's step-size memory [s] (kept in a unit FMU's state).
    pub fn step_size(&self) -> f64 {
        self.integrator.h
    }

    /// Restore the step-size memory [s].
    pub fn set_step_size(&mut self, h: f64) {
        self.integrator.h = h;
    }

    /// Advance `machines` and `circuit` together from `t` to `t + h` in one
    /// solver: the circuit states `x` and the machine inputs they set change
    /// continuously within the step, with every machine's events (stops,
    /// stick and slip) located as in a stand-alone step. The inputs the
    /// circuit does not set are held. The reference of the co-simulation
    /// studies and the step of a unit FMU.
    pub fn step<M: CoupledMachineModel>(
        &mut self,
        machines: &mut [&mut M],
        t: f64,
        h: f64,
        circuit: &dyn Circuit,
        x: &mut [f64],
        log: &mut dyn Logger,
    ) -> Result<(), ModelError> {
        let models = assembled(machines)?;
        let c = Coupling::new(machines, &models, circuit, x.len(), self.rtol)?;
        let (x0, nc) = (c.x0, circuit.dim());
        let mut y = [0.0; NREF];
        for (k, mm) in machines.iter_mut().enumerate() {
            let (ym, _) = mm.motion_mut();
            ym[IPHI] = ym[IPHI].rem_euclid(std::f64::consts::TAU);
            y[c.offsets[k]..c.offsets[k] + c.dims[k]].copy_from_slice(&ym[..c.dims[k]]);
        }
        y[x0..x0 + nc].copy_from_slice(x);
        // a held swivel may be released by the inputs at the start
        for k in 0..machines.len() {
            c.with_piece(machines, k, &y, |p, ym| p.settle_mode(ym, t, log));
        }
        let t_end = t + h;
        let mut tt = t;
        let mut events = 0u32;
        while tt < t_end {
            let parts = c.parts_of(&modes_of(machines));
            let sys = CoupledSystem::new(&parts, circuit, x0, self.rtol);
            self.integrator.h_max = h.max(1e-9);
            let (t_reached, adv) = self
                .integrator
                .advance_budget(&sys, &mut y, tt, t_end, self.rtol, STEP_BUDGET)
                .map_err(|e| ModelError(e.0))?;
            tt = t_reached;
            // which machine the located event belongs to, by the counts the
            // piece's event functions had
            let counts = sys.event_counts(&y);
            c.load(machines, &y);
            match adv {
                Advance::Done => {}
                Advance::Event(e) => {
                    c.handle_events(machines, &mut y, e, &counts, tt, log);
                    events += 1;
                    if events > EVENT_BUDGET {
                        return Err(ModelError(format!(
                            "more than {EVENT_BUDGET} swivel events in one step at t = {tt} s"
                        )));
                    }
                }
                Advance::Budget => {
                    return Err(ModelError(format!("step budget exhausted at t = {tt} s")));
                }
            }
        }
        x.copy_from_slice(&y[x0..x0 + nc]);
        let at = c.inputs_now(machines, &y);
        for (k, mm) in machines.iter_mut().enumerate() {
            snap_to_stops(&models[k], mm.motion_mut().0);
            mm.end_coupled_step(&at[k].1, t_end);
        }
        Ok(())
    }
}
