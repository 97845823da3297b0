//! Servo spring on a pin (PVplus): a pin of length `lpinspring` from a point on
//! the swash plate's lower side to the spring seat, which slides on the spring
//! axis; the spring pushes the seat towards the swash plate and strokes the
//! pump up.
//!
//! Geometry (thesis 4.3.1 input names; definitions ours, drawn in the FMU
//! documentation):
//! - pin attachment on the swash plate at `beta = 0`: `Q0 = (d3 - d1, -dsspring)`
//!   (`d1`: swash plate radius, `d3`: horizontal distance from its circular
//!   edge to the pin attachment, `dsspring`: depth of the attachment below C);
//! - the seat is at horizontal distance `x0primespring` from C at `beta = 0`;
//!   the spring axis is horizontal at the height that puts the seat one pin
//!   length from `Q0` (below it);
//! - the spring's fixed end is at `x0primespring + x0prime` (`x0prime`: spring
//!   length at `beta = 0`); free length `x0uncompressed`.
//!
//! Source coordinate `x = -u`: the seat's travel towards the swash plate, the
//! direction the spring force pushes; spring length `L = x0primespring +
//! x0prime + x`.

use super::geometry::slider_sc;
use super::{Kinematics, Mechanism};

#[derive(Debug, Clone)]
pub struct SpringPin {
    pub d1: f64,
    pub d3: f64,
    pub dsspring: f64,
    pub lpinspring: f64,
    pub x0primespring: f64,
    pub x0prime: f64,
    y_axis: f64,
}

impl SpringPin {
    /// Errors if the pin cannot reach the seat position at beta = 0.
    pub fn new(
        d1: f64,
        d3: f64,
        dsspring: f64,
        lpinspring: f64,
        x0primespring: f64,
        x0prime: f64,
    ) -> Result<SpringPin, String> {
        let q0 = [d3 - d1, -dsspring];
        let dx = x0primespring - q0[0];
        let h2 = lpinspring * lpinspring - dx * dx;
        if h2 < 0.0 || dx <= 0.0 {
            return Err(format!(
                "servo spring pin: the seat at x0primespring = {:.2} mm cannot be one pin length (lpinspring = {:.2} mm) from the pin attachment at x = {:.2} mm on the spring side",
                x0primespring * 1e3,
                lpinspring * 1e3,
                q0[0] * 1e3
            ));
        }
        Ok(SpringPin {
            d1,
            d3,
            dsspring,
            lpinspring,
            x0primespring,
            x0prime,
            y_axis: q0[1] - h2.sqrt(),
        })
    }

    fn q0(&self) -> [f64; 2] {
        [self.d3 - self.d1, -self.dsspring]
    }

    fn u(&self, beta: f64) -> (f64, f64, f64, bool) {
        self.u_sc(beta.sin_cos())
    }

    /// `u` from `beta.sin_cos()`.
    fn u_sc(&self, sc: (f64, f64)) -> (f64, f64, f64, bool) {
        slider_sc(
            self.q0(),
            [0.0, self.y_axis],
            [1.0, 0.0],
            self.lpinspring,
            1.0,
            sc,
        )
    }

    /// Spring length [m] for source coordinate `x`.
    pub fn length(&self, x: f64) -> f64 {
        self.x0primespring + self.x0prime + x
    }

    /// Height of the spring axis [m] (derived).
    pub fn axis_height(&self) -> f64 {
        self.y_axis
    }
}

impl Mechanism for SpringPin {
    fn kind(&self) -> &'static str {
        "spring_pin"
    }

    fn kinematics(&self, beta: f64) -> Kinematics {
        self.kinematics_sc(beta, beta.sin_cos())
    }

    fn kinematics_sc(&self, _beta: f64, sc: (f64, f64)) -> Kinematics {
        let (u, du, ddu, valid) = self.u_sc(sc);
        Kinematics::new(-u, -du, -ddu, valid)
    }

    fn points(&self, beta: f64) -> Vec<(&'static str, [f64; 2])> {
        let (q, _, _) = super::geometry::body_point(self.q0(), beta);
        let (u, _, _, _) = self.u(beta);
        vec![
            ("Q (pin on swash plate)", q),
            ("seat", [u, self.y_axis]),
            (
                "spring fixed end",
                [self.x0primespring + self.x0prime, self.y_axis],
            ),
        ]
    }

    fn equations_html(&self) -> String {
        r#"<h3>Servo spring on a pin</h3>
<p>Pin attachment <code>Q(&beta;) = R(-&beta;) (d3 - d1, -dsspring)</code>; seat on the spring axis
<code>y = ys</code> at <code>S = (u, ys)</code>, where <code>ys</code> places the seat at
<code>x0primespring</code> one pin length from <code>Q(0)</code>. Closure <code>|S - Q| = lpinspring</code>.
Spring length <code>L(&beta;) = x0primespring + x0prime - u(&beta;)</code>, force
<code>F = k (x0uncompressed - L)</code> while compressed (zero once the spring is free: it
cannot pull), torque <code>T = F dx/d&beta;</code> with <code>x = -u</code>, which equals
<code>-dU/d&beta;</code> for <code>U = k (x0uncompressed - L)&sup2;/2</code>.</p>"#
            .to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_kit::DEG;
    use super::super::test_kit::{self, drawn_link, error_naming, solve_slider, SpringReference};
    use super::*;
    use nalgebra::{Rotation2, Vector2};

    /// PVplus 360 swivel range (the values of `machines/pvplus_360.json`).
    const BMIN: f64 = 0.0;
    const BMAX: f64 = 20.0 * DEG;
    /// PVplus 360 spring rate [N/m] and free length [m].
    const K: f64 = 60e3;
    const FREE: f64 = 0.140;

    /// PVplus 360 servo spring pin (the values of `machines/pvplus_360.json`;
    /// the machine tests check the shipped description itself).
    fn pv360() -> SpringPin {
        SpringPin::new(0.110, 0.085, 0.100, 0.050, 0.024, 0.080).unwrap()
    }

    /// Independent spring length: the spring axis placed from the pin
    /// geometry at beta = 0, the pin attachment turned with nalgebra's
    /// Rotation2, the seat found by bisection on the closure.
    fn length_indep(s: &SpringPin, beta: f64) -> f64 {
        let q0 = Vector2::new(s.d3 - s.d1, -s.dsspring);
        let ys = q0.y - (s.lpinspring.powi(2) - (s.x0primespring - q0.x).powi(2)).sqrt();
        let q = Rotation2::new(-beta) * q0;
        let u = solve_slider(
            q,
            Vector2::new(0.0, ys),
            Vector2::new(1.0, 0.0),
            s.lpinspring,
        );
        s.x0primespring + s.x0prime - u
    }

    #[test]
    fn matches_independent_geometry_and_energy() {
        let sp = pv360();
        assert!((length_indep(&sp, 0.0) - sp.x0prime).abs() < 1e-12);
        let r = SpringReference {
            m: &sp,
            length: &|x| sp.length(x),
            force: &|x| K * (FREE - sp.length(x)).max(0.0),
            length_indep: &|b| length_indep(&sp, b),
            k: K,
            free: FREE,
        };
        let tally = r.check(BMIN, BMAX, 100, 0.01);
        println!("spring pin: {}", tally.spring_report());
    }

    #[test]
    fn constructor_drawing_and_equations() {
        // the seat cannot be one pin length from the attachment
        let far = SpringPin::new(0.110, 0.085, 0.100, 0.050, 0.100, 0.080);
        error_naming(far, &["x0primespring", "lpinspring"]);
        let sp = pv360();
        // pin length preserved in the drawing
        drawn_link(&sp, BMAX, 3, (0, 1), sp.lpinspring);
        test_kit::drawing(&sp, BMIN, BMAX, "servo spring");
        assert!(sp.equations_html().contains("lpinspring"));
        assert_eq!(sp.kind(), "spring_pin");
    }
}
