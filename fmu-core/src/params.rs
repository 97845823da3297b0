//! Parameter declarations and their reading from a description file.
//!
//! The declaration types ([`ParamSpec`], [`Provenance`], [`Variability`],
//! [`Lookup`] and the [`declare_params!`] macro) are what the physics in
//! `model/` may use; [`ParamReader`] turns declarations and a description
//! file into registry variables (units converted to SI, ranges checked).

use serde::Serialize;

use crate::description::{Description, DescriptionError, DescriptionErrors, ParamEntry};
use crate::registry::{Start, VarSpec, VarType};
use crate::units;

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// Where a parameter value comes from. Every physical parameter carries one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Provenance {
    /// Taken from the thesis text.
    Thesis,
    /// Taken from a manufacturer catalogue.
    Catalogue,
    /// Computed from other values by a stated rule.
    Derived,
    /// A representative value chosen without data; replace with real data.
    Assumed,
}

impl Provenance {
    pub fn as_str(self) -> &'static str {
        match self {
            Provenance::Thesis => "thesis",
            Provenance::Catalogue => "catalogue",
            Provenance::Derived => "derived",
            Provenance::Assumed => "assumed",
        }
    }
}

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

/// Parameter values by name during construction (never on the per-step
/// path: a lookup hashes the name).
pub trait Lookup {
    /// The SI value of a parameter (integer parameters as f64).
    fn get(&self, name: &str) -> f64;
}

/// Declares a set of real parameters once: each entry gives the struct
/// field, the parameter's name (after a prefix given at use), SI unit,
/// parameter-sheet group, description and the [`ParamSpec`] builder calls
/// (range, default with provenance, ...). It generates the struct (one `f64`
/// field per parameter, documented with the description and unit) and
///
/// - `specs(prefix, args..) -> Vec<ParamSpec>`: the specifications, in
///   declaration order, names prefixed with `prefix`;
/// - `read(lookup, prefix) -> Self`: the values by the same names,
///
/// so the spec list and the reader cannot disagree on a name or miss one.
/// An entry `field: Other(args);` nests another set (same prefix, its
/// specs at that place in the order). The struct may take arguments used
/// in the entries (a group name, a default).
///
/// ```ignore
/// declare_params! {
///     /// Fluid of the metering edges.
///     pub struct Fluid(group: &'static str) {
///         cd: "fluid.Cd", "1", group, "Discharge coefficient" .range(0.1, 1.0);
///     }
/// }
/// ```
macro_rules! declare_params {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident $( ( $($arg:ident : $argty:ty),* $(,)? ) )? {
            $($body:tt)*
        }
    ) => {
        $crate::params::declare_params!(@munch
            [$(#[$meta])*] $vis $name [$($($arg : $argty),*)?] [prefix lookup specs]
            [] [] []
            $($body)*
        );
    };
    // One parameter.
    (@munch $meta:tt $vis:vis $name:ident $args:tt [$prefix:ident $l:ident $v:ident]
        [$($fields:tt)*] [$($specs:tt)*] [$($reads:tt)*]
        $field:ident : $pname:literal, $unit:literal, $group:expr, $desc:literal
            $(. $m:ident ( $($a:expr),* ))* ;
        $($rest:tt)*
    ) => {
        $crate::params::declare_params!(@munch $meta $vis $name $args [$prefix $l $v]
            [$($fields)*
                #[doc = concat!("`", $pname, "`: ", $desc, " [", $unit, "].")]
                pub $field: f64,
            ]
            [$($specs)*
                $v.push(
                    $crate::params::ParamSpec::new(
                        &format!("{}{}", $prefix, $pname), $unit, $group, $desc,
                    )
                    $(.$m($($a),*))*
                );
            ]
            [$($reads)* $field: $l.get(&format!("{}{}", $prefix, $pname)),]
            $($rest)*
        );
    };
    // A nested set.
    (@munch $meta:tt $vis:vis $name:ident $args:tt [$prefix:ident $l:ident $v:ident]
        [$($fields:tt)*] [$($specs:tt)*] [$($reads:tt)*]
        $field:ident : $ty:ident ( $($a:expr),* ) ;
        $($rest:tt)*
    ) => {
        $crate::params::declare_params!(@munch $meta $vis $name $args [$prefix $l $v]
            [$($fields)* #[doc = concat!("The [`", stringify!($ty), "`] parameters.")] pub $field: $ty,]
            [$($specs)* $v.extend($ty::specs($prefix $(, $a)*));]
            [$($reads)* $field: $ty::read($l, $prefix),]
            $($rest)*
        );
    };
    (@munch [$(#[$meta:meta])*] $vis:vis $name:ident [$($arg:ident : $argty:ty),*]
        [$prefix:ident $l:ident $v:ident] [$($fields:tt)*] [$($specs:tt)*] [$($reads:tt)*]
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq)]
        $vis struct $name {
            $($fields)*
        }

        impl $name {
            /// The parameter specifications in declaration order, names
            /// prefixed with `prefix`.
            #[allow(clippy::vec_init_then_push)]
            pub fn specs($prefix: &str $(, $arg: $argty)*) -> Vec<$crate::params::ParamSpec> {
                let mut $v = Vec::new();
                $($specs)*
                $v
            }

            /// The values by the declared names, prefixed with `prefix`.
            pub fn read($l: &dyn $crate::params::Lookup, $prefix: &str) -> Self {
                $name { $($reads)* }
            }
        }
    };
}
pub(crate) use declare_params;

/// Parameter names that were replaced, with what replaces them (the error a
/// description file using an old name gets).
pub const REPLACED: &[(&str, &str)] = &[
    ("chamber.bulk_modulus", "give the oil's bulk modulus as fluid.K_oil (the fluid model adds free air: fluid.air_ratio, fluid.p_air_ref, fluid.n_air, fluid.p_release)"),
    ("chamber.p_knee", "the knee law K (1 - exp(-p/p_knee)) is replaced by the free-air model: give fluid.air_ratio (free air at fluid.p_air_ref) and fluid.p_release (void below it), or leave them to their defaults"),
    ("chamber.rho", "give the oil density as fluid.rho"),
    ("volume.bulk_modulus", "give the oil's bulk modulus as fluid.K_oil (the fluid model adds free air: fluid.air_ratio, fluid.p_air_ref, fluid.n_air, fluid.p_release)"),
    ("volume.p_knee", "the knee law K (1 - exp(-p/p_knee)) is replaced by the free-air model: give fluid.air_ratio (free air at fluid.p_air_ref) and fluid.p_release (void below it), or leave them to their defaults"),
];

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

    /// Parameters in the file that no module asked for (typos, wrong module,
    /// a name that was replaced: [`REPLACED`]).
    pub fn check_unused(&mut self) {
        let mut known = self.used.clone();
        known.sort();
        known.dedup();
        for k in self.desc.parameters.keys() {
            if self.used.iter().any(|u| u == k) {
                continue;
            }
            if let Some((_, by)) = REPLACED.iter().find(|(old, _)| old == k) {
                self.errors.push(DescriptionError::BadParameter {
                    name: k.clone(),
                    problem: format!("this parameter was replaced: {by}"),
                });
                continue;
            }
            self.errors.push(DescriptionError::UnknownParameter {
                name: k.clone(),
                close: crate::suggest::close_matches(k, &known),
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

    /// The problems found, in the order they were found.
    pub fn into_errors(self) -> Vec<DescriptionError> {
        self.errors
    }

    /// Ok if no problem was found.
    pub fn finish(self) -> Result<(), DescriptionErrors> {
        if self.errors.is_empty() {
            Ok(())
        } else {
            Err(DescriptionErrors(self.errors))
        }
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
