//! `signal_source`: a stimulus FMU with no inputs. Its output `y` follows a
//! table of (time, value) points given as parameters, so a system study
//! carries its set-point and load steps inside the SSP instead of in
//! system-level input connectors that a master must feed.
//!
//! Between two points at different times the value is interpolated
//! linearly; before the first point it holds the first value, after the last
//! the last. Two points at one time are a step: from that time on
//! (`t >= t_step`) the output is the second value. A step time within
//! [`ALIGN_TOL`] (relative) of a communication point counts as reached at that
//! point, so the floating-point drift of a master's time `n * h` cannot move a
//! step by one communication step.

use crate::components::framework::{Component, ParamValues};
use crate::params::{ParamSpec, Provenance};
use crate::registry::{real_outputs, VarSpec};

const G: &str = "signal table";

/// Number of table points the FMU declares (`signal.t_1` .. `signal.t_16`).
pub const MAX_POINTS: usize = 16;

/// Relative tolerance [1] (of `max(1 s, |t_k|)`) within which a time counts
/// as having reached a table time `t_k`.
pub const ALIGN_TOL: f64 = 1e-9;

/// Name of the time of point `k` (1-based).
pub fn time_name(k: usize) -> String {
    format!("signal.t_{k}")
}

/// Name of the value of point `k` (1-based).
pub fn value_name(k: usize) -> String {
    format!("signal.y_{k}")
}

/// A piecewise-linear / step signal: its used table points.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalSource {
    /// Times [s], not decreasing.
    t: Vec<f64>,
    /// Values in the unit of whatever input the output feeds.
    y: Vec<f64>,
}

impl SignalSource {
    /// The signal through the points `(t_k, y_k)`; errors name the parameter
    /// and the rule.
    pub fn new(t: Vec<f64>, y: Vec<f64>) -> Result<SignalSource, String> {
        if t.is_empty() || t.len() != y.len() || t.len() > MAX_POINTS {
            return Err(format!(
                "signal.n_points = {}: need 1 to {MAX_POINTS} points",
                t.len()
            ));
        }
        for (k, (tk, yk)) in t.iter().zip(&y).enumerate() {
            if !tk.is_finite() || !yk.is_finite() {
                return Err(format!(
                    "{} and {} must be finite",
                    time_name(k + 1),
                    value_name(k + 1)
                ));
            }
        }
        for k in 1..t.len() {
            if t[k] < t[k - 1] {
                return Err(format!(
                    "{} = {} s is before {} = {} s: the times must not decrease",
                    time_name(k + 1),
                    t[k],
                    time_name(k),
                    t[k - 1]
                ));
            }
            if k >= 2 && t[k] == t[k - 2] {
                return Err(format!(
                    "{}, {} and {} are all {} s: a step has two points, one before and one after",
                    time_name(k - 1),
                    time_name(k),
                    time_name(k + 1),
                    t[k]
                ));
            }
        }
        Ok(SignalSource { t, y })
    }

    /// The value at time `t` [s].
    pub fn value(&self, t: f64) -> f64 {
        let reached = |tk: f64| t >= tk - ALIGN_TOL * tk.abs().max(1.0);
        // last point whose time has been reached
        let Some(i) = self.t.iter().rposition(|&tk| reached(tk)) else {
            return self.y[0];
        };
        match (self.t.get(i + 1), self.y.get(i + 1)) {
            (Some(&t1), Some(&y1)) if t1 > self.t[i] => {
                let s = ((t - self.t[i]) / (t1 - self.t[i])).clamp(0.0, 1.0);
                self.y[i] + s * (y1 - self.y[i])
            }
            _ => self.y[i],
        }
    }
}

impl Component for SignalSource {
    const KIND: &'static str = "signal_source";

    fn params() -> Vec<ParamSpec> {
        let mut v = vec![ParamSpec::new(
            "signal.n_points",
            "1",
            G,
            "Number of table points in use (points beyond it are ignored)",
        )
        .range(1.0, MAX_POINTS as f64)
        .integer()
        .default(1.0, Provenance::Assumed, "a constant signal")];
        for k in 1..=MAX_POINTS {
            v.push(
                ParamSpec::new(
                    &time_name(k),
                    "s",
                    G,
                    &format!("Time of table point {k} (not before the point before it; two points at one time are a step)"),
                )
                .range(-1e9, 1e9)
                .default(0.0, Provenance::Assumed, "unused point"),
            );
            v.push(
                ParamSpec::new(
                    &value_name(k),
                    "1",
                    G,
                    &format!(
                        "Value of table point {k}, in the unit of the input the output feeds (SI)"
                    ),
                )
                .range(-1e15, 1e15)
                .default(0.0, Provenance::Assumed, "unused point"),
            );
        }
        v
    }

    fn inputs() -> Vec<VarSpec> {
        Vec::new()
    }

    fn outputs() -> Vec<VarSpec> {
        real_outputs![
            "y", "1", "Signal value at the communication point: the table interpolated linearly in time, held outside it; at a step (two points at one time t_s) the second value for t >= t_s", &[];
        ]
    }

    fn n_states() -> usize {
        0
    }

    fn equations_html() -> String {
        format!(
            "<h2>Equations</h2><p>With the points <code>(t_k, y_k)</code>, <code>k = 1 .. signal.n_points</code> \
             (at most {MAX_POINTS}, times not decreasing): <code>y(t) = y_1</code> for <code>t &lt; t_1</code>; \
             <code>y(t) = y_i + (t - t_i) (y_(i+1) - y_i) / (t_(i+1) - t_i)</code> where <code>t_i</code> is the last \
             point time reached; the last value after the last point. Two points at one time are a step: from \
             <code>t = t_s</code> on the output is the second value. A time within {ALIGN_TOL:e} &middot; max(1 s, |t_k|) \
             of <code>t_k</code> counts as reached, so a step placed on a communication point takes effect at that \
             point whatever the rounding of the master's time. The output is evaluated at the communication points; \
             the master holds it over each step.</p>"
        )
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        let n = p.get("signal.n_points");
        if !(n.is_finite() && n >= 1.0 && n <= MAX_POINTS as f64) {
            return Err(format!(
                "signal.n_points = {n}: need 1 to {MAX_POINTS} points"
            ));
        }
        let n = n as usize;
        let t = (1..=n).map(|k| p.get(&time_name(k))).collect();
        let y = (1..=n).map(|k| p.get(&value_name(k))).collect();
        SignalSource::new(t, y)
    }

    fn init(&self, _u: &[f64], _x: &mut [f64]) {}

    fn rhs(&self, _u: &[f64], _x: &[f64], _dx: &mut [f64]) {}

    fn outputs_at(&self, _u: &[f64], _x: &[f64], y: &mut [f64]) {
        y[0] = self.y[0];
    }

    fn outputs_at_time(&self, t: f64, _u: &[f64], _x: &[f64], y: &mut [f64]) {
        y[0] = self.value(t);
    }

    fn state_scale(&self, _i: usize) -> f64 {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sig(points: &[(f64, f64)]) -> SignalSource {
        let (t, y) = points.iter().copied().unzip();
        match SignalSource::new(t, y) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        }
    }

    #[test]
    fn steps_take_effect_at_their_time_and_ramps_interpolate() {
        let s = sig(&[
            (0.0, 1.0),
            (0.35, 1.0),
            (0.35, 4.0),
            (0.7, 4.0),
            (0.7, 1.0),
            (1.0, 3.0),
        ]);
        assert_eq!(s.value(-1.0), 1.0);
        assert_eq!(s.value(0.3499), 1.0);
        assert_eq!(s.value(0.35), 4.0);
        assert_eq!(s.value(0.6999), 4.0);
        assert_eq!(s.value(0.7), 1.0);
        assert!((s.value(0.85) - 2.0).abs() < 1e-12);
        assert_eq!(s.value(2.0), 3.0);
    }

    #[test]
    fn a_master_time_rounded_below_the_step_counts_as_the_step() {
        let s = sig(&[(0.0, 0.0), (0.35, 0.0), (0.35, 1.0)]);
        // 3500 steps of 1e-4 s accumulated in floating point
        let mut t = 0.0_f64;
        for _ in 0..3500 {
            t += 1e-4;
        }
        assert!(t != 0.35, "the accumulated time is not exact ({t})");
        assert_eq!(s.value(t), 1.0);
        assert_eq!(s.value(0.35 - 1e-4), 0.0);
    }

    #[test]
    fn bad_tables_are_refused_naming_the_parameter() {
        let e = SignalSource::new(vec![0.0, 0.2, 0.1], vec![0.0; 3]).unwrap_err();
        assert!(
            e.contains("signal.t_3") && e.contains("must not decrease"),
            "{e}"
        );
        let e = SignalSource::new(vec![0.1, 0.1, 0.1], vec![0.0; 3]).unwrap_err();
        assert!(
            e.contains("signal.t_1") && e.contains("step has two points"),
            "{e}"
        );
        let e = SignalSource::new(vec![], vec![]).unwrap_err();
        assert!(e.contains("signal.n_points"), "{e}");
        let e = SignalSource::new(vec![0.0, f64::NAN], vec![0.0; 2]).unwrap_err();
        assert!(e.contains("signal.t_2"), "{e}");
    }
}
