//! C24 setting piston (A or B): a piston rod on a ball joint in the housing
//! whose spherical head, carrying the piston ring, slides in a bore (the
//! setting-piston chamber) in the yoke. Exact 3D geometry, including the tilt
//! of the piston head in its bore that the thesis neglected (4.4.1).
//!
//! # Reading of the thesis
//!
//! The thesis's figures 4-43 .. 4-57 are lost; its input list survived. Its
//! inputs are a piston length "from the centre of the ball joint to the piston
//! head centre" (`l1`), a "radius of the piston ring" (`l2`), the chamber
//! position "at swivel angle 0" (`l3`, and the yoke lengths `a`, `b`), and its
//! tilt angle is "the difference between the actual angle of the piston head
//! with the vertical and the ideal angle, which is always orthogonal to the
//! setting piston chamber and thus makes the angle beta with the vertical". So
//! the chamber turns with the yoke, and the piston is a rod of fixed length
//! between a ball joint and a spherical head that tilts in the chamber. That
//! is the mechanism modelled here. (A cylinder pivoted in the housing with its
//! rod end on the yoke would make `l1`, `l2` and the head tilt meaningless.)
//! The rod is a two-force member between the ball centre `J` and the head
//! centre `P` (the head is a sphere, the ring centres it on the bore axis), so
//! the piston force on the yoke acts along the line `J`-`P`: that is the tilt.
//!
//! # Frame
//!
//! Right-handed, origin at the swivel axis C: `x` along the shaft axis (as in
//! [`super`]), `y` along the swivel axis, `z` up. The project's 2D mechanism
//! frame is the `x`-`z` plane (its `y` is our `z`); [`Mechanism::points`]
//! returns `(x, z)`. Yoke points turn with the swivel angle by the right-handed
//! rotation about `y`, `P(beta) = Ry(beta) P0`,
//! `Ry(b) (x, y, z) = (x cos b + z sin b, y, -x sin b + z cos b)`, which is the
//! project's `P(beta) = (x0 cos b + y0 sin b, -x0 sin b + y0 cos b)`. The
//! moment about `+y` is therefore the swivel torque (`My`, positive strokes
//! up); `Mx` and `Mz` are the moments about `x` and `z` through C.
//!
//! # Geometry of piston A (lengths in metres)
//!
//! - `l1`: rod length from the ball centre `J` to the head centre `P`;
//! - `l2` (thesis): radius of the piston ring; the piston area `pi l2^2` is
//!   the machine's `setting_piston_X.d_control = 2 l2`, not a parameter here;
//! - `l4`, `l5`, `l6`: the ball centre in the housing,
//!   `J = (l4, l6, l5)`: horizontal (along the shaft), vertical, and lateral
//!   ("side view") distance from C; fixed, so the thesis's "at beta = 0" is
//!   the same at every angle;
//! - `b`, `a`: horizontal and vertical distance from C to the closed end of the
//!   chamber ("top of the setting piston chamber", thesis: yoke horizontal and
//!   vertical length) at `beta = 0`: `T0 = (b, l6c, a)` in the yoke;
//! - `l3`: horizontal distance from C to the chamber axis at the height of the
//!   ball centre at `beta = 0`: the axis passes through `T0` and
//!   `M0 = (l3, l6c, l5)`; its unit vector `e0 = (M0 - T0)/|M0 - T0|` points
//!   from the closed end towards the mouth. `l3 = b` gives a chamber axis
//!   that is vertical at `beta = 0`, as the thesis describes;
//! - `l6c` (ours): lateral distance from C to the chamber axis. `l6c = l6`
//!   keeps the piston in the plane `y = l6` (the thesis's case: constant `Mx`
//!   arm); any other value makes the rod inclined in the side view too;
//! - `xmin`, `beta_ref`: the source coordinate equals `xmin` at `beta_ref`
//!   (thesis: "setting piston stroke xmin"; take `beta_ref` where the piston
//!   is most retracted and `xmin = 0` for the travel from there);
//! - `R1` (thesis: distance from C to the head centre at the max swivel angle)
//!   is not needed by the exact closure; it is derived, [`BallJoint::r1`],
//!   and can be checked against CAD.
//!
//! Piston B is piston A turned by 180 deg about the shaft axis (`y -> -y`,
//! `z -> -z`), with its own values of the same parameters: A sits on the
//! `+y` side (right in the thesis's top view, fig. 4-44), B on the `-y` side.
//! With a chamber above the ball, A's pressure pushes the yoke up at `x > 0`
//! and destrokes (towards negative beta, the pump side); B pushes it down and
//! strokes towards the motor side. Both give the same sign of `Mx` (the thesis:
//! both push the same side of the yoke into its bearing).
//!
//! # Closure
//!
//! In the yoke frame the ball centre is `Q(beta) = Ry(-beta) J`, the head
//! `P = T0 + s e0`, and `|P - Q| = l1` gives the chamber length (closed end to
//! head centre) `s = w.e0 - sqrt((w.e0)^2 - |w|^2 + l1^2)`, `w = Q - T0` (the
//! root with the ball beyond the head, towards the mouth). With `v = P - Q`,
//! `Q' = (-Q_z, 0, Q_x)`, `Q'' = (-Q_x, 0, -Q_z)`: `s' = (v.Q')/(v.e0)` and
//! `s'' = ((v'.Q' + v.Q'') (v.e0) - (v.Q') (s' - Q'.e0)) / (v.e0)^2`,
//! `v' = s' e0 - Q'`. Source coordinate `x = s - s(beta_ref) + xmin`: the
//! pressure pushes the head out of the chamber, towards larger `s`. Torque by
//! virtual work `My = F dx/dbeta`; it equals the moment of the rod force
//! `F / cos(tilt)` along `J -> P` (tests).

use super::{require_finite, Kinematics, Mechanism};

type V3 = [f64; 3];

#[inline]
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline]
fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline]
fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
#[inline]
fn scale(a: V3, k: f64) -> V3 {
    [a[0] * k, a[1] * k, a[2] * k]
}
#[inline]
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Yoke frame to housing frame at swivel angle `beta`: `Ry(beta) p`.
#[inline]
pub fn yoke_to_housing(p: V3, beta: f64) -> V3 {
    let (s, c) = beta.sin_cos();
    [p[0] * c + p[2] * s, p[1], -p[0] * s + p[2] * c]
}

/// Housing frame to yoke frame at swivel angle `beta`: `Ry(-beta) p`.
#[inline]
pub fn housing_to_yoke(p: V3, beta: f64) -> V3 {
    let (s, c) = beta.sin_cos();
    [p[0] * c - p[2] * s, p[1], p[0] * s + p[2] * c]
}

/// Smallest accepted cosine of the head tilt (60 deg): beyond it the rod
/// would jam in the bore and the lever grows without bound.
const MIN_COS_TILT: f64 = 0.5;

/// Which of the two C24 setting pistons.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Right in the thesis's top view, on the `+y` side.
    A,
    /// Left in the top view: piston A turned by 180 deg about the shaft axis.
    B,
}

impl Side {
    /// `+1` for A, `-1` for B (the sign applied to `y` and `z`).
    pub fn sign(self) -> f64 {
        match self {
            Side::A => 1.0,
            Side::B => -1.0,
        }
    }

    /// Default parameter prefix (with its trailing dot) for error messages.
    pub fn default_prefix(self) -> &'static str {
        match self {
            Side::A => "setting_piston_A.",
            Side::B => "setting_piston_B.",
        }
    }
}

/// One C24 setting piston: rod on a housing ball joint, head in a yoke bore.
#[derive(Debug, Clone)]
pub struct BallJoint {
    /// A or B (B is A turned by 180 deg about the shaft axis).
    pub side: Side,
    /// Rod length, ball centre to head centre [m].
    pub l1: f64,
    /// Horizontal distance from C to the chamber axis at the height of the
    /// ball centre, at beta = 0 [m].
    pub l3: f64,
    /// Horizontal distance from C to the ball centre [m].
    pub l4: f64,
    /// Vertical distance from C to the ball centre [m] (mirrored for B).
    pub l5: f64,
    /// Lateral distance from C to the ball centre [m] (mirrored for B).
    pub l6: f64,
    /// Lateral distance from C to the chamber axis [m] (ours; = l6 in the
    /// thesis's planar case).
    pub l6c: f64,
    /// Vertical distance from C to the chamber's closed end at beta = 0 [m].
    pub a: f64,
    /// Horizontal distance from C to the chamber's closed end at beta = 0 [m].
    pub b: f64,
    /// Source coordinate at `beta_ref` [m].
    pub xmin: f64,
    /// Swivel angle where the source coordinate equals `xmin` [rad].
    pub beta_ref: f64,
    s_ref: f64,
}

/// Closure solution in the yoke frame.
#[derive(Debug, Clone, Copy)]
struct Closure {
    /// Chamber length, closed end to head centre [m].
    s: f64,
    ds: f64,
    dds: f64,
    /// Rod vector from the ball centre to the head centre (yoke frame).
    v: V3,
    /// cos of the head tilt: angle between the rod and the chamber axis.
    cos_tilt: f64,
    valid: bool,
}

impl BallJoint {
    /// Builds piston `side` and checks that it assembles at `beta_ref` (the
    /// whole swivel range is checked by [`super::check_range`] when the
    /// machine is built). `prefix` (with its trailing dot, e.g.
    /// `"setting_piston_A."`) names the parameters in error messages.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        prefix: &str,
        side: Side,
        l1: f64,
        l3: f64,
        l4: f64,
        l5: f64,
        l6: f64,
        l6c: f64,
        a: f64,
        b: f64,
        xmin: f64,
        beta_ref: f64,
    ) -> Result<BallJoint, String> {
        let pre = prefix;
        require_finite(
            pre,
            &[
                ("l1", l1),
                ("l3", l3),
                ("l4", l4),
                ("l5", l5),
                ("l6", l6),
                ("l6c", l6c),
                ("a", a),
                ("b", b),
                ("xmin", xmin),
                ("beta_ref", beta_ref),
            ],
        )?;
        if l1 <= 0.0 {
            return Err(format!(
                "{pre}l1 = {:.3} mm: the rod length (ball centre to head centre) must be positive",
                l1 * 1e3
            ));
        }
        if ((l3 - b).powi(2) + (l5 - a).powi(2)).sqrt() < 1e-6 {
            return Err(format!(
                "{pre}a / {pre}b / {pre}l3: the chamber's closed end (b, a) = ({:.2}, {:.2}) mm and its axis point (l3, l5) = ({:.2}, {:.2}) mm coincide, so the chamber axis is undefined",
                b * 1e3,
                a * 1e3,
                l3 * 1e3,
                l5 * 1e3
            ));
        }
        let mut m = BallJoint {
            side,
            l1,
            l3,
            l4,
            l5,
            l6,
            l6c,
            a,
            b,
            xmin,
            beta_ref,
            s_ref: 0.0,
        };
        let k = m.closure(beta_ref);
        if !k.valid {
            let why = if !k.s.is_finite() {
                format!(
                    "the rod (l1 = {:.2} mm) cannot reach the chamber axis from the ball joint at (l4, l5) = ({:.2}, {:.2}) mm",
                    l1 * 1e3,
                    l4 * 1e3,
                    l5 * 1e3
                )
            } else if k.s <= 0.0 {
                format!(
                    "the head centre lies {:.2} mm beyond the chamber's closed end (a = {:.2} mm); lengthen the chamber (a) or shorten the rod (l1)",
                    -k.s * 1e3,
                    a * 1e3
                )
            } else {
                format!(
                    "the head tilts {:.1} deg in its bore (limit 60 deg); bring the ball joint (l4, l5) closer to the chamber axis (l3)",
                    k.cos_tilt.clamp(-1.0, 1.0).acos().to_degrees()
                )
            };
            return Err(format!(
                "{pre}l1 / {pre}l3 / {pre}l4 / {pre}l5 / {pre}a / {pre}b: at beta_ref = {:.2} deg {why}",
                beta_ref.to_degrees()
            ));
        }
        m.s_ref = k.s;
        Ok(m)
    }

    fn sg(&self) -> f64 {
        self.side.sign()
    }

    /// Ball centre `J` in the housing frame [m].
    pub fn ball(&self) -> V3 {
        let g = self.sg();
        [self.l4, g * self.l6, g * self.l5]
    }

    /// Closed end of the chamber `T0` in the yoke frame [m].
    pub fn chamber_end(&self) -> V3 {
        let g = self.sg();
        [self.b, g * self.l6c, g * self.a]
    }

    /// Unit vector of the chamber axis in the yoke frame, closed end to mouth.
    pub fn chamber_axis(&self) -> V3 {
        let g = self.sg();
        let d = [self.l3 - self.b, 0.0, g * (self.l5 - self.a)];
        let n = dot(d, d).sqrt();
        scale(d, 1.0 / n)
    }

    fn closure(&self, beta: f64) -> Closure {
        let j = self.ball();
        let t0 = self.chamber_end();
        let e0 = self.chamber_axis();
        let q = housing_to_yoke(j, beta);
        let dq = [-q[2], 0.0, q[0]];
        let ddq = [-q[0], 0.0, -q[2]];
        let w = sub(q, t0);
        let we = dot(w, e0);
        let disc = we * we - dot(w, w) + self.l1 * self.l1;
        let root = disc.max(0.0).sqrt();
        let s = we - root;
        let v = sub(add(t0, scale(e0, s)), q);
        let den = dot(v, e0); // = -root
        let cos_tilt = -den / self.l1;
        let mut valid = disc > 0.0 && s > 0.0 && cos_tilt >= MIN_COS_TILT;
        if den.abs() < 1e-300 {
            return Closure {
                s: if disc >= 0.0 { s } else { f64::NAN },
                ds: 0.0,
                dds: 0.0,
                v,
                cos_tilt,
                valid: false,
            };
        }
        let num = dot(v, dq);
        let ds = num / den;
        let dv = sub(scale(e0, ds), dq);
        let dnum = dot(dv, dq) + dot(v, ddq);
        let dden = ds - dot(dq, e0);
        let dds = (dnum * den - num * dden) / (den * den);
        if !(s.is_finite() && ds.is_finite() && dds.is_finite()) {
            valid = false;
        }
        Closure {
            s: if disc >= 0.0 { s } else { f64::NAN },
            ds,
            dds,
            v,
            cos_tilt,
            valid,
        }
    }

    /// Chamber length from the closed end to the head centre [m].
    pub fn chamber_length(&self, beta: f64) -> f64 {
        self.closure(beta).s
    }

    /// Head centre `P` in the housing frame [m].
    pub fn head(&self, beta: f64) -> V3 {
        let k = self.closure(beta);
        let p = add(self.chamber_end(), scale(self.chamber_axis(), k.s));
        yoke_to_housing(p, beta)
    }

    /// Tilt of the piston head in its bore [rad]: the angle between the rod
    /// (`J -> P`) and the chamber axis (the thesis's tilt angle).
    pub fn tilt(&self, beta: f64) -> f64 {
        self.closure(beta).cos_tilt.clamp(-1.0, 1.0).acos()
    }

    /// Exact force on the yoke [N] (housing frame) of a piston force `force`
    /// (pressure times area, pushing the head out of the chamber): the rod
    /// force `force / cos(tilt)` along `J -> P`; its line of action passes
    /// through `J` and `P`. Its component along the chamber axis (towards
    /// the closed end) is `force` (the thesis's F1), the rest is the tilt
    /// force `force tan(tilt)` across the axis (the thesis's F2).
    pub fn force_vector(&self, beta: f64, force: f64) -> V3 {
        let k = self.closure(beta);
        let u = yoke_to_housing(scale(k.v, 1.0 / self.l1), beta);
        scale(u, force / k.cos_tilt)
    }

    /// Exact moments `(Mx, My, Mz)` [N.m] about C of the piston force on the
    /// yoke. `My = force dx/dbeta`.
    pub fn moments(&self, beta: f64, force: f64) -> V3 {
        cross(self.ball(), self.force_vector(beta, force))
    }

    /// The thesis's simplification: the force `force` taken along the chamber
    /// axis (the ideal, untilted piston direction, which is the initial
    /// direction turned with the swivel angle), acting on the axis line;
    /// moments `(Mx, My, Mz)` [N.m] about C. Its `My` is constant:
    /// `force (T0 x (-e0))_y`, the force times the distance of the chamber
    /// axis from C. The difference to [`Self::moments`] is the moment of the
    /// tilt force (the thesis included that force in Mx and Mz, not in My).
    pub fn moments_simplified(&self, beta: f64, force: f64) -> V3 {
        let t = yoke_to_housing(self.chamber_end(), beta);
        let f = yoke_to_housing(scale(self.chamber_axis(), -force), beta);
        cross(t, f)
    }

    /// The thesis's `R1`: distance from C to the head centre at `beta_max` [m].
    pub fn r1(&self, beta_max: f64) -> f64 {
        let p = self.head(beta_max);
        dot(p, p).sqrt()
    }
}

impl Mechanism for BallJoint {
    fn kind(&self) -> &'static str {
        "ball_joint"
    }

    fn kinematics(&self, beta: f64) -> Kinematics {
        let k = self.closure(beta);
        Kinematics::new(k.s - self.s_ref + self.xmin, k.ds, k.dds, k.valid)
    }

    /// Side view, the `(x, z)` projection: yoke arm from C to the chamber's
    /// closed end, chamber axis to the head, rod to the ball joint.
    fn points(&self, beta: f64) -> Vec<(&'static str, [f64; 2])> {
        let xz = |p: V3| [p[0], p[2]];
        let t = yoke_to_housing(self.chamber_end(), beta);
        vec![
            ("yoke (C)", [0.0, 0.0]),
            ("chamber end (yoke)", xz(t)),
            ("piston head", xz(self.head(beta))),
            ("ball joint (housing)", xz(self.ball())),
        ]
    }

    fn equations_html(&self) -> String {
        let which = match self.side {
            Side::A => "A (+y side)",
            Side::B => "B (-y side, A turned by 180&deg; about the shaft axis)",
        };
        format!(
            r#"<h3>Setting piston {which}: rod on a ball joint, head tilting in a yoke bore (exact 3D)</h3>
<p>Frame: origin at the swivel axis C, <code>x</code> along the shaft, <code>y</code> along the swivel
axis, <code>z</code> up; yoke points turn by <code>Ry(&beta;)</code>, so the moment about <code>y</code>
(<code>My</code>) is the swivel torque. Ball centre in the housing <code>J = (l4, &sigma; l6, &sigma; l5)</code>,
<code>&sigma; = {sigma:+}</code>. Chamber in the yoke: closed end <code>T0 = (b, &sigma; l6c, &sigma; a)</code>,
axis through <code>T0</code> and <code>(l3, &sigma; l6c, &sigma; l5)</code>, unit vector <code>e0</code> (closed
end to mouth). Head centre <code>P = T0 + s e0</code> (yoke frame), rod length <code>l1</code>.</p>
<p>Closure in the yoke frame, <code>Q = Ry(-&beta;) J</code>, <code>w = Q - T0</code>:
<code>s = w&middot;e0 - sqrt((w&middot;e0)&sup2; - |w|&sup2; + l1&sup2;)</code>;
with <code>v = P - Q</code>, <code>Q' = (-Q<sub>z</sub>, 0, Q<sub>x</sub>)</code>:
<code>ds/d&beta; = (v&middot;Q')/(v&middot;e0)</code>, and <code>d&sup2;s/d&beta;&sup2;</code> by differentiating that quotient.</p>
<p>Piston travel <code>x = s(&beta;) - s(&beta;ref) + xmin</code>; swivel torque by virtual work
<code>My = F dx/d&beta;</code> (<code>F = p &pi; l2&sup2;</code>). The rod is a two-force member: the force on the
yoke is <code>F / cos &tau;</code> along <code>J &rarr; P</code>, with the head tilt
<code>cos &tau; = -(v&middot;e0)/l1</code>; it splits into <code>F</code> along the chamber axis (thesis F1)
and <code>F tan &tau;</code> across it (thesis F2). The side moments <code>(Mx, Mz) = (J &times; F<sub>rod</sub>)<sub>x,z</sub></code>
are information (Mx loads the yoke bearing). The thesis's My took only F1, a constant
<code>F (T0 &times; (-e0))<sub>y</sub></code>; this model includes the tilt.</p>"#,
            sigma = self.sg() as i32
        )
    }

    fn side_moments(&self, beta: f64, force: f64) -> Option<(f64, f64)> {
        let m = self.moments(beta, force);
        Some((m[0], m[2]))
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_kit::{self, bisect, error_naming, sweep, Reference, Swing, Tally, DEG};
    use super::*;
    use nalgebra::{Rotation3, Vector3};

    /// Support range of the C24 module.
    const BMIN: f64 = -45.0 * DEG;
    const BMAX: f64 = 45.0 * DEG;

    /// C24-195 sample (assumed, no CAD data): l1, l3, l4, l5, l6, l6c, a, b.
    const C24_195: [f64; 8] = [0.090, 0.060, 0.070, 0.0, 0.080, 0.080, 0.150, 0.060];
    /// Sample end stops (assumed): -40 .. +40 deg.
    const C24_BETA: (f64, f64) = (-40.0 * DEG, 40.0 * DEG);

    /// Piston `side` from a geometry `p` (l1, l3, l4, l5, l6, l6c, a, b), its
    /// parameters named with the side's default prefix.
    fn new(side: Side, p: [f64; 8], xmin: f64, beta_ref: f64) -> Result<BallJoint, String> {
        BallJoint::new(
            side.default_prefix(),
            side,
            p[0],
            p[1],
            p[2],
            p[3],
            p[4],
            p[5],
            p[6],
            p[7],
            xmin,
            beta_ref,
        )
    }

    fn sample(side: Side) -> BallJoint {
        let bref = match side {
            Side::A => C24_BETA.1,
            Side::B => C24_BETA.0,
        };
        new(side, C24_195, 0.0, bref).unwrap()
    }

    /// The samples and variants: inclined chamber, ball off the swivel
    /// height, rod inclined in the side view (3D), nonzero xmin.
    fn cases() -> Vec<BallJoint> {
        let mut v = vec![sample(Side::A), sample(Side::B)];
        for side in [Side::A, Side::B] {
            for (p, xmin) in [
                (
                    [0.100, 0.055, 0.070, -0.010, 0.080, 0.095, 0.160, 0.062],
                    0.003,
                ),
                (
                    [0.095, 0.058, 0.066, 0.008, 0.075, 0.060, 0.160, 0.058],
                    0.0,
                ),
                (
                    [0.110, 0.064, 0.072, 0.0, -0.070, -0.052, 0.170, 0.070],
                    0.010,
                ),
            ] {
                v.push(new(side, p, xmin, 0.1).unwrap());
            }
        }
        v
    }

    /// Independent geometry with nalgebra: the chamber axis turned with
    /// Rotation3 about y, the head found by bisection on |T + t e - J| = l1.
    struct Indep {
        j: Vector3<f64>,
        t0: Vector3<f64>,
        m0: Vector3<f64>,
        l1: f64,
    }

    impl Indep {
        fn of(m: &BallJoint) -> Indep {
            let g = m.side.sign();
            // B is A turned by 180 deg about the x axis
            let flip = Rotation3::from_axis_angle(
                &Vector3::x_axis(),
                if g > 0.0 { 0.0 } else { std::f64::consts::PI },
            );
            Indep {
                j: flip * Vector3::new(m.l4, m.l6, m.l5),
                t0: flip * Vector3::new(m.b, m.l6c, m.a),
                m0: flip * Vector3::new(m.l3, m.l6c, m.l5),
                l1: m.l1,
            }
        }

        /// Chamber end, unit axis (closed end to mouth) and head at beta,
        /// housing frame; and the chamber length t. The head is the root
        /// between the foot of the ball centre on the axis and one rod
        /// length (and a bit) towards the closed end.
        fn solve(&self, beta: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>, f64) {
            let r = Rotation3::from_axis_angle(&Vector3::y_axis(), beta);
            let t = r * self.t0;
            let e = r * (self.m0 - self.t0).normalize();
            let foot = (self.j - t).dot(&e);
            let f = |u: f64| (t + e * u - self.j).norm() - self.l1;
            let u = bisect(f, foot, foot - self.l1 - 1e-3);
            (t, e, t + e * u, u)
        }

        fn s(&self, beta: f64) -> f64 {
            self.solve(beta).3
        }
    }

    fn x_indep(m: &BallJoint, ind: &Indep, beta: f64) -> f64 {
        ind.s(beta) - ind.s(m.beta_ref) + m.xmin
    }

    #[test]
    fn matches_independent_3d_geometry_virtual_work_and_moments() {
        let force = 9_000.0;
        let mut tally = Tally::default();
        let mut em = 0.0f64;
        for m in cases() {
            let ind = Indep::of(&m);
            let stroke = (ind.s(BMIN) - ind.s(BMAX)).abs();
            assert!(stroke > 0.05, "stroke {stroke}");
            let x = |b: f64| x_indep(&m, &ind, b);
            let r = Reference::new(&m, &x, force, stroke);
            // My = F dx/dbeta is the virtual-work torque the kit checks
            r.check(sweep(BMIN, BMAX, 180), &mut tally, |b, _, my| {
                // head position
                let (_, e, p, _) = ind.solve(b);
                let pm = m.head(b);
                assert!((Vector3::from(pm) - p).norm() < 1e-9 * stroke);
                // (Mx, My, Mz) vs r x F, the rod force built independently:
                // along J -> P, component F along the chamber axis towards its end
                let u = (p - ind.j).normalize();
                let frod = u * (force / u.dot(&(-e)));
                let mr = p.cross(&frod);
                let mm = m.moments(b, force);
                let (mx, mz) = m.side_moments(b, force).unwrap();
                let sc = mr.norm();
                em = em.max((Vector3::from(mm) - mr).norm() / sc);
                assert!(
                    (Vector3::from(mm) - mr).norm() <= 1e-9 * sc,
                    "{mm:?} vs {mr}"
                );
                assert!((mx - mr.x).abs() <= 1e-9 * sc && (mz - mr.z).abs() <= 1e-9 * sc);
                assert!((my - mr.y).abs() <= 1e-6 * sc, "My {my} vs r x F {}", mr.y);
                // force vector: magnitude F / cos(tilt), tilt as the angle rod-axis
                let fv = Vector3::from(m.force_vector(b, force));
                assert!((fv - frod).norm() <= 1e-9 * force);
                let tilt = u.dot(&(-e)).clamp(-1.0, 1.0).acos();
                assert!((m.tilt(b) - tilt).abs() < 1e-7);
            });
            // velocity vs finite difference in time of the independent x
            let swing = Swing {
                b0: 0.0,
                amp: 0.6,
                w: 30.0,
                steps: 60,
                dt: 0.004,
            };
            swing.check(&m, &x, &mut tally);
        }
        println!(
            "C24 ball joint: max rel. errors x {:.1e}, My(virtual work) {:.1e}, r x F {em:.1e}, ddx {:.1e}, v {:.1e}",
            tally.x, tally.torque, tally.ddx, tally.v
        );
    }

    #[test]
    fn sample_directions_mirror_symmetry_and_reference() {
        let (a, b) = (sample(Side::A), sample(Side::B));
        let f = 9_000.0;
        for beta in sweep(BMIN, BMAX, 90) {
            let (ka, kb) = (a.kinematics(beta), b.kinematics(beta));
            assert!(ka.valid && kb.valid);
            // A destrokes (towards the pump side), B strokes up (motor side)
            assert!(ka.dx < 0.0 && kb.dx > 0.0);
            // B is A turned by 180 deg about x: x_B(b) = x_A(-b) (up to the reference),
            // My_B(b) = -My_A(-b), Mx_B(b) = Mx_A(-b), Mz_B(b) = -Mz_A(-b)
            let ka_m = a.kinematics(-beta);
            assert!(
                ((kb.x - b.kinematics(C24_BETA.0).x) - (ka_m.x - a.kinematics(-C24_BETA.0).x))
                    .abs()
                    < 1e-12
            );
            let (ma, mb) = (a.moments(-beta, f), b.moments(beta, f));
            assert!((mb[0] - ma[0]).abs() < 1e-9 * ma[0].abs().max(1.0));
            assert!((mb[1] + ma[1]).abs() < 1e-9 * ma[1].abs().max(1.0));
            assert!((mb[2] + ma[2]).abs() < 1e-9 * ma[2].abs().max(1.0));
            // Mx of both pistons has the same sign (both push the same side of the
            // yoke into its bearing)
            assert!(a.moments(beta, f)[0] > 0.0 && b.moments(beta, f)[0] > 0.0);
        }
        // x = xmin at beta_ref, x >= 0 over the sample range (most retracted at beta_ref)
        assert!(a.kinematics(C24_BETA.1).x.abs() < 1e-15);
        assert!(b.kinematics(C24_BETA.0).x.abs() < 1e-15);
        for beta in sweep(C24_BETA.0, C24_BETA.1, 80) {
            assert!(a.kinematics(beta).x >= -1e-12 && b.kinematics(beta).x >= -1e-12);
        }
        let stroke = a.kinematics(C24_BETA.0).x;
        let tmax = sweep(BMIN, BMAX, 90)
            .map(|beta| a.tilt(beta))
            .fold(0.0f64, f64::max);
        println!(
            "C24-195 sample: stroke {:.1} mm over {:.0}..{:.0} deg, R1(A, 40 deg) = {:.2} mm, max head tilt {:.2} deg over +-45 deg, lever at 0 deg {:.2} mm",
            stroke * 1e3,
            C24_BETA.0 / DEG,
            C24_BETA.1 / DEG,
            a.r1(C24_BETA.1) * 1e3,
            tmax / DEG,
            a.kinematics(0.0).dx * 1e3
        );
        super::super::check_range(&a, BMIN, BMAX, "A").unwrap();
        super::super::check_range(&b, BMIN, BMAX, "B").unwrap();
    }

    #[test]
    fn tilt_versus_thesis_simplification() {
        let f = 10_000.0;
        for (lo, hi, label) in [
            (BMIN, BMAX, "support +-45 deg"),
            (C24_BETA.0, C24_BETA.1, "sample -40..40 deg"),
            (-15.0 * DEG, 40.0 * DEG, "-15..40 deg"),
        ] {
            let m = sample(Side::A);
            let ind = Indep::of(&m);
            let (mut dmax, mut rel_at, mut at) = (0.0f64, 0.0, 0.0);
            for b in sweep(lo, hi, 200) {
                let exact = m.moments(b, f);
                let simp = m.moments_simplified(b, f);
                // the simplified My is constant: F times the chamber axis distance from C
                let s0 = m.moments_simplified(0.0, f)[1];
                assert!((simp[1] - s0).abs() < 1e-9 * s0.abs());
                // the difference is the moment of the tilt force F tan(tilt) across
                // the chamber axis at the head (independent)
                let (_, e, p, _) = ind.solve(b);
                let u = (p - ind.j).normalize();
                let frod = u * (f / u.dot(&(-e)));
                let f2 = frod - (-e) * f;
                assert!(f2.dot(&e).abs() < 1e-9 * f);
                let m2 = p.cross(&f2);
                assert!((exact[1] - simp[1] - m2.y).abs() < 1e-6 * exact[1].abs());
                let d = (exact[1] - simp[1]).abs();
                if d > dmax {
                    dmax = d;
                    rel_at = d / exact[1].abs();
                    at = b;
                }
            }
            println!(
                "C24 A, F = {f} N, {label}: max |My_exact - My_thesis| = {dmax:.1} N.m ({:.1} % of My) at {:.1} deg; thesis My = {:.1} N.m",
                rel_at * 100.0,
                at / DEG,
                m.moments_simplified(0.0, f)[1]
            );
            assert!(
                dmax > 0.01 * m.moments_simplified(0.0, f)[1].abs(),
                "the tilt is not negligible here"
            );
        }
    }

    #[test]
    fn validation_names_the_parameter() {
        let p = C24_195;
        let err = |l1: f64, a: f64, l3: f64, parts: &[&str]| {
            let g = [l1, l3, p[2], p[3], p[4], p[5], a, p[7]];
            error_naming(new(Side::A, g, 0.0, 0.0), parts)
        };
        err(-0.01, p[6], p[1], &["setting_piston_A.l1"]);
        err(0.009, p[6], p[1], &["setting_piston_A.l1", "reach"]);
        err(p[0], 0.05, p[1], &["setting_piston_A.a", "closed end"]);
        err(p[0], 0.0, p[7], &["undefined"]);
        let mut nan_l3 = p;
        nan_l3[1] = f64::NAN;
        error_naming(new(Side::B, nan_l3, 0.0, 0.0), &["setting_piston_B.l3"]);
        // out of range: the module reports invalid, check_range names the angle
        let m = sample(Side::A);
        assert!(!m.kinematics(130.0 * DEG).valid);
        error_naming(
            super::super::check_range(&m, 0.0, 130.0 * DEG, "setting piston A"),
            &["ball_joint"],
        );
    }

    #[test]
    fn drawing_and_equations() {
        let m = sample(Side::A);
        let svg = test_kit::drawing(&m, C24_BETA.0, C24_BETA.1, "C24 A");
        assert!(svg.contains("piston head"));
        let pts = m.points(0.3);
        let p = m.head(0.3);
        assert_eq!(pts[2].1, [p[0], p[2]]);
        assert!(m.equations_html().contains("My = F dx/d&beta;"));
        assert_eq!(m.kind(), "ball_joint");
    }
}
