//! The displacement chamber of one piston: its oil between the piston and
//! the valve plate, filled and emptied through the cylinder port's openings
//! onto the kidneys ([`ValvePlate`]) and leaking through the piston's gap to
//! the case.
//!
//! With `s` the piston's axial coordinate (positive into the barrel, from
//! the pumping group's kinematics) the chamber volume is
//! `V = V_dead + A (s_max - s)`, `s_max` a constant: the innermost position
//! over the whole swivel range, so `V_dead` is the volume left at the most
//! inserted position of any swivel angle. The chamber state follows the
//! fluid model ([`Fluid::state_rate`]: free air, a void below the release
//! pressure) with the net oil inflow
//! `Q_in = Q_A + Q_B - Q_leak`, `Q_k` the flow from kidney `k` into the
//! chamber by the orifice law of the machine's metering edges (laminar
//! transition included), `Q_leak = k_gap (p - p_case)`.
//!
//! At a steady operating point (swivel angle, shaft speed and port
//! pressures held) every chamber runs through the same periodic cycle,
//! shifted by `2 pi / z` from its neighbour; [`steady_cycle`] integrates one
//! chamber until its cycle repeats, so the sums over the pistons (port flow,
//! swivel moment, shaft torque) follow from one chamber's cycle.

use std::f64::consts::TAU;

use crate::model::chamber::orifice_flow;
use crate::model::fluid::Fluid;
use crate::model::pumping_group::{PistonKinematics, PumpingGroup};
use crate::model::valve_plate::{Kidney, ValvePlate};
use crate::sim::{Advance, Integrator, OdeSystem, State, NEVENT};

/// One displacement chamber of a pumping group.
#[derive(Debug, Clone)]
pub struct DisplacementChamber<'a> {
    pub group: &'a dyn PumpingGroup,
    pub plate: &'a ValvePlate,
    pub fluid: &'a Fluid,
    /// Volume at the innermost piston position [m3].
    pub v_dead: f64,
    /// Innermost piston position over the swivel range [m].
    pub s_max: f64,
    /// Discharge coefficient of the port openings [1].
    pub cd: f64,
    /// Pressure drop of the laminar-turbulent transition [Pa].
    pub dp_t: f64,
    /// Laminar gap leakage of one piston to the case [m3/(s.Pa)].
    pub k_gap: f64,
}

/// The held operating point of a steady cycle (absolute pressures [Pa],
/// swivel angle [rad], shaft speed [rad/s]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperatingPoint {
    pub beta: f64,
    pub w: f64,
    pub p_a: f64,
    pub p_b: f64,
    pub p_case: f64,
}

/// A chamber's flows at one instant (each [m3/s]) and its state rate.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ChamberFlows {
    /// Pressure [Pa].
    pub p: f64,
    /// Volume [m3] and its rate [m3/s].
    pub v: f64,
    pub dv: f64,
    /// Flow from kidney A and from kidney B into the chamber.
    pub q_a: f64,
    pub q_b: f64,
    /// Gap leakage to the case.
    pub q_leak: f64,
    /// Rate of the chamber state [Pa/s].
    pub dz: f64,
}

/// Innermost piston position [m] over swivel angles in `[beta_min,
/// beta_max]` and every shaft angle (sampled: 41 angles by 720).
pub fn innermost_position(g: &dyn PumpingGroup, beta_min: f64, beta_max: f64) -> f64 {
    let mut s_max = f64::NEG_INFINITY;
    for i in 0..=40 {
        let b = beta_min + (beta_max - beta_min) * i as f64 / 40.0;
        for k in 0..720 {
            s_max = s_max.max(g.piston(b, TAU * k as f64 / 720.0).s);
        }
    }
    s_max
}

impl DisplacementChamber<'_> {
    /// Volume [m3] and its rate [m3/s] at swivel angle `beta`, rate
    /// `dbeta`, shaft angle `theta` of this piston and speed `w`.
    #[inline]
    pub fn volume(&self, beta: f64, dbeta: f64, theta: f64, w: f64) -> (f64, f64) {
        self.volume_kin(&self.group.piston(beta, theta), dbeta, w)
    }

    /// Volume [m3] and its rate [m3/s] of the piston with kinematics `k`.
    #[inline]
    fn volume_kin(&self, k: &PistonKinematics, dbeta: f64, w: f64) -> (f64, f64) {
        let a = self.group.piston_area();
        (
            self.v_dead + a * (self.s_max - k.s),
            -a * (k.s_p * w + k.s_b * dbeta),
        )
    }

    /// Flows and state rate in state `z` at shaft angle `theta` (the
    /// swivel held at `op.beta`).
    pub fn flows(&self, z: f64, theta: f64, op: &OperatingPoint) -> ChamberFlows {
        self.flows_moving(z, theta, 0.0, op)
    }

    /// Flows and state rate in state `z` at shaft angle `theta` with the
    /// swivel at `op.beta` moving at `dbeta` [rad/s].
    #[inline]
    pub fn flows_moving(
        &self,
        z: f64,
        theta: f64,
        dbeta: f64,
        op: &OperatingPoint,
    ) -> ChamberFlows {
        let k = self.group.piston(op.beta, theta);
        self.flows_kin(z, theta, &k, dbeta, op)
    }

    /// As [`flows_moving`](Self::flows_moving) with the piston's
    /// kinematics `k` at `(op.beta, theta)` given.
    #[inline]
    pub fn flows_kin(
        &self,
        z: f64,
        theta: f64,
        k: &PistonKinematics,
        dbeta: f64,
        op: &OperatingPoint,
    ) -> ChamberFlows {
        let a = self.group.piston_area();
        let (v, dv) = self.volume_kin(k, dbeta, op.w);
        let p = self.fluid.pressure(z);
        let rho = self.fluid.rho0;
        let q = |kid: Kidney, pk: f64| {
            orifice_flow(
                self.plate.opening(kid, theta, a),
                pk - p,
                self.cd,
                rho,
                self.dp_t,
            )
        };
        let (q_a, q_b) = (q(Kidney::A, op.p_a), q(Kidney::B, op.p_b));
        let q_leak = self.k_gap * (p - op.p_case);
        let dz = self.fluid.state_rate(z, v, q_a + q_b - q_leak, dv);
        ChamberFlows {
            p,
            v,
            dv,
            q_a,
            q_b,
            q_leak,
            dz,
        }
    }

    /// Rate of the stored energy [W] of a chamber in state `z` changing at
    /// `dz`: `p V/K_eff dz/dt` while filled, `-p_release dV_void/dt` while
    /// a void is open (the fluid model's stored energy).
    fn stored_rate(&self, z: f64, f: &ChamberFlows) -> f64 {
        let fl = &self.fluid;
        if z < fl.p_release {
            let v_oil = f.v - fl.void_volume(z, f.v);
            let dv_oil = v_oil * (f.dv / f.v + f.dz / fl.k_ref());
            -fl.p_release * (f.dv - dv_oil)
        } else {
            f.p * f.v / fl.k_eff(z) * f.dz
        }
    }
}

/// Cumulative energies of a chamber over an interval [J] (the energy
/// balance's named terms).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CycleEnergy {
    /// Piston work on the oil `int p (-dV/dt) dt`.
    pub piston: f64,
    /// Work of the ports and the case on the machine,
    /// `int (p_A Q_A + p_B Q_B + p_case Q_case) dt`, flows into the machine.
    pub ports: f64,
    /// Dissipated in the port openings and the gap, each `int dp Q dt`.
    pub dissipated: f64,
    /// Change of the stored compression energy.
    pub stored: f64,
}

/// State layout of the cycle integration: the chamber state, the shaft
/// angle, then the four cumulative energies.
const NS: usize = 6;

struct Cycle<'a, 'b> {
    ch: &'a DisplacementChamber<'b>,
    op: OperatingPoint,
    rtol: f64,
    p_scale: f64,
    /// Integrate the cumulative energies too (else only the chamber state
    /// and the shaft angle: a third of the Jacobian's cost).
    energy: bool,
}

impl OdeSystem<NS> for Cycle<'_, '_> {
    fn dim(&self) -> usize {
        if self.energy {
            NS
        } else {
            2
        }
    }

    fn rhs(&self, y: &State<NS>, dy: &mut State<NS>) {
        let op = &self.op;
        let f = self.ch.flows(y[0], y[1], op);
        dy[0] = f.dz;
        dy[1] = op.w;
        dy[2] = -f.p * f.dv;
        dy[3] = op.p_a * f.q_a + op.p_b * f.q_b - op.p_case * f.q_leak;
        dy[4] = (op.p_a - f.p) * f.q_a + (op.p_b - f.p) * f.q_b + (f.p - op.p_case) * f.q_leak;
        dy[5] = self.ch.stored_rate(y[0], &f);
    }

    fn events(&self, y: &State<NS>, g: &mut [f64; NEVENT]) -> usize {
        self.ch.fluid.events(y[0], g)
    }

    fn atol(&self) -> State<NS> {
        // energies: the rtol share of a revolution's piston work
        let e = self.rtol * self.p_scale * self.ch.v_dead.max(1e-9);
        [self.rtol * 1e5, 1e30, e, e, e, e]
    }
}

/// One chamber's steady cycle: samples over the last revolution.
#[derive(Debug, Clone, Default)]
pub struct SteadyCycle {
    /// Shaft angle of the chamber's piston at the samples [rad] (from its
    /// BDC; `n` uniform samples over one revolution, starting at 0).
    pub theta: Vec<f64>,
    pub flows: Vec<ChamberFlows>,
    /// Energies over the last revolution.
    pub energy: CycleEnergy,
    /// Revolutions integrated until the cycle repeated.
    pub revolutions: usize,
    /// Integrator steps and right-hand-side evaluations, all revolutions.
    pub steps: u64,
    pub rhs_evals: u64,
}

/// Integrate one chamber at the held operating point `op` until its cycle
/// repeats, sampled at `n` uniform shaft angles from its BDC; with `energy`
/// the cumulative energies of the last revolution are integrated too.
///
/// The chamber has one state, so its cycle repeats once the state at the
/// end of a revolution equals the state at its start (within `10 rtol` of
/// the pressure scale): the revolution is then the steady cycle. The start
/// is the low port's pressure at the BDC, which the chamber has just left.
pub fn steady_cycle(
    ch: &DisplacementChamber,
    op: &OperatingPoint,
    n: usize,
    rtol: f64,
    energy: bool,
) -> Result<SteadyCycle, String> {
    if op.w == 0.0 || n < 2 {
        return Err("a steady cycle needs a shaft speed and at least 2 samples".into());
    }
    let p_scale = op.p_a.max(op.p_b).max(1e5);
    let sys = Cycle {
        ch,
        op: *op,
        rtol,
        p_scale,
        energy,
    };
    let period = TAU / op.w.abs();
    let dt = period / n as f64;
    let mut integ = Integrator::<NS>::new(dt);
    let mut y = [0.0; NS];
    y[0] = op.p_a.min(op.p_b);
    let sign = op.w.signum();
    for rev in 1..=30 {
        let (z0, e0) = (y[0], [y[2], y[3], y[4], y[5]]);
        let mut out = SteadyCycle::default();
        for k in 0..n {
            let theta = sign * TAU * k as f64 / n as f64;
            out.theta.push(theta.rem_euclid(TAU));
            out.flows.push(ch.flows(y[0], theta, op));
            let t_end = dt * (k + 1) as f64;
            let mut t = dt * k as f64;
            y[1] = theta;
            while t < t_end {
                let (tt, adv) = integ
                    .advance(&sys, &mut y, t, t_end, rtol)
                    .map_err(|e| format!("displacement chamber cycle: {}", e.0))?;
                t = tt;
                if matches!(adv, Advance::Budget) {
                    return Err("displacement chamber cycle: step budget".into());
                }
            }
        }
        if (y[0] - z0).abs() <= 10.0 * rtol * p_scale {
            out.energy = CycleEnergy {
                piston: y[2] - e0[0],
                ports: y[3] - e0[1],
                dissipated: y[4] - e0[2],
                stored: y[5] - e0[3],
            };
            out.revolutions = rev;
            out.steps = integ.steps;
            out.rhs_evals = integ.rhs_evals;
            return Ok(out);
        }
    }
    Err("displacement chamber cycle: not periodic after 30 revolutions".into())
}

#[cfg(test)]
#[path = "displacement_chamber_tests.rs"]
mod tests;
