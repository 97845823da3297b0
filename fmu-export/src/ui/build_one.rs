//! `fmu-export build-one`: an FMU of a library machine with changed
//! parameters, packed from a temporary copy (the library is never written).

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

use axial_piston_fmu::description::Description;

use super::args::Opts;
use super::library::{
    indent, load, load_patched, machines_dir, resolve, shown_path, workspace_root, Loaded,
};
use super::set::{entry_for_set, entry_text, module_word, parse_set, unchecked_entry, SetArg};
use super::write::{check_identifier, description_json, registry_order, TempDir};
use super::{failed, usage, UiError, DEFAULT_LIB, R, SET_NOTE};

/// The usage error without `--out`.
const NO_OUT: &str = "build-one needs --out <DIR>, the folder to write the FMU to";

pub(super) fn cmd_build_one(o: &Opts) -> R<()> {
    let machine = o.machine("build-one")?;
    let out = PathBuf::from(o.required("--out", NO_OUT)?);
    let explicit_id = o.single("--id")?;
    if let Some(id) = explicit_id {
        check_identifier(id, "--id")?;
    }
    let sets = set_args(o, machine)?;
    let dir = machines_dir(o)?;
    let path = resolve(machine, &dir)?;
    // The --set values are applied before the file is checked: a file that
    // does not build as it is may build with them.
    let m = match load(&path) {
        Ok(m) => m,
        Err(_) if !sets.is_empty() => {
            let patch = |d: &mut Description| {
                for s in &sets {
                    let e = unchecked_entry(d, s);
                    d.parameters.insert(s.name.clone(), e);
                }
            };
            load_patched(&path, Some(&patch))?
        }
        Err(e) => return Err(e),
    };
    let lib = match o.single("--lib")? {
        Some(l) => PathBuf::from(l),
        None => workspace_root().join(DEFAULT_LIB),
    };
    if !lib.is_file() {
        return failed(format!(
            "shared library {} not found; build it with cargo build --release -p fmu-core (or give --lib <LIB.so>)",
            lib.display()
        ));
    }

    let extra = fmu_export::binaries::parse_binary_args(&o.all("--binary")).or_else(failed)?;

    let src_id = m.desc.model_identifier.clone();
    let id = explicit_id.map_or_else(|| format!("{src_id}_custom"), str::to_string);
    let (desc, changes) = custom_description(&m, &sets, &id)?;
    let dest = pack_copy(&m, &desc, (&lib, &extra), &out)?;

    say!("{src_id} -> {id}");
    if changes.is_empty() {
        say!("  no parameter changed (give --set NAME=VALUE[UNIT])");
    }
    for c in &changes {
        say!("  {c}   (provenance assumed: {SET_NOTE})");
    }
    say!("packed {}", shown_path(&dest));
    say!("the library file {} is unchanged", shown_path(&m.path));
    Ok(())
}

/// The `--set` options, each parameter once; a module choice given by its
/// item name (`module.pulsation=off`) gets the module-choice message.
fn set_args(o: &Opts, machine: &str) -> R<Vec<SetArg>> {
    let mut sets = Vec::new();
    for s in o.all("--set") {
        if let Some(msg) = module_word(s, machine) {
            return failed(msg);
        }
        sets.push(parse_set(s).map_err(UiError::Usage)?);
    }
    let mut seen = BTreeSet::new();
    for s in &sets {
        if !seen.insert(s.name.as_str()) {
            return usage(format!("parameter '{}' is set twice", s.name));
        }
    }
    Ok(sets)
}

/// The machine's description with the `--set` values, identifier `id`, and
/// a title and description that say what changed; with the changes as
/// "name: before -> after" lines. Every wrong `--set` is reported at once.
fn custom_description(m: &Loaded, sets: &[SetArg], id: &str) -> R<(Description, Vec<String>)> {
    let src_id = &m.desc.model_identifier;
    let mut desc = m.desc.clone();
    let mut changes = Vec::new();
    let mut problems = Vec::new();
    for s in sets {
        match entry_for_set(m, s) {
            Ok((entry, _)) => {
                let before = desc
                    .parameters
                    .get(&s.name)
                    .map_or_else(|| "model default".to_string(), entry_text);
                changes.push(format!("{}: {before} -> {}", s.name, entry_text(&entry)));
                desc.parameters.insert(s.name.clone(), entry);
            }
            Err(e) => problems.push(e),
        }
    }
    if !problems.is_empty() {
        return failed(problems.join("\nerror: "));
    }
    desc.model_identifier = id.to_string();
    let base_title = if m.desc.title.is_empty() {
        src_id.clone()
    } else {
        m.desc.title.clone()
    };
    desc.title = format!("{base_title} (custom)");
    let note = if changes.is_empty() {
        format!("Custom build of {src_id} without changes (fmu-export build-one).")
    } else {
        format!(
            "Custom build of {src_id} (fmu-export build-one): {}.",
            changes.join("; ")
        )
    };
    desc.description = if m.desc.description.is_empty() {
        note
    } else {
        format!("{} {note}", m.desc.description)
    };
    Ok((desc, changes))
}

/// Pack `desc` into `out` from the "current model" sheet: a copy of the
/// description with its resources in a temporary folder. Returns the FMU.
/// `libs`: the linux64 library and the prebuilt binaries of other platforms.
fn pack_copy(
    m: &Loaded,
    desc: &Description,
    libs: (&Path, &[fmu_export::binaries::PlatformBinary]),
    out: &Path,
) -> R<PathBuf> {
    let (lib, extra) = libs;
    let src_id = &m.desc.model_identifier;
    let (mo, po) = registry_order(&m.registry);
    let text = description_json(desc, &m.raw, &mo, &po);
    let tmp = TempDir::new("build-one").map_err(UiError::Failed)?;
    let tmp_desc = tmp.0.join(format!("{}.json", desc.model_identifier));
    let tmp_res = tmp.0.join("resources");
    for r in &desc.resources {
        let src = m.res_dir.join(r);
        let dst = tmp_res.join(r);
        if let Some(parent) = dst.parent() {
            fs::create_dir_all(parent).map_err(|e| UiError::Failed(e.to_string()))?;
        }
        if let Err(e) = fs::copy(&src, &dst) {
            return failed(format!(
                "{}: resource '{}': {e}",
                shown_path(&m.path),
                src.display()
            ));
        }
    }
    fs::write(&tmp_desc, &text)
        .map_err(|e| UiError::Failed(format!("cannot write {}: {e}", tmp_desc.display())))?;
    let tmp_prefix = format!("{}: ", tmp_desc.display());
    let prepared = fmu_export::prepare(&tmp_desc).and_then(|mut p| {
        p.add_datasheet(None)?;
        Ok(p)
    });
    let prepared = prepared.map_err(|e| {
        UiError::Failed(format!(
            "{src_id} with the changes does not build:\n{}",
            indent(&e.replace(&tmp_prefix, ""))
        ))
    })?;
    for w in &prepared.warnings {
        eprintln!(
            "warning: {}: {}",
            desc.model_identifier,
            w.replace(&tmp_prefix, "")
        );
    }
    let lib_bytes = fmu_export::read_library(lib).map_err(UiError::Failed)?;
    fmu_export::write_fmu_with(&prepared, &lib_bytes, extra, out).map_err(UiError::Failed)
}
