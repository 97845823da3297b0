//! `accumulator`: a gas-charged (bladder or piston) accumulator with a
//! polytropic gas, as a pressure node like `volume`.
//!
//! Gas: `p V_g^n = p0 V0^n` (precharge `p0` at the full gas volume `V0`).
//! The oil volume is `V_oil(p) = V0 (1 - (p0/p)^(1/n))` above the precharge
//! and 0 below it, where only the oil in the port (volume `V_port`) is
//! compressed. The state is the oil-side pressure:
//! `dp/dt = Q_in / (dV_oil/dp + V_port / K_eff(p))`.

use crate::components::framework::{Component, ParamValues};
use crate::components::volume::{flow_inputs, Volume};
use crate::params::{declare_params, ParamSpec, Provenance};
use crate::registry::{real_outputs, VarSpec};

const G: &str = "accumulator";

#[derive(Debug, Clone)]
pub struct Accumulator {
    /// Gas volume at the precharge [m3].
    pub v0: f64,
    /// Gas precharge pressure (absolute) [Pa].
    pub p0: f64,
    /// Polytropic exponent [1].
    pub n: f64,
    /// The oil in the port, as a volume node.
    pub port: Volume,
}

impl Accumulator {
    /// Oil volume in the accumulator at pressure `p` [m3].
    pub fn v_oil(&self, p: f64) -> f64 {
        if p <= self.p0 {
            0.0
        } else {
            self.v0 * (1.0 - (self.p0 / p).powf(1.0 / self.n))
        }
    }

    /// dV_oil/dp [m3/Pa].
    pub fn dv_oil(&self, p: f64) -> f64 {
        if p <= self.p0 {
            0.0
        } else {
            self.v0 / self.n * self.p0.powf(1.0 / self.n) * p.powf(-1.0 / self.n - 1.0)
        }
    }

    /// Energy stored in the gas [J] (0 at the precharge): the work
    /// `int p dV_oil` of the polytropic compression.
    pub fn gas_energy(&self, p: f64) -> f64 {
        if p <= self.p0 {
            return 0.0;
        }
        let r = p / self.p0;
        if (self.n - 1.0).abs() < 1e-9 {
            self.p0 * self.v0 * r.ln()
        } else {
            self.p0 * self.v0 / (self.n - 1.0) * (r.powf((self.n - 1.0) / self.n) - 1.0)
        }
    }

    fn capacitance(&self, p: f64) -> f64 {
        self.dv_oil(p) + self.port.v / self.port.k_eff(p)
    }
}

declare_params! {
    /// The accumulator's parameters as the description file gives them.
    pub struct AccumulatorParams {
        v0: "accumulator.V0", "m3", G, "Gas volume at the precharge (nominal size)".range(1e-7, 1.0);
        p0: "accumulator.p0", "Pa", G, "Gas precharge pressure (absolute)".range(1e5, 1e9);
        n: "accumulator.n", "1", G, "Polytropic exponent (1 isothermal, 1.4 adiabatic nitrogen)".range(1.0, 1.67);
        v_port: "accumulator.V_port", "m3", G, "Oil volume of the port and connection".range(1e-9, 1.0);
        k: "volume.bulk_modulus", "Pa", G, "Bulk modulus of the oil in the port".range(1e7, 1e10);
        p_knee: "volume.p_knee", "Pa", G, "Pressure below which the effective bulk modulus falls".range(1e3, 1e6).default(1e5, Provenance::Assumed, "1 bar, as the machine's setting chambers");
        p_start: "volume.p_start", "Pa", G, "Oil pressure at the start time (absolute)".range(0.0, 1e9);
    }
}

impl Component for Accumulator {
    const KIND: &'static str = "accumulator";

    fn params() -> Vec<ParamSpec> {
        AccumulatorParams::specs("")
    }

    fn inputs() -> Vec<VarSpec> {
        flow_inputs(
            "accumulator",
            2,
            OUTLETS,
            "a neighbour's flow named positive into itself; ",
        )
    }

    fn outputs() -> Vec<VarSpec> {
        real_outputs![
            "pressure", "Pa", "Oil pressure (absolute)", &[];
            "V_oil", "m3", "Oil volume in the accumulator", &[];
            "energy.stored", "J", "Energy in the gas (0 at the precharge) plus the compression energy of the port oil", &[];
            "power.in", "W", "Hydraulic power into the accumulator, p (Q_in_1 + Q_in_2 - sum of Q_out_k)",
                &["Q_in_1", "Q_in_2", "Q_out_1", "Q_out_2", "Q_out_3", "Q_out_4"];
        ]
    }

    fn n_states() -> usize {
        1
    }

    fn equations_html() -> String {
        "<h2>Equations</h2><p>Polytropic gas <code>p V_g^n = p0 V0^n</code>; oil volume \
         <code>V_oil = V0 (1 - (p0/p)^(1/n))</code> for <code>p &gt; p0</code>, else 0. \
         <code>dp/dt = (Q_in_1 + Q_in_2 - &Sigma; Q_out_k) / (dV_oil/dp + V_port/K_eff(p))</code>. \
         Stored energy: gas <code>p0 V0/(n-1) ((p/p0)^((n-1)/n) - 1)</code> (reversible: no loss; heat exchange is not modelled) \
         plus the port oil's compression energy as in <code>volume</code>.</p>"
            .into()
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        let q = AccumulatorParams::read(p, "");
        Ok(Accumulator {
            v0: q.v0,
            p0: q.p0,
            n: q.n,
            port: Volume {
                v: q.v_port,
                k: q.k,
                p_knee: q.p_knee,
                p_start: q.p_start,
            },
        })
    }

    fn init(&self, _u: &[f64], x: &mut [f64]) {
        x[0] = self.port.p_start;
    }

    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        dx[0] = net_inflow(u) / self.capacitance(x[0]);
    }

    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]) {
        let p = x[0].max(0.0);
        y[0] = p;
        y[1] = self.v_oil(p);
        y[2] = self.gas_energy(p) + self.port.energy(p);
        y[3] = p * net_inflow(u);
    }

    fn state_scale(&self, _i: usize) -> f64 {
        1e5
    }
}

/// Outflow inputs (`Q_out_k`), after the two inflows.
pub const OUTLETS: usize = 4;

fn net_inflow(u: &[f64]) -> f64 {
    u[0] + u[1] - u[2..2 + OUTLETS].iter().sum::<f64>()
}
