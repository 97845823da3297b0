//! Inline (swash-plate) pumping group with harmonic kinematics.
//!
//! The slipper plane turns about the swivel axis, which lies `a` from the
//! slipper plane along the shaft and `e` off the shaft axis (both zero: the
//! ideal axis in the slipper plane crossing the shaft axis). For a piston on
//! pitch radius `R` at shaft angle `phi` (its radial coordinate `y = R cos phi`
//! in the plane of the swivel moment), the plane `cos b (s - a) + sin b (y - e) = -a`
//! gives `s = a (1 - sec b) - tan b (R cos phi - e)`.

use super::{per_piston_sums, PistonKinematics, PumpingGroup};

#[derive(Debug, Clone)]
pub struct InlineGroup {
    /// Number of pistons.
    pub z: usize,
    /// Pitch radius of the piston bores [m] (thesis: barrel radius Rb).
    pub r: f64,
    /// Piston area [m2].
    pub area: f64,
    /// Mass of one piston with slipper [kg] (thesis: mp).
    pub m: f64,
    /// Axial offset of the swivel axis from the slipper plane [m].
    pub a: f64,
    /// Radial offset of the swivel axis from the shaft axis [m].
    pub e: f64,
}

impl PumpingGroup for InlineGroup {
    fn kind(&self) -> &'static str {
        "inline"
    }
    fn pistons(&self) -> usize {
        self.z
    }
    fn piston_mass(&self) -> f64 {
        self.m
    }
    fn piston_area(&self) -> f64 {
        self.area
    }
    fn valve_plate_radius(&self) -> f64 {
        self.r
    }

    fn piston(&self, beta: f64, phi: f64) -> PistonKinematics {
        let (sb, cb) = beta.sin_cos();
        let sec = 1.0 / cb;
        let tan = sb * sec;
        let (sp, cp) = phi.sin_cos();
        let y = self.r * cp - self.e;
        PistonKinematics {
            s: self.a * (1.0 - sec) - tan * y,
            s_b: -self.a * sec * tan - sec * sec * y,
            s_bb: -self.a * (sec * tan * tan + sec * sec * sec) - 2.0 * sec * sec * tan * y,
            s_p: self.r * tan * sp,
            s_pp: self.r * tan * cp,
            s_bp: self.r * sec * sec * sp,
        }
    }

    fn displacement(&self, beta: f64) -> f64 {
        self.z as f64 * self.area * 2.0 * self.r * beta.tan()
    }

    /// Closed-form sums (exact for z >= 3, where sum cos^2 = z/2 and
    /// sum sin cos = sum cos = sum sin = 0); falls back to the per-piston sum
    /// otherwise. The tests compare both.
    fn inertia(&self, beta: f64, dbeta: f64, phi: f64, w: f64, dw: f64) -> (f64, f64) {
        self.inertia_sc(beta, beta.sin_cos(), dbeta, phi, w, dw)
    }

    fn inertia_sc(
        &self,
        beta: f64,
        (sb, cb): (f64, f64),
        dbeta: f64,
        phi: f64,
        w: f64,
        dw: f64,
    ) -> (f64, f64) {
        if self.z < 3 {
            return self.per_piston_inertia(beta, dbeta, phi, w, dw);
        }
        let z = self.z as f64;
        let sec = 1.0 / cb;
        let tan = sb * sec;
        let (a, e, r, m) = (self.a, self.e, self.r, self.m);
        // s_b = A0 - sec^2 R cos(phi), A0 = -a sec tan + e sec^2
        let a0 = -a * sec * tan + e * sec * sec;
        let b0 = -sec * sec * r;
        // s_bb = C0 - 2 sec^2 tan R cos(phi), C0 = -a (sec tan^2 + sec^3) + 2 sec^2 tan e
        let c0 = -a * (sec * tan * tan + sec * sec * sec) + 2.0 * sec * sec * tan * e;
        let d0 = -2.0 * sec * sec * tan * r;
        let j = m * (z * a0 * a0 + 0.5 * z * b0 * b0);
        // sum of acc * s_b over pistons, term by term (cos-cos sums only)
        let sum_bb = z * c0 * a0 + 0.5 * z * d0 * b0;
        let sum_pp = 0.5 * z * (r * tan) * b0; // s_pp = R tan cos
        let t = -m * (sum_bb * dbeta * dbeta + sum_pp * w * w);
        // s_bp and s_p are sin terms: sum sin*cos = 0 and sum sin = 0 for z >= 3
        let _ = (phi, dw);
        (j, t)
    }

    /// Closed-form sums for z >= 3 (per-piston sum otherwise): with
    /// `s_p = R tan(beta) sin(phi)` only the `s_bp` and `s_p` terms survive
    /// (`sum sin^2 = z/2`), and the cross inertia `sum s_b s_p` vanishes.
    fn shaft_inertia(&self, beta: f64, dbeta: f64, phi: f64, w: f64, dw: f64) -> (f64, f64) {
        if self.z < 3 {
            return self.per_piston_shaft_inertia(beta, dbeta, phi, w, dw);
        }
        let half_z = 0.5 * self.z as f64;
        let (sb, cb) = beta.sin_cos();
        let tan = sb / cb;
        let r2 = self.r * self.r;
        let t = self.m * half_z * r2 * tan * (2.0 * dbeta * w / (cb * cb) + tan * dw);
        (0.0, t)
    }

    fn pressure_torque(&self, beta: f64, force: f64, y: f64) -> f64 {
        let (sb, cb) = beta.sin_cos();
        let sec = 1.0 / cb;
        force * (sec * sec * (y - self.e) + self.a * sec * sb * sec)
    }

    fn parameters(&self) -> Vec<(&'static str, f64)> {
        vec![
            ("z", self.z as f64),
            ("Rb", self.r),
            ("area", self.area),
            ("a", self.a),
            ("e", self.e),
        ]
    }

    fn equations_html(&self) -> String {
        r#"<h3>Pumping group: inline, harmonic kinematics</h3>
<p>Piston i at shaft angle <code>&phi;i = &phi; + 2&pi;i/z</code> (from its bottom dead centre):
<code>s = a(1 - sec &beta;) - tan &beta; (R cos &phi;i - e)</code>, positive into the barrel;
<code>a</code>, <code>e</code>: swivel-axis offsets (zero: ideal axis). Displacement
<code>V = z A 2 R tan &beta;</code>.</p>
<p>Per piston (Lagrange), generalized force <code>Q = -m s&#776; &part;s/&part;&beta;</code> with
<code>s&#776; = s<sub>&beta;</sub> &beta;&#776; + s<sub>&beta;&beta;</sub> &beta;&#775;&sup2; + 2 s<sub>&beta;&phi;</sub> &beta;&#775; &omega; + s<sub>&phi;&phi;</sub> &omega;&sup2; + s<sub>&phi;</sub> &omega;&#775;</code>.
The <code>&beta;&#776;</code> part adds the reflected inertia <code>&Sigma; m s<sub>&beta;</sub>&sup2;</code> to the swivel;
the rest is the pumping-group torque. For <code>z &ge; 3</code> and the ideal axis the sum is
<code>(z/2) m R&sup2; &omega;&sup2; tan &beta; / cos&sup2; &beta;</code> at every shaft angle (no ripple), stroking up.</p>
<p>Pressure forces: a resultant <code>F</code> at <code>y</code> gives <code>T = F (sec&sup2;&beta; (y - e) + a sec &beta; tan &beta;)</code>,
which is <code>(R/cos&sup2;&beta;) &Sigma; Fi cos &phi;i</code> for the ideal axis.</p>"#
            .to_string()
    }
}

impl InlineGroup {
    /// The plain per-piston sum of [`PumpingGroup::inertia`] (reference for
    /// the closed form).
    pub fn per_piston_inertia(
        &self,
        beta: f64,
        dbeta: f64,
        phi: f64,
        w: f64,
        dw: f64,
    ) -> (f64, f64) {
        let s = per_piston_sums(self, beta, dbeta, phi, w, dw);
        (s.j, s.torque)
    }

    /// The plain per-piston sum of [`PumpingGroup::shaft_inertia`]
    /// (reference for the closed form).
    pub fn per_piston_shaft_inertia(
        &self,
        beta: f64,
        dbeta: f64,
        phi: f64,
        w: f64,
        dw: f64,
    ) -> (f64, f64) {
        let s = per_piston_sums(self, beta, dbeta, phi, w, dw);
        (s.j_shaft, s.torque_shaft)
    }
}
