//! Writing description files in the library's layout, model identifiers,
//! and the temporary folder `build-one` packs from.

use std::fs;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use axial_piston_fmu::description::Description;
use axial_piston_fmu::registry::Registry;

use super::values::module_vars;
use super::{usage, R};

fn js(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| "\"\"".into())
}

/// Where an object sits in a description file (for the key order).
#[derive(Clone, Copy, PartialEq)]
enum At {
    Top,
    Modules,
    Parameters,
    Entry,
    Other,
}

const TOP_ORDER: &[&str] = &[
    "kind",
    "model_identifier",
    "title",
    "description",
    "series",
    "size",
    "generic",
    "modules",
    "parameters",
    "resources",
    "default_experiment",
];
const ENTRY_ORDER: &[&str] = &["value", "unit", "provenance", "note"];

fn write_json(
    out: &mut String,
    v: &serde_json::Value,
    level: usize,
    at: At,
    modules: &[String],
    params: &[String],
) {
    use serde_json::Value;
    let pad = "  ".repeat(level + 1);
    match v {
        Value::Object(map) if !map.is_empty() => {
            let preferred: Vec<&str> = match at {
                At::Top => TOP_ORDER.to_vec(),
                At::Modules => modules.iter().map(String::as_str).collect(),
                At::Parameters => params.iter().map(String::as_str).collect(),
                At::Entry => ENTRY_ORDER.to_vec(),
                At::Other => Vec::new(),
            };
            let mut keys: Vec<&String> = Vec::new();
            for k in preferred {
                if let Some((key, _)) = map.get_key_value(k) {
                    if !keys.contains(&key) {
                        keys.push(key);
                    }
                }
            }
            let rest: Vec<&String> = map.keys().filter(|k| !keys.contains(k)).collect();
            keys.extend(rest);
            out.push_str("{\n");
            for (i, k) in keys.iter().enumerate() {
                let child = match (at, k.as_str()) {
                    (At::Top, "modules") => At::Modules,
                    (At::Top, "parameters") => At::Parameters,
                    (At::Parameters, _) => At::Entry,
                    _ => At::Other,
                };
                out.push_str(&pad);
                out.push_str(&js(k));
                out.push_str(": ");
                write_json(out, &map[k.as_str()], level + 1, child, modules, params);
                out.push_str(if i + 1 < keys.len() { ",\n" } else { "\n" });
            }
            out.push_str(&"  ".repeat(level));
            out.push('}');
        }
        Value::Array(items) if !items.is_empty() => {
            out.push_str("[\n");
            for (i, x) in items.iter().enumerate() {
                out.push_str(&pad);
                write_json(out, x, level + 1, At::Other, modules, params);
                out.push_str(if i + 1 < items.len() { ",\n" } else { "\n" });
            }
            out.push_str(&"  ".repeat(level));
            out.push(']');
        }
        other => out.push_str(&serde_json::to_string(other).unwrap_or_else(|_| "null".into())),
    }
}

/// A description as JSON text in the library's layout, starting from the
/// file it came from (`raw`), so fields this tool does not know survive:
/// the fields of `desc` replace those of `raw`. Modules are written in
/// `module_order`, parameters in `param_order` (the parameter sheet's
/// order), anything else after them.
pub fn description_json(
    desc: &Description,
    raw: &serde_json::Value,
    module_order: &[String],
    param_order: &[String],
) -> String {
    use serde_json::{Map, Value};
    let mut top: Map<String, Value> = raw.as_object().cloned().unwrap_or_default();
    let s = |x: &str| Value::String(x.to_string());
    top.insert("kind".into(), s(&desc.kind));
    top.insert("model_identifier".into(), s(&desc.model_identifier));
    top.insert("title".into(), s(&desc.title));
    top.insert("description".into(), s(&desc.description));
    for (k, v) in [("series", &desc.series), ("size", &desc.size)] {
        match v {
            Some(x) => top.insert(k.into(), s(x)),
            None => top.remove(k),
        };
    }
    top.insert(
        "modules".into(),
        Value::Object(
            desc.modules
                .iter()
                .map(|(k, v)| (k.clone(), s(v)))
                .collect(),
        ),
    );
    let raw_params = raw.get("parameters").and_then(Value::as_object);
    let mut params = Map::new();
    for (k, e) in &desc.parameters {
        // Keep what the file's entry has beyond the four known fields.
        let mut m: Map<String, Value> = raw_params
            .and_then(|p| p.get(k))
            .and_then(Value::as_object)
            .cloned()
            .unwrap_or_default();
        m.insert("value".into(), e.value.clone());
        match &e.unit {
            Some(u) => m.insert("unit".into(), s(u)),
            None => m.remove("unit"),
        };
        m.insert("provenance".into(), s(e.provenance.as_str()));
        match &e.note {
            Some(n) => m.insert("note".into(), s(n)),
            None => m.remove("note"),
        };
        params.insert(k.clone(), Value::Object(m));
    }
    top.insert("parameters".into(), Value::Object(params));
    top.insert(
        "resources".into(),
        Value::Array(desc.resources.iter().map(|r| s(r)).collect()),
    );
    if desc.default_experiment.is_none() {
        top.remove("default_experiment");
    }
    let mut out = String::new();
    write_json(
        &mut out,
        &Value::Object(top),
        0,
        At::Top,
        module_order,
        param_order,
    );
    out.push('\n');
    out
}

pub(super) fn registry_order(reg: &Registry) -> (Vec<String>, Vec<String>) {
    let modules = module_vars(reg)
        .iter()
        .map(|(s, _)| s.to_string())
        .collect();
    let params = reg.variables.iter().map(|v| v.name.clone()).collect();
    (modules, params)
}

pub(super) fn check_identifier(id: &str, option: &str) -> R<()> {
    let ok = !id.is_empty()
        && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !id.starts_with(|c: char| c.is_ascii_digit());
    if ok {
        Ok(())
    } else {
        usage(format!(
            "{option} '{id}' is not a model identifier; use letters, digits and '_', not starting with a digit"
        ))
    }
}

/// A temporary folder, removed when dropped.
pub(super) struct TempDir(pub(super) PathBuf);

impl TempDir {
    pub(super) fn new(tag: &str) -> Result<TempDir, String> {
        static N: AtomicUsize = AtomicUsize::new(0);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let p = std::env::temp_dir().join(format!(
            "fmu-export-{tag}-{}-{nanos}-{}",
            std::process::id(),
            N.fetch_add(1, Ordering::Relaxed)
        ));
        fs::create_dir_all(&p)
            .map_err(|e| format!("cannot create temporary folder {}: {e}", p.display()))?;
        Ok(TempDir(p))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::library::workspace_root;
    use crate::ui::SET_NOTE;
    use axial_piston_fmu::description::ParamEntry;
    use axial_piston_fmu::registry::Provenance;

    #[test]
    fn written_description_parses_and_keeps_everything() {
        let text = fs::read_to_string(workspace_root().join("machines/pvplus_360.json")).unwrap();
        let d = Description::parse(&text).unwrap();
        let raw: serde_json::Value = serde_json::from_str(&text).unwrap();
        let back = Description::parse(&description_json(&d, &raw, &[], &[])).unwrap();
        assert_eq!(back.parameters, d.parameters);
        assert_eq!(back.modules, d.modules);
        assert_eq!(back.resources, d.resources);
        assert_eq!(back.default_experiment, d.default_experiment);
        assert_eq!(back.title, d.title);
    }

    #[test]
    fn fields_this_tool_does_not_know_survive() {
        let raw: serde_json::Value = serde_json::from_str(
            r#"{"kind":"test_lag","model_identifier":"A","future_field":{"x":[1,2]},
                "parameters":{"tau":{"value":0.1,"unit":"s","provenance":"assumed","source_page":12}}}"#,
        )
        .unwrap();
        let mut d = Description::parse(r#"{"kind":"test_lag","model_identifier":"B"}"#).unwrap();
        d.parameters.insert(
            "tau".to_string(),
            ParamEntry {
                value: serde_json::Value::from(0.2),
                unit: Some("s".into()),
                provenance: Provenance::Assumed,
                note: Some(SET_NOTE.into()),
            },
        );
        let text = description_json(&d, &raw, &[], &[]);
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["model_identifier"], "B");
        assert_eq!(v["future_field"]["x"][1], 2);
        assert_eq!(v["parameters"]["tau"]["source_page"], 12);
        assert_eq!(v["parameters"]["tau"]["value"], 0.2);
        assert_eq!(v["parameters"]["tau"]["note"], SET_NOTE);
        assert!(text.starts_with("{\n  \"kind\": \"test_lag\",\n  \"model_identifier\""));
    }
}
