//! Response of the setting system: stroke and destroke, 10-90 % of the
//! swivel-angle change, in the machine's own `measured_pressure` control
//! mode (the setting-chamber pressure is an input, stepped between the low
//! pressure and the working pressure). No controller FMU (MMC, HP, D1FB)
//! is wired: the times are those of the swivel mechanics (setting pistons,
//! servo spring, inertia, friction) for an ideal pressure step, without
//! the controller's valve and the setting chamber's filling.

use super::efficiency::P_LOW;
use super::rig::{Rig, Run};
use super::Operation;

/// Communication step of the response runs [s]; the 10 % and 90 %
/// crossings are interpolated linearly between samples.
pub const H: f64 = 5e-5;
/// Relative tolerance of the response runs.
pub const RTOL: f64 = 1e-4;
/// Time allowed to settle before the first step, and after each step [s].
pub const WINDOW: f64 = 0.4;
/// Time at rest (at an end stop or stuck) that ends a window early [s].
const REST: f64 = 0.01;
/// Shortest window [s]: a swivel held at a stop may take a while to leave it.
const MIN_WINDOW: f64 = 0.05;

/// One transition of the swivel angle after a pressure step.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    /// Setting-chamber pressure before and after the step [Pa abs].
    pub p_from: f64,
    pub p_to: f64,
    /// Swivel angle before and at the end of the window [rad].
    pub beta_from: f64,
    pub beta_to: f64,
    /// Time from the step to the 10 % and to the 90 % crossing [s]
    /// (`None`: not reached within the window).
    pub t10: Option<f64>,
    pub t90: Option<f64>,
    /// Samples (time since the step [s], swivel angle [rad]).
    pub trace: Vec<(f64, f64)>,
}

impl Transition {
    /// 10-90 % time [s].
    pub fn rise(&self) -> Option<f64> {
        Some(self.t90? - self.t10?)
    }
    /// What the swivel did: "stroke" (towards a larger displacement, |beta|
    /// grows), "destroke", "over centre to negative/positive angle" (the
    /// angle changes sign: the pump-motor C24) or "no movement".
    pub fn kind(&self) -> &'static str {
        let (a, b) = (self.beta_from, self.beta_to);
        if (b - a).abs() < 1e-9 {
            "no movement"
        } else if a * b < 0.0 && b < 0.0 {
            "over centre to negative angle"
        } else if a * b < 0.0 {
            "over centre to positive angle"
        } else if b.abs() > a.abs() {
            "stroke"
        } else {
            "destroke"
        }
    }
}

/// The two transitions at the working pressure difference `dp` [Pa] and
/// `speed` [rad/s]: chamber low -> working pressure, then back.
pub fn responses(rig: &Rig, op: Operation, dp: f64, speed: f64) -> Result<[Transition; 2], String> {
    let p_high = P_LOW + dp;
    let (pa, pb) = match op {
        Operation::Pump => (P_LOW, p_high),
        Operation::Motor => (p_high, P_LOW),
    };
    let mut run = rig.instance(
        &[
            ("shaft_speed", speed),
            ("p_A", pa),
            ("p_B", pb),
            ("p_case", P_LOW),
            ("chamber_A.p_measured", P_LOW),
        ],
        rig_pulsation(rig)?,
    )?;
    run.initialize(RTOL)?;
    window(&mut run)?;
    let first = transition(&mut run, P_LOW, p_high)?;
    let second = transition(&mut run, p_high, P_LOW)?;
    Ok([first, second])
}

/// The machine's own pulsation choice (its start value), so the swivel
/// sees the pulsation torque it sees in use.
fn rig_pulsation(rig: &Rig) -> Result<i32, String> {
    rig.start_int("module.pulsation")
}

/// Run until the swivel rests or the window ends; the samples.
fn window(run: &mut Run) -> Result<Vec<(f64, f64)>, String> {
    let n = (WINDOW / H).round() as usize;
    let rest = (REST / H).round() as usize;
    let mut trace = vec![(0.0, run.get("swivel_angle")?)];
    let mut at_rest = 0;
    for i in 1..=n {
        run.step(H)?;
        trace.push((i as f64 * H, run.get("swivel_angle")?));
        // 0 moving, 1 stuck, 2/3 at an end stop
        at_rest = if run.get_int("swivel_state")? != 0 {
            at_rest + 1
        } else {
            0
        };
        if at_rest >= rest && i as f64 * H >= MIN_WINDOW {
            break;
        }
    }
    Ok(trace)
}

/// Step the chamber pressure and record the transition.
fn transition(run: &mut Run, p_from: f64, p_to: f64) -> Result<Transition, String> {
    let beta_from = run.get("swivel_angle")?;
    run.set("chamber_A.p_measured", p_to)?;
    let trace = window(run)?;
    let beta_to = trace.last().map(|s| s.1).unwrap_or(beta_from);
    let cross = |f: f64| crossing(&trace, beta_from + f * (beta_to - beta_from));
    Ok(Transition {
        p_from,
        p_to,
        beta_from,
        beta_to,
        t10: cross(0.1),
        t90: cross(0.9),
        trace,
    })
}

/// First time the trace passes `level`, interpolated between samples.
pub fn crossing(trace: &[(f64, f64)], level: f64) -> Option<f64> {
    let (_, b0) = *trace.first()?;
    let up = level >= b0;
    trace.windows(2).find_map(|w| {
        let ((t1, b1), (t2, b2)) = (w[0], w[1]);
        let passed = if up { b2 >= level } else { b2 <= level };
        if !passed {
            return None;
        }
        if b2 == b1 {
            return Some(t2);
        }
        Some(t1 + (level - b1) / (b2 - b1) * (t2 - t1))
    })
}
