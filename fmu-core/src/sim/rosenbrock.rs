//! Rosenbrock 2(3) integrator with event location.

/// State dimension of the FMUs' models (a machine with two chambers has 5
/// states; a machine integrated together with a small circuit, up to 10).
/// The integrator is generic in the dimension `N`: a monolithic reference of
/// a larger circuit uses its own.
pub const NMAX: usize = 10;
/// Largest number of event functions: a piston-resolved machine (three of
/// the swivel, two per setting chamber and two per displacement chamber
/// for its void: 3 + 4 + 26), two machines with seven each, or a
/// component's.
pub const NEVENT: usize = 33;

/// A state vector of dimension `N`; only the leading `dim()` entries are in use.
pub type State<const N: usize = NMAX> = [f64; N];

/// A smooth ODE piece `y' = f(y)` with event functions. Inputs are held
/// constant over a call to [`Integrator::advance`], so `f` is autonomous.
pub trait OdeSystem<const N: usize = NMAX> {
    /// Number of active states (<= N); others are ignored.
    fn dim(&self) -> usize;
    fn rhs(&self, y: &State<N>, dy: &mut State<N>);
    /// Event functions; an event happens where one goes from <= 0 to > 0.
    /// Returns how many are in use.
    fn events(&self, y: &State<N>, g: &mut [f64; NEVENT]) -> usize;
    /// Absolute tolerance per state.
    fn atol(&self) -> State<N>;
    /// Step control on the largest scaled error of any state (max norm)
    /// instead of the root mean square over the states. The RMS norm suits a
    /// machine's few states; in a large coupled system it dilutes the error
    /// of the few stiff states that decide the solution among the many that
    /// barely move.
    fn max_error_norm(&self) -> bool {
        false
    }
    /// A Jacobian formed with the system's structure: fill the leading
    /// `n` rows and columns of `j` at `y` (`f0 = f(y)`) and return what it
    /// cost in right-hand-side evaluations; `None` (the default): the
    /// integrator differences every column ([`fd_column`]).
    fn jacobian(
        &self,
        _y: &State<N>,
        _f0: &State<N>,
        _n: usize,
        _j: &mut Matrix<N>,
    ) -> Option<u64> {
        None
    }
}

/// A dense `N` by `N` matrix (rows of columns).
pub type Matrix<const N: usize> = [[f64; N]; N];

/// Column `c` of the Jacobian of `sys` at `y` (`f0 = f(y)`) by a forward
/// difference into the leading `n` rows of `j`.
pub fn fd_column<const N: usize, S: OdeSystem<N> + ?Sized>(
    sys: &S,
    y: &State<N>,
    f0: &State<N>,
    (c, n): (usize, usize),
    atol: &State<N>,
    j: &mut Matrix<N>,
) {
    let d = 1.5e-8 * y[c].abs().max(atol[c] * 1e3).max(1e-12);
    let mut yp = *y;
    yp[c] = y[c] + d;
    let mut fp = [0.0; N];
    sys.rhs(&yp, &mut fp);
    for r in 0..n {
        j[r][c] = (fp[r] - f0[r]) / d;
    }
}

/// Integrator statistics and step memory.
#[derive(Debug, Clone)]
pub struct Integrator<const N: usize = NMAX> {
    /// Step size to try next [s].
    pub h: f64,
    pub steps: u64,
    pub rejected: u64,
    pub rhs_evals: u64,
    /// Largest step [s].
    pub h_max: f64,
}

impl<const N: usize> Default for Integrator<N> {
    fn default() -> Self {
        Integrator {
            h: 0.0,
            steps: 0,
            rejected: 0,
            rhs_evals: 0,
            h_max: 0.0,
        }
    }
}

type M<const N: usize> = Matrix<N>;

/// Where an accepted step starts: what every trial step from it (and the
/// location of an event within it) needs.
struct StepStart<'a, const N: usize> {
    y: &'a State<N>,
    /// `f(y)`.
    f0: &'a State<N>,
    /// The Jacobian in use.
    j: &'a M<N>,
    /// Event function values at `y`, the first `ne` in use.
    g0: &'a [f64; NEVENT],
    ne: usize,
    t: f64,
    rtol: f64,
    /// States in use.
    n: usize,
}

/// The event function among the first `ne` that crosses from <= 0 (`g0`) to
/// > 0 (`g1`) first, by linear interpolation over the step.
fn first_crossing(g0: &[f64; NEVENT], g1: &[f64; NEVENT], ne: usize) -> Option<usize> {
    (0..ne)
        .filter(|&k| g0[k] <= 0.0 && g1[k] > 0.0)
        .min_by(|&a, &b| {
            let ta = g0[a] / (g0[a] - g1[a]);
            let tb = g0[b] / (g0[b] - g1[b]);
            ta.partial_cmp(&tb).unwrap_or(std::cmp::Ordering::Equal)
        })
}

/// LU factorisation with partial pivoting of the leading `n` x `n` block of
/// a matrix (the states in use); the rest is never touched, so the cost
/// follows the system's dimension, not `N`. The factors overwrite the
/// matrix they are formed from, which the factorisation borrows. Why in
/// place: taken and returned by value, the `N` x `N` matrix was copied in
/// and out at every step attempt (callgrind: with the Jacobian's copy per
/// step, 5 % of a table-mode doStep in `memcpy`); the arithmetic is the
/// same, so the results are bitwise those of the copies.
struct Lu<'a, const N: usize> {
    a: &'a M<N>,
    piv: [usize; N],
    n: usize,
}

impl<'a, const N: usize> Lu<'a, N> {
    fn factor(a: &'a mut M<N>, n: usize) -> Option<Lu<'a, N>> {
        let mut piv = [0usize; N];
        for k in 0..n {
            let mut p = k;
            for r in k + 1..n {
                if a[r][k].abs() > a[p][k].abs() {
                    p = r;
                }
            }
            if a[p][k] == 0.0 || !a[p][k].is_finite() {
                return None;
            }
            piv[k] = p;
            a.swap(k, p);
            let d = a[k][k];
            for r in k + 1..n {
                let f = a[r][k] / d;
                a[r][k] = f;
                if f != 0.0 {
                    let (top, bottom) = a.split_at_mut(r);
                    for (x, &p) in bottom[0][k + 1..n].iter_mut().zip(&top[k][k + 1..n]) {
                        *x -= f * p;
                    }
                }
            }
        }
        Some(Lu { a, piv, n })
    }

    /// Solve `A x = b` for the first `n` components.
    fn solve(&self, b: &State<N>) -> State<N> {
        let (a, n) = (&self.a, self.n);
        let mut x = *b;
        for k in 0..n {
            x.swap(k, self.piv[k]);
        }
        for r in 1..n {
            let mut s = x[r];
            for c in 0..r {
                s -= a[r][c] * x[c];
            }
            x[r] = s;
        }
        for r in (0..n).rev() {
            let mut s = x[r];
            for c in r + 1..n {
                s -= a[r][c] * x[c];
            }
            x[r] = s / a[r][r];
        }
        x
    }
}

const D: f64 = 0.292_893_218_813_452_5; // 1 / (2 + sqrt 2)
/// Accepted steps a Jacobian is used for before it is formed again.
const JAC_REUSE: u32 = 4;
const E32: f64 = 7.414_213_562_373_095; // 6 + sqrt 2

/// Result of one call to `advance`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Advance {
    /// Reached the end time.
    Done,
    /// Stopped just after event `k` (located); time reached returned alongside.
    Event(usize),
    /// Stopped because the step budget of the call ran out.
    Budget,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SimError(pub String);

impl<const N: usize> Integrator<N> {
    pub fn new(h_max: f64) -> Integrator<N> {
        Integrator {
            h: 0.0,
            h_max,
            ..Default::default()
        }
    }

    fn jacobian<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        y: &State<N>,
        f0: &State<N>,
        n: usize,
    ) -> M<N> {
        let mut j: M<N> = [[0.0; N]; N];
        if let Some(evals) = sys.jacobian(y, f0, n, &mut j) {
            self.rhs_evals += evals;
            return j;
        }
        let atol = sys.atol();
        for c in 0..n {
            fd_column(sys, y, f0, (c, n), &atol, &mut j);
            self.rhs_evals += 1;
        }
        j
    }

    /// One Rosenbrock step of size `h` from `y` (with `f0 = f(y)` and Jacobian
    /// `j`); returns the new state, the scaled error norm and `f` at the new
    /// state. The hot path: its arguments are passed one by one (bundled in
    /// a `StepStart` the callgrind count per doStep rose by 1.4 %).
    #[allow(clippy::too_many_arguments)]
    fn attempt<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        y: &State<N>,
        f0: &State<N>,
        j: &M<N>,
        h: f64,
        rtol: f64,
        n: usize,
    ) -> Option<(State<N>, f64, State<N>)> {
        let mut w: M<N> = [[0.0; N]; N];
        for r in 0..n {
            for c in 0..n {
                w[r][c] = -h * D * j[r][c];
            }
            w[r][r] += 1.0;
        }
        let lu = Lu::factor(&mut w, n)?;
        let k1 = lu.solve(f0);
        let mut y1 = *y;
        for i in 0..n {
            y1[i] = y[i] + 0.5 * h * k1[i];
        }
        let mut f1 = [0.0; N];
        sys.rhs(&y1, &mut f1);
        let mut b = [0.0; N];
        for i in 0..n {
            b[i] = f1[i] - k1[i];
        }
        let mut k2 = lu.solve(&b);
        for i in 0..n {
            k2[i] += k1[i];
        }
        let mut ynew = *y;
        for i in 0..n {
            ynew[i] = y[i] + h * k2[i];
        }
        let mut f2 = [0.0; N];
        sys.rhs(&ynew, &mut f2);
        self.rhs_evals += 2;
        for i in 0..n {
            b[i] = f2[i] - (k2[i] - f1[i]) * E32 - (k1[i] - f0[i]) * 2.0;
        }
        let k3 = lu.solve(&b);
        let atol = sys.atol();
        let max_norm = sys.max_error_norm();
        let mut err: f64 = 0.0;
        for i in 0..n {
            let e = h / 6.0 * (k1[i] - 2.0 * k2[i] + k3[i]);
            let sc = atol[i] + rtol * y[i].abs().max(ynew[i].abs());
            if max_norm {
                err = err.max((e / sc).abs());
            } else {
                err += (e / sc).powi(2);
            }
        }
        let err = if max_norm {
            err
        } else {
            (err / n as f64).sqrt()
        };
        if !err.is_finite() || ynew.iter().take(n).any(|v| !v.is_finite()) {
            return None;
        }
        Some((ynew, err, f2))
    }

    /// Integrate from `t` to `t_end`, stopping early just after the first
    /// event. Returns the time reached.
    pub fn advance<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        y: &mut State<N>,
        t: f64,
        t_end: f64,
        rtol: f64,
    ) -> Result<(f64, Advance), SimError> {
        self.advance_budget(sys, y, t, t_end, rtol, u64::MAX)
    }

    /// As [`advance`](Self::advance), stopping with [`Advance::Budget`] after
    /// at most `max_steps` accepted steps.
    pub fn advance_budget<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        y: &mut State<N>,
        t: f64,
        t_end: f64,
        rtol: f64,
        max_steps: u64,
    ) -> Result<(f64, Advance), SimError> {
        let first_step = self.steps;
        let n = sys.dim();
        let mut t = t;
        let mut g0 = [0.0; NEVENT];
        let ne = sys.events(y, &mut g0);
        if n == 0 {
            return Ok((t_end, Advance::Done));
        }
        let span = t_end - t;
        if self.h <= 0.0 || !self.h.is_finite() {
            self.h = (span * 0.1).min(1e-5);
        }
        let mut f0 = [0.0; N];
        sys.rhs(y, &mut f0);
        self.rhs_evals += 1;
        let mut n_fail = 0;
        // The Jacobian is reused over a few accepted steps (the error
        // estimate still controls the step); it is formed afresh after a
        // rejection and at the start of every smooth piece.
        // (held in place and lent to the step: copied out of an `Option` at
        // every step it was, with the LU's copies, 5 % of a table-mode
        // doStep, callgrind)
        let mut jac: M<N> = [[0.0; N]; N];
        let mut jac_stale = true;
        let mut jac_age = 0u32;
        while t < t_end {
            if self.steps - first_step >= max_steps {
                return Ok((t, Advance::Budget));
            }
            if jac_stale || jac_age >= JAC_REUSE {
                jac = self.jacobian(sys, y, &f0, n);
                jac_stale = false;
                jac_age = 0;
            }
            let j = &jac;
            let mut h = self.h.min(self.h_max).min(t_end - t);
            let last = h >= t_end - t - 1e-15 * t_end.abs().max(1.0);
            if last {
                h = t_end - t;
            }
            let (ynew, err, fnew) = match self.attempt(sys, y, &f0, j, h, rtol, n) {
                Some(r) => r,
                None => {
                    n_fail += 1;
                    self.rejected += 1;
                    if jac_age > 0 {
                        jac_stale = true;
                        continue;
                    }
                    self.h = h * 0.25;
                    if n_fail > 60 || self.h < 1e-14 {
                        return Err(SimError(format!(
                            "integrator failed at t = {t} s: the state became non-finite"
                        )));
                    }
                    continue;
                }
            };
            if err > 1.0 {
                self.rejected += 1;
                if jac_age > 0 {
                    jac_stale = true;
                }
                self.h = h * (0.9 * err.powf(-1.0 / 3.0)).clamp(0.1, 0.5);
                n_fail += 1;
                if self.h < 1e-14 || n_fail > 200 {
                    return Err(SimError(format!(
                        "integrator step size underflow at t = {t} s"
                    )));
                }
                continue;
            }
            n_fail = 0;
            // Event check on the accepted step.
            let mut g1 = [0.0; NEVENT];
            sys.events(&ynew, &mut g1);
            if let Some(k) = first_crossing(&g0, &g1, ne) {
                let start = StepStart {
                    y: &*y,
                    f0: &f0,
                    j,
                    g0: &g0,
                    ne,
                    t,
                    rtol,
                    n,
                };
                let (y_event, t_event, adv) = self.locate(sys, &start, h, k, &g1, &ynew)?;
                *y = y_event;
                return Ok((t_event, adv));
            }
            *y = ynew;
            f0 = fnew;
            jac_age += 1;
            t = if last { t_end } else { t + h };
            g0 = g1;
            self.steps += 1;
            let fac = if err > 0.0 {
                (0.9 * err.powf(-1.0 / 3.0)).clamp(0.2, 5.0)
            } else {
                5.0
            };
            if !last || fac < 1.0 {
                self.h = h * fac;
            }
        }
        Ok((t_end, Advance::Done))
    }

    /// Locate the crossing of event function `k` within the accepted step
    /// of size `h` from `s` to `ynew` (event values `g1` there): the state
    /// just after it, the time, and which event.
    fn locate<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        s: &StepStart<N>,
        h: f64,
        k: usize,
        g1: &[f64; NEVENT],
        ynew: &State<N>,
    ) -> Result<(State<N>, f64, Advance), SimError> {
        let (g0, t) = (s.g0, s.t);
        // Locate: bracket [lo, hi] in step size, g_k(lo) <= 0 < g_k(hi).
        let (mut lo, mut hi) = (0.0, h);
        let (mut glo, mut ghi) = (g0[k], g1[k]);
        let mut yhi = *ynew;
        let mut side = 0i32;
        for _ in 0..200 {
            if hi - lo <= super::EVENT_TIME_TOL {
                break;
            }
            // Illinois regula falsi, kept inside the bracket.
            let mut hm = lo + (hi - lo) * (glo / (glo - ghi));
            if !(hm > lo && hm < hi) {
                hm = 0.5 * (lo + hi);
            }
            let ym = self.attempt_locating(sys, s, hm)?;
            let mut gm = [0.0; NEVENT];
            sys.events(&ym, &mut gm);
            // An earlier event of another function takes precedence.
            if let Some(k2) = (0..s.ne).find(|&q| q != k && g0[q] <= 0.0 && gm[q] > 0.0) {
                return self.relocate(sys, s, hm, k2);
            }
            if gm[k] > 0.0 {
                hi = hm;
                ghi = gm[k];
                yhi = ym;
                if side == 1 {
                    glo *= 0.5;
                }
                side = 1;
            } else {
                lo = hm;
                glo = gm[k];
                if side == -1 {
                    ghi *= 0.5;
                }
                side = -1;
            }
        }
        self.steps += 1;
        self.h = h.max(1e-9);
        Ok((yhi, t + hi, Advance::Event(k)))
    }

    /// Locate event `k` within a step of at most `h_hi` from `s`, by
    /// bisection.
    fn relocate<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        s: &StepStart<N>,
        h_hi: f64,
        k: usize,
    ) -> Result<(State<N>, f64, Advance), SimError> {
        let (mut lo, mut hi) = (0.0, h_hi);
        let mut yhi = None;
        for _ in 0..200 {
            if hi - lo <= super::EVENT_TIME_TOL {
                break;
            }
            let hm = 0.5 * (lo + hi);
            let ym = self.attempt_locating(sys, s, hm)?;
            let mut gm = [0.0; NEVENT];
            sys.events(&ym, &mut gm);
            if gm[k] > 0.0 && s.g0[k] <= 0.0 {
                hi = hm;
                yhi = Some(ym);
            } else {
                lo = hm;
            }
        }
        let ym = match yhi {
            Some(v) => v,
            None => self.attempt_locating(sys, s, hi)?,
        };
        self.steps += 1;
        Ok((ym, s.t + hi, Advance::Event(k)))
    }

    /// A trial step of size `h` from `s` while locating an event; its
    /// failure ends the location.
    fn attempt_locating<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        s: &StepStart<N>,
        h: f64,
    ) -> Result<State<N>, SimError> {
        self.attempt(sys, s.y, s.f0, s.j, h, s.rtol, s.n)
            .map(|r| r.0)
            .ok_or_else(|| {
                SimError(format!(
                    "integrator failed locating an event at t = {} s",
                    s.t
                ))
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A two-state test ODE from plain functions, with at most one event
    /// function.
    struct Ode {
        rhs: fn(&State, &mut State),
        event: Option<fn(&State) -> f64>,
        atol: f64,
    }
    impl OdeSystem for Ode {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, y: &State, dy: &mut State) {
            (self.rhs)(y, dy)
        }
        fn events(&self, y: &State, g: &mut [f64; NEVENT]) -> usize {
            match self.event {
                Some(e) => {
                    g[0] = e(y);
                    1
                }
                None => 0,
            }
        }
        fn atol(&self) -> State {
            [self.atol; NMAX]
        }
    }

    /// Integrate `ode` from y = [1, 0] at t = 0 towards t = 2 s.
    fn run(ode: &Ode, rtol: f64) -> (Integrator, State, f64, Advance) {
        let mut it = Integrator::new(1.0);
        let mut y = [0.0; NMAX];
        y[0] = 1.0;
        let (t, a) = it.advance(ode, &mut y, 0.0, 2.0, rtol).unwrap();
        (it, y, t, a)
    }

    /// Stiff linear test y1' = -1000 (y1 - cos t)... autonomous form with
    /// y = [u, v, tau]: u' = -k(u - cos tau), tau' = 1.
    const STIFF: Ode = Ode {
        rhs: |y, dy| {
            dy[0] = -1e4 * (y[0] - y[1].cos());
            dy[1] = 1.0;
        },
        event: None,
        atol: 1e-10,
    };

    #[test]
    fn stiff_problem_accurate_with_few_steps() {
        let (it, y, _, _) = run(&STIFF, 1e-6);
        // slow manifold u = cos t + sin t / k + O(1/k^2)
        let exact = 2f64.cos() + 2f64.sin() / 1e4;
        assert!((y[0] - exact).abs() < 1e-5, "{} vs {exact}", y[0]);
        // an explicit method needs h < 2.8e-4 here, i.e. more than 7000 steps
        assert!(it.steps < 4000, "steps {}", it.steps);
    }

    /// A falling body hitting the ground (event at height 0).
    const FALL: Ode = Ode {
        rhs: |y, dy| {
            dy[0] = y[1];
            dy[1] = -9.81;
        },
        event: Some(|y| -y[0]),
        atol: 1e-9,
    };

    #[test]
    fn event_located_in_time() {
        let (_, y, t, a) = run(&FALL, 1e-8);
        assert_eq!(a, Advance::Event(0));
        let exact = (2.0 / 9.81f64).sqrt();
        assert!((t - exact).abs() < 1e-6, "{t} vs {exact}");
        assert!(y[0] <= 0.0 && y[0] > -1e-8, "penetration {}", y[0]);
    }
}
