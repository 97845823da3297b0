//! `orifice`: a sharp-edged orifice between two pressures, fixed (leave the
//! `area` input at its start value, set in the description file) or variable
//! (connect `area`). No states: the flow follows the inputs directly.

use crate::components::framework::{Component, ParamValues};
use crate::model::chamber::orifice_flow;
use crate::params::{declare_params, ParamSpec, Provenance};
use crate::registry::{real_inputs, real_outputs, VarSpec};

const G: &str = "orifice";

declare_params! {
    /// A sharp-edged orifice; its parameters as the description file gives
    /// them.
    pub struct Orifice {
        cd: "orifice.Cd", "1", G, "Discharge coefficient".range(0.1, 1.0);
        rho: "fluid.rho", "kg/m3", G, "Oil density".range(500.0, 1500.0);
        dp_t: "orifice.dp_transition", "Pa", G, "Pressure drop of the laminar-turbulent transition (the flow is linear in dp below it)".range(1.0, 1e6).default(0.2e5, Provenance::Assumed, "0.2 bar, as the machine's metering edges");
    }
}

impl Orifice {
    /// Flow from port 1 to port 2 [m3/s].
    pub fn flow(&self, area: f64, p1: f64, p2: f64) -> f64 {
        orifice_flow(area, p1 - p2, self.cd, self.rho, self.dp_t)
    }
}

impl Component for Orifice {
    const KIND: &'static str = "orifice";

    fn params() -> Vec<ParamSpec> {
        Orifice::specs("")
    }

    fn inputs() -> Vec<VarSpec> {
        real_inputs![
            "p_1", "Pa", 1e5, (0.0, 1e9), "Pressure at port 1 (absolute)";
            "p_2", "Pa", 1e5, (0.0, 1e9), "Pressure at port 2 (absolute)";
            "area", "m2", 0.0, (0.0, 1.0), "Open area (the start value is the fixed area when the input is not connected)";
        ]
    }

    fn outputs() -> Vec<VarSpec> {
        let all = &["p_1", "p_2", "area"];
        real_outputs![
            "Q", "m3/s", "Flow through the orifice from port 1 to port 2 (into it at port 1, out of it at port 2)", all;
            "power.loss", "W", "Power dissipated in the orifice, Q (p_1 - p_2) >= 0", all;
        ]
    }

    fn n_states() -> usize {
        0
    }

    fn equations_html() -> String {
        "<h2>Equations</h2><p><code>Q = Cd A sqrt(2/&rho;) &Delta;p / (&Delta;p&sup2; + &Delta;p_t&sup2;)^(1/4)</code>, \
         <code>&Delta;p = p_1 - p_2</code>: turbulent <code>Cd A sqrt(2|&Delta;p|/&rho;)</code> for <code>|&Delta;p| &gt;&gt; &Delta;p_t</code>, \
         laminar (linear) near zero (the machine's orifice law, <code>model::chamber::orifice_flow</code>). \
         <code>power.loss = Q &Delta;p &ge; 0</code>. In a circuit the volume at port 1 receives <code>-Q</code>, the one at port 2 <code>+Q</code>.</p>"
            .into()
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        Ok(Orifice::read(p, ""))
    }

    fn init(&self, _u: &[f64], _x: &mut [f64]) {}

    fn rhs(&self, _u: &[f64], _x: &[f64], _dx: &mut [f64]) {}

    fn outputs_at(&self, u: &[f64], _x: &[f64], y: &mut [f64]) {
        let q = self.flow(u[2], u[0], u[1]);
        y[0] = q;
        y[1] = q * (u[0] - u[1]);
    }

    fn state_scale(&self, _i: usize) -> f64 {
        1.0
    }
}
