//! Bent-axis pumping group (C24, V14, V12): rigid pistons with a ball in the
//! drive flange and a spherical head (with its ring) in a bore of the
//! cylinder barrel, which swivels with the yoke.
//!
//! # Frame and geometry
//!
//! Right-handed housing frame, origin at the swivel axis C, which crosses the
//! shaft axis in the plane of the flange ball centres: `x` along the shaft
//! axis towards the barrel, `y` along the swivel axis, `z` up (the project's
//! 2D mechanism frame is `x`-`z`). The barrel turns with the yoke by
//! `Ry(beta)` (see [`crate::model::mechanism::ball_joint`]): barrel axis
//! `d = (cos b, 0, -sin b)`, its "up" `n = (sin b, 0, cos b)`.
//!
//! - Ball centre (thesis: piston base, ball socket) of a piston at shaft angle
//!   `phi` on the flange pitch circle `Rf` (thesis: R):
//!   `B = Rf (0, sin phi, cos phi)`; it does not depend on `beta`.
//! - The barrel turns with the shaft (constant-velocity drive, barrel angle =
//!   shaft angle): the piston's bore is the line `u d + Rb (sin phi y + cos phi n)`
//!   on the barrel pitch circle `Rb` (thesis: Radius1, "ellipse radius at
//!   beta = 0").
//! - Head centre `H` on that line at the piston length `lp` (ball centre to
//!   head centre) from `B`: `|H - B| = lp` gives the head's axial position in
//!   the barrel, positive into the barrel,
//!   `s = -Rf sin(b) cos(phi) + sqrt(lp^2 - delta^2)`,
//!   `delta^2 = (Rb - Rf)^2 sin^2(phi) + (Rb - Rf cos b)^2 cos^2(phi)`.
//!   Seen from the barrel the ball runs on an ellipse with semi-axes `Rf`
//!   (along `y`) and `Rf cos b` (along `n`) while the head runs on the circle
//!   `Rb`: `delta` is their offset, the piston tilts by `asin(delta / lp)` in
//!   its bore (thesis 4.4.1, "elliptical movement"). `phi` is measured from
//!   the bottom dead centre for `beta > 0` (least inserted piston); beyond
//!   centre the same `phi = 0` is the top dead centre.
//! - Centre of gravity on the piston axis at `cgheight` from the ball centre:
//!   `r = B + (cgheight / lp) (H - B)`; a point mass `mp` there.
//!
//! The stroke is `s(pi) - s(0) = 2 Rf sin(beta)` exactly (the two `delta`
//! are equal), so the displacement is `V = z A 2 Rf sin(beta)`, negative
//! beyond centre.
//!
//! # Inertia (Lagrange, exact)
//!
//! The generalized force on the swivel of one piston is `Q = -mp r'' . r_b`
//! with `r'' = r_b b'' + r_bb b'^2 + 2 r_bp b' w + r_pp w^2 + r_p w'`
//! (vector partials of the exact position). The `b''` part is the reflected
//! inertia `mp |r_b|^2`, the rest the pumping-group torque; summed over the
//! pistons at the current shaft angle. The ball's mass does not load the
//! swivel (its path does not depend on `beta`); only the part of the motion
//! the head imposes does. The head also turns with the yoke about C, which
//! the axial coordinate alone misses (the trait's default `inertia` would
//! give a reflected inertia about 4 times too small for the C24 sample).
//! The piston's own rotational inertia is neglected.
//!
//! The sum is not ripple-free in general: the tilt `delta^2` varies over a
//! revolution unless `(Rb - Rf)^2 = (Rb - Rf cos b)^2`, i.e. at the angle
//! where `Rb = Rf (1 + cos b)/2`, and adds harmonics of the shaft angle; the
//! ripple falls fast with `z` (C24 sample at 25 deg: peak-peak 2 % of the
//! mean for z = 3, 1e-4 for z = 4, 4e-11 for z = 9; zero at 40 deg). With
//! `k = cgheight/lp`, `z >= 4`, steady swivel and shaft speed, the sum is
//! [`BentAxisGroup::inertia_torque_closed_form`]
//! `T = (z/2) mp k w^2 Rf sin(b) ((2 - k) Rf cos(b) - (1 - k) Rb)`,
//! exact where the tilt is constant, otherwise an approximation that omits
//! the tilt variation (tests: within 1e-3 of the mean for the samples). It
//! strokes up (the sign of `b`) for `(2 - k) Rf cos b > (1 - k) Rb`.
//!
//! # Pressure forces
//!
//! By virtual work a chamber force `F` (pressure times area, pushing the
//! piston out of the barrel) gives `Q = -F ds/dbeta` at fixed `phi`,
//! `ds/dbeta = -Rf cos(b) cos(phi) - (Rb - Rf cos b) Rf sin(b) cos^2(phi) / sqrt(lp^2 - delta^2)`.
//! Derivation from `s` above: the first term is `d(-Rf sin b cos phi)/db`;
//! for the second, `d(delta^2)/db = 2 cos^2(phi) (Rb - Rf cos b) Rf sin b`
//! (only the `n` semi-axis `Rf cos b` moves), and
//! `d sqrt(lp^2 - delta^2)/db = -(d(delta^2)/db) / (2 sqrt(lp^2 - delta^2))`,
//! hence the minus sign (an earlier version of this text had a plus; the
//! code, [`BentAxisGroup::state`]'s `s_b`, always had the minus, and its
//! virtual-work and finite-difference tests check it). The torque
//! `-F ds/dbeta` thus has a linear term `F Rf cos b cos phi` and a tilt term
//! `+F (Rb - Rf cos b) Rf sin b cos^2 phi / sqrt(lp^2 - delta^2)`.
//! It depends on `cos(phi) = y / Rb` only, `y` being the bore's coordinate
//! along `n` (in the plane of the swivel moment, the valve plate's `y`).
//! [`PumpingGroup::pressure_torque`] takes a resultant `(F, y)` (a valve-plate
//! table): the first term is linear in `cos(phi)` and exact for any
//! resultant; the tilt term needs `sum F_i cos^2(phi_i)`, which a resultant
//! does not carry. It is estimated as `F c2` with `c2 = max(1/2, (y/Rb)^2)`:
//! `1/2` is the mean of `cos^2` over a pressurised half ring (any timing), and
//! `(y/Rb)^2` is the least value for positive forces with that resultant
//! (Jensen), so a single piston at `|y| >= Rb/sqrt(2)` is exact. Error bound:
//! for positive piston forces both the true `sum F_i cos^2 phi_i` and the
//! estimate lie in `[0, F]`, and `sqrt(lp^2 - delta^2)` is at least its value
//! at the largest offset, so the estimate's error is below the tilt term's
//! largest value `|F (Rb - Rf cos b) Rf sin b| / sqrt(lp^2 - delta_max^2)`
//! (C24 sample: the bound is about 1.4 % of `F Rf` at 10 deg and 6 % at
//! 40 deg; the kidney tests check it against a per-piston sum). This tilt
//! term gives a mean pressure moment even for ideal symmetric timing, where
//! the linear term averages to zero (C24 sample at 40 deg: about 3 % of
//! `F Rf`). Use [`BentAxisGroup::piston_pressure_torque`] per piston when the
//! chamber pressures are known.

use super::{PistonKinematics, PumpingGroup};
use crate::model::mechanism::require_finite;

type V3 = [f64; 3];

#[inline]
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline]
fn lin2(ka: f64, a: V3, kb: f64, b: V3) -> V3 {
    [
        ka * a[0] + kb * b[0],
        ka * a[1] + kb * b[1],
        ka * a[2] + kb * b[2],
    ]
}
#[inline]
fn scale(k: f64, a: V3) -> V3 {
    [k * a[0], k * a[1], k * a[2]]
}

/// Largest accepted piston tilt in its bore over the swivel range [rad].
const MAX_TILT: f64 = std::f64::consts::PI / 6.0;

/// Bent-axis pumping group.
#[derive(Debug, Clone)]
pub struct BentAxisGroup {
    /// Number of pistons (thesis: nt).
    pub z: usize,
    /// Pitch radius of the ball centres in the drive flange [m] (thesis: R).
    pub rf: f64,
    /// Pitch radius of the bores in the barrel [m] (thesis: Radius1).
    pub rb: f64,
    /// Piston area [m2].
    pub area: f64,
    /// Mass of one piston [kg] (thesis: mp).
    pub mp: f64,
    /// Piston length, ball centre to head centre [m] (thesis: lp).
    pub lp: f64,
    /// Centre of gravity from the ball centre along the piston axis [m]
    /// (thesis: cgheight).
    pub cgheight: f64,
}

/// Exact per-piston geometry: head axial position and its partials, and the
/// centre of gravity with its vector partials (housing frame).
#[derive(Debug, Clone, Copy)]
pub struct PistonState {
    pub kin: PistonKinematics,
    /// Ball centre [m].
    pub ball: V3,
    /// Head centre [m].
    pub head: V3,
    /// Centre of gravity [m].
    pub r: V3,
    pub r_b: V3,
    pub r_bb: V3,
    pub r_p: V3,
    pub r_pp: V3,
    pub r_bp: V3,
    /// Offset of the ball from the bore axis, seen along the barrel axis [m].
    pub delta: f64,
}

impl BentAxisGroup {
    /// Builds the group and checks the geometry up to `|beta| <= beta_abs_max`
    /// (the piston must reach its bore with a tilt below 30 deg). `prefix`
    /// (with its trailing dot, e.g. `"pumping_group."`) names the parameters
    /// in error messages.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        prefix: &str,
        z: usize,
        rf: f64,
        rb: f64,
        d_piston: f64,
        mp: f64,
        lp: f64,
        cgheight: f64,
        beta_abs_max: f64,
    ) -> Result<BentAxisGroup, String> {
        let pre = prefix;
        require_finite(
            pre,
            &[
                ("Rf", rf),
                ("Rb", rb),
                ("d_piston", d_piston),
                ("mp", mp),
                ("lp", lp),
                ("cgheight", cgheight),
            ],
        )?;
        if z == 0 {
            return Err(format!("{pre}z = 0: at least one piston"));
        }
        for (n, v) in [("Rf", rf), ("Rb", rb), ("d_piston", d_piston), ("lp", lp)] {
            if v <= 0.0 {
                return Err(format!("{pre}{n} = {:.3} mm must be positive", v * 1e3));
            }
        }
        if mp < 0.0 {
            return Err(format!("{pre}mp = {mp} kg must not be negative"));
        }
        if !(0.0..=2.0 * lp).contains(&cgheight) {
            return Err(format!(
                "{pre}cgheight = {:.2} mm: the centre of gravity must lie on the piston between its ball centre and twice its length lp = {:.2} mm",
                cgheight * 1e3,
                lp * 1e3
            ));
        }
        if !(beta_abs_max.is_finite() && beta_abs_max > 0.0 && beta_abs_max < 1.2) {
            return Err(format!(
                "swivel range: |beta| up to {:.2} deg is outside what the bent-axis group accepts (0 .. 68 deg)",
                beta_abs_max.to_degrees()
            ));
        }
        let g = BentAxisGroup {
            z,
            rf,
            rb,
            area: std::f64::consts::PI * d_piston * d_piston / 4.0,
            mp,
            lp,
            cgheight,
        };
        let dmax = g.max_offset(beta_abs_max);
        if dmax >= lp * MAX_TILT.sin() {
            return Err(format!(
                "{pre}Rb / {pre}Rf / {pre}lp: the piston would tilt {:.1} deg in its bore at |beta| = {:.1} deg (limit 30 deg): the ball runs {:.2} mm off the bore axis with lp = {:.2} mm; bring Rb closer to Rf (1 + cos beta)/2 = {:.2} mm or lengthen lp",
                (dmax / lp).min(1.0).asin().to_degrees(),
                beta_abs_max.to_degrees(),
                dmax * 1e3,
                lp * 1e3,
                rf * (1.0 + beta_abs_max.cos()) * 0.5e3
            ));
        }
        Ok(g)
    }

    /// Largest offset `delta` of the ball from its bore axis for
    /// `|beta| <= beta_abs` [m] (over all shaft angles).
    pub fn max_offset(&self, beta_abs: f64) -> f64 {
        let a1 = (self.rb - self.rf).abs();
        let a2 = (self.rb - self.rf * beta_abs.cos()).abs();
        a1.max(a2)
    }

    /// Tilt of the piston in its bore at `beta`, `phi` [rad].
    pub fn tilt(&self, beta: f64, phi: f64) -> f64 {
        (self.state(beta, phi).delta / self.lp).min(1.0).asin()
    }

    /// Exact geometry of one piston at swivel angle `beta`, shaft angle `phi`.
    pub fn state(&self, beta: f64, phi: f64) -> PistonState {
        let (sb, cb) = beta.sin_cos();
        let (sp, cp) = phi.sin_cos();
        let (rf, rb, lp) = (self.rf, self.rb, self.lp);
        // offset of the ball from the bore axis, squared, and its partials
        let a1 = rb - rf;
        let a2 = rb - rf * cb;
        let a2b = rf * sb;
        let a2bb = rf * cb;
        let dd = sp * sp * a1 * a1 + cp * cp * a2 * a2;
        let d_b = 2.0 * cp * cp * a2 * a2b;
        let d_bb = 2.0 * cp * cp * (a2b * a2b + a2 * a2bb);
        let k12 = a1 * a1 - a2 * a2;
        let d_p = 2.0 * sp * cp * k12;
        let d_pp = 2.0 * (cp * cp - sp * sp) * k12;
        let d_bp = -4.0 * cp * sp * a2 * a2b;
        let w = (lp * lp - dd).max(0.0).sqrt();
        let w3 = w * w * w;
        let w_b = -d_b / (2.0 * w);
        let w_p = -d_p / (2.0 * w);
        let w_bb = -d_bb / (2.0 * w) - d_b * d_b / (4.0 * w3);
        let w_pp = -d_pp / (2.0 * w) - d_p * d_p / (4.0 * w3);
        let w_bp = -d_bp / (2.0 * w) - d_b * d_p / (4.0 * w3);
        let kin = PistonKinematics {
            s: -rf * sb * cp + w,
            s_b: -rf * cb * cp + w_b,
            s_bb: rf * sb * cp + w_bb,
            s_p: rf * sb * sp + w_p,
            s_pp: rf * sb * cp + w_pp,
            s_bp: rf * cb * sp + w_bp,
        };
        let s = kin.s;
        // barrel frame vectors
        let d = [cb, 0.0, -sb];
        let n = [sb, 0.0, cb];
        let y = [0.0, 1.0, 0.0];
        let rhat = lin2(sp, y, cp, n);
        let rhat_p = lin2(cp, y, -sp, n);
        let head = lin2(s, d, rb, rhat);
        let h_b = lin2(kin.s_b + rb * cp, d, -s, n);
        let h_bb = lin2(kin.s_bb - s, d, -(2.0 * kin.s_b + rb * cp), n);
        let h_p = lin2(kin.s_p, d, rb, rhat_p);
        let h_pp = lin2(kin.s_pp, d, -rb, rhat);
        let h_bp = lin2(kin.s_bp - rb * sp, d, -kin.s_p, n);
        let ball = [0.0, rf * sp, rf * cp];
        let ball_p = [0.0, rf * cp, -rf * sp];
        let k = self.cgheight / lp;
        let r = lin2(1.0 - k, ball, k, head);
        PistonState {
            kin,
            ball,
            head,
            r,
            r_b: scale(k, h_b),
            r_bb: scale(k, h_bb),
            r_p: lin2(1.0 - k, ball_p, k, h_p),
            r_pp: lin2(-(1.0 - k), ball, k, h_pp),
            r_bp: scale(k, h_bp),
            delta: dd.max(0.0).sqrt(),
        }
    }

    /// Reflected inertia [kg.m2] and torque [N.m] of one piston at shaft angle
    /// `phi` (see [`PumpingGroup::inertia`]).
    pub fn piston_inertia(&self, beta: f64, dbeta: f64, phi: f64, w: f64, dw: f64) -> (f64, f64) {
        let st = self.state(beta, phi);
        let acc = self.acceleration(&st, dbeta, w, dw);
        (self.mp * dot(st.r_b, st.r_b), -self.mp * dot(acc, st.r_b))
    }

    /// A piston's acceleration without the swivel-acceleration part [m/s2]:
    /// `r_bb beta'^2 + 2 r_bp beta' w + r_pp w^2 + r_p w'`.
    fn acceleration(&self, st: &PistonState, dbeta: f64, w: f64, dw: f64) -> V3 {
        [0, 1, 2].map(|i| {
            st.r_bb[i] * dbeta * dbeta
                + 2.0 * st.r_bp[i] * dbeta * w
                + st.r_pp[i] * w * w
                + st.r_p[i] * dw
        })
    }

    /// Closed form of the summed inertia torque [N.m] for `z >= 4`, steady
    /// swivel angle and shaft speed `w`:
    /// `(z/2) mp k w^2 Rf sin(b) ((2 - k) Rf cos(b) - (1 - k) Rb)`,
    /// `k = cgheight/lp`. Exact at the angle where the piston tilt is constant
    /// over a revolution (`Rb = Rf (1 + cos b)/2`); elsewhere it omits the
    /// tilt variation (and its small ripple). Derivation: with constant tilt,
    /// `d2s/dphi2 = Rf sin b cos phi`, and `r_pp . r_b` sums over the pistons
    /// (`sum cos = sum cos^3 = 0`, `sum cos^2 = z/2` for `z >= 4`) to
    /// `(z/2) k Rf sin b ((1 - k) Rb - (2 - k) Rf cos b)`.
    pub fn inertia_torque_closed_form(&self, beta: f64, w: f64) -> f64 {
        let k = self.cgheight / self.lp;
        let (sb, cb) = beta.sin_cos();
        0.5 * self.z as f64
            * self.mp
            * k
            * w
            * w
            * self.rf
            * sb
            * ((2.0 - k) * self.rf * cb - (1.0 - k) * self.rb)
    }

    /// Named points [m] for a side-view drawing at `beta` (the `(x, z)`
    /// projection, the project's 2D frame): the barrel axis from C, and the
    /// top and bottom pistons of the mechanism plane (ball, head); the drawing
    /// polyline runs ball -> head along each piston.
    pub fn points(&self, beta: f64) -> Vec<(&'static str, [f64; 2])> {
        let xz = |p: V3| [p[0], p[2]];
        let (top, bottom) = (
            self.state(beta, 0.0),
            self.state(beta, std::f64::consts::PI),
        );
        let s_end = top.kin.s.max(bottom.kin.s) + 0.5 * self.lp;
        let (sb, cb) = beta.sin_cos();
        vec![
            ("flange ball (phi = 0)", xz(top.ball)),
            ("piston head (phi = 0)", xz(top.head)),
            ("barrel axis", [s_end * cb, -s_end * sb]),
            ("piston head (phi = pi)", xz(bottom.head)),
            ("flange ball (phi = pi)", xz(bottom.ball)),
        ]
    }

    /// Exact swivel torque [N.m] of a chamber force `force` [N] (pushing the
    /// piston out of the barrel) on the piston at shaft angle `phi`.
    pub fn piston_pressure_torque(&self, beta: f64, phi: f64, force: f64) -> f64 {
        -force * self.state(beta, phi).kin.s_b
    }
}

impl PumpingGroup for BentAxisGroup {
    fn kind(&self) -> &'static str {
        "bent_axis"
    }
    fn pistons(&self) -> usize {
        self.z
    }
    fn piston_mass(&self) -> f64 {
        self.mp
    }
    fn piston_area(&self) -> f64 {
        self.area
    }
    fn valve_plate_radius(&self) -> f64 {
        self.rb
    }

    fn piston(&self, beta: f64, phi: f64) -> PistonKinematics {
        self.state(beta, phi).kin
    }

    fn displacement(&self, beta: f64) -> f64 {
        self.z as f64 * self.area * 2.0 * self.rf * beta.sin()
    }

    /// Exact vector sum over the pistons (the trait's default uses the axial
    /// coordinate only, which misses the motion across the barrel axis).
    fn inertia(&self, beta: f64, dbeta: f64, phi: f64, w: f64, dw: f64) -> (f64, f64) {
        let (mut j, mut t) = (0.0, 0.0);
        for i in 0..self.z {
            let p = phi + std::f64::consts::TAU * i as f64 / self.z as f64;
            let (ji, ti) = self.piston_inertia(beta, dbeta, p, w, dw);
            j += ji;
            t += ti;
        }
        (j, t)
    }

    /// Vector form of [`PumpingGroup::shaft_inertia`]: `sum mp r_b . r_p`
    /// and `sum mp (r'' - r_b beta'') . r_p`.
    fn shaft_inertia(&self, beta: f64, dbeta: f64, phi: f64, w: f64, dw: f64) -> (f64, f64) {
        let (mut j, mut t) = (0.0, 0.0);
        for i in 0..self.z {
            let st = self.state(beta, phi + std::f64::consts::TAU * i as f64 / self.z as f64);
            let acc = self.acceleration(&st, dbeta, w, dw);
            j += self.mp * dot(st.r_b, st.r_p);
            t += self.mp * dot(acc, st.r_p);
        }
        (j, t)
    }

    /// Vector form of [`PumpingGroup::kinetic_energy`]: `1/2 mp |r'|^2`.
    fn kinetic_energy(&self, beta: f64, dbeta: f64, phi: f64, w: f64) -> f64 {
        (0..self.z)
            .map(|i| {
                let st = self.state(beta, phi + std::f64::consts::TAU * i as f64 / self.z as f64);
                let v = [0, 1, 2].map(|k| st.r_b[k] * dbeta + st.r_p[k] * w);
                0.5 * self.mp * dot(v, v)
            })
            .sum()
    }

    /// Resultant `(force, y)`: the linear term exactly, the tilt term with
    /// `sum F_i cos^2 phi_i ~ force max(1/2, (y/Rb)^2)` (module docs).
    fn pressure_torque(&self, beta: f64, force: f64, y: f64) -> f64 {
        let (sb, cb) = beta.sin_cos();
        let c = y / self.rb;
        let linear = force * self.rf * cb * c;
        let c2 = (c * c).clamp(0.5, 1.0);
        let a1 = self.rb - self.rf;
        let a2 = self.rb - self.rf * cb;
        let dd = (1.0 - c2) * a1 * a1 + c2 * a2 * a2;
        let w = (self.lp * self.lp - dd).max(0.0).sqrt();
        let tilt = force * c2 * a2 * self.rf * sb / w;
        linear + tilt
    }

    fn parameters(&self) -> Vec<(&'static str, f64)> {
        vec![
            ("z", self.z as f64),
            ("Rf", self.rf),
            ("Rb", self.rb),
            ("area", self.area),
            ("lp", self.lp),
        ]
    }

    fn equations_html(&self) -> String {
        r#"<h3>Pumping group: bent axis, exact piston kinematics</h3>
<p>Frame: origin at the swivel axis C (in the plane of the flange ball centres, on the shaft
axis), <code>x</code> along the shaft, <code>y</code> along the swivel axis, <code>z</code> up; barrel axis
<code>d = (cos &beta;, 0, -sin &beta;)</code>, <code>n = (sin &beta;, 0, cos &beta;)</code>. Piston at shaft angle
<code>&phi;</code>: ball centre in the flange <code>B = Rf (0, sin &phi;, cos &phi;)</code>; the barrel turns with
the shaft, the bore is the line <code>u d + Rb (sin &phi; y + cos &phi; n)</code>; the head centre lies on it
at <code>|H - B| = lp</code>:</p>
<p><code>s = -Rf sin &beta; cos &phi; + sqrt(lp&sup2; - &delta;&sup2;)</code>,
<code>&delta;&sup2; = (Rb - Rf)&sup2; sin&sup2;&phi; + (Rb - Rf cos &beta;)&sup2; cos&sup2;&phi;</code>.
Seen along the barrel axis the ball runs on an ellipse (semi-axes <code>Rf</code>, <code>Rf cos &beta;</code>), the
head on the circle <code>Rb</code>; the piston tilts by <code>asin(&delta;/lp)</code>. The stroke is exactly
<code>2 Rf sin &beta;</code>: <code>V = z A 2 Rf sin &beta;</code> (negative beyond centre).</p>
<p>Centre of gravity <code>r = B + (cgheight/lp)(H - B)</code>. Lagrange, per piston:
<code>Q = -mp r&#776; &middot; &part;r/&part;&beta;</code>, <code>r&#776; = r<sub>&beta;</sub> &beta;&#776; + r<sub>&beta;&beta;</sub> &beta;&#775;&sup2; + 2 r<sub>&beta;&phi;</sub> &beta;&#775; &omega; + r<sub>&phi;&phi;</sub> &omega;&sup2; + r<sub>&phi;</sub> &omega;&#775;</code>
(vectors): reflected inertia <code>&Sigma; mp |r<sub>&beta;</sub>|&sup2;</code>, the rest is the pumping-group torque,
summed over the pistons at the current shaft angle. It is not ripple-free.</p>
<p>Pressure: a chamber force <code>F</code> gives <code>T = -F &part;s/&part;&beta;</code>,
<code>&part;s/&part;&beta; = -Rf cos &beta; cos &phi; - (Rb - Rf cos &beta;) Rf sin &beta; cos&sup2;&phi; / sqrt(lp&sup2; - &delta;&sup2;)</code>
(the second term from <code>&part;&delta;&sup2;/&part;&beta; = 2 cos&sup2;&phi; (Rb - Rf cos &beta;) Rf sin &beta;</code>), a function of <code>y = Rb cos &phi;</code>.
A table resultant <code>(F, y)</code> gives the linear term <code>F Rf cos &beta; y/Rb</code> exactly; the tilt term needs
<code>&Sigma; F<sub>i</sub> cos&sup2;&phi;<sub>i</sub></code>, estimated as <code>F max(1/2, (y/Rb)&sup2;)</code>, with an error below the tilt term's
largest value <code>|F (Rb - Rf cos &beta;) Rf sin &beta;| / sqrt(lp&sup2; - &delta;<sub>max</sub>&sup2;)</code>.
Kidney A (the table read half a turn on, <code>y</code> mirrored): the linear term changes sign, the tilt term (even in <code>y</code>) does not.</p>"#
            .to_string()
    }
}

#[cfg(test)]
mod tests;
