//! Port flows, shaft torque and losses.
//!
//! Sign convention (the same in every machine FMU): flows are positive INTO the
//! machine at each port (A, B, case drain); pressures are absolute; the shaft
//! torque is the torque the shaft applies TO the machine, positive in the
//! direction of positive shaft speed. With positive speed and positive swivel
//! angle the pistons carry oil from A to B: as a pump A is the inlet and B the
//! outlet; fed from A at high pressure the machine motors (negative torque).
//!
//! Losses grow with pressure and speed, so they do not vanish as beta -> 0:
//! - cross-port leakage B -> A: laminar `k_int (pB - pA)` plus the compression
//!   loss of the dead volume `Vc (pB - pA)/K |w|/(2 pi)`;
//! - external leakage of each port to the case: `k_ext (p - p_case)`;
//! - shaft friction: `c_v w + (T_c0 + C_f Vmax |pB - pA| / (2 pi)) w/sqrt(w^2 + w_s^2)`.
//!
//! Exact power balance: `T w + pA QA + pB QB + pD QD = losses >= 0`.

/// Loss coefficients.
#[derive(Debug, Clone, Copy)]
pub struct LossModel {
    /// Cross-port laminar leakage [m3/(s.Pa)].
    pub k_int: f64,
    /// Leakage of each port to the case [m3/(s.Pa)].
    pub k_ext: f64,
    /// Dead volume compressed per revolution [m3].
    pub v_comp: f64,
    /// Oil bulk modulus for the compression loss [Pa].
    pub bulk_modulus: f64,
    /// Viscous shaft friction [N.m.s/rad].
    pub c_visc: f64,
    /// Constant Coulomb torque [N.m].
    pub t_coulomb: f64,
    /// Pressure-dependent Coulomb coefficient (times Vmax dp / 2 pi) [1].
    pub c_press: f64,
    /// Maximum displacement per revolution [m3].
    pub v_max: f64,
    /// Speed below which the Coulomb torque is faded in linearly [rad/s].
    pub w_smooth: f64,
}

/// Port flows, torque and loss terms at one instant.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PortResult {
    pub q_a: f64,
    pub q_b: f64,
    pub q_case: f64,
    pub torque: f64,
    /// Geometric flow A -> B [m3/s].
    pub q_geo: f64,
    pub loss_friction: f64,
    pub loss_leak_internal: f64,
    pub loss_leak_external: f64,
}

impl PortResult {
    pub fn loss_total(&self) -> f64 {
        self.loss_friction + self.loss_leak_internal + self.loss_leak_external
    }
}

impl LossModel {
    /// Shaft friction torque [N.m] at speed `w` [rad/s] and port pressure
    /// difference `dp` [Pa].
    pub fn friction_torque(&self, w: f64, dp: f64) -> f64 {
        let fade = w / (w * w + self.w_smooth * self.w_smooth).sqrt();
        let tau = std::f64::consts::TAU;
        self.c_visc * w + (self.t_coulomb + self.c_press * self.v_max * dp.abs() / tau) * fade
    }

    /// Flows and torque for displacement `disp` [m3/rev] (signed with beta),
    /// shaft speed `w`, absolute pressures.
    pub fn evaluate(&self, disp: f64, w: f64, pa: f64, pb: f64, pd: f64) -> PortResult {
        let tau = std::f64::consts::TAU;
        let q_geo = disp * w / tau;
        let dp = pb - pa;
        let q_x = self.k_int * dp + self.v_comp * dp / self.bulk_modulus * w.abs() / tau;
        let q_ea = self.k_ext * (pa - pd);
        let q_eb = self.k_ext * (pb - pd);
        let t_f = self.friction_torque(w, dp);
        PortResult {
            q_a: q_geo - q_x + q_ea,
            q_b: -q_geo + q_x + q_eb,
            q_case: -(q_ea + q_eb),
            torque: disp * dp / tau + t_f,
            q_geo,
            loss_friction: t_f * w,
            loss_leak_internal: q_x * dp,
            loss_leak_external: q_ea * (pa - pd) + q_eb * (pb - pd),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> LossModel {
        LossModel {
            k_int: 2e-12,
            k_ext: 1e-12,
            v_comp: 5e-5,
            bulk_modulus: 1.6e9,
            c_visc: 0.02,
            t_coulomb: 3.0,
            c_press: 0.01,
            v_max: 360e-6,
            w_smooth: 1.0,
        }
    }

    #[test]
    fn power_balance_four_quadrants() {
        let m = model();
        for &(disp, w, pa, pb) in &[
            (300e-6, 157.0, 1e5, 250e5),  // pump
            (300e-6, 157.0, 250e5, 1e5),  // motor
            (-200e-6, 157.0, 1e5, 250e5), // over centre: motor fed from B
            (200e-6, -100.0, 250e5, 1e5), // reverse rotation pump into A
            (0.0, 157.0, 1e5, 300e5),     // deadhead: losses remain
            (100e-6, 0.0, 1e5, 200e5),    // standstill
        ] {
            let r = m.evaluate(disp, w, pa, pb, 2e5);
            let p_in = r.torque * w + pa * r.q_a + pb * r.q_b + 2e5 * r.q_case;
            assert!(
                (p_in - r.loss_total()).abs() <= 1e-9 * (1.0 + r.loss_total().abs()),
                "{p_in} vs {}",
                r.loss_total()
            );
            assert!(r.loss_total() >= 0.0);
            assert!((r.q_a + r.q_b + r.q_case).abs() < 1e-18);
        }
        // losses do not vanish at zero displacement
        let r = m.evaluate(0.0, 157.0, 1e5, 300e5, 1e5);
        assert!(r.loss_total() > 100.0);
    }
}
