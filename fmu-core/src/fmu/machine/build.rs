//! Building a machine FMU from a description: the module choice, the
//! registry of its variables, the pulsation tables, and the assembled
//! [`Machine`] from the values in a registry's store.

use std::path::Path;
use std::sync::Arc;

use crate::description::Description;
use crate::fmu::machine::declarations::{
    input_specs, output_specs, parameter_specs, read_choice, union_specs, widest, Choice, G_OTHER,
    G_PULS,
};
use crate::model::losses::LossModel;
use crate::model::machine::{ChamberData, Machine, PistonPressure, SettingPiston, Tables};
use crate::model::mechanism;
use crate::model::modules::{self, Lookup, SLOTS};
use crate::model::pulsation::{PulsationMode, PulsationTable};
use crate::model::swivel::Friction;
use crate::params::ParamReader;
use crate::registry::{Causality, EnumType, Registry, Store, Values, VarSpec, Variability};
use crate::units::u;

/// Everything a description produces.
pub(crate) struct Built {
    pub(crate) registry: Registry,
    pub(crate) choice: Choice,
    pub(crate) tables: Tables,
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

pub(crate) fn build(desc: &Description, resource_dir: Option<&Path>) -> Result<Built, String> {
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

impl Machine {
    pub(crate) fn from_values(
        reg: &Registry,
        values: &Values,
        tables: &Tables,
    ) -> Result<Machine, String> {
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
}
