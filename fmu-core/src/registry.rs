//! The variable registry: the single list of an FMU's variables.
//!
//! The packer writes `modelDescription.xml` from it and the FMI layer dispatches
//! get/set through it, so the two can never disagree. Values live in a flat
//! [`Values`] store, one vector per base type, indexed by [`Variable::slot`].

use std::collections::HashMap;

use serde::Serialize;

pub use crate::params::{Provenance, Variability};
use crate::units::{self, Unit};

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// Base type of a variable. Enumerations are stored as integers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    /// Index into [`Registry::enum_types`].
    Enumeration(usize),
}

impl VarType {
    /// The store a variable of this type lives in.
    pub fn store(self) -> Store {
        match self {
            VarType::Real => Store::Real,
            VarType::Integer | VarType::Enumeration(_) => Store::Integer,
            VarType::Boolean => Store::Boolean,
            VarType::String => Store::String,
        }
    }
}

/// Which of the four value vectors holds a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Store {
    Real,
    Integer,
    Boolean,
    String,
}

/// A start value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One model variable.
#[derive(Debug, Clone, Serialize)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// SI unit name as declared in `UnitDefinitions` (Real only).
    pub unit: Option<&'static str>,
    /// Display unit name (Real only).
    pub display_unit: Option<&'static str>,
    pub description: String,
    pub start: Option<Start>,
    /// Inclusive bounds in SI units (Real and Integer).
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Provenance of a parameter value.
    pub provenance: Option<Provenance>,
    /// Free text on the provenance (source, rule of derivation).
    pub provenance_note: Option<String>,
    /// Parameter-sheet group (thesis Figure 5-3 sections).
    pub group: Option<String>,
    /// Index into the value store of this variable's type.
    pub slot: usize,
    /// For outputs: names of the inputs this output depends on directly at a
    /// communication point (ModelStructure dependencies). Empty: none.
    pub depends_on: Vec<String>,
    /// For outputs: names of the further inputs its value in Initialization
    /// Mode depends on, beyond `depends_on`: the inputs the initial state is
    /// computed from (a spool starting at rest in equilibrium with the start
    /// inputs). Its `InitialUnknowns` dependencies are these, `depends_on`
    /// and every variable with `initial="exact"`; see
    /// [`Registry::initial_unknowns`].
    pub initial_depends_on: Vec<String>,
}

impl Variable {
    /// `initial` as declared, or the FMI 2.0 default for the causality and
    /// variability when absent (FMI 2.0 section 2.2.7, table of `initial`).
    pub fn effective_initial(&self) -> Option<Initial> {
        use Causality as C;
        self.initial.or(match (self.causality, self.variability) {
            (C::Input, _) => None,
            (C::Parameter, _) | (_, Variability::Constant) => Some(Initial::Exact),
            (C::CalculatedParameter | C::Output | C::Local, _) => Some(Initial::Calculated),
        })
    }

    /// An `InitialUnknown` of FMI 2.0 (ModelStructure): an output with
    /// `initial` approx or calculated, or a calculated parameter.
    pub fn is_initial_unknown(&self) -> bool {
        match self.causality {
            Causality::Output => matches!(
                self.effective_initial(),
                Some(Initial::Approx | Initial::Calculated)
            ),
            Causality::CalculatedParameter => true,
            _ => false,
        }
    }
}

/// Name of the parameter every FMU carries: what an input set outside its
/// declared range does ([`InputRange`]).
pub const INPUT_RANGE: &str = "fmu.input_range";

/// The values of [`INPUT_RANGE`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputRange {
    /// The set call fails (`fmi2Error`).
    Error = 1,
    /// The input takes the nearest bound (`fmi2Warning`).
    Clamp = 2,
}

/// The enumeration type of [`INPUT_RANGE`].
fn input_range_type() -> EnumType {
    EnumType {
        name: "InputRangePolicy".into(),
        description: "What an input set outside its declared min/max does".into(),
        items: vec![
            (
                "error".into(),
                "the set call fails with fmi2Error (the master's co-simulation stops)".into(),
            ),
            (
                "clamp".into(),
                "the input takes the nearest bound, with fmi2Warning and one log line per input until it is back in range".into(),
            ),
        ],
    }
}

/// An enumeration type (TypeDefinitions/SimpleType/Enumeration). Items are
/// numbered from 1 in order.
#[derive(Debug, Clone, Serialize)]
pub struct EnumType {
    pub name: String,
    pub description: String,
    /// (item name, item description)
    pub items: Vec<(String, String)>,
}

/// The value store of one instance.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Values {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<bool>,
    pub strings: Vec<String>,
}

/// Builder-side description of a variable before slots and references are assigned.
#[derive(Debug, Clone)]
pub struct VarSpec {
    pub name: String,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: String,
    pub start: Option<Start>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub provenance: Option<Provenance>,
    pub provenance_note: Option<String>,
    pub group: Option<String>,
    pub depends_on: Vec<String>,
    pub initial_depends_on: Vec<String>,
}

impl VarSpec {
    fn base(name: &str, var_type: VarType, causality: Causality, variability: Variability) -> Self {
        VarSpec {
            name: name.to_string(),
            var_type,
            causality,
            variability,
            initial: None,
            unit: None,
            display_unit: None,
            description: String::new(),
            start: None,
            min: None,
            max: None,
            provenance: None,
            provenance_note: None,
            group: None,
            depends_on: Vec::new(),
            initial_depends_on: Vec::new(),
        }
    }

    /// A real parameter with a start value in SI units.
    pub fn real_parameter(name: &str, unit: &Unit, start: f64, variability: Variability) -> Self {
        let mut v = Self::base(name, VarType::Real, Causality::Parameter, variability);
        v.unit = Some(unit.name);
        v.display_unit = unit.default_display;
        v.start = Some(Start::Real(start));
        v.initial = Some(Initial::Exact);
        v
    }

    /// A real input with a start value in SI units.
    pub fn real_input(name: &str, unit: &Unit, start: f64) -> Self {
        let mut v = Self::base(
            name,
            VarType::Real,
            Causality::Input,
            Variability::Continuous,
        );
        v.unit = Some(unit.name);
        v.display_unit = unit.default_display;
        v.start = Some(Start::Real(start));
        v
    }

    /// A real input by its unit's name, with its start value and `(min,
    /// max)` range in SI and its description.
    pub fn input(
        name: &str,
        unit: &str,
        start: f64,
        (min, max): (f64, f64),
        description: &str,
    ) -> Self {
        Self::real_input(name, units::u(unit), start)
            .describe(description)
            .range(Some(min), Some(max))
    }

    /// A continuous real output by its unit's name, with its description
    /// and the inputs it depends on directly.
    pub fn output(name: &str, unit: &str, description: &str, depends: &[&str]) -> Self {
        Self::real_output(name, units::u(unit))
            .describe(description)
            .depends(depends)
    }

    /// A continuous real output (initial="calculated", no start).
    pub fn real_output(name: &str, unit: &Unit) -> Self {
        let mut v = Self::base(
            name,
            VarType::Real,
            Causality::Output,
            Variability::Continuous,
        );
        v.unit = Some(unit.name);
        v.display_unit = unit.default_display;
        v.initial = Some(Initial::Calculated);
        v
    }

    /// A discrete integer output.
    pub fn integer_output(name: &str) -> Self {
        let mut v = Self::base(
            name,
            VarType::Integer,
            Causality::Output,
            Variability::Discrete,
        );
        v.initial = Some(Initial::Calculated);
        v
    }

    /// An integer parameter.
    pub fn integer_parameter(name: &str, start: i32, variability: Variability) -> Self {
        let mut v = Self::base(name, VarType::Integer, Causality::Parameter, variability);
        v.start = Some(Start::Integer(start));
        v.initial = Some(Initial::Exact);
        v
    }

    /// An enumeration parameter (module choice), `fixed`.
    pub fn enum_parameter(name: &str, enum_index: usize, start: i32) -> Self {
        let mut v = Self::base(
            name,
            VarType::Enumeration(enum_index),
            Causality::Parameter,
            Variability::Fixed,
        );
        v.start = Some(Start::Integer(start));
        v.initial = Some(Initial::Exact);
        v
    }

    /// A string parameter.
    pub fn string_parameter(name: &str, start: &str) -> Self {
        let mut v = Self::base(
            name,
            VarType::String,
            Causality::Parameter,
            Variability::Fixed,
        );
        v.start = Some(Start::String(start.to_string()));
        v.initial = Some(Initial::Exact);
        v
    }

    pub fn describe(mut self, d: &str) -> Self {
        self.description = d.to_string();
        self
    }
    pub fn display(mut self, d: &'static str) -> Self {
        self.display_unit = Some(d);
        self
    }
    pub fn range(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.min = min;
        self.max = max;
        self
    }
    pub fn group(mut self, g: &str) -> Self {
        self.group = Some(g.to_string());
        self
    }
    pub fn provenance(mut self, p: Provenance, note: Option<String>) -> Self {
        self.provenance = Some(p);
        self.provenance_note = note;
        self
    }
    pub fn depends(mut self, inputs: &[&str]) -> Self {
        self.depends_on = inputs.iter().map(|s| s.to_string()).collect();
        self
    }
    /// The further inputs an output depends on in Initialization Mode
    /// (those its initial state is computed from); ones already in
    /// `depends_on` are left out.
    pub fn initial_depends<S: AsRef<str>>(mut self, inputs: &[S]) -> Self {
        for i in inputs {
            let i = i.as_ref();
            if !self.depends_on.iter().any(|d| d == i)
                && !self.initial_depends_on.iter().any(|d| d == i)
            {
                self.initial_depends_on.push(i.to_string());
            }
        }
        self
    }
}

/// Why a list of variable declarations does not form a registry (a bug in a
/// model's declarations, not in a description file). `Display` gives the
/// message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RegistryError {
    /// Two variables have this name.
    DuplicateName { name: String },
    /// A variable's unit is not in [`crate::units`].
    UnknownUnit { variable: String, unit: String },
    /// An output's `depends_on` names something that is not an input.
    NotAnInput { output: String, dependency: String },
}

impl std::fmt::Display for RegistryError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RegistryError::DuplicateName { name } => write!(f, "duplicate variable name '{name}'"),
            RegistryError::UnknownUnit { variable, unit } => {
                write!(f, "variable '{variable}' has unknown unit '{unit}'")
            }
            RegistryError::NotAnInput { output, dependency } => write!(
                f,
                "output '{output}' depends on '{dependency}', which is not an input"
            ),
        }
    }
}

impl std::error::Error for RegistryError {}

/// Real inputs, one `name, unit, start, (min, max), description;` per
/// entry (start value and range in SI): a `Vec<VarSpec>`.
macro_rules! real_inputs {
    ($($name:expr, $unit:expr, $start:expr, $range:expr, $desc:expr;)*) => {
        vec![$($crate::registry::VarSpec::input(&$name, $unit, $start, $range, &$desc)),*]
    };
}
pub(crate) use real_inputs;

/// Real outputs, one `name, unit, description, inputs it depends on
/// directly;` per entry: a `Vec<VarSpec>`.
macro_rules! real_outputs {
    ($($name:expr, $unit:expr, $desc:expr, $deps:expr;)*) => {
        vec![$($crate::registry::VarSpec::output(&$name, $unit, &$desc, $deps)),*]
    };
}
pub(crate) use real_outputs;

/// The registry of one FMU (one machine or controller description).
#[derive(Debug, Clone, Serialize)]
pub struct Registry {
    pub variables: Vec<Variable>,
    pub enum_types: Vec<EnumType>,
    #[serde(skip)]
    by_name: HashMap<String, usize>,
    /// value reference -> index into `variables`
    #[serde(skip)]
    by_vr: Vec<Option<usize>>,
    pub n_real: usize,
    pub n_integer: usize,
    pub n_boolean: usize,
    pub n_string: usize,
}

impl Registry {
    /// Assign value references (in order, from 0) and slots.
    pub fn build(
        mut specs: Vec<VarSpec>,
        mut enum_types: Vec<EnumType>,
    ) -> Result<Registry, RegistryError> {
        // every FMU's policy for inputs outside their range, declared last
        // so that it moves no other variable's value reference
        enum_types.push(input_range_type());
        specs.push(
            VarSpec::enum_parameter(INPUT_RANGE, enum_types.len() - 1, 1).describe(
                "What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error",
            ),
        );
        let mut variables = Vec::with_capacity(specs.len());
        let mut by_name = HashMap::new();
        let (mut nr, mut ni, mut nb, mut ns) = (0usize, 0usize, 0usize, 0usize);
        for (i, s) in specs.into_iter().enumerate() {
            if by_name.insert(s.name.clone(), i).is_some() {
                return Err(RegistryError::DuplicateName { name: s.name });
            }
            let slot = match s.var_type.store() {
                Store::Real => {
                    nr += 1;
                    nr - 1
                }
                Store::Integer => {
                    ni += 1;
                    ni - 1
                }
                Store::Boolean => {
                    nb += 1;
                    nb - 1
                }
                Store::String => {
                    ns += 1;
                    ns - 1
                }
            };
            if let Some(u) = s.unit {
                if units::lookup(u).is_none() {
                    return Err(RegistryError::UnknownUnit {
                        variable: s.name,
                        unit: u.to_string(),
                    });
                }
            }
            variables.push(Variable {
                name: s.name,
                value_reference: i as u32,
                var_type: s.var_type,
                causality: s.causality,
                variability: s.variability,
                initial: s.initial,
                unit: s.unit,
                display_unit: s.display_unit,
                description: s.description,
                start: s.start,
                min: s.min,
                max: s.max,
                provenance: s.provenance,
                provenance_note: s.provenance_note,
                group: s.group,
                slot,
                depends_on: s.depends_on,
                initial_depends_on: s.initial_depends_on,
            });
        }
        for v in &variables {
            for d in v.depends_on.iter().chain(&v.initial_depends_on) {
                match by_name.get(d) {
                    Some(&j) if variables[j].causality == Causality::Input => {}
                    _ => {
                        return Err(RegistryError::NotAnInput {
                            output: v.name.clone(),
                            dependency: d.clone(),
                        })
                    }
                }
            }
        }
        let by_vr = (0..variables.len()).map(Some).collect();
        Ok(Registry {
            variables,
            enum_types,
            by_name,
            by_vr,
            n_real: nr,
            n_integer: ni,
            n_boolean: nb,
            n_string: ns,
        })
    }

    /// The policy for inputs outside their range in `values`.
    pub fn input_range(&self, values: &Values) -> InputRange {
        // `build` declares it last: no hash lookup on every fmi2SetReal
        let var = match self.variables.last() {
            Some(v) if v.name == INPUT_RANGE => Some(v),
            _ => self.by_name(INPUT_RANGE),
        };
        let v = var.and_then(|v| values.integers.get(v.slot));
        if v == Some(&(InputRange::Clamp as i32)) {
            InputRange::Clamp
        } else {
            InputRange::Error
        }
    }

    /// Variable with this value reference.
    #[inline]
    pub fn by_vr(&self, vr: u32) -> Option<&Variable> {
        self.by_vr
            .get(vr as usize)
            .copied()
            .flatten()
            .map(|i| &self.variables[i])
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }

    /// Slot of a variable by name; panics if absent (model construction only,
    /// never on a path reachable from the C ABI with foreign data).
    pub fn slot(&self, name: &str) -> Option<usize> {
        self.by_name(name).map(|v| v.slot)
    }

    /// Value store filled with start values (zero / false / empty where none).
    pub fn start_values(&self) -> Values {
        let mut v = Values {
            reals: vec![0.0; self.n_real],
            integers: vec![0; self.n_integer],
            booleans: vec![false; self.n_boolean],
            strings: vec![String::new(); self.n_string],
        };
        for var in &self.variables {
            match (&var.start, var.var_type.store()) {
                (Some(Start::Real(x)), Store::Real) => v.reals[var.slot] = *x,
                (Some(Start::Integer(x)), Store::Integer) => v.integers[var.slot] = *x,
                (Some(Start::Boolean(x)), Store::Boolean) => v.booleans[var.slot] = *x,
                (Some(Start::String(x)), Store::String) => v.strings[var.slot] = x.clone(),
                _ => {}
            }
        }
        v
    }

    /// Check a value store against the declarations: every Real finite,
    /// parameters and inputs within min/max, enumerations naming an item.
    /// Used on values from outside (deserialized FMU states); the message
    /// names the first variable at fault.
    pub fn validate_values(&self, v: &Values) -> Result<(), String> {
        if v.reals.len() != self.n_real
            || v.integers.len() != self.n_integer
            || v.booleans.len() != self.n_boolean
            || v.strings.len() != self.n_string
        {
            return Err("value store does not match this FMU's variables".into());
        }
        for var in &self.variables {
            let bounded = matches!(var.causality, Causality::Parameter | Causality::Input);
            let (lo, hi) = (
                var.min.unwrap_or(f64::NEG_INFINITY),
                var.max.unwrap_or(f64::INFINITY),
            );
            match var.var_type {
                VarType::Real => {
                    let x = v.reals[var.slot];
                    if !x.is_finite() {
                        return Err(format!("variable '{}' = {x} is not finite", var.name));
                    }
                    if bounded && (x < lo || x > hi) {
                        return Err(format!(
                            "variable '{}' = {x} is outside its range {lo} .. {hi}",
                            var.name
                        ));
                    }
                }
                VarType::Integer => {
                    let x = v.integers[var.slot] as f64;
                    if bounded && (x < lo || x > hi) {
                        return Err(format!(
                            "variable '{}' = {x} is outside its range {lo} .. {hi}",
                            var.name
                        ));
                    }
                }
                VarType::Enumeration(e) => {
                    let x = v.integers[var.slot];
                    let n = self.enum_types.get(e).map(|t| t.items.len()).unwrap_or(0) as i32;
                    if x < 1 || x > n {
                        return Err(format!(
                            "variable '{}' = {x} is not an item of its enumeration (1 .. {n})",
                            var.name
                        ));
                    }
                }
                VarType::Boolean | VarType::String => {}
            }
        }
        Ok(())
    }

    /// Units used by any variable, in first-use order.
    pub fn units_used(&self) -> Vec<&'static Unit> {
        let mut out: Vec<&'static Unit> = Vec::new();
        for v in &self.variables {
            if let Some(u) = v.unit.and_then(units::lookup) {
                if !out.iter().any(|o| o.name == u.name) {
                    out.push(u);
                }
            }
        }
        out
    }

    /// FMI 2.0 `ModelStructure/InitialUnknowns`: each initial unknown
    /// ([`Variable::is_initial_unknown`]) with the knowns it depends on, as
    /// indices into [`Registry::variables`], both in registry order. The
    /// knowns of Initialization Mode are the inputs and the variables with
    /// `initial="exact"`: every exact variable is listed (a superset is
    /// correct, a missing known is not), and for an output the inputs of its
    /// `depends_on` and `initial_depends_on`. The XML writer writes this list.
    pub fn initial_unknowns(&self) -> Vec<(usize, Vec<usize>)> {
        let exact: Vec<usize> = (0..self.variables.len())
            .filter(|&i| {
                let v = &self.variables[i];
                v.causality != Causality::Input && v.effective_initial() == Some(Initial::Exact)
            })
            .collect();
        let mut out = Vec::new();
        for (i, v) in self.variables.iter().enumerate() {
            if !v.is_initial_unknown() {
                continue;
            }
            let mut deps = exact.clone();
            if v.causality == Causality::Output {
                deps.extend(
                    v.depends_on
                        .iter()
                        .chain(&v.initial_depends_on)
                        .filter_map(|n| self.by_name.get(n).copied()),
                );
            }
            deps.sort_unstable();
            deps.dedup();
            out.push((i, deps));
        }
        out
    }

    /// Variables with causality output, in order.
    pub fn outputs(&self) -> impl Iterator<Item = &Variable> {
        self.variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }
}
