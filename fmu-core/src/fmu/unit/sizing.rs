//! The unit description files of the library (`machines/units/`), written
//! from the machines and controllers they combine: one unit per size, the
//! controller sized for that size by a stated rule.
//!
//! **Rule (every family):** a controller is sized for one reference
//! machine (the MMC for the PVplus 360, the HP for the V14-110). For
//! another size its metering is scaled with the swept volume of the
//! setting piston's control face, `V_sp = pi/4 d_control^2 stroke`: the
//! metering widths and the largest metering area by `r = V_sp / V_sp,ref`,
//! so at the same pressures the setting piston crosses its stroke in the
//! same time. The spool, its springs and the pressure setting are kept,
//! so the static characteristic (regulation offset, pressure band) is the
//! same for every size. The HP's feedback lever reads the setting piston
//! travel: its `feedback.piston_stroke` is the size's own stroke.

use std::path::Path;

use serde_json::{json, Value};

use crate::description::Description;
use crate::fmu::machine::MachineModel;
use crate::slave::SimModel;

/// A family of units: a machine series with its usual controller.
pub struct UnitFamily {
    pub series: &'static str,
    /// Model identifier of the controller's description file.
    pub controller: &'static str,
    /// The machine the controller's description is sized for.
    pub reference: &'static str,
    /// Suffix of the unit's model identifier and file name.
    pub suffix: &'static str,
    /// Parameters of the controller scaled with `r`.
    pub scaled: &'static [&'static str],
    /// Whether the controller's feedback reads the setting piston stroke.
    pub piston_stroke: bool,
    /// The unit description without the sized values.
    pub template: fn(machine: &Description) -> Value,
}

/// The families the library writes units for.
pub const FAMILIES: &[UnitFamily] = &[
    UnitFamily {
        series: "PVplus",
        controller: "MMC",
        reference: "PVplus_360",
        suffix: "MMC",
        scaled: &["metering.w_PA", "metering.w_AT", "metering.area_max"],
        piston_stroke: false,
        template: pvplus_mmc,
    },
    UnitFamily {
        series: "V14",
        controller: "HP",
        reference: "V14_110",
        suffix: "HP",
        scaled: &["metering.w_PA", "metering.w_AT", "metering.area_max"],
        piston_stroke: true,
        template: bent_axis_hp,
    },
    UnitFamily {
        series: "V12",
        controller: "HP",
        reference: "V14_110",
        suffix: "HP",
        scaled: &["metering.w_PA", "metering.w_AT", "metering.area_max"],
        piston_stroke: true,
        template: bent_axis_hp,
    },
];

fn input(unit: &str, display: &str, start: f64, min: f64, description: &str, to: &[&str]) -> Value {
    json!({"unit": unit, "display_unit": display, "start": start, "min": min, "max": 1e9,
           "description": description, "to": to})
}

fn speed_and_ports(inputs: &mut serde_json::Map<String, Value>, machine: &str) {
    let rpm = std::f64::consts::TAU / 60.0;
    let mut speed = input(
        "rad/s",
        "rpm",
        1500.0 * rpm,
        -2000.0,
        "Shaft speed",
        &[&format!("{machine}.shaft_speed")],
    );
    speed["max"] = json!(2000.0);
    inputs.insert("shaft_speed".into(), speed);
}

/// PVplus + MMC: the outlet B is the compensator's system and supply
/// pressure, the case its tank and spring-chamber drain.
fn pvplus_mmc(m: &Description) -> Value {
    let mut inputs = serde_json::Map::new();
    let mut setting = input("Pa", "bar", 199e5, 0.0,
        "Pressure setting of the compensator: the outlet pressure above the case drain at which the spool reaches its control position (mmc.p_ref = p_case + pressure_setting)",
        &["mmc.p_ref"]);
    setting["max"] = json!(400e5);
    setting["plus"] = json!("p_case");
    inputs.insert("pressure_setting".into(), setting);
    speed_and_ports(&mut inputs, "pump");
    inputs.insert(
        "p_A".into(),
        input(
            "Pa",
            "bar",
            1e5,
            0.0,
            "Pressure at the inlet port A (absolute)",
            &["pump.p_A"],
        ),
    );
    inputs.insert("p_B".into(), input("Pa", "bar", 200e5, 0.0,
        "Pressure at the outlet port B (absolute): also the compensator's system and supply pressure",
        &["pump.p_B", "pump.valve.p_supply", "mmc.p_sys"]));
    inputs.insert(
        "p_case".into(),
        input(
            "Pa",
            "bar",
            1e5,
            0.0,
            "Case drain pressure (absolute): also the compensator's tank and spring-chamber drain",
            &["pump.p_case", "pump.valve.p_tank", "mmc.p_tank"],
        ),
    );
    json!({
        "kind": "unit",
        "title": format!("{} with its MMC pressure compensator (one FMU)", m.title),
        "description": "The pump and its MMC constant-pressure compensator integrated in one solver: set the pressure setting (a difference above the case drain), the shaft speed and the port and case pressures; the compensator meters the setting chamber and the pump strokes to hold the outlet pressure at the setting. The pulsation is 'mean'; module.pulsation is a parameter ('table', the full ripple, settles at 100 to 300 bar with the setting circuit's physical damping: seal friction, spool clearance shear, damping bore, transient flow forces).",
        "parts": {
            "pump": {"model": m.model_identifier, "modules": {"control_mode": "valve", "pulsation": "mean"}},
            "mmc": {"model": "MMC"}
        },
        "inputs": inputs,
        "connections": [
            "pump.chamber_A.pressure -> mmc.p_A",
            "mmc.valve.area_PA -> pump.valve.area_PA",
            "mmc.valve.area_AT -> pump.valve.area_AT"
        ],
        "default_experiment": {"start_time": 0.0, "stop_time": 0.5, "tolerance": 1e-6, "step_size": 1e-3}
    })
}

/// V14/V12 motor + HP: the pilot pressure is the command; the servo supply
/// is the motor's high-pressure port A, the case its tank.
fn bent_axis_hp(m: &Description) -> Value {
    let mut inputs = serde_json::Map::new();
    inputs.insert("p_pilot".into(), input("Pa", "bar", 0.0, 0.0,
        "Pilot pressure at X5 above the case (the command): full displacement up to the threshold, then falling over the modulating range (hp.p_pilot = p_case + p_pilot)",
        &["hp.p_pilot"]));
    inputs["p_pilot"]["plus"] = json!("p_case");
    inputs["p_pilot"]["max"] = json!(100e5);
    speed_and_ports(&mut inputs, "motor");
    inputs.insert("p_A".into(), input("Pa", "bar", 200e5, 0.0,
        "Pressure at port A (absolute; the high-pressure side in motor operation): also the HP's servo supply",
        &["motor.p_A", "motor.valve.p_supply", "hp.p_supply"]));
    inputs.insert(
        "p_B".into(),
        input(
            "Pa",
            "bar",
            1e5,
            0.0,
            "Pressure at port B (absolute)",
            &["motor.p_B"],
        ),
    );
    inputs.insert(
        "p_case".into(),
        input(
            "Pa",
            "bar",
            1e5,
            0.0,
            "Case drain pressure (absolute): also the HP's tank",
            &["motor.p_case", "motor.valve.p_tank", "hp.p_tank"],
        ),
    );
    json!({
        "kind": "unit",
        "title": format!("{} with its HP hydraulic proportional control (one FMU)", m.title),
        "description": "The motor and its HP displacement control integrated in one solver: set the pilot pressure (a difference above the case), the shaft speed and the port and case pressures; the HP spool meters the setting chamber against its feedback spring, moved by the setting piston. Port A is the servo supply (the high-pressure side of a motor). The pulsation is 'mean'; module.pulsation is a parameter.",
        "parts": {
            "motor": {"model": m.model_identifier, "modules": {"control_mode": "valve", "pulsation": "mean"}},
            "hp": {"model": "HP"}
        },
        "inputs": inputs,
        "connections": [
            "motor.chamber_A.pressure -> hp.p_A",
            "motor.setting_piston_A.position -> hp.x_piston",
            "hp.valve.area_PA -> motor.valve.area_PA",
            "hp.valve.area_AT -> motor.valve.area_AT"
        ],
        "default_experiment": {"start_time": 0.0, "stop_time": 1.0, "tolerance": 1e-6, "step_size": 1e-3}
    })
}

/// A machine's setting piston: control-face swept volume [m3] and stroke [m].
fn swept_volume(desc: &Description, res: &Path) -> Result<(f64, f64), String> {
    let m = MachineModel::new(desc, Some(res))?;
    let get = |n: &str| {
        m.registry()
            .by_name(n)
            .map(|v| m.values().reals[v.slot])
            .ok_or(format!("{}: no {n}", desc.model_identifier))
    };
    let (d, s) = (
        get("setting_piston_A.d_control")?,
        get("setting_piston_A.stroke")?,
    );
    Ok((std::f64::consts::PI / 4.0 * d * d * s, s))
}

fn parameter(reg: &crate::registry::Registry, name: &str) -> Result<(f64, &'static str), String> {
    let v = reg.by_name(name).ok_or(format!("no parameter {name}"))?;
    match v.start {
        Some(crate::registry::Start::Real(x)) => Ok((x, v.unit.unwrap_or("1"))),
        _ => Err(format!("{name} is not a real parameter")),
    }
}

/// The unit description text of `machine` in `family`; `command` names
/// what wrote it (in the notes). `find` gives a description by model
/// identifier.
pub fn unit_file(
    family: &UnitFamily,
    machine: &Description,
    res: &Path,
    find: &dyn Fn(&str) -> Result<Description, String>,
    command: &str,
) -> Result<String, String> {
    let (v, s) = swept_volume(machine, res)?;
    let (v_ref, _) = swept_volume(&find(family.reference)?, res)?;
    let r = v / v_ref;
    let ctl = find(family.controller)?;
    let reg = crate::models::registry_for(&ctl, None).map_err(|e| e.to_string())?;
    let mut unit = (family.template)(machine);
    unit["model_identifier"] = json!(format!("{}_{}", machine.model_identifier, family.suffix));
    unit["series"] = json!(family.series);
    if let Some(size) = &machine.size {
        unit["size"] = json!(size);
    }
    let part = if family.suffix == "MMC" { "mmc" } else { "hp" };
    let mut params = serde_json::Map::new();
    let rule = format!(
        "r = V_sp / V_sp,{} = {r:.4} (setting piston control-face swept volume pi/4 d_control^2 stroke: {:.4e} m3 / {v_ref:.4e} m3); written by {command}",
        family.reference,
        v
    );
    for name in family.scaled {
        let (x, unit_name) = parameter(&reg, name)?;
        params.insert((*name).into(), json!({"value": x * r, "unit": unit_name, "provenance": "derived",
            "note": format!("the {} value {x:.4e} {unit_name} scaled with {rule}", family.controller)}));
    }
    if family.piston_stroke {
        params.insert("feedback.piston_stroke".into(), json!({"value": s, "unit": "m", "provenance": "derived",
            "note": format!("the machine's setting_piston_A.stroke (its mechanism between the swivel limits); written by {command}")}));
    }
    unit["parts"][part]["parameters"] = Value::Object(params);
    serde_json::to_string_pretty(&unit)
        .map(|t| t + "\n")
        .map_err(|e| e.to_string())
}

/// Every unit description file of the library in `machines` (the machine
/// descriptions' folder): `(path in machines/units, text)`, for each machine
/// of a family's series.
pub fn library_unit_files(machines: &Path) -> Result<Vec<(std::path::PathBuf, String)>, String> {
    let mut descs = Vec::new();
    let rd = std::fs::read_dir(machines).map_err(|e| format!("{}: {e}", machines.display()))?;
    let mut paths: Vec<_> = rd
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    paths.sort();
    for p in paths {
        let text = std::fs::read_to_string(&p).map_err(|e| format!("{}: {e}", p.display()))?;
        if let Ok(d) = Description::parse(&text) {
            descs.push(d);
        }
    }
    let find = |id: &str| {
        descs
            .iter()
            .find(|d| d.model_identifier == id)
            .cloned()
            .ok_or(format!(
                "no description with model_identifier '{id}' in {}",
                machines.display()
            ))
    };
    let res = machines.join("resources");
    let mut out = Vec::new();
    for fam in FAMILIES {
        for m in descs.iter().filter(|d| {
            d.kind == "machine" && !d.generic && d.series.as_deref() == Some(fam.series)
        }) {
            let name = format!("{}_{}.json", m.model_identifier, fam.suffix).to_lowercase();
            let text = unit_file(fam, m, &res, &find, "fmu-export unit-files")
                .map_err(|e| format!("unit of {}: {e}", m.model_identifier))?;
            out.push((machines.join(super::UNITS_DIR).join(name), text));
        }
    }
    Ok(out)
}
