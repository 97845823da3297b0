//! A unit description file with its parts' description files inlined: what
//! the packer ships as the unit FMU's `resources/model.json` (the FMU must
//! carry its parts), and what tests build a unit from.

use std::fs;
use std::path::{Path, PathBuf};

use crate::description::Description;

/// The `*.json` files directly in `dir`, sorted; none if it cannot be read.
fn json_files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut out: Vec<PathBuf> = match fs::read_dir(dir) {
        Ok(rd) => rd
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "json"))
            .collect(),
        Err(_) => Vec::new(),
    };
    out.sort();
    Ok(out)
}

/// The description file in `dirs` whose model identifier is `id`.
fn find_description(dirs: &[PathBuf], id: &str) -> Result<PathBuf, String> {
    for dir in dirs {
        for p in json_files(dir)? {
            let Ok(text) = fs::read_to_string(&p) else {
                continue;
            };
            if Description::parse(&text).is_ok_and(|d| d.model_identifier == id) {
                return Ok(p);
            }
        }
    }
    Err(format!(
        "no description file with model_identifier '{id}' in {}",
        dirs.iter()
            .map(|d| d.display().to_string())
            .collect::<Vec<_>>()
            .join(" or ")
    ))
}

/// A unit description with each part's description file inlined (the FMU
/// must carry them).
pub struct Inlined {
    pub bytes: Vec<u8>,
    /// The parts' resources: (name inside `resources/`, source path).
    pub resources: Vec<(String, PathBuf)>,
    /// The resources folder of the machine part (its pulsation tables).
    pub machine_resources: Option<PathBuf>,
}

pub fn inline_parts(desc_path: &Path, bytes: Vec<u8>) -> Result<Inlined, String> {
    let mut v: serde_json::Value = serde_json::from_slice(&bytes).map_err(|e| e.to_string())?;
    let here = desc_path
        .parent()
        .unwrap_or_else(|| Path::new(""))
        .to_path_buf();
    let dirs = [here.clone(), here.parent().unwrap_or(&here).to_path_buf()];
    let mut resources = Vec::new();
    let mut machine_resources = None;
    let parts = v
        .get_mut("parts")
        .and_then(|p| p.as_object_mut())
        .ok_or("field 'parts': a unit lists its parts")?;
    for (name, part) in parts.iter_mut() {
        let Some(model) = part.get("model").and_then(|m| m.as_str()).map(String::from) else {
            continue;
        };
        let src = find_description(&dirs, &model)
            .map_err(|e| format!("field 'parts.{name}.model': {e}"))?;
        let text = fs::read_to_string(&src).map_err(|e| format!("{}: {e}", src.display()))?;
        let pd = Description::parse(&text).map_err(|e| format!("{}: {e}", src.display()))?;
        let pv: serde_json::Value = serde_json::from_str(&text).map_err(|e| e.to_string())?;
        if let Some(o) = part.as_object_mut() {
            o.insert("description".into(), pv);
        }
        let res = src
            .parent()
            .unwrap_or_else(|| Path::new(""))
            .join("resources");
        if pd.kind == "machine" {
            machine_resources = Some(res.clone());
        }
        for r in &pd.resources {
            resources.push((r.clone(), res.join(r)));
        }
    }
    Ok(Inlined {
        bytes: serde_json::to_vec_pretty(&v).map_err(|e| e.to_string())?,
        resources,
        machine_resources,
    })
}
