//! Chain link (PVplus setting piston): a link of length `lchain` from a point
//! on the swash plate to the setting piston's pin; the piston slides on a line
//! at height `Lact` above the swivel axis.
//!
//! Geometry (thesis 4.3.1 input names; definitions ours, drawn in the FMU
//! documentation):
//! - chain attachment point on the swash plate at `beta = 0`:
//!   `A0 = (dess - Rswash, dl2s)`: `Rswash` is the radius of the swash plate's
//!   circular cradle face about C, `dess` the horizontal distance from that
//!   face's end point to the attachment, `dl2s` the attachment's height;
//! - piston axis through `(0, Lact)` with direction `e = (cos alpha, sin alpha)`
//!   (`alpha = 0`: horizontal, as in the PVplus);
//! - source coordinate `x = u(beta_ref) - u(beta)`: the piston's travel from
//!   its position at the reference angle (the max swivel angle), positive as
//!   the piston extends towards the swash plate, which is the direction of its
//!   pressure force (it destrokes the machine: `dx/dbeta < 0`).

use super::geometry::slider_sc;
use super::{Kinematics, Mechanism};

#[derive(Debug, Clone)]
pub struct ChainLink {
    /// Swash plate cradle radius [m].
    pub rswash: f64,
    /// Horizontal distance, cradle face end point to chain attachment [m].
    pub dess: f64,
    /// Height of the chain attachment point above the swivel axis at beta = 0 [m].
    pub dl2s: f64,
    /// Height of the setting piston axis above the swivel axis [m].
    pub lact: f64,
    /// Chain (link) length between its two pins [m].
    pub lchain: f64,
    /// Inclination of the piston axis from the shaft axis [rad].
    pub alpha: f64,
    /// Angle at which x = 0 [rad].
    pub beta_ref: f64,
    u_ref: f64,
    /// The piston axis' direction `(cos alpha, sin alpha)`, derived once:
    /// `kinematics` runs at every right-hand side, and the two library
    /// calls of the trigonometry cost as much as the closure itself
    /// (callgrind). Like `u_ref`, it follows `alpha` as given to `new`.
    e: [f64; 2],
}

impl ChainLink {
    pub fn new(
        rswash: f64,
        dess: f64,
        dl2s: f64,
        lact: f64,
        lchain: f64,
        alpha: f64,
        beta_ref: f64,
    ) -> ChainLink {
        let mut c = ChainLink {
            rswash,
            dess,
            dl2s,
            lact,
            lchain,
            alpha,
            beta_ref,
            u_ref: 0.0,
            e: [alpha.cos(), alpha.sin()],
        };
        c.u_ref = c.u(beta_ref).0;
        c
    }

    fn p0(&self) -> [f64; 2] {
        [self.dess - self.rswash, self.dl2s]
    }

    fn e(&self) -> [f64; 2] {
        self.e
    }

    fn u(&self, beta: f64) -> (f64, f64, f64, bool) {
        self.u_sc(beta.sin_cos())
    }

    /// `u` from `beta.sin_cos()`.
    fn u_sc(&self, sc: (f64, f64)) -> (f64, f64, f64, bool) {
        slider_sc(self.p0(), [0.0, self.lact], self.e(), self.lchain, 1.0, sc)
    }
}

impl Mechanism for ChainLink {
    fn kind(&self) -> &'static str {
        "chain_link"
    }

    fn kinematics(&self, beta: f64) -> Kinematics {
        self.kinematics_sc(beta, beta.sin_cos())
    }

    fn kinematics_sc(&self, _beta: f64, sc: (f64, f64)) -> Kinematics {
        let (u, du, ddu, valid) = self.u_sc(sc);
        Kinematics::new(self.u_ref - u, -du, -ddu, valid)
    }

    fn points(&self, beta: f64) -> Vec<(&'static str, [f64; 2])> {
        let (p, _, _) = super::geometry::body_point(self.p0(), beta);
        let (u, _, _, _) = self.u(beta);
        let e = self.e();
        let b = [u * e[0], self.lact + u * e[1]];
        let cradle = super::geometry::body_point([-self.rswash, 0.0], beta).0;
        vec![
            ("cradle", cradle),
            ("A (chain on swash plate)", p),
            ("B (piston pin)", b),
            ("piston", [b[0] + 0.04 * e[0], b[1] + 0.04 * e[1]]),
        ]
    }

    fn equations_html(&self) -> String {
        r#"<h3>Setting piston: chain link</h3>
<p>Chain attachment on the swash plate, turned with the swivel angle:
<code>A(&beta;) = R(-&beta;) (dess - Rswash, dl2s)</code>. Piston pin on the piston axis:
<code>B = (0, Lact) + u e</code>, <code>e = (cos &alpha;, sin &alpha;)</code>.
Loop closure <code>|B - A| = lchain</code> gives, with <code>d = (0, Lact) - A</code>,
<code>u = -(d&middot;e) + sqrt((d&middot;e)&sup2; - |d|&sup2; + lchain&sup2;)</code>.</p>
<p>Piston travel <code>x = u(&beta;max) - u(&beta;)</code> (LVDT signal), lever arm
<code>dx/d&beta; = -(w&middot;A')/(w&middot;e)</code> with the chain vector <code>w = B - A</code>,
velocity <code>v = (dx/d&beta;) d&beta;/dt</code>, torque on the swivel by virtual work
<code>T = F dx/d&beta;</code>. The chain angle to the piston axis follows from <code>w</code>.
Piston and chain mass <code>m</code> add <code>m (dx/d&beta;)&sup2;</code> to the swivel inertia and
<code>-m (dx/d&beta;)(d&sup2;x/d&beta;&sup2;)(d&beta;/dt)&sup2;</code> to the torque (the chain's mass is
lumped on the piston).</p>"#
            .to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_kit::{
        self, drawn_link, error_naming, solve_slider, sweep, Reference, Swing, Tally, DEG,
    };
    use super::*;
    use nalgebra::{Rotation2, Vector2};

    /// PVplus 360 swivel range (the values of `machines/pvplus_360.json`).
    const BMIN: f64 = 0.0;
    const BMAX: f64 = 20.0 * DEG;

    /// PVplus 360 chain link (the values of `machines/pvplus_360.json`; the
    /// machine tests check the shipped description itself) with the piston
    /// axis inclined by `alpha`.
    fn pv360(alpha: f64) -> ChainLink {
        ChainLink::new(0.110, 0.080, 0.120, 0.135, 0.060, alpha, BMAX)
    }

    /// Independent piston travel: the attachment turned with nalgebra's
    /// Rotation2, the piston pin found by bisection on the closure.
    fn x_indep(c: &ChainLink, beta: f64) -> f64 {
        let a0 = Vector2::new(c.dess - c.rswash, c.dl2s);
        let e = Vector2::new(c.alpha.cos(), c.alpha.sin());
        let o = Vector2::new(0.0, c.lact);
        let u = |b: f64| solve_slider(Rotation2::new(-b) * a0, o, e, c.lchain);
        u(c.beta_ref) - u(beta)
    }

    #[test]
    fn matches_independent_loop_closure_lever_and_velocity() {
        let mut tally = Tally::default();
        for alpha in [0.0, 0.2] {
            let c = pv360(alpha);
            let x = |b: f64| x_indep(&c, b);
            let stroke = (x(BMIN) - x(BMAX)).abs();
            assert!(stroke > 0.02, "stroke {stroke}");
            assert!(c.kinematics(BMAX).x.abs() < 1e-15, "x = 0 at beta_ref");
            let r = Reference::new(&c, &x, 12_000.0, stroke);
            r.check(sweep(BMIN, BMAX, 200), &mut tally, |_, _, t| {
                assert!(t < 0.0, "the setting piston destrokes");
            });
            Swing::across(BMIN, BMAX, 0.3).check(&c, &x, &mut tally);
        }
        println!("chain link: {}", tally.report());
    }

    #[test]
    fn drawing_range_and_equations() {
        let c = pv360(0.0);
        // chain length preserved in the drawing
        drawn_link(&c, BMAX, 4, (1, 2), c.lchain);
        test_kit::drawing(&c, BMIN, BMAX, "setting piston A");
        assert!(c.equations_html().contains("lchain"));
        // a chain too short for the piston axis: the module cannot assemble
        let short = ChainLink::new(0.110, 0.080, 0.120, 0.135, 0.010, 0.0, BMAX);
        let range = super::super::check_range(&short, BMIN, BMAX, "setting piston A");
        error_naming(range, &["chain_link", "cannot be assembled"]);
    }
}
