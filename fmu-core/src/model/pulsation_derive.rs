//! Pulsation tables derived from the piston model: one displacement
//! chamber's steady cycle at the machine's reference point
//! ([`crate::model::displacement_chamber`]), summed over the `z` pistons into
//! the tables' resultant force and its point of application.
//!
//! The reference point: swivel angle at its largest magnitude `beta_ref`
//! (positive), the rated speed (positive rotation), the low port at
//! `p_low` = 1 bar absolute (also the case) and the other at `p_low + dp_ref`,
//! `dp_ref` the rated pressure. Pump table: port B at the high pressure.
//! Motor table: port A at the high pressure (at positive speed and angle the
//! machine then motors), stored in the tables' convention for port A (read
//! half a turn on with `y` mirrored: see `Machine::pulsation_lever`), so
//! that reading it back gives the cycle's own resultant.
//!
//! From the pistons' gauge pressures `p_i - p_low` (the tables scale with
//! `|p_B - p_A|`): `F = A sum (p_i - p_low)` and
//! `F y = A sum (p_i - p_low) Rb cos(theta_i)`, `Rb` the pitch radius of
//! the bores on the valve plate. For the inline group
//! `pressure_torque(beta, F, y)` is then exactly the pistons' virtual-work
//! moment `-A sum (p_i - p_low) ds_i/dbeta`; for the bent-axis group it is
//! the form's approximation, and the header states its largest deviation at
//! the reference point (`form_error`).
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
use crate::model::pumping_group::PumpingGroup;
use crate::model::valve_plate::ValvePlate;

/// Points of a derived table over one revolution.
pub const TABLE_POINTS: usize = 360;
/// Relative tolerance of the cycle integration of a derived table.
pub const DERIVE_RTOL: f64 = 1e-8;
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
            plate: self.plate.clone(),
            fluid: self.fluid.clone(),
            v_dead: self.v_dead,
            s_max: innermost_position(self.group, self.beta_min, self.beta_max),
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

    /// Samples per revolution of the chamber cycle: a multiple of `z` and
    /// of [`TABLE_POINTS`] (every piston's angle and every table angle on
    /// the grid), at least 3600 (0.1 deg).
    pub fn cycle_samples(&self) -> usize {
        let z = self.group.pistons();
        let l = lcm(z, TABLE_POINTS);
        l * 3600usize.div_ceil(l)
    }

    /// The chamber's steady cycle at the reference point.
    pub fn cycle(&self, motor: bool) -> Result<SteadyCycle, String> {
        steady_cycle(
            &self.chamber(),
            &self.operating_point(motor),
            self.cycle_samples(),
            DERIVE_RTOL,
        )
    }

    /// The pump (`motor = false`) or motor table, and the largest
    /// deviation of the table form `pressure_torque(beta_ref, F, y)` from
    /// the pistons' virtual-work moment `-A sum (p_i - p_low) ds_i/dbeta`
    /// over the cycle, relative to the largest moment.
    pub fn derive(&self, motor: bool) -> Result<(PulsationTable, f64), String> {
        let cycle = self.cycle(motor)?;
        let g = self.group;
        let (z, n) = (g.pistons(), cycle.flows.len());
        let (a, rb) = (g.piston_area(), g.valve_plate_radius());
        let stride = n / TABLE_POINTS;
        let mut force = vec![0.0; TABLE_POINTS];
        let mut y = vec![0.0; TABLE_POINTS];
        let (mut worst, mut largest) = (0.0f64, 0.0f64);
        for j in 0..TABLE_POINTS {
            let (mut f, mut m, mut m_vw) = (0.0, 0.0, 0.0);
            for i in 0..z {
                let k = (j * stride + i * n / z) % n;
                let (dp, theta) = (cycle.flows[k].p - P_LOW, cycle.theta[k]);
                f += a * dp;
                m += a * dp * rb * theta.cos();
                m_vw -= a * dp * g.piston(self.beta_ref, theta).s_b;
            }
            let yy = if f.abs() > 0.0 { m / f } else { 0.0 };
            let m_tab = g.pressure_torque(self.beta_ref, f, yy);
            worst = worst.max((m_tab - m_vw).abs());
            largest = largest.max(m_vw.abs());
            // the motor table is kept in port A's reading convention: the
            // resultant at shaft angle phi is stored at phi + pi, mirrored
            let (slot, sign) = if motor {
                ((j + TABLE_POINTS / 2) % TABLE_POINTS, -1.0)
            } else {
                (j, 1.0)
            };
            force[slot] = f;
            y[slot] = sign * yy;
        }
        let mut t = PulsationTable::from_samples(force, y, self.dp_ref);
        t.made_for = Some(MadeFor {
            z,
            d_piston: (4.0 * a / PI).sqrt(),
            rb,
        });
        t.derived_from = Some(self.fingerprint());
        t.origin = "derived".into();
        Ok((t, worst / largest.max(1e-300)))
    }

    /// The table file's header lines (provenance, the command, the
    /// reference point, the form's error): `equation` names pump or motor.
    pub fn header(&self, motor: bool, command: &str, form_error: f64) -> Vec<(&'static str, String)> {
        let op = self.operating_point(motor);
        vec![
            ("provenance", "derived".into()),
            ("source", "piston model: one displacement chamber's steady cycle (valve plate openings, orifice law, gap leakage, fluid model) summed over the pistons; the valve-plate geometry is assumed (no manufacturer data)".into()),
            ("command", command.to_string()),
            ("reference_point", format!(
                "swivel {:.3} deg, {:.1} rpm, p_A {:.2} bar, p_B {:.2} bar, case {:.2} bar (absolute)",
                op.beta.to_degrees(), op.w * 60.0 / TAU, op.p_a / 1e5, op.p_b / 1e5, op.p_case / 1e5
            )),
            ("equation", if motor {
                "motor table (used in motor operation), computed with port A pressurised and stored in port A's reading convention (shaft angle + 180 deg, y mirrored)".into()
            } else {
                "pump table, computed with port B pressurised; port A pressurised reads shaft angle + 180 deg with y mirrored".into()
            }),
            ("form_error", format!("{form_error:.3e} (largest deviation of the table form from the pistons' virtual-work moment at the reference point, relative to the largest moment)")),
        ]
    }
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

fn lcm(a: usize, b: usize) -> usize {
    a / gcd(a, b).max(1) * b
}
