//! `controller_mmc`: the MMC constant-pressure (remote pressure) compensator
//! of the PVplus pumps (thesis 6.1), as its own FMU.
//!
//! The spool (position `x` from its neutral stop, positive towards opening
//! P->A) carries system pressure on its measuring face (area `A_s`) and the
//! spring-chamber pressure on the other face. The spring chamber is fed from
//! P through the spool's pilot orifice and limited by the (ideal) remote
//! pilot stage to `p_ref - dp`, so `p_spring = min(p_sys, max(p_ref - dp,
//! p_tank))`. A small spring (rate `k1`, preload `F1` at the neutral stop)
//! holds the spool at neutral; at the control position `x_c` it meets the
//! second, larger spring (`k2`).
//!
//! Control position from the force balance at it (thesis 6.1: "the distance
//! the spool has to move before it comes into the control position
//! determines the pressure differential"): with the spool at rest at `x_c`
//! and `p_sys = p_ref`, `(p_sys - p_spring) A_s = dp A_s = F1 + k1 x_c`, so
//! `x_c = (dp A_s - F1) / k1`. The spool leaves the neutral stop at
//! `p_sys = p_ref - dp + F1/A_s` and reaches `x_c` at `p_sys = p_ref`; beyond,
//! each bar moves it by `A_s / (k1 + k2)` per Pa.
//!
//! Metering (outputs, to the machine's `valve.*` inputs): the P->A edge opens
//! at `x_c + u` (u: overlap, negative = underlap), the A->T edge closes at
//! `x_c - u`; area = gradient x opening, capped by the port area, plus the
//! equivalent area of the laminar clearance leakage over the lands.

use crate::components::framework::{Component, ParamValues};
use crate::components::metering::{leak_area, stop_contact, stop_energy, FluidParams, StopParams};
use crate::params::{declare_params, ParamSpec, Provenance};
use crate::registry::{real_inputs, real_outputs, VarSpec};
use crate::sim::NEVENT;

const G_SPOOL: &str = "spool";
const G_SPRING: &str = "springs and differential pressure";
const G_METER: &str = "metering edges";
const G_LEAK: &str = "spool leakage and flow forces";
const G_FLUID: &str = "fluid (as in the machine's setting chamber)";
const G_STOP: &str = "spool end stops";

/// Index of each input in `u`.
pub const U_SYS: usize = 0;
pub const U_REF: usize = 1;
pub const U_TANK: usize = 2;
pub const U_CHAMBER: usize = 3;

#[derive(Debug, Clone)]
pub struct Mmc {
    /// Measuring area of the spool [m2].
    pub a_s: f64,
    pub mass: f64,
    /// Viscous damping of the spool, the clearance shear plus
    /// `spool.damping` [N.s/m].
    pub damping: f64,
    /// Its clearance-shear part, `mu pi d L / h` [N.s/m].
    pub damping_shear: f64,
    /// Its damping-orifice part, `A_s^2 128 mu l / (pi d_o^4)` [N.s/m].
    pub damping_orifice: f64,
    /// Travel from the neutral stop to the far stop [m].
    pub stroke: f64,
    pub k1: f64,
    /// Preload of spring 1 at the neutral stop [N].
    pub f1: f64,
    pub k2: f64,
    /// Differential pressure [Pa].
    pub dp: f64,
    /// Control position (derived) [m].
    pub x_c: f64,
    pub w_pa: f64,
    pub w_at: f64,
    pub overlap: f64,
    pub area_max: f64,
    /// Laminar leakage conductance of each land [m3/(s.Pa)].
    pub leak: f64,
    pub cos_jet: f64,
    pub flow_force_scale: f64,
    /// Damping length of the transient flow force of the P->A edge [m]
    /// (positive: the force opposes the spool velocity).
    pub damping_length_pa: f64,
    /// The same of the A->T edge [m].
    pub damping_length_at: f64,
    pub cd: f64,
    pub rho: f64,
    pub dp_t: f64,
    pub k_stop: f64,
    pub c_stop: f64,
    pub x_start: Option<f64>,
}

/// Forces on the spool at one instant [N], positive towards opening P->A.
#[derive(Debug, Clone, Copy, Default)]
pub struct SpoolForces {
    pub p_spring: f64,
    pub hydraulic: f64,
    pub spring: f64,
    pub damping: f64,
    /// Steady plus transient flow force.
    pub flow: f64,
    /// Its transient part, `-rho L_d dQ/dt` at the spool velocity.
    pub flow_transient: f64,
    pub stop: f64,
    /// Dissipated power of the stop contact damping [W].
    pub stop_loss: f64,
    pub area_pa_geo: f64,
    pub area_at_geo: f64,
}

impl SpoolForces {
    pub fn total(&self) -> f64 {
        self.hydraulic + self.spring + self.damping + self.flow + self.stop
    }
}

impl Mmc {
    /// Number of the MMC's outputs (the length of the `y` that
    /// [`Component::outputs_at`] fills).
    pub const N_OUTPUTS: usize = 13;
    /// Spring-chamber pressure: fed from P, limited to `p_ref - dp` by the
    /// pilot stage, never below tank.
    pub fn p_spring(&self, u: &[f64]) -> f64 {
        u[U_SYS].min((u[U_REF] - self.dp).max(u[U_TANK]))
    }

    /// Geometric open areas (P->A, A->T) at spool position `x`.
    pub fn areas_geo(&self, x: f64) -> (f64, f64) {
        let pa = (self.w_pa * (x - self.x_c - self.overlap)).clamp(0.0, self.area_max);
        let at = (self.w_at * (self.x_c - self.overlap - x)).clamp(0.0, self.area_max);
        (pa, at)
    }

    /// Equivalent orifice area of the laminar leakage `leak * dp` under the
    /// machine's orifice law.
    pub fn leak_area(&self, dp: f64) -> f64 {
        leak_area(self.leak, dp, self.cd, self.rho, self.dp_t)
    }

    /// Spring force (both springs), towards neutral as a negative number.
    pub fn spring_force(&self, x: f64) -> f64 {
        let mut f = -(self.f1 + self.k1 * x);
        if x > self.x_c {
            f -= self.k2 * (x - self.x_c);
        }
        f
    }

    pub fn forces(&self, u: &[f64], x: f64, v: f64) -> SpoolForces {
        let p_spring = self.p_spring(u);
        let (a_pa, a_at) = self.areas_geo(x);
        let two_cd_cos = 2.0 * self.cd * self.cos_jet * self.flow_force_scale;
        // Steady (Bernoulli) flow forces tend to close each open edge.
        let p_a = u[U_CHAMBER].max(0.0);
        let f_pa = -two_cd_cos * a_pa * (u[U_SYS] - p_a).abs();
        let f_at = two_cd_cos * a_at * (p_a - u[U_TANK]).abs();
        let f_tr = -self.transient_damping(u, x) * v;
        let (stop, stop_loss) = stop_contact(x, v, 0.0, self.stroke, self.k_stop, self.c_stop);
        SpoolForces {
            p_spring,
            hydraulic: (u[U_SYS] - p_spring) * self.a_s,
            spring: self.spring_force(x),
            damping: -self.damping * v,
            flow: f_pa + f_at + f_tr,
            flow_transient: f_tr,
            stop,
            stop_loss,
            area_pa_geo: a_pa,
            area_at_geo: a_at,
        }
    }

    /// Damping coefficient of the transient flow forces at spool position
    /// `x` [N.s/m] (negative: the forces feed the motion): an edge inside
    /// its metering range passes `Q = Cd A sqrt(2/rho) dp / (dp^2 +
    /// dp_t^2)^(1/4)` (the machine's orifice law), so a spool velocity `v`
    /// changes it at `dQ/dt = Cd w v sqrt(2/rho) |dp| / (dp^2 +
    /// dp_t^2)^(1/4)` (the pressures held); the oil column of length `L`
    /// between the edge and its port, accelerated, pushes the spool with
    /// `rho L |dQ/dt|` against the velocity when the oil flows towards the
    /// edge (out of the annulus: `L > 0`) and with it when the oil enters
    /// the annulus through the edge (`L < 0`). Per edge:
    /// `c = rho L Cd w sqrt(2/rho) |dp| / (dp^2 + dp_t^2)^(1/4)`.
    pub fn transient_damping(&self, u: &[f64], x: f64) -> f64 {
        if self.damping_length_pa == 0.0 && self.damping_length_at == 0.0 {
            return 0.0;
        }
        let (a_pa, a_at) = self.areas_geo(x);
        let p_a = u[U_CHAMBER].max(0.0);
        let edge = |a: f64, w: f64, dp: f64| {
            if a > 0.0 && a < self.area_max {
                let dpt2 = self.dp_t * self.dp_t;
                w * dp.abs() / (dp * dp + dpt2).sqrt().sqrt()
            } else {
                0.0
            }
        };
        let g = self.damping_length_pa * edge(a_pa, self.w_pa, u[U_SYS] - p_a)
            + self.damping_length_at * edge(a_at, self.w_at, p_a - u[U_TANK]);
        self.rho * self.cd * (2.0 / self.rho).sqrt() * g
    }

    /// Potential energy of the springs and the stop contact [J].
    pub fn potential(&self, x: f64) -> f64 {
        let s1 = self.f1 + self.k1 * x;
        let mut e = 0.5 * s1 * s1 / self.k1;
        if x > self.x_c {
            e += 0.5 * self.k2 * (x - self.x_c).powi(2);
        }
        e + stop_energy(x, 0.0, self.stroke, self.k_stop)
    }

    /// Static offset of the regulated pressure above `p_ref` with the spool
    /// at the opening point of P->A, `(k1 + k2) u / A_s` [Pa].
    pub fn regulation_offset(&self) -> f64 {
        (self.k1 + self.k2) * self.overlap.max(0.0) / self.a_s
    }

    /// Pressure rise from the opening point of P->A to full travel [Pa].
    pub fn p_band(&self) -> f64 {
        (self.k1 + self.k2) * (self.stroke - self.x_c - self.overlap) / self.a_s
    }

    /// Spool position at rest for held inputs (bisection on the static force,
    /// which the stops make positive below and negative above the travel).
    pub fn equilibrium(&self, u: &[f64]) -> f64 {
        let f_max = (u[U_SYS].abs() + u[U_REF].abs()) * self.a_s + self.f1 + 1e3;
        let d = f_max / self.k_stop + 1e-6;
        let (mut lo, mut hi) = (-d, self.stroke + d);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.forces(u, mid, 0.0).total() > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

declare_params! {
    /// The MMC's parameters as the description file gives them.
    pub struct MmcParams {
        d: "spool.d", "m", G_SPOOL, "Spool diameter (measuring face under system pressure)".range(1e-3, 0.1);
        mass: "spool.mass", "kg", G_SPOOL, "Moving mass: spool plus a third of the spring masses".range(1e-4, 10.0);
        damping: "spool.damping", "N.s/m", G_SPOOL, "Viscous damping of the spool beyond the shear in its clearance (spool.damping_shear) and its damping orifice (spool.damping_orifice)".range(0.0, 1e5).tunable();
        stroke: "spool.stroke", "m", G_SPOOL, "Spool travel from the neutral stop to the far stop".range(1e-4, 0.05);
        x_start: "spool.x_start", "m", G_SPOOL, "Spool position at the start time, at most spool.stroke; negative: at rest in equilibrium with the start inputs".range(-1e-3, 0.05).default(-1e-3, Provenance::Assumed, "start at rest in equilibrium");
        k1: "spring1.k", "N/m", G_SPRING, "Rate of the small spring (acts over the whole travel)".range(1.0, 1e8);
        f1: "spring1.preload", "N", G_SPRING, "Force of the small spring at the neutral stop".range(0.0, 1e5);
        k2: "spring2.k", "N/m", G_SPRING, "Rate of the larger spring, reached at the control position".range(0.0, 1e9);
        dp: "control.dp", "Pa", G_SPRING, "Differential pressure across the spool at the control position (sets the control position)".range(1e5, 1e7);
        w_pa: "metering.w_PA", "m", G_METER, "Area gradient of the P->A edge (open area per spool travel)".range(1e-5, 1.0);
        w_at: "metering.w_AT", "m", G_METER, "Area gradient of the A->T edge".range(1e-5, 1.0);
        overlap: "metering.overlap", "m", G_METER, "Overlap of each edge at the control position (negative: underlap, 0: zero lap)".range(-1e-3, 1e-3);
        area_max: "metering.area_max", "m2", G_METER, "Largest open area of an edge (port bore)".range(1e-8, 1e-2);
        leak: "leak.conductance", "m3/(s.Pa)", G_LEAK, "Laminar leakage conductance over each land (P->A and A->T), pi d c^3 / (12 mu L)".range(0.0, 1e-9);
        jet_angle: "flow_force.jet_angle", "rad", G_LEAK, "Jet angle of the steady flow force at the metering edges".range(0.0, std::f64::consts::FRAC_PI_2);
        flow_force_scale: "flow_force.scale", "1", G_LEAK, "Scaling factor of the steady flow forces (0: off)".range(0.0, 3.0).tunable().default(1.0, Provenance::Assumed, "no scaling");
        fluid: FluidParams(G_FLUID);
        stop: StopParams(G_STOP, 3e3, "about critical for the default mass and stiffness");
        land_length: "spool.land_length", "m", G_SPOOL, "Length of the spool lands sliding in the bore (the length of the sheared clearance)".range(0.0, 0.5).default(24e-3, Provenance::Assumed, "three fifths of a 40 mm spool");
        orifice_d: "damping_orifice.d", "m", G_SPOOL, "Diameter of the damping bore through which the spring chamber exchanges the oil the spool displaces with the pilot line (0: none)".range(0.0, 5e-3).default(0.0, Provenance::Assumed, "no damping bore");
        orifice_l: "damping_orifice.length", "m", G_SPOOL, "Length of the damping bore (laminar: Hagen-Poiseuille)".range(1e-4, 0.05).default(5e-3, Provenance::Assumed, "a short bore");
        clearance: "spool.clearance", "m", G_SPOOL, "Radial clearance between the lands and the bore".range(1e-7, 1e-3).default(8e-6, Provenance::Assumed, "a fine spool fit");
        damping_length_pa: "flow_force.damping_length_PA", "m", G_LEAK, "Damping length of the transient flow force of the P->A edge: the axial length of the oil column in the spool annulus between the edge and the port it flows to; negative where the oil enters the annulus through the edge (the force then feeds the spool motion), positive where it flows towards the edge (it damps); 0: off".range(-0.1, 0.1).default(0.0, Provenance::Assumed, "transient flow forces off");
        damping_length_at: "flow_force.damping_length_AT", "m", G_LEAK, "Damping length of the transient flow force of the A->T edge (as flow_force.damping_length_PA; the oil leaving the annulus through the edge: positive, it damps)".range(-0.1, 0.1).default(0.0, Provenance::Assumed, "transient flow forces off");
        mu: "fluid.mu", "Pa.s", G_FLUID, "Dynamic viscosity of the oil in the spool clearance".range(1e-4, 10.0).default(0.04, Provenance::Assumed, "ISO VG 46 at 40 C (46 mm2/s, 870 kg/m3)");
    }
}

impl Component for Mmc {
    const KIND: &'static str = "controller_mmc";

    fn params() -> Vec<ParamSpec> {
        MmcParams::specs("")
    }

    fn inputs() -> Vec<VarSpec> {
        let p = (0.0, 1e9);
        real_inputs![
            "p_sys", "Pa", 1e5, p, "System pressure at the pump outlet (absolute), on the measuring face and at port P";
            "p_ref", "Pa", 200e5, p, "Pressure setting (absolute): the system pressure at which the spool reaches the control position";
            "p_tank", "Pa", 1e5, p, "Tank pressure at port T (absolute)";
            "p_A", "Pa", 1e5, (-1e5, 1e9), "Setting chamber pressure at port A (the machine's chamber_A.pressure), for the flow forces and the leakage; \
                values below 0 (a machine's emptied chamber can report a few Pa below zero) are taken as 0";
        ]
    }

    fn outputs() -> Vec<VarSpec> {
        let pr = &["p_sys", "p_A", "p_tank"];
        let spring = &["p_sys", "p_ref", "p_tank"];
        real_outputs![
            "valve.area_PA", "m2", "Open area P->A into the setting chamber (metering plus leakage equivalent); to the machine's valve.area_PA", pr;
            "valve.area_AT", "m2", "Open area A->T from the setting chamber (metering plus leakage equivalent); to the machine's valve.area_AT", pr;
            "spool.position", "m", "Spool travel from the neutral stop", &[];
            "spool.velocity", "m/s", "Spool velocity", &[];
            "spool.opening_PA", "m", "Opening of the P->A edge (negative: A->T side, overlap subtracted)", &[];
            "p_spring", "Pa", "Spring-chamber pressure, min(p_sys, max(p_ref - dp, p_tank))", spring;
            "force.hydraulic", "N", "Pressure force on the spool, (p_sys - p_spring) A_s", spring;
            "force.spring", "N", "Force of the two springs (negative: towards neutral)", &[];
            "force.flow", "N", "Steady flow force of the metering edges", pr;
            "power.loss", "W", "Power dissipated by the spool damping and the stop contact", &[];
            "energy.stored", "J", "Kinetic energy of the spool plus the energy of the springs and the stop contact", &[];
            "power.hydraulic", "W", "Power of the pressure and flow forces on the spool, (force.hydraulic + force.flow) v",
                &["p_sys", "p_ref", "p_tank", "p_A"];
            "force.flow_transient", "N", "Transient flow force of the metering edges (part of force.flow), -rho L_d dQ/dt at the spool velocity", pr;
        ]
    }

    /// The spool starts at rest in equilibrium: the pressure force (p_sys, the spring chamber from p_ref and p_tank) against the springs and the flow forces (p_sys, p_A, p_tank).
    fn init_inputs() -> Vec<&'static str> {
        vec!["p_sys", "p_ref", "p_tank", "p_A"]
    }

    fn calculated_params() -> Vec<VarSpec> {
        real_outputs![
            "spool.area", "m2", "Measuring area A_s = pi d^2 / 4", &[];
            "spool.x_control", "m", "Control position: travel to the second spring, x_c = (dp A_s - F1) / k1", &[];
            "control.regulation_offset", "Pa", "Static offset of the regulated pressure above p_ref at the opening point of P->A, (k1 + k2) u / A_s", &[];
            "control.p_band", "Pa", "Pressure rise from the opening point of P->A to full spool travel, (k1 + k2)(stroke - x_c - u) / A_s", &[];
            "spool.damping_shear", "N.s/m", "Viscous damping of the shear in the spool clearance, mu pi d L / h (fluid.mu, spool.d, spool.land_length, spool.clearance)", &[];
            "spool.damping_orifice", "N.s/m", "Viscous damping of the spring chamber's damping bore: the spool displaces A_s v through it, laminar, so A_s^2 128 mu l / (pi d^4) (damping_orifice.d, .length, fluid.mu)", &[];
            "spool.damping_total", "N.s/m", "Viscous damping of the spool: spool.damping_shear + spool.damping_orifice + spool.damping", &[];
        ]
    }

    fn n_states() -> usize {
        2
    }

    fn equations_html() -> String {
        "<h2>Equations</h2>\
         <p>Spool position <code>x</code> from the neutral stop, positive towards opening P&rarr;A. \
         <code>m x&#776; = (p_sys - p_spring) A_s - F1 - k1 x - k2 max(0, x - x_c) - c x&#775; + F_flow + F_stop</code>, \
         <code>A_s = &pi; d&sup2;/4</code>. Damping <code>c = &mu; &pi; d L / h + c_orifice + c_extra</code>: the Couette shear of the oil film over the lands \
         (length <code>L</code> = <code>spool.land_length</code>, radial clearance <code>h</code> = <code>spool.clearance</code>, viscosity \
         <code>fluid.mu</code>; calculated parameter <code>spool.damping_shear</code>), plus the laminar damping bore of the spring chamber, \
         through which the spool displaces <code>A_s x&#775;</code>: <code>A_s&sup2; 128 &mu; l / (&pi; d_o&sup4;)</code> (<code>damping_orifice.d</code>, \
         <code>.length</code>; calculated parameter <code>spool.damping_orifice</code>), plus <code>spool.damping</code> for anything else; \
         the total is <code>spool.damping_total</code>. Spring chamber: fed from P through the pilot orifice and held at <code>p_ref - dp</code> by the \
         remote pilot stage (ideal, no pilot flow modelled): <code>p_spring = min(p_sys, max(p_ref - dp, p_tank))</code>.</p>\
         <h3>Control position from the force balance</h3>\
         <p>At the control position the spool just touches the second spring and is at rest with <code>p_sys = p_ref</code>: \
         <code>(p_ref - (p_ref - dp)) A_s = F1 + k1 x_c</code>, hence <code>x_c = (dp A_s - F1)/k1</code> (calculated parameter \
         <code>spool.x_control</code>). Below <code>p_sys = p_ref - dp + F1/A_s</code> the spool rests on the neutral stop; between that and \
         <code>p_ref</code> it travels on the small spring with A&rarr;T open (the setting chamber vents, the pump stays at full stroke); \
         above <code>p_ref</code> it moves <code>A_s/(k1 + k2)</code> per Pa against both springs and opens P&rarr;A after the overlap \
         <code>u</code>: the regulated pressure is <code>p_ref + (k1 + k2) u / A_s</code> (<code>control.regulation_offset</code>).</p>\
         <h3>Metering, leakage, flow forces</h3>\
         <p><code>A_PA = min(A_max, w_PA max(0, x - x_c - u)) + A_leak(p_sys - p_A)</code>, \
         <code>A_AT = min(A_max, w_AT max(0, x_c - u - x)) + A_leak(p_A - p_tank)</code>. The machine computes the flows from these areas \
         with the pressures it owns. Clearance leakage over each land is laminar, <code>Q = G &Delta;p</code> (<code>G = &pi; d c&sup3;/(12 &mu; L)</code>); \
         it is sent as the area that gives exactly <code>G &Delta;p</code> under the machine's orifice law: \
         <code>A_leak(&Delta;p) = G (&Delta;p&sup2; + &Delta;p_t&sup2;)^(1/4) sqrt(&rho;/2)/Cd</code>, so <code>fluid.*</code> must equal the machine's \
         <code>chamber.Cd</code>, <code>fluid.rho</code>, <code>chamber.dp_transition</code>. Steady flow force on each open edge, towards closing it: \
         <code>F = 2 Cd A |&Delta;p| cos &theta;</code> (&theta; the jet angle, about 69&deg;). Transient flow force of an edge inside its \
         metering range: <code>F_t = -&rho; L |dQ/dt| sign(x&#775;)</code> with <code>|dQ/dt| = Cd w |x&#775;| sqrt(2/&rho;) |&Delta;p|/(&Delta;p&sup2; + &Delta;p_t&sup2;)^(1/4)</code> \
         (the pressures held; <code>L</code> = <code>flow_force.damping_length_PA</code>, <code>_AT</code>: the oil column in the annulus between the edge and its port, \
         positive where the oil flows towards the edge and leaves through it (the force damps), negative where it enters through the edge (Merritt, \
         <i>Hydraulic Control Systems</i>, 1967, sec. 5.4)), a damping that grows with the square root of the pressure drop; output \
         <code>force.flow_transient</code>, part of <code>force.flow</code>. \
         End stops: contact spring and damper (one-sided).</p>\
         <h3>Energy</h3><p><code>power.hydraulic = power.loss + d energy.stored/dt</code> with <code>power.loss = c x&#775;&sup2;</code> (+ stop damping) \
         and <code>energy.stored = m x&#775;&sup2;/2 + (F1 + k1 x)&sup2;/(2 k1) + k2 max(0, x - x_c)&sup2;/2</code> (+ stop contact). \
         The metering losses are the machine's (its <code>valve.Q_supply</code>, <code>valve.Q_tank</code>).</p>"
            .into()
    }

    fn build(p: &ParamValues) -> Result<Self, String> {
        let q = MmcParams::read(p, "");
        let a_s = std::f64::consts::PI * q.d * q.d / 4.0;
        // Couette shear of the oil film over the lands: F = mu (pi d L) v / h
        let damping_shear = q.mu * std::f64::consts::PI * q.d * q.land_length / q.clearance;
        // laminar damping bore (Hagen-Poiseuille): dp = 128 mu l Q / (pi d^4)
        // with Q = A_s v acts on A_s
        let damping_orifice = if q.orifice_d > 0.0 {
            a_s * a_s * 128.0 * q.mu * q.orifice_l / (std::f64::consts::PI * q.orifice_d.powi(4))
        } else {
            0.0
        };
        let (k1, f1, dp) = (q.k1, q.f1, q.dp);
        let x_c = (dp * a_s - f1) / k1;
        let (stroke, overlap) = (q.stroke, q.overlap);
        let m = Mmc {
            a_s,
            mass: q.mass,
            damping: damping_shear + damping_orifice + q.damping,
            damping_shear,
            damping_orifice,
            stroke,
            k1,
            f1,
            k2: q.k2,
            dp,
            x_c,
            w_pa: q.w_pa,
            w_at: q.w_at,
            overlap,
            area_max: q.area_max,
            leak: q.leak,
            cos_jet: q.jet_angle.cos(),
            flow_force_scale: q.flow_force_scale,
            damping_length_pa: q.damping_length_pa,
            damping_length_at: q.damping_length_at,
            cd: q.fluid.cd,
            rho: q.fluid.rho,
            dp_t: q.fluid.dp_t,
            k_stop: q.stop.stiffness,
            c_stop: q.stop.damping,
            x_start: if q.x_start >= 0.0 {
                Some(q.x_start)
            } else {
                None
            },
        };
        if x_c <= 0.0 {
            return Err(format!(
                "control position x_c = (control.dp * A_s - spring1.preload) / spring1.k = {:.4} mm must be positive: \
                 spring1.preload ({f1:.1} N) must be below control.dp * A_s ({:.1} N)",
                x_c * 1e3,
                dp * a_s
            ));
        }
        if x_c + overlap >= stroke {
            return Err(format!(
                "spool.stroke ({:.3} mm) must exceed the control position plus the overlap ({:.3} mm + {:.3} mm): P->A could never open",
                stroke * 1e3,
                x_c * 1e3,
                overlap * 1e3
            ));
        }
        if x_c - overlap <= 0.0 {
            return Err(format!(
                "the A->T edge must be open at the neutral stop: metering.overlap ({:.3} mm) must be below the control position ({:.3} mm)",
                overlap * 1e3,
                x_c * 1e3
            ));
        }
        if let Some(x) = m.x_start {
            if x > stroke {
                return Err(format!(
                    "spool.x_start ({:.3} mm) must lie within the stroke (0 .. {:.3} mm)",
                    x * 1e3,
                    stroke * 1e3
                ));
            }
        }
        Ok(m)
    }

    fn calculated(&self) -> Vec<f64> {
        vec![
            self.a_s,
            self.x_c,
            self.regulation_offset(),
            self.p_band(),
            self.damping_shear,
            self.damping_orifice,
            self.damping,
        ]
    }

    fn init(&self, u: &[f64], x: &mut [f64]) {
        x[0] = self.x_start.unwrap_or_else(|| self.equilibrium(u));
        x[1] = 0.0;
    }

    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        let f = self.forces(u, x[0], x[1]);
        dx[0] = x[1];
        dx[1] = f.total() / self.mass;
    }

    fn outputs_at(&self, u: &[f64], x: &[f64], y: &mut [f64]) {
        let (xs, v) = (x[0], x[1]);
        let f = self.forces(u, xs, v);
        let p_a = u[U_CHAMBER].max(0.0);
        y[0] = f.area_pa_geo + self.leak_area(u[U_SYS] - p_a);
        y[1] = f.area_at_geo + self.leak_area(p_a - u[U_TANK]);
        y[2] = xs;
        y[3] = v;
        y[4] = xs - self.x_c;
        y[5] = f.p_spring;
        y[6] = f.hydraulic;
        y[7] = f.spring;
        y[8] = f.flow;
        y[9] = self.damping * v * v + f.stop_loss;
        y[10] = 0.5 * self.mass * v * v + self.potential(xs);
        y[11] = (f.hydraulic + f.flow) * v;
        y[12] = f.flow_transient;
    }

    fn state_scale(&self, i: usize) -> f64 {
        if i == 0 {
            1e-3
        } else {
            1e-2
        }
    }

    fn events(&self, _u: &[f64], _x: &[f64], _g: &mut [f64; NEVENT]) -> usize {
        0
    }

    fn warnings(&self, u: &[f64], _x: &[f64]) -> Vec<(usize, String)> {
        let mut w = Vec::new();
        if u[U_REF] - self.dp < u[U_TANK] {
            w.push((
                0,
                format!(
                    "p_ref = {:.2} bar is below tank + control.dp ({:.2} bar): the compensator cannot hold that setting",
                    u[U_REF] * 1e-5,
                    (u[U_TANK] + self.dp) * 1e-5
                ),
            ));
        }
        w
    }
}
