//! VP1 servo spring: two parallel springs (inner `k1`, outer `k2`, one free
//! length) on a horizontal spring axis below the swivel axis, connected to the
//! swash plate by a pin with a ball joint on the plate; the springs push the
//! seat towards the swash plate and stroke the pump up.
//!
//! Geometry (thesis 4.3.2 input names; where the thesis text is silent the
//! definitions are ours). All lengths in metres, horizontal distances are
//! signed `x` coordinates in the mechanism frame of [`super`] (positive
//! towards the barrel side, negative behind C on the swash-plate side):
//! - `lspring`: depth of the spring axis below C; the axis is the line
//!   `y = -lspring`;
//! - `l4`: `x` of the pin's ball joint on the swash plate at `beta = 0`; the
//!   ball joint lies on the spring axis at `beta = 0`, `B0 = (l4, -lspring)`
//!   (pin and springs collinear at zero swivel angle);
//! - `l2`: pin length, ball joint to spring seat; the seat slides on the axis,
//!   at `x = l4 + l2` at `beta = 0`;
//! - `l1`: `x` of the springs' fixed end point on the axis;
//! - `xuncompressed`: free length of the springs; `k1`, `k2`: rates of the
//!   inner and outer springs [N/m], acting in parallel, `k = k1 + k2`.
//!
//! Closure `|S - B(beta)| = l2` with `S = (u, -lspring)`, `B(beta) = R(-beta)
//! B0` (exact, [`super::geometry::slider`]). Source coordinate `x = -u`: the
//! seat's travel towards the swash plate, the direction the springs push;
//! spring length `L = l1 - u = l1 + x` (at `beta = 0`: `l1 - l4 - l2`); force
//! `F = (k1 + k2) max(xuncompressed - L, 0)` and torque `T = F dx/dbeta`, which
//! equals `-dU/dbeta` for `U = (k1 + k2) max(xuncompressed - L, 0)^2 / 2`.

use super::geometry::{body_point, slider};
use super::{require_finite, Kinematics, Mechanism};

/// VP1 servo spring: two parallel springs on a pin.
#[derive(Debug, Clone)]
pub struct DoubleSpring {
    /// `x` of the springs' fixed end point [m].
    pub l1: f64,
    /// Pin length, ball joint to spring seat [m].
    pub l2: f64,
    /// Depth of the (horizontal) spring axis below the swivel axis [m].
    pub lspring: f64,
    /// `x` of the pin ball joint on the swash plate at beta = 0 [m].
    pub l4: f64,
    /// Free length of the springs [m].
    pub xuncompressed: f64,
    /// Rate of the inner spring [N/m].
    pub k1: f64,
    /// Rate of the outer spring [N/m].
    pub k2: f64,
}

impl DoubleSpring {
    /// Validates: positive pin length and axis depth (the springs act below
    /// the swivel axis and stroke the pump up), positive spring length at
    /// beta = 0 (`l1 - l4 - l2 > 0`), positive free length, non-negative
    /// rates. Messages name the parameters `servo_spring.*`.
    pub fn new(
        l1: f64,
        l2: f64,
        lspring: f64,
        l4: f64,
        xuncompressed: f64,
        k1: f64,
        k2: f64,
    ) -> Result<DoubleSpring, String> {
        require_finite(
            "servo_spring.",
            &[
                ("l1", l1),
                ("l2", l2),
                ("lspring", lspring),
                ("l4", l4),
                ("xuncompressed", xuncompressed),
                ("k1", k1),
                ("k2", k2),
            ],
        )?;
        if l2 <= 0.0 {
            return Err(format!(
                "servo_spring.l2 = {:.3} mm: the spring pin length must be positive",
                l2 * 1e3
            ));
        }
        if lspring <= 0.0 {
            return Err(format!(
                "servo_spring.lspring = {:.3} mm: the spring axis must lie below the swivel axis (positive depth) for the servo spring to stroke the pump up",
                lspring * 1e3
            ));
        }
        let l0 = l1 - l4 - l2;
        if l0 <= 0.0 {
            return Err(format!(
                "servo_spring.l1 = {:.3} mm: the spring length at zero swivel angle, l1 - l4 - l2 = {:.3} mm, must be positive (l4 = {:.3} mm, l2 = {:.3} mm)",
                l1 * 1e3,
                l0 * 1e3,
                l4 * 1e3,
                l2 * 1e3
            ));
        }
        if xuncompressed <= 0.0 {
            return Err(format!(
                "servo_spring.xuncompressed = {:.3} mm: the free spring length must be positive",
                xuncompressed * 1e3
            ));
        }
        if k1 < 0.0 || k2 < 0.0 {
            return Err(format!(
                "servo_spring.k1 / servo_spring.k2 = {k1} / {k2} N/m: spring rates must not be negative"
            ));
        }
        Ok(DoubleSpring {
            l1,
            l2,
            lspring,
            l4,
            xuncompressed,
            k1,
            k2,
        })
    }

    fn b0(&self) -> [f64; 2] {
        [self.l4, -self.lspring]
    }

    fn u(&self, beta: f64) -> (f64, f64, f64, bool) {
        slider(
            self.b0(),
            [0.0, -self.lspring],
            [1.0, 0.0],
            self.l2,
            1.0,
            beta,
        )
    }

    /// Spring length [m] at source coordinate `x`.
    pub fn length(&self, x: f64) -> f64 {
        self.l1 + x
    }

    /// Equivalent rate of the two parallel springs `k1 + k2` [N/m].
    pub fn stiffness(&self) -> f64 {
        self.k1 + self.k2
    }

    /// Force of both springs on the seat [N] at source coordinate `x`,
    /// positive pushing towards the swash plate; zero once the springs are
    /// free (they cannot pull).
    pub fn force(&self, x: f64) -> f64 {
        self.stiffness() * (self.xuncompressed - self.length(x)).max(0.0)
    }
}

impl Mechanism for DoubleSpring {
    fn kind(&self) -> &'static str {
        "double_spring"
    }

    fn kinematics(&self, beta: f64) -> Kinematics {
        let (u, du, ddu, valid) = self.u(beta);
        Kinematics::new(-u, -du, -ddu, valid && self.l1 - u > 0.0)
    }

    fn points(&self, beta: f64) -> Vec<(&'static str, [f64; 2])> {
        let b = body_point(self.b0(), beta).0;
        let (u, _, _, _) = self.u(beta);
        vec![
            ("B (pin ball joint on swash plate)", b),
            ("seat", [u, -self.lspring]),
            ("spring fixed end", [self.l1, -self.lspring]),
        ]
    }

    fn equations_html(&self) -> String {
        r#"<h3>Servo spring: two parallel springs on a pin (VP1)</h3>
<p>Pin ball joint on the swash plate <code>B(&beta;) = R(-&beta;) (l4, -lspring)</code> (on the spring
axis at <code>&beta; = 0</code>); spring seat on the horizontal spring axis <code>S = (u, -lspring)</code>.
Closure <code>|S - B| = l2</code> (pin length):
<code>u = B<sub>x</sub> + sqrt(l2&sup2; - (B<sub>y</sub> + lspring)&sup2;)</code>.</p>
<p>Spring length <code>L(&beta;) = l1 - u(&beta;)</code> (<code>l1 - l4 - l2</code> at <code>&beta; = 0</code>),
equivalent rate of the inner and outer springs in parallel <code>k = k1 + k2</code>, force
<code>F = k max(xuncompressed - L, 0)</code> (the springs cannot pull), torque by virtual work
<code>T = F dx/d&beta;</code> with <code>x = -u</code>, equal to <code>-dU/d&beta;</code> for
<code>U = k max(xuncompressed - L, 0)&sup2;/2</code>; positive: the springs stroke the pump up.</p>"#
            .to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_kit::{
        self, drawn_link, error_naming, solve_slider, sweep, SpringReference, DEG,
    };
    use super::*;
    use nalgebra::{Rotation2, Vector2};

    /// VP1 075 sample range (assumed).
    const BMIN: f64 = 0.0;
    const BMAX: f64 = 18.0 * DEG;

    /// VP1 075 sample values (assumed, no CAD data).
    fn vp1_075() -> DoubleSpring {
        DoubleSpring::new(0.095, 0.020, 0.055, -0.010, 0.118, 25e3, 15e3).unwrap()
    }

    /// Independent spring length from the points.
    fn length_indep(s: &DoubleSpring, b: f64) -> f64 {
        let b0 = Vector2::new(s.l4, -s.lspring);
        let bj = Rotation2::new(-b) * b0;
        let u = solve_slider(
            bj,
            Vector2::new(0.0, -s.lspring),
            Vector2::new(1.0, 0.0),
            s.l2,
        );
        let seat = Vector2::new(u, -s.lspring);
        assert!(((seat - bj).norm() - s.l2).abs() < 1e-12);
        (Vector2::new(s.l1, -s.lspring) - seat).norm()
    }

    #[test]
    fn length_torque_energy_and_stroking() {
        for sp in [
            vp1_075(),
            DoubleSpring::new(0.120, 0.035, 0.070, 0.015, 0.120, 40e3, 0.0).unwrap(),
        ] {
            assert!((length_indep(&sp, 0.0) - (sp.l1 - sp.l4 - sp.l2)).abs() < 1e-12);
            let r = SpringReference {
                m: &sp,
                length: &|x| sp.length(x),
                force: &|x| sp.force(x),
                length_indep: &|b| length_indep(&sp, b),
                k: sp.stiffness(),
                free: sp.xuncompressed,
            };
            let tally = r.check(BMIN, BMAX, 100, 0.01);
            println!(
                "double spring: {}; torque {:.1} N.m at {:.0} deg, {:.1} N.m at {:.0} deg",
                tally.spring_report(),
                sp.force(sp.kinematics(BMIN).x) * sp.kinematics(BMIN).dx,
                BMIN / DEG,
                sp.force(sp.kinematics(BMAX).x) * sp.kinematics(BMAX).dx,
                BMAX / DEG
            );
        }
    }

    #[test]
    fn two_parallel_springs_equal_one_spring_of_summed_rate() {
        let two = vp1_075();
        let one = DoubleSpring::new(
            two.l1,
            two.l2,
            two.lspring,
            two.l4,
            two.xuncompressed,
            two.k1 + two.k2,
            0.0,
        )
        .unwrap();
        assert_eq!(two.stiffness(), 40e3);
        for b in sweep(BMIN, BMAX, 50) {
            let k = two.kinematics(b);
            let l = two.length(k.x);
            // each spring separately, summed
            let f1 = two.k1 * (two.xuncompressed - l).max(0.0);
            let f2 = two.k2 * (two.xuncompressed - l).max(0.0);
            let t_two = (f1 + f2) * k.dx;
            let k1s = one.kinematics(b);
            let t_one = one.force(k1s.x) * k1s.dx;
            assert!((t_two - t_one).abs() <= 1e-12 * t_one.abs());
            assert!((two.force(k.x) * k.dx - t_one).abs() <= 1e-12 * t_one.abs());
        }
        // free springs cannot pull
        assert_eq!(two.force(two.xuncompressed - two.l1 + 1e-3), 0.0);
    }

    #[test]
    fn constructor_rejects_bad_geometry_naming_the_parameter() {
        for (p, name) in [
            ([0.015, 0.02, 0.055, 0.0, 0.1, 1e3, 1e3], "l1"),
            ([0.1, 0.0, 0.055, 0.0, 0.1, 1e3, 1e3], "l2"),
            ([0.1, 0.02, -0.01, 0.0, 0.1, 1e3, 1e3], "lspring"),
            ([0.1, 0.02, 0.05, 0.0, 0.0, 1e3, 1e3], "xuncompressed"),
            ([0.1, 0.02, 0.05, 0.0, 0.1, -1.0, 1e3], "k1"),
        ] {
            let r = DoubleSpring::new(p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
            error_naming(r, &[&format!("servo_spring.{name}")]);
        }
    }

    #[test]
    fn drawing_and_range() {
        let sp = vp1_075();
        // pin length preserved in the drawing
        drawn_link(&sp, BMAX, 3, (0, 1), sp.l2);
        test_kit::drawing(&sp, BMIN, BMAX, "servo spring");
        assert!(sp.equations_html().contains("k1 + k2"));
        // a pin too short for a large angle: the mechanism reports it cannot assemble
        let short = DoubleSpring::new(0.095, 0.005, 0.055, -0.030, 0.1, 1e3, 1e3).unwrap();
        assert!(super::super::check_range(&short, 0.0, 40.0 * DEG, "servo spring").is_err());
    }
}
