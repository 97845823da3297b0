//! `rotary_load`: a flywheel on a shaft with viscous and Coulomb friction
//! and an external load torque. Its speed goes to the machine's
//! `shaft_speed`; the machine's `shaft_torque` (the torque the shaft applies
//! to the machine) comes back negated as `torque_drive`.

use crate::components::framework::{Component, ParamValues};
use crate::params::{declare_params, ParamSpec, Provenance};
use crate::registry::{real_inputs, real_outputs, VarSpec};

const G: &str = "rotary load";

declare_params! {
    /// A flywheel with bearing friction; its parameters as the description
    /// file gives them.
    pub struct RotaryLoad {
        j: "load.J", "kg.m2", G, "Moment of inertia of the flywheel and shaft".range(1e-6, 1e5);
        c_visc: "load.friction_viscous", "N.m.s/rad", G, "Viscous friction coefficient of the bearings".range(0.0, 1e4);
        t_coulomb: "load.friction_coulomb", "N.m", G, "Coulomb friction torque of the bearings".range(0.0, 1e5);
        w_smooth: "load.speed_smoothing", "rad/s", G, "Speed over which the Coulomb friction fades in around standstill".range(1e-4, 100.0).default(1.0, Provenance::Assumed, "numerical smoothing, as the machine's shaft friction");
        w_start: "load.speed_start", "rad/s", G, "Speed at the start time".range(-1e4, 1e4);
    }
}

impl RotaryLoad {
    /// Friction torque opposing the speed [N.m] (negative for positive speed).
    pub fn friction(&self, w: f64) -> f64 {
        -self.c_visc * w - self.t_coulomb * w / (w * w + self.w_smooth * self.w_smooth).sqrt()
    }
}

impl Component for RotaryLoad {
    const KIND: &'static str = "rotary_load";

    fn params() -> Vec<ParamSpec> {
        RotaryLoad::specs("")
    }

    fn inputs() -> Vec<VarSpec> {
        real_inputs![
            "torque_drive", "N.m", 0.0, (-1e7, 1e7), "Torque applied to the flywheel by the driving shaft, positive in the direction of positive speed (the negated shaft_torque of a machine)";
            "torque_load", "N.m", 0.0, (-1e7, 1e7), "External load torque on the flywheel, positive opposing positive speed";
        ]
    }

    fn outputs() -> Vec<VarSpec> {
        real_outputs![
            "speed", "rad/s", "Shaft speed", &[];
            "energy.stored", "J", "Kinetic energy J w^2 / 2", &[];
            "power.loss", "W", "Power dissipated by the bearing friction (>= 0)", &[];
            "power.in", "W", "Power delivered by the driving shaft, torque_drive * w", &["torque_drive"];
            "power.load", "W", "Power taken by the external load, torque_load * w", &["torque_load"];
        ]
    }

    fn n_states() -> usize {
        1
    }

    fn equations_html() -> String {
        "<h2>Equations</h2><p><code>J dw/dt = T_drive - T_load - c w - T_c w / sqrt(w&sup2; + w_s&sup2;)</code>; \
         <code>energy.stored = J w&sup2;/2</code>, <code>power.loss = c w&sup2; + T_c w&sup2;/sqrt(w&sup2; + w_s&sup2;)</code>, \
         so <code>power.in - power.load = power.loss + d energy.stored/dt</code>.</p>"
            .into()
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        Ok(RotaryLoad::read(p, ""))
    }

    fn init(&self, _u: &[f64], x: &mut [f64]) {
        x[0] = self.w_start;
    }

    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        dx[0] = (u[0] - u[1] + self.friction(x[0])) / self.j;
    }

    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]) {
        let w = x[0];
        y[0] = w;
        y[1] = 0.5 * self.j * w * w;
        y[2] = -self.friction(w) * w;
        y[3] = u[0] * w;
        y[4] = u[1] * w;
    }

    fn state_scale(&self, _i: usize) -> f64 {
        1e-1
    }
}
