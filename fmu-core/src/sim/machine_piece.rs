//! The ODE of one smooth piece of a machine's motion: the swivel and the
//! shaft angle, and in valve mode the setting-chamber pressures, with the
//! inputs and the swivel mode held. The mode changes (end stops, stick and
//! slip) happen between pieces, at the events this piece's event functions
//! locate.

use crate::model::chamber::effective_bulk_modulus;
use crate::model::machine::{Inputs, Machine};
use crate::model::swivel::{reactions, SwivelMode};
use crate::sim::{OdeSystem, State, NEVENT, NMAX};

/// State layout: [beta, dbeta, phi, p_chamber_A, p_chamber_B].
pub(crate) const IB: usize = 0;
pub(crate) const IV: usize = 1;
pub(crate) const IPHI: usize = 2;
pub(crate) const IP: usize = 3;

#[inline]
pub(crate) fn pstate(y: &State) -> [f64; 2] {
    [y[IP], y[IP + 1]]
}

pub(crate) struct Piece<'a> {
    pub(crate) m: &'a Machine,
    pub(crate) inp: &'a Inputs,
    pub(crate) mode: SwivelMode,
    pub(crate) rtol: f64,
}

impl OdeSystem for Piece<'_> {
    fn dim(&self) -> usize {
        3 + self.m.chambers.len()
    }

    fn rhs(&self, y: &State, dy: &mut State) {
        let (beta, dbeta) = match self.mode {
            SwivelMode::Free { .. } => (y[IB], y[IV]),
            _ => (y[IB], 0.0),
        };
        let f = self.m.forces(self.inp, beta, dbeta, y[IPHI], pstate(y));
        dy[IPHI] = self.inp.w;
        match self.mode {
            SwivelMode::Free { .. } => {
                let (t_fric, _) = reactions(self.mode, f.active(), dbeta, &self.m.friction);
                dy[IB] = dbeta;
                dy[IV] = (f.active() + t_fric) / f.j_eff;
            }
            _ => {
                dy[IB] = 0.0;
                dy[IV] = 0.0;
            }
        }
        for (c, ch) in self.m.chambers.iter().enumerate() {
            dy[IP + c] = if self.m.valve_mode {
                let ps = f.pistons[ch.piston];
                let sp = &self.m.pistons[ch.piston];
                let vol = ch.dead_volume + sp.a_control * ps.x;
                let k = effective_bulk_modulus(self.m.bulk, y[IP + c], self.m.p_knee);
                k / vol.max(1e-9) * (f.q_in[c] - f.q_leak[c] - sp.a_control * ps.dx * dbeta)
            } else {
                0.0
            };
        }
        for d in dy.iter_mut().skip(3 + self.m.chambers.len()) {
            *d = 0.0;
        }
    }

    fn events(&self, y: &State, g: &mut [f64; NEVENT]) -> usize {
        match self.mode {
            SwivelMode::Free { dir } => {
                g[0] = y[IB] - self.m.beta_max;
                g[1] = self.m.beta_min - y[IB];
                g[2] = -dir * y[IV];
                3
            }
            SwivelMode::Stuck => {
                let t = self
                    .m
                    .forces(self.inp, y[IB], 0.0, y[IPHI], pstate(y))
                    .active();
                g[0] = t - self.m.friction.stiction;
                g[1] = -t - self.m.friction.stiction;
                2
            }
            SwivelMode::AtMax => {
                g[0] = -self
                    .m
                    .forces(self.inp, y[IB], 0.0, y[IPHI], pstate(y))
                    .active();
                1
            }
            SwivelMode::AtMin => {
                g[0] = self
                    .m
                    .forces(self.inp, y[IB], 0.0, y[IPHI], pstate(y))
                    .active();
                1
            }
        }
    }

    fn atol(&self) -> State {
        let r = self.rtol;
        let mut a = [1.0; NMAX];
        a[IB] = r * 1e-2;
        a[IV] = r * 1e-1;
        a[IPHI] = 1e30; // linear in time; never limits the step
        a[IP] = r * 1e5;
        a[IP + 1] = r * 1e5;
        a
    }
}
