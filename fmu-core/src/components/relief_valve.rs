//! `relief_valve`: a direct-acting pressure relief valve. The poppet opening
//! `s` (0 closed .. 1 fully open) follows its static characteristic with a
//! first-order lag (poppet dynamics), the flow follows the orifice law.

use crate::components::framework::{Component, ParamValues};
use crate::model::chamber::orifice_flow;
use crate::params::{declare_params, ParamSpec, Provenance};
use crate::registry::{real_inputs, real_outputs, VarSpec};

const G: &str = "relief valve";

declare_params! {
    /// A direct-acting relief valve; its parameters as the description file
    /// gives them.
    pub struct ReliefValve {
        p_crack: "relief.p_crack", "Pa", G, "Cracking pressure difference (inlet over outlet)".range(1e4, 1e9).tunable();
        dp_full: "relief.dp_full", "Pa", G, "Pressure rise above cracking to full opening (pressure override)".range(1e3, 1e8);
        area_max: "relief.area_max", "m2", G, "Open area at full opening".range(1e-9, 1e-1);
        tau: "relief.tau", "s", G, "Time constant of the poppet opening".range(1e-5, 1.0);
        cd: "relief.Cd", "1", G, "Discharge coefficient".range(0.1, 1.0);
        rho: "fluid.rho", "kg/m3", G, "Oil density".range(500.0, 1500.0);
        dp_t: "relief.dp_transition", "Pa", G, "Laminar-turbulent transition of the orifice law".range(1.0, 1e6).default(0.2e5, Provenance::Assumed, "0.2 bar, as the machine's metering edges");
    }
}

impl ReliefValve {
    /// Static opening at pressure drop `dp`.
    pub fn opening_static(&self, dp: f64) -> f64 {
        ((dp - self.p_crack) / self.dp_full).clamp(0.0, 1.0)
    }

    pub fn flow(&self, s: f64, p1: f64, p2: f64) -> f64 {
        orifice_flow(
            s.clamp(0.0, 1.0) * self.area_max,
            p1 - p2,
            self.cd,
            self.rho,
            self.dp_t,
        )
    }
}

impl Component for ReliefValve {
    const KIND: &'static str = "relief_valve";

    fn params() -> Vec<ParamSpec> {
        ReliefValve::specs("")
    }

    fn inputs() -> Vec<VarSpec> {
        real_inputs![
            "p_1", "Pa", 1e5, (0.0, 1e9), "Inlet pressure (absolute)";
            "p_2", "Pa", 1e5, (0.0, 1e9), "Outlet (tank) pressure (absolute)";
        ]
    }

    fn outputs() -> Vec<VarSpec> {
        let ports = &["p_1", "p_2"];
        real_outputs![
            "Q", "m3/s", "Flow from the inlet (port 1) to the outlet (port 2)", ports;
            "opening", "1", "Poppet opening, 0 closed .. 1 fully open", &[];
            "power.loss", "W", "Power dissipated, Q (p_1 - p_2) >= 0", ports;
        ]
    }

    /// The poppet starts at its static opening for the start pressure difference.
    fn init_inputs() -> Vec<&'static str> {
        vec!["p_1", "p_2"]
    }

    fn n_states() -> usize {
        1
    }

    fn equations_html() -> String {
        "<h2>Equations</h2><p><code>&tau; ds/dt = s_static(&Delta;p) - s</code>, \
         <code>s_static = clamp((&Delta;p - p_crack)/&Delta;p_full, 0, 1)</code>, \
         <code>Q = Cd s A_max sqrt(2/&rho;) &Delta;p / (&Delta;p&sup2; + &Delta;p_t&sup2;)^(1/4)</code>, <code>&Delta;p = p_1 - p_2</code>; \
         <code>power.loss = Q &Delta;p</code>. It starts at its static opening for the start inputs.</p>"
            .into()
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        Ok(ReliefValve::read(p, ""))
    }

    fn init(&self, u: &[f64], x: &mut [f64]) {
        x[0] = self.opening_static(u[0] - u[1]);
    }

    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        dx[0] = (self.opening_static(u[0] - u[1]) - x[0]) / self.tau;
    }

    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]) {
        let q = self.flow(x[0], u[0], u[1]);
        y[0] = q;
        y[1] = x[0].clamp(0.0, 1.0);
        y[2] = q * (u[0] - u[1]);
    }

    fn state_scale(&self, _i: usize) -> f64 {
        1e-2
    }
}
