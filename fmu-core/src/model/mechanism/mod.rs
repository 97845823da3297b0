//! Connection mechanisms: turn a force source's linear force into a torque on
//! the swivel inertia, and the swivel angle back into the source's
//! displacement and velocity.
//!
//! Every mechanism gives the kinematics of one source coordinate `x(beta)`,
//! measured along the line of action of the source force, positive in the
//! direction the force pushes. By virtual work the torque of a force `F` on the
//! swivel is `T = F dx/dbeta`, whatever closed form a module uses; the tests
//! keep that identity for every module.
//!
//! Frame for all mechanisms (drawn in each FMU's documentation): origin at the
//! swivel axis C, `x` along the shaft axis pointing from the swash plate
//! towards the cylinder barrel side where the setting piston sits, `y` up in
//! the plane of the mechanism. A positive swivel angle strokes the machine up
//! (more displacement) and turns swash-plate points by `-beta` (clockwise in
//! the drawing): `P(beta) = (x0 cos b + y0 sin b, -x0 sin b + y0 cos b)`.

pub mod ball_joint;
pub mod chain_link;
pub mod direct_piston;
pub mod double_spring;
pub mod geometry;
pub mod inclined_spring;
pub mod p2_chain;
pub mod pin_slider;
pub mod spring_pin;
/// The verification kit the mechanism tests share.
#[cfg(test)]
pub(crate) mod test_kit;

/// Kinematics of a source coordinate at one swivel angle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kinematics {
    /// Source coordinate [m].
    pub x: f64,
    /// dx/dbeta [m/rad]: the geometric lever arm.
    pub dx: f64,
    /// d2x/dbeta2 [m/rad^2].
    pub ddx: f64,
    /// False where the mechanism cannot be assembled at this angle (a link
    /// too short to reach); the values are then those of the nearest
    /// assemblable configuration.
    pub valid: bool,
}

impl Kinematics {
    /// Kinematics from `x` [m], `dx/dbeta` [m/rad], `d2x/dbeta2` [m/rad^2] and
    /// whether the mechanism assembles at this angle.
    pub fn new(x: f64, dx: f64, ddx: f64, valid: bool) -> Kinematics {
        Kinematics { x, dx, ddx, valid }
    }
}

/// A connection mechanism module.
pub trait Mechanism: Send + Sync + std::fmt::Debug {
    /// Module name as used in description files.
    fn kind(&self) -> &'static str;
    /// Kinematics at swivel angle `beta` [rad].
    fn kinematics(&self, beta: f64) -> Kinematics;
    /// [`Mechanism::kinematics`] with `sc = beta.sin_cos()` given: bitwise
    /// the same values (a module overriding it checks that in its tests).
    /// Why: the machine's forces evaluate every mechanism and the pumping
    /// group at one angle per right-hand side, and the library's `sincos`,
    /// once for each of them, was 12 % of a table-mode doStep (callgrind).
    /// Default: `kinematics(beta)`.
    fn kinematics_sc(&self, beta: f64, _sc: (f64, f64)) -> Kinematics {
        self.kinematics(beta)
    }
    /// Named points [m] at `beta`, for drawings.
    fn points(&self, beta: f64) -> Vec<(&'static str, [f64; 2])>;
    /// An HTML fragment with the mechanism's equations.
    fn equations_html(&self) -> String;
    /// Moments about the x and z axes [N.m] of a source force `force` [N] at
    /// `beta`, for mechanisms in 3D whose force also loads the swivel bearing
    /// (C24: Mx pushes the yoke into its bearing). None for planar mechanisms.
    fn side_moments(&self, _beta: f64, _force: f64) -> Option<(f64, f64)> {
        None
    }
}

/// Checks module inputs for NaN and infinities: the error names the first
/// parameter (`prefix` with its trailing dot, then the name) whose value is
/// not finite.
pub fn require_finite(prefix: &str, values: &[(&str, f64)]) -> Result<(), String> {
    for (n, v) in values {
        if !v.is_finite() {
            return Err(format!("{prefix}{n} is not a finite number"));
        }
    }
    Ok(())
}

/// Check that a mechanism assembles over the whole swivel range; the error
/// names the module and the first angle where it does not.
pub fn check_range(
    m: &dyn Mechanism,
    beta_min: f64,
    beta_max: f64,
    what: &str,
) -> Result<(), String> {
    let n = 400;
    for i in 0..=n {
        let b = beta_min + (beta_max - beta_min) * i as f64 / n as f64;
        let k = m.kinematics(b);
        if !k.valid || !k.x.is_finite() || !k.dx.is_finite() {
            return Err(format!(
                "{what} ({}) cannot be assembled at swivel angle {:.3} deg: the link cannot reach its slider line; check the mechanism lengths",
                m.kind(),
                b.to_degrees()
            ));
        }
    }
    Ok(())
}

/// An SVG drawing of a mechanism at the two end angles (thin: min, bold: max).
pub fn svg(m: &dyn Mechanism, beta_min: f64, beta_max: f64, title: &str) -> String {
    let pmin = m.points(beta_min);
    let pmax = m.points(beta_max);
    let all: Vec<[f64; 2]> = pmin
        .iter()
        .chain(pmax.iter())
        .map(|p| p.1)
        .chain(std::iter::once([0.0, 0.0]))
        .collect();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in &all {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    let pad = 0.15 * (x1 - x0).max(y1 - y0).max(1e-3);
    let (x0, x1, y0, y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    let w = 420.0;
    let s = w / (x1 - x0);
    let h = (y1 - y0) * s;
    let tx = |p: [f64; 2]| ((p[0] - x0) * s, (y1 - p[1]) * s);
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\" font-family=\"sans-serif\" font-size=\"11\"><title>{title}</title>"
    );
    let (cx, cy) = tx([0.0, 0.0]);
    out += &format!("<circle cx=\"{cx:.1}\" cy=\"{cy:.1}\" r=\"4\" fill=\"black\"/><text x=\"{:.1}\" y=\"{:.1}\">C</text>", cx + 6.0, cy + 12.0);
    for (pts, stroke, width) in [(&pmin, "#888", 1.0), (&pmax, "#c00", 2.0)] {
        for win in pts.windows(2) {
            let (a, b) = (tx(win[0].1), tx(win[1].1));
            out += &format!(
                "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{stroke}\" stroke-width=\"{width}\"/>",
                a.0, a.1, b.0, b.1
            );
        }
        for (name, p) in pts.iter() {
            let (px, py) = tx(*p);
            out += &format!("<circle cx=\"{px:.1}\" cy=\"{py:.1}\" r=\"2.5\" fill=\"{stroke}\"/>");
            if stroke == "#c00" {
                out += &format!(
                    "<text x=\"{:.1}\" y=\"{:.1}\">{name}</text>",
                    px + 4.0,
                    py - 4.0
                );
            }
        }
    }
    out += &format!(
        "<text x=\"4\" y=\"{:.0}\">grey: beta = {:.1} deg, red: beta = {:.1} deg; x right, y up</text></svg>",
        h - 4.0,
        beta_min.to_degrees(),
        beta_max.to_degrees()
    );
    out
}
