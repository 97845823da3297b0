//! The models the harness instantiates, laid out on disk once per process:
//! the `test_lag` model and the machines of [`MACHINES`], each in a
//! `resources` folder of its own under a temporary directory whose path
//! holds a space, 'ü' and '%' (so the URI is percent-encoded).

use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use axial_piston_fmu::description::{guid_of, Description};
use axial_piston_fmu::fmi2::uri::percent_encode_path;
use axial_piston_fmu::registry::{Causality, Registry, Store};

const LAG_JSON: &str = r#"{"kind":"test_lag","model_identifier":"TestLag","parameters":{"tau":{"value":0.1,"unit":"s","provenance":"assumed"},"y0":{"value":0.0,"provenance":"assumed"}}}"#;

/// The machine descriptions fuzzed (beside the lag), from `machines/`.
const MACHINES: [&str; 2] = ["pvplus_360", "generic"];

/// One model on disk: the arguments `fmi2Instantiate` needs and the value
/// references the ops pick from.
pub struct Model {
    pub guid: CString,
    /// `file:///...` percent-encoded
    pub uri3: CString,
    /// `file:/...` percent-encoded
    pub uri1: CString,
    /// the bare directory path, no scheme
    pub plain: CString,
    pub n_vars: u32,
    pub real_outputs: Vec<u32>,
    pub real_inputs: Vec<u32>,
    pub vars: Vec<u32>,
}

/// Every model of this process (the lag first, then the machines found).
pub struct Env {
    pub models: Vec<Model>,
}

static ENV: OnceLock<Env> = OnceLock::new();

const TMP_PREFIX: &str = "apfmu fuzz 100% ";

/// Remove the temporary folders of fuzz processes that are gone.
fn remove_stale(tmp: &Path) {
    if let Ok(rd) = std::fs::read_dir(tmp) {
        for e in rd.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if let Some(pid) = name.strip_prefix(TMP_PREFIX) {
                if pid.parse::<u32>().is_ok() && !Path::new("/proc").join(pid).exists() {
                    let _ = std::fs::remove_dir_all(e.path());
                }
            }
        }
    }
}

/// The value references of the Real variables of this causality.
fn real_vrs(reg: &Registry, causality: Causality) -> Vec<u32> {
    reg.variables
        .iter()
        .filter(|v| v.causality == causality && v.var_type.store() == Store::Real)
        .map(|v| v.value_reference)
        .collect()
}

/// Lay out `<dir>/resources` for a description: model.json and the files
/// it names (from `machines/resources`).
fn model(dir: &Path, json: &[u8], machines: &Path) -> Model {
    let res = dir.join("resources");
    std::fs::create_dir_all(&res).expect("create resources dir");
    std::fs::write(res.join("model.json"), json).expect("write model.json");
    let text = std::str::from_utf8(json).expect("description is UTF-8");
    let desc = Description::parse(text).expect("description parses");
    for f in &desc.resources {
        let from = machines.join("resources").join(f);
        std::fs::copy(&from, res.join(f))
            .unwrap_or_else(|e| panic!("cannot copy {}: {e}", from.display()));
    }
    let reg = axial_piston_fmu::models::registry_for(&desc, Some(&res)).expect("registry builds");
    let enc = percent_encode_path(&res);
    Model {
        guid: CString::new(guid_of(json)).unwrap(),
        uri3: CString::new(format!("file://{enc}/")).unwrap(),
        uri1: CString::new(format!("file:{enc}")).unwrap(),
        plain: CString::new(res.to_string_lossy().into_owned()).unwrap(),
        n_vars: reg.variables.len() as u32,
        real_outputs: real_vrs(&reg, Causality::Output),
        real_inputs: real_vrs(&reg, Causality::Input),
        vars: reg.variables.iter().map(|v| v.value_reference).collect(),
    }
}

/// The models, laid out on the first call. The machines folder is
/// `$APFMU_MACHINES_DIR` or, by default, the one of this checkout.
pub fn env() -> &'static Env {
    ENV.get_or_init(|| {
        let machines = std::env::var_os("APFMU_MACHINES_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../machines"));
        let tmp = std::env::temp_dir();
        remove_stale(&tmp);
        let root = tmp.join(format!("{TMP_PREFIX}{}", std::process::id()));
        let mut models = vec![model(&root.join("lag"), LAG_JSON.as_bytes(), &machines)];
        for (k, name) in MACHINES.iter().enumerate() {
            let file = machines.join(format!("{name}.json"));
            let json = match std::fs::read(&file) {
                Ok(j) => j,
                // the first (PVplus 360) is required, the others optional
                Err(e) if k == 0 => {
                    panic!(
                        "cannot read {} ({e}); set APFMU_MACHINES_DIR",
                        file.display()
                    )
                }
                Err(_) => continue,
            };
            models.push(model(&root.join(format!("{name} ü")), &json, &machines));
        }
        Env { models }
    })
}
