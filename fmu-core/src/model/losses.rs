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
//! - shaft friction, see [`LossModel::friction_torque`]: viscous `c_v w`
//!   plus a dry friction between the Coulomb torque
//!   `T_c = T_c0 + C_f Vmax |pB - pA| / (2 pi)` and the breakaway torque
//!   `T_b = max(T_c, T_b0 + C_b Vmax |pB - pA| / (2 pi))`; at standstill it
//!   holds the hydraulic torque up to `T_b` (the starting torque).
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
    /// Constant part of the breakaway (starting) torque [N.m].
    pub t_breakaway: f64,
    /// Pressure-dependent breakaway coefficient (times Vmax dp / 2 pi) [1].
    pub c_breakaway: f64,
    /// Speed scale of the standstill region [rad/s]: the dry friction is
    /// regularised over it and its Stribeck rise towards `T_b` decays with it.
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
    /// Coulomb and breakaway torque magnitudes `(T_c, T_b)` [N.m] at the port
    /// pressure difference `dp` [Pa]. The breakaway torque is never below the
    /// Coulomb torque: a contact starts sliding at its static limit.
    pub fn dry_friction(&self, dp: f64) -> (f64, f64) {
        let load = self.v_max * dp.abs() / std::f64::consts::TAU;
        let t_c = self.t_coulomb + self.c_press * load;
        let t_b = (self.t_breakaway + self.c_breakaway * load).max(t_c);
        (t_c, t_b)
    }

    /// Shaft friction torque [N.m] (the part of the shaft torque the shaft
    /// spends on friction) at speed `w` [rad/s], port pressure difference
    /// `dp` [Pa] and hydraulic shaft torque `t_hyd` [N.m] (what the shaft
    /// applies to the pistons, e.g. `disp dp / 2 pi`).
    ///
    /// The speed is an input (no shaft state), so at `w = 0` the friction
    /// has no direction of its own: static friction holds the hydraulic
    /// torque, `-clamp(t_hyd, -T_b, T_b)`, the starting torque a blocked
    /// shaft measures. Moving, the dry friction opposes the motion with
    /// `T_c + (T_b - T_c) exp(-(w/w_s)^2)` (Stribeck rise at low speed),
    /// faded in by `r = |w|/sqrt(w^2 + w_s^2)` as before; the rest, `1 - r`,
    /// keeps the part of the standstill holding torque that opposes the
    /// motion. Every moving term opposes `w`, so `T_f w >= 0` at every speed;
    /// the torque is continuous except at `w = 0`: continuous from the side
    /// the hydraulic torque would turn the shaft (friction keeps holding
    /// there), a step of `|clamp(t_hyd, -T_b, T_b)| <= T_b` from the other
    /// (the shaft torque stays non-decreasing in `w`: a restoring step).
    pub fn friction_torque(&self, w: f64, dp: f64, t_hyd: f64) -> f64 {
        let (t_c, t_b) = self.dry_friction(dp);
        let hold = -t_hyd.clamp(-t_b, t_b);
        if w == 0.0 {
            return hold;
        }
        let ws = self.w_smooth;
        let x = w / ws;
        let sliding = t_c + (t_b - t_c) * (-x * x).exp();
        let r = w.abs() / (w * w + ws * ws).sqrt();
        // only the holding share that opposes the motion: never a drive
        let held = (w.signum() * hold).max(0.0);
        self.c_visc * w + w.signum() * (r * sliding + (1.0 - r) * held)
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
        let t_hyd = disp * dp / tau;
        let t_f = self.friction_torque(w, dp, t_hyd);
        PortResult {
            q_a: q_geo - q_x + q_ea,
            q_b: -q_geo + q_x + q_eb,
            q_case: -(q_ea + q_eb),
            torque: t_hyd + t_f,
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
            t_breakaway: 8.0,
            c_breakaway: 0.02,
            v_max: 360e-6,
            w_smooth: 1.0,
        }
    }

    /// Shaft + port power against the losses, and the losses >= 0.
    fn assert_balance(m: &LossModel, disp: f64, w: f64, pa: f64, pb: f64) {
        let r = m.evaluate(disp, w, pa, pb, 2e5);
        let p_in = r.torque * w + pa * r.q_a + pb * r.q_b + 2e5 * r.q_case;
        assert!(
            (p_in - r.loss_total()).abs() <= 1e-9 * (1.0 + r.loss_total().abs()),
            "disp {disp} w {w}: {p_in} vs {}",
            r.loss_total()
        );
        assert!(r.loss_friction >= 0.0, "disp {disp} w {w}");
        assert!(r.loss_total() >= 0.0);
        assert!((r.q_a + r.q_b + r.q_case).abs() < 1e-18);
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
            assert_balance(&m, disp, w, pa, pb);
        }
        // standstill and the speeds around the smoothing speed (1 rad/s),
        // both rotations, both signs of displacement, either port loaded:
        // the holding torque must never turn into a drive once moving
        for disp in [300e-6, -300e-6, 1e-8, -1e-8, 0.0] {
            for (pa, pb) in [(1e5, 250e5), (250e5, 1e5), (1e5, 1e5)] {
                for w in [0.0, 1e-9, 1e-3, 0.1, 0.5, 1.0, 2.0, 5.0, 30.0] {
                    assert_balance(&m, disp, w, pa, pb);
                    assert_balance(&m, disp, -w, pa, pb);
                }
            }
        }
        // losses do not vanish at zero displacement
        let r = m.evaluate(0.0, 157.0, 1e5, 300e5, 1e5);
        assert!(r.loss_total() > 100.0);
    }

    /// At w = 0 the shaft holds the machine: the closed form from the test
    /// model's coefficients, written out by hand.
    #[test]
    fn standstill_holds_up_to_the_breakaway_torque() {
        let m = model();
        // 200 bar: Vmax dp / 2 pi = 360e-6 * 200e5 / 2 pi = 1145.916 N.m
        let load = 360e-6 * 200e5 / std::f64::consts::TAU;
        let t_b = 8.0 + 0.02 * load; // 30.918 N.m > T_c = 3 + 0.01 load
        assert!((t_b - 30.918).abs() < 1e-3);
        for (disp, sign) in [(100e-6, 1.0), (-100e-6, -1.0)] {
            // hydraulic torque 318.3 N.m: the shaft holds it less T_b
            let t_hyd = disp * 200e5 / std::f64::consts::TAU;
            let r = m.evaluate(disp, 0.0, 1e5, 201e5, 1e5);
            assert!(
                (r.torque - (t_hyd - sign * t_b)).abs() < 1e-9,
                "{}",
                r.torque
            );
            assert_eq!(r.loss_friction, 0.0);
        }
        // below the breakaway torque friction alone holds: no shaft torque
        for disp in [1e-6, -1e-6, 0.0] {
            let r = m.evaluate(disp, 0.0, 1e5, 201e5, 1e5);
            assert!(r.torque.abs() < 1e-12, "{disp}: {}", r.torque);
        }
        // a breakaway set below the Coulomb torque starts at the Coulomb torque
        let low = LossModel {
            t_breakaway: 0.0,
            c_breakaway: 0.0,
            ..m
        };
        let r = low.evaluate(100e-6, 0.0, 1e5, 201e5, 1e5);
        let t_c = 3.0 + 0.01 * load;
        assert!((r.torque - (100e-6 * 200e5 / std::f64::consts::TAU - t_c)).abs() < 1e-9);
    }

    /// Shaft torque at speed `w` [rad/s], pump at 200 bar.
    fn torque_at(m: &LossModel, disp: f64, w: f64) -> f64 {
        m.evaluate(disp, w, 1e5, 201e5, 1e5).torque
    }

    /// No jump as w passes through +/- w_s, and a bounded slope everywhere
    /// but at 0: `|dT/dw| <= 3 T_b / w_s + c_v` (fade-in, Stribeck decay and
    /// the holding share each at most `T_b / w_s`).
    #[test]
    fn shaft_torque_is_continuous_through_the_smoothing_speed() {
        let m = model();
        let ws = m.w_smooth;
        let t_b = 8.0 + 0.02 * 360e-6 * 200e5 / std::f64::consts::TAU;
        let slope = 3.0 * t_b / ws + m.c_visc;
        for disp in [100e-6, -100e-6, 1e-6] {
            for w0 in [ws, -ws] {
                let d = 1e-6 * ws;
                let jump = (torque_at(&m, disp, w0 + d) - torque_at(&m, disp, w0 - d)).abs();
                assert!(jump <= slope * 2.0 * d, "{disp} at {w0}: {jump}");
            }
            let n = 4000;
            let dw = 10.0 * ws / n as f64;
            for i in 1..n {
                for side in [1.0, -1.0] {
                    let (w1, w2) = (side * i as f64 * dw, side * (i + 1) as f64 * dw);
                    let jump = (torque_at(&m, disp, w2) - torque_at(&m, disp, w1)).abs();
                    assert!(jump <= slope * dw, "{disp} at {w1}: {jump}");
                }
            }
            // at zero: continuous on the side the friction holds against,
            // a restoring jump of at most T_b on the other
            let t0 = torque_at(&m, disp, 0.0);
            let tp = torque_at(&m, disp, 1e-9);
            let tn = torque_at(&m, disp, -1e-9);
            assert!(
                (tp - t0).abs() < 1e-6 || (tn - t0).abs() < 1e-6,
                "{tn} {t0} {tp}"
            );
            assert!((tp - tn).abs() <= t_b + 1e-6, "{tn} {tp}");
            assert!(
                tn <= t0 + 1e-9 && t0 <= tp + 1e-9,
                "monotone: {tn} {t0} {tp}"
            );
        }
        // far from standstill the dry friction is the Coulomb torque again
        let t_c = 3.0 + 0.01 * 360e-6 * 200e5 / std::f64::consts::TAU;
        let t_hyd = 100e-6 * 200e5 / std::f64::consts::TAU;
        let t = torque_at(&m, 100e-6, 157.0);
        assert!((t - t_hyd - 0.02 * 157.0 - t_c).abs() < 1e-3 * t_c, "{t}");
    }
}
