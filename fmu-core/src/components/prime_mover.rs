//! `prime_mover`: a speed source (electric motor or engine with a stiff
//! speed governor). The speed follows the set speed with a first-order lag;
//! the torque the driven machine demands comes in, and the mechanical energy
//! delivered is integrated as a state (for energy balances).

use crate::components::framework::{Component, ParamValues};
use crate::params::{declare_params, ParamSpec};
use crate::registry::{real_inputs, real_outputs, VarSpec};

const G: &str = "prime mover";

declare_params! {
    /// A speed source; its parameters as the description file gives them.
    pub struct PrimeMover {
        tau: "drive.tau", "s", G, "Time constant of the speed following the set speed".range(1e-5, 100.0);
        w_start: "drive.speed_start", "rad/s", G, "Speed at the start time".range(-1e4, 1e4);
    }
}

impl Component for PrimeMover {
    const KIND: &'static str = "prime_mover";

    fn params() -> Vec<ParamSpec> {
        PrimeMover::specs("")
    }

    fn inputs() -> Vec<VarSpec> {
        let rpm = std::f64::consts::TAU / 60.0;
        real_inputs![
            "speed_set", "rad/s", 1500.0 * rpm, (-1e4, 1e4), "Set speed";
            "torque_load", "N.m", 0.0, (-1e7, 1e7), "Torque the driven shaft demands (a machine's shaft_torque: the torque the shaft applies to the machine)";
        ]
    }

    fn outputs() -> Vec<VarSpec> {
        real_outputs![
            "speed", "rad/s", "Shaft speed (to the machine's shaft_speed)", &[];
            "power.shaft", "W", "Mechanical power delivered to the driven shaft, torque_load * w", &["torque_load"];
            "energy.delivered", "J", "Mechanical energy delivered since the start time (integral of power.shaft)", &[];
        ]
    }

    fn n_states() -> usize {
        2
    }

    fn equations_html() -> String {
        "<h2>Equations</h2><p><code>&tau; dw/dt = w_set - w</code>; <code>power.shaft = T_load w</code>, \
         <code>d energy.delivered/dt = T_load w</code>. The source has no inertia of its own towards the driven shaft \
         (an ideal speed source): the torque it supplies is whatever the shaft demands.</p>"
            .into()
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        Ok(PrimeMover::read(p, ""))
    }

    fn init(&self, _u: &[f64], x: &mut [f64]) {
        x[0] = self.w_start;
        x[1] = 0.0;
    }

    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        dx[0] = (u[0] - x[0]) / self.tau;
        dx[1] = u[1] * x[0];
    }

    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]) {
        y[0] = x[0];
        y[1] = u[1] * x[0];
        y[2] = x[1];
    }

    fn state_scale(&self, i: usize) -> f64 {
        if i == 0 {
            1e-1
        } else {
            1.0
        }
    }
}
