//! P2 setting piston: a chain link as in the PVplus ([`super::chain_link`]),
//! but the setting piston axis is inclined at `alpha` to the shaft axis, so the
//! height of the piston pin (the thesis's "vertical length of the actuator"
//! `Lact`) changes with the swivel angle.
//!
//! The thesis (4.3.3) kept the PVplus formula and replaced the constant `Lact`
//! by a straight line between two measured points, `Lact1` = 75.83 mm at the
//! min swivel angle `b1` and `Lact2` = 82.87 mm at the max `b2`, then projected
//! the horizontal pin travel onto the inclined axis. This module solves the
//! inclined geometry exactly and keeps the thesis's approximation as
//! [`P2Chain::x_linear`] for comparison.
//!
//! Geometry (thesis input names; where the thesis text is silent the
//! definitions are ours). Lengths in metres, angles in radians; horizontal
//! distances are signed `x` coordinates in the mechanism frame of [`super`]
//! (origin at the swivel axis C, `x` towards the barrel, `y` up):
//! - chain attachment on the swash plate at `beta = 0`: `A0 = (dcs, dl2s)`
//!   (`dcs` negative: behind C on the swash-plate side; in PVplus terms
//!   `dcs = dess - Rswash`); `A(beta) = R(-beta) A0`;
//! - piston pin `B` on the piston axis, a straight line with direction
//!   `e = (cos alpha, sin alpha)` (pointing from the swash plate into the
//!   bore; `alpha > 0`: the pin rises as the piston retracts, as the thesis's
//!   Lact1 < Lact2). The axis is located by the pin at the max angle: at
//!   `beta = b2` the pin is one chain length from `A(b2)` at height `Lact2`,
//!   `B2 = (A(b2)_x + sqrt(Lchain^2 - (Lact2 - A(b2)_y)^2), Lact2)`;
//!   `B(beta) = B2 + u(beta) e` with the exact closure `|B - A| = Lchain`
//!   ([`super::geometry::slider`]). `Lact1` is not needed by the exact model
//!   (it follows from `alpha`: [`P2Chain::lact_exact`] at `b1`;
//!   [`P2Chain::alpha_matching_lact1`] gives the `alpha` that reproduces it);
//! - piston: length `l2` from the pin to its rear face `B + l2 e`; its end
//!   stop at `x = l1` on the axis: the stop position of the pin is
//!   `u_stop = (l1 - B2_x)/cos(alpha) - l2`; the piston must not reach it
//!   inside `[b1, b2]` (it touches it at `b2` when
//!   `l1 = B2_x + l2 cos(alpha)`);
//! - source coordinate `x = u_stop - u(beta)`: the piston's travel from its
//!   end stop, positive as it extends towards the swash plate (the direction
//!   of its pressure force; it destrokes, `dx/dbeta < 0`); the setting
//!   chamber volume is its dead volume plus `A x`;
//! - `Rswash` (cradle radius) only places the cradle point in the drawing;
//!   `m` (piston and chain mass) is carried for the machine, which lumps it on
//!   the piston (`m (dx/dbeta)^2`), not used by the kinematics.

use super::geometry::{body_point, slider};
use super::{require_finite, Kinematics, Mechanism};

/// Tolerance for the piston end stop lying exactly at `b2` [m].
const STOP_TOLERANCE: f64 = 1e-6;

/// The P2 setting mechanism's inputs, named as in the thesis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct P2ChainParams {
    /// Minimum swivel angle, where `Lact1` was measured [rad].
    pub b1: f64,
    /// Maximum swivel angle, where `Lact2` was measured [rad].
    pub b2: f64,
    /// Height of the piston pin above C at `b1` (thesis: min vertical length of
    /// the actuator) [m]; used by the thesis's linear approximation only.
    pub lact1: f64,
    /// Height of the piston pin above C at `b2` (max vertical length of the
    /// actuator) [m]; locates the inclined piston axis.
    pub lact2: f64,
    /// Height of the chain attachment on the swash plate above C at beta = 0 [m].
    pub dl2s: f64,
    /// `x` of the chain attachment on the swash plate at beta = 0 [m]
    /// (negative: behind C).
    pub dcs: f64,
    /// Swash plate cradle radius [m] (drawing only).
    pub rswash: f64,
    /// Chain link length between its pins [m].
    pub lchain: f64,
    /// Mass of the setting piston and chain link [kg].
    pub m: f64,
    /// `x` of the piston end stop [m].
    pub l1: f64,
    /// Piston length, pin to rear face [m].
    pub l2: f64,
    /// Inclination of the piston axis to the shaft axis [rad].
    pub alpha: f64,
}

/// P2 chain link to an inclined setting piston, exact geometry.
#[derive(Debug, Clone)]
pub struct P2Chain {
    /// The inputs.
    pub p: P2ChainParams,
    pin2: [f64; 2],
    u_stop: f64,
}

fn unit(alpha: f64) -> [f64; 2] {
    [alpha.cos(), alpha.sin()]
}

/// Pin position at `b2` (height `lact2`, one chain length from the
/// attachment), or None if the chain cannot reach that height.
fn pin_at_b2(p: &P2ChainParams) -> Option<[f64; 2]> {
    let a2 = body_point([p.dcs, p.dl2s], p.b2).0;
    let dy = p.lact2 - a2[1];
    let h2 = p.lchain * p.lchain - dy * dy;
    (h2 > 0.0).then(|| [a2[0] + h2.sqrt(), p.lact2])
}

impl P2Chain {
    /// Validates the inputs; `prefix` (with its trailing dot, e.g.
    /// `"setting_piston_A."`) names the parameters in the messages. Errors if
    /// `b2 <= b1`, a length is not positive, `|alpha| >= 80 deg`, the chain
    /// cannot reach the pin height `Lact2` at `b2` or the inclined axis
    /// anywhere in `[b1, b2]`, the linear approximation's `Lact(beta)` cannot
    /// be reached, or the piston would hit its end stop before `b2`.
    pub fn new(prefix: &str, p: P2ChainParams) -> Result<P2Chain, String> {
        let pre = prefix;
        require_finite(
            pre,
            &[
                ("b1", p.b1),
                ("b2", p.b2),
                ("Lact1", p.lact1),
                ("Lact2", p.lact2),
                ("dl2s", p.dl2s),
                ("dcs", p.dcs),
                ("Rswash", p.rswash),
                ("Lchain", p.lchain),
                ("m", p.m),
                ("l1", p.l1),
                ("l2", p.l2),
                ("alpha", p.alpha),
            ],
        )?;
        if p.b2 <= p.b1 {
            return Err(format!(
                "{pre}b2 = {:.3} deg must exceed {pre}b1 = {:.3} deg",
                p.b2.to_degrees(),
                p.b1.to_degrees()
            ));
        }
        for (n, v) in [("Rswash", p.rswash), ("Lchain", p.lchain), ("l2", p.l2)] {
            if v <= 0.0 {
                return Err(format!("{pre}{n} = {:.3} mm must be positive", v * 1e3));
            }
        }
        if p.m < 0.0 {
            return Err(format!("{pre}m = {} kg must not be negative", p.m));
        }
        if p.alpha.abs() >= 80f64.to_radians() {
            return Err(format!(
                "{pre}alpha = {:.2} deg: the piston axis inclination must be below 80 deg",
                p.alpha.to_degrees()
            ));
        }
        let a2 = body_point([p.dcs, p.dl2s], p.b2).0;
        let pin2 = pin_at_b2(&p).ok_or_else(|| {
            format!(
                "{pre}Lchain = {:.2} mm cannot reach the piston pin height {pre}Lact2 = {:.2} mm from the chain attachment (height {:.2} mm at b2 = {:.2} deg)",
                p.lchain * 1e3,
                p.lact2 * 1e3,
                a2[1] * 1e3,
                p.b2.to_degrees()
            )
        })?;
        let e = unit(p.alpha);
        if (pin2[0] - a2[0]) * e[0] + (pin2[1] - a2[1]) * e[1] <= 0.0 {
            return Err(format!(
                "{pre}alpha = {:.2} deg: the chain would make more than 90 deg with the piston axis at b2",
                p.alpha.to_degrees()
            ));
        }
        let u_stop = (p.l1 - pin2[0]) / p.alpha.cos() - p.l2;
        let m = P2Chain { p, pin2, u_stop };
        let n = 400;
        for i in 0..=n {
            let b = p.b1 + (p.b2 - p.b1) * i as f64 / n as f64;
            let (u, du, _, valid) = m.u(b);
            if !valid || !du.is_finite() {
                return Err(format!(
                    "{pre}Lchain = {:.2} mm: the chain cannot reach the inclined piston axis at beta = {:.3} deg",
                    p.lchain * 1e3,
                    b.to_degrees()
                ));
            }
            if u > m.u_stop + STOP_TOLERANCE {
                return Err(format!(
                    "{pre}l1 = {:.2} mm / {pre}l2 = {:.2} mm: the piston end stop lies inside the swivel range: the piston reaches it at beta = {:.3} deg, before b2 = {:.3} deg",
                    p.l1 * 1e3,
                    p.l2 * 1e3,
                    b.to_degrees(),
                    p.b2.to_degrees()
                ));
            }
            if !m.pin_x_linear(b).is_finite() {
                return Err(format!(
                    "{pre}Lact1 = {:.2} mm / {pre}Lact2 = {:.2} mm: the chain cannot reach the linearly interpolated pin height at beta = {:.3} deg",
                    p.lact1 * 1e3,
                    p.lact2 * 1e3,
                    b.to_degrees()
                ));
            }
        }
        Ok(m)
    }

    /// The piston axis inclination [rad] for which the exact pin height at
    /// `b1` equals `Lact1`, with all other inputs as given (`p.alpha` is
    /// ignored): derives `alpha` from the thesis's two measured heights.
    pub fn alpha_matching_lact1(p: &P2ChainParams) -> Result<f64, String> {
        let pin2 = pin_at_b2(p).ok_or("Lchain cannot reach the pin height Lact2 at b2")?;
        let height = |alpha: f64| {
            let (u, _, _, valid) = slider([p.dcs, p.dl2s], pin2, unit(alpha), p.lchain, 1.0, p.b1);
            valid.then(|| pin2[1] + u * alpha.sin() - p.lact1)
        };
        // Scan |alpha| < 60 deg outwards from 0 for a sign change between two
        // assemblable inclinations, then bisect.
        let n = 240;
        let lim = 60f64.to_radians();
        let mut bracket = None;
        'scan: for i in 0..n {
            for sgn in [1.0, -1.0] {
                let (a0, a1) = (
                    sgn * lim * i as f64 / n as f64,
                    sgn * lim * (i + 1) as f64 / n as f64,
                );
                if let (Some(f0), Some(f1)) = (height(a0), height(a1)) {
                    if f0 == 0.0 {
                        return Ok(a0);
                    }
                    if f0 * f1 <= 0.0 {
                        bracket = Some((a0, a1, f0));
                        break 'scan;
                    }
                }
            }
        }
        let Some((mut lo, mut hi, flo)) = bracket else {
            return Err(format!(
                "no piston axis inclination within +-60 deg gives the pin height Lact1 = {:.2} mm at b1",
                p.lact1 * 1e3
            ));
        };
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            let f = height(mid).ok_or("the chain cannot reach the piston axis at b1")?;
            if (f > 0.0) == (flo > 0.0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(0.5 * (lo + hi))
    }

    fn u(&self, beta: f64) -> (f64, f64, f64, bool) {
        slider(
            [self.p.dcs, self.p.dl2s],
            self.pin2,
            unit(self.p.alpha),
            self.p.lchain,
            1.0,
            beta,
        )
    }

    /// Piston pin position at `beta` [m].
    pub fn pin(&self, beta: f64) -> [f64; 2] {
        let (u, _, _, _) = self.u(beta);
        let e = unit(self.p.alpha);
        [self.pin2[0] + u * e[0], self.pin2[1] + u * e[1]]
    }

    /// Exact pin height above C (the thesis's `Lact`) at `beta` [m].
    pub fn lact_exact(&self, beta: f64) -> f64 {
        self.pin(beta)[1]
    }

    /// The thesis's linear `Lact(beta)` between `(b1, Lact1)` and `(b2, Lact2)` [m].
    pub fn lact_linear(&self, beta: f64) -> f64 {
        let p = &self.p;
        p.lact1 + (p.lact2 - p.lact1) * (beta - p.b1) / (p.b2 - p.b1)
    }

    /// Horizontal pin position of the PVplus formula at the height
    /// `lact_linear(beta)` [m] (NaN if the chain cannot reach it).
    fn pin_x_linear(&self, beta: f64) -> f64 {
        let a = body_point([self.p.dcs, self.p.dl2s], beta).0;
        let dy = self.lact_linear(beta) - a[1];
        a[0] + (self.p.lchain * self.p.lchain - dy * dy).sqrt()
    }

    /// The thesis's approximation of the source coordinate [m]: the PVplus
    /// formula with `lact_linear(beta)`, horizontal pin travel from `b2`
    /// projected onto the inclined axis (divided by `cos(alpha)`), offset to
    /// share the exact model's value at `b2` (the end stop clearance).
    pub fn x_linear(&self, beta: f64) -> f64 {
        let x2 = self.u_stop - self.u(self.p.b2).0;
        x2 + (self.pin_x_linear(self.p.b2) - self.pin_x_linear(beta)) / self.p.alpha.cos()
    }

    /// Travel left between the piston and its end stop at `b2` [m] (zero: the
    /// end stop is the max swivel angle).
    pub fn end_stop_clearance(&self) -> f64 {
        self.u_stop - self.u(self.p.b2).0
    }
}

impl Mechanism for P2Chain {
    fn kind(&self) -> &'static str {
        "p2_chain"
    }

    fn kinematics(&self, beta: f64) -> Kinematics {
        let (u, du, ddu, valid) = self.u(beta);
        Kinematics::new(self.u_stop - u, -du, -ddu, valid)
    }

    fn points(&self, beta: f64) -> Vec<(&'static str, [f64; 2])> {
        let e = unit(self.p.alpha);
        let a = body_point([self.p.dcs, self.p.dl2s], beta).0;
        let b = self.pin(beta);
        let cradle = body_point([-self.p.rswash, 0.0], beta).0;
        let ustop = self.u_stop + self.p.l2;
        vec![
            ("cradle", cradle),
            ("A (chain on swash plate)", a),
            ("B (piston pin)", b),
            (
                "piston rear face",
                [b[0] + self.p.l2 * e[0], b[1] + self.p.l2 * e[1]],
            ),
            (
                "piston end stop",
                [self.pin2[0] + ustop * e[0], self.pin2[1] + ustop * e[1]],
            ),
        ]
    }

    fn equations_html(&self) -> String {
        r#"<h3>Setting piston: chain link to an inclined piston (P2)</h3>
<p>Chain attachment on the swash plate <code>A(&beta;) = R(-&beta;) (dcs, dl2s)</code>. The setting piston
axis is inclined at <code>&alpha;</code>: direction <code>e = (cos &alpha;, sin &alpha;)</code>, through the pin
position at the max angle <code>B2 = (A<sub>x</sub>(b2) + sqrt(Lchain&sup2; - (Lact2 - A<sub>y</sub>(b2))&sup2;), Lact2)</code>.
Piston pin <code>B = B2 + u e</code>; exact loop closure <code>|B - A| = Lchain</code> gives, with
<code>d = B2 - A</code>, <code>u = -(d&middot;e) + sqrt((d&middot;e)&sup2; - |d|&sup2; + Lchain&sup2;)</code>, and the pin height
(the thesis's <code>Lact</code>) <code>Lact(&beta;) = Lact2 + u(&beta;) sin &alpha;</code>.</p>
<p>Piston travel from its end stop (rear face <code>B + l2 e</code> reaches <code>x = l1</code> at
<code>u_stop = (l1 - B2<sub>x</sub>)/cos &alpha; - l2</code>): <code>x = u_stop - u(&beta;)</code>, lever arm
<code>dx/d&beta; = -(w&middot;A')/(w&middot;e)</code> with the chain vector <code>w = B - A</code>, velocity
<code>v = (dx/d&beta;) d&beta;/dt</code>, torque by virtual work <code>T = F dx/d&beta;</code> (negative: the piston
destrokes). The mass <code>m</code> of piston and chain adds <code>m (dx/d&beta;)&sup2;</code> to the swivel inertia
and <code>-m (dx/d&beta;)(d&sup2;x/d&beta;&sup2;)(d&beta;/dt)&sup2;</code> to the torque.</p>
<p>The thesis's approximation (kept for comparison, not used in the simulation): the PVplus formula
with a horizontal piston at the height <code>Lact(&beta;) = Lact1 + (Lact2 - Lact1)(&beta; - b1)/(b2 - b1)</code>,
<code>x<sub>h</sub>(&beta;) = A<sub>x</sub> + sqrt(Lchain&sup2; - (Lact(&beta;) - A<sub>y</sub>)&sup2;)</code>, travel projected onto the
inclined axis: <code>x<sub>lin</sub> = (x<sub>h</sub>(b2) - x<sub>h</sub>(&beta;)) / cos &alpha;</code>.</p>"#
            .to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::super::chain_link::ChainLink;
    use super::super::test_kit::{
        self, central, distance, drawn_link, error_naming, solve_slider, sweep, Reference, Swing,
        Tally, DEG, H_BETA,
    };
    use super::*;
    use nalgebra::{Rotation2, Vector2};

    const PRE: &str = "setting_piston_A.";

    /// P2 105 sample values (assumed, no CAD data) around the thesis's
    /// Lact1 = 75.83 mm and Lact2 = 82.87 mm; `alpha` and `l1` as given here
    /// are rounded from the derived values (see `p2_105_derived`).
    fn p2_105_params() -> P2ChainParams {
        P2ChainParams {
            b1: 0.0,
            b2: 18.0 * DEG,
            lact1: 0.07583,
            lact2: 0.08287,
            dl2s: 0.070,
            dcs: -0.020,
            rswash: 0.073,
            lchain: 0.040,
            m: 0.35,
            l1: 0.07461,
            l2: 0.035,
            alpha: 17.95 * DEG,
        }
    }

    /// Sample with `alpha` derived from both thesis heights and the end stop
    /// exactly at b2.
    fn p2_105_derived(dl2s: f64) -> P2Chain {
        let mut p = p2_105_params();
        p.dl2s = dl2s;
        p.alpha = P2Chain::alpha_matching_lact1(&p).unwrap();
        let pin2 = pin_at_b2(&p).unwrap();
        p.l1 = pin2[0] + p.l2 * p.alpha.cos();
        P2Chain::new(PRE, p).unwrap()
    }

    /// Independent x: pin at b2 from the height Lact2 and the chain length,
    /// the axis through it, pin at beta by bisection, travel from the end stop.
    fn x_indep(c: &P2Chain, beta: f64) -> f64 {
        let p = &c.p;
        let a0 = Vector2::new(p.dcs, p.dl2s);
        let a2 = Rotation2::new(-p.b2) * a0;
        let b2 = Vector2::new(
            a2.x + (p.lchain.powi(2) - (p.lact2 - a2.y).powi(2)).sqrt(),
            p.lact2,
        );
        let e = Vector2::new(p.alpha.cos(), p.alpha.sin());
        // end stop: the rear face b + l2 e reaches x = l1
        let u_stop = (p.l1 - b2.x) / e.x - p.l2;
        let a = Rotation2::new(-beta) * a0;
        let u = solve_slider(a, b2, e, p.lchain);
        let pin = b2 + e * u;
        assert!(((pin - a).norm() - p.lchain).abs() < 1e-12);
        u_stop - u
    }

    #[test]
    fn matches_independent_loop_closure_lever_and_velocity() {
        let mut cases = vec![P2Chain::new(PRE, p2_105_params()).unwrap()];
        for (alpha, l1) in [(0.0, 0.09), (-10.0 * DEG, 0.08), (30.0 * DEG, 0.075)] {
            let mut p = p2_105_params();
            p.alpha = alpha;
            p.l1 = l1;
            cases.push(P2Chain::new(PRE, p).unwrap());
        }
        let mut tally = Tally::default();
        for c in &cases {
            let (bmin, bmax) = (c.p.b1, c.p.b2);
            let x = |b: f64| x_indep(c, b);
            let stroke = (x(bmin) - x(bmax)).abs();
            assert!(stroke > 0.015, "stroke {stroke}");
            let r = Reference::new(c, &x, 9_000.0, stroke);
            r.check(sweep(bmin, bmax, 200), &mut tally, |_, k, t| {
                assert!(k.x >= -STOP_TOLERANCE, "piston beyond its end stop");
                assert!(t < 0.0, "the setting piston destrokes");
            });
            Swing::across(bmin, bmax, 0.3).check(c, &x, &mut tally);
        }
        println!("P2 chain: {}", tally.report());
    }

    #[test]
    fn same_as_the_verified_chain_link_on_the_same_axis() {
        // The PVplus chain link with an inclined axis through (0, Lact) is the
        // same mechanism when Lact is the axis's height at x = 0.
        for alpha in [0.0, 12.0 * DEG, 17.95 * DEG, -8.0 * DEG] {
            let mut p = p2_105_params();
            p.alpha = alpha;
            p.l1 = 0.1;
            let c = P2Chain::new(PRE, p).unwrap();
            let lact_axis = c.pin2[1] - c.pin2[0] * alpha.tan();
            let rswash = 0.073;
            let chain = ChainLink::new(
                rswash,
                p.dcs + rswash,
                p.dl2s,
                lact_axis,
                p.lchain,
                alpha,
                p.b2,
            );
            let x2 = c.kinematics(p.b2).x;
            for b in sweep(p.b1, p.b2, 40) {
                let (kp, kc) = (c.kinematics(b), chain.kinematics(b));
                assert!(
                    (kp.x - x2 - kc.x).abs() < 1e-12,
                    "{} vs {}",
                    kp.x - x2,
                    kc.x
                );
                assert!((kp.dx - kc.dx).abs() < 1e-12);
                assert!((kp.ddx - kc.ddx).abs() < 1e-11);
            }
        }
    }

    #[test]
    fn derived_alpha_reproduces_both_thesis_heights() {
        let c = p2_105_derived(0.070);
        assert!((c.lact_exact(c.p.b1) - 0.07583).abs() < 1e-12);
        assert!((c.lact_exact(c.p.b2) - 0.08287).abs() < 1e-15);
        assert!(c.end_stop_clearance().abs() < 1e-12);
        assert!(c.kinematics(c.p.b2).x.abs() < 1e-12);
        // the rounded sample values in p2_105_params stay within 5 um of the thesis heights
        let r = P2Chain::new(PRE, p2_105_params()).unwrap();
        let miss = r.lact_exact(r.p.b1) - 0.07583;
        println!(
            "P2 105: derived alpha = {:.4} deg, l1 = {:.4} mm, B2 = ({:.3}, {:.3}) mm, stroke = {:.3} mm; rounded sample (alpha = 17.95 deg, l1 = 74.61 mm): Lact(b1) - Lact1 = {:.2} um, end stop clearance = {:.2} um",
            c.p.alpha / DEG,
            c.p.l1 * 1e3,
            c.pin2[0] * 1e3,
            c.pin2[1] * 1e3,
            c.kinematics(c.p.b1).x * 1e3,
            miss * 1e6,
            r.end_stop_clearance() * 1e6
        );
        assert!(miss.abs() < 5e-6);
        assert!(r.end_stop_clearance() >= 0.0 && r.end_stop_clearance() < 1e-5);
    }

    #[test]
    fn thesis_linear_lact_differs_from_the_exact_geometry() {
        // With alpha derived so that the exact pin passes through both thesis
        // points, both models agree at b1 and b2; in between the pin height is
        // not linear in beta, and the linear model's travel and lever arm differ.
        let mut rows = Vec::new();
        for dl2s in [0.078, 0.070, 0.060] {
            let c = p2_105_derived(dl2s);
            let (b1, b2) = (c.p.b1, c.p.b2);
            assert!((c.x_linear(b1) - c.kinematics(b1).x).abs() < 1e-12);
            assert!((c.x_linear(b2) - c.kinematics(b2).x).abs() < 1e-15);
            let (mut dx_max, mut dh_max, mut lever_rel, mut at) = (0.0f64, 0.0f64, 0.0f64, 0.0);
            for b in sweep(b1, b2, 400) {
                let d = (c.kinematics(b).x - c.x_linear(b)).abs();
                if d > dx_max {
                    dx_max = d;
                    at = b;
                }
                dh_max = dh_max.max((c.lact_exact(b) - c.lact_linear(b)).abs());
                let lever_lin = central(|bb| c.x_linear(bb), b, H_BETA);
                let lever = c.kinematics(b).dx;
                lever_rel = lever_rel.max((lever - lever_lin).abs() / lever.abs());
            }
            let stroke = c.kinematics(b1).x - c.kinematics(b2).x;
            rows.push((dl2s, c.p.alpha, dx_max, at, dh_max, lever_rel, stroke));
        }
        for (dl2s, alpha, dx, at, dh, lr, stroke) in &rows {
            println!(
                "P2 exact vs thesis linear Lact: dl2s = {:.0} mm, alpha = {:.3} deg: max |x_exact - x_linear| = {:.3} um at {:.2} deg (stroke {:.2} mm), max |Lact_exact - Lact_linear| = {:.1} um, max lever arm (torque) difference = {:.3} %",
                dl2s * 1e3,
                alpha / DEG,
                dx * 1e6,
                at / DEG,
                stroke * 1e3,
                dh * 1e6,
                lr * 100.0
            );
        }
        // the sample geometry (dl2s = 70 mm)
        let (_, _, dx, _, dh, lr, _) = rows[1];
        assert!(dx > 1e-6 && dx < 1e-4, "max |x_exact - x_linear| = {dx}");
        assert!(dh > 1e-5 && dh < 1e-3, "max pin height difference {dh}");
        assert!(lr > 1e-3 && lr < 0.05, "lever arm difference {lr}");
        // a steeper chain makes the linear fit worse
        assert!(rows[2].2 > rows[1].2 && rows[1].2 > rows[0].2);
    }

    #[test]
    fn constructor_rejects_bad_geometry_naming_the_parameter() {
        let ok = p2_105_params();
        let err = |f: &dyn Fn(&mut P2ChainParams), parts: &[&str]| {
            let mut p = ok;
            f(&mut p);
            error_naming(P2Chain::new(PRE, p), parts)
        };
        err(&|p| p.lchain = 0.005, &["setting_piston_A.Lchain"]);
        err(&|p| p.b2 = p.b1, &["setting_piston_A.b2"]);
        err(&|p| p.alpha = 85.0 * DEG, &["setting_piston_A.alpha"]);
        err(&|p| p.l1 = 0.070, &["setting_piston_A.l1", "end stop"]);
        err(&|p| p.l2 = -0.01, &["setting_piston_A.l2"]);
        err(&|p| p.lact1 = 0.02, &["setting_piston_A.Lact1"]);
        err(&|p| p.m = f64::NAN, &["setting_piston_A.m"]);
        // the chain reaches Lact2 at b2 but not the steep axis over the range
        err(
            &|p| {
                p.alpha = 70.0 * DEG;
                p.l1 = 0.2
            },
            &["setting_piston_A.Lchain"],
        );
    }

    #[test]
    fn drawing_and_equations() {
        let c = P2Chain::new(PRE, p2_105_params()).unwrap();
        // chain length preserved in the drawing
        drawn_link(&c, c.p.b2, 5, (1, 2), c.p.lchain);
        // at b2 the rear face is (almost) on the end stop
        let pts = c.points(c.p.b2);
        assert!(distance(pts[3].1, pts[4].1) < 1e-5);
        test_kit::drawing(&c, c.p.b1, c.p.b2, "P2");
        assert!(c.equations_html().contains("Lact1"));
    }
}
