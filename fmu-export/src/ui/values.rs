//! Values, units and ranges of registry variables as people read them.

use axial_piston_fmu::description::Description;
use axial_piston_fmu::registry::{Causality, Registry, Start, VarType, Variable};
use axial_piston_fmu::units;
use fmu_export::fmt::fmt_human;

/// The prefix of the Enumeration parameters that hold a module choice
/// (`module.<slot>`, set in a description file's `modules`).
const MODULE_PREFIX: &str = "module.";

/// Whether `v` holds a module choice. Other Enumeration parameters
/// (`fmu.input_range`, which every FMU has) are settings of the FMU that a
/// description file does not choose: taking them for slots made `show` and
/// `transform` offer a slot the model then refuses.
pub(super) fn is_module_choice(v: &Variable) -> bool {
    matches!(v.var_type, VarType::Enumeration(_))
        && v.causality == Causality::Parameter
        && v.name.starts_with(MODULE_PREFIX)
}

/// The module slot an Enumeration parameter chooses (its last dotted part,
/// as in `module.<slot>`).
pub(super) fn slot_of(v: &Variable) -> &str {
    v.name.rsplit('.').next().unwrap_or(&v.name)
}

/// Items (name, description) of an Enumeration variable.
pub(super) fn enum_items<'a>(reg: &'a Registry, v: &Variable) -> &'a [(String, String)] {
    match v.var_type {
        VarType::Enumeration(i) => reg.enum_types.get(i).map_or(&[], |t| &t.items[..]),
        _ => &[],
    }
}

/// The module-choice variables of a registry: (slot, variable).
pub(super) fn module_vars(reg: &Registry) -> Vec<(&str, &Variable)> {
    reg.variables
        .iter()
        .filter(|v| is_module_choice(v))
        .map(|v| (slot_of(v), v))
        .collect()
}

/// SI unit and the units a value may be given in (SI first).
pub(super) fn allowed_units(si: &str) -> Vec<&'static str> {
    match units::lookup(si) {
        Some(u) => std::iter::once(u.name)
            .chain(u.displays.iter().map(|d| d.name))
            .collect(),
        None => Vec::new(),
    }
}

/// The display unit of a real variable (its SI unit if it has none).
pub(super) fn display_unit(v: &Variable) -> Option<&'static str> {
    v.display_unit.or(v.unit)
}

/// A value (SI) in a unit of its variable.
pub(super) fn in_unit(x: f64, v: &Variable, unit: &str) -> f64 {
    match v.unit {
        Some(si) => units::from_si(x, si, unit).unwrap_or(x),
        None => x,
    }
}

/// A bound for people: 7 significant digits.
fn fmt_bound(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return fmt_human(x);
    }
    let rounded: f64 = format!("{x:.6e}").parse().unwrap_or(x);
    fmt_human(rounded)
}

/// "lo .. hi" (or ">= lo", "<= hi", "") in `unit`.
pub(super) fn range_text(v: &Variable, unit: Option<&str>) -> String {
    let conv = |x: f64| match unit {
        Some(u) => fmt_bound(in_unit(x, v, u)),
        None => fmt_bound(x),
    };
    match (v.min, v.max) {
        (Some(lo), Some(hi)) => format!("{} .. {}", conv(lo), conv(hi)),
        (Some(lo), None) => format!(">= {}", conv(lo)),
        (None, Some(hi)) => format!("<= {}", conv(hi)),
        (None, None) => String::new(),
    }
}

/// Which unit `show` prints a value in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum UnitMode {
    File,
    Display,
    Si,
}

pub(super) fn shown_unit(v: &Variable, desc: &Description, mode: UnitMode) -> Option<&'static str> {
    let si = v.unit?;
    match mode {
        UnitMode::Si => Some(si),
        UnitMode::Display => display_unit(v),
        UnitMode::File => {
            let given = desc.parameters.get(&v.name).and_then(|e| e.unit.as_deref());
            match given.and_then(|g| allowed_units(si).into_iter().find(|u| *u == g)) {
                Some(u) => Some(u),
                None => display_unit(v),
            }
        }
    }
}

pub(super) fn value_text(reg: &Registry, v: &Variable, unit: Option<&str>) -> String {
    if v.causality == Causality::CalculatedParameter {
        return "(calculated)".into();
    }
    match (&v.start, v.var_type) {
        (Some(Start::Integer(i)), VarType::Enumeration(_)) => enum_items(reg, v)
            .get((*i as usize).wrapping_sub(1))
            .map_or_else(|| i.to_string(), |(n, _)| n.clone()),
        (Some(Start::Real(x)), _) => match unit {
            Some(u) => fmt_human(in_unit(*x, v, u)),
            None => fmt_human(*x),
        },
        (Some(Start::Integer(i)), _) => i.to_string(),
        (Some(Start::Boolean(b)), _) => b.to_string(),
        (Some(Start::String(s)), _) => s.clone(),
        (None, _) => "-".into(),
    }
}

/// The displacement a library row shows: a parameter whose name contains
/// "displacement" with a volume unit (from the registry, else the file).
pub(super) fn displacement_of(desc: &Description, reg: Option<&Registry>) -> Option<f64> {
    if let Some(reg) = reg {
        let found = reg.variables.iter().find_map(|v| match (&v.start, v.unit) {
            (Some(Start::Real(x)), Some("m3"))
                if v.causality == Causality::Parameter && v.name.contains("displacement") =>
            {
                Some(*x)
            }
            _ => None,
        });
        if found.is_some() {
            return found;
        }
    }
    desc.parameters.iter().find_map(|(k, e)| {
        if !k.contains("displacement") {
            return None;
        }
        let x = e.value.as_f64()?;
        units::to_si(x, e.unit.as_deref()?, "m3").ok()
    })
}
