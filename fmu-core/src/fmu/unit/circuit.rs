//! A unit's controllers as the circuit of the monolithic solver
//! ([`crate::sim::coupled::CoupledSolver`]): the controllers' states follow
//! the machine's in one state vector, so the machine and its control are
//! integrated together, with no coupling error at any communication step.

use crate::fmu::unit::layout::{Layout, Source};
use crate::fmu::unit::part::{CircuitPart, MAX_U, MAX_Y};
use crate::fmu::unit::signals::MachineSignal;
use crate::model::machine::Inputs;
use crate::sim::coupled::{Circuit, CoupledFlows, MachineView};

/// Most components in one unit.
pub const MAX_PARTS: usize = 4;

/// Inputs and outputs of every component at one instant.
#[derive(Clone, Copy)]
pub struct PartIo {
    pub u: [[f64; MAX_U]; MAX_PARTS],
    pub y: [[f64; MAX_Y]; MAX_PARTS],
}

/// The components of a unit with the unit inputs held over a step.
pub struct UnitCircuit<'a> {
    pub layout: &'a Layout,
    pub parts: &'a [Box<dyn CircuitPart>],
    /// The unit's real values (its inputs, held).
    pub unit: &'a [f64],
}

impl UnitCircuit<'_> {
    fn value(&self, s: Source, machine: &dyn Fn(MachineSignal, usize) -> f64, io: &PartIo) -> f64 {
        match s {
            Source::Unit { slot, plus } => self.unit[slot] + plus.map_or(0.0, |p| self.unit[p]),
            Source::Machine { sig, slot } => machine(sig, slot),
            Source::Part { c, o } => io.y[c][o],
        }
    }

    fn fill_inputs(
        &self,
        c: usize,
        machine: &dyn Fn(MachineSignal, usize) -> f64,
        io: &mut PartIo,
    ) {
        for (j, s) in self.layout.comp_inputs[c].iter().enumerate() {
            io.u[c][j] = self.value(*s, machine, io);
        }
    }

    fn states<'x>(&self, c: usize, x: &'x [f64]) -> &'x [f64] {
        let o = self.layout.offsets[c];
        &x[o..o + self.parts[c].n_states()]
    }

    /// Every component's inputs and outputs at states `x`, with the machine
    /// signals `machine(signal, slot in the machine's values)`. In the
    /// feed-through order, so each output sees the outputs it depends on;
    /// the inputs are then filled again for the right-hand sides.
    pub fn outputs(&self, x: &[f64], machine: &dyn Fn(MachineSignal, usize) -> f64) -> PartIo {
        let mut io = PartIo {
            u: [[0.0; MAX_U]; MAX_PARTS],
            y: [[0.0; MAX_Y]; MAX_PARTS],
        };
        for &c in &self.layout.order {
            self.fill_inputs(c, machine, &mut io);
            let (nu, ny) = (self.parts[c].n_inputs(), self.parts[c].n_outputs());
            let u = io.u[c];
            self.parts[c].outputs_at(&u[..nu], self.states(c, x), &mut io.y[c][..ny]);
        }
        for c in 0..self.parts.len() {
            self.fill_inputs(c, machine, &mut io);
        }
        io
    }

    /// Initial states of the components from the inputs at the start: in
    /// the feed-through order, each initialized before its outputs feed
    /// the next.
    pub fn init(&self, x: &mut [f64], machine: &dyn Fn(MachineSignal, usize) -> f64) {
        let mut io = PartIo {
            u: [[0.0; MAX_U]; MAX_PARTS],
            y: [[0.0; MAX_Y]; MAX_PARTS],
        };
        for &c in &self.layout.order {
            self.fill_inputs(c, machine, &mut io);
            let (nu, ny) = (self.parts[c].n_inputs(), self.parts[c].n_outputs());
            let o = self.layout.offsets[c];
            let n = self.parts[c].n_states();
            let u = io.u[c];
            self.parts[c].init(&u[..nu], &mut x[o..o + n]);
            self.parts[c].outputs_at(&u[..nu], &x[o..o + n], &mut io.y[c][..ny]);
        }
    }

    /// The machine inputs the components set, written into `inp`.
    pub fn set_machine_inputs(&self, io: &PartIo, inp: &mut Inputs) {
        for &(mi, _, c, o) in &self.layout.machine_feeds {
            *mi.field(inp) = io.y[c][o];
        }
    }
}

impl Circuit for UnitCircuit<'_> {
    fn dim(&self) -> usize {
        self.layout.nx
    }

    fn machine_inputs(&self, _k: usize, base: &Inputs, x: &[f64], views: &[MachineView]) -> Inputs {
        let v = views[0];
        // only state-only signals feed the machine (checked at build time)
        let io = self.outputs(x, &|s, _| s.from_view(&v).unwrap_or(0.0));
        let mut inp = *base;
        self.set_machine_inputs(&io, &mut inp);
        inp
    }

    fn rhs(&self, x: &[f64], machines: &[CoupledFlows], dx: &mut [f64]) {
        let f = machines[0];
        let io = self.outputs(x, &|s, _| s.from_flows(&f));
        for c in 0..self.parts.len() {
            let o = self.layout.offsets[c];
            let n = self.parts[c].n_states();
            let nu = self.parts[c].n_inputs();
            self.parts[c].rhs(&io.u[c][..nu], &x[o..o + n], &mut dx[o..o + n]);
        }
    }

    fn atol(&self, i: usize, rtol: f64) -> f64 {
        let c = (0..self.parts.len())
            .rev()
            .find(|&c| self.layout.offsets[c] <= i)
            .unwrap_or(0);
        rtol * self.parts[c].state_scale(i - self.layout.offsets[c])
    }
}
