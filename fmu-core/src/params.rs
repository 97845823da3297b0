//! Parameter specifications of the modules and their reading from a
//! description file, with units converted to SI and ranges checked.

use crate::description::{Description, DescriptionError, DescriptionErrors, ParamEntry};
use crate::registry::{Provenance, Start, VarSpec, VarType, Variability};
use crate::units;

/// What a module declares about one of its real parameters.
#[derive(Debug, Clone)]
pub struct ParamSpec {
    /// Registry name, e.g. "setting_piston_A.Lact".
    pub name: String,
    /// SI unit.
    pub unit: &'static str,
    /// Display unit, if not the unit's default.
    pub display: Option<&'static str>,
    pub description: String,
    /// Parameter-sheet group.
    pub group: &'static str,
    /// Allowed range in SI, inclusive.
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub variability: Variability,
    /// Value used when the description omits the parameter (None: required).
    pub default: Option<(f64, Provenance, &'static str)>,
    /// Integer-valued parameter (stored as Integer).
    pub integer: bool,
}

impl ParamSpec {
    pub fn new(name: &str, unit: &'static str, group: &'static str, description: &str) -> Self {
        ParamSpec {
            name: name.to_string(),
            unit,
            display: None,
            description: description.to_string(),
            group,
            min: None,
            max: None,
            variability: Variability::Fixed,
            default: None,
            integer: false,
        }
    }
    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }
    pub fn display(mut self, d: &'static str) -> Self {
        self.display = Some(d);
        self
    }
    pub fn default(mut self, v: f64, p: Provenance, note: &'static str) -> Self {
        self.default = Some((v, p, note));
        self
    }
    pub fn integer(mut self) -> Self {
        self.integer = true;
        self
    }
}

/// Reads parameter values for a list of specs; collects every error so a
/// user sees all problems of a file at once.
pub struct ParamReader<'a> {
    desc: &'a Description,
    errors: Vec<DescriptionError>,
    used: Vec<String>,
}

impl<'a> ParamReader<'a> {
    pub fn new(desc: &'a Description) -> Self {
        ParamReader {
            desc,
            errors: Vec::new(),
            used: Vec::new(),
        }
    }

    /// The SI value of a parameter and the registry entry for it.
    pub fn read(&mut self, spec: &ParamSpec) -> (f64, VarSpec) {
        self.used.push(spec.name.clone());
        let unit = units::u(spec.unit);
        let (value, prov, note) = match self.desc.parameters.get(&spec.name) {
            Some(entry) => match self.convert(spec, entry) {
                Ok(v) => (v, entry.provenance, entry.note.clone()),
                Err(problem) => {
                    self.errors.push(DescriptionError::BadParameter {
                        name: spec.name.clone(),
                        problem,
                    });
                    (
                        spec.default.map(|d| d.0).unwrap_or(0.0),
                        entry.provenance,
                        entry.note.clone(),
                    )
                }
            },
            None => match spec.default {
                Some((v, p, n)) => (v, p, Some(n.to_string())),
                None => {
                    self.errors.push(DescriptionError::MissingParameter {
                        name: spec.name.clone(),
                        description: spec.description.clone(),
                        unit: spec.unit.to_string(),
                    });
                    (0.0, Provenance::Assumed, None)
                }
            },
        };
        let present = self.desc.parameters.contains_key(&spec.name) || spec.default.is_some();
        if value.is_finite() && present {
            let lo = spec.min.unwrap_or(f64::NEG_INFINITY);
            let hi = spec.max.unwrap_or(f64::INFINITY);
            if value < lo || value > hi {
                self.errors.push(DescriptionError::BadParameter {
                    name: spec.name.clone(),
                    problem: format!(
                        "value {} {} is out of range; allowed {} .. {} {}",
                        show(value, spec),
                        shown_unit(spec),
                        show(lo, spec),
                        show(hi, spec),
                        shown_unit(spec)
                    ),
                });
            }
        }
        let mut vs = if spec.integer {
            let mut v =
                VarSpec::integer_parameter(&spec.name, value.round() as i32, spec.variability);
            v.min = spec.min;
            v.max = spec.max;
            v
        } else {
            VarSpec::real_parameter(&spec.name, unit, value, spec.variability)
                .range(spec.min, spec.max)
        };
        if let Some(d) = spec.display {
            vs.display_unit = Some(d);
        }
        vs = vs
            .describe(&spec.description)
            .group(spec.group)
            .provenance(prov, note);
        (value, vs)
    }

    fn convert(&self, spec: &ParamSpec, entry: &ParamEntry) -> Result<f64, String> {
        let x = entry
            .value
            .as_f64()
            .ok_or_else(|| format!("value {} is not a number", entry.value))?;
        if !x.is_finite() {
            return Err("value is not finite".into());
        }
        if spec.integer && x.fract() != 0.0 {
            return Err(format!("value {x} must be a whole number"));
        }
        let given = entry
            .unit
            .as_deref()
            .unwrap_or(if spec.unit == "1" { "1" } else { "" });
        if given.is_empty() {
            return Err(format!(
                "no unit given; give one of the units of {}",
                spec.unit
            ));
        }
        units::to_si(x, given, spec.unit)
    }

    /// Parameters in the file that no module asked for (typos, wrong module).
    pub fn check_unused(&mut self) {
        for k in self.desc.parameters.keys() {
            if !self.used.iter().any(|u| u == k) {
                self.errors.push(DescriptionError::UnknownParameter {
                    name: k.clone(),
                    modules: self
                        .desc
                        .modules
                        .iter()
                        .map(|(a, b)| format!("{a}={b}"))
                        .collect::<Vec<_>>()
                        .join(", "),
                });
            }
        }
    }

    /// The problems found, in the order they were found.
    pub fn into_errors(self) -> Vec<DescriptionError> {
        self.errors
    }

    /// Ok if no problem was found.
    pub fn check(self) -> Result<(), DescriptionErrors> {
        if self.errors.is_empty() {
            Ok(())
        } else {
            Err(DescriptionErrors(self.errors))
        }
    }

    /// [`ParamReader::check`] with the problems as one message text (the
    /// machine build, until it collects typed problems).
    pub fn finish(self) -> Result<(), String> {
        self.check().map_err(|e| e.to_string())
    }
}

fn shown_unit(spec: &ParamSpec) -> &'static str {
    spec.display
        .or(units::u(spec.unit).default_display)
        .unwrap_or(spec.unit)
}

fn show(v: f64, spec: &ParamSpec) -> String {
    if !v.is_finite() {
        return if v > 0.0 { "inf".into() } else { "-inf".into() };
    }
    let d = shown_unit(spec);
    let x = units::from_si(v, spec.unit, d).unwrap_or(v);
    format!("{}", (x * 1e9).round() / 1e9)
}

/// Start value of a real var spec (helper for builders).
pub fn start_of(v: &VarSpec) -> f64 {
    match v.start {
        Some(Start::Real(x)) => x,
        Some(Start::Integer(i)) => i as f64,
        _ => 0.0,
    }
}

/// True if the spec is an integer variable.
pub fn is_integer(v: &VarSpec) -> bool {
    matches!(v.var_type, VarType::Integer)
}
