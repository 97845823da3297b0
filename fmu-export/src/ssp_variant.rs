//! Study variants of an FMU: the same library and description with the
//! module choices a study makes written into the description itself, under
//! a model identifier of their own (`PVplus_360_valve_mean`).
//!
//! Why: SSP 1.0 binds an Enumeration parameter as `ssv:Enumeration`, and
//! the C++ SSP masters tried (libcosim, Ecos) refuse that element or ignore
//! FMI Enumeration variables altogether (docs/studies.md). A study whose
//! machine needs `module.control_mode = valve` then ran only in fmpy. With
//! the choice as the FMU's own start value, the SSP binds no Enumeration
//! and any master runs it unmodified. The variant is the same model: the
//! module choices of a machine FMU are parameters whose start values come
//! from the description's `modules`, so an instance of the variant is an
//! instance of the library FMU with those parameters set.

use std::fs;
use std::io::{Cursor, Read};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use zip::ZipArchive;

use crate::binaries::{Platform, PlatformBinary};
use crate::pack::{fmu_bytes_with, prepare, Prepared};

/// A study variant: its model identifier, prepared contents and FMU bytes.
pub struct Variant {
    pub id: String,
    pub prepared: Prepared,
    pub bytes: Vec<u8>,
}

/// The identifier of the variant of `base_id` with module items `items`
/// (in slot order).
pub fn variant_id(base_id: &str, items: &[&str]) -> String {
    format!("{base_id}_{}", items.join("_"))
}

fn read_entry(z: &mut ZipArchive<Cursor<&[u8]>>, name: &str) -> Result<Vec<u8>, String> {
    let mut f = z.by_name(name).map_err(|e| format!("{name}: {e}"))?;
    let mut v = Vec::new();
    f.read_to_end(&mut v).map_err(|e| format!("{name}: {e}"))?;
    Ok(v)
}

/// A scratch folder of this process, removed when dropped.
struct Scratch(PathBuf);

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn scratch(id: &str) -> Result<Scratch, String> {
    static N: AtomicUsize = AtomicUsize::new(0);
    let d = std::env::temp_dir().join(format!(
        "fmu-export-variant-{}-{}-{id}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    fs::create_dir_all(d.join("resources"))
        .map_err(|e| format!("{}: cannot create: {e}", d.display()))?;
    Ok(Scratch(d))
}

/// The variant of the FMU `base` (bytes of `<base_id>.fmu`) with the
/// module choices `choices` (slot, item name): its description is the one
/// the FMU carries (`resources/model.json`) with those choices, its
/// resources and binaries are the FMU's.
pub fn build_variant(
    base: &[u8],
    base_id: &str,
    choices: &[(String, String)],
) -> Result<Variant, String> {
    let mut z = ZipArchive::new(Cursor::new(base)).map_err(|e| format!("{base_id}.fmu: {e}"))?;
    let json = read_entry(&mut z, "resources/model.json")?;
    let mut desc: serde_json::Value = serde_json::from_slice(&json)
        .map_err(|e| format!("{base_id}.fmu resources/model.json: {e}"))?;
    let items: Vec<&str> = choices.iter().map(|(_, i)| i.as_str()).collect();
    let id = variant_id(base_id, &items);
    let modules = desc
        .get_mut("modules")
        .and_then(|m| m.as_object_mut())
        .ok_or_else(|| format!("{base_id}.fmu: its description has no modules"))?;
    for (slot, item) in choices {
        modules.insert(slot.clone(), serde_json::Value::String(item.clone()));
    }
    desc["model_identifier"] = serde_json::Value::String(id.clone());
    let dir = scratch(&id)?;
    let path = dir.0.join(format!("{id}.json"));
    let text = serde_json::to_vec_pretty(&desc).map_err(|e| e.to_string())?;
    fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    let names: Vec<String> = (0..z.len())
        .filter_map(|i| {
            z.by_index(i)
                .ok()
                .and_then(|f| f.name().ok().map(|n| n.to_string()))
        })
        .collect();
    let mut lib = None;
    let mut extra = Vec::new();
    for name in names {
        if let Some(r) = name
            .strip_prefix("resources/")
            .filter(|r| *r != "model.json" && !r.ends_with('/'))
        {
            let dest = dir.0.join("resources").join(r);
            if let Some(parent) = dest.parent() {
                fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
            }
            fs::write(&dest, read_entry(&mut z, &name)?)
                .map_err(|e| format!("{}: {e}", dest.display()))?;
        } else if name == format!("binaries/linux64/{base_id}.so") {
            lib = Some(read_entry(&mut z, &name)?);
        } else if let Some(platform) = Platform::ALL
            .into_iter()
            .find(|p| name == format!("binaries/{}/{base_id}.{}", p.name(), p.ext()))
        {
            extra.push(PlatformBinary {
                platform,
                bytes: read_entry(&mut z, &name)?,
            });
        }
    }
    let lib = lib.ok_or_else(|| format!("{base_id}.fmu has no binaries/linux64/{base_id}.so"))?;
    let prepared = prepare(&path).map_err(|e| format!("variant {id} of {base_id}.fmu: {e}"))?;
    let bytes = fmu_bytes_with(&prepared, &lib, &extra)?;
    Ok(Variant {
        id,
        prepared,
        bytes,
    })
}
