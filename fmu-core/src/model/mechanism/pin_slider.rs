//! V14 / V12 setting piston: a piston sliding on a straight axis in the end
//! cap, joined by a pin (a link with a joint at each end) to a point on the
//! yoke (the valve segment at the back of the barrel). V14: the piston axis
//! is normal to the shaft axis and sits on it (`thetas = 0`); V12: the same
//! with the piston axis inclined by `thetas`.
//!
//! The thesis (4.4.2, 4.4.3) lists the inputs `lact` ("length of the actuator
//! in top view"), `lpin` ("length of the pin in top view"), `xmin` ("setting
//! piston displacement at minimum setting angle") and `thetas` ("angle of the
//! setting piston"); its figures 4-71 .. 4-77 are lost, so the precise
//! definitions below are ours. The mechanism plane is the plane the barrel
//! swivels in (drawn in the thesis's top view); we use the frame of
//! [`super`]: origin at the swivel axis C, `x` along the shaft axis towards
//! the barrel, `y` normal to it in the mechanism plane; yoke points turn by
//! `-beta`, `P(beta) = (x0 cos b + y0 sin b, -x0 sin b + y0 cos b)`. Lengths
//! in metres, angles in radians.
//!
//! - `lact`: distance from C, along the shaft axis, to the point
//!   `O = (lact, 0)` where the piston axis crosses the shaft axis;
//! - `thetas`: inclination of the piston axis from the normal to the shaft
//!   axis; unit vector `e = (sin thetas, cos thetas)`, which is also the
//!   direction in which the piston's control force pushes the piston pin
//!   (`thetas = 0`: V14, piston normal to the shaft; a control force on the
//!   other side is `thetas + 180 deg`);
//! - `lyoke`, `hyoke` (ours, not in the thesis's list): the pin's joint on the
//!   yoke at `beta = 0`, `P0 = (lyoke, hyoke)`: `lyoke` along the barrel axis
//!   from C, `hyoke` off it (0: on the barrel axis, at the valve segment);
//! - `lpin`: pin length between its two joint centres (in the mechanism
//!   plane: the thesis's "in top view");
//! - `branch`: `+1` if the piston pin lies further along `e` than the yoke
//!   joint (the pin points along `+e` from the yoke: a control force along
//!   `+e` pulls it), `-1` the other assembly (the pin is pushed);
//! - `xmin`, `beta_ref`: the source coordinate equals `xmin` at `beta_ref`
//!   (the thesis: at the minimum swivel angle).
//!
//! Closure (the same as the chain link, [`super::geometry::slider`]): the
//! piston pin `S = O + u e` with `|S - P(beta)| = lpin`, so with
//! `d = O - P`: `u = -(d.e) + branch sqrt((d.e)^2 - |d|^2 + lpin^2)`,
//! `du/dbeta = (w.P')/(w.e)`, `w = S - P`. Source coordinate
//! `x = u(beta) - u(beta_ref) + xmin`, positive along `e`, the direction of
//! the control force `F`; torque by virtual work `T = F dx/dbeta`. In the
//! samples the control force destrokes (`dx/dbeta < 0`).

use super::geometry::{body_point, slider};
use super::{require_finite, Kinematics, Mechanism};

/// Smallest accepted `|w.e| / lpin`: the pin within 84 deg of the piston
/// axis (beyond that the lever grows without bound: a toggle position).
const MIN_TRANSMISSION: f64 = 0.1;

/// A setting piston on a straight axis driving the yoke through a pin link.
#[derive(Debug, Clone)]
pub struct PinSlider {
    /// Distance from C along the shaft axis to where the piston axis crosses
    /// it [m].
    pub lact: f64,
    /// Inclination of the piston axis from the normal to the shaft axis [rad]
    /// (0: V14).
    pub thetas: f64,
    /// Pin length between its joint centres [m].
    pub lpin: f64,
    /// Yoke joint at beta = 0, along the barrel axis from C [m].
    pub lyoke: f64,
    /// Yoke joint at beta = 0, offset from the barrel axis [m].
    pub hyoke: f64,
    /// Assembly branch, +1 or -1.
    pub branch: f64,
    /// Source coordinate at `beta_ref` [m].
    pub xmin: f64,
    /// Swivel angle where the source coordinate equals `xmin` [rad].
    pub beta_ref: f64,
    u_ref: f64,
}

impl PinSlider {
    /// Builds the mechanism and checks that it assembles at `beta_ref` (the
    /// whole range is checked by [`super::check_range`] when the machine is
    /// built). `prefix` (with its trailing dot) names the parameters in
    /// error messages.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        prefix: &str,
        lact: f64,
        thetas: f64,
        lpin: f64,
        lyoke: f64,
        hyoke: f64,
        branch: f64,
        xmin: f64,
        beta_ref: f64,
    ) -> Result<PinSlider, String> {
        let pre = prefix;
        require_finite(
            pre,
            &[
                ("lact", lact),
                ("thetas", thetas),
                ("lpin", lpin),
                ("lyoke", lyoke),
                ("hyoke", hyoke),
                ("xmin", xmin),
                ("beta_ref", beta_ref),
            ],
        )?;
        if lpin <= 0.0 {
            return Err(format!(
                "{pre}lpin = {:.3} mm: the pin length must be positive",
                lpin * 1e3
            ));
        }
        if branch != 1.0 && branch != -1.0 {
            return Err(format!("{pre}branch = {branch}: must be +1 or -1"));
        }
        let mut m = PinSlider {
            lact,
            thetas,
            lpin,
            lyoke,
            hyoke,
            branch,
            xmin,
            beta_ref,
            u_ref: 0.0,
        };
        let (u, _, _, valid) = m.u(beta_ref);
        if !valid {
            let p = m.yoke_joint(beta_ref);
            return Err(format!(
                "{pre}lpin / {pre}lact / {pre}thetas / {pre}lyoke: at beta_ref = {:.2} deg the pin (lpin = {:.2} mm) cannot join the yoke joint at ({:.2}, {:.2}) mm to the piston axis through (lact, 0) = ({:.2}, 0) mm, or meets it within 6 deg of a right angle (toggle)",
                beta_ref.to_degrees(),
                lpin * 1e3,
                p[0] * 1e3,
                p[1] * 1e3,
                lact * 1e3
            ));
        }
        m.u_ref = u;
        Ok(m)
    }

    /// Unit vector of the piston axis (direction of the control force).
    pub fn axis(&self) -> [f64; 2] {
        [self.thetas.sin(), self.thetas.cos()]
    }

    /// Where the piston axis crosses the shaft axis [m].
    pub fn origin(&self) -> [f64; 2] {
        [self.lact, 0.0]
    }

    /// Yoke joint at `beta` [m].
    pub fn yoke_joint(&self, beta: f64) -> [f64; 2] {
        body_point([self.lyoke, self.hyoke], beta).0
    }

    /// Piston pin at `beta` [m].
    pub fn piston_pin(&self, beta: f64) -> [f64; 2] {
        let (u, _, _, _) = self.u(beta);
        let (o, e) = (self.origin(), self.axis());
        [o[0] + u * e[0], o[1] + u * e[1]]
    }

    fn u(&self, beta: f64) -> (f64, f64, f64, bool) {
        let e = self.axis();
        let (u, du, ddu, valid) = slider(
            [self.lyoke, self.hyoke],
            self.origin(),
            e,
            self.lpin,
            self.branch,
            beta,
        );
        // transmission: the pin must not be near normal to the piston axis
        let p = self.yoke_joint(beta);
        let o = self.origin();
        let w = [o[0] + u * e[0] - p[0], o[1] + u * e[1] - p[1]];
        let we = (w[0] * e[0] + w[1] * e[1]).abs() / self.lpin;
        let ok = valid && we >= MIN_TRANSMISSION && u.is_finite() && du.is_finite();
        (u, du, ddu, ok)
    }

    /// Angle between the pin and the piston axis [rad] (0: the pin pulls
    /// straight along the axis).
    pub fn pin_angle(&self, beta: f64) -> f64 {
        let p = self.yoke_joint(beta);
        let s = self.piston_pin(beta);
        let e = self.axis();
        let w = [s[0] - p[0], s[1] - p[1]];
        let c = (w[0] * e[0] + w[1] * e[1]) / self.lpin;
        c.abs().clamp(0.0, 1.0).acos()
    }
}

impl Mechanism for PinSlider {
    fn kind(&self) -> &'static str {
        "pin_slider"
    }

    fn kinematics(&self, beta: f64) -> Kinematics {
        let (u, du, ddu, valid) = self.u(beta);
        Kinematics::new(u - self.u_ref + self.xmin, du, ddu, valid)
    }

    fn points(&self, beta: f64) -> Vec<(&'static str, [f64; 2])> {
        let p = self.yoke_joint(beta);
        let s = self.piston_pin(beta);
        let e = self.axis();
        vec![
            ("yoke (C)", [0.0, 0.0]),
            ("yoke joint", p),
            ("piston pin", s),
            ("piston", [s[0] + 0.04 * e[0], s[1] + 0.04 * e[1]]),
        ]
    }

    fn equations_html(&self) -> String {
        format!(
            r#"<h3>Setting piston with a pin to the yoke ({which})</h3>
<p>Piston axis through <code>O = (lact, 0)</code> on the shaft axis with direction (of the control
force) <code>e = (sin &theta;s, cos &theta;s)</code>, <code>&theta;s = {th:.2}&deg;</code>; yoke joint
<code>P(&beta;) = R(-&beta;) (lyoke, hyoke)</code>; piston pin <code>S = O + u e</code>; pin length
<code>|S - P| = lpin</code>. With <code>d = O - P</code>:
<code>u = -(d&middot;e) {sg} sqrt((d&middot;e)&sup2; - |d|&sup2; + lpin&sup2;)</code>,
<code>du/d&beta; = (w&middot;P')/(w&middot;e)</code>, <code>w = S - P</code>, and
<code>d&sup2;u/d&beta;&sup2;</code> by differentiating that quotient.</p>
<p>Piston travel <code>x = u(&beta;) - u(&beta;ref) + xmin</code>, velocity
<code>v = (dx/d&beta;) d&beta;/dt</code>, torque by virtual work <code>T = F dx/d&beta;</code>
(<code>F</code> along <code>e</code>). The piston mass adds <code>m (dx/d&beta;)&sup2;</code> to the swivel
inertia.</p>"#,
            which = if self.thetas == 0.0 {
                "V14: piston normal to the shaft axis"
            } else {
                "V12: inclined piston"
            },
            th = self.thetas.to_degrees(),
            sg = if self.branch > 0.0 { "+" } else { "-" }
        )
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_kit::{self, bisect, error_naming, sweep, Reference, Swing, Tally, DEG};
    use super::*;
    use nalgebra::{Rotation2, Vector2};

    /// Support range checked for the samples (machine range 0 .. 35 deg).
    const BMIN: f64 = -5.0 * DEG;
    const BMAX: f64 = 40.0 * DEG;
    const PRE: &str = "setting_piston_A.";

    /// Sample geometries (assumed, no CAD): lact, thetas, lpin, lyoke, hyoke.
    const V14_110: [f64; 5] = [0.125, 0.0, 0.070, 0.115, 0.0];
    const V12_060: [f64; 5] = [0.102, 10.0 * DEG, 0.058, 0.094, 0.0];

    /// Geometric similarity from a reference size: lengths ~ V^(1/3).
    fn scaled(p: [f64; 5], v: f64, v_ref: f64) -> [f64; 5] {
        let k = (v / v_ref).cbrt();
        [p[0] * k, p[1], p[2] * k, p[3] * k, p[4] * k]
    }

    /// The module from a geometry `p` (as the samples) and the rest of its
    /// inputs.
    fn new(p: [f64; 5], branch: f64, xmin: f64, beta_ref: f64) -> Result<PinSlider, String> {
        PinSlider::new(PRE, p[0], p[1], p[2], p[3], p[4], branch, xmin, beta_ref)
    }

    fn build(p: [f64; 5], branch: f64, beta_ref: f64) -> PinSlider {
        new(p, branch, 0.0, beta_ref).unwrap()
    }

    fn samples() -> Vec<(&'static str, PinSlider)> {
        vec![
            ("V14-110", build(V14_110, 1.0, 0.0)),
            ("V14-160", build(scaled(V14_110, 160.0, 110.0), 1.0, 0.0)),
            ("V12-060", build(V12_060, 1.0, 0.0)),
            ("V12-080", build(scaled(V12_060, 80.0, 60.0), 1.0, 0.0)),
        ]
    }

    fn cases() -> Vec<PinSlider> {
        let mut v: Vec<PinSlider> = samples().into_iter().map(|s| s.1).collect();
        // variants: pushed pin (other branch), yoke joint off the barrel axis,
        // negative inclination, nonzero xmin
        for (p, branch, xmin, beta_ref) in [
            ([0.105, 0.0, 0.070, 0.115, 0.0], -1.0, 0.0, 0.0),
            ([0.130, -12.0 * DEG, 0.075, 0.112, -0.015], 1.0, 0.004, 0.2),
            ([0.120, 20.0 * DEG, 0.080, 0.110, 0.010], 1.0, 0.0, 0.1),
        ] {
            v.push(new(p, branch, xmin, beta_ref).unwrap());
        }
        v
    }

    /// Independent closure: the yoke joint turned with nalgebra's Rotation2,
    /// the piston pin on its axis found by bisection on |O + u e - P| = lpin,
    /// on the side of the foot point that `branch` selects.
    fn u_indep(m: &PinSlider, beta: f64) -> f64 {
        let p = Rotation2::new(-beta) * Vector2::new(m.lyoke, m.hyoke);
        let o = Vector2::new(m.lact, 0.0);
        let e = Vector2::new(m.thetas.sin(), m.thetas.cos());
        let foot = (p - o).dot(&e);
        let f = |u: f64| (o + e * u - p).norm() - m.lpin;
        bisect(f, foot, foot + m.branch * (m.lpin + 1e-3))
    }

    fn x_indep(m: &PinSlider, beta: f64) -> f64 {
        u_indep(m, beta) - u_indep(m, m.beta_ref) + m.xmin
    }

    #[test]
    fn matches_independent_loop_closure_lever_and_velocity() {
        let force = 6_000.0;
        let mut tally = Tally::default();
        for m in cases() {
            let x = |b: f64| x_indep(&m, b);
            let stroke = (x(BMIN) - x(BMAX)).abs();
            assert!(stroke > 0.03, "stroke {stroke}");
            let r = Reference::new(&m, &x, force, stroke);
            r.check(sweep(BMIN, BMAX, 200), &mut tally, |b, _, t| {
                // the lever is the moment arm of the pin force about C (independent):
                // force along the pin, component F along e
                let p = Rotation2::new(-b) * Vector2::new(m.lyoke, m.hyoke);
                let e = Vector2::new(m.thetas.sin(), m.thetas.cos());
                let s = Vector2::new(m.lact, 0.0) + e * u_indep(&m, b);
                let dir = (s - p).normalize();
                let fpin = dir * (force / dir.dot(&e));
                // torque on the yoke about C, positive for +beta (clockwise): -(p x f)
                let tq = -(p.x * fpin.y - p.y * fpin.x);
                assert!((tq - t).abs() <= 1e-6 * t.abs(), "r x F {tq} vs {t}");
            });
            Swing::across(BMIN, BMAX, 0.4).check(&m, &x, &mut tally);
        }
        println!(
            "pin slider: max rel. errors x {:.1e}, T(virtual work) {:.1e}, ddx {:.1e}, v {:.1e}",
            tally.x, tally.torque, tally.ddx, tally.v
        );
    }

    #[test]
    fn samples_destroke_and_report() {
        for (name, m) in samples() {
            super::super::check_range(&m, BMIN, BMAX, name).unwrap();
            let (k0, k1) = (m.kinematics(0.0), m.kinematics(35.0 * DEG));
            assert!(k0.x.abs() < 1e-15, "x = xmin at beta_ref");
            let amax = sweep(BMIN, BMAX, 45)
                .map(|b| m.pin_angle(b))
                .fold(0.0f64, f64::max);
            for b in sweep(BMIN, BMAX, 45) {
                assert!(
                    m.kinematics(b).dx < 0.0,
                    "{name}: the control force destrokes"
                );
            }
            println!(
                "{name}: lact {:.2} mm, thetas {:.1} deg, lpin {:.2} mm, lyoke {:.2} mm; stroke 0..35 deg {:.1} mm, lever {:.1} .. {:.1} mm, max pin angle {:.1} deg",
                m.lact * 1e3,
                m.thetas / DEG,
                m.lpin * 1e3,
                m.lyoke * 1e3,
                (k1.x - k0.x).abs() * 1e3,
                k0.dx * 1e3,
                k1.dx * 1e3,
                amax / DEG
            );
        }
    }

    #[test]
    fn v12_reduces_to_v14_and_inclination_matters() {
        let p = V14_110;
        let v14 = build(p, 1.0, 0.0);
        let v12_zero = build([p[0], 0.0, p[2], p[3], p[4]], 1.0, 0.0);
        let v12 = build([p[0], 10.0 * DEG, p[2], p[3], p[4]], 1.0, 0.0);
        let mut d = 0.0f64;
        for i in 0..=35 {
            let b = i as f64 * DEG;
            assert_eq!(v14.kinematics(b), v12_zero.kinematics(b));
            d = d.max((v12.kinematics(b).dx - v14.kinematics(b).dx).abs());
        }
        assert!(d > 1e-3, "thetas changes the lever ({d})");
    }

    #[test]
    fn validation_names_the_parameter() {
        for (p, branch, name) in [
            ([0.125, 0.0, -0.01, 0.115, 0.0], 1.0, "lpin"),
            ([0.125, f64::NAN, 0.07, 0.115, 0.0], 1.0, "thetas"),
            ([0.125, 0.0, 0.07, 0.115, 0.0], 0.5, "branch"),
        ] {
            error_naming(new(p, branch, 0.0, 0.0), &[&format!("{PRE}{name}")]);
        }
        // the pin cannot reach the piston axis
        let far = new([0.200, 0.0, 0.05, 0.115, 0.0], 1.0, 0.0, 0.0);
        error_naming(far, &["setting_piston_A.lpin", "cannot join"]);
        // out of the geometric range: the pin can no longer reach the axis
        let m = build(V14_110, 1.0, 0.0);
        let range = super::super::check_range(&m, 0.0, 80.0 * DEG, "setting piston");
        error_naming(range, &["pin_slider"]);
    }

    #[test]
    fn drawing_and_equations() {
        let m = build(V12_060, 1.0, 0.0);
        let svg = test_kit::drawing(&m, 0.0, 35.0 * DEG, "V12");
        assert!(svg.contains("piston pin"));
        assert!(m.equations_html().contains("V12"));
        assert!(build(V14_110, 1.0, 0.0).equations_html().contains("V14"));
        assert_eq!(m.kind(), "pin_slider");
    }
}
