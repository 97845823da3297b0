//! What a machine FMU declares: the module choice of a description, the
//! parameter specifications of a choice, and the input and output
//! variables.

use crate::description::Description;
use crate::model::modules::{self, SLOTS};
use crate::params::ParamSpec;
use crate::registry::{Provenance, VarSpec};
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

pub(crate) fn read_choice(desc: &Description, errors: &mut Vec<String>) -> Choice {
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
pub(crate) type OutputSpec = (
    String,
    &'static str,
    Option<&'static str>,
    String,
    Vec<String>,
);

pub(crate) fn ins(names: &[&str]) -> Vec<String> {
    names.iter().map(|s| s.to_string()).collect()
}

/// Output specifications in the order `MachineModel::output_values` fills them.
pub(crate) fn output_specs(choice: &Choice) -> Vec<OutputSpec> {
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

pub(crate) fn input_specs(choice: &Choice) -> Vec<VarSpec> {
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
