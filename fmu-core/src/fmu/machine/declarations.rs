//! What a machine FMU declares: the module choice of a description, the
//! parameters of a choice, and the input and output variables. Each
//! parameter set is declared once ([`declare_params!`]) and read by
//! `build.rs` through its struct; each output is declared once with the
//! expression of its value ([`Output`]), so the registry's output list and
//! the values written at a communication point cannot disagree.

use crate::description::{Description, DescriptionError, DescriptionErrors};
use crate::model::fluid::Fluid;
use crate::model::losses::PortResult;
use crate::model::machine::{Forces, Inputs, Machine};
use crate::model::modules::{self, SLOTS};
use crate::model::swivel::{reactions, FrictionLevels, SwivelMode};
use crate::model::valve_plate::ValvePlate;
use crate::params::{declare_params, ParamSpec, Provenance};
use crate::registry::VarSpec;
use crate::sim::machine_piece::{chamber_volume, forces_at, IB, IP, IPHI, IV, NP};
use crate::sim::State;

use crate::units::u;

pub(crate) const G_LIMITS: &str = "swivel limits";
pub(crate) const G_SWIVEL: &str = "swivel inertia and friction";
pub(crate) const G_CHAMBER: &str = "setting chamber";
pub(crate) const G_OTHER: &str = "other machine data";
pub(crate) const G_LOSS: &str = "mechanical and volumetric losses";
pub(crate) const G_PULS: &str = "piston pulsation torque";
pub(crate) const G_SCALE: &str = "force scaling factors";

pub(crate) const DEG: f64 = std::f64::consts::PI / 180.0;

/// Chamber names.
pub(crate) const CH: [&str; 2] = ["A", "B"];

/// The module choice of a description: the choice name per slot.
#[derive(Debug, Clone, PartialEq)]
pub struct Choice {
    pub names: Vec<&'static str>,
}

impl Choice {
    pub(crate) fn of(&self, key: &str) -> &'static str {
        self.names[modules::slot_index(key)]
    }
    /// Setting pistons present: (name, mechanism kind).
    pub(crate) fn pistons(&self) -> Vec<(&'static str, &'static str)> {
        let mut v = vec![("A", self.of("setting_piston_A"))];
        if self.of("setting_piston_B") != "none" {
            v.push(("B", self.of("setting_piston_B")));
        }
        v
    }
    pub(crate) fn chambers(&self) -> usize {
        if self.of("setting_piston_B") != "none"
            && self.of("setting_piston_B_pressure") == "chamber_B"
        {
            2
        } else {
            1
        }
    }
}

/// The module choice of a description; a problem per missing or unknown
/// slot or choice (the slot's first choice stands in for it).
pub(crate) fn read_choice(desc: &Description, errors: &mut Vec<DescriptionError>) -> Choice {
    let mut names = Vec::new();
    for s in SLOTS {
        let allowed = || s.choices.iter().map(|c| c.0).collect::<Vec<_>>().join(", ");
        let given = desc.modules.get(s.key).map(|x| x.as_str()).or(s.default);
        match given {
            None => {
                errors.push(DescriptionError::MissingModule {
                    slot: s.key.to_string(),
                    message: format!(
                        "field 'modules.{}' is missing; allowed: {}",
                        s.key,
                        allowed()
                    ),
                });
                names.push(s.choices[0].0);
            }
            Some(v) => match s.choices.iter().find(|c| c.0 == v) {
                Some(c) => names.push(c.0),
                None => {
                    errors.push(DescriptionError::Other(format!(
                        "field 'modules.{}': '{v}' is not a module; allowed: {}",
                        s.key,
                        allowed()
                    )));
                    names.push(s.choices[0].0);
                }
            },
        }
    }
    for k in desc.modules.keys() {
        if !SLOTS.iter().any(|s| s.key == k) {
            errors.push(DescriptionError::Other(format!(
                "field 'modules.{k}' is not a module slot; allowed: {}",
                SLOTS.iter().map(|s| s.key).collect::<Vec<_>>().join(", ")
            )));
        }
    }
    Choice { names }
}

/// A choice with every slot at its first module but two pistons and two
/// chambers: the largest variable set.
pub(crate) fn widest(base: &Choice) -> Choice {
    let mut c = base.clone();
    let b = modules::slot_index("setting_piston_B");
    if c.names[b] == "none" {
        c.names[b] = SLOTS[b]
            .choices
            .iter()
            .find(|x| x.0 != "none")
            .map(|x| x.0)
            .unwrap_or("none");
    }
    c.names[modules::slot_index("setting_piston_B_pressure")] = "chamber_B";
    c
}

/// The parameters of every module (generic machines), without duplicates.
pub(crate) fn union_specs(base: &Choice) -> Vec<ParamSpec> {
    let mut out: Vec<ParamSpec> = Vec::new();
    // last in the union too, so the other choices' parameters keep their
    // value references
    let late = BreakawayParams::specs("");
    let mut add = |c: &Choice| {
        for s in parameter_specs(c) {
            let is_late = late.iter().any(|l| l.name == s.name);
            if !is_late && !out.iter().any(|o| o.name == s.name) {
                out.push(s);
            }
        }
    };
    add(base);
    let w = widest(base);
    add(&w);
    for (i, slot) in SLOTS.iter().enumerate() {
        for (name, _) in slot.choices {
            let mut c = w.clone();
            c.names[i] = name;
            add(&c);
        }
    }
    out.extend(late);
    out
}

declare_params! {
    /// Swivel limits, start, inertia and bearing friction.
    pub struct SwivelParams {
        beta_max: "swivel.beta_max", "rad", G_LIMITS, "Maximum swivel angle (end stop)".range(-45.0 * DEG, 45.0 * DEG);
        beta_min: "swivel.beta_min", "rad", G_LIMITS, "Minimum swivel angle (end stop)".range(-45.0 * DEG, 45.0 * DEG);
        beta_start: "swivel.beta_start", "rad", G_LIMITS, "Swivel angle at the start time; must lie between swivel.beta_min and swivel.beta_max (the end stops)".range(-45.0 * DEG, 45.0 * DEG);
        velocity_start: "swivel.velocity_start", "rad/s", G_LIMITS, "Swivel velocity at the start time".range(-100.0, 100.0).display("deg/s");
        j: "swivel.J", "kg.m2", G_SWIVEL, "Inertia of the swash plate (or yoke) about the swivel axis".range(1e-7, 10.0);
        viscous: "friction.viscous", "N.m.s/rad", G_SWIVEL, "Viscous friction coefficient of the swivel bearing".range(0.0, 1e4).tunable();
        coulomb: "friction.coulomb", "N.m", G_SWIVEL, "Coulomb friction torque of the swivel bearing".range(0.0, 1e5).tunable();
        stiction: "friction.stiction", "N.m", G_SWIVEL, "Stiction (breakaway) torque of the swivel bearing".range(0.0, 1e5).tunable();
        stick_band: "friction.stick_band", "rad/s", G_SWIVEL, "Karnopp stick band: below this speed a decelerating swivel sticks".range(0.0, 1.0).display("deg/s").tunable();
    }
}

declare_params! {
    /// Friction from the operating point: the swivel bearing's load and the
    /// Stribeck curve (declared after the valve plate, so the parameters
    /// before them keep their value references).
    pub struct BearingFrictionParams {
        stribeck_speed: "friction.stribeck_speed", "rad/s", G_SWIVEL, "Stribeck speed: moving, the dry friction falls from stiction to Coulomb as exp(-(v/v_s)^2); 0: no Stribeck curve".range(0.0, 10.0).display("deg/s").tunable().default(0.0, Provenance::Assumed, "no Stribeck curve (no data)");
        bearing_radius: "friction.bearing_radius", "m", G_SWIVEL, "Friction radius of the swivel bearing (the load-dependent friction torque is mu * radius * load)".range(1e-3, 1.0).default(0.05, Provenance::Assumed, "order of a cradle or yoke bearing; no manufacturer CAD data");
        mu_coulomb: "friction.mu_coulomb", "1", G_SWIVEL, "Coulomb friction coefficient of the swivel bearing under its load (added to friction.coulomb)".range(0.0, 1.0).tunable().default(0.0, Provenance::Assumed, "load-independent friction until tuned");
        mu_stiction: "friction.mu_stiction", "1", G_SWIVEL, "Static friction coefficient of the swivel bearing under its load (added to friction.stiction)".range(0.0, 1.0).tunable().default(0.0, Provenance::Assumed, "load-independent friction until tuned");
        bearing_span: "friction.bearing_span", "m", G_SWIVEL, "Distance between the two swivel bearings: the setting forces' side moment Mx loads each with |Mx| / span".range(1e-3, 2.0).default(0.1, Provenance::Assumed, "order of the swivel's width; no manufacturer CAD data");
    }
}

declare_params! {
    /// The shuttle valve of `bias_pressure = higher_port`.
    pub struct ShuttleParams {
        dp_smooth: "shuttle.dp_smooth", "Pa", G_OTHER, "Pressure difference over which the shuttle valve's selection of the higher port is smoothed (the bias pressure lies at most half of it above the higher port)".range(1.0, 1e7).default(1e5, Provenance::Assumed, "smooth selection over about 1 bar; no valve data");
    }
}

declare_params! {
    /// Seal and guide friction of a setting piston (names after
    /// "setting_piston_X.").
    pub struct SealParams {
        coulomb: "seal_coulomb", "N", G_SWIVEL, "Coulomb force of the setting piston's seal and guide".range(0.0, 1e5).tunable().default(0.0, Provenance::Assumed, "no seal friction until measured or tuned");
        stiction: "seal_stiction", "N", G_SWIVEL, "Stiction (breakaway) force of the setting piston's seal and guide".range(0.0, 1e5).tunable().default(0.0, Provenance::Assumed, "no seal friction until measured or tuned");
        viscous: "seal_viscous", "N.s/m", G_SWIVEL, "Viscous friction coefficient of the setting piston's seal and guide".range(0.0, 1e6).tunable().default(0.0, Provenance::Assumed, "no seal friction until measured or tuned");
        pressure: "seal_pressure", "N/Pa", G_SWIVEL, "Growth of the seal's Coulomb and stiction force per pascal it holds (piston pressure minus case)".range(0.0, 1e-3).default(0.0, Provenance::Assumed, "pressure-independent seal friction");
    }
}

declare_params! {
    /// A setting chamber's own parameters (names after "chamber_A." or
    /// "chamber_B.").
    pub struct ChamberParams {
        dead_volume: "dead_volume", "m3", G_CHAMBER, "Setting chamber volume at zero piston travel".range(1e-8, 1e-2);
        leak_conductance: "leak_conductance", "m3/(s.Pa)", G_CHAMBER, "Laminar clearance leakage from the chamber to the case".range(0.0, 1e-8);
        lubrication_d: "lubrication_d", "m", G_CHAMBER, "Diameter of a lubrication orifice from the chamber to the case (sharp-edged, the metering edges' Cd; 0: none)".range(0.0, 5e-3).default(0.0, Provenance::Assumed, "no lubrication orifice (the thesis's appendix A varies it)");
        p_start: "p_start", "Pa", G_CHAMBER, "Chamber pressure at the start time (valve mode)".range(0.0, 1e8);
    }
}

declare_params! {
    /// The oil of the setting chambers and the law of their metering edges
    /// (whose density is the fluid's `fluid.rho`).
    pub struct OilParams {
        fluid: Fluid(G_CHAMBER);
        cd: "chamber.Cd", "1", G_CHAMBER, "Discharge coefficient of the metering edges".range(0.1, 1.0);
        dp_t: "chamber.dp_transition", "Pa", G_CHAMBER, "Pressure drop of the laminar-turbulent transition of the metering edges".range(1.0, 1e6);
    }
}

declare_params! {
    /// Catalogue data: displacement and the rated ranges (warnings).
    pub struct RatingParams {
        displacement_catalogue: "machine.displacement_catalogue", "m3", G_OTHER, "Catalogue maximum displacement per revolution".range(1e-7, 1e-2);
        pressure_rated: "machine.pressure_rated", "Pa", G_OTHER, "Rated (continuous) pressure; above it a warning is logged".range(1e5, 1e9);
        speed_rated: "machine.speed_rated", "rad/s", G_OTHER, "Rated maximum shaft speed; above it a warning is logged".range(1.0, 2e3);
        speed_min: "machine.speed_min", "rad/s", G_OTHER, "Rated minimum shaft speed (negative: reverse rotation is rated); below it a warning is logged".range(-2e3, 2e3).default(0.0, Provenance::Assumed, "unidirectional: reverse rotation is not rated");
    }
}

declare_params! {
    /// Shaft friction and leakage losses.
    pub struct LossParams {
        leak_internal: "losses.leak_internal", "m3/(s.Pa)", G_LOSS, "Cross-port laminar leakage coefficient".range(0.0, 1e-9);
        leak_external: "losses.leak_external", "m3/(s.Pa)", G_LOSS, "Leakage coefficient of each port to the case drain".range(0.0, 1e-9);
        compression_volume: "losses.compression_volume", "m3", G_LOSS, "Dead volume compressed per revolution (compressibility flow loss)".range(0.0, 1e-2);
        friction_viscous: "losses.friction_viscous", "N.m.s/rad", G_LOSS, "Viscous shaft friction coefficient".range(0.0, 100.0);
        friction_coulomb: "losses.friction_coulomb", "N.m", G_LOSS, "Constant Coulomb shaft friction torque".range(0.0, 1e4);
        friction_pressure: "losses.friction_pressure", "1", G_LOSS, "Pressure-dependent shaft friction: torque = value * Vmax * |pB - pA| / (2 pi)".range(0.0, 0.5);
        speed_smoothing: "losses.speed_smoothing", "rad/s", G_LOSS, "Speed scale of the shaft's standstill region: the dry friction fades in over it and its Stribeck rise towards the breakaway torque decays with it".range(1e-3, 100.0).default(1.0, Provenance::Assumed, "numerical smoothing");
    }
}

declare_params! {
    /// Breakaway (starting) friction of the shaft, after `LossParams` in the
    /// registry order (appended last so older value references stay).
    pub struct BreakawayParams {
        friction_breakaway: "losses.friction_breakaway", "N.m", G_LOSS, "Constant part of the shaft's breakaway (starting) friction torque T_b0; the breakaway torque is never below the Coulomb torque".range(0.0, 1e4).default(0.0, Provenance::Assumed, "no data: the starting friction equals the Coulomb friction");
        friction_breakaway_pressure: "losses.friction_breakaway_pressure", "1", G_LOSS, "Pressure-dependent breakaway friction: T_b = max(T_c, friction_breakaway + value * Vmax * |pB - pA| / (2 pi))".range(0.0, 0.5).default(0.0, Provenance::Assumed, "no data: the starting friction equals the Coulomb friction");
    }
}

declare_params! {
    /// Tuning factors of the swivel torques.
    pub struct ScaleParams {
        setting_piston: "scale.setting_piston", "1", G_SCALE, "Scaling factor of the setting piston forces (tuning; the thesis allows +/-3 %)".range(0.5, 1.5).tunable().default(1.0, Provenance::Assumed, "no scaling");
        servo_spring: "scale.servo_spring", "1", G_SCALE, "Scaling factor of the servo spring force (tuning; the thesis allows +/-3 %)".range(0.5, 1.5).tunable().default(1.0, Provenance::Assumed, "no scaling");
        pumping_group: "scale.pumping_group", "1", G_SCALE, "Scaling factor of the pumping-group inertial torque (tuning; the thesis allows +/-3 %)".range(0.5, 1.5).tunable().default(1.0, Provenance::Assumed, "no scaling");
        pulsation: "scale.pulsation", "1", G_SCALE, "Scaling factor of the pressure-pulsation torque (tuning; the thesis allows +/-3 %)".range(0.5, 1.5).tunable().default(1.0, Provenance::Assumed, "no scaling");
    }
}

/// Prefix of a setting piston's parameter names, e.g. "setting_piston_A.".
pub(crate) fn piston_prefix(name: &str) -> String {
    format!("setting_piston_{name}.")
}

/// Prefix of a setting chamber's parameter names, e.g. "chamber_A.".
pub(crate) fn chamber_prefix(name: &str) -> String {
    format!("chamber_{name}.")
}

/// Parameter specifications of a module choice, in registry order.
pub fn parameter_specs(choice: &Choice) -> Vec<ParamSpec> {
    let mut v = SwivelParams::specs("");
    for (name, kind) in &choice.pistons() {
        let prefix = piston_prefix(name);
        v.extend(modules::setting_mechanism_specs(kind, &prefix));
        v.extend(modules::setting_piston_specs(&prefix, *name == "A"));
    }
    for c in CH.iter().take(choice.chambers()) {
        v.extend(ChamberParams::specs(&chamber_prefix(c)));
    }
    v.extend(OilParams::specs(""));
    v.extend(modules::spring_specs(choice.of("servo_spring")));
    v.extend(modules::group_specs(choice.of("pumping_group")));
    v.extend(RatingParams::specs(""));
    v.extend(LossParams::specs(""));
    v.extend(ScaleParams::specs(""));
    // last: the parameters that came after them keep their value references
    v.extend(ValvePlate::specs("", G_PULS));
    v.extend(BearingFrictionParams::specs(""));
    if choice.of("bias_pressure") == "higher_port" {
        v.extend(ShuttleParams::specs(""));
    }
    for (name, _) in &choice.pistons() {
        v.extend(SealParams::specs(&piston_prefix(name)));
    }
    v.extend(BreakawayParams::specs(""));
    v
}

/// The real inputs of a module choice.
pub(crate) fn input_specs(choice: &Choice) -> Vec<VarSpec> {
    let bar = 1e5;
    let pressure = (0.0, 1e9);
    let area = (0.0, 1e-2);
    let rpm = std::f64::consts::TAU / 60.0;
    let mut v = vec![
        VarSpec::input(
            "shaft_speed",
            "rad/s",
            1500.0 * rpm,
            (-2e3, 2e3),
            "Shaft speed",
        ),
        VarSpec::input("p_A", "Pa", bar, pressure, "Pressure at port A (absolute)"),
        VarSpec::input("p_B", "Pa", bar, pressure, "Pressure at port B (absolute)"),
        VarSpec::input(
            "p_case",
            "Pa",
            bar,
            pressure,
            "Case drain pressure (absolute)",
        ),
    ];
    let chambers = || CH.iter().take(choice.chambers());
    v.extend(chambers().map(|c| {
        VarSpec::input(
            &format!("chamber_{c}.p_measured"),
            "Pa",
            bar,
            pressure,
            &format!(
                "Setting chamber {c} pressure (absolute), used in control_mode = measured_pressure"
            ),
        )
    }));
    for c in chambers() {
        v.push(VarSpec::input(
            &format!("valve.area_P{c}"),
            "m2",
            0.0,
            area,
            &format!("Open area of the P->{c} metering edge into setting chamber {c}, used in control_mode = valve"),
        ));
        v.push(VarSpec::input(
            &format!("valve.area_{c}T"),
            "m2",
            0.0,
            area,
            &format!("Open area of the {c}->T metering edge from setting chamber {c}, used in control_mode = valve"),
        ));
    }
    v.extend([
        VarSpec::input(
            "valve.p_supply",
            "Pa",
            bar,
            pressure,
            "Control supply pressure at the P edges (absolute), used in control_mode = valve",
        ),
        VarSpec::input(
            "valve.p_tank",
            "Pa",
            bar,
            pressure,
            "Tank pressure at the T edges (absolute), used in control_mode = valve",
        ),
    ]);
    v
}

/// Everything an output's value is computed from, evaluated once per
/// communication point.
pub(crate) struct OutputCtx<'a> {
    pub(crate) m: &'a Machine,
    pub(crate) inp: Inputs,
    /// The state: swivel angle, velocity, shaft angle, chamber pressures
    /// (and the displacement chambers in `pistons` mode).
    pub(crate) y: State<NP>,
    /// Step-mean port flows (A, B) of the last communication step [m3/s].
    pub(crate) q_step: [f64; 2],
    /// Swivel velocity, zero unless the swivel moves freely [rad/s].
    pub(crate) dbeta: f64,
    pub(crate) f: Forces,
    /// Friction and end-stop reaction torques on the swivel [N.m].
    pub(crate) t_fric: f64,
    pub(crate) t_stop: f64,
    /// The friction levels and the bearing load [N] at this point.
    pub(crate) friction: FrictionLevels,
    pub(crate) bearing_load: f64,
    pub(crate) pr: PortResult,
    /// Displacement at the current swivel angle [m3].
    pub(crate) disp: f64,
}

impl<'a> OutputCtx<'a> {
    pub(crate) fn new(
        m: &'a Machine,
        inp: Inputs,
        y: State<NP>,
        mode: SwivelMode,
        q_step: [f64; 2],
    ) -> OutputCtx<'a> {
        let dbeta = if matches!(mode, SwivelMode::Free { .. }) {
            y[IV]
        } else {
            0.0
        };
        let f = forces_at(m, &inp, &y, dbeta);
        let friction = m.friction_at(&inp, y[IB], &f);
        let bearing_load = m.bearing_load(&inp, y[IB], &f);
        let (t_fric, t_stop) = reactions(mode, f.active(), dbeta, &friction);
        let ddbeta = if matches!(mode, SwivelMode::Free { .. }) {
            (f.active() + t_fric) / f.j_eff
        } else {
            0.0
        };
        let pr = m.ports(&inp, (y[IB], dbeta, ddbeta, y[IPHI]), &f);
        let disp = m.group.displacement(y[IB]);
        OutputCtx {
            m,
            inp,
            y,
            q_step,
            dbeta,
            f,
            t_fric,
            t_stop,
            friction,
            bearing_load,
            pr,
            disp,
        }
    }
}

/// The inputs an output depends on directly (ModelStructure).
#[derive(Debug, Clone, Copy)]
enum Deps {
    /// Exactly these.
    Inputs(&'static [&'static str]),
    /// Shaft speed, port and case pressures and the measured pressure of
    /// each chamber present.
    AllPressures,
    /// The valve-mode inputs of the chambers present.
    Valve,
    /// Port and case pressures and the measured pressure of each chamber
    /// present (the case drain takes the chambers' leakage).
    Case,
    /// p_A, p_B, p_case and the measured pressure of the piston's own chamber.
    Piston,
    /// The chamber's measured pressure (and p_case with `true`).
    Chamber(bool),
}

const NONE: Deps = Deps::Inputs(&[]);
const SPEED_PORTS: Deps = Deps::Inputs(&["shaft_speed", "p_A", "p_B"]);
const SPEED_PORTS_CASE: Deps = Deps::Inputs(&["shaft_speed", "p_A", "p_B", "p_case"]);

/// One machine output: its name (after "setting_piston_X." or
/// "chamber_X." for the outputs of each piston or chamber), SI unit,
/// display unit (`None`: the unit's default), description, the inputs it
/// depends on directly, and its value (given the piston's or chamber's
/// index).
pub(crate) struct Output {
    name: &'static str,
    unit: &'static str,
    display: Option<&'static str>,
    description: &'static str,
    deps: Deps,
    value: fn(&OutputCtx, usize) -> f64,
}

/// `Some` of the one element, `None` for none.
const fn one_of(d: &[&'static str]) -> Option<&'static str> {
    match d {
        [x] => Some(x),
        _ => None,
    }
}

/// A list of [`Output`]s, one `name, unit [in display unit], description,
/// deps => value;` per entry.
macro_rules! outputs {
    ($($name:literal, $unit:literal $(in $display:literal)?, $desc:literal, $deps:expr => $value:expr;)*) => {
        &[$(Output {
            name: $name,
            unit: $unit,
            display: one_of(&[$($display)?]),
            description: $desc,
            deps: $deps,
            value: $value,
        }),*]
    };
}

/// Outputs of the machine, before those of its pistons.
const MACHINE_FIRST: &[Output] = outputs![
    "swivel_angle", "rad", "Swivel angle (swash plate or yoke)", NONE => |c, _| c.y[IB];
    "swivel_velocity", "rad/s" in "deg/s", "Swivel angular velocity", NONE => |c, _| c.dbeta;
    "displacement_fraction", "1", "Displacement over maximum displacement (negative over centre)", NONE => |c, _| c.disp / c.m.v_max;
    "displacement", "m3", "Geometric displacement per revolution at the current swivel angle", NONE => |c, _| c.disp;
    "Q_A", "m3/s", "Flow into the machine at port A", SPEED_PORTS_CASE => |c, _| c.pr.q_a;
    "Q_B", "m3/s", "Flow into the machine at port B", SPEED_PORTS_CASE => |c, _| c.pr.q_b;
    "Q_case", "m3/s", "Flow into the machine at the case drain (negative: leakage out, setting-chamber leakage included)", Deps::Case => |c, _| c.pr.q_case;
    "shaft_torque", "N.m", "Torque applied by the shaft to the machine (positive: pump input)", Deps::AllPressures => |c, _| c.pr.torque;
];

/// Outputs of each setting piston (after "setting_piston_X.").
const PISTON: &[Output] = outputs![
    "position", "m", "Setting piston travel from its position at the max swivel angle (LVDT signal)", NONE => |c, i| c.f.pistons[i].x;
    "velocity", "m/s", "Setting piston velocity", NONE => |c, i| c.f.pistons[i].dx * c.dbeta;
    "force", "N", "Net pressure force on the setting piston (scaled)", Deps::Piston => |c, i| c.f.pistons[i].force;
    "torque", "N.m", "Torque of the setting piston on the swivel", Deps::Piston => |c, i| c.f.pistons[i].torque;
];

/// Outputs of each setting chamber (after "chamber_X.").
const CHAMBER: &[Output] = outputs![
    "pressure", "Pa", "Setting chamber pressure (absolute)", Deps::Chamber(false) => |c, i| c.f.p_ch[i];
    "Q_leak", "m3/s", "Leakage from the setting chamber to the case (clearance leakage plus the lubrication orifice)", Deps::Chamber(true) => |c, i| c.f.q_leak[i];
    "volume", "m3", "Setting chamber volume (dead volume plus the piston's swept volume)", NONE => |c, i| chamber_volume(c.m, i, &c.f);
    "void_volume", "m3", "Volume of the void (released air and vapour) in the chamber below fluid.p_release (valve mode; 0 while filled)", NONE => |c, i| chamber_void(c, i);
    "oil_mass", "kg", "Oil mass in the setting chamber: rho(p) (volume - void_volume) (conserved but for the flows in and out)", Deps::Chamber(false) => |c, i| c.m.fluid.density(c.f.p_ch[i]) * (chamber_volume(c.m, i, &c.f) - chamber_void(c, i));
];

/// Void volume of chamber `i` [m3] (valve mode; 0 in measured-pressure mode).
fn chamber_void(c: &OutputCtx, i: usize) -> f64 {
    if c.m.valve_mode {
        c.m.fluid
            .void_volume(c.y[IP + i], chamber_volume(c.m, i, &c.f))
    } else {
        0.0
    }
}

/// Outputs of the machine, after those of its chambers.
const MACHINE_LAST: &[Output] = outputs![
    "valve.Q_supply", "m3/s", "Flow drawn from the control supply through the P edges (valve mode)", Deps::Valve => |c, _| c.f.q_sup;
    "valve.Q_tank", "m3/s", "Flow returned to tank through the T edges (valve mode)", Deps::Valve => |c, _| c.f.q_tank;
    "torque.setting_piston", "N.m", "Torque of the setting pistons on the swivel", Deps::AllPressures => |c, _| c.f.t_setting;
    "torque.servo_spring", "N.m", "Torque of the servo spring on the swivel", NONE => |c, _| c.f.t_spring;
    "torque.pumping_group", "N.m", "Inertial torque of the pumping pistons on the swivel", Deps::Inputs(&["shaft_speed"]) => |c, _| c.f.t_group;
    "torque.pulsation", "N.m", "Pressure-pulsation torque of the pumping pistons on the swivel (the table read at the speed; in pistons mode the chamber pressures against the case)", SPEED_PORTS_CASE => |c, _| c.f.t_pulsation;
    "torque.active", "N.m", "Sum of the active torques (setting pistons, spring, pumping group, pulsation)", Deps::AllPressures => |c, _| c.f.active();
    "torque.friction", "N.m", "Friction torque of the swivel bearing (stick reaction while stuck)", Deps::AllPressures => |c, _| c.t_fric;
    "torque.stop_reaction", "N.m", "Reaction torque of the end stops", Deps::AllPressures => |c, _| c.t_stop;
    "torque.resultant", "N.m", "Resultant torque on the swivel (active + friction + stop)", Deps::AllPressures => |c, _| c.f.active() + c.t_fric + c.t_stop;
    "torque.Mx", "N.m", "Moment of the setting piston forces about the x axis (loads the swivel bearing; information)", Deps::AllPressures => |c, _| c.f.mx;
    "torque.Mz", "N.m", "Moment of the setting piston forces about the z axis (information)", Deps::AllPressures => |c, _| c.f.mz;
    "swivel_inertia_effective", "kg.m2", "Swivel inertia with the reflected piston masses", NONE => |c, _| c.f.j_eff;
    "shaft_angle", "rad", "Shaft angle of piston 1 from its bottom dead centre, in [0, 2 pi)", NONE => |c, _| c.y[IPHI].rem_euclid(std::f64::consts::TAU);
    "piston.pressure", "Pa", "Pressure in the displacement chamber of piston 1 (at shaft_angle; absolute; pulsation = pistons, else 0)", NONE => |c, _| c.f.bank.p0;
    "Q_A_step", "m3/s", "Volume delivered into the machine at port A over the last communication step divided by the step (pulsation = pistons; in the other modes Q_A at the end of the last step; at the start the instantaneous Q_A); it does not follow inputs set between steps: connect this one, not Q_A, to a volume for exact volume accounting", NONE => |c, _| c.q_step[0];
    "Q_B_step", "m3/s", "Volume delivered into the machine at port B over the last communication step divided by the step (as Q_A_step)", NONE => |c, _| c.q_step[1];
    "power.loss", "W", "Power lost in the machine: friction and leakage (>= 0)", SPEED_PORTS_CASE => |c, _| c.pr.loss_total();
    "power.loss_friction", "W", "Shaft friction loss", SPEED_PORTS => |c, _| c.pr.loss_friction;
    "power.loss_leakage", "W", "Internal and external leakage loss", SPEED_PORTS_CASE => |c, _| c.pr.loss_leak_internal + c.pr.loss_leak_external;
    "power.shaft", "W", "Mechanical power into the machine at the shaft", Deps::AllPressures => |c, _| c.pr.torque * c.inp.w;
    "power.swivel", "W", "Power the swivel side takes from the shaft and the ports beyond power.loss (shaft + port power - power.loss): the pulsation torque's work through the swivel flow, the setting pistons' swept volumes, the pumping pistons' inertia, less the setting-chamber leakage leaving at case pressure", Deps::AllPressures => |c, _| c.pr.torque * c.inp.w + c.inp.pa * c.pr.q_a + c.inp.pb * c.pr.q_b + c.inp.pcase * c.pr.q_case - c.pr.loss_total();
    "swivel.bearing_load", "N", "Load on the swivel bearing: the pumping pistons' axial force, the setting pistons' and servo spring's forces and the side moment over friction.bearing_span, magnitudes added", Deps::AllPressures => |c, _| c.bearing_load;
    "torque.friction_limit", "N.m", "Largest friction torque the swivel can hold at rest at this operating point (bearing stiction under its load plus the seals' through their levers)", Deps::AllPressures => |c, _| c.friction.stiction;
    "power.swivel_friction", "W", "Power dissipated by the swivel bearing and the setting pistons' seals (>= 0; part of power.swivel)", Deps::AllPressures => |c, _| -c.t_fric * c.dbeta;
];

/// Where an output list stands: once, per setting piston, per chamber.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Per {
    Machine,
    Piston,
    Chamber,
}

/// The real outputs in registry order.
const SECTIONS: [(Per, &[Output]); 4] = [
    (Per::Machine, MACHINE_FIRST),
    (Per::Piston, PISTON),
    (Per::Chamber, CHAMBER),
    (Per::Machine, MACHINE_LAST),
];

/// Visit the real outputs in registry order, each with its list and its
/// piston's or chamber's index: the one traversal behind both the
/// registry's outputs and the values written.
fn each_output(pistons: usize, chambers: usize, mut f: impl FnMut(Per, usize, &'static Output)) {
    for (per, outputs) in SECTIONS {
        let n = match per {
            Per::Machine => 1,
            Per::Piston => pistons,
            Per::Chamber => chambers,
        };
        for i in 0..n {
            for o in outputs {
                f(per, i, o);
            }
        }
    }
}

/// Registry name of an output of a module choice.
fn output_name(choice: &Choice, per: Per, i: usize, o: &Output) -> String {
    match per {
        Per::Machine => o.name.to_string(),
        Per::Piston => format!("{}{}", piston_prefix(choice.pistons()[i].0), o.name),
        Per::Chamber => format!("{}{}", chamber_prefix(CH[i]), o.name),
    }
}

/// The inputs an output depends on directly, for a module choice.
fn output_deps(choice: &Choice, per: Per, i: usize, deps: Deps) -> Vec<String> {
    let names = |n: &[&str]| n.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let measured = |c: &str| format!("chamber_{c}.p_measured");
    match deps {
        Deps::Inputs(n) => names(n),
        Deps::AllPressures => {
            let mut v = names(&["shaft_speed", "p_A", "p_B", "p_case"]);
            v.extend(CH.iter().take(choice.chambers()).map(|c| measured(c)));
            v
        }
        Deps::Case => {
            let mut v = names(&["p_A", "p_B", "p_case"]);
            v.extend(CH.iter().take(choice.chambers()).map(|c| measured(c)));
            v
        }
        Deps::Valve => {
            let mut v = names(&[
                "valve.p_supply",
                "valve.p_tank",
                "valve.area_PA",
                "valve.area_AT",
            ]);
            if choice.chambers() == 2 {
                v.extend(names(&["valve.area_PB", "valve.area_BT"]));
            }
            v
        }
        Deps::Piston => {
            let name = choice.pistons()[i].0;
            // p_A: the bias faces may take the higher port (`bias_pressure`,
            // a parameter of the Generic machine)
            let mut v = names(&["p_A", "p_B", "p_case"]);
            if name == "A" || choice.chambers() == 2 {
                v.push(measured(name));
            }
            v
        }
        Deps::Chamber(case) => {
            debug_assert_eq!(per, Per::Chamber);
            let mut v = vec![measured(CH[i])];
            if case {
                v.push("p_case".into());
            }
            v
        }
    }
}

/// The outputs of a module choice: the real ones in the order
/// [`write_outputs`] writes them, then the integer modes.
///
/// In Initialization Mode every output also depends on the inputs the
/// initial state is computed from (`MachineModel::init_state`): the measured
/// chamber pressures (the chamber states in control_mode measured_pressure)
/// and the inputs of the forces that set the swivel's mode at rest and of
/// the start flows (shaft speed, port and case pressures): [`Deps::AllPressures`].
pub(crate) fn output_specs(choice: &Choice) -> Vec<VarSpec> {
    let init = output_deps(choice, Per::Machine, 0, Deps::AllPressures);
    let mut v = Vec::new();
    each_output(choice.pistons().len(), choice.chambers(), |per, i, o| {
        let deps = output_deps(choice, per, i, o.deps);
        let deps: Vec<&str> = deps.iter().map(|s| s.as_str()).collect();
        let mut s = VarSpec::real_output(&output_name(choice, per, i, o), u(o.unit))
            .describe(o.description)
            .depends(&deps)
            .initial_depends(&init);
        if let Some(d) = o.display {
            s.display_unit = Some(d);
        }
        v.push(s);
    });
    v.push(
        VarSpec::integer_output("swivel_state")
            .describe("Swivel mode: 0 moving, 1 stuck (stiction), 2 at min stop, 3 at max stop")
            .initial_depends(&init),
    );
    v.push(
        VarSpec::integer_output("operating_mode")
            .describe("1: pump (delivers into the higher-pressure port), -1: motor, 0: no flow")
            // the sign of displacement x speed x (p_B - p_A), from the inputs
            .depends(&["shaft_speed", "p_A", "p_B"])
            .initial_depends(&init),
    );
    v
}

/// Names of the real outputs of a module choice, in the order
/// [`write_outputs`] writes them.
pub(crate) fn output_names(choice: &Choice) -> Vec<String> {
    let mut v = Vec::new();
    each_output(choice.pistons().len(), choice.chambers(), |per, i, o| {
        v.push(output_name(choice, per, i, o));
    });
    v
}

/// Write the real outputs at `ctx` into `reals`, at the slots of
/// [`output_names`] (no allocation: this runs every communication step).
pub(crate) fn write_outputs(ctx: &OutputCtx, slots: &[usize], reals: &mut [f64]) {
    let mut k = 0;
    each_output(ctx.m.pistons.len(), ctx.m.chambers.len(), |_, i, o| {
        if let Some(r) = slots.get(k).and_then(|&s| reals.get_mut(s)) {
            *r = (o.value)(ctx, i);
        }
        k += 1;
    });
}

/// Parameter specifications for a module choice given as slot -> choice
/// names (for tools that write new description files).
pub fn parameter_specs_for(
    modules: &std::collections::BTreeMap<String, String>,
) -> Result<Vec<ParamSpec>, DescriptionErrors> {
    let desc = Description {
        kind: "machine".into(),
        model_identifier: "X".into(),
        title: String::new(),
        description: String::new(),
        series: None,
        size: None,
        modules: modules.clone(),
        parameters: Default::default(),
        resources: vec![],
        default_experiment: None,
        generic: false,
        parts: Default::default(),
        connections: vec![],
        inputs: Default::default(),
    };
    let mut errors = Vec::new();
    let choice = read_choice(&desc, &mut errors);
    if errors.is_empty() {
        Ok(parameter_specs(&choice))
    } else {
        Err(DescriptionErrors(errors))
    }
}
