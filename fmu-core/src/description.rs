//! Model description files (`machines/*.json`): what an FMU is built from.
//!
//! The packer validates a file and copies it, unchanged, to the FMU's
//! `resources/model.json`; the shared library reads it back at instantiation,
//! so the FMU carries its own defaults. The GUID is a hash of the file's bytes
//! and the library version, so a library or file change gives a new GUID.

use std::collections::BTreeMap;

use serde::Deserialize;
use sha2::{Digest, Sha256};

use crate::registry::{Provenance, RegistryError};

/// A parameter value as written in a description file.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ParamEntry {
    /// Numeric value in `unit` (or a string for string parameters).
    pub value: serde_json::Value,
    /// Unit of `value`: an SI unit or one of its display units; omitted for
    /// dimensionless, integer and choice values.
    #[serde(default)]
    pub unit: Option<String>,
    pub provenance: Provenance,
    /// Source or derivation rule.
    #[serde(default)]
    pub note: Option<String>,
}

/// One description file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Description {
    /// "machine" (later: controller kinds, circuit components).
    pub kind: String,
    /// FMU model identifier: file name of the FMU and of its binary.
    pub model_identifier: String,
    /// Human-readable title.
    #[serde(default)]
    pub title: String,
    #[serde(default)]
    pub description: String,
    #[serde(default)]
    pub series: Option<String>,
    #[serde(default)]
    pub size: Option<String>,
    /// Module choice per slot, e.g. {"setting_mechanism": "chain_link"}.
    #[serde(default)]
    pub modules: BTreeMap<String, String>,
    /// Parameter values by registry name.
    #[serde(default, deserialize_with = "named_entries")]
    pub parameters: BTreeMap<String, ParamEntry>,
    /// Files (relative to the description file's `resources/` folder) the FMU
    /// needs at run time; copied into the FMU's `resources/`.
    #[serde(default)]
    pub resources: Vec<String>,
    /// Default experiment: stop time and communication step [s].
    #[serde(default)]
    pub default_experiment: Option<DefaultExperiment>,
    /// A generic machine: the FMU holds the parameters of every module, and
    /// the module choices (Enumeration parameters) select among them at
    /// initialization (transformation without rebuilding).
    #[serde(default)]
    pub generic: bool,
    /// A unit FMU (`kind: "unit"`): its parts by instance name (a machine
    /// and its controllers), see `fmu::unit`.
    #[serde(default)]
    pub parts: BTreeMap<String, UnitPart>,
    /// A unit FMU's internal connections, `"part.output -> part.input"`
    /// (the syntax of the system studies).
    #[serde(default)]
    pub connections: Vec<String>,
    /// A unit FMU's own inputs by name: what each one feeds.
    #[serde(default)]
    pub inputs: BTreeMap<String, UnitInput>,
}

/// One part of a unit FMU.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitPart {
    /// Model identifier of the part's description file, in the unit file's
    /// folder (the packer inlines it as `description`).
    #[serde(default)]
    pub model: Option<String>,
    /// The part's whole description file, inlined by the packer (the FMU
    /// carries it in its `resources/model.json`).
    #[serde(default)]
    pub description: Option<Box<Description>>,
    /// Module choices that replace the part's own.
    #[serde(default)]
    pub modules: BTreeMap<String, String>,
    /// Parameter values that replace (or add to) the part's own.
    #[serde(default, deserialize_with = "named_entries")]
    pub parameters: BTreeMap<String, ParamEntry>,
}

/// One input of a unit FMU: what a user sets on the real unit.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitInput {
    /// SI unit of the input.
    pub unit: String,
    /// Display unit (one of the unit's display units).
    #[serde(default)]
    pub display_unit: Option<String>,
    /// Start value [SI].
    pub start: f64,
    /// Range [SI].
    pub min: f64,
    pub max: f64,
    #[serde(default)]
    pub description: String,
    /// The part inputs it feeds, `"part.input"`.
    pub to: Vec<String>,
    /// Another unit input added to this one before it reaches the parts: a
    /// pressure setting given as a difference above a drain pressure.
    #[serde(default)]
    pub plus: Option<String>,
}

#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

/// The `parameters` object, each entry read on its own so that a malformed
/// one (no `value`, no `provenance`, a misspelt field) is reported with the
/// parameter's name: serde's own message names only the missing field.
fn named_entries<'de, D>(d: D) -> Result<BTreeMap<String, ParamEntry>, D::Error>
where
    D: serde::Deserializer<'de>,
{
    let raw = BTreeMap::<String, serde_json::Value>::deserialize(d)?;
    raw.into_iter()
        .map(|(name, v)| match serde_json::from_value::<ParamEntry>(v) {
            Ok(entry) => Ok((name, entry)),
            Err(e) => Err(serde::de::Error::custom(format!(
                "field 'parameters.{name}': {e}"
            ))),
        })
        .collect()
}

impl Description {
    /// Parse a description; errors carry the JSON line and column.
    pub fn parse(text: &str) -> Result<Description, String> {
        let d: Description = serde_json::from_str(text).map_err(|e| e.to_string())?;
        if d.model_identifier.is_empty()
            || !d
                .model_identifier
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_')
            || d.model_identifier.starts_with(|c: char| c.is_ascii_digit())
        {
            return Err(format!(
                "field 'model_identifier': '{}' is not allowed; use letters, digits and '_', not starting with a digit",
                d.model_identifier
            ));
        }
        Ok(d)
    }
}

/// One problem of a description file. `Display` gives the message line the
/// packer and the FMU log print; the fields let tools (`fmu-export
/// transform`) act on a problem without parsing that text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DescriptionError {
    /// A required parameter is not in the file: its registry name, its
    /// description and its SI unit.
    MissingParameter {
        name: String,
        description: String,
        unit: String,
    },
    /// The file has a parameter no module of its choice declares; `modules`
    /// lists the file's module choice as "slot=choice, ..."; `close` the
    /// model's parameters with a similar name (a misspelling's "did you mean").
    UnknownParameter {
        name: String,
        modules: String,
        close: Vec<String>,
    },
    /// A parameter's value is unusable (not a number, wrong unit, out of
    /// range): what is wrong with it.
    BadParameter { name: String, problem: String },
    /// A module slot without a default is not in the file; `message` is the
    /// whole line (it lists the allowed choices).
    MissingModule { slot: String, message: String },
    /// Anything else, as its message line.
    Other(String),
}

impl std::fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DescriptionError::MissingParameter {
                name,
                description,
                unit,
            } => write!(
                f,
                "field 'parameters.{name}' is missing ({description}, unit {unit})"
            ),
            DescriptionError::UnknownParameter {
                name,
                modules,
                close,
            } => {
                write!(
                    f,
                    "field 'parameters.{name}' is not a parameter of this model (modules: {modules})"
                )?;
                if !close.is_empty() {
                    write!(f, "; did you mean {}?", close.join(", "))?;
                }
                Ok(())
            }
            DescriptionError::BadParameter { name, problem } => {
                write!(f, "field 'parameters.{name}': {problem}")
            }
            DescriptionError::MissingModule { message, .. } | DescriptionError::Other(message) => {
                f.write_str(message)
            }
        }
    }
}

impl std::error::Error for DescriptionError {}

/// Every problem found in a description file (a user sees them all at
/// once). `Display`: one message line per problem, joined by newlines.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct DescriptionErrors(pub Vec<DescriptionError>);

impl DescriptionErrors {
    /// A single problem given as its message.
    pub fn other(message: impl Into<String>) -> DescriptionErrors {
        DescriptionErrors(vec![DescriptionError::Other(message.into())])
    }
}

impl std::fmt::Display for DescriptionErrors {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str("\n")?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for DescriptionErrors {}

impl From<DescriptionError> for DescriptionErrors {
    fn from(e: DescriptionError) -> Self {
        DescriptionErrors(vec![e])
    }
}

/// Why a description does not give an FMU: problems of the file, or
/// declarations that do not form a registry (a bug of the model's code).
/// `Display` is the message the packer prints and the FMU logs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BuildError {
    Description(DescriptionErrors),
    Registry(RegistryError),
}

impl BuildError {
    /// A single description problem given as its message.
    pub fn other(message: impl Into<String>) -> BuildError {
        BuildError::Description(DescriptionErrors::other(message))
    }

    /// The problems one by one; a registry error is one `Other` problem.
    pub fn problems(&self) -> Vec<DescriptionError> {
        match self {
            BuildError::Description(d) => d.0.clone(),
            BuildError::Registry(r) => vec![DescriptionError::Other(r.to_string())],
        }
    }
}

impl std::fmt::Display for BuildError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BuildError::Description(d) => d.fmt(f),
            BuildError::Registry(r) => r.fmt(f),
        }
    }
}

impl std::error::Error for BuildError {}

impl From<DescriptionErrors> for BuildError {
    fn from(e: DescriptionErrors) -> Self {
        BuildError::Description(e)
    }
}

impl From<DescriptionError> for BuildError {
    fn from(e: DescriptionError) -> Self {
        BuildError::Description(e.into())
    }
}

impl From<RegistryError> for BuildError {
    fn from(e: RegistryError) -> Self {
        BuildError::Registry(e)
    }
}

/// The message text, for the places that report errors as strings (the
/// FMI log, `Result<_, String>` callers).
impl From<BuildError> for String {
    fn from(e: BuildError) -> String {
        e.to_string()
    }
}

/// The FMU's GUID for a description file's exact bytes.
pub fn guid_of(file_bytes: &[u8]) -> String {
    let mut h = Sha256::new();
    h.update(b"axial-piston-fmu ");
    h.update(env!("CARGO_PKG_VERSION").as_bytes());
    h.update(b"\n");
    h.update(file_bytes);
    let d = h.finalize();
    let hex: String = d.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_depends_on_bytes() {
        let a = guid_of(b"{}");
        let b = guid_of(b"{ }");
        assert_ne!(a, b);
        assert_eq!(a.len(), 38);
        assert!(a.starts_with('{') && a.ends_with('}'));
    }

    #[test]
    fn problems_print_as_the_message_lines() {
        let e = DescriptionErrors(vec![
            DescriptionError::MissingParameter {
                name: "a.b".into(),
                description: "Length".into(),
                unit: "m".into(),
            },
            DescriptionError::UnknownParameter {
                name: "x".into(),
                modules: "s=c".into(),
                close: vec![],
            },
            DescriptionError::UnknownParameter {
                name: "swivel.J2".into(),
                modules: "s=c".into(),
                close: vec!["swivel.J".into()],
            },
            DescriptionError::BadParameter {
                name: "y".into(),
                problem: "value is not finite".into(),
            },
            DescriptionError::MissingModule {
                slot: "s".into(),
                message: "field 'modules.s' is missing; allowed: c".into(),
            },
            DescriptionError::Other("other".into()),
        ]);
        assert_eq!(
            e.to_string(),
            "field 'parameters.a.b' is missing (Length, unit m)\n\
             field 'parameters.x' is not a parameter of this model (modules: s=c)\n\
             field 'parameters.swivel.J2' is not a parameter of this model (modules: s=c); did you mean swivel.J?\n\
             field 'parameters.y': value is not finite\n\
             field 'modules.s' is missing; allowed: c\n\
             other"
        );
    }

    /// A parameter entry without `value` (or with a misspelt field) names
    /// the parameter, not only the field serde missed.
    #[test]
    fn malformed_entry_names_the_parameter() {
        let text = r#"{"kind":"machine","model_identifier":"M","parameters":{
            "swivel.J":{"value":0.03,"unit":"kg.m2","provenance":"assumed"},
            "swivel.beta_max":{"unit":"deg","provenance":"assumed"}}}"#;
        let e = Description::parse(text).unwrap_err();
        assert!(
            e.contains("field 'parameters.swivel.beta_max'") && e.contains("`value`"),
            "{e}"
        );
        assert!(!e.contains("swivel.J'"), "{e}");
        let text = r#"{"kind":"machine","model_identifier":"M","parameters":{
            "swivel.J":{"valeu":0.03,"provenance":"assumed"}}}"#;
        let e = Description::parse(text).unwrap_err();
        assert!(
            e.contains("field 'parameters.swivel.J'") && e.contains("valeu"),
            "{e}"
        );
    }

    #[test]
    fn bad_identifier_named() {
        let e = Description::parse(r#"{"kind":"machine","model_identifier":"9 bad"}"#).unwrap_err();
        assert!(e.contains("model_identifier"), "{e}");
    }
}
