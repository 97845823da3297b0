//! `controller_d1fb`: the D1FB proportional directional valve (4/3 spool)
//! that sets the C24's two setting chambers (thesis 6.2), as its own FMU.
//!
//! Command -> spool position: the input `command` is the fraction of the
//! nominal command (+-1). Its type is data (`command.type`): 1 = the command
//! signal of the valve's onboard electronics, which close a spool-position
//! loop (the static map is linear); 2 = the solenoid current of a valve
//! without position feedback (the thesis's model), where the centring-spring
//! preload makes a deadband `command.deadband`. Either way the spool follows
//! its target with second-order dynamics (`spool.f_n`, `spool.zeta`).
//!
//! Metering: for `x > 0` the edges P->A and B->T open, for `x < 0` P->B and
//! A->T, each after the overlap `u` (0: zero lap, negative: underlap), through
//! `n` holes in the bushing, circular (thesis) or square. The holes are sized
//! from the nominal flow: fully open, an edge passes `Q_nom` at `dp_nom`
//! (5 bar, thesis), so `Q = Q_nom sqrt(dp / dp_nom)` per edge at full
//! command. The E01H spool's flow limit (a table of max flow vs the pressure
//! drop across an edge) acts as a variable orifice in series: the area sent
//! is `min(A_holes, Q_max(dp) / k(dp))`, `k` the orifice law's flow per
//! area, so the flow never exceeds the table (thesis 6.2: "the area of this
//! orifice is adjusted by using a look up table").

use crate::components::framework::{Component, ParamValues};
use crate::components::metering::{leak_area, orifice_factor, FluidParams, HoleShape};
use crate::model::chamber::orifice_flow;
use crate::params::{declare_params, ParamSpec, Provenance};
use crate::registry::{real_inputs, real_outputs, VarSpec};

const G_CMD: &str = "command and spool dynamics";
const G_METER: &str = "metering holes and nominal flow";
const G_LIMIT: &str = "E01H flow limit (max flow vs pressure drop per metering edge)";
const G_FLUID: &str = "fluid (as in the machine's setting chambers) and leakage";

/// Breakpoints of the flow-limit table.
pub const N_LIMIT: usize = 6;

/// Index of each input in `u`.
pub const U_CMD: usize = 0;
pub const U_P: usize = 1;
pub const U_T: usize = 2;
pub const U_A: usize = 3;
pub const U_B: usize = 4;

/// How the command reaches the spool.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CommandType {
    /// Command signal to the onboard electronics (spool position loop).
    Signal,
    /// Solenoid current, open loop against the centring springs.
    Current,
}

#[derive(Debug, Clone)]
pub struct D1fb {
    pub command_type: CommandType,
    /// Deadband of the current type, fraction of the nominal command.
    pub deadband: f64,
    /// Natural angular frequency of the spool [rad/s].
    pub omega: f64,
    pub zeta: f64,
    pub shape: HoleShape,
    /// Holes per metering edge.
    pub holes: f64,
    /// Hole diameter (circular) or side (square) [m] (derived).
    pub hole_size: f64,
    /// Overlap of each edge at centre [m].
    pub overlap: f64,
    /// Spool travel at full command [m] (derived: overlap + hole size).
    pub stroke: f64,
    pub q_nom: f64,
    pub dp_nom: f64,
    /// Flow-limit table: pressure drop [Pa], max flow [m3/s].
    pub limit_dp: [f64; N_LIMIT],
    pub limit_q: [f64; N_LIMIT],
    pub leak: f64,
    pub cd: f64,
    pub rho: f64,
    pub dp_t: f64,
    /// Start position, fraction of the stroke (None: at the start target).
    pub x_start: Option<f64>,
}

/// Flows through the four edges [m3/s], each positive in its named
/// direction (P->A, A->T, P->B, B->T).
#[derive(Debug, Clone, Copy, Default)]
pub struct EdgeFlows {
    pub areas: [f64; 4],
    pub q: [f64; 4],
    pub dp: [f64; 4],
}

impl D1fb {
    /// Spool target position [m] for a command (fraction of nominal).
    pub fn target(&self, command: f64) -> f64 {
        let s = command.clamp(-1.0, 1.0);
        let m = match self.command_type {
            CommandType::Signal => s,
            CommandType::Current => {
                s.signum() * ((s.abs() - self.deadband) / (1.0 - self.deadband)).max(0.0)
            }
        };
        m * self.stroke
    }

    /// Command fraction from which the P->A edge opens.
    pub fn opening_threshold(&self) -> f64 {
        let f = (self.overlap / self.stroke).max(0.0);
        match self.command_type {
            CommandType::Signal => f,
            CommandType::Current => self.deadband + (1.0 - self.deadband) * f,
        }
    }

    /// Area of the metering holes of one edge [m2] at spool position `x`
    /// for an edge that opens with positive `x` (`sign = 1`) or negative.
    pub fn hole_area(&self, x: f64, sign: f64) -> f64 {
        self.shape
            .open_area(self.holes, self.hole_size, sign * x - self.overlap)
    }

    /// Largest flow the E01H limit lets through an edge at `dp` [m3/s]
    /// (infinite below the first breakpoint; the last value held beyond).
    pub fn flow_limit(&self, dp: f64) -> f64 {
        let d = dp.abs();
        let (x, y) = (&self.limit_dp, &self.limit_q);
        if d < x[0] {
            return f64::INFINITY;
        }
        for i in 1..N_LIMIT {
            if d <= x[i] {
                let w = (d - x[i - 1]) / (x[i] - x[i - 1]);
                return y[i - 1] + w * (y[i] - y[i - 1]);
            }
        }
        y[N_LIMIT - 1]
    }

    /// Area sent for one edge: holes and flow limit in series (the smaller
    /// area governs), plus the clearance leakage.
    pub fn edge_area(&self, hole: f64, dp: f64) -> f64 {
        let lim = self.flow_limit(dp) / orifice_factor(dp, self.cd, self.rho, self.dp_t);
        hole.min(lim) + leak_area(self.leak, dp, self.cd, self.rho, self.dp_t)
    }

    /// Areas and flows of the four edges at spool position `x`.
    pub fn edges(&self, u: &[f64], x: f64) -> EdgeFlows {
        let (p, t) = (u[U_P], u[U_T]);
        let (a, b) = (u[U_A].max(0.0), u[U_B].max(0.0));
        let dp = [p - a, a - t, p - b, b - t];
        let holes = [
            self.hole_area(x, 1.0),
            self.hole_area(x, -1.0),
            self.hole_area(x, -1.0),
            self.hole_area(x, 1.0),
        ];
        let mut e = EdgeFlows {
            dp,
            ..Default::default()
        };
        for i in 0..4 {
            e.areas[i] = self.edge_area(holes[i], dp[i]);
            e.q[i] = orifice_flow(e.areas[i], dp[i], self.cd, self.rho, self.dp_t);
        }
        e
    }
}

fn command_type(code: f64) -> Option<CommandType> {
    match code.round() as i64 {
        1 => Some(CommandType::Signal),
        2 => Some(CommandType::Current),
        _ => None,
    }
}

declare_params! {
    /// The D1FB's parameters as the description file gives them.
    pub struct D1fbParams {
        command_type: "command.type", "1", G_CMD, "What the command input is: 1 = command signal to the onboard electronics (spool position loop, linear), 2 = solenoid current (open loop, deadband from the centring-spring preload)".range(1.0, 2.0).integer();
        deadband: "command.deadband", "1", G_CMD, "Deadband of the solenoid-current type, fraction of the nominal command (unused by type 1)".range(0.0, 0.5);
        f_n: "spool.f_n", "Hz", G_CMD, "Natural frequency of the spool's response to its target position".range(1.0, 1e3);
        zeta: "spool.zeta", "1", G_CMD, "Damping ratio of the spool's response".range(0.05, 5.0);
        x_start: "spool.x_start", "1", G_CMD, "Spool position at the start time, fraction of the stroke; outside -1..1: at rest at the target of the start command".range(-2.0, 2.0).default(-2.0, Provenance::Assumed, "start at rest at the target of the start command");
        q_nom: "flow.Q_nom", "m3/s", G_METER, "Nominal flow of one fully open metering edge at flow.dp_nom".range(1e-6, 1e-1);
        dp_nom: "flow.dp_nom", "Pa", G_METER, "Pressure drop per metering edge at which the nominal flow is rated".range(1e4, 1e7);
        hole_shape: "metering.hole_shape", "1", G_METER, "Shape of the metering holes in the bushing: 1 = circular, 2 = square".range(1.0, 2.0).integer();
        holes: "metering.holes", "1", G_METER, "Number of metering holes per edge".range(1.0, 16.0).integer();
        overlap: "metering.overlap", "m", G_METER, "Overlap of each metering edge at the centre position (0: zero lap, negative: underlap)".range(-2e-3, 5e-3);
        limit: FlowLimitParams();
        leak: "leak.conductance", "m3/(s.Pa)", G_FLUID, "Laminar leakage conductance over each land".range(0.0, 1e-9);
        fluid: FluidParams(G_FLUID);
    }
}

declare_params! {
    /// The E01H flow-limit table: [`N_LIMIT`] breakpoints (pressure drop,
    /// largest flow).
    pub struct FlowLimitParams {
        dp_1: "flow_limit.dp_1", "Pa", G_LIMIT, "Pressure drop across a metering edge, breakpoint 1 (increasing)".range(1e4, 1e9);
        q_1: "flow_limit.Q_1", "m3/s", G_LIMIT, "Largest flow through a metering edge at flow_limit.dp_1".range(1e-7, 1.0);
        dp_2: "flow_limit.dp_2", "Pa", G_LIMIT, "Pressure drop across a metering edge, breakpoint 2 (increasing)".range(1e4, 1e9);
        q_2: "flow_limit.Q_2", "m3/s", G_LIMIT, "Largest flow through a metering edge at flow_limit.dp_2".range(1e-7, 1.0);
        dp_3: "flow_limit.dp_3", "Pa", G_LIMIT, "Pressure drop across a metering edge, breakpoint 3 (increasing)".range(1e4, 1e9);
        q_3: "flow_limit.Q_3", "m3/s", G_LIMIT, "Largest flow through a metering edge at flow_limit.dp_3".range(1e-7, 1.0);
        dp_4: "flow_limit.dp_4", "Pa", G_LIMIT, "Pressure drop across a metering edge, breakpoint 4 (increasing)".range(1e4, 1e9);
        q_4: "flow_limit.Q_4", "m3/s", G_LIMIT, "Largest flow through a metering edge at flow_limit.dp_4".range(1e-7, 1.0);
        dp_5: "flow_limit.dp_5", "Pa", G_LIMIT, "Pressure drop across a metering edge, breakpoint 5 (increasing)".range(1e4, 1e9);
        q_5: "flow_limit.Q_5", "m3/s", G_LIMIT, "Largest flow through a metering edge at flow_limit.dp_5".range(1e-7, 1.0);
        dp_6: "flow_limit.dp_6", "Pa", G_LIMIT, "Pressure drop across a metering edge, breakpoint 6 (increasing)".range(1e4, 1e9);
        q_6: "flow_limit.Q_6", "m3/s", G_LIMIT, "Largest flow through a metering edge at flow_limit.dp_6".range(1e-7, 1.0);
    }
}

impl FlowLimitParams {
    /// Breakpoints: pressure drops [Pa] and largest flows [m3/s].
    fn table(&self) -> ([f64; N_LIMIT], [f64; N_LIMIT]) {
        (
            [
                self.dp_1, self.dp_2, self.dp_3, self.dp_4, self.dp_5, self.dp_6,
            ],
            [self.q_1, self.q_2, self.q_3, self.q_4, self.q_5, self.q_6],
        )
    }
}

impl Component for D1fb {
    const KIND: &'static str = "controller_d1fb";

    fn params() -> Vec<ParamSpec> {
        D1fbParams::specs("")
    }

    fn inputs() -> Vec<VarSpec> {
        let p = (-1e5, 1e9);
        real_inputs![
            "command", "1", 0.0, (-1.0, 1.0), "Command, fraction of the nominal command (command.type 1: signal, 2: solenoid current); +1 opens P->A and B->T";
            "p_P", "Pa", 1e5, p, "Supply pressure at port P (absolute)";
            "p_T", "Pa", 1e5, p, "Tank pressure at port T (absolute)";
            "p_A", "Pa", 1e5, p, "Pressure at port A (absolute; the machine's chamber_A.pressure; below 0 taken as 0)";
            "p_B", "Pa", 1e5, p, "Pressure at port B (absolute; the machine's chamber_B.pressure; below 0 taken as 0)";
        ]
    }

    fn outputs() -> Vec<VarSpec> {
        let pr = &["p_P", "p_T", "p_A", "p_B"];
        real_outputs![
            "valve.area_PA", "m2", "Open area P->A (holes and flow limit in series, plus leakage); to the machine's valve.area_PA", pr;
            "valve.area_AT", "m2", "Open area A->T; to the machine's valve.area_AT", pr;
            "valve.area_PB", "m2", "Open area P->B; to the machine's valve.area_PB", pr;
            "valve.area_BT", "m2", "Open area B->T; to the machine's valve.area_BT", pr;
            "Q_A", "m3/s", "Flow out of port A at the input pressures (P->A minus A->T); the machine computes the same from the areas", pr;
            "Q_B", "m3/s", "Flow out of port B at the input pressures (P->B minus B->T)", pr;
            "Q_P", "m3/s", "Flow into port P (P->A plus P->B)", pr;
            "Q_T", "m3/s", "Flow out of port T (A->T plus B->T)", pr;
            "spool.position", "m", "Spool position from centre (positive: P->A, B->T open)", &[];
            "spool.velocity", "m/s", "Spool velocity", &[];
            "spool.target", "m", "Spool target position for the command", &["command"];
            "power.loss", "W", "Power dissipated at the four metering edges, sum of Q dp >= 0 (when a machine owns the chambers it computes the same flows: count the loss once)", pr;
        ]
    }

    /// The spool starts at the target position of the start command.
    fn init_inputs() -> Vec<&'static str> {
        vec!["command"]
    }

    fn calculated_params() -> Vec<VarSpec> {
        real_outputs![
            "metering.area_full", "m2", "Area of the holes of one edge, fully open: Q_nom (dp_nom^2 + dp_t^2)^(1/4) / (Cd sqrt(2/rho) dp_nom)", &[];
            "metering.hole_size", "m", "Hole diameter (circular) or side (square)", &[];
            "spool.stroke", "m", "Spool travel at full command: overlap + hole size", &[];
            "command.opening_threshold", "1", "Command fraction from which an edge opens (overlap and deadband)", &[];
        ]
    }

    fn n_states() -> usize {
        2
    }

    fn equations_html() -> String {
        "<h2>Equations</h2>\
         <p>Spool target <code>x_t = s x_max</code> for <code>command.type</code> 1 (onboard electronics, position loop), \
         <code>x_t = sign(s) x_max max(0, |s| - d)/(1 - d)</code> for type 2 (solenoid current, deadband <code>d</code>); \
         <code>s</code> the command clamped to &plusmn;1. Spool: <code>x&#776; = &omega;&sup2;(x_t - x) - 2 &zeta; &omega; x&#775;</code>, \
         <code>&omega; = 2&pi; f_n</code>.</p>\
         <h3>Metering</h3><p>Opening of P&rarr;A and B&rarr;T: <code>h = x - u</code>; of P&rarr;B and A&rarr;T: <code>h = -x - u</code>. \
         Open area of <code>n</code> holes of size <code>a</code>: circular <code>n (r&sup2; acos((r-h)/r) - (r-h) sqrt(2rh - h&sup2;))</code>, \
         <code>r = a/2</code>; square <code>n a h</code>; for <code>0 &le; h &le; a</code>. The holes are sized so a fully open edge passes \
         <code>Q_nom</code> at <code>dp_nom</code> under the machine's orifice law <code>Q = Cd A sqrt(2/&rho;) &Delta;p/(&Delta;p&sup2; + &Delta;p_t&sup2;)^(1/4)</code>: \
         at full command <code>Q = Q_nom sqrt(&Delta;p/&Delta;p_nom)</code> per edge (turbulent range). \
         Stroke <code>x_max = u + a</code>.</p>\
         <h3>E01H flow limit</h3><p>A variable orifice in series with each edge whose area is \
         <code>A_lim = Q_max(&Delta;p) / (Cd sqrt(2/&rho;) |&Delta;p| / (&Delta;p&sup2; + &Delta;p_t&sup2;)^(1/4))</code>, \
         <code>Q_max</code> interpolated linearly in the table <code>flow_limit.*</code> (no limit below its first breakpoint, the last value beyond). \
         The area sent is <code>min(A_holes, A_lim) + A_leak</code>, so the flow through an edge is \
         <code>min(Q_holes, Q_max(&Delta;p))</code> plus the laminar leakage <code>G &Delta;p</code> \
         (<code>A_leak = G (&Delta;p&sup2; + &Delta;p_t&sup2;)^(1/4) sqrt(&rho;/2)/Cd</code>).</p>\
         <p>The machine owns the chambers and computes the flows from the four areas with its own pressures; the outputs <code>Q_*</code> \
         are the same law at this FMU's input pressures (for use on fixed loads).</p>"
            .into()
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        let q = D1fbParams::read(p, "");
        let cmd = command_type(q.command_type)
            .ok_or("command.type must be 1 (signal) or 2 (solenoid current)")?;
        let shape = HoleShape::from_code(q.hole_shape)
            .ok_or("metering.hole_shape must be 1 (circular) or 2 (square)")?;
        let (cd, rho, dp_t) = (q.fluid.cd, q.fluid.rho, q.fluid.dp_t);
        let area_full = q.q_nom / orifice_factor(q.dp_nom, cd, rho, dp_t);
        let hole_size = shape.size_for_area(area_full, q.holes);
        let overlap = q.overlap;
        let stroke = overlap + hole_size;
        let (limit_dp, limit_q) = q.limit.table();
        let d = D1fb {
            x_start: if q.x_start.abs() <= 1.0 {
                Some(q.x_start)
            } else {
                None
            },
            command_type: cmd,
            deadband: q.deadband,
            omega: std::f64::consts::TAU * q.f_n,
            zeta: q.zeta,
            shape,
            holes: q.holes,
            hole_size,
            overlap,
            stroke,
            q_nom: q.q_nom,
            dp_nom: q.dp_nom,
            limit_dp,
            limit_q,
            leak: q.leak,
            cd,
            rho,
            dp_t,
        };
        if stroke <= 0.0 {
            return Err(format!(
                "metering.overlap ({:.3} mm) is an underlap larger than the hole size ({:.3} mm): the spool would have no stroke",
                overlap * 1e3,
                hole_size * 1e3
            ));
        }
        for i in 1..N_LIMIT {
            if limit_dp[i] <= limit_dp[i - 1] {
                return Err(format!(
                    "flow_limit.dp_{} ({:.2} bar) must be above flow_limit.dp_{} ({:.2} bar): the breakpoints must increase",
                    i + 1,
                    limit_dp[i] * 1e-5,
                    i,
                    limit_dp[i - 1] * 1e-5
                ));
            }
        }
        Ok(d)
    }

    fn calculated(&self) -> Vec<f64> {
        vec![
            self.shape
                .open_area(self.holes, self.hole_size, self.hole_size),
            self.hole_size,
            self.stroke,
            self.opening_threshold(),
        ]
    }

    fn init(&self, u: &[f64], x: &mut [f64]) {
        x[0] = match self.x_start {
            Some(f) => f * self.stroke,
            None => self.target(u[U_CMD]),
        };
        x[1] = 0.0;
    }

    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        let w = self.omega;
        dx[0] = x[1];
        dx[1] = w * w * (self.target(u[U_CMD]) - x[0]) - 2.0 * self.zeta * w * x[1];
    }

    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]) {
        let e = self.edges(u, x[0]);
        y[..4].copy_from_slice(&e.areas);
        y[4] = e.q[0] - e.q[1];
        y[5] = e.q[2] - e.q[3];
        y[6] = e.q[0] + e.q[2];
        y[7] = e.q[1] + e.q[3];
        y[8] = x[0];
        y[9] = x[1];
        y[10] = self.target(u[U_CMD]);
        y[11] = e.q.iter().zip(e.dp.iter()).map(|(q, dp)| q * dp).sum();
    }

    fn state_scale(&self, i: usize) -> f64 {
        if i == 0 {
            self.stroke
        } else {
            self.stroke * self.omega
        }
    }
}
