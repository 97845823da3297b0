//! Pulsation tables derived from the piston model: one displacement
//! chamber's steady cycle ([`crate::model::displacement_chamber`]) at each
//! node of a grid ([`crate::model::pulsation_grid`]), summed over the `z`
//! pistons into the resultant force and the swivel moment by virtual work,
//! `M = -A sum (p_i - p_low) ds_i/dbeta` (the pistons' gauge pressures: the
//! tables are read with `|p_B - p_A|`).
//!
//! The grid spans the swivel angle from 0 to its largest magnitude
//! `beta_ref`, the pressure difference up to the rated pressure `dp_ref` and
//! the speed up to the rated speed (positive rotation), with the low port at
//! `p_low` = 1 bar absolute (also the case) and the other at `p_low + dp`.
//! Pump table: port B at the high pressure; motor table: port A (at
//! positive speed and swivel angle the machine then motors), stored in port
//! A's reading convention. The reading: with port B pressurised the table at
//! the shaft angle; with port A pressurised half a turn on, the moment
//! negated (`Machine::pulsation_lever`). With a valve plate symmetric under
//! a half-turn (as [`crate::model::valve_plate`] is by construction) and
//! `s(-beta, phi + pi) = s(beta, phi)` (both pumping groups) that is exact
//! at positive speed in all four quadrants: `M_A(-b, phi) = -M_B(b, phi +
//! pi)` (pumping over centre) and `M_B(-b, phi) = -M_A(b, phi - pi)`
//! (motoring over centre, which the stored motor table gives directly). A
//! machine without a motor table uses its pump table in motor operation
//! (an approximation: the pre-compression acts the wrong way round).
//!
//! Every input of the derivation is recorded in the table's header
//! (`derived_from.*` lines, SI units): a machine whose parameters differ
//! from a shipped table's has its table derived anew at instantiation.

use std::f64::consts::{PI, TAU};

use crate::model::displacement_chamber::{
    innermost_position, steady_cycle, DisplacementChamber, OperatingPoint, SteadyCycle,
};
use crate::model::fluid::Fluid;
use crate::model::pulsation::{MadeFor, PulsationTable};
use crate::model::pulsation_grid::PulsationGrid;
use crate::model::pumping_group::PumpingGroup;
use crate::model::valve_plate::ValvePlate;

/// Points of a derived table per piston pitch (`360/z` deg).
pub const PITCH_POINTS: usize = 60;
/// Relative tolerance of the cycle integration of a derived table.
pub const DERIVE_RTOL: f64 = 1e-7;
/// Low-port (and case) absolute pressure of the reference point [Pa].
pub const P_LOW: f64 = 1e5;

/// What a derived table depends on.
#[derive(Debug, Clone)]
pub struct TableInputs<'a> {
    pub group: &'a dyn PumpingGroup,
    pub plate: ValvePlate,
    pub fluid: Fluid,
    pub cd: f64,
    pub dp_t: f64,
    /// Dead volume of one chamber [m3] (`losses.compression_volume / z`).
    pub v_dead: f64,
    /// Gap leakage of one piston [m3/(s.Pa)] (`2 losses.leak_external / z`:
    /// each port's lumped leakage spread over the half of the pistons on it).
    pub k_gap: f64,
    /// Swivel range [rad] (for the innermost piston position).
    pub beta_min: f64,
    pub beta_max: f64,
    /// Innermost piston position over the swivel range [m]
    /// ([`innermost_position`], computed once, when a chamber is first
    /// needed: the fingerprint alone does not need it).
    pub s_max: std::cell::OnceCell<f64>,
    /// Reference swivel angle [rad], pressure difference [Pa], speed [rad/s].
    pub beta_ref: f64,
    pub dp_ref: f64,
    pub w_ref: f64,
}

impl TableInputs<'_> {
    /// The chamber these inputs describe.
    pub fn chamber(&self) -> DisplacementChamber<'_> {
        DisplacementChamber {
            group: self.group,
            plate: &self.plate,
            fluid: &self.fluid,
            v_dead: self.v_dead,
            s_max: *self
                .s_max
                .get_or_init(|| innermost_position(self.group, self.beta_min, self.beta_max)),
            cd: self.cd,
            dp_t: self.dp_t,
            k_gap: self.k_gap,
        }
    }

    /// Every input as `(name, value)` in SI units (the header's
    /// `derived_from` lines); equal lists give equal tables.
    pub fn fingerprint(&self) -> Vec<(String, f64)> {
        let mut v: Vec<(String, f64)> = Vec::new();
        let mut add = |k: &str, x: f64| v.push((k.to_string(), x));
        for (k, x) in self.group.parameters() {
            add(&format!("pumping_group.{k}"), x);
        }
        for (k, x) in self.plate.fingerprint() {
            add(k, x);
        }
        let f = &self.fluid;
        add("fluid.K_oil", f.k_oil);
        add("fluid.air_ratio", f.r0);
        add("fluid.p_air_ref", f.p0);
        add("fluid.n_air", f.n);
        add("fluid.p_release", f.p_release);
        add("fluid.rho", f.rho0);
        add("chamber.Cd", self.cd);
        add("chamber.dp_transition", self.dp_t);
        add("dead_volume", self.v_dead);
        add("gap_leakage", self.k_gap);
        add("beta_min", self.beta_min);
        add("beta_max", self.beta_max);
        add("beta_ref", self.beta_ref);
        add("dp_ref", self.dp_ref);
        add("speed_ref", self.w_ref);
        add("p_low", P_LOW);
        v
    }

    /// The reference point with the high pressure at port B (pump) or A
    /// (motor).
    pub fn operating_point(&self, motor: bool) -> OperatingPoint {
        let (lo, hi) = (P_LOW, P_LOW + self.dp_ref);
        OperatingPoint {
            beta: self.beta_ref,
            w: self.w_ref,
            p_a: if motor { hi } else { lo },
            p_b: if motor { lo } else { hi },
            p_case: lo,
        }
    }

    /// Samples per revolution of a chamber cycle: the grid's points per
    /// pitch for each of the `z` pitches.
    pub fn cycle_samples(&self) -> usize {
        self.group.pistons() * PITCH_POINTS
    }

    /// The chamber's steady cycle at the reference point with the
    /// operating point changed to swivel angle `beta`, pressure
    /// difference `dp` and speed `w`.
    pub fn cycle_at(&self, motor: bool, beta: f64, dp: f64, w: f64) -> Result<SteadyCycle, String> {
        let mut op = self.operating_point(motor);
        op.beta = beta;
        op.w = w;
        if motor {
            op.p_a = P_LOW + dp;
        } else {
            op.p_b = P_LOW + dp;
        }
        steady_cycle(
            &self.chamber(),
            &op,
            self.cycle_samples(),
            DERIVE_RTOL,
            false,
        )
    }

    /// The resultant force [N] and the pistons' swivel moment by virtual
    /// work `-A sum (p_i - p_low) ds_i/dbeta` [N.m] over one pitch of a
    /// cycle at swivel angle `beta`; for `motor` in port A's reading
    /// convention (the values at `phi` stored at `phi + pi`, the moment
    /// negated).
    pub fn resultants(&self, cycle: &SteadyCycle, beta: f64, motor: bool) -> (Vec<f64>, Vec<f64>) {
        let g = self.group;
        let (z, n) = (g.pistons(), cycle.flows.len());
        let a = g.piston_area();
        let points = n / z;
        // half a turn, within one pitch
        let (shift, sign) = if motor {
            ((n / 2) % points, -1.0)
        } else {
            (0, 1.0)
        };
        let mut force = vec![0.0; points];
        let mut moment = vec![0.0; points];
        for k in 0..points {
            let slot = (k + shift) % points;
            for i in 0..z {
                let j = (k + i * points) % n;
                let dp = cycle.flows[j].p - P_LOW;
                force[slot] += a * dp;
                moment[slot] -= sign * a * dp * g.piston(beta, cycle.theta[j]).s_b;
            }
        }
        (force, moment)
    }

    /// The grid's axes: swivel angles, pressure differences, speeds.
    pub fn axes(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let frac = |v: &[f64], x: f64| v.iter().map(|f| f * x).collect::<Vec<_>>();
        (
            frac(&[0.0, 0.25, 0.5, 0.75, 1.0], self.beta_ref),
            frac(&[0.1, 0.25, 0.5, 0.75, 1.0], self.dp_ref),
            frac(&[0.25, 0.5, 0.75, 1.0], self.w_ref),
        )
    }

    /// The pump (`motor = false`: port B pressurised) or motor (port A
    /// pressurised) table over the grid.
    pub fn derive(&self, motor: bool) -> Result<PulsationTable, String> {
        let (betas, dps, speeds) = self.axes();
        let (mut force, mut moment) = (Vec::new(), Vec::new());
        for &w in &speeds {
            for &b in &betas {
                for &dp in &dps {
                    let c = self.cycle_at(motor, b, dp, w)?;
                    let (f, m) = self.resultants(&c, b, motor);
                    force.push(f);
                    moment.push(m);
                }
            }
        }
        let g = self.group;
        let grid = PulsationGrid::from_nodes(betas, dps, speeds, g.pistons(), force, moment);
        let mut t = PulsationTable::from_grid(grid);
        t.made_for = Some(MadeFor {
            z: g.pistons(),
            d_piston: (4.0 * g.piston_area() / PI).sqrt(),
            rb: g.valve_plate_radius(),
        });
        t.derived_from = Some(self.fingerprint());
        t.origin = "derived".into();
        Ok(t)
    }

    /// The table file's header lines (provenance, the command, the grid's
    /// range): `equation` names pump or motor.
    pub fn header(&self, motor: bool, command: &str) -> Vec<(&'static str, String)> {
        vec![
            ("provenance", "derived".into()),
            ("source", "piston model: one displacement chamber's steady cycle (valve plate openings, orifice law, gap leakage, fluid model) summed over the pistons, at each node of the grid; the valve-plate geometry is assumed (no manufacturer data)".into()),
            ("command", command.to_string()),
            ("operating_range", format!(
                "swivel 0 .. {:.3} deg, pressure difference up to {:.1} bar above {:.2} bar absolute at the low port and the case, {:.1} rpm and below (positive rotation)",
                self.beta_ref.to_degrees(), self.dp_ref / 1e5, P_LOW / 1e5, self.w_ref * 60.0 / TAU
            )),
            ("equation", if motor {
                "motor table (used in motor operation), computed with port A pressurised at positive swivel angle and stored in port A's reading convention (shaft angle + 180 deg, moment negated)".into()
            } else {
                "pump table, computed with port B pressurised at positive swivel angle; port A pressurised reads shaft angle + 180 deg with the moment negated".into()
            }),
        ]
    }
}

impl TableInputs<'_> {
    /// One revolution of the steady cycle at swivel angle `beta` [rad],
    /// pressure difference `dp` [Pa] and speed `w` [rad/s] (pump: port B
    /// pressurised; motor: port A) as CSV with units in the header: piston
    /// 0's pressure and its port's opening areas, and the sums over the
    /// pistons at each shaft angle - port flows into the machine, the
    /// torque the chamber pressures put on the shaft `sum p_i A ds_i/dphi`,
    /// the swivel moment by virtual work - beside the table's moment there
    /// (figures and checks).
    pub fn cycle_csv(
        &self,
        table: &PulsationTable,
        motor: bool,
        beta: f64,
        dp: f64,
        w: f64,
    ) -> Result<String, String> {
        use crate::model::valve_plate::Kidney;
        let c = self.cycle_at(motor, beta, dp, w)?;
        let g = self.group;
        let (z, n, a) = (g.pistons(), c.flows.len(), g.piston_area());
        let mut s = String::from(
            "shaft_angle_deg,piston_pressure_bar,area_A_mm2,area_B_mm2,Q_A_Lmin,Q_B_Lmin,shaft_torque_Nm,swivel_moment_Nm,table_moment_Nm\n",
        );
        for k in 0..n {
            let (mut qa, mut qb, mut t, mut m) = (0.0, 0.0, 0.0, 0.0);
            for i in 0..z {
                let j = (k + i * n / z) % n;
                let (f, kin) = (&c.flows[j], g.piston(beta, c.theta[j]));
                qa += f.q_a;
                qb += f.q_b;
                t += f.p * a * kin.s_p;
                m -= a * (f.p - P_LOW) * kin.s_b;
            }
            let theta = c.theta[k];
            let grid_m = table.grid.as_ref().map_or(0.0, |gr| {
                let half = if motor { std::f64::consts::PI } else { 0.0 };
                let v = gr.resultant(beta, dp, w, theta + half, false).1 * dp;
                if motor {
                    -v
                } else {
                    v
                }
            });
            s += &format!(
                "{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.3},{:.3},{:.3}\n",
                theta.to_degrees(),
                c.flows[k].p / 1e5,
                self.plate.opening(Kidney::A, theta, a) * 1e6,
                self.plate.opening(Kidney::B, theta, a) * 1e6,
                qa * 6e4,
                qb * 6e4,
                t,
                m,
                grid_m
            );
        }
        Ok(s)
    }
}
