//! P2 servo spring: a spring on a fixed axis inclined at `alpha` to the shaft
//! axis, below the swivel axis, pushing its seat towards the swash plate; the
//! seat carries a ball (the thesis's "ball joint") that bears on a flat face of
//! the swash plate and slides on it. There is no pin (the thesis lists no pin
//! length for the P2): the ball centre stays on the spring axis, where the
//! axis meets the plate face, as the direct setting piston of
//! [`super::direct_piston`].
//!
//! Geometry (thesis 4.3.3 input names; where the thesis text is silent the
//! definitions are ours). All lengths in metres, angles in radians;
//! horizontal distances are signed `x` coordinates in the mechanism frame of
//! [`super`] (positive towards the barrel side):
//! - `l3` (the thesis's `lspring`): depth below C at which the spring axis
//!   crosses the vertical through C; with `alpha` the axis is the line
//!   `y = -l3 + x tan(alpha)`, unit vector `e = (cos alpha, sin alpha)`
//!   pointing from the ball towards the spring's fixed end;
//! - `l1`: `x` of the spring's fixed end point `E = (l1, -l3 + l1 tan alpha)`;
//! - `l4`: `x` of the ball centre at `beta = 0`,
//!   `B0 = (l4, -l3 + l4 tan alpha)`;
//! - the plate face that carries the ball (offset by the ball radius: the
//!   locus of its centre) passes through `B0` and is perpendicular to the
//!   spring axis at `beta = 0` (the contact force is along the spring at the
//!   design position); it turns with the plate: `n(beta) = R(-beta) e`,
//!   `n(beta) . P = e . B0`;
//! - `xuncompressed`: free spring length, `k`: spring rate [N/m]. The spring
//!   length is measured from `E` to the ball centre (seat and ball offsets are
//!   part of `xuncompressed`).
//!
//! Ball centre `P = B0 - x e`: `x`, the seat's travel along the axis towards
//! the plate (the direction the spring pushes), is in closed form
//! `x(beta) = (e . R(beta) B0 - e . B0) / cos(beta)`, evaluated with its exact
//! derivatives by [`super::direct_piston::axis_meets_plate_line`]. Spring
//! length `L = (l1 - l4)/cos(alpha) + x`, force `F = k max(xuncompressed - L,
//! 0)`, torque `T = F dx/dbeta = -dU/dbeta`; at `beta = 0` the lever arm is
//! `dx/dbeta = l3 cos(alpha)`, the distance from C to the spring axis. The
//! side load of the contact (normal to the face) is taken by the spring guide;
//! contact friction is not modelled.

use super::direct_piston::axis_meets_plate_line;
use super::geometry::body_point;
use super::{require_finite, Kinematics, Mechanism};

/// Smallest accepted `cos` of the angle between the spring axis and the
/// turned face normal (`cos(beta)` here).
const MIN_INCIDENCE: f64 = 1e-3;

/// P2 servo spring on an inclined axis with a ball on a plate face.
#[derive(Debug, Clone)]
pub struct InclinedSpring {
    /// `x` of the spring's fixed end point [m].
    pub l1: f64,
    /// Depth below C where the spring axis crosses the vertical through C
    /// (thesis: lspring) [m].
    pub l3: f64,
    /// `x` of the ball centre at beta = 0 [m].
    pub l4: f64,
    /// Inclination of the spring axis to the shaft axis [rad] (positive: the
    /// axis rises towards the spring's fixed end).
    pub alpha: f64,
    /// Free spring length [m].
    pub xuncompressed: f64,
    /// Spring rate [N/m].
    pub k: f64,
}

impl InclinedSpring {
    /// Validates: `|alpha| < 80 deg`, the axis below C (`l3 > 0`, so that
    /// the spring strokes the pump up), positive spring length at beta = 0
    /// (`l1 > l4`), positive free length, non-negative rate. Messages name the
    /// parameters `servo_spring.*`.
    pub fn new(
        l1: f64,
        l3: f64,
        l4: f64,
        alpha: f64,
        xuncompressed: f64,
        k: f64,
    ) -> Result<InclinedSpring, String> {
        require_finite(
            "servo_spring.",
            &[
                ("l1", l1),
                ("l3", l3),
                ("l4", l4),
                ("alpha", alpha),
                ("xuncompressed", xuncompressed),
                ("k", k),
            ],
        )?;
        if alpha.abs() >= 80f64.to_radians() {
            return Err(format!(
                "servo_spring.alpha = {:.2} deg: the spring axis inclination must be below 80 deg",
                alpha.to_degrees()
            ));
        }
        if l3 <= 0.0 {
            return Err(format!(
                "servo_spring.l3 (lspring) = {:.3} mm: the spring axis must cross the vertical through the swivel axis below it (positive depth) for the servo spring to stroke the pump up",
                l3 * 1e3
            ));
        }
        if l1 <= l4 {
            return Err(format!(
                "servo_spring.l1 = {:.3} mm: the spring's fixed end must lie beyond the ball joint (servo_spring.l4 = {:.3} mm) for a positive spring length",
                l1 * 1e3,
                l4 * 1e3
            ));
        }
        if xuncompressed <= 0.0 {
            return Err(format!(
                "servo_spring.xuncompressed = {:.3} mm: the free spring length must be positive",
                xuncompressed * 1e3
            ));
        }
        if k < 0.0 {
            return Err(format!(
                "servo_spring.k = {k} N/m: the spring rate must not be negative"
            ));
        }
        Ok(InclinedSpring {
            l1,
            l3,
            l4,
            alpha,
            xuncompressed,
            k,
        })
    }

    /// Unit vector of the spring axis, from the ball to the fixed end.
    pub fn axis_direction(&self) -> [f64; 2] {
        [self.alpha.cos(), self.alpha.sin()]
    }

    /// Ball centre at beta = 0 [m].
    pub fn b0(&self) -> [f64; 2] {
        [self.l4, -self.l3 + self.l4 * self.alpha.tan()]
    }

    /// Spring's fixed end point [m].
    pub fn end_point(&self) -> [f64; 2] {
        [self.l1, -self.l3 + self.l1 * self.alpha.tan()]
    }

    /// Spring length at beta = 0 [m].
    pub fn length0(&self) -> f64 {
        (self.l1 - self.l4) / self.alpha.cos()
    }

    fn s(&self, beta: f64) -> (f64, f64, f64, f64) {
        let (e, b0) = (self.axis_direction(), self.b0());
        axis_meets_plate_line(b0, [-e[0], -e[1]], e, e[0] * b0[0] + e[1] * b0[1], beta)
    }

    /// Ball centre at `beta` [m].
    pub fn ball(&self, beta: f64) -> [f64; 2] {
        let (x, _, _, _) = self.s(beta);
        let (e, b0) = (self.axis_direction(), self.b0());
        [b0[0] - x * e[0], b0[1] - x * e[1]]
    }

    /// Spring length [m] at source coordinate `x`.
    pub fn length(&self, x: f64) -> f64 {
        self.length0() + x
    }

    /// Spring rate [N/m].
    pub fn stiffness(&self) -> f64 {
        self.k
    }

    /// Spring force on the seat [N] at source coordinate `x`, positive pushing
    /// towards the swash plate; zero once the spring is free.
    pub fn force(&self, x: f64) -> f64 {
        self.k * (self.xuncompressed - self.length(x)).max(0.0)
    }
}

impl Mechanism for InclinedSpring {
    fn kind(&self) -> &'static str {
        "inclined_spring"
    }

    fn kinematics(&self, beta: f64) -> Kinematics {
        let (x, dx, ddx, den) = self.s(beta);
        Kinematics::new(
            x,
            dx,
            ddx,
            -den >= MIN_INCIDENCE && x.is_finite() && self.length(x) > 0.0,
        )
    }

    fn points(&self, beta: f64) -> Vec<(&'static str, [f64; 2])> {
        let p = self.ball(beta);
        let e = self.axis_direction();
        let t = body_point([-e[1], e[0]], beta).0;
        vec![
            ("spring fixed end", self.end_point()),
            ("ball on swash plate face", p),
            ("plate face", [p[0] + 0.02 * t[0], p[1] + 0.02 * t[1]]),
        ]
    }

    fn equations_html(&self) -> String {
        r#"<h3>Servo spring on an inclined axis (P2)</h3>
<p>Spring axis <code>y = -l3 + x tan &alpha;</code>, direction (ball to fixed end)
<code>e = (cos &alpha;, sin &alpha;)</code>; fixed end <code>E = (l1, -l3 + l1 tan &alpha;)</code>; ball centre at
<code>&beta; = 0</code>: <code>B0 = (l4, -l3 + l4 tan &alpha;)</code>. The ball bears on a face of the swash
plate through <code>B0</code>, perpendicular to the axis at <code>&beta; = 0</code> and turned with the
plate: <code>R(-&beta;)e &middot; P = e &middot; B0</code>. The ball stays on the axis, <code>P = B0 - x e</code>,
so</p>
<p><code>x(&beta;) = (e &middot; R(&beta;) B0 - e &middot; B0) / cos &beta;</code> (seat travel towards the plate),
<code>dx/d&beta;(0) = l3 cos &alpha;</code>.</p>
<p>Spring length <code>L = (l1 - l4)/cos &alpha; + x</code>, force <code>F = k max(xuncompressed - L, 0)</code>
(the spring cannot pull), torque by virtual work <code>T = F dx/d&beta;</code>, equal to
<code>-dU/d&beta;</code> for <code>U = k max(xuncompressed - L, 0)&sup2;/2</code>; positive: the spring strokes
the pump up. The contact side load is taken by the spring guide; contact friction is not
modelled.</p>"#
            .to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_kit::{self, error_naming, sweep, SpringReference, Swing, Tally, DEG};
    use super::*;
    use nalgebra::{Matrix2, Rotation2, Vector2};

    /// P2 105 sample range (assumed).
    const BMIN: f64 = 0.0;
    const BMAX: f64 = 18.0 * DEG;

    /// P2 105 sample values (assumed, no CAD data).
    fn p2_105() -> InclinedSpring {
        InclinedSpring::new(0.100, 0.060, -0.005, 10.0 * DEG, 0.145, 40e3).unwrap()
    }

    fn cases() -> Vec<InclinedSpring> {
        vec![
            p2_105(),
            InclinedSpring::new(0.090, 0.050, 0.004, -15.0 * DEG, 0.130, 30e3).unwrap(),
            InclinedSpring::new(0.110, 0.070, -0.012, 25.0 * DEG, 0.160, 50e3).unwrap(),
        ]
    }

    /// Independent spring length: fixed end and ball from points; the ball is
    /// where the spring axis (through two points) meets the turned plate face
    /// (through two turned points), by an LU solve.
    fn length_indep(s: &InclinedSpring, b: f64) -> f64 {
        let ta = s.alpha.tan();
        let e_pt = Vector2::new(s.l1, -s.l3 + s.l1 * ta);
        let b0 = Vector2::new(s.l4, -s.l3 + s.l4 * ta);
        let axis = (e_pt - b0).normalize();
        let face_dir = Vector2::new(-axis.y, axis.x);
        let rot = Rotation2::new(-b);
        let (f0, f1) = (rot * b0, rot * (b0 + face_dir * 0.03));
        let mat = Matrix2::from_columns(&[e_pt - b0, -(f1 - f0)]);
        let st = mat.lu().solve(&(f0 - b0)).expect("parallel");
        let ball = b0 + (e_pt - b0) * st.x;
        (e_pt - ball).norm()
    }

    #[test]
    fn length_torque_energy_and_stroking() {
        for sp in cases() {
            assert!((length_indep(&sp, 0.0) - sp.length0()).abs() < 1e-15);
            let stroke = (length_indep(&sp, BMAX) - length_indep(&sp, BMIN)).abs();
            let k0 = sp.kinematics(0.0);
            assert!((k0.dx - sp.l3 * sp.alpha.cos()).abs() < 1e-15);
            let r = SpringReference {
                m: &sp,
                length: &|x| sp.length(x),
                force: &|x| sp.force(x),
                length_indep: &|b| length_indep(&sp, b),
                k: sp.k,
                free: sp.xuncompressed,
            };
            let tally = r.check(BMIN, BMAX, 100, 0.01);
            let mut max_cf = 0.0f64;
            for b in sweep(BMIN, BMAX, 100) {
                // closed form x = (e . R(beta) B0 - e . B0) / cos(beta)
                let x = sp.kinematics(b).x;
                let (e, b0) = (sp.axis_direction(), sp.b0());
                let rb = Rotation2::new(b) * Vector2::new(b0[0], b0[1]);
                let xcf = (e[0] * rb.x + e[1] * rb.y - (e[0] * b0[0] + e[1] * b0[1])) / b.cos();
                max_cf = max_cf.max((x - xcf).abs() / stroke);
                assert!((x - xcf).abs() <= 1e-12 * stroke);
            }
            println!(
                "inclined spring alpha = {:.0} deg: max |L - L_indep|/stroke = {:.2e}, vs closed form {max_cf:.2e}, max rel torque vs -dU/dbeta = {:.2e}, max rel ddx error = {:.2e}; torque {:.1} N.m at {:.0} deg, {:.1} N.m at {:.0} deg",
                sp.alpha / DEG,
                tally.x,
                tally.torque,
                tally.ddx,
                sp.force(sp.kinematics(BMIN).x) * sp.kinematics(BMIN).dx,
                BMIN / DEG,
                sp.force(sp.kinematics(BMAX).x) * sp.kinematics(BMAX).dx,
                BMAX / DEG
            );
        }
    }

    #[test]
    fn velocity_matches_time_finite_difference() {
        let sp = p2_105();
        Swing::across(BMIN, BMAX, 0.3).check(&sp, &|b| length_indep(&sp, b), &mut Tally::default());
    }

    #[test]
    fn horizontal_axis_reduces_to_the_tangent_law() {
        // alpha = 0: face vertical through B0 = (l4, -l3), x = l3 tan(beta) + l4 (1 - 1/cos).
        let sp = InclinedSpring::new(0.1, 0.06, -0.005, 0.0, 0.15, 1e4).unwrap();
        for i in 0..=20 {
            let b = -0.3 + 0.03 * i as f64;
            let x = 0.06 * b.tan() - 0.005 * (1.0 - 1.0 / b.cos());
            assert!((sp.kinematics(b).x - x).abs() < 1e-15);
        }
    }

    #[test]
    fn constructor_rejects_bad_geometry_naming_the_parameter() {
        for (p, name) in [
            ([0.01, 0.06, 0.02, 0.1, 0.1, 1e3], "l1"),
            ([0.1, 0.0, 0.0, 0.1, 0.1, 1e3], "l3"),
            ([0.1, 0.06, 0.0, 1.5, 0.1, 1e3], "alpha"),
            ([0.1, 0.06, 0.0, 0.1, -0.1, 1e3], "xuncompressed"),
            ([0.1, 0.06, 0.0, 0.1, 0.1, -1.0], "k"),
        ] {
            let r = InclinedSpring::new(p[0], p[1], p[2], p[3], p[4], p[5]);
            error_naming(r, &[&format!("servo_spring.{name}")]);
        }
    }

    #[test]
    fn drawing_and_range() {
        let sp = p2_105();
        let pts = sp.points(BMAX);
        assert_eq!(pts.len(), 3);
        // the ball stays on the spring axis
        let (e, b0, p) = (sp.axis_direction(), sp.b0(), pts[1].1);
        assert!(((p[0] - b0[0]) * e[1] - (p[1] - b0[1]) * e[0]).abs() < 1e-15);
        assert!(sp.equations_html().contains("tan &alpha;"));
        test_kit::drawing(&sp, BMIN, BMAX, "P2 spring");
    }
}
