//! Building a machine FMU from a description: the module choice, the
//! registry of its variables, the pulsation tables, and the assembled
//! [`Machine`] from the values in a registry's store.

use std::path::Path;
use std::sync::Arc;

use crate::description::{BuildError, Description, DescriptionError, DescriptionErrors};
use crate::fmu::machine::declarations::{
    chamber_prefix, input_specs, output_specs, parameter_specs, piston_prefix, read_choice,
    union_specs, widest, BearingFrictionParams, BreakawayParams, ChamberParams, Choice, LossParams,
    OilParams, RatingParams, ScaleParams, SealParams, ShuttleParams, SwivelParams, G_OTHER, G_PULS,
};
use crate::model::losses::LossModel;
use crate::model::machine::{
    BiasPressure, ChamberData, Machine, PistonPressure, SettingPiston, Tables,
};
use crate::model::mechanism;
use crate::model::modules::{self, Lookup, PistonBiasParams, SettingPistonParams, Spring, SLOTS};
use crate::model::piston_bank::PistonBank;
use crate::model::pulsation::{PulsationMode, PulsationTable};
use crate::model::swivel::{Friction, SealFriction};
use crate::model::valve_plate::ValvePlate;
use crate::params::ParamReader;
use crate::registry::{Causality, EnumType, Registry, Store, Values, VarSpec, Variability};

/// Everything a description produces.
pub(crate) struct Built {
    pub(crate) registry: Registry,
    pub(crate) choice: Choice,
    pub(crate) tables: Tables,
    /// What builds but looks wrong ([`displacement_warning`]).
    pub(crate) warnings: Vec<String>,
}

pub(crate) fn read_table(
    dir: &Path,
    name: &str,
    errors: &mut Vec<String>,
) -> Option<Arc<PulsationTable>> {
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

/// The module slots' enumeration types and the module-choice parameters.
fn module_parameters(choice: &Choice) -> (Vec<EnumType>, Vec<VarSpec>) {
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
    (enum_types, specs)
}

/// The pulsation tables a description names in its resources (loaded from
/// `resource_dir` when the pulsation slot needs them), and the string
/// parameters naming them.
fn pulsation_tables(
    desc: &Description,
    choice: &Choice,
    resource_dir: Option<&Path>,
    errors: &mut Vec<DescriptionError>,
) -> (Tables, [VarSpec; 2]) {
    let pump_name = desc
        .resources
        .iter()
        .find(|r| r.contains("pulsation") && !r.contains("pulsation_motor"))
        .cloned();
    // The motor table belongs to the pump table's machine: the Generic FMU
    // lists every machine's tables, and the first motor table in its list
    // (the C24's) would mix machines in its defaults.
    let motor_name = pump_name
        .as_ref()
        .map(|p| p.replacen("pulsation", "pulsation_motor", 1))
        .filter(|m| desc.resources.contains(m));
    let mut tables = Tables::default();
    let mut problems = Vec::new();
    if choice.of("pulsation") != "off" {
        match (&pump_name, resource_dir) {
            (None, _) => {
                problems.push("field 'resources': pulsation mode 'mean' or 'table' needs a pulsation table file (name containing 'pulsation')".into())
            }
            (Some(n), Some(dir)) => {
                tables.pump = read_table(dir, n, &mut problems);
                tables.motor = match &motor_name {
                    Some(m) => read_table(dir, m, &mut problems),
                    None => tables.pump.clone(),
                };
            }
            (Some(_), None) => {}
        }
    }
    errors.extend(problems.into_iter().map(DescriptionError::Other));
    let names = [
        VarSpec::string_parameter("pulsation.table", pump_name.as_deref().unwrap_or(""))
            .describe("Pulsation table file (pump operation) in the FMU's resources folder")
            .group(G_PULS),
        VarSpec::string_parameter(
            "pulsation.table_motor",
            motor_name.as_deref().or(pump_name.as_deref()).unwrap_or(""),
        )
        .describe("Pulsation table file (motor operation) in the FMU's resources folder")
        .group(G_PULS),
    ];
    (tables, names)
}

/// The calculated parameters (set from the assembled machine).
fn calculated_parameters() -> Vec<VarSpec> {
    [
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
    ]
    .into_iter()
    .map(|(name, unit, d, group)| {
        let mut c = VarSpec::output(name, unit, d, &[]);
        c.causality = Causality::CalculatedParameter;
        c.variability = Variability::Fixed;
        c.group = Some(group.into());
        c
    })
    .collect()
}

pub(crate) fn build(desc: &Description, resource_dir: Option<&Path>) -> Result<Built, BuildError> {
    let mut errors = Vec::new();
    let choice = read_choice(desc, &mut errors);
    let (enum_types, mut specs) = module_parameters(&choice);
    let mut reader = ParamReader::new(desc);
    // A generic machine holds every module's parameters and the widest
    // inputs and outputs; the module choice selects among them.
    let (specs_list, io_choice) = if desc.generic {
        (union_specs(&choice), widest(&choice))
    } else {
        (parameter_specs(&choice), choice.clone())
    };
    for spec in specs_list {
        let (_, v) = reader.read(&spec);
        specs.push(v);
    }
    reader.check_unused();
    errors.extend(reader.into_errors());
    let (tables, table_names) = pulsation_tables(desc, &choice, resource_dir, &mut errors);
    specs.extend(table_names);
    specs.extend(calculated_parameters());
    specs.extend(input_specs(&io_choice));
    specs.extend(output_specs(&io_choice));
    if !errors.is_empty() {
        return Err(DescriptionErrors(errors).into());
    }
    let registry = Registry::build(specs, enum_types)?;
    // Consistency checks that need several values: build the machine once.
    let values = registry.start_values();
    let machine = Machine::from_values(&registry, &values, &tables)
        .map_err(|e| BuildError::other(format!("inconsistent machine: {e}")))?;
    let lk = ValueLookup {
        reg: &registry,
        values: &values,
    };
    let catalogue = RatingParams::read(&lk, "").displacement_catalogue;
    let warnings = displacement_warning(&machine, catalogue)
        .into_iter()
        .collect();
    Ok(Built {
        registry,
        choice,
        tables,
        warnings,
    })
}

/// Relative excess of the displacement at the largest swivel angle over the
/// catalogue displacement that is still quiet: the library derives the
/// piston diameter from the catalogue displacement and rounds it (within
/// 0.5 %).
const DISPLACEMENT_TOLERANCE: f64 = 0.01;

/// A warning when the displacement at the largest swivel angle exceeds the
/// catalogue displacement `catalogue` [m3] by more than
/// [`DISPLACEMENT_TOLERANCE`]: an end stop raised past what the catalogue
/// machine reaches, so the FMU delivers more than the machine can. It names
/// the angle [deg] at which the catalogue displacement is reached.
fn displacement_warning(m: &Machine, catalogue: f64) -> Option<String> {
    if m.v_max <= catalogue * (1.0 + DISPLACEMENT_TOLERANCE) {
        return None;
    }
    let (name, stop) = if m.beta_max.abs() >= m.beta_min.abs() {
        ("swivel.beta_max", m.beta_max)
    } else {
        ("swivel.beta_min", m.beta_min)
    };
    // |V(beta)| grows with |beta| up to the end stop: bisect for V = catalogue
    let (mut lo, mut hi) = (0.0, stop.abs());
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if m.group.displacement(mid).abs() < catalogue {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(format!(
        "{name} = {:.3} deg gives a displacement of {:.1} cm3, {:.0} % above machine.displacement_catalogue = {:.1} cm3: the FMU delivers more than the catalogue machine; the catalogue displacement is reached at {:.3} deg (lower {name}, or correct machine.displacement_catalogue)",
        stop.to_degrees(),
        m.v_max * 1e6,
        (m.v_max / catalogue - 1.0) * 100.0,
        catalogue * 1e6,
        lo.to_degrees() * stop.signum()
    ))
}

/// The registry of a machine description.
pub fn registry(desc: &Description, resource_dir: Option<&Path>) -> Result<Registry, BuildError> {
    build(desc, resource_dir).map(|b| b.registry)
}

/// The registry of a machine description and the warnings about a machine
/// that builds but looks wrong (the packer prints them).
pub fn registry_and_warnings(
    desc: &Description,
    resource_dir: Option<&Path>,
) -> Result<(Registry, Vec<String>), BuildError> {
    build(desc, resource_dir).map(|b| (b.registry, b.warnings))
}

/// Name lookup over a registry and a value store (construction only).
pub(crate) struct ValueLookup<'a> {
    pub(crate) reg: &'a Registry,
    pub(crate) values: &'a Values,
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
    pub(crate) fn module_choice(&self) -> Result<Choice, String> {
        SLOTS
            .iter()
            .map(|s| self.choice(s.key))
            .collect::<Result<Vec<_>, _>>()
            .map(|names| Choice { names })
    }

    pub(crate) fn choice(&self, slot: &str) -> Result<&'static str, String> {
        let i = modules::slot_index(slot);
        let k = self.get(&format!("module.{slot}")) as i32;
        SLOTS[i]
            .choices
            .get((k - 1).max(0) as usize)
            .map(|c| c.0)
            .ok_or_else(|| format!("module.{slot} = {k} is not a module"))
    }
}

/// Area of a circle of diameter `d` [m2].
fn disc(d: f64) -> f64 {
    std::f64::consts::PI * d * d / 4.0
}

/// The setting pistons of the module choice held in the values, and the
/// chambers feeding them.
fn pistons_and_chambers(
    lk: &ValueLookup,
    beta_min: f64,
    beta_max: f64,
) -> Result<(Vec<SettingPiston>, Vec<ChamberData>), String> {
    let mut pistons = Vec::new();
    let mut chambers = Vec::new();
    let b_kind = lk.choice("setting_piston_B")?;
    let b_own_chamber = lk.choice("setting_piston_B_pressure")? == "chamber_B";
    let mut list = vec![("A", lk.choice("setting_piston_A")?)];
    if b_kind != "none" {
        list.push(("B", b_kind));
    }
    for (i, (name, kind)) in list.iter().enumerate() {
        let prefix = piston_prefix(name);
        let mech =
            modules::build_setting_mechanism(kind, &prefix, lk, beta_min, beta_max, *name == "B")?;
        mechanism::check_range(
            mech.as_ref(),
            beta_min,
            beta_max,
            &format!("setting piston {name} mechanism"),
        )?;
        let sp = SettingPistonParams::read(lk, &prefix);
        // Only piston A declares an opposing face.
        let db = if *name == "A" {
            PistonBiasParams::read(lk, &prefix).d_bias
        } else {
            0.0
        };
        let dc = sp.d_control;
        if db >= dc {
            return Err(format!(
                "{prefix}d_bias ({:.2} mm) must be smaller than {prefix}d_control ({:.2} mm)",
                db * 1e3,
                dc * 1e3
            ));
        }
        let pressure = if *name == "A" || b_own_chamber {
            let ch = ChamberParams::read(lk, &chamber_prefix(name));
            chambers.push(ChamberData {
                dead_volume: ch.dead_volume,
                leak: ch.leak_conductance,
                lubrication_area: disc(ch.lubrication_d),
                piston: i,
            });
            PistonPressure::Chamber(chambers.len() - 1)
        } else {
            PistonPressure::PortB
        };
        pistons.push(SettingPiston {
            name,
            mechanism: mech,
            mass: sp.mass,
            a_control: disc(dc),
            a_bias: disc(db),
            pressure,
            seal: {
                let q = SealParams::read(lk, &prefix);
                SealFriction {
                    coulomb: q.coulomb,
                    stiction: q.stiction,
                    viscous: q.viscous,
                    pressure: q.pressure,
                }
            },
        });
    }
    Ok((pistons, chambers))
}

/// The servo spring of the module choice held in the values, checked over
/// the swivel range.
fn servo_spring(lk: &ValueLookup, beta_min: f64, beta_max: f64) -> Result<Option<Spring>, String> {
    let spring = modules::build_spring(lk.choice("servo_spring")?, lk)?;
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
    Ok(spring)
}

impl Machine {
    pub(crate) fn from_values(
        reg: &Registry,
        values: &Values,
        tables: &Tables,
    ) -> Result<Machine, String> {
        let lk = ValueLookup { reg, values };
        let sw = SwivelParams::read(&lk, "");
        let (beta_min, beta_max) = (sw.beta_min, sw.beta_max);
        if beta_min >= beta_max {
            return Err(format!(
                "swivel.beta_min ({:.3} deg) must be below swivel.beta_max ({:.3} deg)",
                beta_min.to_degrees(),
                beta_max.to_degrees()
            ));
        }
        let b0 = sw.beta_start;
        if b0 < beta_min || b0 > beta_max {
            return Err(format!(
                "swivel.beta_start ({:.3} deg) must lie between the end stops ({:.3} .. {:.3} deg)",
                b0.to_degrees(),
                beta_min.to_degrees(),
                beta_max.to_degrees()
            ));
        }
        let (pistons, chambers) = pistons_and_chambers(&lk, beta_min, beta_max)?;
        let spring = servo_spring(&lk, beta_min, beta_max)?;
        let beta_abs_max = beta_max.abs().max(beta_min.abs());
        let group = modules::build_group(lk.choice("pumping_group")?, &lk, beta_abs_max)?;
        let pulsation = match lk.choice("pulsation")? {
            "off" => PulsationMode::Off,
            "mean" => PulsationMode::Mean,
            "pistons" => PulsationMode::Pistons,
            _ => PulsationMode::Table,
        };
        let uses_table = matches!(pulsation, PulsationMode::Mean | PulsationMode::Table);
        if uses_table && tables.pump.is_none() {
            return Err("pulsation mode 'mean' or 'table' needs a pulsation table".into());
        }
        let v_max = group.displacement(beta_abs_max).abs();
        let loss = LossParams::read(&lk, "");
        let breakaway = BreakawayParams::read(&lk, "");
        let bank = if pulsation == PulsationMode::Pistons {
            let range = (beta_min, beta_max);
            let (v_comp, k_ext) = (loss.compression_volume, loss.leak_external);
            Some(PistonBank::new(group.as_ref(), range, v_comp, k_ext)?)
        } else {
            None
        };
        let oil = OilParams::read(&lk, "");
        let rating = RatingParams::read(&lk, "");
        let scale = ScaleParams::read(&lk, "");
        let mut m = Machine {
            beta_min,
            beta_max,
            j_swivel: sw.j,
            // decided below, once the friction and the seals are in place
            constant_friction: None,
            friction: {
                let b = BearingFrictionParams::read(&lk, "");
                Friction {
                    viscous: sw.viscous,
                    coulomb: sw.coulomb,
                    stiction: sw.stiction,
                    stick_band: sw.stick_band,
                    stribeck_speed: b.stribeck_speed,
                    bearing_radius: b.bearing_radius,
                    mu_coulomb: b.mu_coulomb,
                    mu_stiction: b.mu_stiction,
                    bearing_span: b.bearing_span,
                }
            },
            pistons,
            chambers,
            spring,
            bias: match lk.choice("bias_pressure")? {
                "higher_port" => BiasPressure::HigherPort {
                    dp: ShuttleParams::read(&lk, "").dp_smooth,
                },
                _ => BiasPressure::PortB,
            },
            group,
            pulsation,
            tables: tables.clone(),
            valve_plate: ValvePlate::read(&lk, ""),
            bank,
            losses: LossModel {
                k_int: loss.leak_internal,
                k_ext: loss.leak_external,
                v_comp: loss.compression_volume,
                bulk_modulus: oil.fluid.k_oil,
                c_visc: loss.friction_viscous,
                t_coulomb: loss.friction_coulomb,
                c_press: loss.friction_pressure,
                t_breakaway: breakaway.friction_breakaway,
                c_breakaway: breakaway.friction_breakaway_pressure,
                v_max,
                w_smooth: loss.speed_smoothing,
            },
            valve_mode: lk.choice("control_mode")? == "valve",
            rho: oil.fluid.rho0,
            fluid: oil.fluid,
            cd: oil.cd,
            dp_t: oil.dp_t,
            scale: [
                scale.setting_piston,
                scale.servo_spring,
                scale.pumping_group,
                scale.pulsation,
            ],
            v_max,
            p_rated: rating.pressure_rated,
            w_rated: rating.speed_rated,
            w_min: rating.speed_min,
        };
        // A table follows the machine (a derived table derived anew from its
        // inputs, another regenerated or refused when made for other
        // parameters); unused when off or pistons.
        if uses_table {
            m.tables = tables.for_machine(&m)?;
        }
        m.refresh_friction();
        Ok(m)
    }
}

/// The pulsation tables of a machine description derived from its piston
/// model ([`crate::model::pulsation_derive`]): `(file name, file text)` for
/// the pump table and, when the description lists one, the motor table.
/// `command` is written into the headers (the command that made them).
pub fn derived_tables(
    desc: &Description,
    resource_dir: &Path,
    command: &str,
) -> Result<Vec<(String, String)>, BuildError> {
    let built = build(desc, Some(resource_dir))?;
    let values = built.registry.start_values();
    let m = Machine::from_values(&built.registry, &values, &built.tables)
        .map_err(|e| BuildError::other(format!("inconsistent machine: {e}")))?;
    let names = |key: &str| {
        built
            .registry
            .by_name(key)
            .and_then(|v| values.strings.get(v.slot).cloned())
            .unwrap_or_default()
    };
    let (pump, motor) = (names("pulsation.table"), names("pulsation.table_motor"));
    if pump.is_empty() {
        return Err(BuildError::other(
            "the description lists no pulsation table file (field 'resources')",
        ));
    }
    let inputs = m.table_inputs();
    let mut out = Vec::new();
    for (name, is_motor) in [(pump.clone(), false), (motor.clone(), true)] {
        if is_motor && motor == pump {
            continue;
        }
        let table = inputs.derive(is_motor).map_err(BuildError::other)?;
        out.push((name, table.to_csv(&inputs.header(is_motor, command))));
    }
    Ok(out)
}

/// One revolution of a machine's pump (or motor) cycle at its rated point
/// as CSV ([`crate::model::pulsation_derive::TableInputs::cycle_csv`]).
pub fn rated_cycle_csv(
    desc: &Description,
    resource_dir: &Path,
    motor: bool,
) -> Result<String, BuildError> {
    let built = build(desc, Some(resource_dir))?;
    let values = built.registry.start_values();
    let m = Machine::from_values(&built.registry, &values, &built.tables)
        .map_err(|e| BuildError::other(format!("inconsistent machine: {e}")))?;
    let inputs = m.table_inputs();
    let table = if motor {
        &m.tables.motor
    } else {
        &m.tables.pump
    };
    let table = table
        .as_ref()
        .ok_or_else(|| BuildError::other("the machine has no pulsation table"))?;
    inputs
        .cycle_csv(table, motor, inputs.beta_ref, inputs.dp_ref, inputs.w_ref)
        .map_err(BuildError::other)
}
