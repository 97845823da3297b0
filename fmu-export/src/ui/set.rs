//! `--set NAME=VALUE[UNIT]`: parsed, checked against the registry, and
//! turned into a description-file entry.

use axial_piston_fmu::description::{Description, ParamEntry};
use axial_piston_fmu::registry::{Causality, Provenance, Registry, VarType};
use axial_piston_fmu::units;
use fmu_export::fmt::fmt_human;

use super::library::Loaded;
use super::values::{allowed_units, display_unit, in_unit, is_module_choice, range_text};
use super::SET_NOTE;
use axial_piston_fmu::suggest::close_matches;

/// One `--set NAME=VALUE[UNIT]`.
#[derive(Debug, Clone, PartialEq)]
pub struct SetArg {
    pub name: String,
    pub value: f64,
    pub unit: Option<String>,
}

/// Parse `NAME=VALUE[UNIT]` (`setting_piston.lchain=62mm`, `x=1e-13 m3/(s.Pa)`).
pub fn parse_set(s: &str) -> Result<SetArg, String> {
    let bad = |why: &str| {
        Err(format!(
            "malformed --set '{s}': {why}; expected NAME=VALUE[UNIT], e.g. --set swivel.beta_max=18deg"
        ))
    };
    let Some((name, rest)) = s.split_once('=') else {
        return bad("no '='");
    };
    let name = name.trim();
    if name.is_empty() {
        return bad("no parameter name before '='");
    }
    if name.contains(char::is_whitespace) {
        return bad("the parameter name contains a space");
    }
    let rest = rest.trim();
    if rest.is_empty() {
        return bad("no value after '='");
    }
    // The longest prefix that is a number is the value, the rest the unit.
    let mut split = None;
    for (i, _) in rest.char_indices().skip(1).chain([(rest.len(), ' ')]) {
        let head = &rest[..i];
        let numeric = head
            .chars()
            .all(|c| c.is_ascii_digit() || "+-.eE".contains(c));
        if numeric && head.parse::<f64>().is_ok() {
            split = Some(i);
        }
    }
    let Some(i) = split else {
        return bad(&format!("'{rest}' does not start with a number"));
    };
    let value: f64 = rest[..i].parse().map_err(|_| "unreachable".to_string())?;
    if !value.is_finite() {
        return bad("the value is not finite");
    }
    let unit = rest[i..].trim();
    if unit.is_empty() {
        return Ok(SetArg {
            name: name.into(),
            value,
            unit: None,
        });
    }
    if !unit.starts_with(|c: char| c.is_alphabetic() || c == '%' || c == '(') {
        return bad(&format!("'{rest}' is not a number followed by a unit"));
    }
    Ok(SetArg {
        name: name.into(),
        value,
        unit: Some(unit.into()),
    })
}

/// A JSON number: an integer when the value is whole.
fn json_number(x: f64) -> serde_json::Value {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        serde_json::Value::from(x as i64)
    } else {
        serde_json::Number::from_f64(x).map_or(serde_json::Value::Null, serde_json::Value::Number)
    }
}

/// Names that `--set` accepts: numeric parameters (not module choices).
fn settable_names(reg: &Registry) -> Vec<String> {
    reg.variables
        .iter()
        .filter(|v| {
            v.causality == Causality::Parameter
                && matches!(v.var_type, VarType::Real | VarType::Integer)
        })
        .map(|v| v.name.clone())
        .collect()
}

/// Check a `--set` against the machine's registry and return the entry to
/// write into the description (value in the unit given) and its SI value.
pub(super) fn entry_for_set(m: &Loaded, s: &SetArg) -> Result<(ParamEntry, f64), String> {
    let id = &m.desc.model_identifier;
    let Some(v) = m.registry.by_name(&s.name) else {
        let close = close_matches(&s.name, &settable_names(&m.registry));
        let hint = if close.is_empty() {
            " (`fmu-export show` lists them)".to_string()
        } else {
            format!("; did you mean {}?", close.join(", "))
        };
        return Err(format!("unknown parameter '{}' of {id}{hint}", s.name));
    };
    if is_module_choice(v) {
        return Err(module_choice_message(&v.name, id, None));
    }
    match v.causality {
        Causality::Parameter => {}
        Causality::CalculatedParameter => {
            return Err(format!(
                "'{}' is calculated from other parameters and cannot be set",
                s.name
            ))
        }
        other => {
            return Err(format!(
                "'{}' is an {} of the FMU, not a parameter; set it from the importer at run time",
                s.name,
                other.as_str()
            ))
        }
    }
    let file_entry = m.desc.parameters.get(&s.name);
    let (si_value, unit_written) = match v.var_type {
        VarType::Integer => {
            if let Some(u) = s.unit.as_deref().filter(|u| *u != "1") {
                return Err(format!(
                    "wrong unit '{u}' for '{}': it is a whole number without a unit",
                    s.name
                ));
            }
            if s.value.fract() != 0.0 {
                return Err(format!(
                    "'{}' must be a whole number, got {}",
                    s.name, s.value
                ));
            }
            (s.value, None)
        }
        VarType::Real => {
            let si = v.unit.unwrap_or("1");
            let allowed = allowed_units(si);
            let given = s
                .unit
                .clone()
                .or_else(|| file_entry.and_then(|e| e.unit.clone()))
                .unwrap_or_else(|| si.to_string());
            if !allowed.contains(&given.as_str()) {
                return Err(format!(
                    "wrong unit '{given}' for '{}'{}; allowed units: {}",
                    s.name,
                    units::not_taken_hint(&given),
                    allowed.join(", ")
                ));
            }
            let x = units::to_si(s.value, &given, si)?;
            (x, Some(given))
        }
        _ => {
            return Err(format!(
                "'{}' is not a numeric parameter and cannot be set with --set",
                s.name
            ))
        }
    };
    let lo = v.min.unwrap_or(f64::NEG_INFINITY);
    let hi = v.max.unwrap_or(f64::INFINITY);
    if si_value < lo || si_value > hi {
        let du = display_unit(v);
        let shown = du.map_or(s.value, |u| in_unit(si_value, v, u));
        let mut msg = format!(
            "value {} {} of '{}' is out of range; allowed {} {}",
            fmt_human(shown),
            du.unwrap_or(""),
            s.name,
            range_text(v, du),
            du.unwrap_or("")
        );
        if let (Some(given), Some(du)) = (unit_written.as_deref(), du) {
            if given != du {
                msg.push_str(&format!(" (= {} {given})", range_text(v, Some(given))));
            }
        }
        return Err(msg.trim_end().to_string());
    }
    Ok((
        ParamEntry {
            value: json_number(s.value),
            unit: unit_written,
            provenance: Provenance::Assumed,
            note: Some(SET_NOTE.into()),
        },
        si_value,
    ))
}

/// The entry a `--set` writes into `desc`, before any check: the value in
/// the unit given, else the file's unit for it. `build-one` builds the
/// registry of a file that does not build as it is from the description
/// with these entries; [`entry_for_set`] then checks each against it.
pub(super) fn unchecked_entry(desc: &Description, s: &SetArg) -> ParamEntry {
    ParamEntry {
        value: json_number(s.value),
        unit: s
            .unit
            .clone()
            .or_else(|| desc.parameters.get(&s.name).and_then(|e| e.unit.clone())),
        provenance: Provenance::Assumed,
        note: Some(SET_NOTE.into()),
    }
}

/// A `--set` of a module choice (`module.pulsation=off`): modules are
/// switched with `transform`, which also drops the parameters the old module
/// used and copies those the new one needs. `choice` is the value given when
/// it is a word (else the placeholder `<CHOICE>`).
pub(super) fn module_choice_message(name: &str, machine: &str, choice: Option<&str>) -> String {
    let slot = name.rsplit('.').next().unwrap_or(name);
    format!(
        "'{name}' is a module choice, not a value; switch modules with `fmu-export transform {machine} --modules {slot}={} --out <FILE>`",
        choice.unwrap_or("<CHOICE>")
    )
}

/// The module-choice message for a `--set NAME=WORD` whose name is a module
/// slot (`module.<slot>`), which [`parse_set`] would call malformed (its
/// value is not a number); `None` for any other `--set`.
pub(super) fn module_word(s: &str, machine: &str) -> Option<String> {
    let (name, value) = s.split_once('=')?;
    let (name, value) = (name.trim(), value.trim());
    let word = !value.is_empty() && value.chars().all(|c| c.is_alphanumeric() || c == '_');
    let numeric = value.starts_with(|c: char| c.is_ascii_digit() || "+-.".contains(c));
    (name.starts_with("module.") && word && !numeric)
        .then(|| module_choice_message(name, machine, Some(value)))
}

/// `value unit` of a file entry for messages.
pub(super) fn entry_text(e: &ParamEntry) -> String {
    match e.unit.as_deref() {
        Some("1") | None => e.value.to_string(),
        Some(u) => format!("{} {u}", e.value),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_arguments() {
        let s = parse_set("setting_piston.lchain=62mm").unwrap();
        assert_eq!(s.name, "setting_piston.lchain");
        assert_eq!(s.value, 62.0);
        assert_eq!(s.unit.as_deref(), Some("mm"));
        let s = parse_set("x = 1e-13 m3/(s.Pa)").unwrap();
        assert_eq!((s.value, s.unit.as_deref()), (1e-13, Some("m3/(s.Pa)")));
        let s = parse_set("friction.coulomb=12").unwrap();
        assert_eq!((s.value, s.unit), (12.0, None));
        assert_eq!(parse_set("a=-2.5e3bar").unwrap().value, -2500.0);
        assert_eq!(parse_set("a=.5%").unwrap().unit.as_deref(), Some("%"));
        for bad in ["lchain", "=5", "a=", "a=mm", "a=inf", "a=1,5", "a b=1"] {
            let e = parse_set(bad).unwrap_err();
            assert!(
                e.contains("malformed --set") && e.contains(bad),
                "{bad}: {e}"
            );
        }
    }
}
