//! `fmu-export transform`: a new description file from a library machine
//! with other module choices. The command checks its options and the
//! output file, asks [`plan::plan`] what the new description is (pure, no
//! files), then writes it, reports the plan and copies the resources.

mod plan;
#[cfg(test)]
mod tests;

use std::fs;
use std::path::{Path, PathBuf};

use axial_piston_fmu::description::Description;

use super::args::Opts;
use super::library::{load, machines_dir, resolve, scan, shown_path, LibEntry, Loaded};
use super::set::entry_text;
use super::values::module_vars;
use super::write::{check_identifier, description_json};
use super::{failed, usage, UiError, R};
use plan::{Naming, Plan};

/// The usage error without `--out`.
const NO_OUT: &str = "transform needs --out <FILE>, the description file to write";

pub(super) fn cmd_transform(o: &Opts) -> R<()> {
    let machine = o.machine("transform")?;
    let out = PathBuf::from(o.required("--out", NO_OUT)?);
    let wanted = module_args(o)?;
    let dir = machines_dir(o)?;
    let path = resolve(machine, &dir)?;
    let src = load(&path)?;
    let src_id = src.desc.model_identifier.clone();
    if module_vars(&src.registry).is_empty() {
        return failed(format!(
            "{src_id} has no module slots to switch: a {} is built from its parameters alone; change values with `fmu-export build-one {src_id} --set NAME=VALUE --out <DIR>`",
            src.desc.kind
        ));
    }
    let mut changes = Vec::new();
    for (slot, choice) in &wanted {
        let c = plan::change(&src.registry, slot, choice).map_err(UiError::Failed)?;
        if c.is_noop() {
            say!("note: {src_id} already uses {slot}={choice}");
        }
        changes.push(c);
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
    let id = new_identifier(o, &out, &src_id)?;
    let lib = scan(&dir).unwrap_or_default();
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

    // Read now, report after the plan's own error (the order of the checks).
    let (title, series, size) = (
        o.single("--title"),
        o.single("--series"),
        o.single("--size"),
    );
    let owned = |r: &R<Option<&str>>| r.as_ref().ok().copied().flatten().map(str::to_string);
    let naming = Naming {
        id: id.clone(),
        title: owned(&title),
        series: owned(&series),
        size: owned(&size),
    };
    let donors = donors(&lib, &src.path);
    let p = plan::plan(
        &src.desc,
        &src.registry,
        Some(&src.res_dir),
        &donors,
        &changes,
        &naming,
    )
    .map_err(UiError::Failed)?;
    title?;
    series?;
    size?;

    write(&p, &src, &out)?;
    report(&p, &src_id, &id, &out);
    copy_resources(&p.desc, &src.res_dir, &out);
    if p.missing.is_empty() && p.remaining.is_empty() {
        say!(
            "next: fmu-export show {0}; fmu-export build-one {0} --out <DIR>",
            shown_path(&out)
        );
    } else {
        say!("next: edit {}, then fmu-export show it", shown_path(&out));
    }
    Ok(())
}

/// The `--modules SLOT=CHOICE[,SLOT=CHOICE]` options, each slot once.
fn module_args(o: &Opts) -> R<Vec<(String, String)>> {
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
    Ok(wanted)
}

/// `--id`, else the output file's name if it is a model identifier other
/// than the source's, else `<source>_transformed`.
fn new_identifier(o: &Opts, out: &Path, src_id: &str) -> R<String> {
    Ok(match o.single("--id")? {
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
    })
}

/// The library machines that can give parameter values: every readable
/// description but the source's own file.
fn donors<'a>(lib: &'a [LibEntry], src_path: &Path) -> Vec<&'a Description> {
    let src_canon = fs::canonicalize(src_path).ok();
    lib.iter()
        .filter(|e| fs::canonicalize(&e.path).ok() != src_canon)
        .filter_map(|e| e.desc.as_ref().ok())
        .collect()
}

/// Write the plan's description to `out` (atomically, its folder created),
/// keeping the fields of the source file this tool does not know.
fn write(p: &Plan, src: &Loaded, out: &Path) -> R<()> {
    let text = description_json(&p.desc, &src.raw, &p.module_order, &p.param_order);
    if let Err(e) = Description::parse(&text) {
        return failed(format!(
            "internal error: the written description does not parse: {e}"
        ));
    }
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(parent)
            .map_err(|e| UiError::Failed(format!("cannot create {}: {e}", parent.display())))?;
    }
    fmu_export::write_atomically(out, text.as_bytes()).map_err(UiError::Failed)
}

/// What was written: modules switched, parameters kept, dropped, copied and
/// to fill in, and what the model still reports.
fn report(p: &Plan, src_id: &str, id: &str, out: &Path) {
    say!("{src_id} -> {id}: wrote {}", shown_path(out));
    for c in &p.switched {
        say!("  module {}: {} -> {}", c.slot, c.from, c.to);
    }
    say!("  kept {} parameter(s) of {src_id}", p.kept.len());
    if !p.dropped.is_empty() {
        say!(
            "  dropped {} parameter(s) the new modules do not use: {}",
            p.dropped.len(),
            p.dropped.join(", ")
        );
    }
    let copied: Vec<String> = p
        .copied
        .iter()
        .map(|c| format!("{} = {} (from {})", c.name, entry_text(&c.entry), c.from))
        .collect();
    say_list(
        &format!(
            "  copied {} parameter(s) from other library machines (provenance assumed):",
            copied.len()
        ),
        &copied,
    );
    let missing: Vec<String> = p
        .missing
        .iter()
        .map(|m| {
            let unit = m.unit.as_ref().map_or(String::new(), |u| format!(" [{u}]"));
            format!("{}{unit}  - {}", m.name, m.description)
        })
        .collect();
    say_list(
        &format!(
            "  FILL IN {} parameter(s) no library machine has (written with value null; the file does not build until they are filled in):",
            missing.len()
        ),
        &missing,
    );
    say_list("  the model also reports:", &p.remaining);
}

/// `heading`, then the items one a line, indented; nothing without items.
fn say_list(heading: &str, items: &[String]) {
    if items.is_empty() {
        return;
    }
    say!("{heading}");
    for i in items {
        say!("    {i}");
    }
}

/// Resources are looked up beside the new file: copy those missing there
/// from the source's resource folder.
fn copy_resources(desc: &Description, src_res: &Path, out: &Path) {
    let res_dir = fmu_export::pack::resources_dir_of(out);
    for r in &desc.resources {
        let (src_file, dst) = (src_res.join(r), res_dir.join(r));
        if dst.is_file() || !src_file.is_file() {
            continue;
        }
        let copied = dst
            .parent()
            .map_or(Ok(()), fs::create_dir_all)
            .and_then(|_| fs::copy(&src_file, &dst));
        let (from, to) = (shown_path(&src_file), shown_path(&dst));
        match copied {
            Ok(_) => {
                say!("  copied resource {from} to {to} (replace it with the new machine's own)")
            }
            Err(e) => {
                say!("  note: could not copy resource {from} to {to}: {e}; copy it before building")
            }
        }
    }
}
