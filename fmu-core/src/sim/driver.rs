//! The communication-step driver shared by every FMU kind with continuous
//! states (machines and components): internal integration steps within a
//! step budget, events located and handled between smooth pieces within an
//! event budget, and the settling hooks. The inputs are held over the
//! communication step: the piece borrows them for the whole step.
//!
//! When a budget is exhausted or the integrator fails, the step ends early
//! at the time reached, which the FMI layer reports as `fmi2Discard`; an
//! importer's huge step or an end-stop chatter never hangs it.

use crate::error::{Category, Logger, Severity};
use crate::sim::{Advance, Integrator, OdeSystem, State, NMAX};

/// Default relative tolerance when the importer gives none.
pub const DEFAULT_RTOL: f64 = 1e-6;

/// Internal steps allowed in one communication step; beyond it the step is
/// discarded at the time reached, so a huge step never hangs the importer.
pub const STEP_BUDGET: u64 = 200_000;

/// Events allowed in one communication step (then the step is discarded).
pub const EVENT_BUDGET: u32 = 10_000;

/// The relative tolerance of a model: the importer's (clamped to
/// 1e-12 .. 1e-2), or [`DEFAULT_RTOL`].
pub fn relative_tolerance(tolerance: Option<f64>) -> f64 {
    tolerance.unwrap_or(DEFAULT_RTOL).clamp(1e-12, 1e-2)
}

/// A model's ODE over one smooth piece (inputs held) and what happens at
/// the ends of its pieces. The hooks may change the state and the mode the
/// next piece integrates with.
pub trait Piecewise<const N: usize = NMAX>: OdeSystem<N> {
    /// What the budget warning calls the events ("events", "swivel events").
    const EVENTS: &'static str;
    /// Added after the time in the event-budget warning (a likely cause).
    const EVENT_BUDGET_NOTE: &'static str = "";
    /// Added after the time in the step-budget warning (what to do).
    const STEP_BUDGET_HINT: &'static str = "";

    /// At the start of the communication step: make the mode consistent
    /// with the inputs (a held motion may be released by a changed input).
    fn settle(&mut self, _y: &mut State<N>, _t: f64, _log: &mut dyn Logger) {}

    /// Largest internal step [s]: events whose function can rise above
    /// zero and fall back within a step are missed, so a system with fast
    /// forcing (a pulsation ripple) bounds its steps even where its state
    /// is at rest.
    fn max_step(&self) -> f64 {
        f64::INFINITY
    }

    /// Handle event function `k`, located at `t`: change the state or mode.
    fn event(&mut self, y: &mut State<N>, k: usize, t: f64, log: &mut dyn Logger);
}

/// How a communication step ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepEnd {
    /// `t + h` reached.
    Reached,
    /// Stopped early at this time (budget exhausted or integrator failure,
    /// already logged): the step is to be discarded.
    Discarded(f64),
}

/// Advance `y` from `t` by `h` with `sys` (its inputs held), integrator
/// `integ` keeping its step-size memory across calls.
pub fn communication_step<const N: usize, S: Piecewise<N>>(
    sys: &mut S,
    y: &mut State<N>,
    integ: &mut Integrator<N>,
    t: f64,
    h: f64,
    rtol: f64,
    log: &mut dyn Logger,
) -> StepEnd {
    let t_end = t + h;
    let mut tt = t;
    sys.settle(y, tt, log);
    let mut events = 0u32;
    let steps_at_start = integ.steps;
    while tt < t_end && sys.dim() > 0 {
        let mut yy = *y;
        integ.h_max = h.min(sys.max_step()).max(1e-9);
        let budget = STEP_BUDGET.saturating_sub(integ.steps - steps_at_start);
        match integ.advance_budget(&*sys, &mut yy, tt, t_end, rtol, budget) {
            Ok((t_reached, Advance::Done)) => {
                *y = yy;
                tt = t_reached;
            }
            Ok((t_reached, Advance::Event(k))) => {
                *y = yy;
                tt = t_reached;
                sys.event(y, k, tt, log);
                events += 1;
                if events > EVENT_BUDGET {
                    log.log(
                        Severity::Warning,
                        Category::Events,
                        &format!(
                            "more than {EVENT_BUDGET} {} in one communication step at t = {tt:.6} s{}; step discarded",
                            S::EVENTS,
                            S::EVENT_BUDGET_NOTE
                        ),
                    );
                    return StepEnd::Discarded(tt);
                }
            }
            Ok((t_reached, Advance::Budget)) => {
                *y = yy;
                log.log(
                    Severity::Warning,
                    Category::Warning,
                    &format!(
                        "the communication step of {h} s needs more than {STEP_BUDGET} internal steps; stopped at t = {t_reached:.6} s{}",
                        S::STEP_BUDGET_HINT
                    ),
                );
                return StepEnd::Discarded(t_reached);
            }
            Err(e) => {
                log.log(Severity::Error, Category::Error, &e.0);
                return StepEnd::Discarded(tt);
            }
        }
    }
    StepEnd::Reached
}
