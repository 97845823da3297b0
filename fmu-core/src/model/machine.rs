//! The generic machine: module choice and parameters from a description file,
//! the equations of motion of the swivel and the setting chambers, and the
//! port flows and shaft torque.
//!
//! Nothing here knows a machine series: a series is a choice of modules
//! (`modules` in the description, catalogue in `modules.rs`) plus parameter
//! values. A machine has one or two setting pistons (A, B); piston A is fed by
//! setting chamber A, piston B by its own chamber B or by system pressure.

use std::any::Any;
use std::path::Path;
use std::sync::Arc;

use crate::description::Description;
use crate::model::chamber::{effective_bulk_modulus, orifice_flow};
use crate::model::losses::{LossModel, PortResult};
use crate::model::mechanism::{self, Mechanism};
use crate::model::modules::{self, Lookup, Spring, SLOTS};
use crate::model::pulsation::{PulsationMode, PulsationTable};
use crate::model::pumping_group::PumpingGroup;
use crate::model::swivel::{at_rest_mode, reactions, Friction, SwivelMode, STOP_TOLERANCE};
use crate::params::{ParamReader, ParamSpec};
use crate::registry::{
    Causality, EnumType, Provenance, Registry, Store, Values, VarSpec, Variability,
};
use crate::sim::{Advance, Integrator, OdeSystem, State, NEVENT, NMAX};
use crate::slave::{Category, Logger, ModelError, Severity, SimModel, StepOutcome};
use crate::units::u;

const G_LIMITS: &str = "swivel limits";
const G_SWIVEL: &str = "swivel inertia and friction";
const G_CHAMBER: &str = "setting chamber";
const G_OTHER: &str = "other machine data";
const G_LOSS: &str = "mechanical and volumetric losses";
const G_PULS: &str = "piston pulsation torque";
const G_SCALE: &str = "force scaling factors";

const DEG: f64 = std::f64::consts::PI / 180.0;

/// Internal steps allowed in one communication step; beyond it the step is
/// discarded at the time reached, so a huge step never hangs the importer.
pub const STEP_BUDGET: u64 = 200_000;

/// Port pressure (absolute) below which a warning is logged [Pa].
pub const LOW_PRESSURE_WARNING: f64 = 0.8e5;

/// Default relative tolerance when the importer gives none.
pub const DEFAULT_RTOL: f64 = 1e-6;

/// Chamber names.
const CH: [&str; 2] = ["A", "B"];

/// The module choice of a description: the choice name per slot.
#[derive(Debug, Clone, PartialEq)]
pub struct Choice {
    pub names: Vec<&'static str>,
}

impl Choice {
    fn of(&self, key: &str) -> &'static str {
        self.names[modules::slot_index(key)]
    }
    /// Setting pistons present: (name, mechanism kind).
    fn pistons(&self) -> Vec<(&'static str, &'static str)> {
        let mut v = vec![("A", self.of("setting_piston_A"))];
        if self.of("setting_piston_B") != "none" {
            v.push(("B", self.of("setting_piston_B")));
        }
        v
    }
    fn chambers(&self) -> usize {
        if self.of("setting_piston_B") != "none"
            && self.of("setting_piston_B_pressure") == "chamber_B"
        {
            2
        } else {
            1
        }
    }
}

fn read_choice(desc: &Description, errors: &mut Vec<String>) -> Choice {
    let mut names = Vec::new();
    for s in SLOTS {
        let allowed = || s.choices.iter().map(|c| c.0).collect::<Vec<_>>().join(", ");
        let given = desc.modules.get(s.key).map(|x| x.as_str()).or(s.default);
        match given {
            None => {
                errors.push(format!(
                    "field 'modules.{}' is missing; allowed: {}",
                    s.key,
                    allowed()
                ));
                names.push(s.choices[0].0);
            }
            Some(v) => match s.choices.iter().find(|c| c.0 == v) {
                Some(c) => names.push(c.0),
                None => {
                    errors.push(format!(
                        "field 'modules.{}': '{v}' is not a module; allowed: {}",
                        s.key,
                        allowed()
                    ));
                    names.push(s.choices[0].0);
                }
            },
        }
    }
    for k in desc.modules.keys() {
        if !SLOTS.iter().any(|s| s.key == k) {
            errors.push(format!(
                "field 'modules.{k}' is not a module slot; allowed: {}",
                SLOTS.iter().map(|s| s.key).collect::<Vec<_>>().join(", ")
            ));
        }
    }
    Choice { names }
}

/// A choice with every slot at its first module but two pistons and two
/// chambers: the largest variable set.
fn widest(base: &Choice) -> Choice {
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
fn union_specs(base: &Choice) -> Vec<ParamSpec> {
    let mut out: Vec<ParamSpec> = Vec::new();
    let mut add = |c: &Choice| {
        for s in parameter_specs(c) {
            if !out.iter().any(|o| o.name == s.name) {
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
    out
}

/// Parameter specifications of a module choice, in registry order.
pub fn parameter_specs(choice: &Choice) -> Vec<ParamSpec> {
    let p = ParamSpec::new;
    let mut v = vec![
        p(
            "swivel.beta_max",
            "rad",
            G_LIMITS,
            "Maximum swivel angle (end stop)",
        )
        .range(-45.0 * DEG, 45.0 * DEG),
        p(
            "swivel.beta_min",
            "rad",
            G_LIMITS,
            "Minimum swivel angle (end stop)",
        )
        .range(-45.0 * DEG, 45.0 * DEG),
        p(
            "swivel.beta_start",
            "rad",
            G_LIMITS,
            "Swivel angle at the start time",
        )
        .range(-45.0 * DEG, 45.0 * DEG),
        p(
            "swivel.velocity_start",
            "rad/s",
            G_LIMITS,
            "Swivel velocity at the start time",
        )
        .range(-100.0, 100.0)
        .display("deg/s"),
        p(
            "swivel.J",
            "kg.m2",
            G_SWIVEL,
            "Inertia of the swash plate (or yoke) about the swivel axis",
        )
        .range(1e-7, 10.0),
        p(
            "friction.viscous",
            "N.m.s/rad",
            G_SWIVEL,
            "Viscous friction coefficient of the swivel bearing",
        )
        .range(0.0, 1e4)
        .tunable(),
        p(
            "friction.coulomb",
            "N.m",
            G_SWIVEL,
            "Coulomb friction torque of the swivel bearing",
        )
        .range(0.0, 1e5)
        .tunable(),
        p(
            "friction.stiction",
            "N.m",
            G_SWIVEL,
            "Stiction (breakaway) torque of the swivel bearing",
        )
        .range(0.0, 1e5)
        .tunable(),
        p(
            "friction.stick_band",
            "rad/s",
            G_SWIVEL,
            "Karnopp stick band: below this speed a decelerating swivel sticks",
        )
        .range(0.0, 1.0)
        .display("deg/s")
        .tunable(),
    ];
    let pistons = choice.pistons();
    for (name, kind) in &pistons {
        let prefix = format!("setting_piston_{name}.");
        v.extend(modules::setting_mechanism_specs(kind, &prefix));
        v.extend(modules::setting_piston_specs(&prefix, *name == "A"));
    }
    for c in CH.iter().take(choice.chambers()) {
        v.extend([
            p(
                &format!("chamber_{c}.dead_volume"),
                "m3",
                G_CHAMBER,
                "Setting chamber volume at zero piston travel",
            )
            .range(1e-8, 1e-2),
            p(
                &format!("chamber_{c}.leak_conductance"),
                "m3/(s.Pa)",
                G_CHAMBER,
                "Laminar clearance leakage from the chamber to the case",
            )
            .range(0.0, 1e-8),
            p(
                &format!("chamber_{c}.lubrication_d"),
                "m",
                G_CHAMBER,
                "Diameter of a lubrication orifice from the chamber to the case (sharp-edged, the metering edges' Cd; 0: none)",
            )
            .range(0.0, 5e-3)
            .default(0.0, Provenance::Assumed, "no lubrication orifice (the thesis's appendix A varies it)"),
            p(
                &format!("chamber_{c}.p_start"),
                "Pa",
                G_CHAMBER,
                "Chamber pressure at the start time (valve mode)",
            )
            .range(0.0, 1e8),
        ]);
    }
    v.extend([
        p(
            "chamber.bulk_modulus",
            "Pa",
            G_CHAMBER,
            "Bulk modulus of the oil in the setting chambers",
        )
        .range(1e7, 1e10),
        p(
            "chamber.p_knee",
            "Pa",
            G_CHAMBER,
            "Pressure below which the effective bulk modulus falls (air release, cavitation)",
        )
        .range(1e3, 1e6)
        .default(1e5, Provenance::Assumed, "1 bar"),
        p(
            "chamber.Cd",
            "1",
            G_CHAMBER,
            "Discharge coefficient of the metering edges",
        )
        .range(0.1, 1.0),
        p("chamber.rho", "kg/m3", G_CHAMBER, "Oil density").range(500.0, 1500.0),
        p(
            "chamber.dp_transition",
            "Pa",
            G_CHAMBER,
            "Pressure drop of the laminar-turbulent transition of the metering edges",
        )
        .range(1.0, 1e6),
    ]);
    v.extend(modules::spring_specs(choice.of("servo_spring")));
    v.extend(modules::group_specs(choice.of("pumping_group")));
    v.extend([
        p("machine.displacement_catalogue", "m3", G_OTHER, "Catalogue maximum displacement per revolution").range(1e-7, 1e-2),
        p("machine.pressure_rated", "Pa", G_OTHER, "Rated (continuous) pressure; above it a warning is logged").range(1e5, 1e9),
        p("machine.speed_rated", "rad/s", G_OTHER, "Rated maximum shaft speed; above it a warning is logged").range(1.0, 2e3),
        p("machine.speed_min", "rad/s", G_OTHER, "Rated minimum shaft speed (negative: reverse rotation is rated); below it a warning is logged")
            .range(-2e3, 2e3)
            .default(0.0, Provenance::Assumed, "unidirectional: reverse rotation is not rated"),
        p("losses.leak_internal", "m3/(s.Pa)", G_LOSS, "Cross-port laminar leakage coefficient").range(0.0, 1e-9),
        p("losses.leak_external", "m3/(s.Pa)", G_LOSS, "Leakage coefficient of each port to the case drain").range(0.0, 1e-9),
        p("losses.compression_volume", "m3", G_LOSS, "Dead volume compressed per revolution (compressibility flow loss)").range(0.0, 1e-2),
        p("losses.friction_viscous", "N.m.s/rad", G_LOSS, "Viscous shaft friction coefficient").range(0.0, 100.0),
        p("losses.friction_coulomb", "N.m", G_LOSS, "Constant Coulomb shaft friction torque").range(0.0, 1e4),
        p("losses.friction_pressure", "1", G_LOSS, "Pressure-dependent shaft friction: torque = value * Vmax * |pB - pA| / (2 pi)").range(0.0, 0.5),
        p("losses.speed_smoothing", "rad/s", G_LOSS, "Speed over which the Coulomb shaft friction fades in around standstill")
            .range(1e-3, 100.0)
            .default(1.0, Provenance::Assumed, "numerical smoothing"),
    ]);
    for (n, d) in [
        ("setting_piston", "setting piston forces"),
        ("servo_spring", "servo spring force"),
        ("pumping_group", "pumping-group inertial torque"),
        ("pulsation", "pressure-pulsation torque"),
    ] {
        v.push(
            p(
                &format!("scale.{n}"),
                "1",
                G_SCALE,
                &format!("Scaling factor of the {d} (tuning; the thesis allows +/-3 %)"),
            )
            .range(0.5, 1.5)
            .tunable()
            .default(1.0, Provenance::Assumed, "no scaling"),
        );
    }
    v
}

/// (name, SI unit, display unit, description, inputs with direct feed-through)
type OutputSpec = (
    String,
    &'static str,
    Option<&'static str>,
    String,
    Vec<String>,
);

fn ins(names: &[&str]) -> Vec<String> {
    names.iter().map(|s| s.to_string()).collect()
}

/// Output specifications in the order `MachineModel::output_values` fills them.
fn output_specs(choice: &Choice) -> Vec<OutputSpec> {
    let o = |n: &str, un: &'static str, d: &str, deps: Vec<String>| {
        (n.to_string(), un, None, d.to_string(), deps)
    };
    let mut all_p: Vec<String> = ins(&["shaft_speed", "p_A", "p_B", "p_case"]);
    for c in CH.iter().take(choice.chambers()) {
        all_p.push(format!("chamber_{c}.p_measured"));
    }
    let mut v = vec![
        o(
            "swivel_angle",
            "rad",
            "Swivel angle (swash plate or yoke)",
            vec![],
        ),
        (
            "swivel_velocity".into(),
            "rad/s",
            Some("deg/s"),
            "Swivel angular velocity".into(),
            vec![],
        ),
        o(
            "displacement_fraction",
            "1",
            "Displacement over maximum displacement (negative over centre)",
            vec![],
        ),
        o(
            "displacement",
            "m3",
            "Geometric displacement per revolution at the current swivel angle",
            vec![],
        ),
        o(
            "Q_A",
            "m3/s",
            "Flow into the machine at port A",
            ins(&["shaft_speed", "p_A", "p_B", "p_case"]),
        ),
        o(
            "Q_B",
            "m3/s",
            "Flow into the machine at port B",
            ins(&["shaft_speed", "p_A", "p_B", "p_case"]),
        ),
        o(
            "Q_case",
            "m3/s",
            "Flow into the machine at the case drain (negative: leakage out)",
            ins(&["p_A", "p_B", "p_case"]),
        ),
        o(
            "shaft_torque",
            "N.m",
            "Torque applied by the shaft to the machine (positive: pump input)",
            ins(&["shaft_speed", "p_A", "p_B"]),
        ),
    ];
    for (name, _) in choice.pistons() {
        let mut deps = ins(&["p_B", "p_case"]);
        if name == "A" || choice.chambers() == 2 {
            deps.push(format!("chamber_{name}.p_measured"));
        }
        v.extend([
            o(
                &format!("setting_piston_{name}.position"),
                "m",
                "Setting piston travel from its position at the max swivel angle (LVDT signal)",
                vec![],
            ),
            o(
                &format!("setting_piston_{name}.velocity"),
                "m/s",
                "Setting piston velocity",
                vec![],
            ),
            o(
                &format!("setting_piston_{name}.force"),
                "N",
                "Net pressure force on the setting piston (scaled)",
                deps.clone(),
            ),
            o(
                &format!("setting_piston_{name}.torque"),
                "N.m",
                "Torque of the setting piston on the swivel",
                deps,
            ),
        ]);
    }
    for c in CH.iter().take(choice.chambers()) {
        let m = format!("chamber_{c}.p_measured");
        v.extend([
            o(
                &format!("chamber_{c}.pressure"),
                "Pa",
                "Setting chamber pressure (absolute)",
                vec![m.clone()],
            ),
            o(
                &format!("chamber_{c}.Q_leak"),
                "m3/s",
                "Leakage from the setting chamber to the case (clearance leakage plus the lubrication orifice)",
                vec![m, "p_case".into()],
            ),
        ]);
    }
    let mut vdeps = ins(&[
        "valve.p_supply",
        "valve.p_tank",
        "valve.area_PA",
        "valve.area_AT",
    ]);
    if choice.chambers() == 2 {
        vdeps.extend(ins(&["valve.area_PB", "valve.area_BT"]));
    }
    v.extend([
        o("valve.Q_supply", "m3/s", "Flow drawn from the control supply through the P edges (valve mode)", vdeps.clone()),
        o("valve.Q_tank", "m3/s", "Flow returned to tank through the T edges (valve mode)", vdeps),
        o("torque.setting_piston", "N.m", "Torque of the setting pistons on the swivel", all_p.clone()),
        o("torque.servo_spring", "N.m", "Torque of the servo spring on the swivel", vec![]),
        o("torque.pumping_group", "N.m", "Inertial torque of the pumping pistons on the swivel", ins(&["shaft_speed"])),
        o("torque.pulsation", "N.m", "Pressure-pulsation torque of the pumping pistons on the swivel", ins(&["p_A", "p_B"])),
        o("torque.active", "N.m", "Sum of the active torques (setting pistons, spring, pumping group, pulsation)", all_p.clone()),
        o("torque.friction", "N.m", "Friction torque of the swivel bearing (stick reaction while stuck)", all_p.clone()),
        o("torque.stop_reaction", "N.m", "Reaction torque of the end stops", all_p.clone()),
        o("torque.resultant", "N.m", "Resultant torque on the swivel (active + friction + stop)", all_p.clone()),
        o("torque.Mx", "N.m", "Moment of the setting piston forces about the x axis (loads the swivel bearing; information)", all_p.clone()),
        o("torque.Mz", "N.m", "Moment of the setting piston forces about the z axis (information)", all_p),
        o("swivel_inertia_effective", "kg.m2", "Swivel inertia with the reflected piston masses", vec![]),
        ("shaft_angle".into(), "rad", None, "Shaft angle of piston 1 from its bottom dead centre, in [0, 2 pi)".into(), vec![]),
        o("power.loss", "W", "Power lost in the machine: friction and leakage (>= 0)", ins(&["shaft_speed", "p_A", "p_B", "p_case"])),
        o("power.loss_friction", "W", "Shaft friction loss", ins(&["shaft_speed", "p_A", "p_B"])),
        o("power.loss_leakage", "W", "Internal and external leakage loss", ins(&["shaft_speed", "p_A", "p_B", "p_case"])),
        o("power.shaft", "W", "Mechanical power into the machine at the shaft", ins(&["shaft_speed", "p_A", "p_B"])),
    ]);
    v
}

fn input_specs(choice: &Choice) -> Vec<VarSpec> {
    let bar = 1e5;
    let mut v = vec![
        VarSpec::real_input(
            "shaft_speed",
            u("rad/s"),
            1500.0 * std::f64::consts::TAU / 60.0,
        )
        .describe("Shaft speed")
        .range(Some(-2e3), Some(2e3)),
        VarSpec::real_input("p_A", u("Pa"), bar)
            .describe("Pressure at port A (absolute)")
            .range(Some(0.0), Some(1e9)),
        VarSpec::real_input("p_B", u("Pa"), bar)
            .describe("Pressure at port B (absolute)")
            .range(Some(0.0), Some(1e9)),
        VarSpec::real_input("p_case", u("Pa"), bar)
            .describe("Case drain pressure (absolute)")
            .range(Some(0.0), Some(1e9)),
    ];
    for c in CH.iter().take(choice.chambers()) {
        v.push(
            VarSpec::real_input(&format!("chamber_{c}.p_measured"), u("Pa"), bar)
                .describe(&format!("Setting chamber {c} pressure (absolute), used in control_mode = measured_pressure"))
                .range(Some(0.0), Some(1e9)),
        );
    }
    for c in CH.iter().take(choice.chambers()) {
        v.push(
            VarSpec::real_input(&format!("valve.area_P{c}"), u("m2"), 0.0)
                .describe(&format!("Open area of the P->{c} metering edge into setting chamber {c}, used in control_mode = valve"))
                .range(Some(0.0), Some(1e-2)),
        );
        v.push(
            VarSpec::real_input(&format!("valve.area_{c}T"), u("m2"), 0.0)
                .describe(&format!("Open area of the {c}->T metering edge from setting chamber {c}, used in control_mode = valve"))
                .range(Some(0.0), Some(1e-2)),
        );
    }
    v.extend([
        VarSpec::real_input("valve.p_supply", u("Pa"), bar)
            .describe(
                "Control supply pressure at the P edges (absolute), used in control_mode = valve",
            )
            .range(Some(0.0), Some(1e9)),
        VarSpec::real_input("valve.p_tank", u("Pa"), bar)
            .describe("Tank pressure at the T edges (absolute), used in control_mode = valve")
            .range(Some(0.0), Some(1e9)),
    ]);
    v
}

/// Everything a description produces.
struct Built {
    registry: Registry,
    choice: Choice,
    tables: Tables,
}

/// Pulsation tables for pump and motor operation (the same table when the
/// machine gives one).
#[derive(Debug, Clone, Default)]
pub struct Tables {
    pub pump: Option<Arc<PulsationTable>>,
    pub motor: Option<Arc<PulsationTable>>,
}

fn read_table(dir: &Path, name: &str, errors: &mut Vec<String>) -> Option<Arc<PulsationTable>> {
    let path = dir.join(name);
    match std::fs::read_to_string(&path) {
        Ok(text) => match PulsationTable::parse(&text, &path.display().to_string()) {
            Ok(t) => Some(Arc::new(t)),
            Err(e) => {
                errors.push(e);
                None
            }
        },
        Err(e) => {
            errors.push(format!(
                "{}: cannot read pulsation table: {e}",
                path.display()
            ));
            None
        }
    }
}

fn build(desc: &Description, resource_dir: Option<&Path>) -> Result<Built, String> {
    let mut errors = Vec::new();
    let choice = read_choice(desc, &mut errors);
    let mut enum_types = Vec::new();
    let mut specs = Vec::new();
    for (i, s) in SLOTS.iter().enumerate() {
        enum_types.push(EnumType {
            name: format!("{}_choice", s.key),
            description: s.description.to_string(),
            items: s
                .choices
                .iter()
                .map(|(a, b)| (a.to_string(), b.to_string()))
                .collect(),
        });
        let idx = s
            .choices
            .iter()
            .position(|c| c.0 == choice.names[i])
            .unwrap_or(0) as i32
            + 1;
        specs.push(
            VarSpec::enum_parameter(&format!("module.{}", s.key), i, idx)
                .describe(&format!("{} (module choice)", s.description))
                .group("modules"),
        );
    }
    let mut reader = ParamReader::new(desc);
    let specs_list = if desc.generic {
        union_specs(&choice)
    } else {
        parameter_specs(&choice)
    };
    let io_choice = if desc.generic {
        widest(&choice)
    } else {
        choice.clone()
    };
    for spec in specs_list {
        let (_, v) = reader.read(&spec);
        specs.push(v);
    }
    reader.check_unused();
    if let Err(e) = reader.finish() {
        errors.push(e);
    }
    let pump_name = desc
        .resources
        .iter()
        .find(|r| r.contains("pulsation") && !r.contains("pulsation_motor"))
        .cloned();
    let motor_name = desc
        .resources
        .iter()
        .find(|r| r.contains("pulsation_motor"))
        .cloned();
    let mut tables = Tables::default();
    if choice.of("pulsation") != "off" {
        match (&pump_name, resource_dir) {
            (None, _) => {
                errors.push("field 'resources': pulsation mode 'mean' or 'table' needs a pulsation table file (name containing 'pulsation')".into())
            }
            (Some(n), Some(dir)) => {
                tables.pump = read_table(dir, n, &mut errors);
                tables.motor = match &motor_name {
                    Some(m) => read_table(dir, m, &mut errors),
                    None => tables.pump.clone(),
                };
            }
            (Some(_), None) => {}
        }
    }
    specs.push(
        VarSpec::string_parameter("pulsation.table", pump_name.as_deref().unwrap_or(""))
            .describe("Pulsation table file (pump operation) in the FMU's resources folder")
            .group(G_PULS),
    );
    specs.push(
        VarSpec::string_parameter(
            "pulsation.table_motor",
            motor_name.as_deref().or(pump_name.as_deref()).unwrap_or(""),
        )
        .describe("Pulsation table file (motor operation) in the FMU's resources folder")
        .group(G_PULS),
    );
    for (name, unit, d, group) in [
        (
            "machine.displacement_max",
            "m3",
            "Geometric displacement at the max swivel angle",
            G_OTHER,
        ),
        (
            "setting_piston_A.stroke",
            "m",
            "Setting piston A travel between the max and min swivel angles",
            modules::G_SPM,
        ),
    ] {
        let mut c = VarSpec::real_output(name, u(unit)).describe(d);
        c.causality = Causality::CalculatedParameter;
        c.variability = Variability::Fixed;
        c.group = Some(group.into());
        specs.push(c);
    }
    specs.extend(input_specs(&io_choice));
    for (name, unit, display, d, deps) in output_specs(&io_choice) {
        let deps: Vec<&str> = deps.iter().map(|s| s.as_str()).collect();
        let mut o = VarSpec::real_output(&name, u(unit))
            .describe(&d)
            .depends(&deps);
        if let Some(du) = display {
            o.display_unit = Some(du);
        }
        specs.push(o);
    }
    specs.push(
        VarSpec::integer_output("swivel_state")
            .describe("Swivel mode: 0 moving, 1 stuck (stiction), 2 at min stop, 3 at max stop"),
    );
    specs.push(
        VarSpec::integer_output("operating_mode")
            .describe("1: pump (delivers into the higher-pressure port), -1: motor, 0: no flow"),
    );
    if !errors.is_empty() {
        return Err(errors.join("\n"));
    }
    let registry = Registry::build(specs, enum_types)?;
    // Consistency checks that need several values: build the machine once.
    let values = registry.start_values();
    Machine::from_values(&registry, &values, &tables)
        .map_err(|e| format!("inconsistent machine: {e}"))?;
    Ok(Built {
        registry,
        choice,
        tables,
    })
}

/// The registry of a machine description.
pub fn registry(desc: &Description, resource_dir: Option<&Path>) -> Result<Registry, String> {
    build(desc, resource_dir).map(|b| b.registry)
}

/// Name lookup over a registry and a value store (construction only).
struct ValueLookup<'a> {
    reg: &'a Registry,
    values: &'a Values,
}

impl Lookup for ValueLookup<'_> {
    fn get(&self, name: &str) -> f64 {
        match self.reg.by_name(name) {
            Some(v) if v.var_type.store() == Store::Real => self.values.reals[v.slot],
            Some(v) if v.var_type.store() == Store::Integer => self.values.integers[v.slot] as f64,
            _ => 0.0,
        }
    }
}

impl ValueLookup<'_> {
    /// The module choice held in the Enumeration parameters.
    fn module_choice(&self) -> Result<Choice, String> {
        SLOTS
            .iter()
            .map(|s| self.choice(s.key))
            .collect::<Result<Vec<_>, _>>()
            .map(|names| Choice { names })
    }

    fn choice(&self, slot: &str) -> Result<&'static str, String> {
        let i = modules::slot_index(slot);
        let k = self.get(&format!("module.{slot}")) as i32;
        SLOTS[i]
            .choices
            .get((k - 1).max(0) as usize)
            .map(|c| c.0)
            .ok_or_else(|| format!("module.{slot} = {k} is not a module"))
    }
}

/// Where a setting piston's pressure comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PistonPressure {
    /// Setting chamber with this index (0: A, 1: B).
    Chamber(usize),
    /// System pressure (port B).
    PortB,
}

/// One setting piston.
#[derive(Debug, Clone)]
pub struct SettingPiston {
    pub name: &'static str,
    pub mechanism: Arc<dyn Mechanism>,
    /// Piston and link mass [kg].
    pub mass: f64,
    /// Area under the piston's own pressure [m2].
    pub a_control: f64,
    /// Opposing area under system pressure [m2].
    pub a_bias: f64,
    pub pressure: PistonPressure,
}

/// A setting chamber's own parameters.
#[derive(Debug, Clone, Copy)]
pub struct ChamberData {
    /// Volume at zero piston travel [m3].
    pub dead_volume: f64,
    /// Leakage conductance to the case [m3/(s.Pa)].
    pub leak: f64,
    /// Area of the lubrication orifice to the case [m2] (0: none).
    pub lubrication_area: f64,
    /// Index of the piston the chamber feeds.
    pub piston: usize,
}

/// The assembled physical machine (SI values, modules).
#[derive(Debug, Clone)]
pub struct Machine {
    pub beta_min: f64,
    pub beta_max: f64,
    pub j_swivel: f64,
    pub friction: Friction,
    pub pistons: Vec<SettingPiston>,
    pub chambers: Vec<ChamberData>,
    pub spring: Option<Spring>,
    pub group: Arc<dyn PumpingGroup>,
    pub pulsation: PulsationMode,
    pub tables: Tables,
    pub losses: LossModel,
    pub valve_mode: bool,
    pub bulk: f64,
    pub p_knee: f64,
    pub cd: f64,
    pub rho: f64,
    pub dp_t: f64,
    pub scale: [f64; 4],
    pub v_max: f64,
    pub p_rated: f64,
    pub w_rated: f64,
    pub w_min: f64,
}

impl Machine {
    fn from_values(reg: &Registry, values: &Values, tables: &Tables) -> Result<Machine, String> {
        let lk = ValueLookup { reg, values };
        let g = |n: &str| lk.get(n);
        let (beta_min, beta_max) = (g("swivel.beta_min"), g("swivel.beta_max"));
        if beta_min >= beta_max {
            return Err(format!(
                "swivel.beta_min ({:.3} deg) must be below swivel.beta_max ({:.3} deg)",
                beta_min.to_degrees(),
                beta_max.to_degrees()
            ));
        }
        let b0 = g("swivel.beta_start");
        if b0 < beta_min || b0 > beta_max {
            return Err(format!(
                "swivel.beta_start ({:.3} deg) must lie between the end stops ({:.3} .. {:.3} deg)",
                b0.to_degrees(),
                beta_min.to_degrees(),
                beta_max.to_degrees()
            ));
        }
        let mut pistons = Vec::new();
        let mut chambers = Vec::new();
        let b_kind = lk.choice("setting_piston_B")?;
        let b_own_chamber = lk.choice("setting_piston_B_pressure")? == "chamber_B";
        let mut list = vec![("A", lk.choice("setting_piston_A")?)];
        if b_kind != "none" {
            list.push(("B", b_kind));
        }
        for (i, (name, kind)) in list.iter().enumerate() {
            let prefix = format!("setting_piston_{name}.");
            let mech = modules::build_setting_mechanism(
                kind,
                &prefix,
                &lk,
                beta_min,
                beta_max,
                *name == "B",
            )?;
            mechanism::check_range(
                mech.as_ref(),
                beta_min,
                beta_max,
                &format!("setting piston {name} mechanism"),
            )?;
            let dc = g(&format!("{prefix}d_control"));
            let db = g(&format!("{prefix}d_bias"));
            if db >= dc {
                return Err(format!(
                    "{prefix}d_bias ({:.2} mm) must be smaller than {prefix}d_control ({:.2} mm)",
                    db * 1e3,
                    dc * 1e3
                ));
            }
            let pressure = if *name == "A" || b_own_chamber {
                chambers.push(ChamberData {
                    dead_volume: g(&format!("chamber_{name}.dead_volume")),
                    leak: g(&format!("chamber_{name}.leak_conductance")),
                    lubrication_area: {
                        let d = g(&format!("chamber_{name}.lubrication_d"));
                        std::f64::consts::PI * d * d / 4.0
                    },
                    piston: i,
                });
                PistonPressure::Chamber(chambers.len() - 1)
            } else {
                PistonPressure::PortB
            };
            pistons.push(SettingPiston {
                name,
                mechanism: mech,
                mass: g(&format!("{prefix}mass")),
                a_control: std::f64::consts::PI * dc * dc / 4.0,
                a_bias: std::f64::consts::PI * db * db / 4.0,
                pressure,
            });
        }
        let spring = modules::build_spring(lk.choice("servo_spring")?, &lk)?;
        if let Some(sp) = &spring {
            mechanism::check_range(
                sp.mechanism.as_ref(),
                beta_min,
                beta_max,
                "servo spring mechanism",
            )?;
            for b in [beta_min, beta_max] {
                let l = sp.length(sp.mechanism.kinematics(b).x);
                if l <= 0.0 {
                    return Err(format!(
                        "servo spring length is {:.2} mm at {:.2} deg: it must stay positive",
                        l * 1e3,
                        b.to_degrees()
                    ));
                }
            }
        }
        let group = modules::build_group(
            lk.choice("pumping_group")?,
            &lk,
            g("pumping_group.z") as i32,
            beta_max.abs().max(beta_min.abs()),
        )?;
        let pulsation = match lk.choice("pulsation")? {
            "off" => PulsationMode::Off,
            "mean" => PulsationMode::Mean,
            _ => PulsationMode::Table,
        };
        if pulsation != PulsationMode::Off && tables.pump.is_none() {
            return Err("pulsation mode 'mean' or 'table' needs a pulsation table".into());
        }
        let v_max = group.displacement(beta_max.abs().max(beta_min.abs())).abs();
        Ok(Machine {
            beta_min,
            beta_max,
            j_swivel: g("swivel.J"),
            friction: Friction {
                viscous: g("friction.viscous"),
                coulomb: g("friction.coulomb"),
                stiction: g("friction.stiction"),
                stick_band: g("friction.stick_band"),
            },
            pistons,
            chambers,
            spring,
            group,
            pulsation,
            tables: tables.clone(),
            losses: LossModel {
                k_int: g("losses.leak_internal"),
                k_ext: g("losses.leak_external"),
                v_comp: g("losses.compression_volume"),
                bulk_modulus: g("chamber.bulk_modulus"),
                c_visc: g("losses.friction_viscous"),
                t_coulomb: g("losses.friction_coulomb"),
                c_press: g("losses.friction_pressure"),
                v_max,
                w_smooth: g("losses.speed_smoothing"),
            },
            valve_mode: lk.choice("control_mode")? == "valve",
            bulk: g("chamber.bulk_modulus"),
            p_knee: g("chamber.p_knee"),
            cd: g("chamber.Cd"),
            rho: g("chamber.rho"),
            dp_t: g("chamber.dp_transition"),
            scale: [
                g("scale.setting_piston"),
                g("scale.servo_spring"),
                g("scale.pumping_group"),
                g("scale.pulsation"),
            ],
            v_max,
            p_rated: g("machine.pressure_rated"),
            w_rated: g("machine.speed_rated"),
            w_min: g("machine.speed_min"),
        })
    }

    /// Travel of setting piston A between the stops [m].
    pub fn stroke(&self) -> f64 {
        let m = &self.pistons[0].mechanism;
        (m.kinematics(self.beta_min).x - m.kinematics(self.beta_max).x).abs()
    }
}

/// Inputs held over a step.
#[derive(Debug, Clone, Copy, Default)]
pub struct Inputs {
    pub w: f64,
    pub pa: f64,
    pub pb: f64,
    pub pcase: f64,
    /// Measured chamber pressures (A, B).
    pub p_meas: [f64; 2],
    /// P->chamber edge areas (A, B).
    pub a_p: [f64; 2],
    /// chamber->T edge areas (A, B).
    pub a_t: [f64; 2],
    pub p_sup: f64,
    pub p_tank: f64,
}

/// Quantities of one setting piston at an instant.
#[derive(Debug, Clone, Copy, Default)]
pub struct PistonState {
    pub x: f64,
    pub dx: f64,
    pub force: f64,
    pub torque: f64,
}

/// Torques and internal quantities at one instant.
#[derive(Debug, Clone, Copy, Default)]
pub struct Forces {
    pub t_setting: f64,
    pub t_spring: f64,
    pub t_group: f64,
    pub t_pulsation: f64,
    pub j_eff: f64,
    pub pistons: [PistonState; 2],
    /// Chamber pressures (A, B).
    pub p_ch: [f64; 2],
    /// Net flow into each chamber through its edges [m3/s].
    pub q_in: [f64; 2],
    pub q_leak: [f64; 2],
    pub q_sup: f64,
    pub q_tank: f64,
    pub mx: f64,
    pub mz: f64,
}

impl Forces {
    pub fn active(&self) -> f64 {
        self.t_setting + self.t_spring + self.t_group + self.t_pulsation
    }
}

impl Machine {
    /// Chamber pressures and torques at a state; `p_state` holds the chamber
    /// pressure states (valve mode).
    pub fn forces(
        &self,
        inp: &Inputs,
        beta: f64,
        dbeta: f64,
        phi: f64,
        p_state: [f64; 2],
    ) -> Forces {
        let mut f = Forces::default();
        for (c, ch) in self.chambers.iter().enumerate() {
            let p = if self.valve_mode {
                // The state can undershoot zero by a few Pa in an emptied
                // chamber (integration error where the bulk modulus
                // vanishes); an absolute pressure is never negative.
                p_state[c].max(0.0)
            } else {
                inp.p_meas[c]
            };
            f.p_ch[c] = p;
            f.q_leak[c] = ch.leak * (p - inp.pcase)
                + orifice_flow(
                    ch.lubrication_area,
                    p - inp.pcase,
                    self.cd,
                    self.rho,
                    self.dp_t,
                );
            if self.valve_mode {
                let qs = orifice_flow(inp.a_p[c], inp.p_sup - p, self.cd, self.rho, self.dp_t);
                let qt = orifice_flow(inp.a_t[c], p - inp.p_tank, self.cd, self.rho, self.dp_t);
                f.q_in[c] = qs - qt;
                f.q_sup += qs;
                f.q_tank += qt;
            }
        }
        let mut j_sp = 0.0;
        for (i, sp) in self.pistons.iter().enumerate() {
            let k = sp.mechanism.kinematics(beta);
            let p = match sp.pressure {
                PistonPressure::Chamber(c) => f.p_ch[c],
                PistonPressure::PortB => inp.pb,
            };
            let force =
                self.scale[0] * ((p - inp.pcase) * sp.a_control - (inp.pb - inp.pcase) * sp.a_bias);
            let torque = force * k.dx - sp.mass * k.dx * k.ddx * dbeta * dbeta;
            j_sp += sp.mass * k.dx * k.dx;
            f.t_setting += torque;
            f.pistons[i] = PistonState {
                x: k.x,
                dx: k.dx,
                force,
                torque,
            };
            if let Some((mx, mz)) = sp.mechanism.side_moments(beta, force) {
                f.mx += mx;
                f.mz += mz;
            }
        }
        if let Some(s) = &self.spring {
            let ks = s.mechanism.kinematics(beta);
            let force = self.scale[1] * s.k * (s.free_length - s.length(ks.x)).max(0.0);
            f.t_spring = force * ks.dx;
        }
        let (j_pg, t_pg) = self.group.inertia(beta, dbeta, phi, inp.w, 0.0);
        f.t_group = self.scale[2] * t_pg;
        f.j_eff = self.j_swivel + j_sp + self.scale[2] * j_pg;
        f.t_pulsation = self.pulsation_torque(inp, beta, phi);
        f
    }

    /// Pressure-pulsation torque: pump or motor table by the operating mode,
    /// read at the shaft angle (port B pressurised) or half a turn later
    /// (port A pressurised).
    fn pulsation_torque(&self, inp: &Inputs, beta: f64, phi: f64) -> f64 {
        if self.pulsation == PulsationMode::Off {
            return 0.0;
        }
        let pumping = self.group.displacement(beta) * inp.w * (inp.pb - inp.pa) >= 0.0;
        let tab = if pumping {
            &self.tables.pump
        } else {
            &self.tables.motor
        };
        let Some(tab) = tab else { return 0.0 };
        let sc = self.scale[3] * (inp.pb - inp.pa).abs() / tab.dp_ref;
        if self.pulsation == PulsationMode::Table {
            let phi_eff = if inp.pb >= inp.pa {
                phi
            } else {
                phi + std::f64::consts::PI
            };
            let (f, y) = tab.at(phi_eff);
            self.group.pressure_torque(beta, sc * f, y)
        } else {
            let y = if tab.mean_force.abs() > 0.0 {
                tab.mean_moment / tab.mean_force
            } else {
                0.0
            };
            self.group.pressure_torque(beta, sc * tab.mean_force, y)
        }
    }

    /// Port flows and shaft torque.
    pub fn ports(&self, inp: &Inputs, beta: f64) -> PortResult {
        self.losses.evaluate(
            self.group.displacement(beta),
            inp.w,
            inp.pa,
            inp.pb,
            inp.pcase,
        )
    }
}

/// State layout: [beta, dbeta, phi, p_chamber_A, p_chamber_B].
const IB: usize = 0;
const IV: usize = 1;
const IPHI: usize = 2;
const IP: usize = 3;

#[inline]
fn pstate(y: &State) -> [f64; 2] {
    [y[IP], y[IP + 1]]
}

struct Piece<'a> {
    m: &'a Machine,
    inp: &'a Inputs,
    mode: SwivelMode,
    rtol: f64,
}

impl OdeSystem for Piece<'_> {
    fn dim(&self) -> usize {
        3 + self.m.chambers.len()
    }

    fn rhs(&self, y: &State, dy: &mut State) {
        let (beta, dbeta) = match self.mode {
            SwivelMode::Free { .. } => (y[IB], y[IV]),
            _ => (y[IB], 0.0),
        };
        let f = self.m.forces(self.inp, beta, dbeta, y[IPHI], pstate(y));
        dy[IPHI] = self.inp.w;
        match self.mode {
            SwivelMode::Free { .. } => {
                let (t_fric, _) = reactions(self.mode, f.active(), dbeta, &self.m.friction);
                dy[IB] = dbeta;
                dy[IV] = (f.active() + t_fric) / f.j_eff;
            }
            _ => {
                dy[IB] = 0.0;
                dy[IV] = 0.0;
            }
        }
        for (c, ch) in self.m.chambers.iter().enumerate() {
            dy[IP + c] = if self.m.valve_mode {
                let ps = f.pistons[ch.piston];
                let sp = &self.m.pistons[ch.piston];
                let vol = ch.dead_volume + sp.a_control * ps.x;
                let k = effective_bulk_modulus(self.m.bulk, y[IP + c], self.m.p_knee);
                k / vol.max(1e-9) * (f.q_in[c] - f.q_leak[c] - sp.a_control * ps.dx * dbeta)
            } else {
                0.0
            };
        }
        for d in dy.iter_mut().skip(3 + self.m.chambers.len()) {
            *d = 0.0;
        }
    }

    fn events(&self, y: &State, g: &mut [f64; NEVENT]) -> usize {
        match self.mode {
            SwivelMode::Free { dir } => {
                g[0] = y[IB] - self.m.beta_max;
                g[1] = self.m.beta_min - y[IB];
                g[2] = -dir * y[IV];
                3
            }
            SwivelMode::Stuck => {
                let t = self
                    .m
                    .forces(self.inp, y[IB], 0.0, y[IPHI], pstate(y))
                    .active();
                g[0] = t - self.m.friction.stiction;
                g[1] = -t - self.m.friction.stiction;
                2
            }
            SwivelMode::AtMax => {
                g[0] = -self
                    .m
                    .forces(self.inp, y[IB], 0.0, y[IPHI], pstate(y))
                    .active();
                1
            }
            SwivelMode::AtMin => {
                g[0] = self
                    .m
                    .forces(self.inp, y[IB], 0.0, y[IPHI], pstate(y))
                    .active();
                1
            }
        }
    }

    fn atol(&self) -> State {
        let r = self.rtol;
        let mut a = [1.0; NMAX];
        a[IB] = r * 1e-2;
        a[IV] = r * 1e-1;
        a[IPHI] = 1e30; // linear in time; never limits the step
        a[IP] = r * 1e5;
        a[IP + 1] = r * 1e5;
        a
    }
}

/// State dimension of a monolithic reference: the machines' states followed
/// by the circuit's (study 3: machines of 4 and 5 states and a 14-state
/// circuit, 23 in all).
pub const NREF: usize = 24;
/// Most machines one monolithic system couples (three event functions each,
/// within `NEVENT`).
pub const MAX_COUPLED: usize = 2;

/// A circuit integrated in the same solver as one or more machines: a
/// monolithic system, the reference against which co-simulation studies
/// measure their coupling error. Its states follow the machines' in the
/// state vector.
pub trait Circuit {
    /// Number of circuit states (machine states + these <= `NREF`).
    fn dim(&self) -> usize;
    /// The inputs of machine `k` at a state: `base` holds what the circuit
    /// does not set, `x` the circuit states, `views` what a controller reads
    /// of each machine's state (swivel angle, chamber pressures).
    fn machine_inputs(&self, k: usize, base: &Inputs, x: &[f64], views: &[MachineView]) -> Inputs;
    /// Circuit state derivatives with the machines' flows at that state.
    fn rhs(&self, x: &[f64], machines: &[CoupledFlows], dx: &mut [f64]);
    /// Absolute tolerance of circuit state `i` at relative tolerance `rtol`.
    fn atol(&self, i: usize, rtol: f64) -> f64;
}

/// The machine's states a circuit's controllers read.
#[derive(Debug, Clone, Copy, Default)]
pub struct MachineView {
    /// Swivel angle [rad] and its rate [rad/s].
    pub beta: f64,
    pub dbeta: f64,
    /// Chamber pressures [Pa] (0 for a chamber the machine lacks).
    pub p_chamber: [f64; 2],
}

impl MachineView {
    fn of(y: &State, mode: SwivelMode) -> MachineView {
        MachineView {
            beta: y[IB],
            dbeta: if matches!(mode, SwivelMode::Free { .. }) {
                y[IV]
            } else {
                0.0
            },
            p_chamber: pstate(y),
        }
    }
}

/// What a circuit sees of a machine at a state.
#[derive(Debug, Clone, Copy, Default)]
pub struct CoupledFlows {
    /// The machine's state as controllers read it.
    pub view: MachineView,
    /// Port flows (into the machine) and shaft torque.
    pub ports: PortResult,
    /// Flow drawn from the control supply and returned to tank (valve mode) [m3/s].
    pub q_supply: f64,
    pub q_tank: f64,
    /// Chamber pressures [Pa].
    pub p_chamber: [f64; 2],
}

/// One machine of a coupled system: its model, the inputs the circuit does
/// not set, its mode over the piece and where its states sit.
struct CoupledMachine<'a> {
    m: &'a Machine,
    base: Inputs,
    mode: SwivelMode,
    offset: usize,
}

impl CoupledMachine<'_> {
    fn dim(&self) -> usize {
        3 + self.m.chambers.len()
    }

    /// The machine's own states, at the indices its piece uses.
    fn local(&self, y: &State<NREF>) -> State {
        let mut l = [0.0; NMAX];
        l[..self.dim()].copy_from_slice(&y[self.offset..self.offset + self.dim()]);
        l
    }
}

/// Machines and a circuit as one ODE piece (the modes held).
struct CoupledSystem<'a> {
    machines: &'a [CoupledMachine<'a>],
    circuit: &'a dyn Circuit,
    /// Index of the first circuit state.
    x0: usize,
    rtol: f64,
}

impl<'a> CoupledSystem<'a> {
    fn new(
        machines: &'a [CoupledMachine<'a>],
        circuit: &'a dyn Circuit,
        x0: usize,
        rtol: f64,
    ) -> CoupledSystem<'a> {
        CoupledSystem {
            machines,
            circuit,
            x0,
            rtol,
        }
    }

    fn circuit_states<'y>(&self, y: &'y State<NREF>) -> &'y [f64] {
        &y[self.x0..self.x0 + self.circuit.dim()]
    }

    /// Local states, views and inputs of every machine at `y`.
    fn at(&self, y: &State<NREF>) -> [(State, Inputs); MAX_COUPLED] {
        let mut views = [MachineView::default(); MAX_COUPLED];
        let mut out = [([0.0; NMAX], Inputs::default()); MAX_COUPLED];
        for (k, cm) in self.machines.iter().enumerate() {
            out[k].0 = cm.local(y);
            views[k] = MachineView::of(&out[k].0, cm.mode);
        }
        let n = self.machines.len();
        for (k, cm) in self.machines.iter().enumerate() {
            out[k].1 =
                self.circuit
                    .machine_inputs(k, &cm.base, self.circuit_states(y), &views[..n]);
        }
        out
    }

    /// Event functions of machine `k` at `y`, and how many are in use.
    fn machine_events(&self, k: usize, y: &State<NREF>) -> ([f64; NEVENT], usize) {
        let (yl, inp) = self.at(y)[k];
        let mut g = [0.0; NEVENT];
        let ne = self.piece(&self.machines[k], &inp).events(&yl, &mut g);
        (g, ne)
    }

    /// How many event functions each machine contributes (in order) to
    /// [`OdeSystem::events`].
    fn event_counts(&self, y: &State<NREF>) -> [usize; MAX_COUPLED] {
        let mut c = [0; MAX_COUPLED];
        for (k, n) in c.iter_mut().enumerate().take(self.machines.len()) {
            *n = self.machine_events(k, y).1;
        }
        c
    }

    fn piece<'b>(&self, cm: &'b CoupledMachine<'_>, inp: &'b Inputs) -> Piece<'b> {
        Piece {
            m: cm.m,
            inp,
            mode: cm.mode,
            rtol: self.rtol,
        }
    }
}

impl OdeSystem<NREF> for CoupledSystem<'_> {
    fn dim(&self) -> usize {
        self.x0 + self.circuit.dim()
    }

    /// The reference's ~20 states: with the RMS norm a setting chamber's
    /// error was diluted so much that at rtol 1e-6 the over-centre swing of
    /// the C24 took another branch (studies 2 and 3).
    fn max_error_norm(&self) -> bool {
        true
    }

    fn rhs(&self, y: &State<NREF>, dy: &mut State<NREF>) {
        let at = self.at(y);
        let mut flows = [CoupledFlows::default(); MAX_COUPLED];
        for (k, cm) in self.machines.iter().enumerate() {
            let (yl, inp) = &at[k];
            let mut dl = [0.0; NMAX];
            self.piece(cm, inp).rhs(yl, &mut dl);
            dy[cm.offset..cm.offset + cm.dim()].copy_from_slice(&dl[..cm.dim()]);
            let view = MachineView::of(yl, cm.mode);
            let f = cm.m.forces(inp, yl[IB], view.dbeta, yl[IPHI], pstate(yl));
            flows[k] = CoupledFlows {
                view,
                ports: cm.m.ports(inp, yl[IB]),
                q_supply: f.q_sup,
                q_tank: f.q_tank,
                p_chamber: f.p_ch,
            };
        }
        let nc = self.circuit.dim();
        let mut dx = [0.0; NREF];
        self.circuit.rhs(
            self.circuit_states(y),
            &flows[..self.machines.len()],
            &mut dx[..nc],
        );
        dy[self.x0..self.x0 + nc].copy_from_slice(&dx[..nc]);
    }

    fn events(&self, y: &State<NREF>, g: &mut [f64; NEVENT]) -> usize {
        let at = self.at(y);
        let mut n = 0;
        for (k, cm) in self.machines.iter().enumerate() {
            let (yl, inp) = &at[k];
            let mut gl = [0.0; NEVENT];
            let ne = self.piece(cm, inp).events(yl, &mut gl);
            g[n..n + ne].copy_from_slice(&gl[..ne]);
            n += ne;
        }
        n
    }

    fn atol(&self) -> State<NREF> {
        let mut a = [1.0; NREF];
        let inp = Inputs::default();
        for cm in self.machines {
            let al = self.piece(cm, &inp).atol();
            a[cm.offset..cm.offset + cm.dim()].copy_from_slice(&al[..cm.dim()]);
        }
        for i in 0..self.circuit.dim() {
            a[self.x0 + i] = self.circuit.atol(i, self.rtol);
        }
        a
    }
}

/// Integrates machines and a circuit together (monolithic), keeping the
/// solver's step-size memory between calls.
#[derive(Debug, Clone)]
pub struct CoupledSolver {
    integrator: Integrator<NREF>,
    /// Relative tolerance of every state.
    pub rtol: f64,
}

impl CoupledSolver {
    pub fn new(rtol: f64) -> CoupledSolver {
        CoupledSolver {
            integrator: Integrator::new(1e-3),
            rtol,
        }
    }

    /// Advance `machines` and `circuit` together from `t` to `t + h` in one
    /// solver: the circuit states `x` and the machine inputs they set change
    /// continuously within the step, with every machine's events (stops,
    /// stick and slip) located as in a stand-alone step. The inputs the
    /// circuit does not set are held. Used as the reference of the
    /// co-simulation studies, not by the FMI layer.
    pub fn step(
        &mut self,
        machines: &mut [&mut MachineModel],
        t: f64,
        h: f64,
        circuit: &dyn Circuit,
        x: &mut [f64],
        log: &mut dyn Logger,
    ) -> Result<(), ModelError> {
        let mut models = Vec::with_capacity(machines.len());
        for mm in machines.iter() {
            match mm.machine.clone() {
                Some(m) => models.push(m),
                None => return Err(ModelError("machine is not initialized".into())),
            }
        }
        let dims: Vec<usize> = models.iter().map(|m| 3 + m.chambers.len()).collect();
        let x0: usize = dims.iter().sum();
        let nc = circuit.dim();
        let n = machines.len();
        let problem = if n == 0 || n > MAX_COUPLED {
            format!("{n} machines given, 1 to {MAX_COUPLED} allowed")
        } else if x0 + nc > NREF {
            format!("{x0} machine states + {nc} circuit states, at most {NREF} together")
        } else if x.len() != nc {
            format!("{} circuit states given, the circuit has {nc}", x.len())
        } else {
            String::new()
        };
        if !problem.is_empty() {
            return Err(ModelError(format!("coupled system: {problem}")));
        }
        let offsets: Vec<usize> = dims
            .iter()
            .scan(0, |o, d| {
                let at = *o;
                *o += d;
                Some(at)
            })
            .collect();
        let bases: Vec<Inputs> = machines.iter().map(|m| m.inputs()).collect();
        let mut y = [0.0; NREF];
        for (k, mm) in machines.iter_mut().enumerate() {
            mm.dynamic.y[IPHI] = mm.dynamic.y[IPHI].rem_euclid(std::f64::consts::TAU);
            y[offsets[k]..offsets[k] + dims[k]].copy_from_slice(&mm.dynamic.y[..dims[k]]);
        }
        y[x0..x0 + nc].copy_from_slice(x);
        let parts_of = |modes: &[SwivelMode]| -> Vec<CoupledMachine<'_>> {
            (0..modes.len())
                .map(|k| CoupledMachine {
                    m: &models[k],
                    base: bases[k],
                    mode: modes[k],
                    offset: offsets[k],
                })
                .collect()
        };
        let modes_of = |machines: &[&mut MachineModel]| {
            machines.iter().map(|m| m.dynamic.mode).collect::<Vec<_>>()
        };
        let rtol = self.rtol;
        // the machines' local states and inputs at `y` with the modes as
        // they are now
        let inputs_now = |machines: &[&mut MachineModel], y: &State<NREF>| {
            CoupledSystem::new(&parts_of(&modes_of(machines)), circuit, x0, rtol).at(y)
        };
        // the machines' states (changed by their mode logic) back into `y`
        let sync = |machines: &[&mut MachineModel], y: &mut State<NREF>| {
            for (k, mm) in machines.iter().enumerate() {
                y[offsets[k]..offsets[k] + dims[k]].copy_from_slice(&mm.dynamic.y[..dims[k]]);
            }
        };
        // a held swivel may be released by the inputs at the start
        for k in 0..machines.len() {
            let inp = inputs_now(machines, &y)[k].1;
            machines[k].settle_mode(&models[k], &inp, log, t);
        }
        let t_end = t + h;
        let mut tt = t;
        let mut events = 0u32;
        while tt < t_end {
            let modes = modes_of(machines);
            let parts = parts_of(&modes);
            let sys = CoupledSystem::new(&parts, circuit, x0, rtol);
            self.integrator.h_max = h.max(1e-9);
            let (t_reached, adv) = self
                .integrator
                .advance_budget(&sys, &mut y, tt, t_end, self.rtol, STEP_BUDGET)
                .map_err(|e| ModelError(e.0))?;
            tt = t_reached;
            // which machine the located event belongs to, by the counts the
            // piece's event functions had
            let counts = sys.event_counts(&y);
            // each machine's mode logic works on its own states
            for (k, mm) in machines.iter_mut().enumerate() {
                mm.dynamic.y[..dims[k]].copy_from_slice(&y[offsets[k]..offsets[k] + dims[k]]);
            }
            match adv {
                Advance::Done => {
                    for k in 0..machines.len() {
                        let inp = inputs_now(machines, &y)[k].1;
                        machines[k].stick_band(&models[k], &inp, tt, log);
                        sync(machines, &mut y);
                    }
                }
                Advance::Event(e) => {
                    let mut first_event = 0;
                    let mut handled = machines.len();
                    for (k, ne) in counts.iter().enumerate().take(machines.len()) {
                        if e < first_event + ne {
                            let inp = inputs_now(machines, &y)[k].1;
                            machines[k].handle_event(&models[k], &inp, e - first_event, tt, log);
                            sync(machines, &mut y);
                            handled = k;
                            break;
                        }
                        first_event += ne;
                    }
                    // An event of another machine at the same instant (within
                    // the location tolerance) is past its threshold here and
                    // would not be seen as a crossing by the next piece.
                    for k in (0..machines.len()).filter(|&k| k != handled) {
                        let parts = parts_of(&modes_of(machines));
                        let (g, ne) =
                            CoupledSystem::new(&parts, circuit, x0, rtol).machine_events(k, &y);
                        if let Some(q) = (0..ne).find(|&q| g[q] > 0.0) {
                            let inp = inputs_now(machines, &y)[k].1;
                            machines[k].handle_event(&models[k], &inp, q, tt, log);
                            sync(machines, &mut y);
                        }
                    }
                    events += 1;
                    if events > 10_000 {
                        return Err(ModelError(format!(
                            "more than 10000 swivel events in one step at t = {tt} s"
                        )));
                    }
                }
                Advance::Budget => {
                    return Err(ModelError(format!("step budget exhausted at t = {tt} s")));
                }
            }
        }
        x.copy_from_slice(&y[x0..x0 + nc]);
        let at = inputs_now(machines, &y);
        for (k, mm) in machines.iter_mut().enumerate() {
            let m = &models[k];
            let b = mm.dynamic.y[IB];
            if b > m.beta_max + STOP_TOLERANCE || b < m.beta_min - STOP_TOLERANCE {
                mm.dynamic.y[IB] = b.clamp(m.beta_min, m.beta_max);
            }
            mm.set_inputs(&at[k].1);
            mm.dynamic.time = t_end;
            mm.write_outputs();
        }
        Ok(())
    }
}

/// Dynamic state of a machine instance.
#[derive(Debug, Clone)]
struct Dynamic {
    time: f64,
    y: State,
    mode: SwivelMode,
    integrator: Integrator,
    warned_pressure: bool,
    warned_speed: bool,
    warned_low_pressure: bool,
    last_op_mode: i32,
}

/// Slots the hot path uses.
#[derive(Debug, Clone)]
struct IoSlots {
    w: usize,
    pa: usize,
    pb: usize,
    pcase: usize,
    p_meas: [Option<usize>; 2],
    a_p: [Option<usize>; 2],
    a_t: [Option<usize>; 2],
    p_sup: usize,
    p_tank: usize,
    outputs: Vec<usize>,
    swivel_state: usize,
    operating_mode: usize,
    displacement_max: usize,
    stroke: usize,
    beta_start: usize,
    velocity_start: usize,
    p_start: [Option<usize>; 2],
}

impl IoSlots {
    fn new(r: &Registry, choice: &Choice) -> Result<IoSlots, String> {
        let s = |n: &str| {
            r.slot(n)
                .ok_or_else(|| format!("internal: no variable {n}"))
        };
        let o = |n: String| r.slot(&n);
        Ok(IoSlots {
            w: s("shaft_speed")?,
            pa: s("p_A")?,
            pb: s("p_B")?,
            pcase: s("p_case")?,
            p_meas: [
                o("chamber_A.p_measured".into()),
                o("chamber_B.p_measured".into()),
            ],
            a_p: [o("valve.area_PA".into()), o("valve.area_PB".into())],
            a_t: [o("valve.area_AT".into()), o("valve.area_BT".into())],
            p_sup: s("valve.p_supply")?,
            p_tank: s("valve.p_tank")?,
            outputs: output_specs(choice)
                .iter()
                .map(|o| s(&o.0))
                .collect::<Result<_, _>>()?,
            swivel_state: s("swivel_state")?,
            operating_mode: s("operating_mode")?,
            displacement_max: s("machine.displacement_max")?,
            stroke: s("setting_piston_A.stroke")?,
            beta_start: s("swivel.beta_start")?,
            velocity_start: s("swivel.velocity_start")?,
            p_start: [o("chamber_A.p_start".into()), o("chamber_B.p_start".into())],
        })
    }
}

/// The machine behind a machine FMU.
#[derive(Clone)]
pub struct MachineModel {
    registry: Arc<Registry>,
    choice: Choice,
    slots: Arc<IoSlots>,
    tables: Tables,
    /// Names of the loaded pulsation tables (pump, motor), and where to load
    /// others from when the importer names other files (Generic FMU).
    table_names: (String, String),
    resource_dir: Option<std::path::PathBuf>,
    start: Values,
    values: Values,
    /// Shared so that the per-step code can hold it without copying.
    machine: Option<Arc<Machine>>,
    rtol: f64,
    start_time: f64,
    dynamic: Dynamic,
}

impl MachineModel {
    pub fn new(desc: &Description, resource_dir: Option<&Path>) -> Result<MachineModel, String> {
        let b = build(desc, resource_dir)?;
        let slots = IoSlots::new(&b.registry, &b.choice)?;
        let values = b.registry.start_values();
        let mut m = MachineModel {
            registry: Arc::new(b.registry),
            choice: b.choice,
            slots: Arc::new(slots),
            tables: b.tables,
            table_names: (String::new(), String::new()),
            resource_dir: resource_dir.map(|p| p.to_path_buf()),
            start: values.clone(),
            values,
            machine: None,
            rtol: DEFAULT_RTOL,
            start_time: 0.0,
            dynamic: Dynamic {
                time: 0.0,
                y: [0.0; NMAX],
                mode: SwivelMode::Stuck,
                integrator: Integrator::new(1e-3),
                warned_pressure: false,
                warned_speed: false,
                warned_low_pressure: false,
                last_op_mode: 0,
            },
        };
        m.init_state().map_err(|e| e.0)?;
        Ok(m)
    }

    /// Load the pulsation tables the string parameters name, if they are not
    /// the ones loaded (the Generic FMU carries the tables of every machine).
    fn load_named_tables(&mut self) -> Result<(), ModelError> {
        let name = |n: &str| {
            self.registry
                .by_name(n)
                .map(|v| self.values.strings[v.slot].clone())
                .unwrap_or_default()
        };
        let wanted = (name("pulsation.table"), name("pulsation.table_motor"));
        if self.table_names.0.is_empty() && self.table_names.1.is_empty() {
            // first call: what build() loaded is what the start values name
            self.table_names = wanted.clone();
        }
        if wanted == self.table_names {
            return Ok(());
        }
        let dir = self
            .resource_dir
            .clone()
            .ok_or_else(|| ModelError("no resource folder to load pulsation tables from".into()))?;
        let mut errors = Vec::new();
        let pump = if wanted.0.is_empty() {
            None
        } else {
            read_table(&dir, &wanted.0, &mut errors)
        };
        let motor = if wanted.1.is_empty() {
            pump.clone()
        } else {
            read_table(&dir, &wanted.1, &mut errors)
        };
        if !errors.is_empty() {
            return Err(ModelError(format!(
                "pulsation.table / pulsation.table_motor: {}",
                errors.join("; ")
            )));
        }
        self.tables = Tables { pump, motor };
        self.table_names = wanted;
        Ok(())
    }

    /// The assembled machine (after initialization).
    pub fn machine(&self) -> Option<&Machine> {
        self.machine.as_deref()
    }

    fn inputs(&self) -> Inputs {
        let r = &self.values.reals;
        let s = &self.slots;
        let opt = |k: Option<usize>| k.map(|k| r[k]).unwrap_or(0.0);
        Inputs {
            w: r[s.w],
            pa: r[s.pa],
            pb: r[s.pb],
            pcase: r[s.pcase],
            p_meas: [opt(s.p_meas[0]), opt(s.p_meas[1])],
            a_p: [opt(s.a_p[0]), opt(s.a_p[1])],
            a_t: [opt(s.a_t[0]), opt(s.a_t[1])],
            p_sup: r[s.p_sup],
            p_tank: r[s.p_tank],
        }
    }

    fn init_state(&mut self) -> Result<(), ModelError> {
        // The module choice may have been changed by the importer (fixed
        // Enumeration parameters): resolve the variables it uses.
        let choice = ValueLookup {
            reg: &self.registry,
            values: &self.values,
        }
        .module_choice()
        .map_err(ModelError)?;
        let missing: Vec<String> = parameter_specs(&choice)
            .into_iter()
            .map(|p| p.name)
            .filter(|n| self.registry.by_name(n).is_none())
            .collect();
        if !missing.is_empty() {
            return Err(ModelError(format!(
                "the module choice needs parameters this FMU does not have ({}); use an FMU built for that choice, or the Generic FMU",
                missing.join(", ")
            )));
        }
        if choice != self.choice {
            self.slots = Arc::new(IoSlots::new(&self.registry, &choice).map_err(ModelError)?);
            self.choice = choice;
        }
        self.load_named_tables()?;
        let m =
            Machine::from_values(&self.registry, &self.values, &self.tables).map_err(ModelError)?;
        let r = &self.values.reals;
        let s = &self.slots;
        let mut y = [0.0; NMAX];
        y[IB] = r[s.beta_start];
        y[IV] = r[s.velocity_start];
        let inp = self.inputs();
        for c in 0..m.chambers.len() {
            y[IP + c] = if m.valve_mode {
                s.p_start[c].map(|k| r[k]).unwrap_or(1e5)
            } else {
                inp.p_meas[c]
            };
        }
        let f = m.forces(&inp, y[IB], y[IV], 0.0, pstate(&y));
        let mode = if y[IV] != 0.0 {
            SwivelMode::Free {
                dir: y[IV].signum(),
            }
        } else {
            at_rest_mode(y[IB], m.beta_min, m.beta_max, f.active(), &m.friction)
        };
        self.dynamic.time = self.start_time;
        self.dynamic.y = y;
        self.dynamic.mode = mode;
        self.dynamic.integrator = Integrator::new(1e-3);
        self.machine = Some(Arc::new(m));
        self.write_outputs();
        Ok(())
    }

    /// Output values in the order of `output_specs`.
    fn output_values(&self, m: &Machine) -> Vec<f64> {
        let inp = self.inputs();
        let y = self.dynamic.y;
        let mode = self.dynamic.mode;
        let dbeta = if matches!(mode, SwivelMode::Free { .. }) {
            y[IV]
        } else {
            0.0
        };
        let f = m.forces(&inp, y[IB], dbeta, y[IPHI], pstate(&y));
        let (t_fric, t_stop) = reactions(mode, f.active(), dbeta, &m.friction);
        let pr = m.ports(&inp, y[IB]);
        let disp = m.group.displacement(y[IB]);
        let mut v = vec![
            y[IB],
            dbeta,
            disp / m.v_max,
            disp,
            pr.q_a,
            pr.q_b,
            pr.q_case,
            pr.torque,
        ];
        for ps in f.pistons.iter().take(m.pistons.len()) {
            v.extend([ps.x, ps.dx * dbeta, ps.force, ps.torque]);
        }
        for c in 0..m.chambers.len() {
            v.extend([f.p_ch[c], f.q_leak[c]]);
        }
        v.extend([
            f.q_sup,
            f.q_tank,
            f.t_setting,
            f.t_spring,
            f.t_group,
            f.t_pulsation,
            f.active(),
            t_fric,
            t_stop,
            f.active() + t_fric + t_stop,
            f.mx,
            f.mz,
            f.j_eff,
            y[IPHI].rem_euclid(std::f64::consts::TAU),
            pr.loss_total(),
            pr.loss_friction,
            pr.loss_leak_internal + pr.loss_leak_external,
            pr.torque * inp.w,
        ]);
        v
    }

    fn write_outputs(&mut self) {
        let Some(m) = self.machine.clone() else {
            return;
        };
        let vals = self.output_values(&m);
        let s = self.slots.clone();
        for (slot, x) in s.outputs.iter().zip(vals) {
            self.values.reals[*slot] = x;
        }
        self.values.reals[s.displacement_max] = m.v_max;
        self.values.reals[s.stroke] = m.stroke();
        self.values.integers[s.swivel_state] = self.dynamic.mode.code();
        let inp = self.inputs();
        let hyd = m.ports(&inp, self.dynamic.y[IB]).q_geo * (inp.pb - inp.pa);
        self.values.integers[s.operating_mode] = if hyd > 0.0 {
            1
        } else if hyd < 0.0 {
            -1
        } else {
            0
        };
    }

    fn check_inputs(&mut self, m: &Machine, log: &mut dyn Logger) -> bool {
        let inp = self.inputs();
        let mut warned = false;
        let mut warn = |flag: &mut bool, cond: bool, msg: &dyn Fn() -> String| {
            if cond {
                if !*flag {
                    log.log(Severity::Warning, Category::Warning, &msg());
                    *flag = true;
                    warned = true;
                }
            } else {
                *flag = false;
            }
        };
        let rpm = 60.0 / std::f64::consts::TAU;
        let pmax = inp.pa.max(inp.pb);
        warn(&mut self.dynamic.warned_pressure, pmax > m.p_rated, &|| {
            format!(
                "port pressure {:.1} bar is above the rated pressure {:.1} bar (machine.pressure_rated); simulating anyway",
                pmax / 1e5,
                m.p_rated / 1e5
            )
        });
        let fast = inp.w.abs() > m.w_rated;
        let slow = inp.w < m.w_min;
        warn(&mut self.dynamic.warned_speed, fast || slow, &|| {
            if fast {
                format!(
                    "shaft speed {:.0} rpm is above the rated speed {:.0} rpm (machine.speed_rated); simulating anyway",
                    inp.w * rpm,
                    m.w_rated * rpm
                )
            } else {
                format!(
                    "shaft speed {:.0} rpm is below the rated minimum {:.0} rpm (machine.speed_min: reverse rotation is not rated for this machine); simulating anyway",
                    inp.w * rpm,
                    m.w_min * rpm
                )
            }
        });
        let pmin = inp.pa.min(inp.pb);
        warn(
            &mut self.dynamic.warned_low_pressure,
            pmin < LOW_PRESSURE_WARNING,
            &|| {
                format!(
                "port pressure {:.2} bar (absolute) is below {:.1} bar: the inlet may cavitate, which this model does not represent; simulating anyway",
                pmin / 1e5,
                LOW_PRESSURE_WARNING / 1e5
            )
            },
        );
        warned
    }

    /// Make the mode consistent with the current inputs (a held swivel may be
    /// released by a changed input at a communication point).
    fn settle_mode(&mut self, m: &Machine, inp: &Inputs, log: &mut dyn Logger, t: f64) {
        let y = self.dynamic.y;
        let mode = self.dynamic.mode;
        if matches!(mode, SwivelMode::Free { .. }) {
            return;
        }
        let ta = m.forces(inp, y[IB], 0.0, y[IPHI], pstate(&y)).active();
        let new = at_rest_mode(y[IB], m.beta_min, m.beta_max, ta, &m.friction);
        if new != mode {
            log.log(
                Severity::Info,
                Category::Events,
                &format!(
                    "t = {t:.6} s: swivel released: {} -> {}",
                    mode.name(),
                    new.name()
                ),
            );
            self.dynamic.mode = new;
        }
    }

    /// Change mode after event `k`.
    fn handle_event(&mut self, m: &Machine, inp: &Inputs, k: usize, t: f64, log: &mut dyn Logger) {
        let mut y = self.dynamic.y;
        let old = self.dynamic.mode;
        if let SwivelMode::Free { .. } = old {
            match k {
                0 => y[IB] = m.beta_max,
                1 => y[IB] = m.beta_min,
                _ => {}
            }
        }
        y[IV] = 0.0;
        let ta = m.forces(inp, y[IB], 0.0, y[IPHI], pstate(&y)).active();
        let mut new = at_rest_mode(y[IB], m.beta_min, m.beta_max, ta, &m.friction);
        if !matches!(old, SwivelMode::Free { .. }) && new == old {
            // Released exactly at the threshold: move in the torque's direction.
            new = SwivelMode::Free {
                dir: if ta == 0.0 { 1.0 } else { ta.signum() },
            };
        }
        self.dynamic.y = y;
        self.dynamic.mode = new;
        let what = match (old, k) {
            (SwivelMode::Free { .. }, 0) => "hits the max stop",
            (SwivelMode::Free { .. }, 1) => "hits the min stop",
            (SwivelMode::Free { .. }, _) => "velocity reaches zero",
            _ => "released",
        };
        log.log(
            Severity::Info,
            Category::Events,
            &format!(
                "t = {t:.6} s: swivel {what}: {} -> {} at {:.4} deg",
                old.name(),
                new.name(),
                y[IB].to_degrees()
            ),
        );
        if new == SwivelMode::AtMin && m.beta_min >= 0.0 && old != SwivelMode::AtMin {
            log.log(
                Severity::Info,
                Category::Events,
                &format!("t = {t:.6} s: held at the min stop ({:.2} deg): this machine cannot go over centre", m.beta_min.to_degrees()),
            );
        }
    }

    /// Karnopp stick band: a decelerating swivel slower than the band sticks.
    fn stick_band(&mut self, m: &Machine, inp: &Inputs, t: f64, log: &mut dyn Logger) {
        if let SwivelMode::Free { dir } = self.dynamic.mode {
            let y = self.dynamic.y;
            if y[IV].abs() < m.friction.stick_band {
                let f = m.forces(inp, y[IB], y[IV], y[IPHI], pstate(&y));
                let (tf, _) = reactions(self.dynamic.mode, f.active(), y[IV], &m.friction);
                let decel = (f.active() + tf) * dir < 0.0;
                let ta0 = m.forces(inp, y[IB], 0.0, y[IPHI], pstate(&y)).active();
                if decel && ta0.abs() <= m.friction.stiction {
                    self.dynamic.y[IV] = 0.0;
                    self.dynamic.mode = SwivelMode::Stuck;
                    log.log(
                        Severity::Info,
                        Category::Events,
                        &format!(
                            "t = {t:.6} s: swivel sticks in the stick band at {:.4} deg",
                            y[IB].to_degrees()
                        ),
                    );
                }
            }
        }
    }

    fn discard(&mut self, t: f64) -> StepOutcome {
        self.dynamic.time = t;
        self.write_outputs();
        StepOutcome::Discard {
            last_successful_time: t,
        }
    }
}

impl MachineModel {
    /// Number of the machine's own states.
    pub fn machine_dim(&self) -> usize {
        self.machine.as_ref().map_or(0, |m| 3 + m.chambers.len())
    }

    /// Write the inputs a coupled circuit set, so outputs and a later
    /// stand-alone step see them.
    fn set_inputs(&mut self, inp: &Inputs) {
        let s = self.slots.clone();
        let r = &mut self.values.reals;
        r[s.w] = inp.w;
        r[s.pa] = inp.pa;
        r[s.pb] = inp.pb;
        r[s.pcase] = inp.pcase;
        for c in 0..2 {
            for (slot, v) in [
                (s.p_meas[c], inp.p_meas[c]),
                (s.a_p[c], inp.a_p[c]),
                (s.a_t[c], inp.a_t[c]),
            ] {
                if let Some(k) = slot {
                    r[k] = v;
                }
            }
        }
        r[s.p_sup] = inp.p_sup;
        r[s.p_tank] = inp.p_tank;
    }
}

impl SimModel for MachineModel {
    fn registry(&self) -> &Registry {
        &self.registry
    }
    fn values(&self) -> &Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut Values {
        &mut self.values
    }
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.rtol = tolerance.unwrap_or(DEFAULT_RTOL).clamp(1e-12, 1e-2);
        self.start_time = start_time;
        self.dynamic.time = start_time;
    }
    fn update_initial(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        self.init_state()
    }
    fn exit_initialization(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        self.init_state()
    }
    fn parameters_changed(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        let m =
            Machine::from_values(&self.registry, &self.values, &self.tables).map_err(ModelError)?;
        self.machine = Some(Arc::new(m));
        self.write_outputs();
        Ok(())
    }

    fn update_outputs(&mut self, _log: &mut dyn Logger) -> Result<(), ModelError> {
        self.write_outputs();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Logger) -> Result<StepOutcome, ModelError> {
        let Some(m) = self.machine.clone() else {
            return Err(ModelError("machine is not initialized".into()));
        };
        let warned = self.check_inputs(&m, log);
        let inp = self.inputs();
        let t_end = t + h;
        let mut tt = t;
        self.dynamic.y[IPHI] = self.dynamic.y[IPHI].rem_euclid(std::f64::consts::TAU);
        self.settle_mode(&m, &inp, log, tt);
        let mut events = 0u32;
        let steps_at_start = self.dynamic.integrator.steps;
        while tt < t_end {
            let piece = Piece {
                m: &m,
                inp: &inp,
                mode: self.dynamic.mode,
                rtol: self.rtol,
            };
            let mut y = self.dynamic.y;
            let mut integ = std::mem::take(&mut self.dynamic.integrator);
            integ.h_max = h.max(1e-9);
            let budget = STEP_BUDGET.saturating_sub(integ.steps - steps_at_start);
            let r = integ.advance_budget(&piece, &mut y, tt, t_end, self.rtol, budget);
            self.dynamic.integrator = integ;
            match r {
                Ok((t_reached, Advance::Done)) => {
                    self.dynamic.y = y;
                    tt = t_reached;
                    self.stick_band(&m, &inp, tt, log);
                }
                Ok((t_reached, Advance::Event(k))) => {
                    self.dynamic.y = y;
                    tt = t_reached;
                    self.handle_event(&m, &inp, k, tt, log);
                    events += 1;
                    if events > 10_000 {
                        log.log(
                            Severity::Warning,
                            Category::Events,
                            &format!("more than 10000 swivel events in one communication step at t = {tt:.6} s (end-stop chatter); step discarded"),
                        );
                        return Ok(self.discard(tt));
                    }
                }
                Ok((t_reached, Advance::Budget)) => {
                    self.dynamic.y = y;
                    log.log(
                        Severity::Warning,
                        Category::Warning,
                        &format!(
                            "the communication step of {h} s needs more than {STEP_BUDGET} internal steps; stopped at t = {t_reached:.6} s. \
                             Use shorter communication steps, or module.pulsation = mean for long steps"
                        ),
                    );
                    return Ok(self.discard(t_reached));
                }
                Err(e) => {
                    log.log(Severity::Error, Category::Error, &e.0);
                    return Ok(self.discard(tt));
                }
            }
        }
        // Snap a stop contact that drifted by rounding.
        let b = self.dynamic.y[IB];
        if b > m.beta_max + STOP_TOLERANCE || b < m.beta_min - STOP_TOLERANCE {
            self.dynamic.y[IB] = b.clamp(m.beta_min, m.beta_max);
        }
        self.dynamic.time = t_end;
        self.write_outputs();
        let op = self.values.integers[self.slots.operating_mode];
        if op != self.dynamic.last_op_mode && op != 0 {
            log.log(
                Severity::Info,
                Category::Events,
                &format!(
                    "t = {t_end:.6} s: operating as {}",
                    if op > 0 { "pump" } else { "motor" }
                ),
            );
            self.dynamic.last_op_mode = op;
        }
        Ok(if warned {
            StepOutcome::Warning
        } else {
            StepOutcome::Ok
        })
    }

    fn reset(&mut self) {
        self.values = self.start.clone();
        self.rtol = DEFAULT_RTOL;
        self.start_time = 0.0;
        self.dynamic.warned_pressure = false;
        self.dynamic.warned_speed = false;
        self.dynamic.warned_low_pressure = false;
        self.dynamic.last_op_mode = 0;
        let _ = self.init_state();
    }

    fn snapshot(&self) -> Box<dyn SimModel> {
        Box::new(self.clone())
    }

    fn restore(&mut self, from: &dyn SimModel) -> Result<(), ModelError> {
        match from.as_any().downcast_ref::<MachineModel>() {
            Some(m)
                if Arc::ptr_eq(&m.registry, &self.registry)
                    || m.registry.variables.len() == self.registry.variables.len() =>
            {
                *self = m.clone();
                Ok(())
            }
            _ => Err(ModelError("FMU state belongs to another model".into())),
        }
    }

    fn serialize_state(&self) -> Vec<u8> {
        let mut w = crate::state_bytes::Writer::new("machine");
        w.values(&self.values);
        w.f64(self.rtol);
        w.f64(self.start_time);
        w.f64(self.dynamic.time);
        w.f64s(&self.dynamic.y);
        let (code, dir) = match self.dynamic.mode {
            SwivelMode::Free { dir } => (0, dir),
            m => (m.code(), 0.0),
        };
        w.i32(code);
        w.f64(dir);
        w.f64(self.dynamic.integrator.h);
        w.i32(self.dynamic.last_op_mode);
        w.finish()
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = crate::state_bytes::Reader::new(bytes, "machine")?;
        let values = r.values(&self.values)?;
        self.registry
            .validate_values(&values)
            .map_err(|e| ModelError(format!("serialized FMU state rejected: {e}")))?;
        let rtol = r.f64()?;
        let start_time = r.f64()?;
        let time = r.f64()?;
        let yv = r.f64s(NMAX)?;
        let code = r.i32()?;
        let dir = r.f64()?;
        let h = r.f64()?;
        let op = r.i32()?;
        r.end()?;
        let mode = match code {
            0 => SwivelMode::Free {
                dir: if dir < 0.0 { -1.0 } else { 1.0 },
            },
            1 => SwivelMode::Stuck,
            2 => SwivelMode::AtMin,
            3 => SwivelMode::AtMax,
            _ => {
                return Err(ModelError(
                    "serialized FMU state has an unknown swivel mode".into(),
                ))
            }
        };
        if !(rtol.is_finite() && time.is_finite() && yv.iter().all(|v| v.is_finite())) {
            return Err(ModelError(
                "serialized FMU state holds non-finite numbers".into(),
            ));
        }
        let machine =
            Machine::from_values(&self.registry, &values, &self.tables).map_err(ModelError)?;
        self.values = values;
        self.rtol = rtol;
        self.start_time = start_time;
        self.dynamic.time = time;
        self.dynamic.y.copy_from_slice(&yv);
        self.dynamic.mode = mode;
        self.dynamic.integrator = Integrator::new(1e-3);
        self.dynamic.integrator.h = h;
        self.dynamic.last_op_mode = op;
        self.machine = Some(Arc::new(machine));
        Ok(())
    }

    fn as_any(&self) -> &dyn Any {
        self
    }
}

/// Parameter specifications for a module choice given as slot -> choice
/// names (for tools that write new description files).
pub fn parameter_specs_for(
    modules: &std::collections::BTreeMap<String, String>,
) -> Result<Vec<ParamSpec>, String> {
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
    };
    let mut errors = Vec::new();
    let choice = read_choice(&desc, &mut errors);
    if errors.is_empty() {
        Ok(parameter_specs(&choice))
    } else {
        Err(errors.join("\n"))
    }
}

/// Documentation fragment: sign convention, equations, mechanism drawings.
pub fn documentation_html(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<String, String> {
    let model = MachineModel::new(desc, resource_dir)?;
    let m = model.machine.as_ref().ok_or("machine not built")?;
    let mut s = String::new();
    s += "<h2>Sign convention</h2><p>Pressures are absolute. Flows are positive <em>into</em> the machine at ports A, B and the case drain. \
          The shaft torque is the torque the shaft applies to the machine, positive in the direction of positive shaft speed. \
          With positive speed and positive swivel angle the pistons carry oil from A to B: as a pump, A is the inlet and B the outlet. \
          A positive swivel torque strokes the machine up (towards the max angle).</p>";
    s += "<h2>Swivel dynamics</h2><p><code>J_eff(&beta;) &beta;&#776; = T_setting + T_spring + T_pumping + T_pulsation + T_friction + T_stop</code>, \
          <code>J_eff = J + &Sigma; m_sp (dx/d&beta;)&sup2; + &Sigma; m_p s_&beta;&sup2;</code>. \
          Karnopp friction: moving, <code>T_friction = -c_v &beta;&#775; - T_c sign(&beta;&#775;)</code>; stuck (velocity zero, or inside the stick band while decelerating, \
          and <code>|T_active| &le; T_stiction</code>), <code>T_friction = -T_active</code>. At an end stop (inelastic contact) <code>T_stop = -T_active</code> \
          while the active torque pushes into the stop; the angle never passes a stop by more than 1e-9 rad. Events are located in time to 1e-11 s.</p>";
    s += "<h2>Setting pistons and chambers</h2><p>Force along a piston's travel <code>x</code>: <code>F = s_sp [(p - p_case) A_control - (p_B - p_case) A_bias]</code>, \
          <code>p</code> the piston's chamber pressure (or system pressure). In <code>control_mode = measured_pressure</code> a chamber pressure is the input \
          <code>chamber_X.p_measured</code>. In <code>valve</code> mode the machine owns it: \
          <code>dp/dt = K_eff(p)/(V0 + A_control x) (Q_PX - Q_XT - Q_leak - A_control dx/dt)</code>, <code>Q = Cd A sqrt(2/&rho;) dp / (dp&sup2; + dp_t&sup2;)^(1/4)</code> per metering edge, \
          <code>K_eff = K (1 - exp(-p/p_knee))</code>, <code>Q_leak = G (p - p_case) + Q_orifice(&pi; d_lub&sup2;/4, p - p_case)</code> (clearance leakage and lubrication orifice).</p>";
    for sp in &m.pistons {
        s += &format!("<h3>Setting piston {}</h3>", sp.name);
        s += &sp.mechanism.equations_html();
        s += &mechanism::svg(
            sp.mechanism.as_ref(),
            m.beta_min,
            m.beta_max,
            &format!("setting piston {} mechanism", sp.name),
        );
    }
    if let Some(sp) = &m.spring {
        s += &sp.mechanism.equations_html();
        s += &mechanism::svg(
            sp.mechanism.as_ref(),
            m.beta_min,
            m.beta_max,
            "servo spring mechanism",
        );
    }
    s += &m.group.equations_html();
    s += "<h3>Pressure pulsation</h3><p>Torque <code>T = s_pp (|p_B - p_A|/dp_ref) F(&phi;') (sec&sup2;&beta; (y(&phi;') - e) + a sec &beta; tan &beta;)</code> (inline moment arm) from the table in \
          <code>resources/</code> (<code>&phi;' = &phi;</code> with port B pressurised, <code>&phi; + &pi;</code> with port A pressurised); the pump table in pump operation, \
          the motor table in motor operation. The force is linear in the port pressure difference; the point of application does not move with pressure or angle. \
          <code>module.pulsation</code>: off, mean (period mean only, for long duty cycles) or table.</p>";
    s += "<h3>Ports and losses</h3><p><code>Q_A = V&omega;/2&pi; - Q_x + Q_eA</code>, <code>Q_B = -V&omega;/2&pi; + Q_x + Q_eB</code>, <code>Q_case = -(Q_eA + Q_eB)</code>, \
          <code>Q_x = k_int (p_B - p_A) + V_c (p_B - p_A)/K |&omega;|/2&pi;</code>, <code>Q_e = k_ext (p - p_case)</code>; \
          <code>T = V (p_B - p_A)/2&pi; + c_v &omega; + (T_c0 + C_f V_max |p_B - p_A|/2&pi;) &omega;/sqrt(&omega;&sup2; + &omega;_s&sup2;)</code>. \
          Power balance <code>T&omega; + p_A Q_A + p_B Q_B + p_case Q_case = power.loss &ge; 0</code> in all four quadrants.</p>";
    Ok(s)
}

#[cfg(test)]
mod tests;
