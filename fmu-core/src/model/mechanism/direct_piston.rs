//! Setting piston acting directly on the swash plate (VP1 upper and lower
//! setting pistons): the piston slides on a fixed axis in the housing and its
//! tip (a ball or a slipper) bears on a flat face of the swash plate and slides
//! on it. There is no link: the contact point is where the piston axis meets
//! the plate face.
//!
//! The thesis (4.3.2) names the two VP1 setting pistons but its input lists for
//! them did not survive; the geometry and the parameter names below are ours.
//! All lengths in metres, angles in radians, in the mechanism frame of
//! [`super`] (origin at the swivel axis C, `x` along the shaft towards the
//! barrel, `y` up). `sigma = +1` for the upper piston, `-1` for the lower one;
//! every parameter is mirrored with `sigma`, so the lower piston with the same
//! values is the mirror image of the upper one about the shaft axis.
//!
//! - `lact`: distance from C to the piston axis, measured on the vertical
//!   through C (the axis passes through `O = (0, sigma lact)`), positive;
//! - `theta`: inclination of the piston axis from the shaft axis; the unit
//!   vector pointing from the plate into the piston bore is
//!   `e = (cos theta, sigma sin theta)` (`theta > 0`: the bore end lies further
//!   from the shaft axis than the tip);
//! - `dface`: signed distance from C to the plate face that carries the tip,
//!   along the face normal; for a ball tip of radius `r` this is the face
//!   offset by `r` towards the piston (the locus of the ball centre);
//! - `gamma`: angle of that face normal from the shaft axis at `beta = 0`: the
//!   face is the plate-fixed line `n0 . P0 = dface`,
//!   `n0 = (cos gamma, sigma sin gamma)` (`gamma = 0`: the face is parallel to
//!   the slipper plane);
//! - `beta_ref`: swivel angle where the source coordinate is zero: the angle
//!   where the piston is most retracted (its chamber smallest), i.e. the max
//!   swivel angle for the upper (destroking) piston and the min swivel angle
//!   for the lower (stroking) one.
//!
//! Contact point `P = O - s e` (`s`: travel of the tip along the axis towards
//! the plate); the face turns with the plate, `n(beta) = R(-beta) n0`, and the
//! contact condition `n(beta) . P = dface` gives in closed form
//! `s = (n . O - dface) / (n . e)`, with exact first and second derivatives
//! ([`axis_meets_plate_line`]). Source coordinate `x = s(beta) - s(beta_ref)`,
//! positive as the piston extends towards the plate, the direction of its
//! pressure force. The upper piston then destrokes (`dx/dbeta < 0`), the lower
//! piston strokes up (`dx/dbeta > 0`). Contact friction and the side load on
//! the piston (the contact force is normal to the face, the bore takes its
//! component across the axis) are not modelled; by virtual work the torque is
//! still `T = F dx/dbeta` for the axial piston force `F`.

use super::geometry::body_point;
use super::{require_finite, Kinematics, Mechanism};

/// Smallest `|cos|` of the angle between the piston axis and the face normal
/// for which the contact is accepted (about 89.9 deg).
const MIN_INCIDENCE: f64 = 1e-3;

/// Intersection of a housing-fixed line `O + s d` with a plate-fixed line
/// `{P0 : n0 . P0 = c}` (given at `beta = 0`, turned with the plate by
/// `-beta`). Returns `s` [m], `ds/dbeta` [m/rad], `d2s/dbeta2` [m/rad^2] and
/// `n(beta) . d` (zero when the lines are parallel; the caller decides the
/// accepted incidence).
///
/// With `n = R(-beta) n0` the condition is `n . (O + s d) = c`, so
/// `s = (c - n . O) / (n . d)`; with `n' = dn/dbeta`, `n'' = -n` and the
/// intersection point `P`: `s' = -(n' . P) / (n . d)` and
/// `s'' = (c - 2 s' (n' . d)) / (n . d)`.
#[inline]
pub fn axis_meets_plate_line(
    o: [f64; 2],
    d: [f64; 2],
    n0: [f64; 2],
    c: f64,
    beta: f64,
) -> (f64, f64, f64, f64) {
    let (n, dn, _) = body_point(n0, beta);
    let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
    let den = dot(n, d);
    if den == 0.0 {
        return (f64::NAN, f64::NAN, f64::NAN, 0.0);
    }
    let s = (c - dot(n, o)) / den;
    let p = [o[0] + s * d[0], o[1] + s * d[1]];
    let ds = -dot(dn, p) / den;
    let dds = (c - 2.0 * ds * dot(dn, d)) / den;
    (s, ds, dds, den)
}

/// Which of the two VP1 setting pistons.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Above the swivel axis; its pressure force destrokes the pump.
    Upper,
    /// Below the swivel axis (system pressure); its force strokes the pump up.
    Lower,
}

impl Side {
    /// `+1` for the upper piston, `-1` for the lower one.
    pub fn sign(self) -> f64 {
        match self {
            Side::Upper => 1.0,
            Side::Lower => -1.0,
        }
    }

    /// Default parameter prefix (with its trailing dot) for error messages.
    pub fn default_prefix(self) -> &'static str {
        match self {
            Side::Upper => "setting_piston_upper.",
            Side::Lower => "setting_piston_lower.",
        }
    }
}

/// A setting piston pushing its tip directly on a face of the swash plate.
#[derive(Debug, Clone)]
pub struct DirectPiston {
    /// Upper (destroking) or lower (stroking) piston.
    pub side: Side,
    /// Distance from C to the piston axis on the vertical through C [m].
    pub lact: f64,
    /// Inclination of the piston axis from the shaft axis [rad] (mirrored for
    /// the lower piston).
    pub theta: f64,
    /// Signed distance from C to the plate face carrying the tip (ball centre
    /// locus), along its normal [m].
    pub dface: f64,
    /// Angle of the plate face normal from the shaft axis at beta = 0 [rad]
    /// (mirrored for the lower piston; 0: face parallel to the slipper plane).
    pub gamma: f64,
    /// Swivel angle where the source coordinate is zero [rad].
    pub beta_ref: f64,
    s_ref: f64,
}

impl DirectPiston {
    /// Validates the geometry at `beta_ref`: positive `lact`, axis and face
    /// inclinations below 80 deg, the axis meeting the face, and the contact
    /// point on the piston's side of the shaft axis (so that the upper piston
    /// destrokes and the lower one strokes up). The whole swivel range is
    /// checked by [`super::check_range`] when the machine is built.
    ///
    /// `prefix` is the parameter prefix with its trailing dot (e.g.
    /// `"setting_piston_A."`) used to name parameters in the error messages.
    /// `beta_ref` must be the angle where the piston is most retracted: the
    /// max swivel angle for [`Side::Upper`], the min for [`Side::Lower`]
    /// (otherwise `x` is negative and a chamber volume `V0 + A x` shrinks
    /// below its dead volume).
    pub fn new(
        prefix: &str,
        side: Side,
        lact: f64,
        theta: f64,
        dface: f64,
        gamma: f64,
        beta_ref: f64,
    ) -> Result<DirectPiston, String> {
        let pre = prefix;
        require_finite(
            pre,
            &[
                ("lact", lact),
                ("theta", theta),
                ("dface", dface),
                ("gamma", gamma),
            ],
        )?;
        if lact <= 0.0 {
            return Err(format!(
                "{pre}lact = {:.3} mm: the piston axis must lie at a positive distance from the swivel axis on its side of it",
                lact * 1e3
            ));
        }
        let lim = 80f64.to_radians();
        if theta.abs() >= lim {
            return Err(format!(
                "{pre}theta = {:.2} deg: the piston axis inclination must be below 80 deg",
                theta.to_degrees()
            ));
        }
        if gamma.abs() >= lim {
            return Err(format!(
                "{pre}gamma = {:.2} deg: the plate face normal inclination must be below 80 deg",
                gamma.to_degrees()
            ));
        }
        let mut m = DirectPiston {
            side,
            lact,
            theta,
            dface,
            gamma,
            beta_ref,
            s_ref: 0.0,
        };
        let (s, _, _, den) = m.s(beta_ref);
        if -den < MIN_INCIDENCE || !s.is_finite() {
            return Err(format!(
                "{pre}theta / {pre}gamma: the piston axis does not meet the plate face at beta = {:.2} deg (nearly parallel, or the tip would act on the back of the face)",
                beta_ref.to_degrees()
            ));
        }
        m.s_ref = s;
        let p = m.contact(beta_ref);
        if side.sign() * p[1] <= 0.0 {
            return Err(format!(
                "{pre}lact / {pre}theta: the contact point at beta = {:.2} deg is at y = {:.2} mm, on the wrong side of the shaft axis for the {} piston",
                beta_ref.to_degrees(),
                p[1] * 1e3,
                if side == Side::Upper { "upper" } else { "lower" }
            ));
        }
        Ok(m)
    }

    /// Point of the piston axis on the vertical through C [m].
    pub fn axis_origin(&self) -> [f64; 2] {
        [0.0, self.side.sign() * self.lact]
    }

    /// Unit vector along the axis, from the plate into the bore.
    pub fn axis_direction(&self) -> [f64; 2] {
        [self.theta.cos(), self.side.sign() * self.theta.sin()]
    }

    /// Face normal at beta = 0 (plate coordinates).
    pub fn face_normal(&self) -> [f64; 2] {
        [self.gamma.cos(), self.side.sign() * self.gamma.sin()]
    }

    fn s(&self, beta: f64) -> (f64, f64, f64, f64) {
        let e = self.axis_direction();
        axis_meets_plate_line(
            self.axis_origin(),
            [-e[0], -e[1]],
            self.face_normal(),
            self.dface,
            beta,
        )
    }

    /// Contact point (tip or ball centre) at `beta` [m].
    pub fn contact(&self, beta: f64) -> [f64; 2] {
        let (s, _, _, _) = self.s(beta);
        let (o, e) = (self.axis_origin(), self.axis_direction());
        [o[0] - s * e[0], o[1] - s * e[1]]
    }
}

impl Mechanism for DirectPiston {
    fn kind(&self) -> &'static str {
        "direct_piston"
    }

    fn kinematics(&self, beta: f64) -> Kinematics {
        let (s, ds, dds, den) = self.s(beta);
        let valid = -den >= MIN_INCIDENCE && s.is_finite();
        Kinematics::new(s - self.s_ref, ds, dds, valid)
    }

    fn points(&self, beta: f64) -> Vec<(&'static str, [f64; 2])> {
        let p = self.contact(beta);
        let e = self.axis_direction();
        let foot0 = self.face_normal().map(|v| v * self.dface);
        let foot = body_point(foot0, beta).0;
        vec![
            ("piston", [p[0] + 0.04 * e[0], p[1] + 0.04 * e[1]]),
            ("contact (piston tip on swash plate)", p),
            ("plate face foot", foot),
        ]
    }

    fn equations_html(&self) -> String {
        let which = match self.side {
            Side::Upper => "upper (destroking)",
            Side::Lower => "lower (stroking, system pressure)",
        };
        format!(
            r#"<h3>Setting piston acting directly on the swash plate: {which}</h3>
<p>Piston axis through <code>O = (0, &sigma; lact)</code> with direction (plate to bore)
<code>e = (cos &theta;, &sigma; sin &theta;)</code>, <code>&sigma; = {sigma:+}</code>. The piston tip (ball
centre) slides on a face of the swash plate, the plate-fixed line <code>n(&beta;)&middot;P = dface</code>,
<code>n(&beta;) = R(-&beta;) n0</code>, <code>n0 = (cos &gamma;, &sigma; sin &gamma;)</code>. Contact point
<code>P = O - s e</code> with</p>
<p><code>s(&beta;) = (n&middot;O - dface) / (n&middot;e)</code>,
<code>ds/d&beta; = -(n'&middot;P) / (n&middot;d)</code>,
<code>d&sup2;s/d&beta;&sup2; = (dface - 2 (ds/d&beta;)(n'&middot;d)) / (n&middot;d)</code>,
with <code>d = -e</code>, <code>n' = dn/d&beta;</code>.</p>
<p>Piston travel towards the plate <code>x = s(&beta;) - s(&beta;ref)</code>
(<code>&beta;ref</code>: where the piston is most retracted), velocity
<code>v = (dx/d&beta;) d&beta;/dt</code>, torque by virtual work <code>T = F dx/d&beta;</code>: negative
(destroking) for the upper piston, positive (stroking) for the lower one. The contact force is
normal to the face; its component across the axis is taken by the bore; contact friction is
not modelled.</p>"#,
            sigma = self.side.sign() as i32
        )
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_kit::{self, error_naming, sweep, Reference, Swing, Tally, DEG};
    use super::*;
    use nalgebra::{Matrix2, Rotation2, Vector2};

    /// VP1 075 sample range (assumed).
    const BMIN: f64 = 0.0;
    const BMAX: f64 = 18.0 * DEG;
    const PRE: &str = "setting_piston_A.";

    /// Sample geometries: the VP1 075 example values and variants with
    /// inclined axes and faces.
    fn cases() -> Vec<DirectPiston> {
        let mut v = Vec::new();
        for side in [Side::Upper, Side::Lower] {
            let bref = if side == Side::Upper { BMAX } else { BMIN };
            for (lact, theta, dface, gamma) in [
                (0.060, 0.0, -0.010, 0.0),
                (0.055, 8.0 * DEG, -0.004, 0.0),
                (0.065, -12.0 * DEG, 0.006, 15.0 * DEG),
                (0.050, 20.0 * DEG, 0.0, -10.0 * DEG),
            ] {
                v.push(
                    DirectPiston::new(side.default_prefix(), side, lact, theta, dface, gamma, bref)
                        .unwrap(),
                );
            }
        }
        v
    }

    /// Independent: the two lines through two points each, turned with
    /// nalgebra's rotation, intersected by an LU solve of the 2x2 system.
    fn s_indep(m: &DirectPiston, beta: f64) -> f64 {
        let sg = m.side.sign();
        let o = Vector2::new(0.0, sg * m.lact);
        let d = -Vector2::new(m.theta.cos(), sg * m.theta.sin());
        let n0 = Vector2::new(m.gamma.cos(), sg * m.gamma.sin());
        let q0 = n0 * m.dface;
        let q1 = q0 + Vector2::new(-n0.y, n0.x) * 0.05;
        let rot = Rotation2::new(-beta);
        let (a, b) = (rot * q0, rot * q1);
        let mat = Matrix2::from_columns(&[d, -(b - a)]);
        let st = mat.lu().solve(&(a - o)).expect("lines parallel");
        st.x
    }

    fn x_indep(m: &DirectPiston, beta: f64) -> f64 {
        s_indep(m, beta) - s_indep(m, m.beta_ref)
    }

    #[test]
    fn matches_independent_intersection_lever_and_velocity() {
        let mut tally = Tally::default();
        for m in cases() {
            let x = |b: f64| x_indep(&m, b);
            let stroke = (x(BMIN) - x(BMAX)).abs();
            assert!(stroke > 0.01, "stroke {stroke}");
            assert!(x(m.beta_ref).abs() < 1e-15);
            let r = Reference::new(&m, &x, 8_000.0, stroke);
            r.check(sweep(BMIN, BMAX, 200), &mut tally, |b, k, t| {
                // the piston is never behind its reference (most retracted) position
                assert!(k.x >= -1e-12 * stroke, "{:?} x {} at {b}", m.side, k.x);
                match m.side {
                    Side::Upper => assert!(t < 0.0, "upper piston destrokes"),
                    Side::Lower => assert!(t > 0.0, "lower piston strokes up"),
                }
            });
            Swing::across(BMIN, BMAX, 0.3).check(&m, &x, &mut tally);
        }
        println!("direct piston: {}", tally.report());
    }

    #[test]
    fn reduces_to_tangent_law_for_face_through_c() {
        // dface = 0, gamma = 0, theta = 0: the tip on the plate line through C,
        // s = -sigma lact tan(beta).
        for side in [Side::Upper, Side::Lower] {
            let m =
                DirectPiston::new(side.default_prefix(), side, 0.06, 0.0, 0.0, 0.0, 0.0).unwrap();
            for i in 0..=20 {
                let b = -0.3 + 0.03 * i as f64;
                let k = m.kinematics(b);
                let sg = side.sign();
                assert!((k.x + sg * 0.06 * b.tan()).abs() < 1e-15);
                assert!((k.dx + sg * 0.06 / b.cos().powi(2)).abs() < 1e-14);
                assert!((k.ddx + sg * 0.12 * b.tan() / b.cos().powi(2)).abs() < 1e-13);
            }
        }
    }

    #[test]
    fn mirror_symmetry_of_upper_and_lower() {
        let mk = |side| DirectPiston::new(PRE, side, 0.06, 0.1, -0.005, 0.2, 0.0).unwrap();
        let (up, lo) = (mk(Side::Upper), mk(Side::Lower));
        for i in 0..=20 {
            let b = -0.3 + 0.03 * i as f64;
            let (ku, kl) = (up.kinematics(b), lo.kinematics(-b));
            assert!((ku.x - kl.x).abs() < 1e-15);
            assert!((ku.dx + kl.dx).abs() < 1e-14);
            assert!((ku.ddx - kl.ddx).abs() < 1e-13);
        }
    }

    #[test]
    fn constructor_rejects_bad_geometry_naming_the_parameter() {
        let new = |side, [lact, theta, dface, gamma]: [f64; 4]| {
            DirectPiston::new(PRE, side, lact, theta, dface, gamma, 0.0)
        };
        for (side, geometry, name) in [
            (Side::Upper, [0.0, 0.0, 0.0, 0.0], "lact"),
            (Side::Lower, [0.05, 85.0 * DEG, 0.0, 0.0], "theta"),
            (Side::Upper, [0.05, 0.0, 0.0, 80.0 * DEG], "gamma"),
        ] {
            error_naming(new(side, geometry), &[&format!("{PRE}{name}")]);
        }
        // axis parallel to the face
        let parallel = new(Side::Upper, [0.05, 60.0 * DEG, 0.0, -30.0 * DEG]);
        error_naming(parallel, &["does not meet the plate face"]);
        // steep axis crossing the shaft axis before the face: contact on the wrong side
        let crossing = new(Side::Upper, [0.01, -70.0 * DEG, 0.2, 0.0]);
        error_naming(crossing, &["wrong side"]);
    }

    #[test]
    fn drawing_and_equations() {
        let m = &cases()[1];
        let pts = m.points(BMAX);
        assert_eq!(pts.len(), 3);
        let p = m.contact(BMAX);
        let n = body_point(m.face_normal(), BMAX).0;
        assert!((n[0] * p[0] + n[1] * p[1] - m.dface).abs() < 1e-15);
        assert!(m.equations_html().contains("dface"));
        test_kit::drawing(m, BMIN, BMAX, "direct piston");
    }
}
