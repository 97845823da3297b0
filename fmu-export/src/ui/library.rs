//! The machine library: the workspace, the library folder, its description
//! files, and a machine argument resolved and loaded with its registry.

use std::fs;
use std::path::{Path, PathBuf};

use axial_piston_fmu::description::Description;
use axial_piston_fmu::models::registry_for;
use axial_piston_fmu::registry::Registry;

use super::args::Opts;
use super::{failed, R};
use axial_piston_fmu::suggest::close_matches;

/// The workspace: the first folder above the current one with a
/// `Cargo.toml` and a `machines/` folder, else the one this binary was
/// built from.
pub fn workspace_root() -> PathBuf {
    if let Ok(cwd) = std::env::current_dir() {
        for d in cwd.ancestors() {
            if d.join("Cargo.toml").is_file() && d.join("machines").is_dir() {
                return d.to_path_buf();
            }
        }
    }
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap_or_else(|| Path::new("."))
        .to_path_buf()
}

pub(super) fn machines_dir(o: &Opts) -> R<PathBuf> {
    match o.single("--machines")? {
        Some(d) => Ok(PathBuf::from(d)),
        None => Ok(workspace_root().join("machines")),
    }
}

/// A path for people: relative to the current folder when inside it.
pub(super) fn shown_path(p: &Path) -> String {
    if let Ok(cwd) = std::env::current_dir() {
        if let Ok(rel) = p.strip_prefix(&cwd) {
            return rel.display().to_string();
        }
    }
    p.display().to_string()
}

/// One description file of the library.
pub(super) struct LibEntry {
    pub(super) path: PathBuf,
    pub(super) desc: Result<Description, String>,
}

fn read_description(path: &Path) -> Result<Description, String> {
    let text = fs::read_to_string(path).map_err(|e| format!("cannot read: {e}"))?;
    Description::parse(&text)
}

/// Every `*.json` in the library folder, by file name.
pub(super) fn scan(dir: &Path) -> R<Vec<LibEntry>> {
    let rd = match fs::read_dir(dir) {
        Ok(rd) => rd,
        Err(e) => {
            return failed(format!(
                "cannot read the machine library folder '{}': {e} (give it with --machines <DIR>)",
                dir.display()
            ))
        }
    };
    let mut paths: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "json"))
        .collect();
    paths.sort();
    Ok(paths
        .into_iter()
        .map(|path| LibEntry {
            desc: read_description(&path),
            path,
        })
        .collect())
}

fn looks_like_path(arg: &str) -> bool {
    arg.ends_with(".json") || arg.contains('/') || arg.contains(std::path::MAIN_SEPARATOR)
}

/// The description file a machine argument names: a path, or a model
/// identifier of the library (exact, then ignoring case, then the file name).
pub(super) fn resolve(arg: &str, dir: &Path) -> R<PathBuf> {
    if looks_like_path(arg) {
        let p = PathBuf::from(arg);
        if p.is_file() {
            return Ok(p);
        }
        return failed(format!("description file '{arg}' does not exist"));
    }
    let lib = scan(dir)?;
    let ids: Vec<(String, &LibEntry)> = lib
        .iter()
        .filter_map(|e| {
            e.desc
                .as_ref()
                .ok()
                .map(|d| (d.model_identifier.clone(), e))
        })
        .collect();
    if let Some((_, e)) = ids.iter().find(|(id, _)| id == arg) {
        return Ok(e.path.clone());
    }
    let lower = arg.to_lowercase();
    let by_case: Vec<&(String, &LibEntry)> = ids
        .iter()
        .filter(|(id, _)| id.to_lowercase() == lower)
        .collect();
    if let [(_, e)] = by_case.as_slice() {
        return Ok(e.path.clone());
    }
    if let Some(e) = lib.iter().find(|e| {
        e.path
            .file_stem()
            .is_some_and(|s| s.to_string_lossy().to_lowercase() == lower)
    }) {
        if e.desc.is_ok() {
            return Ok(e.path.clone());
        }
    }
    let names: Vec<String> = ids.iter().map(|(id, _)| id.clone()).collect();
    let close = close_matches(arg, &names);
    let hint = if close.is_empty() {
        if names.is_empty() {
            " (the folder has no description files)".to_string()
        } else {
            format!("; the library has: {}", names.join(", "))
        }
    } else {
        format!("; did you mean {}?", close.join(", "))
    };
    failed(format!(
        "unknown machine '{arg}' in {}{hint} (`fmu-export list` shows them all)",
        shown_path(dir)
    ))
}

/// A description with its registry.
pub(super) struct Loaded {
    pub(super) path: PathBuf,
    /// The file as JSON (fields this tool does not know are kept from it).
    pub(super) raw: serde_json::Value,
    pub(super) desc: Description,
    pub(super) res_dir: PathBuf,
    pub(super) registry: Registry,
}

pub(super) fn indent(text: &str) -> String {
    text.lines()
        .map(|l| format!("  {l}"))
        .collect::<Vec<_>>()
        .join("\n")
}

pub(super) fn load(path: &Path) -> R<Loaded> {
    load_patched(path, None)
}

/// [`load`], with the registry of the description after `patch` (the
/// `--set` values of `build-one`) when one is given: a file that builds
/// only with them (a `transform` output whose geometry does not close, a
/// value it left null) is repaired from the command line instead of being
/// refused before the values are applied. `desc` and `raw` stay the file's
/// own, so the changes are shown against it.
pub(super) fn load_patched(path: &Path, patch: Option<&dyn Fn(&mut Description)>) -> R<Loaded> {
    let desc = match read_description(path) {
        Ok(d) => d,
        Err(e) => return failed(format!("{}: {e}", shown_path(path))),
    };
    let res_dir = fmu_export::pack::resources_dir_of(path);
    let checked = match patch {
        Some(f) => {
            let mut patched = desc.clone();
            f(&mut patched);
            registry_for(&patched, Some(&res_dir))
        }
        None => registry_for(&desc, Some(&res_dir)),
    };
    match checked {
        Ok(registry) => Ok(Loaded {
            path: path.to_path_buf(),
            raw: fs::read_to_string(path)
                .ok()
                .and_then(|t| serde_json::from_str(&t).ok())
                .unwrap_or(serde_json::Value::Null),
            desc,
            res_dir,
            registry,
        }),
        Err(e) => failed(format!(
            "{} does not build{}:\n{}",
            shown_path(path),
            if patch.is_some() {
                " with the --set values"
            } else {
                ""
            },
            indent(&e.to_string())
        )),
    }
}
