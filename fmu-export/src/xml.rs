//! `modelDescription.xml` (FMI 2.0 Co-Simulation) written from the registry.
//!
//! The writer refuses a registry that would give an invalid description
//! (a start value on a `calculated` variable, `initial` on an input, a start
//! value outside its range, an undeclared display unit, ...), so a modelling
//! mistake stops the build with a message naming the variable instead of
//! shipping an FMU that importers reject or misread.

use std::collections::{BTreeSet, HashMap};
use std::io;

use axial_piston_fmu::description::Description;
use axial_piston_fmu::registry::{
    Causality, Initial, Registry, Start, VarType, Variability, Variable,
};
use axial_piston_fmu::slave::Category;
use axial_piston_fmu::units::Unit;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use crate::fmt::{clean_text, fmt_int_bound, fmt_real};

/// `author` of every FMU.
const AUTHOR: &str = "the axial-piston-fmu contributors";
/// `copyright` of every FMU: a fixed text, so builds stay byte-reproducible
/// (no build date).
const COPYRIGHT: &str = "Copyright (c) 2026 the axial-piston-fmu contributors";

/// Name of the tool written into `generationTool`.
pub fn generation_tool() -> String {
    format!("axial-piston-fmu {}", env!("CARGO_PKG_VERSION"))
}

/// Names of the base-unit exponents, in the order of [`Unit::base`].
const BASE_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// The FMI 2.0 `modelDescription.xml` of the FMU built from `desc`, whose
/// variables are `registry` and whose GUID is `guid`.
///
/// Deterministic: the same inputs give the same bytes (no generation date).
/// Errors name the variable at fault.
pub fn model_description_xml(
    desc: &Description,
    registry: &Registry,
    guid: &str,
) -> Result<String, String> {
    let vars = ordered_variables(registry)?;
    for v in &vars {
        check_variable(v, registry)?;
    }
    let mut w = Xml::new();
    w.write(desc, registry, guid, &vars)
        .map_err(|e| format!("writing XML: {e}"))?;
    let mut bytes = w.0.into_inner();
    bytes.push(b'\n');
    String::from_utf8(bytes).map_err(|e| format!("internal: XML is not UTF-8: {e}"))
}

/// Variables sorted by value reference; duplicate references are an error.
fn ordered_variables(registry: &Registry) -> Result<Vec<&Variable>, String> {
    let mut vars: Vec<&Variable> = registry.variables.iter().collect();
    vars.sort_by_key(|v| v.value_reference);
    for pair in vars.windows(2) {
        if pair[0].value_reference == pair[1].value_reference {
            return Err(format!(
                "variables '{}' and '{}' share value reference {}",
                pair[0].name, pair[1].name, pair[0].value_reference
            ));
        }
    }
    Ok(vars)
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
        VarType::Enumeration(_) => "Enumeration",
    }
}

/// The FMI 2.0 rules on one variable that importers (and `fmpy validate`) check.
fn check_variable(v: &Variable, registry: &Registry) -> Result<(), String> {
    check_kind(v)?;
    check_start_and_range(v)?;
    check_units(v)?;
    check_enumeration_and_dependencies(v, registry)
}

/// Name, causality with variability, and whether a start value is needed.
fn check_kind(v: &Variable) -> Result<(), String> {
    let err = |msg: String| Err(format!("variable '{}': {msg}", v.name));
    if v.name.is_empty() || v.name.chars().any(|c| c.is_control()) {
        return err("the name is empty or contains control characters".into());
    }
    use Causality as C;
    use Variability as V;
    let legal = matches!(
        (v.causality, v.variability),
        (C::Parameter, V::Fixed | V::Tunable)
            | (C::CalculatedParameter, V::Fixed | V::Tunable)
            | (C::Input, V::Discrete | V::Continuous)
            | (C::Output, V::Constant | V::Discrete | V::Continuous)
            | (C::Local, _)
    );
    if !legal {
        return err(format!(
            "causality '{}' with variability '{}' is not allowed by FMI 2.0",
            v.causality.as_str(),
            v.variability.as_str()
        ));
    }
    if v.var_type != VarType::Real && v.variability == V::Continuous {
        return err(format!(
            "a {} variable cannot be continuous",
            type_name(v.var_type)
        ));
    }
    if v.causality == C::Input && v.initial.is_some() {
        return err("an input must not declare 'initial'".into());
    }
    let needs_start =
        v.causality == C::Input || matches!(v.initial, Some(Initial::Exact | Initial::Approx));
    let effective_initial = v.effective_initial();
    if needs_start && v.start.is_none() {
        return err("needs a start value (input, or initial exact/approx)".into());
    }
    if matches!(effective_initial, Some(Initial::Exact)) && v.start.is_none() {
        return err("needs a start value (initial is exact)".into());
    }
    if effective_initial == Some(Initial::Calculated) && v.start.is_some() {
        return err("has a start value but is calculated".into());
    }
    if v.causality == C::Parameter && v.initial == Some(Initial::Calculated) {
        return err("a parameter cannot be calculated".into());
    }
    if v.causality == C::CalculatedParameter && v.initial == Some(Initial::Exact) {
        return err("a calculatedParameter cannot have initial exact".into());
    }
    Ok(())
}

/// The start value matches the type and lies in the range; the range is sane.
fn check_start_and_range(v: &Variable) -> Result<(), String> {
    let err = |msg: String| Err(format!("variable '{}': {msg}", v.name));
    match (&v.start, v.var_type) {
        (None, _) => {}
        (Some(Start::Real(x)), VarType::Real) => {
            if !x.is_finite() {
                return err(format!("start value {x} is not finite"));
            }
        }
        (Some(Start::Integer(_)), VarType::Integer | VarType::Enumeration(_)) => {}
        (Some(Start::Boolean(_)), VarType::Boolean) => {}
        (Some(Start::String(s)), VarType::String) => {
            if s.chars().any(|c| c.is_control() && c != '\n' && c != '\t') {
                return err("start string contains control characters".into());
            }
        }
        (Some(s), t) => {
            return err(format!(
                "start value {s:?} does not match type {}",
                type_name(t)
            ))
        }
    }
    // range
    if let (Some(lo), Some(hi)) = (v.min, v.max) {
        if lo > hi {
            return err(format!("min {lo} is above max {hi}"));
        }
    }
    let start_num = match v.start {
        Some(Start::Real(x)) => Some(x),
        Some(Start::Integer(i)) => Some(f64::from(i)),
        _ => None,
    };
    if let Some(x) = start_num {
        if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
            return err(format!(
                "start value {x} is outside its range {} .. {}",
                v.min.map_or("-inf".into(), |m| m.to_string()),
                v.max.map_or("inf".into(), |m| m.to_string())
            ));
        }
    }
    if v.min.is_some_and(f64::is_nan) || v.max.is_some_and(f64::is_nan) {
        return err("min or max is NaN".into());
    }
    Ok(())
}

/// A Real's unit and display unit are known and belong together; other
/// types have none.
fn check_units(v: &Variable) -> Result<(), String> {
    let err = |msg: String| Err(format!("variable '{}': {msg}", v.name));
    match v.var_type {
        VarType::Real => {
            if let Some(u) = v.unit {
                let unit = axial_piston_fmu::units::lookup(u)
                    .ok_or_else(|| format!("variable '{}': unknown unit '{u}'", v.name))?;
                if let Some(d) = v.display_unit {
                    if !unit.displays.iter().any(|x| x.name == d) {
                        let allowed: Vec<&str> = unit.displays.iter().map(|x| x.name).collect();
                        return err(format!(
                            "display unit '{d}' is not a display unit of '{u}' (declared: {})",
                            if allowed.is_empty() {
                                "none".into()
                            } else {
                                allowed.join(", ")
                            }
                        ));
                    }
                }
            } else if v.display_unit.is_some() {
                return err("has a display unit but no unit".into());
            }
        }
        _ => {
            if v.unit.is_some() || v.display_unit.is_some() {
                return err(format!(
                    "a {} variable cannot have a unit",
                    type_name(v.var_type)
                ));
            }
        }
    }
    Ok(())
}

/// An enumeration's type and start item exist; only outputs declare
/// dependencies, and those on inputs.
fn check_enumeration_and_dependencies(v: &Variable, registry: &Registry) -> Result<(), String> {
    let err = |msg: String| Err(format!("variable '{}': {msg}", v.name));
    if let VarType::Enumeration(i) = v.var_type {
        let et = registry.enum_types.get(i).ok_or_else(|| {
            format!(
                "variable '{}': enumeration type #{i} does not exist",
                v.name
            )
        })?;
        if let Some(Start::Integer(s)) = v.start {
            if s < 1 || s as usize > et.items.len() {
                return err(format!(
                    "start value {s} is not an item of enumeration '{}' (1 .. {})",
                    et.name,
                    et.items.len()
                ));
            }
        }
    }
    if !(v.depends_on.is_empty() && v.initial_depends_on.is_empty())
        && v.causality != Causality::Output
    {
        return err("only outputs can declare dependencies".into());
    }
    for d in v.depends_on.iter().chain(&v.initial_depends_on) {
        if registry.by_name(d).map(|x| x.causality) != Some(Causality::Input) {
            return err(format!("depends on '{d}', which is not an input"));
        }
    }
    Ok(())
}

/// Thin wrapper over the quick-xml writer with the helpers this file needs.
struct Xml(Writer<Vec<u8>>);

type Attrs<'a> = Vec<(&'a str, String)>;

impl Xml {
    fn new() -> Xml {
        Xml(Writer::new_with_indent(Vec::new(), b' ', 2))
    }

    fn elem(name: &str, attrs: &Attrs) -> BytesStart<'static> {
        let mut e = BytesStart::new(name.to_string());
        for (k, v) in attrs {
            e.push_attribute((*k, v.as_str()));
        }
        e
    }

    fn start(&mut self, name: &str, attrs: Attrs) -> io::Result<()> {
        self.0.write_event(Event::Start(Self::elem(name, &attrs)))
    }

    fn empty(&mut self, name: &str, attrs: Attrs) -> io::Result<()> {
        self.0.write_event(Event::Empty(Self::elem(name, &attrs)))
    }

    fn end(&mut self, name: &str) -> io::Result<()> {
        self.0
            .write_event(Event::End(BytesEnd::new(name.to_string())))
    }

    fn write(
        &mut self,
        desc: &Description,
        reg: &Registry,
        guid: &str,
        vars: &[&Variable],
    ) -> io::Result<()> {
        self.0
            .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        let model_name = if desc.title.trim().is_empty() {
            desc.model_identifier.clone()
        } else {
            clean_text(&desc.title)
        };
        let mut root: Attrs = vec![
            ("fmiVersion", "2.0".into()),
            ("modelName", model_name),
            ("guid", guid.to_string()),
        ];
        if !desc.description.trim().is_empty() {
            root.push(("description", clean_text(&desc.description)));
        }
        root.push(("author", AUTHOR.into()));
        root.push(("version", env!("CARGO_PKG_VERSION").into()));
        root.push(("copyright", COPYRIGHT.into()));
        root.push(("license", env!("CARGO_PKG_LICENSE").into()));
        root.push(("generationTool", generation_tool()));
        root.push(("variableNamingConvention", "structured".into()));
        root.push(("numberOfEventIndicators", "0".into()));
        self.start("fmiModelDescription", root)?;

        self.empty(
            "CoSimulation",
            vec![
                ("modelIdentifier", desc.model_identifier.clone()),
                ("needsExecutionTool", "false".into()),
                ("canHandleVariableCommunicationStepSize", "true".into()),
                ("canInterpolateInputs", "false".into()),
                ("maxOutputDerivativeOrder", "0".into()),
                ("canRunAsynchronuously", "false".into()),
                ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
                ("canNotUseMemoryManagementFunctions", "true".into()),
                ("canGetAndSetFMUstate", "true".into()),
                ("canSerializeFMUstate", "true".into()),
                ("providesDirectionalDerivative", "false".into()),
            ],
        )?;

        let units = reg.units_used();
        if !units.is_empty() {
            self.start("UnitDefinitions", vec![])?;
            for u in units {
                self.unit(u)?;
            }
            self.end("UnitDefinitions")?;
        }

        if !reg.enum_types.is_empty() {
            self.start("TypeDefinitions", vec![])?;
            for et in &reg.enum_types {
                let mut a: Attrs = vec![("name", et.name.clone())];
                if !et.description.is_empty() {
                    a.push(("description", clean_text(&et.description)));
                }
                self.start("SimpleType", a)?;
                self.start("Enumeration", vec![])?;
                for (i, (name, d)) in et.items.iter().enumerate() {
                    let mut a: Attrs = vec![("name", name.clone()), ("value", (i + 1).to_string())];
                    if !d.is_empty() {
                        a.push(("description", clean_text(d)));
                    }
                    self.empty("Item", a)?;
                }
                self.end("Enumeration")?;
                self.end("SimpleType")?;
            }
            self.end("TypeDefinitions")?;
        }

        self.start("LogCategories", vec![])?;
        for c in Category::ALL {
            self.empty(
                "Category",
                vec![
                    ("name", c.name().into()),
                    ("description", c.description().into()),
                ],
            )?;
        }
        self.end("LogCategories")?;

        if let Some(de) = &desc.default_experiment {
            self.empty(
                "DefaultExperiment",
                vec![
                    ("startTime", fmt_real(de.start_time)),
                    ("stopTime", fmt_real(de.stop_time)),
                    ("tolerance", fmt_real(de.tolerance)),
                    ("stepSize", fmt_real(de.step_size)),
                ],
            )?;
        }

        self.start("ModelVariables", vec![])?;
        for (i, v) in vars.iter().enumerate() {
            self.0
                .write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
                    " Index {} ",
                    i + 1
                ))))?;
            self.variable(v, reg)?;
        }
        self.end("ModelVariables")?;

        self.model_structure(reg, vars)?;
        self.end("fmiModelDescription")
    }

    fn unit(&mut self, u: &Unit) -> io::Result<()> {
        self.start("Unit", vec![("name", u.name.into())])?;
        let base: Attrs = BASE_NAMES
            .iter()
            .zip(u.base.iter())
            .filter(|(_, &e)| e != 0)
            .map(|(n, e)| (*n, e.to_string()))
            .collect();
        self.empty("BaseUnit", base)?;
        for d in u.displays {
            let mut a: Attrs = vec![("name", d.name.into()), ("factor", fmt_real(d.factor))];
            if d.offset != 0.0 {
                a.push(("offset", fmt_real(d.offset)));
            }
            self.empty("DisplayUnit", a)?;
        }
        self.end("Unit")
    }

    fn variable(&mut self, v: &Variable, reg: &Registry) -> io::Result<()> {
        let mut a: Attrs = vec![
            ("name", v.name.clone()),
            ("valueReference", v.value_reference.to_string()),
        ];
        if !v.description.is_empty() {
            a.push(("description", clean_text(&v.description)));
        }
        a.push(("causality", v.causality.as_str().into()));
        a.push(("variability", v.variability.as_str().into()));
        if let Some(i) = v.initial {
            if v.causality != Causality::Input {
                a.push(("initial", i.as_str().into()));
            }
        }
        self.start("ScalarVariable", a)?;
        let mut t: Attrs = Vec::new();
        match v.var_type {
            VarType::Real => {
                if let Some(u) = v.unit {
                    t.push(("unit", u.into()));
                }
                if let Some(d) = v.display_unit {
                    t.push(("displayUnit", d.into()));
                }
                if let Some(Start::Real(x)) = v.start {
                    t.push(("start", fmt_real(x)));
                }
                if let Some(m) = v.min.filter(|m| m.is_finite()) {
                    t.push(("min", fmt_real(m)));
                }
                if let Some(m) = v.max.filter(|m| m.is_finite()) {
                    t.push(("max", fmt_real(m)));
                }
            }
            VarType::Integer | VarType::Enumeration(_) => {
                if let VarType::Enumeration(i) = v.var_type {
                    // checked in check_variable
                    if let Some(et) = reg.enum_types.get(i) {
                        t.push(("declaredType", et.name.clone()));
                    }
                }
                if let Some(Start::Integer(x)) = v.start {
                    t.push(("start", x.to_string()));
                }
                if let Some(m) = v.min.and_then(|m| fmt_int_bound(m, true)) {
                    t.push(("min", m));
                }
                if let Some(m) = v.max.and_then(|m| fmt_int_bound(m, false)) {
                    t.push(("max", m));
                }
            }
            VarType::Boolean => {
                if let Some(Start::Boolean(b)) = v.start {
                    t.push(("start", b.to_string()));
                }
            }
            VarType::String => {
                if let Some(Start::String(s)) = &v.start {
                    t.push(("start", s.clone()));
                }
            }
        }
        self.empty(type_name(v.var_type), t)?;
        self.end("ScalarVariable")
    }

    fn model_structure(&mut self, registry: &Registry, vars: &[&Variable]) -> io::Result<()> {
        // 1-based ScalarVariable index by name
        let index: HashMap<&str, usize> = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.as_str(), i + 1))
            .collect();
        let list = |set: &BTreeSet<usize>| {
            set.iter()
                .map(|i| i.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        };
        let input_deps = |v: &Variable| -> BTreeSet<usize> {
            v.depends_on
                .iter()
                .filter_map(|n| index.get(n.as_str()).copied())
                .collect()
        };
        self.start("ModelStructure", vec![])?;
        let outputs: Vec<(usize, &&Variable)> = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .collect();
        if !outputs.is_empty() {
            self.start("Outputs", vec![])?;
            for (i, v) in &outputs {
                self.empty(
                    "Unknown",
                    vec![
                        ("index", (i + 1).to_string()),
                        ("dependencies", list(&input_deps(v))),
                    ],
                )?;
            }
            self.end("Outputs")?;
        }
        // Knowns in initialization mode and what each initial unknown
        // depends on: the registry's list, in its variable indices.
        let initial_unknowns = registry.initial_unknowns();
        if !initial_unknowns.is_empty() {
            let xml_index = |i: usize| index.get(registry.variables[i].name.as_str()).copied();
            // in ascending index order, as FMI 2.0 asks
            let mut rows: Vec<(usize, BTreeSet<usize>)> = initial_unknowns
                .iter()
                .filter_map(|(i, deps)| {
                    let deps = deps.iter().filter_map(|&d| xml_index(d)).collect();
                    Some((xml_index(*i)?, deps))
                })
                .collect();
            rows.sort_by_key(|r| r.0);
            self.start("InitialUnknowns", vec![])?;
            for (at, deps) in &rows {
                self.empty(
                    "Unknown",
                    vec![("index", at.to_string()), ("dependencies", list(deps))],
                )?;
            }
            self.end("InitialUnknowns")?;
        }
        self.end("ModelStructure")
    }
}
