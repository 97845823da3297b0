//! `controller_angle`: a swivel-angle controller for a machine whose
//! displacement valve takes a command (the C24 + D1FB: an open-loop current
//! only sets the rate of change of the angle, so holding an angle needs a
//! closed loop). PID on the swivel-angle error with the derivative on the
//! measurement (first-order filtered), the command clamped to +-`u_max`, and
//! conditional-integration anti-windup of the integral part (back-calculation
//! winds the integral far the other way after a long saturated move, which
//! the valve's deadband then turns into a slow creep).

use crate::components::framework::{Component, ParamValues};
use crate::params::{declare_params, ParamSpec, Provenance};
use crate::registry::{real_inputs, real_outputs, VarSpec};

const G: &str = "swivel-angle controller";

declare_params! {
    /// A PID swivel-angle controller; its parameters as the description file
    /// gives them.
    pub struct AngleController {
        kp: "control.kp", "1/rad", G, "Proportional gain: command (fraction of nominal) per rad of swivel-angle error".range(0.0, 1e4).tunable();
        ti: "control.ti", "s", G, "Integral time (large: no integral action)".range(1e-4, 1e6).tunable();
        td: "control.td", "s", G, "Derivative time (on the measured angle; 0: none)".range(0.0, 10.0).tunable();
        tf: "control.tf", "s", G, "Time constant of the derivative's first-order filter".range(1e-5, 1.0);
        u_max: "command.max", "1", G, "Largest command magnitude (fraction of nominal)".range(0.0, 1.0);
        direction: "control.direction", "1", G, "+1: a positive command increases the swivel angle; -1: it decreases it (valve and piston plumbing)".range(-1.0, 1.0).integer();
        i_start: "control.integral_start", "1", G, "Integral part of the command at the start time".range(-1.0, 1.0).default(0.0, Provenance::Assumed, "no stored integral action at the start");
    }
}

impl AngleController {
    /// (unclamped, clamped) command in the "increase the angle" sense.
    fn law(&self, u: &[f64], x: &[f64]) -> (f64, f64) {
        let e = u[0] - u[1];
        let d_meas = (u[1] - x[1]) / self.tf;
        let raw = self.kp * (e - self.td * d_meas) + x[0];
        (raw, raw.clamp(-self.u_max, self.u_max))
    }
}

impl Component for AngleController {
    const KIND: &'static str = "controller_angle";

    fn params() -> Vec<ParamSpec> {
        AngleController::specs("")
    }

    fn inputs() -> Vec<VarSpec> {
        real_inputs![
            "angle_set", "rad", 0.0, (-1.6, 1.6), "Swivel-angle set point";
            "angle", "rad", 0.0, (-1.6, 1.6), "Measured swivel angle (the machine's swivel_angle)";
        ]
    }

    fn outputs() -> Vec<VarSpec> {
        let all = &["angle_set", "angle"];
        real_outputs![
            "command", "1", "Command to the valve (the D1FB's command), clamped to +-command.max", all;
            "error", "rad", "Swivel-angle error, angle_set - angle", all;
            "command.unsaturated", "1", "Command before the clamp (in the sense 'increase the angle')", all;
            "command.integral", "1", "Integral part of the command", &[];
        ]
    }

    /// The measurement filter starts at the start angle.
    fn init_inputs() -> Vec<&'static str> {
        vec!["angle"]
    }

    fn n_states() -> usize {
        2
    }

    fn equations_html() -> String {
        "<h2>Equations</h2><p><code>e = angle_set - angle</code>, filtered measurement <code>z' = (angle - z)/T_f</code>, \
         <code>v = K_p (e - T_d (angle - z)/T_f) + I</code>, <code>command = direction &middot; clamp(v, -u_max, u_max)</code>, \
         <code>I' = K_p e / T_i</code>, held at zero while the command is clamped and <code>e</code> would drive it further, or          while <code>|I| &ge; u_max</code> and <code>e</code> would grow it (conditional-integration anti-windup).</p>"
            .into()
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        let c = AngleController::read(p, "");
        if c.direction != 1.0 && c.direction != -1.0 {
            return Err(format!(
                "control.direction must be +1 or -1 (found {})",
                c.direction
            ));
        }
        Ok(c)
    }

    fn init(&self, u: &[f64], x: &mut [f64]) {
        x[0] = self.i_start;
        x[1] = u[1];
    }

    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        let (raw, sat) = self.law(u, x);
        let e = u[0] - u[1];
        // conditional integration: hold the integral while the command is
        // clamped and the error would drive it further, and keep it within
        // the command range
        let winding = (raw != sat && e * raw > 0.0) || (x[0].abs() >= self.u_max && e * x[0] > 0.0);
        dx[0] = if winding { 0.0 } else { self.kp * e / self.ti };
        dx[1] = (u[1] - x[1]) / self.tf;
    }

    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]) {
        let (raw, sat) = self.law(u, x);
        y[0] = self.direction * sat;
        y[1] = u[0] - u[1];
        y[2] = raw;
        y[3] = x[0];
    }

    fn state_scale(&self, i: usize) -> f64 {
        if i == 0 {
            1.0
        } else {
            0.1
        }
    }
}
