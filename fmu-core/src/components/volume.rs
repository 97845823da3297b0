//! `volume`: a hydraulic pressure node (a line, a hose, a cavity) with a
//! pressure-dependent effective bulk modulus.
//!
//! `dp/dt = K_eff(p) / V * sum Q_in_k`, `K_eff` from
//! [`crate::model::chamber::effective_bulk_modulus`] (the same law as the
//! machine's setting chambers). Stored energy (compression work from zero
//! absolute pressure) `E(p) = V * int_0^p s / K_eff(s) ds`, so that
//! `dE/dt = p * sum Q_in_k` exactly.

use crate::components::framework::{Component, ParamValues};
use crate::model::chamber::effective_bulk_modulus;
use crate::params::{declare_params, ParamSpec, Provenance};
use crate::registry::{real_outputs, VarSpec};

/// Number of flow ports (unused ports stay at their start value 0).
pub const PORTS: usize = 4;

const G: &str = "volume";

declare_params! {
    /// A pressure node; its parameters as the description file gives them.
    pub struct Volume {
        v: "volume.V", "m3", G, "Oil volume of the node (line, hose, cavity)".range(1e-9, 10.0);
        k: "volume.bulk_modulus", "Pa", G, "Bulk modulus of the oil (with the hose or pipe compliance folded in)".range(1e7, 1e10);
        p_knee: "volume.p_knee", "Pa", G, "Pressure below which the effective bulk modulus falls (air release, cavitation)".range(1e3, 1e6).default(1e5, Provenance::Assumed, "1 bar, as the machine's setting chambers");
        p_start: "volume.p_start", "Pa", G, "Pressure at the start time (absolute)".range(0.0, 1e9).default(1e5, Provenance::Assumed, "atmospheric: the circuit starts unloaded");
    }
}

impl Volume {
    /// Effective bulk modulus at `p`.
    pub fn k_eff(&self, p: f64) -> f64 {
        effective_bulk_modulus(self.k, p, self.p_knee)
    }

    /// Stored compression energy [J] at pressure `p` (0 at p = 0).
    ///
    /// `s/K_eff(s) = s/K + s (1/K_eff(s) - 1/K)`; the first part integrates
    /// to `p^2/(2K)`, the second decays like `exp(-s/p_knee)` and is
    /// integrated by composite Gauss-Legendre (4 points) over
    /// `[0, min(p, 60 p_knee)]` (beyond that it is below 1e-26 of the first).
    pub fn energy(&self, p: f64) -> f64 {
        let p = p.max(0.0);
        let main = p * p / (2.0 * self.k);
        let top = p.min(60.0 * self.p_knee);
        let g = |s: f64| s * (1.0 / self.k_eff(s) - 1.0 / self.k);
        const X: [f64; 4] = [
            -0.861_136_311_594_052_6,
            -0.339_981_043_584_856_3,
            0.339_981_043_584_856_3,
            0.861_136_311_594_052_6,
        ];
        const W: [f64; 4] = [
            0.347_854_845_137_453_9,
            0.652_145_154_862_546_1,
            0.652_145_154_862_546_1,
            0.347_854_845_137_453_9,
        ];
        let n = 240;
        let hseg = top / n as f64;
        let mut corr = 0.0;
        for i in 0..n {
            let a = i as f64 * hseg;
            let m = a + 0.5 * hseg;
            for (x, w) in X.iter().zip(W) {
                corr += w * g(m + 0.5 * hseg * x);
            }
        }
        corr *= 0.5 * hseg;
        self.v * (main + corr)
    }
}

impl Component for Volume {
    const KIND: &'static str = "volume";

    fn params() -> Vec<ParamSpec> {
        Volume::specs("")
    }

    fn inputs() -> Vec<VarSpec> {
        // Flows out of the volume: a neighbour's flow named positive into
        // itself (a machine's Q_B, an orifice's Q from port 1) connects
        // without a sign change, which masters without connection gains
        // (and SSP without transformations) need.
        flow_inputs("volume", PORTS, PORTS, "")
    }

    fn outputs() -> Vec<VarSpec> {
        let all: Vec<String> = (1..=PORTS)
            .flat_map(|k| [format!("Q_in_{k}"), format!("Q_out_{k}")])
            .collect();
        let all: &[&str] = &all.iter().map(|s| s.as_str()).collect::<Vec<_>>();
        real_outputs![
            "pressure", "Pa", "Pressure of the node (absolute)", &[];
            "energy.stored", "J", "Compression energy stored in the oil (0 at zero absolute pressure)", &[];
            "bulk_modulus_effective", "Pa", "Effective bulk modulus at the current pressure", &[];
            "Q_net", "m3/s", "Net flow into the volume: sum of Q_in_k minus sum of Q_out_k", all;
            "power.in", "W", "Hydraulic power into the volume, p * Q_net (= d energy.stored / dt)", all;
        ]
    }

    fn n_states() -> usize {
        1
    }

    fn equations_html() -> String {
        "<h2>Equations</h2><p><code>dp/dt = K_eff(p)/V (&Sigma;<sub>k</sub> Q_in_k - &Sigma;<sub>k</sub> Q_out_k)</code>, \
         <code>K_eff(p) = K (1 - exp(-p/p_knee)) + 1 Pa</code> (air release near zero absolute pressure; \
         the oil cannot reach a negative absolute pressure). Stored energy \
         <code>E(p) = V &int;<sub>0</sub><sup>p</sup> s/K_eff(s) ds</code>, so <code>dE/dt = p Q_net</code> \
         (output <code>power.in</code>). Unused ports stay at 0. Couple it as design.md says: \
         the volume owns the line pressure, each flow source next to it sends its flow into the volume.</p>"
            .into()
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        Ok(Volume::read(p, ""))
    }

    fn init(&self, _u: &[f64], x: &mut [f64]) {
        x[0] = self.p_start;
    }

    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        dx[0] = self.k_eff(x[0]) / self.v * net_inflow(u);
    }

    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]) {
        let p = x[0].max(0.0);
        let q = net_inflow(u);
        y[0] = p;
        y[1] = self.energy(p);
        y[2] = self.k_eff(p);
        y[3] = q;
        y[4] = p * q;
    }

    fn state_scale(&self, _i: usize) -> f64 {
        1e5
    }

    fn warnings(&self, _u: &[f64], x: &[f64]) -> Vec<(usize, String)> {
        if x[0] < 0.8e5 {
            vec![(
                0,
                format!(
                    "volume pressure {:.3} bar is below 0.8 bar absolute (cavitation is not modelled beyond the fall of the bulk modulus)",
                    x[0] * 1e-5
                ),
            )]
        } else {
            vec![]
        }
    }
}

/// The flow inputs of a pressure node [m3/s]: `inflows` flows `Q_in_k`
/// into the `node` at its ports, then `outflows` flows `Q_out_k` out of it
/// at its outlets (`out_note` precedes "0 if unused" in their
/// descriptions).
pub fn flow_inputs(node: &str, inflows: usize, outflows: usize, out_note: &str) -> Vec<VarSpec> {
    let flow = |name: String, description: String| {
        VarSpec::input(&name, "m3/s", 0.0, (-100.0, 100.0), &description)
    };
    let ins = (1..=inflows).map(|k| {
        flow(
            format!("Q_in_{k}"),
            format!("Flow into the {node} at port {k} (0 if unused)"),
        )
    });
    let outs = (1..=outflows).map(|k| {
        flow(
            format!("Q_out_{k}"),
            format!("Flow out of the {node} at outlet {k} ({out_note}0 if unused)"),
        )
    });
    ins.chain(outs).collect()
}

/// Net inflow [m3/s]: inputs are the `PORTS` inflows, then the `PORTS`
/// outflows.
fn net_inflow(u: &[f64]) -> f64 {
    u[..PORTS].iter().sum::<f64>() - u[PORTS..2 * PORTS].iter().sum::<f64>()
}
