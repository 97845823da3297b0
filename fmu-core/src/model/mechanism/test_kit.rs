//! Shared verification kit for the mechanism tests (and the parts of the
//! pumping-group tests that make the same checks).
//!
//! Every mechanism module gives `x(beta)`, `dx/dbeta` and `d2x/dbeta2` in
//! closed form ([`Kinematics`]). The tests check those against computations
//! that share none of the module's formulas:
//!
//! - the source coordinate against an **independent closure**: the test
//!   builds the points with nalgebra's rotations and solves the closure
//!   equation numerically ([`bisect`], [`solve_slider`]) instead of with the
//!   module's closed-form root;
//! - the lever `dx/dbeta` by **virtual work**: the module's torque
//!   `T = F dx/dbeta` against a central difference of the work of the same
//!   force along the *independent* coordinate ([`Reference`]), or against
//!   `-dU/dbeta` of a spring energy computed from the *independent* spring
//!   length ([`SpringReference`]); neither uses the module's derivative (the
//!   spring check shares only the spring law `F = k max(free - L, 0)` with
//!   the module);
//! - `d2x/dbeta2` against a central difference of the module's own
//!   `dx/dbeta` ([`Tally::ddx`]): this one is independent of the module's
//!   second-derivative formula only (the first derivative is verified by the
//!   virtual-work check above);
//! - the velocity `v = (dx/dbeta) dbeta/dt` against a central difference in
//!   time of the independent coordinate along a swing `beta(t)` ([`Swing`]).
//!
//! The tolerances are the kit's constants; a test that needs another one
//! says so where it asserts. [`Tally`] makes the assertions and keeps the
//! largest errors for the line a test prints (`cargo test -- --nocapture`).

use super::{Kinematics, Mechanism};
use nalgebra::Vector2;
use std::ops::{Add, Div, Mul, Sub};

/// One degree [rad].
pub(crate) const DEG: f64 = std::f64::consts::PI / 180.0;

/// Step of the central differences in the swivel angle [rad].
pub(crate) const H_BETA: f64 = 1e-6;
/// Step of the central differences in time [s].
pub(crate) const H_TIME: f64 = 1e-7;

/// Source coordinate: largest `|x - x_indep|` as a fraction of the stroke.
pub(crate) const X_TOL: f64 = 1e-9;
/// Virtual work: largest relative torque error (central difference with
/// [`H_BETA`]).
pub(crate) const TORQUE_TOL: f64 = 1e-6;
/// Second derivative: largest relative error, relative to
/// `max(|fd|, DDX_FLOOR)`.
pub(crate) const DDX_TOL: f64 = 1e-5;
/// Floor of the second-derivative scale [m/rad^2].
pub(crate) const DDX_FLOOR: f64 = 1e-3;
/// Velocity: largest relative error, relative to `max(|fd|, V_FLOOR)`.
pub(crate) const V_TOL: f64 = 1e-5;
/// Floor of the velocity scale [m/s].
pub(crate) const V_FLOOR: f64 = 1e-3;

/// Number of bisection steps: far beyond the resolution of an f64 for any
/// bracket the tests use.
const BISECTION_STEPS: usize = 200;

/// `n + 1` angles evenly spaced from `lo` to `hi` inclusive [rad]
/// (`lo + (hi - lo) i / n`).
pub(crate) fn sweep(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| lo + (hi - lo) * i as f64 / n as f64)
}

/// Central difference `(f(x + h) - f(x - h)) / (2 h)`, for scalars and
/// nalgebra vectors.
pub(crate) fn central<T>(f: impl Fn(f64) -> T, x: f64, h: f64) -> T
where
    T: Sub<Output = T> + Div<f64, Output = T>,
{
    (f(x + h) - f(x - h)) / (2.0 * h)
}

/// Second central difference `(f(x + h) - 2 f(x) + f(x - h)) / h^2`.
pub(crate) fn central2<T>(f: impl Fn(f64) -> T, x: f64, h: f64) -> T
where
    T: Sub<Output = T> + Add<Output = T> + Mul<f64, Output = T> + Div<f64, Output = T>,
{
    (f(x + h) - f(x) * 2.0 + f(x - h)) / (h * h)
}

/// Mixed central difference of `f(x, y)`:
/// `(f(x+h, y+h) - f(x+h, y-h) - f(x-h, y+h) + f(x-h, y-h)) / (4 h^2)`.
pub(crate) fn central_mixed<T>(f: impl Fn(f64, f64) -> T, x: f64, y: f64, h: f64) -> T
where
    T: Sub<Output = T> + Add<Output = T> + Div<f64, Output = T>,
{
    (f(x + h, y + h) - f(x + h, y - h) - f(x - h, y + h) + f(x - h, y - h)) / (4.0 * h * h)
}

/// Root of a closure equation `f(u) = 0` by bisection, independent of any
/// closed form: `inside` is where `f < 0` (the link too long: its end lies
/// inside the circle it must reach), `outside` where `f > 0`; the two need
/// not be ordered. Panics if they do not bracket a root.
pub(crate) fn bisect(f: impl Fn(f64) -> f64, inside: f64, outside: f64) -> f64 {
    let (mut inside, mut outside) = (inside, outside);
    assert!(
        f(inside) < 0.0 && f(outside) > 0.0,
        "bisection: no root between {inside} and {outside} (the link cannot reach)"
    );
    for _ in 0..BISECTION_STEPS {
        let mid = 0.5 * (inside + outside);
        if f(mid) > 0.0 {
            outside = mid;
        } else {
            inside = mid;
        }
    }
    0.5 * (inside + outside)
}

/// Slider coordinate `u` solving `|O + u e - P| = L` by bisection, the root
/// beyond the foot of `P` along `+e` (independent of the module's
/// closed-form [`super::geometry::slider`]).
pub(crate) fn solve_slider(p: Vector2<f64>, o: Vector2<f64>, e: Vector2<f64>, l: f64) -> f64 {
    let foot = (p - o).dot(&e);
    let f = |u: f64| (o + e * u - p).norm() - l;
    bisect(f, foot, foot + l + 1.0)
}

/// Runs the kit's assertions and keeps the largest relative error of each
/// kind, for the report line a test prints.
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct Tally {
    /// Largest `|x - x_indep| / stroke`.
    pub x: f64,
    /// Largest relative torque error (virtual work).
    pub torque: f64,
    /// Largest relative error of `d2x/dbeta2`.
    pub ddx: f64,
    /// Largest relative velocity error.
    pub v: f64,
}

impl Tally {
    /// `|x - x_indep| <= X_TOL stroke` (any quantity in metres compared with
    /// its independent value on the scale of the stroke).
    pub fn x(&mut self, x: f64, x_indep: f64, stroke: f64) {
        let err = (x - x_indep).abs();
        self.x = self.x.max(err / stroke);
        assert!(err <= X_TOL * stroke, "x {x} vs independent {x_indep}");
    }

    /// Virtual work: the module's torque against the torque from the
    /// independent work, `|t - t_work| <= TORQUE_TOL |t_work|`.
    pub fn torque(&mut self, t: f64, t_work: f64) {
        let err = (t - t_work).abs();
        self.torque = self.torque.max(err / t_work.abs());
        assert!(
            err <= TORQUE_TOL * t_work.abs(),
            "torque {t} vs {t_work} by virtual work"
        );
    }

    /// `d2x/dbeta2` of `m` at `beta` (its kinematics `k` there) against the
    /// central difference of its `dx/dbeta`.
    pub fn ddx(&mut self, m: &dyn Mechanism, beta: f64, k: &Kinematics) {
        let fd2 = central(|b| m.kinematics(b).dx, beta, H_BETA);
        let scale = fd2.abs().max(DDX_FLOOR);
        let err = (k.ddx - fd2).abs();
        self.ddx = self.ddx.max(err / scale);
        assert!(err <= DDX_TOL * scale, "ddx {} vs {fd2}", k.ddx);
    }

    /// Velocity against its time difference, `|v - v_fd| < V_TOL max(|v_fd|, V_FLOOR)`.
    pub fn v(&mut self, v: f64, v_fd: f64) {
        let scale = v_fd.abs().max(V_FLOOR);
        let err = (v - v_fd).abs();
        self.v = self.v.max(err / scale);
        assert!(err < V_TOL * scale, "v {v} vs {v_fd}");
    }

    /// The report line of the largest errors.
    pub fn report(&self) -> String {
        format!(
            "max |x - x_indep|/stroke = {:.2e}, max rel torque error = {:.2e}, max rel ddx error = {:.2e}, max rel velocity error = {:.2e}",
            self.x, self.torque, self.ddx, self.v
        )
    }

    /// The report line of the largest errors of a spring check.
    pub fn spring_report(&self) -> String {
        format!(
            "max |L - L_indep|/stroke = {:.2e}, max rel torque vs -dU/dbeta = {:.2e}, max rel ddx error = {:.2e}",
            self.x, self.torque, self.ddx
        )
    }
}

/// At each angle of `angles` ([`sweep`]): `m` assembles, `check(beta,
/// kinematics, tally)` makes the caller's checks, and `d2x/dbeta2` is checked
/// against the central difference of `dx/dbeta` ([`Tally::ddx`]).
pub(crate) fn check_sweep(
    m: &dyn Mechanism,
    angles: impl Iterator<Item = f64>,
    tally: &mut Tally,
    mut check: impl FnMut(f64, &Kinematics, &mut Tally),
) {
    for b in angles {
        let k = m.kinematics(b);
        assert!(k.valid, "{} invalid at {} deg", m.kind(), b / DEG);
        check(b, &k, tally);
        tally.ddx(m, b, &k);
    }
}

/// Distance between two points of a drawing [m] (a link's length).
pub(crate) fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Checks that the drawing of `m` at `beta` has `n` points and keeps the
/// link between points `i` and `j` at its length `length` (within 1e-12 m).
pub(crate) fn drawn_link(
    m: &dyn Mechanism,
    beta: f64,
    n: usize,
    (i, j): (usize, usize),
    length: f64,
) {
    let pts = m.points(beta);
    assert_eq!(pts.len(), n);
    let d = distance(pts[i].1, pts[j].1);
    assert!((d - length).abs() < 1e-12, "link {d} m, not {length} m");
}

/// A swing of the swivel `beta(t) = b0 + amp sin(w t)` sampled at
/// `t = j dt`, `j = 0 .. steps`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Swing {
    /// Centre angle [rad].
    pub b0: f64,
    /// Amplitude [rad].
    pub amp: f64,
    /// Angular frequency [rad/s].
    pub w: f64,
    /// Number of samples.
    pub steps: usize,
    /// Sample interval [s].
    pub dt: f64,
}

impl Swing {
    /// A swing about the middle of `[lo, hi]` over `frac` of its width, at
    /// 40 rad/s, 50 samples 3 ms apart.
    pub fn across(lo: f64, hi: f64, frac: f64) -> Swing {
        Swing {
            b0: 0.5 * (lo + hi),
            amp: frac * (hi - lo),
            w: 40.0,
            steps: 50,
            dt: 0.003,
        }
    }

    /// Swivel angle at time `t` [rad].
    pub fn beta(&self, t: f64) -> f64 {
        self.b0 + self.amp * (self.w * t).sin()
    }

    /// Checks `v = (dx/dbeta) dbeta/dt` of `m` against a central difference
    /// in time of `x_indep(beta(t))`. `x_indep` may differ from the module's
    /// `x` by a constant (a spring length, for instance).
    pub fn check(&self, m: &dyn Mechanism, x_indep: &dyn Fn(f64) -> f64, tally: &mut Tally) {
        for j in 0..self.steps {
            let t = j as f64 * self.dt;
            let v = m.kinematics(self.beta(t)).dx * self.amp * self.w * (self.w * t).cos();
            let vfd = central(|tt| x_indep(self.beta(tt)), t, H_TIME);
            tally.v(v, vfd);
        }
    }
}

/// A mechanism and an independent model of its source coordinate, loaded by
/// a constant source force: the standard checks at every angle of a sweep.
pub(crate) struct Reference<'a> {
    /// The module under test.
    m: &'a dyn Mechanism,
    /// The independent source coordinate `x(beta)` [m] (same zero as the
    /// module's).
    x: &'a dyn Fn(f64) -> f64,
    /// Source force of the virtual-work check [N].
    force: f64,
    /// Stroke over the checked range [m]: the scale of the `x` tolerance.
    stroke: f64,
}

impl<'a> Reference<'a> {
    /// Module `m`, independent coordinate `x` [m], source force `force` [N]
    /// and the stroke [m] that scales the `x` tolerance.
    pub fn new(
        m: &'a dyn Mechanism,
        x: &'a dyn Fn(f64) -> f64,
        force: f64,
        stroke: f64,
    ) -> Reference<'a> {
        Reference {
            m,
            x,
            force,
            stroke,
        }
    }

    /// At each of the `angles`: the module assembles; its `x` equals the
    /// independent one; its torque `F dx/dbeta` equals `F` times the central
    /// difference of the independent `x` (virtual work); its `d2x/dbeta2`
    /// equals the central difference of its `dx/dbeta`.
    /// `more(beta, kinematics, torque)` adds the module's own checks.
    pub fn check(
        &self,
        angles: impl Iterator<Item = f64>,
        tally: &mut Tally,
        mut more: impl FnMut(f64, &Kinematics, f64),
    ) {
        check_sweep(self.m, angles, tally, |b, k, tally| {
            tally.x(k.x, (self.x)(b), self.stroke);
            let fd = central(self.x, b, H_BETA);
            let t = self.force * k.dx;
            tally.torque(t, self.force * fd);
            more(b, k, t);
        });
    }
}

/// A servo-spring mechanism and an independent model of its spring length:
/// the checks of the spring law by virtual work over a sweep.
pub(crate) struct SpringReference<'a> {
    /// The module under test.
    pub m: &'a dyn Mechanism,
    /// The module's spring length at source coordinate `x` [m].
    pub length: &'a dyn Fn(f64) -> f64,
    /// The module's spring force at source coordinate `x` [N].
    pub force: &'a dyn Fn(f64) -> f64,
    /// The independent spring length `L(beta)` [m].
    pub length_indep: &'a dyn Fn(f64) -> f64,
    /// Spring rate [N/m].
    pub k: f64,
    /// Free length [m].
    pub free: f64,
}

impl SpringReference<'_> {
    /// Spring energy `U = k max(free - L, 0)^2 / 2` [J] at `beta`, from the
    /// independent length.
    pub fn energy(&self, beta: f64) -> f64 {
        0.5 * self.k * (self.free - (self.length_indep)(beta)).max(0.0).powi(2)
    }

    /// Over `[lo, hi]`: the independent spring length changes by more than
    /// `min_stroke` [m]; at each angle of `sweep(lo, hi, n)` the module
    /// assembles, its spring length equals the independent one (on the scale
    /// of that stroke), the spring is compressed, its torque `F dx/dbeta`
    /// equals `-dU/dbeta` of the independent energy (virtual work) and
    /// strokes the pump up, and its `d2x/dbeta2` equals the central
    /// difference of its `dx/dbeta`. Returns the largest errors.
    pub fn check(&self, lo: f64, hi: f64, n: usize, min_stroke: f64) -> Tally {
        let stroke = ((self.length_indep)(hi) - (self.length_indep)(lo)).abs();
        assert!(stroke > min_stroke, "stroke {stroke}");
        let mut tally = Tally::default();
        check_sweep(self.m, sweep(lo, hi, n), &mut tally, |b, kin, tally| {
            tally.x((self.length)(kin.x), (self.length_indep)(b), stroke);
            let f = (self.force)(kin.x);
            assert!(f > 0.0, "compressed over the whole range");
            let t_mod = f * kin.dx;
            let t_energy = -central(|bb| self.energy(bb), b, H_BETA);
            tally.torque(t_mod, t_energy);
            assert!(t_mod > 0.0, "the servo spring strokes up");
        });
        tally
    }
}

/// The error of a constructor that must fail, checked to name every one of
/// `parts` (a parameter, a reason).
pub(crate) fn error_naming<T: std::fmt::Debug>(r: Result<T, String>, parts: &[&str]) -> String {
    let e = r.unwrap_err();
    for p in parts {
        assert!(e.contains(p), "{e}");
    }
    e
}

/// Checks that `m` assembles over `[lo, hi]` and draws: the SVG of the two
/// end positions, returned for the test's own checks.
pub(crate) fn drawing(m: &dyn Mechanism, lo: f64, hi: f64, title: &str) -> String {
    assert!(super::check_range(m, lo, hi, title).is_ok());
    let svg = super::svg(m, lo, hi, title);
    assert!(svg.starts_with("<svg"));
    svg
}
