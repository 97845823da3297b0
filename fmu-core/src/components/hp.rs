//! `controller_hp`: the HP hydraulic proportional displacement control of
//! the V12/V14 motors (thesis 6.3), as its own FMU.
//!
//! The pilot pressure at X5 (over case pressure) acts on the pilot piston of
//! a servo spool (area `A_x`) against a feedback spring whose other end a
//! lever of ratio `r` moves with the setting piston: spring force
//! `F_fb = max(0, F_pre + k_fb (y + r x_p))`, `y` the spool travel from its
//! metering null (positive: P->A opens), `x_p` the setting piston's travel
//! from its max-displacement position (the machine's
//! `setting_piston_A.position`). P->A feeds the destroking setting chamber,
//! A->T vents it (the machine's system-pressure face then strokes back up).
//!
//! Static characteristic: at rest with the spool at its null, `(p_X - p_T)
//! A_x = F_pre + k_fb r x_p`, so the piston (and about proportionally the
//! displacement) stays at maximum until the threshold `p_th = F_pre / A_x`
//! and travels its full stroke `s_p` over the modulating range
//! `dp_mod = k_fb r s_p / A_x`. Both are parameters; preload and rate
//! follow from them (calculated parameters).

use crate::components::framework::{Component, ParamValues};
use crate::components::metering::{leak_area, stop_contact, stop_energy, FluidParams, StopParams};
use crate::params::{declare_params, ParamSpec, Provenance};
use crate::registry::{real_inputs, real_outputs, VarSpec};

const G_CTRL: &str = "threshold and modulating range";
const G_SPOOL: &str = "servo spool and feedback";
const G_METER: &str = "metering edges";
const G_FLUID: &str = "fluid (as in the machine's setting chamber) and leakage";
const G_STOP: &str = "spool end stops";

/// Index of each input in `u`.
pub const U_PILOT: usize = 0;
pub const U_SUP: usize = 1;
pub const U_TANK: usize = 2;
pub const U_CHAMBER: usize = 3;
pub const U_PISTON: usize = 4;

#[derive(Debug, Clone)]
pub struct Hp {
    /// Pilot piston area [m2].
    pub a_x: f64,
    /// Threshold pilot pressure over case [Pa].
    pub p_th: f64,
    /// Modulating pressure range [Pa].
    pub p_range: f64,
    /// Feedback lever ratio (spring travel per piston travel).
    pub ratio: f64,
    /// Setting piston travel from max to min displacement [m].
    pub piston_stroke: f64,
    /// Feedback spring preload at null and max displacement [N] (derived).
    pub f_pre: f64,
    /// Feedback spring rate [N/m] (derived).
    pub k_fb: f64,
    pub mass: f64,
    pub damping: f64,
    /// Spool travel from null to either stop [m].
    pub stroke: f64,
    pub w_pa: f64,
    pub w_at: f64,
    pub overlap: f64,
    pub area_max: f64,
    pub leak: f64,
    pub cd: f64,
    pub rho: f64,
    pub dp_t: f64,
    pub k_stop: f64,
    pub c_stop: f64,
    pub x_start: Option<f64>,
}

impl Hp {
    /// Pilot force on the spool [N].
    pub fn pilot_force(&self, u: &[f64]) -> f64 {
        (u[U_PILOT] - u[U_TANK]) * self.a_x
    }

    /// Feedback spring force [N] (pushes the spool towards A->T).
    pub fn feedback_force(&self, y: f64, x_p: f64) -> f64 {
        (self.f_pre + self.k_fb * (y + self.ratio * x_p)).max(0.0)
    }

    /// Net force on the spool [N], positive towards opening P->A, and the
    /// power dissipated by the stop contact [W].
    pub fn force(&self, u: &[f64], y: f64, v: f64) -> (f64, f64) {
        let (stop, stop_loss) =
            stop_contact(y, v, -self.stroke, self.stroke, self.k_stop, self.c_stop);
        (
            self.pilot_force(u) - self.feedback_force(y, u[U_PISTON]) - self.damping * v + stop,
            stop_loss,
        )
    }

    /// Geometric open areas (P->A, A->T) at spool travel `y`.
    pub fn areas_geo(&self, y: f64) -> (f64, f64) {
        let pa = (self.w_pa * (y - self.overlap)).clamp(0.0, self.area_max);
        let at = (self.w_at * (-y - self.overlap)).clamp(0.0, self.area_max);
        (pa, at)
    }

    /// Setting piston travel [m] the static characteristic asks for at the
    /// given pilot and case pressures.
    pub fn piston_target(&self, u: &[f64]) -> f64 {
        ((u[U_PILOT] - u[U_TANK] - self.p_th) / self.p_range).clamp(0.0, 1.0) * self.piston_stroke
    }

    /// Spool travel at rest for held inputs (the net force falls with `y`).
    pub fn equilibrium(&self, u: &[f64]) -> f64 {
        let f_max = self.pilot_force(u).abs() + self.feedback_force(0.0, u[U_PISTON]) + 1e3;
        let d = f_max / self.k_stop + self.stroke + 1e-6;
        let (mut lo, mut hi) = (-d, d);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.force(u, mid, 0.0).0 > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

declare_params! {
    /// The HP control's parameters as the description file gives them.
    pub struct HpParams {
        p_th: "control.p_threshold", "Pa", G_CTRL, "Threshold pilot pressure (over case): below it the motor stays at maximum displacement".range(1e5, 1e8);
        p_range: "control.p_range", "Pa", G_CTRL, "Modulating pressure range: the pilot pressure rise over which the displacement falls from maximum to minimum".range(1e5, 1e8);
        pilot_d: "pilot.d", "m", G_SPOOL, "Diameter of the pilot piston under the X5 pressure".range(1e-3, 0.05);
        ratio: "feedback.ratio", "1", G_SPOOL, "Feedback lever ratio: spring travel per setting piston travel".range(1e-3, 10.0);
        piston_stroke: "feedback.piston_stroke", "m", G_SPOOL, "Setting piston travel from maximum to minimum displacement (the machine's setting_piston_A.stroke)".range(1e-3, 0.5);
        mass: "spool.mass", "kg", G_SPOOL, "Moving mass: spool, pilot piston and a third of the spring".range(1e-4, 10.0);
        damping: "spool.damping", "N.s/m", G_SPOOL, "Viscous damping of the spool".range(0.0, 1e5).tunable();
        stroke: "spool.stroke", "m", G_SPOOL, "Spool travel from the metering null to either stop".range(1e-5, 0.02);
        x_start: "spool.x_start", "m", G_SPOOL, "Spool travel at the start time, must lie between -spool.stroke and spool.stroke; below -1 m: at rest in equilibrium with the start inputs".range(-2.0, 0.02).default(-2.0, Provenance::Assumed, "start at rest in equilibrium");
        w_pa: "metering.w_PA", "m", G_METER, "Area gradient of the P->A edge".range(1e-5, 1.0);
        w_at: "metering.w_AT", "m", G_METER, "Area gradient of the A->T edge".range(1e-5, 1.0);
        overlap: "metering.overlap", "m", G_METER, "Overlap of each edge at the null (0: zero lap, negative: underlap)".range(-1e-3, 1e-3);
        area_max: "metering.area_max", "m2", G_METER, "Largest open area of an edge".range(1e-9, 1e-2);
        leak: "leak.conductance", "m3/(s.Pa)", G_FLUID, "Laminar leakage conductance over each land".range(0.0, 1e-9);
        fluid: FluidParams(G_FLUID);
        stop: StopParams(G_STOP, 1e3, "a third of critical for the default mass and stiffness");
    }
}

impl Component for Hp {
    const KIND: &'static str = "controller_hp";

    fn params() -> Vec<ParamSpec> {
        HpParams::specs("")
    }

    fn inputs() -> Vec<VarSpec> {
        let p = (-1e5, 1e9);
        real_inputs![
            "p_pilot", "Pa", 1e5, p, "Pilot pressure at port X5 (absolute)";
            "p_supply", "Pa", 1e5, p, "Servo supply pressure at P (absolute; the motor's high pressure)";
            "p_tank", "Pa", 1e5, p, "Case (tank) pressure at T, also behind the pilot piston (absolute)";
            "p_A", "Pa", 1e5, p, "Setting chamber pressure (the machine's chamber_A.pressure), for the leakage; below 0 taken as 0";
            "x_piston", "m", 0.0, (-1.0, 1.0), "Setting piston travel from its max-displacement position (the machine's setting_piston_A.position)";
        ]
    }

    fn outputs() -> Vec<VarSpec> {
        let pr = &["p_supply", "p_tank", "p_A"];
        let pilot = &["p_pilot", "p_tank"];
        real_outputs![
            "valve.area_PA", "m2", "Open area P->A into the destroking setting chamber (metering plus leakage equivalent); to the machine's valve.area_PA", pr;
            "valve.area_AT", "m2", "Open area A->T from the setting chamber; to the machine's valve.area_AT", pr;
            "spool.position", "m", "Spool travel from the metering null (positive: P->A open)", &[];
            "spool.velocity", "m/s", "Spool velocity", &[];
            "force.pilot", "N", "Pilot force (p_pilot - p_tank) A_x", pilot;
            "force.feedback", "N", "Feedback spring force max(0, F_pre + k_fb (y + r x_piston))", &["x_piston"];
            "control.piston_target", "m", "Setting piston travel of the static characteristic at the pilot pressure, clamp((p_pilot - p_tank - p_th)/dp_mod, 0, 1) s_p", pilot;
            "power.loss", "W", "Power dissipated by the spool damping and the stop contact", &[];
            "energy.stored", "J", "Kinetic energy of the spool plus the energy of the feedback spring and the stop contact", &["x_piston"];
        ]
    }

    /// The spool starts at rest in equilibrium: pilot force (p_pilot - p_tank) A_x against the feedback spring at x_piston.
    fn init_inputs() -> Vec<&'static str> {
        vec!["p_pilot", "p_tank", "x_piston"]
    }

    fn calculated_params() -> Vec<VarSpec> {
        real_outputs![
            "pilot.area", "m2", "Pilot piston area A_x = pi d^2 / 4", &[];
            "feedback.preload", "N", "Feedback spring preload at null and max displacement, F_pre = p_th A_x", &[];
            "feedback.k", "N/m", "Feedback spring rate, k_fb = dp_mod A_x / (r s_p)", &[];
            "control.p_end", "Pa", "Pilot pressure (over case) at which minimum displacement is reached, p_th + dp_mod", &[];
        ]
    }

    fn n_states() -> usize {
        2
    }

    fn equations_html() -> String {
        "<h2>Equations</h2>\
         <p>Servo spool travel <code>y</code> from its metering null, positive towards opening P&rarr;A (into the destroking setting chamber): \
         <code>m y&#776; = (p_X - p_T) A_x - max(0, F_pre + k_fb (y + r x_p)) - c y&#775; + F_stop</code>, <code>A_x = &pi; d&sup2;/4</code>, \
         <code>x_p</code> the setting piston travel from maximum displacement (input <code>x_piston</code>), <code>r</code> the feedback lever ratio.</p>\
         <h3>Threshold and modulating range</h3><p>At rest at the null, <code>(p_X - p_T) A_x = F_pre + k_fb r x_p</code>. With \
         <code>F_pre = p_th A_x</code> and <code>k_fb = &Delta;p_mod A_x / (r s_p)</code> (calculated parameters), the piston stays at \
         <code>x_p = 0</code> (maximum displacement) until <code>p_X - p_T = p_th</code>, travels <code>x_p = s_p (p_X - p_T - p_th)/&Delta;p_mod</code>, \
         and rests on its minimum stop from <code>p_th + &Delta;p_mod</code>. The displacement follows the machine's geometry of <code>x_p</code> \
         (about proportional for the V14 pin mechanism). The spool's overlap <code>u</code> adds a static offset of about <code>k_fb u / A_x</code>.</p>\
         <h3>Metering</h3><p><code>A_PA = min(A_max, w_PA max(0, y - u)) + A_leak(p_P - p_A)</code>, \
         <code>A_AT = min(A_max, w_AT max(0, -y - u)) + A_leak(p_A - p_T)</code>, <code>A_leak</code> the area giving the laminar leakage \
         <code>G &Delta;p</code> under the machine's orifice law. Steady flow forces on this small servo spool are neglected.</p>\
         <h3>Energy</h3><p><code>power.loss = c y&#775;&sup2;</code> (+ stop damping); <code>energy.stored = m y&#775;&sup2;/2 + F_fb&sup2;/(2 k_fb)</code> \
         (+ stop contact). The feedback spring is also worked by the lever.</p>"
            .into()
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        let q = HpParams::read(p, "");
        let a_x = std::f64::consts::PI * q.pilot_d * q.pilot_d / 4.0;
        let h = Hp {
            a_x,
            p_th: q.p_th,
            p_range: q.p_range,
            ratio: q.ratio,
            piston_stroke: q.piston_stroke,
            f_pre: q.p_th * a_x,
            k_fb: q.p_range * a_x / (q.ratio * q.piston_stroke),
            mass: q.mass,
            damping: q.damping,
            stroke: q.stroke,
            w_pa: q.w_pa,
            w_at: q.w_at,
            overlap: q.overlap,
            area_max: q.area_max,
            leak: q.leak,
            cd: q.fluid.cd,
            rho: q.fluid.rho,
            dp_t: q.fluid.dp_t,
            k_stop: q.stop.stiffness,
            c_stop: q.stop.damping,
            x_start: if q.x_start >= -1.0 {
                Some(q.x_start)
            } else {
                None
            },
        };
        if h.overlap >= h.stroke {
            return Err(format!(
                "metering.overlap ({:.3} mm) must be below spool.stroke ({:.3} mm): the edges could never open",
                h.overlap * 1e3,
                h.stroke * 1e3
            ));
        }
        if let Some(x) = h.x_start {
            if x.abs() > h.stroke {
                return Err(format!(
                    "spool.x_start ({:.3} mm) must lie within the stroke (-{s:.3} .. {s:.3} mm)",
                    x * 1e3,
                    s = h.stroke * 1e3
                ));
            }
        }
        Ok(h)
    }

    fn calculated(&self) -> Vec<f64> {
        vec![self.a_x, self.f_pre, self.k_fb, self.p_th + self.p_range]
    }

    fn init(&self, u: &[f64], x: &mut [f64]) {
        x[0] = self.x_start.unwrap_or_else(|| self.equilibrium(u));
        x[1] = 0.0;
    }

    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        dx[0] = x[1];
        dx[1] = self.force(u, x[0], x[1]).0 / self.mass;
    }

    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]) {
        let (ys, v) = (x[0], x[1]);
        let (a_pa, a_at) = self.areas_geo(ys);
        let p_a = u[U_CHAMBER].max(0.0);
        let (_, stop_loss) =
            stop_contact(ys, v, -self.stroke, self.stroke, self.k_stop, self.c_stop);
        let f_fb = self.feedback_force(ys, u[U_PISTON]);
        y[0] = a_pa + leak_area(self.leak, u[U_SUP] - p_a, self.cd, self.rho, self.dp_t);
        y[1] = a_at + leak_area(self.leak, p_a - u[U_TANK], self.cd, self.rho, self.dp_t);
        y[2] = ys;
        y[3] = v;
        y[4] = self.pilot_force(u);
        y[5] = f_fb;
        y[6] = self.piston_target(u);
        y[7] = self.damping * v * v + stop_loss;
        y[8] = 0.5 * self.mass * v * v
            + 0.5 * f_fb * f_fb / self.k_fb
            + stop_energy(ys, -self.stroke, self.stroke, self.k_stop);
    }

    fn state_scale(&self, i: usize) -> f64 {
        if i == 0 {
            self.stroke
        } else {
            self.stroke * 100.0
        }
    }
}
