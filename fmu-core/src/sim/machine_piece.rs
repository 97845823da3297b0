//! The ODE of one smooth piece of a machine's motion: the swivel and the
//! shaft angle, in valve mode the setting-chamber pressures, and in
//! `pistons` mode the displacement chambers, with the inputs and the
//! swivel mode held. The mode changes (end stops, stick and slip) happen
//! between pieces, at the events this piece's event functions locate.

use crate::error::{Category, Logger, Severity};
use crate::model::fluid::EVENT_NAMES;
use crate::model::machine::{Forces, Inputs, LeverSlice, Machine};
use crate::model::piston_bank::{operating_point, piston_terms, MAX_PISTONS};
use crate::model::pulsation::PulsationMode;
use crate::model::swivel::{at_rest_mode, reactions, SwivelMode, STOP_TOLERANCE};
use crate::sim::driver::Piecewise;
use crate::sim::{fd_column, Matrix, OdeSystem, State, NEVENT, NMAX};

/// State layout: [beta, dbeta, phi, z_chamber_A, z_chamber_B], `z` the
/// chamber state of `model::fluid` (the pressure, or below the release
/// pressure the void); in `pistons` mode then the volumes delivered into
/// ports A and B since the start of the communication step, and the state
/// of each displacement chamber (piston 0 first).
pub(crate) const IB: usize = 0;
pub(crate) const IV: usize = 1;
pub(crate) const IPHI: usize = 2;
pub(crate) const IP: usize = 3;
pub(crate) const IQA: usize = 5;
pub(crate) const IQB: usize = 6;
pub(crate) const IPIST: usize = 7;
/// State dimension of a piston-resolved machine.
pub(crate) const NP: usize = IPIST + MAX_PISTONS;

#[inline]
pub(crate) fn pstate<const N: usize>(y: &State<N>) -> [f64; 2] {
    [y[IP], y[IP + 1]]
}

/// A machine over one smooth piece: its inputs held, its swivel mode
/// (changed by the hooks between pieces). `N`: [`NMAX`], or [`NP`] for a
/// piston-resolved machine.
pub(crate) struct Piece<'a, const N: usize = NMAX> {
    pub(crate) m: &'a Machine,
    pub(crate) inp: &'a Inputs,
    pub(crate) mode: SwivelMode,
    pub(crate) rtol: f64,
    /// `table` mode's lever read for `inp` ([`Machine::lever_slice`]), for
    /// the right-hand side; `None`: looked up in the grid at each one.
    pub(crate) lever: Option<&'a LeverSlice>,
}

/// Number of displacement-chamber states of `m` (0 unless `pistons`).
#[inline]
pub(crate) fn piston_count(m: &Machine) -> usize {
    if m.bank.is_some() {
        m.group.pistons()
    } else {
        0
    }
}

/// Number of states of `m` in use (the layout above).
#[inline]
pub(crate) fn state_dim(m: &Machine) -> usize {
    match piston_count(m) {
        0 => 3 + m.chambers.len(),
        np => IPIST + np,
    }
}

/// The forces at state `y` with swivel rate `dbeta` (the pistons' moment
/// included in `pistons` mode).
#[inline]
pub(crate) fn forces_at<const N: usize>(
    m: &Machine,
    inp: &Inputs,
    y: &State<N>,
    dbeta: f64,
) -> Forces {
    let np = piston_count(m);
    if np == 0 {
        return m.forces(inp, y[IB], dbeta, y[IPHI], pstate(y));
    }
    let zs = &y[IPIST..IPIST + np];
    m.forces_with_pistons(inp, (y[IB], dbeta, y[IPHI]), pstate(y), zs, None)
}

impl<const N: usize> Piece<'_, N> {
    #[inline]
    fn forces_at(&self, y: &State<N>, dbeta: f64) -> Forces {
        forces_at(self.m, self.inp, y, dbeta)
    }

    /// Swivel angle and rate at `y` (the rate zero unless free).
    #[inline]
    fn motion(&self, y: &State<N>) -> (f64, f64) {
        match self.mode {
            SwivelMode::Free { .. } => (y[IB], y[IV]),
            _ => (y[IB], 0.0),
        }
    }

    /// The columns `cols` of the Jacobian by forward differences
    /// ([`fd_column`]), of only the states the right-hand side reads in
    /// this piece; the others are zero, as their differences would be
    /// exactly (the same right-hand side at the same state). Read: the
    /// setting-chamber states in valve mode only (else the measured
    /// pressures stand in); the swivel rate only while the swivel is free
    /// (held, it has no rate); the swivel and the shaft angle while free,
    /// and held only by what still moves: the chamber volumes of valve
    /// mode (the swivel angle) and the displacement chambers of `pistons`
    /// mode (both). Why: a held swivel with measured pressures costs no
    /// right-hand side per Jacobian, a free one three instead of four
    /// (PVplus 360). Returns the right-hand sides it took.
    fn read_columns(
        &self,
        y: &State<N>,
        f0: &State<N>,
        (cols, n): (std::ops::Range<usize>, usize),
        j: &mut Matrix<N>,
    ) -> u64 {
        let atol = self.atol();
        let free = matches!(self.mode, SwivelMode::Free { .. });
        let valve = self.m.valve_mode;
        let pistons = piston_count(self.m) > 0;
        let mut evals = 0;
        for c in cols {
            let read = match c {
                IB => free || valve || pistons,
                IV => free,
                IPHI => free || pistons,
                _ => valve,
            };
            if read {
                fd_column(self, y, f0, (c, n), &atol, j);
                evals += 1;
            }
        }
        evals
    }

    /// [`OdeSystem::rhs`] of a held swivel with measured chamber
    /// pressures: nothing moves but the shaft and, in `pistons` mode, the
    /// displacement chambers, whose rates and delivered flows are those of
    /// [`Machine::piston_sums`] at rest (as `forces_with_pistons` gives
    /// them). Why apart: the swivel's forces (the mechanisms' closures, the
    /// pulsation lookup) would be computed for rates that are zero.
    fn held_rhs(&self, y: &State<N>, dy: &mut State<N>) {
        dy.fill(0.0);
        dy[IPHI] = self.inp.w;
        let np = piston_count(self.m);
        if np > 0 {
            let (zs, rates) = (&y[IPIST..IPIST + np], &mut dy[IPIST..IPIST + np]);
            let s = self
                .m
                .piston_sums(self.inp, (y[IB], 0.0, y[IPHI]), zs, Some(rates));
            dy[IQA] = s.q_a;
            dy[IQB] = s.q_b;
        }
    }

    /// The piston columns of the Jacobian: chamber `i`'s rate depends on
    /// its own state only; the swivel acceleration and the delivered
    /// volumes on each (the arrow's border), all from one piston
    /// evaluation each. `j_eff`: the effective inertia [kg.m2] of a free
    /// swivel (`None` when held: its row stays zero).
    fn piston_columns(&self, y: &State<N>, j_eff: Option<f64>, j: &mut Matrix<N>) {
        let m = self.m;
        let Some(bank) = &m.bank else { return };
        let ch = m.chamber_model(bank);
        let (beta, dbeta) = self.motion(y);
        let op = operating_point(self.inp, beta);
        let atol = self.atol();
        for i in 0..piston_count(m) {
            let c = IPIST + i;
            let theta = m.piston_angle(i, y[IPHI]);
            let k = m.group.piston(beta, theta);
            let d = 1.5e-8 * y[c].abs().max(atol[c] * 1e3).max(1e-12);
            let t0 = piston_terms(&ch, &k, y[c], theta, dbeta, &op);
            let t1 = piston_terms(&ch, &k, y[c] + d, theta, dbeta, &op);
            j[c][c] = (t1.flows.dz - t0.flows.dz) / d;
            j[IQA][c] = (t1.flows.q_a - t0.flows.q_a) / d;
            j[IQB][c] = (t1.flows.q_b - t0.flows.q_b) / d;
            if let Some(j_eff) = j_eff {
                j[IV][c] = m.scale[3] * (t1.moment - t0.moment) / d / j_eff;
            }
        }
    }
}

impl<const N: usize> OdeSystem<N> for Piece<'_, N> {
    fn dim(&self) -> usize {
        state_dim(self.m)
    }

    fn rhs(&self, y: &State<N>, dy: &mut State<N>) {
        if !self.m.valve_mode && !matches!(self.mode, SwivelMode::Free { .. }) {
            return self.held_rhs(y, dy);
        }
        let (beta, dbeta) = self.motion(y);
        let np = piston_count(self.m);
        let f = if np == 0 {
            let motion = (beta, dbeta, y[IPHI]);
            self.m
                .forces_sliced(self.inp, motion, pstate(y), self.lever)
        } else {
            let (zs, rates) = (&y[IPIST..IPIST + np], &mut dy[IPIST..IPIST + np]);
            let motion = (beta, dbeta, y[IPHI]);
            let f = self
                .m
                .forces_with_pistons(self.inp, motion, pstate(y), zs, Some(rates));
            dy[IQA] = f.bank.q_a;
            dy[IQB] = f.bank.q_b;
            f
        };
        dy[IPHI] = self.inp.w;
        match self.mode {
            SwivelMode::Free { .. } => {
                let fr = self.m.friction_at(self.inp, beta, &f);
                let (t_fric, _) = reactions(self.mode, f.active(), dbeta, &fr);
                dy[IB] = dbeta;
                dy[IV] = (f.active() + t_fric) / f.j_eff;
            }
            _ => {
                dy[IB] = 0.0;
                dy[IV] = 0.0;
            }
        }
        for (c, ch) in self.m.chambers.iter().enumerate() {
            dy[IP + c] = if self.m.valve_mode {
                let sp = &self.m.pistons[ch.piston];
                let dv = sp.a_control * f.pistons[ch.piston].dx * dbeta;
                let vol = chamber_volume(self.m, c, &f);
                let q_in = f.q_in[c] - f.q_leak[c];
                self.m.fluid.state_rate(y[IP + c], vol, q_in, dv)
            } else {
                0.0
            };
        }
        if np == 0 {
            for d in dy.iter_mut().skip(3 + self.m.chambers.len()) {
                *d = 0.0;
            }
        } else {
            dy[IP + self.m.chambers.len()..IQA].fill(0.0);
            dy[IPIST + np..].fill(0.0);
        }
    }

    fn events(&self, y: &State<N>, g: &mut [f64; NEVENT]) -> usize {
        let mut n = self.swivel_events(y, g);
        let fl = &self.m.fluid;
        if self.m.valve_mode {
            n = (0..self.m.chambers.len()).fold(n, |k, c| k + fl.events(y[IP + c], &mut g[k..]));
        }
        (0..piston_count(self.m)).fold(n, |k, i| k + fl.events(y[IPIST + i], &mut g[k..]))
    }

    fn atol(&self) -> State<N> {
        let r = self.rtol;
        let mut a = [1.0; N];
        a[IB] = r * 1e-2;
        a[IV] = r * 1e-1;
        a[IPHI] = 1e30; // linear in time; never limits the step
        a[IP] = r * 1e5;
        a[IP + 1] = r * 1e5;
        if piston_count(self.m) > 0 {
            // the delivered volumes are quadratures of flows the chamber
            // states already control
            a[IQA] = 1e30;
            a[IQB] = 1e30;
            a[IPIST..].fill(r * 1e5);
        }
        a
    }

    fn jacobian(&self, y: &State<N>, f0: &State<N>, n: usize, j: &mut Matrix<N>) -> Option<u64> {
        if piston_count(self.m) == 0 {
            return Some(self.read_columns(y, f0, (0..n, n), j));
        }
        // the swivel, the shaft angle and the setting chambers: whole
        // columns; nothing depends on the delivered volumes
        let evals = self.read_columns(y, f0, (IB..IQA, n), j);
        // the effective inertia does not depend on the chamber pressures;
        // only a free swivel's row reads it (held: no forces evaluated)
        let j_eff = matches!(self.mode, SwivelMode::Free { .. }).then(|| {
            let (beta, dbeta) = self.motion(y);
            self.m
                .forces(self.inp, beta, dbeta, y[IPHI], pstate(y))
                .j_eff
        });
        self.piston_columns(y, j_eff, j);
        // and two evaluations of every piston
        Some(evals + 2)
    }
}

/// Volume of setting chamber `c` [m3] with its piston where `f` has it.
pub(crate) fn chamber_volume(m: &Machine, c: usize, f: &Forces) -> f64 {
    let ch = &m.chambers[c];
    ch.dead_volume + m.pistons[ch.piston].a_control * f.pistons[ch.piston].x
}

/// Number of swivel event functions in `mode` (the chambers' follow).
pub(crate) fn swivel_event_count(mode: SwivelMode) -> usize {
    match mode {
        SwivelMode::Free { .. } => 4,
        SwivelMode::Stuck => 2,
        SwivelMode::AtMax | SwivelMode::AtMin => 1,
    }
}

impl<const N: usize> Piece<'_, N> {
    /// The swivel's event functions in the current mode (see
    /// [`swivel_event_count`]).
    fn swivel_events(&self, y: &State<N>, g: &mut [f64; NEVENT]) -> usize {
        match self.mode {
            SwivelMode::Free { dir } => {
                g[0] = y[IB] - self.m.beta_max;
                g[1] = self.m.beta_min - y[IB];
                g[2] = -dir * y[IV];
                // entering the stick band (no band: never)
                let band = self.m.friction.stick_band;
                g[3] = if band > 0.0 { band - dir * y[IV] } else { -1.0 };
                4
            }
            SwivelMode::Stuck => {
                let f = self.held_forces(y);
                let stiction = self.m.friction_at(self.inp, y[IB], &f).stiction;
                let t = f.active();
                g[0] = t - stiction;
                g[1] = -t - stiction;
                2
            }
            SwivelMode::AtMax => {
                g[0] = -self.held_forces(y).active();
                1
            }
            SwivelMode::AtMin => {
                g[0] = self.held_forces(y).active();
                1
            }
        }
    }

    /// The forces on the swivel held at `y` as its event functions need
    /// them: [`forces_at`] with the swivel at rest, but in `pistons` mode
    /// the pistons' sums from [`Machine::piston_statics`] (the active torque
    /// and the bearing load the same, the chamber flows not computed: the
    /// event functions run at every accepted step).
    fn held_forces(&self, y: &State<N>) -> Forces {
        let np = piston_count(self.m);
        let mut f = self.m.forces(self.inp, y[IB], 0.0, y[IPHI], pstate(y));
        if np > 0 {
            let zs = &y[IPIST..IPIST + np];
            f.bank = self.m.piston_statics(self.inp, y[IB], y[IPHI], zs);
            // as in `Machine::forces_with_pistons`
            f.t_pulsation = self.m.scale[3] * f.bank.moment;
        }
        f
    }

    /// Make the mode consistent with the current inputs (a held swivel may be
    /// released by a changed input at a communication point).
    pub(crate) fn settle_mode(&mut self, y: &State<N>, t: f64, log: &mut dyn Logger) {
        let m = self.m;
        let mode = self.mode;
        if matches!(mode, SwivelMode::Free { .. }) {
            return;
        }
        let f = self.forces_at(y, 0.0);
        let fr = m.friction_at(self.inp, y[IB], &f);
        let new = at_rest_mode(y[IB], m.beta_min, m.beta_max, f.active(), &fr);
        if new != mode {
            log.log(
                Severity::Info,
                Category::Events,
                &format!(
                    "t = {t:.7} s: swivel released: {} -> {} at {:.4} deg",
                    mode.name(),
                    new.name(),
                    y[IB].to_degrees()
                ),
            );
            self.mode = new;
        }
    }

    /// Change mode after event `k`.
    pub(crate) fn handle_event(
        &mut self,
        y: &mut State<N>,
        k: usize,
        t: f64,
        log: &mut dyn Logger,
    ) {
        let n_swivel = swivel_event_count(self.mode);
        if k >= n_swivel {
            // A chamber's void opens or closes: no state changes, the piece
            // only ends at the kink of the chamber equation.
            let (c, which) = ((k - n_swivel) / 2, (k - n_swivel) % 2);
            let setting = if self.m.valve_mode {
                self.m.chambers.len()
            } else {
                0
            };
            let what = if c < setting {
                format!("chamber {}", ["A", "B"][c.min(1)])
            } else {
                format!("displacement chamber {}", c - setting)
            };
            log.log(
                Severity::Info,
                Category::Events,
                &format!("t = {t:.6} s: {what} {}", EVENT_NAMES[which]),
            );
            return;
        }
        let m = self.m;
        let old = self.mode;
        if let SwivelMode::Free { .. } = old {
            match k {
                0 => y[IB] = m.beta_max,
                1 => y[IB] = m.beta_min,
                3 => return self.stick_band(y, t, log),
                _ => {}
            }
        }
        y[IV] = 0.0;
        let f = self.forces_at(y, 0.0);
        let ta = f.active();
        let fr = m.friction_at(self.inp, y[IB], &f);
        let mut new = at_rest_mode(y[IB], m.beta_min, m.beta_max, ta, &fr);
        if !matches!(old, SwivelMode::Free { .. }) && new == old {
            // Released exactly at the threshold: move in the torque's direction.
            new = SwivelMode::Free {
                dir: if ta == 0.0 { 1.0 } else { ta.signum() },
            };
        }
        self.mode = new;
        let what = match (old, k) {
            (SwivelMode::Free { .. }, 0) => "hits the max stop",
            (SwivelMode::Free { .. }, 1) => "hits the min stop",
            (SwivelMode::Free { .. }, _) => "velocity reaches zero",
            _ => "released",
        };
        log.log(
            Severity::Info,
            Category::Events,
            &format!(
                "t = {t:.7} s: swivel {what}: {} -> {} at {:.4} deg",
                old.name(),
                new.name(),
                y[IB].to_degrees()
            ),
        );
        if new == SwivelMode::AtMin && m.beta_min >= 0.0 && old != SwivelMode::AtMin {
            log.log(
                Severity::Info,
                Category::Events,
                &format!("t = {t:.6} s: held at the min stop ({:.2} deg): this machine cannot go over centre", m.beta_min.to_degrees()),
            );
        }
    }

    /// Karnopp stick band, at the event of entering it: a decelerating
    /// swivel whose active torque at rest is within the stiction sticks;
    /// otherwise it moves on (through zero velocity, an event of its own).
    pub(crate) fn stick_band(&mut self, y: &mut State<N>, t: f64, log: &mut dyn Logger) {
        let SwivelMode::Free { dir } = self.mode else {
            return;
        };
        let f = self.forces_at(y, y[IV]);
        let fr = self.m.friction_at(self.inp, y[IB], &f);
        let (tf, _) = reactions(self.mode, f.active(), y[IV], &fr);
        let decel = (f.active() + tf) * dir < 0.0;
        let at_rest = self.forces_at(y, 0.0);
        let stiction = self.m.friction_at(self.inp, y[IB], &at_rest).stiction;
        if decel && at_rest.active().abs() <= stiction {
            y[IV] = 0.0;
            self.mode = SwivelMode::Stuck;
            log.log(
                Severity::Info,
                Category::Events,
                &format!(
                    "t = {t:.7} s: swivel sticks in the stick band at {:.4} deg",
                    y[IB].to_degrees()
                ),
            );
        }
    }
}

impl<const N: usize> Piecewise<N> for Piece<'_, N> {
    const EVENTS: &'static str = "swivel events";
    const EVENT_BUDGET_NOTE: &'static str = " (end-stop chatter)";
    const STEP_BUDGET_HINT: &'static str =
        ". Use shorter communication steps, or module.pulsation = mean for long steps";

    fn settle(&mut self, y: &mut State<N>, t: f64, log: &mut dyn Logger) {
        self.settle_mode(y, t, log);
    }

    /// With a pulsation ripple, a sixteenth of a piston pitch: a held
    /// swivel's release (the active torque crossing the stiction or pulling
    /// off a stop) can last less than a communication step.
    fn max_step(&self) -> f64 {
        let ripple = matches!(
            self.m.pulsation,
            PulsationMode::Table | PulsationMode::Pistons
        );
        if ripple && self.inp.w != 0.0 {
            std::f64::consts::TAU / (16.0 * self.m.group.pistons() as f64 * self.inp.w.abs())
        } else {
            f64::INFINITY
        }
    }

    fn event(&mut self, y: &mut State<N>, k: usize, t: f64, log: &mut dyn Logger) {
        self.handle_event(y, k, t, log);
    }
}

/// Snap a stop contact that drifted by rounding back onto the stop.
pub(crate) fn snap_to_stops<const N: usize>(m: &Machine, y: &mut State<N>) {
    let b = y[IB];
    if b > m.beta_max + STOP_TOLERANCE || b < m.beta_min - STOP_TOLERANCE {
        y[IB] = b.clamp(m.beta_min, m.beta_max);
    }
}
