//! The piston-resolved pumping group (`module.pulsation = pistons`): the
//! pressure of every displacement chamber is a state of the machine, so the
//! port flows, the shaft torque and the swivel moment carry their ripple.
//!
//! Chamber `i` belongs to the piston at shaft angle `theta_i = phi + 2 pi
//! i / z` (`phi` the shaft angle of piston 0, from its bottom dead centre):
//! the same chamber model as the derived tables
//! ([`DisplacementChamber`]: volume `V_dead + A (s_max - s_i)`, orifice flows
//! through the valve-plate openings, gap leakage, the fluid model with free
//! air and a void below the release pressure), here with the swivel moving.
//!
//! By virtual work, with the case pressure on the pistons' back faces:
//! - swivel moment `M = sum (p_i - p_case) dV_i/dbeta = -A sum (p_i -
//!   p_case) ds_i/dbeta`;
//! - torque the shaft applies to the machine through the pistons
//!   `T = -sum (p_i - p_case) dV_i/dphi = A sum (p_i - p_case) ds_i/dphi`.
//!
//! Which loss lives where: the pistons give the compression loss (the
//! dead volume is `losses.compression_volume / z`), the backflow through
//! the openings and the gap leakage (`2 losses.leak_external / z` per
//! piston, each port's lumped leakage spread over the half of the pistons
//! on it); the lumped internal (cross-port) leakage and the friction torque
//! stay lumped ([`Machine::ports`]).

use std::f64::consts::TAU;

use crate::model::displacement_chamber::{
    innermost_position, ChamberFlows, DisplacementChamber, OperatingPoint,
};
use crate::model::losses::PortResult;
use crate::model::machine::{Inputs, Machine};
use crate::model::pumping_group::{PistonKinematics, PumpingGroup};

/// Largest number of pistons of a piston-resolved machine (the state
/// vector's room).
pub const MAX_PISTONS: usize = 13;

/// What the piston-resolved pumping group adds to the machine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PistonBank {
    /// Innermost piston position over the swivel range [m].
    pub s_max: f64,
    /// Volume of one chamber at the innermost position [m3].
    pub v_dead: f64,
    /// Gap leakage of one piston to the case [m3/(s.Pa)].
    pub k_gap: f64,
}

impl PistonBank {
    /// The bank of `group` with the machine's lumped loss coefficients:
    /// compression volume [m3] and external leakage [m3/(s.Pa)] per port.
    pub fn new(
        group: &dyn PumpingGroup,
        (beta_min, beta_max): (f64, f64),
        v_comp: f64,
        k_ext: f64,
    ) -> Result<PistonBank, String> {
        let z = group.pistons();
        if !(2..=MAX_PISTONS).contains(&z) {
            return Err(format!(
                "module.pulsation = pistons: pumping_group.z = {z}, allowed 2 .. {MAX_PISTONS}"
            ));
        }
        Ok(PistonBank {
            s_max: innermost_position(group, beta_min, beta_max),
            v_dead: v_comp / z as f64,
            k_gap: 2.0 * k_ext / z as f64,
        })
    }
}

/// Sums over the pistons at an instant (flows positive into the machine).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PistonSums {
    /// Flow into the machine at port A and at port B [m3/s].
    pub q_a: f64,
    pub q_b: f64,
    /// Gap leakage from the chambers into the case [m3/s] and the power
    /// it dissipates `sum (p_i - p_case) q_leak_i` [W].
    pub q_leak: f64,
    pub leak_power: f64,
    /// Torque the shaft applies through the pistons [N.m].
    pub torque: f64,
    /// Swivel moment of the chamber pressures [N.m] (unscaled).
    pub moment: f64,
    /// Pressure of piston 0's chamber [Pa].
    pub p0: f64,
    /// Axial force of the chamber pressures against the case on the
    /// pistons `A sum (p_i - p_case)` [N] (the swivel bearing's load).
    pub axial_force: f64,
}

/// One piston's share: its chamber's flows and its terms of the sums.
#[derive(Debug, Clone, Copy, Default)]
pub struct PistonTerms {
    pub flows: ChamberFlows,
    /// `A (p - p_case) ds/dphi` [N.m] and `-A (p - p_case) ds/dbeta` [N.m].
    pub torque: f64,
    pub moment: f64,
    /// `A (p - p_case)` [N].
    pub axial: f64,
}

impl Machine {
    /// The displacement chamber model of this machine's pistons.
    pub fn chamber_model<'a>(&'a self, bank: &PistonBank) -> DisplacementChamber<'a> {
        DisplacementChamber {
            group: self.group.as_ref(),
            plate: &self.valve_plate,
            fluid: &self.fluid,
            v_dead: bank.v_dead,
            s_max: bank.s_max,
            cd: self.cd,
            dp_t: self.dp_t,
            k_gap: bank.k_gap,
        }
    }

    /// Shaft angle [rad] of piston `i` with piston 0 at `phi`.
    #[inline]
    pub fn piston_angle(&self, i: usize, phi: f64) -> f64 {
        phi + TAU * i as f64 / self.group.pistons() as f64
    }

    /// The sums over the pistons in chamber states `zs` (one per piston),
    /// the swivel at `beta` moving at `dbeta`, piston 0 at shaft angle
    /// `phi`; each chamber's state rate into `rates` when given.
    pub fn piston_sums(
        &self,
        inp: &Inputs,
        (beta, dbeta, phi): (f64, f64, f64),
        zs: &[f64],
        mut rates: Option<&mut [f64]>,
    ) -> PistonSums {
        let Some(bank) = &self.bank else {
            return PistonSums::default();
        };
        let ch = self.chamber_model(bank);
        let op = operating_point(inp, beta);
        let mut s = PistonSums::default();
        for (i, &z) in zs.iter().enumerate() {
            let theta = self.piston_angle(i, phi);
            let k = self.group.piston(beta, theta);
            let t = piston_terms(&ch, &k, z, theta, dbeta, &op);
            s.q_a += t.flows.q_a;
            s.q_b += t.flows.q_b;
            s.q_leak += t.flows.q_leak;
            s.leak_power += (t.flows.p - inp.pcase) * t.flows.q_leak;
            s.torque += t.torque;
            s.moment += t.moment;
            s.axial_force += t.axial;
            if i == 0 {
                s.p0 = t.flows.p;
            }
            if let Some(r) = rates.as_deref_mut() {
                r[i] = t.flows.dz;
            }
        }
        s
    }

    /// The part of [`Machine::piston_sums`] a held swivel's event
    /// functions read: the swivel moment, the axial force (the bearing's
    /// load) and piston 0's pressure, term for term as there (the same
    /// values), the other sums zero. Why: the chambers' orifice flows are
    /// most of a piston's cost and move no held swivel.
    pub fn piston_statics(&self, inp: &Inputs, beta: f64, phi: f64, zs: &[f64]) -> PistonSums {
        if self.bank.is_none() {
            return PistonSums::default();
        }
        let a = self.group.piston_area();
        let mut s = PistonSums::default();
        for (i, &z) in zs.iter().enumerate() {
            let k = self.group.piston(beta, self.piston_angle(i, phi));
            let p = self.fluid.pressure(z);
            let fa = a * (p - inp.pcase);
            s.moment += -fa * k.s_b;
            s.axial_force += fa;
            if i == 0 {
                s.p0 = p;
            }
        }
        s
    }

    /// Start states of the chambers with piston 0 at `phi`: each at the
    /// pressure of the kidney its port opens onto more, the mean of the
    /// two where it is closed.
    pub fn piston_start(&self, inp: &Inputs, phi: f64, zs: &mut [f64]) {
        use crate::model::valve_plate::Kidney;
        let a = self.group.piston_area();
        for (i, z) in zs.iter_mut().enumerate() {
            let theta = self.piston_angle(i, phi);
            let (oa, ob) = (
                self.valve_plate.opening(Kidney::A, theta, a),
                self.valve_plate.opening(Kidney::B, theta, a),
            );
            let p = if oa > ob {
                inp.pa
            } else if ob > oa {
                inp.pb
            } else {
                0.5 * (inp.pa + inp.pb)
            };
            *z = self.fluid.pressure(p);
        }
    }

    /// Port flows and shaft torque in `pistons` mode from the pistons' sums
    /// `s` at swivel angle `beta`: the pistons' flows, torque and gap
    /// leakage, with the lumped cross-port leakage `k_int (p_B - p_A)` and
    /// the friction torque of the loss model (the compression loss and
    /// the external leakage are the pistons').
    pub fn piston_ports(&self, inp: &Inputs, beta: f64, s: &PistonSums) -> PortResult {
        let l = &self.losses;
        let dp = inp.pb - inp.pa;
        let q_x = l.k_int * dp;
        // the pistons' torque is the hydraulic torque static friction holds
        let t_f = l.friction_torque(inp.w, dp, s.torque);
        PortResult {
            q_a: s.q_a - q_x,
            q_b: s.q_b + q_x,
            q_case: -s.q_leak,
            torque: s.torque + t_f,
            q_geo: self.group.displacement(beta) * inp.w / TAU,
            loss_friction: t_f * inp.w,
            loss_leak_internal: q_x * dp,
            loss_leak_external: s.leak_power,
        }
    }
}

/// One piston's terms in chamber state `z` (kinematics `k` at its angle
/// `theta`), the swivel at `op.beta` moving at `dbeta`.
#[inline]
pub fn piston_terms(
    ch: &DisplacementChamber,
    k: &PistonKinematics,
    z: f64,
    theta: f64,
    dbeta: f64,
    op: &OperatingPoint,
) -> PistonTerms {
    let flows = ch.flows_kin(z, theta, k, dbeta, op);
    let fa = ch.group.piston_area() * (flows.p - op.p_case);
    PistonTerms {
        flows,
        torque: fa * k.s_p,
        moment: -fa * k.s_b,
        axial: fa,
    }
}

/// The chamber model's operating point from the machine's inputs.
#[inline]
pub fn operating_point(inp: &Inputs, beta: f64) -> OperatingPoint {
    OperatingPoint {
        beta,
        w: inp.w,
        p_a: inp.pa,
        p_b: inp.pb,
        p_case: inp.pcase,
    }
}

#[cfg(test)]
#[path = "piston_bank_tests.rs"]
mod tests;
