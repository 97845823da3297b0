//! The transform as a pure plan: from the source machine's description and
//! registry, the library's other machines and the module changes, what the
//! new description keeps, drops, copies from another machine and leaves to
//! fill in, and what the model still reports. Nothing here reads or writes
//! files (the registry is built with the resource folder the caller gives,
//! `None` in the tests), so it is tested in memory (`tests.rs`).

use std::collections::BTreeSet;
use std::path::Path;

use axial_piston_fmu::description::{Description, DescriptionError, ParamEntry};
use axial_piston_fmu::models::registry_for;
use axial_piston_fmu::registry::{Provenance, Registry};
use axial_piston_fmu::units;

use super::super::values::{displacement_of, enum_items, module_vars, value_text};
use super::super::write::registry_order;
use axial_piston_fmu::suggest::close_matches;

/// One `--modules SLOT=CHOICE`, checked against the source's registry.
#[derive(Debug, Clone, PartialEq)]
pub(in crate::ui) struct Change {
    pub(in crate::ui) slot: String,
    /// The source's choice for the slot.
    pub(in crate::ui) from: String,
    pub(in crate::ui) to: String,
}

impl Change {
    /// Whether the source already uses the choice.
    pub(in crate::ui) fn is_noop(&self) -> bool {
        self.from == self.to
    }
}

/// Check `slot=choice` against the slots and choices of the source's
/// Enumeration parameters; the error names the allowed ones.
pub(in crate::ui) fn change(reg: &Registry, slot: &str, choice: &str) -> Result<Change, String> {
    let slots = module_vars(reg);
    let Some((_, v)) = slots.iter().find(|(s, _)| *s == slot) else {
        let slot_names: Vec<String> = slots.iter().map(|(s, _)| s.to_string()).collect();
        let close = close_matches(slot, &slot_names);
        let hint = if close.is_empty() {
            String::new()
        } else {
            format!("did you mean {}? ", close.join(", "))
        };
        return Err(format!(
            "unknown module slot '{slot}'; {hint}slots: {}",
            slot_names.join(", ")
        ));
    };
    let items: Vec<String> = enum_items(reg, v).iter().map(|(n, _)| n.clone()).collect();
    if !items.iter().any(|i| i == choice) {
        return Err(format!(
            "'{choice}' is not a choice of module slot '{slot}'; allowed: {}",
            items.join(", ")
        ));
    }
    Ok(Change {
        slot: slot.into(),
        from: value_text(reg, v, None),
        to: choice.into(),
    })
}

/// The new machine's name; `None`: derived from the source (title) or none
/// (series, size).
#[derive(Debug, Clone, Default)]
pub(in crate::ui) struct Naming {
    pub(in crate::ui) id: String,
    pub(in crate::ui) title: Option<String>,
    pub(in crate::ui) series: Option<String>,
    pub(in crate::ui) size: Option<String>,
}

/// A parameter the new modules need, copied from a library machine.
#[derive(Debug, Clone, PartialEq)]
pub(in crate::ui) struct Copied {
    pub(in crate::ui) name: String,
    /// The entry as written: the donor's value and unit, provenance
    /// assumed, a note naming the donor.
    pub(in crate::ui) entry: ParamEntry,
    /// Model identifier of the donor.
    pub(in crate::ui) from: String,
}

/// A parameter the new modules need that no library machine has: written
/// with value null, to be filled in.
#[derive(Debug, Clone, PartialEq)]
pub(in crate::ui) struct Missing {
    pub(in crate::ui) name: String,
    /// The unit it is written with: the SI unit's default display unit.
    pub(in crate::ui) unit: Option<String>,
    /// What the model says the parameter is.
    pub(in crate::ui) description: String,
}

/// What `transform` writes, and why.
#[derive(Debug, Clone)]
pub(in crate::ui) struct Plan {
    /// The new description, written as it is.
    pub(in crate::ui) desc: Description,
    /// The changes that switch a module (no-op changes left out).
    pub(in crate::ui) switched: Vec<Change>,
    /// Parameters of the source the new description keeps unchanged.
    pub(in crate::ui) kept: Vec<String>,
    /// Parameters of the source the new modules do not use.
    pub(in crate::ui) dropped: Vec<String>,
    /// Parameters the new modules need, copied from other library machines.
    pub(in crate::ui) copied: Vec<Copied>,
    /// Parameters the new modules need that no library machine has.
    pub(in crate::ui) missing: Vec<Missing>,
    /// What the model still reports on the new description, besides the
    /// parameters to fill in (e.g. a copied value out of its range).
    pub(in crate::ui) remaining: Vec<String>,
    /// Key order of the written file: module slots, then parameters in the
    /// order of the parameter sheet.
    pub(in crate::ui) module_order: Vec<String>,
    pub(in crate::ui) param_order: Vec<String>,
}

/// The registry of `desc`, or its problems one by one.
fn check(desc: &Description, resources: Option<&Path>) -> Result<Registry, Vec<DescriptionError>> {
    registry_for(desc, resources).map_err(|e| e.problems())
}

/// A parameter the new modules need, as the model states it.
struct Needed {
    name: String,
    /// SI unit ("" if the model gives none).
    unit: String,
    description: String,
}

/// The plan for switching `changes` on the source machine (`src`, its
/// registry `src_reg`; `resources`: the folder its resource files are read
/// from). Parameters the new modules need are taken from `library` (the
/// other machines, the source's own file left out). The error is a module
/// slot the new modules need and `changes` leaves without a choice.
pub(in crate::ui) fn plan(
    src: &Description,
    src_reg: &Registry,
    resources: Option<&Path>,
    library: &[&Description],
    changes: &[Change],
    naming: &Naming,
) -> Result<Plan, String> {
    // The candidate: the source with the modules switched.
    let mut cand = src.clone();
    for c in changes {
        cand.modules.insert(c.slot.clone(), c.to.clone());
    }
    cand.model_identifier = naming.id.clone();
    let mut dropped = Vec::new();
    let mut needed: Vec<Needed> = Vec::new();
    for p in check(&cand, resources).err().unwrap_or_default() {
        match p {
            DescriptionError::UnknownParameter { name, .. } => {
                cand.parameters.remove(&name);
                dropped.push(name);
            }
            DescriptionError::MissingParameter {
                name,
                description,
                unit,
            } => needed.push(Needed {
                name,
                unit: unit.trim().to_string(),
                description: description.trim().to_string(),
            }),
            DescriptionError::MissingModule { message, .. } => {
                return Err(format!(
                    "{message}\n(the new modules need a choice for this slot: add it to --modules)"
                ))
            }
            // Value problems are checked again once the file is complete.
            DescriptionError::BadParameter { .. } | DescriptionError::Other(_) => {}
        }
    }
    let kept = cand.parameters.keys().cloned().collect();
    let donors = donors(src, src_reg, library, changes);
    let (copied, missing) = fill_in(&mut cand, &needed, &donors);
    name(&mut cand, src, changes, naming, missing.is_empty());
    let (module_order, param_order, remaining) =
        final_check(&cand, resources, src_reg, &needed, &missing);
    Ok(Plan {
        desc: cand,
        switched: changes.iter().filter(|c| !c.is_noop()).cloned().collect(),
        kept,
        dropped,
        copied,
        missing,
        remaining,
        module_order,
        param_order,
    })
}

/// The library machines in the order they are asked for a parameter: those
/// using more of the switched choices first, then the one closest in
/// displacement, then the one sharing more values with the source, then by
/// model identifier.
fn donors<'a>(
    src: &Description,
    src_reg: &Registry,
    library: &[&'a Description],
    changes: &[Change],
) -> Vec<&'a Description> {
    let own_disp = displacement_of(src, Some(src_reg));
    let mut ranked: Vec<((usize, u64, usize), &Description)> = library
        .iter()
        .map(|&d| {
            let hits = changes
                .iter()
                .filter(|c| d.modules.get(&c.slot) == Some(&c.to))
                .count();
            let distance = match (own_disp, displacement_of(d, None)) {
                (Some(a), Some(b)) if a > 0.0 && b > 0.0 => ((a / b).ln().abs() * 1e6) as u64,
                _ => u64::MAX,
            };
            let shared = d
                .parameters
                .iter()
                .filter(|(k, e)| src.parameters.get(*k) == Some(*e))
                .count();
            ((hits, distance, shared), d)
        })
        .collect();
    ranked.sort_by(|a, b| {
        let ((ha, da, sa), (hb, db, sb)) = (a.0, b.0);
        hb.cmp(&ha)
            .then(da.cmp(&db))
            .then(sb.cmp(&sa))
            .then(a.1.model_identifier.cmp(&b.1.model_identifier))
    });
    ranked.into_iter().map(|(_, d)| d).collect()
}

/// Put every needed parameter into `cand`: from the first donor that has a
/// value for it (provenance assumed, a note naming the donor), else with
/// value null in the SI unit's display unit and a note to fill it in.
fn fill_in(
    cand: &mut Description,
    needed: &[Needed],
    donors: &[&Description],
) -> (Vec<Copied>, Vec<Missing>) {
    let mut copied = Vec::new();
    let mut missing = Vec::new();
    for Needed {
        name,
        unit,
        description: what,
    } in needed
    {
        let donor = donors.iter().find_map(|d| {
            d.parameters
                .get(name)
                .filter(|e| !e.value.is_null())
                .map(|e| (d, e))
        });
        match donor {
            Some((d, e)) => {
                let mut entry = e.clone();
                entry.provenance = Provenance::Assumed;
                entry.note = Some(format!(
                    "copied from {} as a starting point",
                    d.model_identifier
                ));
                cand.parameters.insert(name.clone(), entry.clone());
                copied.push(Copied {
                    name: name.clone(),
                    entry,
                    from: d.model_identifier.clone(),
                });
            }
            None => {
                let shown = match units::lookup(unit) {
                    Some(u) => Some(u.default_display.unwrap_or(u.name).to_string()),
                    None if unit.is_empty() => None,
                    None => Some(unit.clone()),
                };
                cand.parameters.insert(
                    name.clone(),
                    ParamEntry {
                        value: serde_json::Value::Null,
                        unit: shown.clone(),
                        provenance: Provenance::Assumed,
                        note: Some(format!("FILL IN: {what}")),
                    },
                );
                missing.push(Missing {
                    name: name.clone(),
                    unit: shown,
                    description: what.clone(),
                });
            }
        }
    }
    (copied, missing)
}

/// Title, series, size and description of the new machine.
fn name(
    cand: &mut Description,
    src: &Description,
    changes: &[Change],
    naming: &Naming,
    complete: bool,
) {
    let src_id = &src.model_identifier;
    cand.title = match &naming.title {
        Some(t) => t.clone(),
        None => {
            let base = if src.title.is_empty() {
                src_id.clone()
            } else {
                src.title.clone()
            };
            let switches: Vec<String> = changes
                .iter()
                .map(|c| format!("{}={}", c.slot, c.to))
                .collect();
            format!("{base}, {}", switches.join(", "))
        }
    };
    cand.series = naming.series.clone();
    cand.size = naming.size.clone();
    let switched: Vec<String> = changes
        .iter()
        .filter(|c| !c.is_noop())
        .map(|c| format!("{}: {} -> {}", c.slot, c.from, c.to))
        .collect();
    cand.description = format!(
        "Transformed from {src_id} by fmu-export transform ({}). {}",
        if switched.is_empty() {
            "no module changed".to_string()
        } else {
            switched.join("; ")
        },
        if complete {
            "Replace the assumed values with the machine's data."
        } else {
            "Fill in the parameters with value null and replace the assumed values with the machine's data."
        }
    );
}

/// Check the complete candidate: its registry gives the parameter sheet's
/// order; if it does not build, the source's order with the needed
/// parameters beside their sections, and what the model reports (the
/// parameters to fill in left out: they are listed already).
fn final_check(
    cand: &Description,
    resources: Option<&Path>,
    src_reg: &Registry,
    needed: &[Needed],
    missing: &[Missing],
) -> (Vec<String>, Vec<String>, Vec<String>) {
    let problems = match check(cand, resources) {
        Ok(reg) => {
            let (module_order, param_order) = registry_order(&reg);
            return (module_order, param_order, Vec::new());
        }
        Err(p) => p,
    };
    let filled: BTreeSet<&str> = missing.iter().map(|m| m.name.as_str()).collect();
    let mut remaining = Vec::new();
    for p in problems {
        match p {
            DescriptionError::BadParameter { name, .. } if filled.contains(name.as_str()) => {}
            DescriptionError::MissingParameter {
                name,
                description,
                unit,
            } => remaining.push(format!("{name} is missing ({description}, unit {unit})")),
            DescriptionError::UnknownParameter { name, .. } => {
                remaining.push(format!("{name} is not used"))
            }
            // One line each, as the model prints them.
            other => remaining.extend(other.to_string().lines().map(str::to_string)),
        }
    }
    let (module_order, src_order) = registry_order(src_reg);
    let mut base: Vec<String> = src_order;
    base.extend(needed.iter().map(|n| n.name.clone()));
    (module_order, sheet_order(&base), remaining)
}

fn prefix_of(name: &str) -> &str {
    name.split('.').next().unwrap_or(name)
}

/// `names` with each section (name prefix) together, sections in the order
/// they first appear, names in their order within a section.
fn sheet_order(names: &[String]) -> Vec<String> {
    let mut prefixes: Vec<&str> = Vec::new();
    for n in names {
        if !prefixes.contains(&prefix_of(n)) {
            prefixes.push(prefix_of(n));
        }
    }
    let mut sorted: Vec<String> = names.to_vec();
    sorted.sort_by_key(|n| {
        (
            prefixes.iter().position(|p| *p == prefix_of(n)),
            names.iter().position(|b| b == n),
        )
    });
    sorted
}
