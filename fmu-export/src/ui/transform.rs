//! `fmu-export transform`: a new description file from a library machine
//! with other module choices.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

use axial_piston_fmu::description::{Description, ParamEntry};
use axial_piston_fmu::models::registry_for;
use axial_piston_fmu::registry::Provenance;
use axial_piston_fmu::units;

use super::args::parse_opts;
use super::library::{load, machines_dir, resolve, scan, shown_path};
use super::set::entry_text;
use super::suggest::close_matches;
use super::values::{displacement_of, enum_items, module_vars, value_text};
use super::write::{check_identifier, description_json, registry_order};
use super::{failed, usage, UiError, R, TRANSFORM_HELP};

/// What the model says about one line of a description's errors.
#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    /// A parameter the modules need is missing: (name, what the model says it is).
    Missing(String, String),
    /// A parameter in the file no module uses.
    Unused(String),
    /// A parameter's value is wrong: (name, message).
    Value(String, String),
    /// A module slot has no choice: (slot, message with the allowed choices).
    SlotMissing(String, String),
    Other(String),
}

fn quoted_after<'a>(line: &'a str, prefix: &str) -> Option<(&'a str, &'a str)> {
    let i = line.find(prefix)? + prefix.len();
    let rest = &line[i..];
    let j = rest.find('\'')?;
    Some((&rest[..j], &rest[j + 1..]))
}

/// Classify one error line of `registry_for` (the messages of
/// `axial_piston_fmu::params::ParamReader` and the module-slot checks).
pub fn classify(line: &str) -> Problem {
    if let Some((name, rest)) = quoted_after(line, "field 'parameters.") {
        if let Some(what) = rest.strip_prefix(" is missing") {
            let what = what.trim();
            let what = what.strip_prefix('(').unwrap_or(what);
            let what = what.strip_suffix(')').unwrap_or(what);
            return Problem::Missing(name.into(), what.to_string());
        }
        if rest.starts_with(" is not a parameter") {
            return Problem::Unused(name.into());
        }
        return Problem::Value(name.into(), line.into());
    }
    if let Some((slot, rest)) = quoted_after(line, "field 'modules.") {
        if rest.starts_with(" is missing") {
            return Problem::SlotMissing(slot.into(), line.into());
        }
    }
    Problem::Other(line.into())
}

fn problems_of(desc: &Description, res_dir: &Path) -> Vec<Problem> {
    match registry_for(desc, Some(res_dir)) {
        Ok(_) => Vec::new(),
        Err(e) => e.lines().map(classify).collect(),
    }
}

/// (SI unit, description) from a missing-parameter message
/// "Description text, unit m".
pub(super) fn split_missing(what: &str) -> (Option<String>, String) {
    match what.rsplit_once(", unit ") {
        Some((d, u)) => (Some(u.trim().to_string()), d.trim().to_string()),
        None => (None, what.trim().to_string()),
    }
}

fn prefix_of(name: &str) -> &str {
    name.split('.').next().unwrap_or(name)
}

pub(super) fn cmd_transform(args: &[String]) -> R<()> {
    let o = parse_opts(
        args,
        &[
            "--machines",
            "--modules",
            "--out",
            "--id",
            "--title",
            "--series",
            "--size",
        ],
        &["--force"],
    )?;
    if o.help {
        say_raw!("{TRANSFORM_HELP}");
        return Ok(());
    }
    let machine = o.machine("transform")?;
    let Some(out) = o.single("--out")?.map(PathBuf::from) else {
        return usage("transform needs --out <FILE>, the description file to write");
    };
    let mut wanted: Vec<(String, String)> = Vec::new();
    for list in o.all("--modules") {
        for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            let Some((slot, choice)) = item.split_once('=') else {
                return usage(format!(
                    "malformed --modules item '{item}'; expected SLOT=CHOICE, e.g. --modules servo_spring=none"
                ));
            };
            let (slot, choice) = (slot.trim(), choice.trim());
            if slot.is_empty() || choice.is_empty() {
                return usage(format!(
                    "malformed --modules item '{item}'; expected SLOT=CHOICE"
                ));
            }
            if wanted.iter().any(|(s, _)| s == slot) {
                return usage(format!("module slot '{slot}' is given twice"));
            }
            wanted.push((slot.into(), choice.into()));
        }
    }
    if wanted.is_empty() {
        return usage("transform needs --modules SLOT=CHOICE[,SLOT=CHOICE]");
    }
    let dir = machines_dir(&o)?;
    let path = resolve(machine, &dir)?;
    let src = load(&path)?;
    let src_id = src.desc.model_identifier.clone();

    // Slots and choices from the source's Enumeration parameters.
    let slots = module_vars(&src.registry);
    let slot_names: Vec<String> = slots.iter().map(|(s, _)| s.to_string()).collect();
    let mut switched = Vec::new();
    for (slot, choice) in &wanted {
        let Some((_, v)) = slots.iter().find(|(s, _)| s == slot) else {
            let close = close_matches(slot, &slot_names);
            let hint = if close.is_empty() {
                String::new()
            } else {
                format!("did you mean {}? ", close.join(", "))
            };
            return failed(format!(
                "unknown module slot '{slot}'; {hint}slots: {}",
                slot_names.join(", ")
            ));
        };
        let items: Vec<String> = enum_items(&src.registry, v)
            .iter()
            .map(|(n, _)| n.clone())
            .collect();
        if !items.contains(choice) {
            return failed(format!(
                "'{choice}' is not a choice of module slot '{slot}'; allowed: {}",
                items.join(", ")
            ));
        }
        let before = value_text(&src.registry, v, None);
        if before == *choice {
            say!("note: {src_id} already uses {slot}={choice}");
        } else {
            switched.push(format!("{slot}: {before} -> {choice}"));
        }
    }

    // Output file and identifier.
    let out_abs = fs::canonicalize(&out).ok();
    if out_abs.is_some() && out_abs == fs::canonicalize(&src.path).ok() {
        return failed(format!(
            "--out {} is {src_id}'s own file; the library is never overwritten, choose another file",
            out.display()
        ));
    }
    if out.exists() && !o.flags.contains("--force") {
        return failed(format!(
            "{} exists; give --force to replace it, or choose another --out",
            out.display()
        ));
    }
    let id = match o.single("--id")? {
        Some(id) => {
            check_identifier(id, "--id")?;
            id.to_string()
        }
        None => {
            let stem = out
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            if check_identifier(&stem, "").is_ok() && stem != src_id {
                stem
            } else {
                format!("{src_id}_transformed")
            }
        }
    };
    if let Ok(lib) = scan(&dir) {
        for e in &lib {
            let same_file = out_abs.is_some() && fs::canonicalize(&e.path).ok() == out_abs;
            if let (Ok(d), false) = (&e.desc, same_file) {
                if d.model_identifier == id {
                    return failed(format!(
                        "model identifier '{id}' is already used by {}; choose another with --id",
                        shown_path(&e.path)
                    ));
                }
            }
        }
    }

    // The candidate: the source with the modules switched.
    let mut cand = src.desc.clone();
    for (slot, choice) in &wanted {
        cand.modules.insert(slot.clone(), choice.clone());
    }
    cand.model_identifier = id.clone();
    let mut dropped = Vec::new();
    let mut needed: Vec<(String, Option<String>, String)> = Vec::new();
    for p in problems_of(&cand, &src.res_dir) {
        match p {
            Problem::Unused(n) => {
                cand.parameters.remove(&n);
                dropped.push(n);
            }
            Problem::Missing(n, what) => {
                let (unit, d) = split_missing(&what);
                needed.push((n, unit, d));
            }
            Problem::SlotMissing(_, msg) => {
                return failed(format!(
                    "{msg}\n(the new modules need a choice for this slot: add it to --modules)"
                ))
            }
            // Value problems are checked again once the file is complete.
            Problem::Value(..) | Problem::Other(_) => {}
        }
    }

    // Fill in what the new modules need, from library machines that have it:
    // those using more of the switched choices first, then the one closest
    // in displacement, then the one sharing more values with the source.
    let lib = scan(&dir).unwrap_or_default();
    let src_canon = fs::canonicalize(&src.path).ok();
    let own_disp = displacement_of(&src.desc, Some(&src.registry));
    let mut donors: Vec<((usize, u64, usize), &Description)> = lib
        .iter()
        .filter(|e| fs::canonicalize(&e.path).ok() != src_canon)
        .filter_map(|e| e.desc.as_ref().ok())
        .map(|d| {
            let hits = wanted
                .iter()
                .filter(|(s, c)| d.modules.get(s) == Some(c))
                .count();
            let distance = match (own_disp, displacement_of(d, None)) {
                (Some(a), Some(b)) if a > 0.0 && b > 0.0 => ((a / b).ln().abs() * 1e6) as u64,
                _ => u64::MAX,
            };
            let shared = d
                .parameters
                .iter()
                .filter(|(k, e)| src.desc.parameters.get(*k) == Some(*e))
                .count();
            ((hits, distance, shared), d)
        })
        .collect();
    donors.sort_by(|a, b| {
        let ((ha, da, sa), (hb, db, sb)) = (a.0, b.0);
        hb.cmp(&ha)
            .then(da.cmp(&db))
            .then(sb.cmp(&sa))
            .then(a.1.model_identifier.cmp(&b.1.model_identifier))
    });
    let mut copied = Vec::new();
    let mut to_fill: Vec<(String, String)> = Vec::new();
    for (name, unit, what) in &needed {
        let donor = donors.iter().find_map(|(_, d)| {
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
                copied.push(format!(
                    "{name} = {} (from {})",
                    entry_text(&entry),
                    d.model_identifier
                ));
                cand.parameters.insert(name.clone(), entry);
            }
            None => {
                let shown = unit
                    .as_deref()
                    .and_then(units::lookup)
                    .map(|u| u.default_display.unwrap_or(u.name).to_string())
                    .or_else(|| unit.clone());
                cand.parameters.insert(
                    name.clone(),
                    ParamEntry {
                        value: serde_json::Value::Null,
                        unit: shown.clone(),
                        provenance: Provenance::Assumed,
                        note: Some(format!("FILL IN: {what}")),
                    },
                );
                to_fill.push((
                    name.clone(),
                    format!(
                        "{name}{}  - {what}",
                        shown.map_or(String::new(), |u| format!(" [{u}]"))
                    ),
                ));
            }
        }
    }

    cand.title = match o.single("--title")? {
        Some(t) => t.to_string(),
        None => {
            let base = if src.desc.title.is_empty() {
                src_id.clone()
            } else {
                src.desc.title.clone()
            };
            let switches: Vec<String> = wanted.iter().map(|(s, c)| format!("{s}={c}")).collect();
            format!("{base}, {}", switches.join(", "))
        }
    };
    cand.series = o.single("--series")?.map(str::to_string);
    cand.size = o.single("--size")?.map(str::to_string);
    cand.description = format!(
        "Transformed from {src_id} by fmu-export transform ({}). {}",
        if switched.is_empty() {
            "no module changed".to_string()
        } else {
            switched.join("; ")
        },
        if to_fill.is_empty() {
            "Replace the assumed values with the machine's data."
        } else {
            "Fill in the parameters with value null and replace the assumed values with the machine's data."
        }
    );

    // Check the result; its registry gives the parameter sheet's order.
    let filled: BTreeSet<&str> = to_fill.iter().map(|(n, _)| n.as_str()).collect();
    let (mut module_order, mut param_order) = registry_order(&src.registry);
    let mut remaining = Vec::new();
    match registry_for(&cand, Some(&src.res_dir)) {
        Ok(reg) => (module_order, param_order) = registry_order(&reg),
        Err(e) => {
            for p in e.lines().map(classify) {
                match p {
                    Problem::Value(n, _) if filled.contains(n.as_str()) => {}
                    Problem::Value(_, m) | Problem::Other(m) => remaining.push(m),
                    Problem::Missing(n, w) => remaining.push(format!("{n} is missing ({w})")),
                    Problem::Unused(n) => remaining.push(format!("{n} is not used")),
                    Problem::SlotMissing(_, m) => remaining.push(m),
                }
            }
            // Sections together: by name prefix, in the order they first appear.
            let mut base: Vec<String> = param_order.clone();
            base.extend(needed.iter().map(|(n, _, _)| n.clone()));
            let mut prefixes: Vec<&str> = Vec::new();
            for n in &base {
                if !prefixes.contains(&prefix_of(n)) {
                    prefixes.push(prefix_of(n));
                }
            }
            let mut sorted: Vec<String> = base.clone();
            sorted.sort_by_key(|n| {
                (
                    prefixes.iter().position(|p| *p == prefix_of(n)),
                    base.iter().position(|b| b == n),
                )
            });
            param_order = sorted;
        }
    }
    let text = description_json(&cand, &src.raw, &module_order, &param_order);
    if let Err(e) = Description::parse(&text) {
        return failed(format!(
            "internal error: the written description does not parse: {e}"
        ));
    }
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(parent)
            .map_err(|e| UiError::Failed(format!("cannot create {}: {e}", parent.display())))?;
    }
    fmu_export::write_atomically(&out, text.as_bytes()).map_err(UiError::Failed)?;

    say!("{src_id} -> {id}: wrote {}", shown_path(&out));
    for s in &switched {
        say!("  module {s}");
    }
    let kept = cand.parameters.len() - copied.len() - to_fill.len();
    say!("  kept {kept} parameter(s) of {src_id}");
    if !dropped.is_empty() {
        say!(
            "  dropped {} parameter(s) the new modules do not use: {}",
            dropped.len(),
            dropped.join(", ")
        );
    }
    if !copied.is_empty() {
        say!(
            "  copied {} parameter(s) from other library machines (provenance assumed):",
            copied.len()
        );
        for c in &copied {
            say!("    {c}");
        }
    }
    if !to_fill.is_empty() {
        say!(
            "  FILL IN {} parameter(s) no library machine has (written with value null; the file does not build until they are filled in):",
            to_fill.len()
        );
        for (_, f) in &to_fill {
            say!("    {f}");
        }
    }
    if !remaining.is_empty() {
        say!("  the model also reports:");
        for r in &remaining {
            say!("    {r}");
        }
    }
    // Resources are looked up beside the new file: copy those missing there.
    let res_dir = fmu_export::pack::resources_dir_of(&out);
    for r in &cand.resources {
        let (src_file, dst) = (src.res_dir.join(r), res_dir.join(r));
        if dst.is_file() || !src_file.is_file() {
            continue;
        }
        let copied = dst
            .parent()
            .map_or(Ok(()), fs::create_dir_all)
            .and_then(|_| fs::copy(&src_file, &dst));
        match copied {
            Ok(_) => say!(
                "  copied resource {} to {} (replace it with the new machine's own)",
                shown_path(&src_file),
                shown_path(&dst)
            ),
            Err(e) => say!(
                "  note: could not copy resource {} to {}: {e}; copy it before building",
                shown_path(&src_file),
                shown_path(&dst)
            ),
        }
    }
    if to_fill.is_empty() && remaining.is_empty() {
        say!(
            "next: fmu-export show {0}; fmu-export build-one {0} --out <DIR>",
            shown_path(&out)
        );
    } else {
        say!("next: edit {}, then fmu-export show it", shown_path(&out));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_lines_classified() {
        assert_eq!(
            classify("field 'parameters.a.b' is missing (Spring rate, unit N/m)"),
            Problem::Missing("a.b".into(), "Spring rate, unit N/m".into())
        );
        assert_eq!(
            split_missing("Spring rate, unit N/m"),
            (Some("N/m".into()), "Spring rate".into())
        );
        assert_eq!(
            classify("field 'parameters.x' is not a parameter of this model (modules: a=b)"),
            Problem::Unused("x".into())
        );
        assert!(matches!(
            classify("field 'parameters.x': value null is not a number"),
            Problem::Value(n, _) if n == "x"
        ));
        assert!(matches!(
            classify("field 'modules.s' is missing; allowed: a, b"),
            Problem::SlotMissing(s, _) if s == "s"
        ));
        assert!(matches!(
            classify("inconsistent machine"),
            Problem::Other(_)
        ));
    }
}
