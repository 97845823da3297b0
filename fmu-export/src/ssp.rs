//! System studies as SSP 1.0 files: a study description (`studies/*.json`)
//! names FMU instances, the connections between them, the signals that
//! drive them and the parameter values; [`write_ssp`] checks all of it
//! against the FMUs' variable registries and writes `<name>.ssp` (the
//! `SystemStructure.ssd`, the FMUs under `resources/`).
//!
//! The SSP stands on its own, so any SSP 1.0 master reproduces the study
//! from it alone:
//! - each study signal (`inputs`) becomes an instance of the signal-source
//!   FMU ([`SIGNAL_SOURCE`]) named after it, its table in that instance's
//!   parameter bindings, its output `y` connected to the inputs it drives
//!   (no system-level connectors for the master to feed);
//! - parameter values are bound on each component (its own
//!   `ParameterBindings`, names without the instance prefix);
//! - module choices (`instance.module.*`) are not bound: the SSP carries a
//!   study variant of that instance's FMU with them as its own start values
//!   ([`crate::ssp_variant`]), since C++ masters refuse `ssv:Enumeration`
//!   or ignore FMI Enumeration variables; any other Enumeration parameter
//!   is written as `ssv:Enumeration` with the item name and its type
//!   declared in `ssd:Enumerations`;
//! - the documented communication step (SSP 1.0 has no attribute for it) and
//!   the recommended Gauss-Seidel order go in an `ssc:Annotation` of type
//!   [`EXPERIMENT_ANNOTATION`] inside `ssd:DefaultExperiment`, and the step
//!   once more in libcosim's `com.opensimulationplatform` annotation.
//!
//! Connections carry no gains or transformations (fmpy's SSP runner would
//! ignore them): flows enter a volume at `Q_in_k` or leave it at `Q_out_k`,
//! so every source connects as it is named.

use std::collections::BTreeMap;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use axial_piston_fmu::components::signal_source::{self, MAX_POINTS};
use axial_piston_fmu::registry::{Causality, Registry, Store, VarType, Variable};
use axial_piston_fmu::suggest::did_you_mean;
use serde::Deserialize;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, System, ZipWriter};

use crate::fmt::fmt_real;
use crate::pack::write_atomically;

/// Model identifier of the signal-source FMU that carries a study signal.
pub const SIGNAL_SOURCE: &str = "SignalSource";

/// `type` of the `ssc:Annotation` in `ssd:DefaultExperiment` that holds the
/// documented communication step and the recommended orchestration.
pub const EXPERIMENT_ANNOTATION: &str = "org.axial-piston-fmus.experiment";

/// XML namespace of the element inside that annotation.
pub const EXPERIMENT_NS: &str = "urn:axial-piston-fmus:ssp-experiment:1";

/// XML namespace of the Open Simulation Platform's SSP annotations
/// (`com.opensimulationplatform`: the fixed step for libcosim).
pub const OSP_NS: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// A study signal: shipped as a signal-source instance named after it.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyInput {
    /// SI unit of the signal.
    pub unit: String,
    #[serde(default)]
    pub description: String,
    /// Component inputs it drives, `instance.variable`.
    pub to: Vec<String>,
    /// Time-value points of the signal (piecewise linear; a repeated time is
    /// a step, placed on a communication point of the documented step), at
    /// most [`MAX_POINTS`].
    pub signal: Vec<[f64; 2]>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyExperiment {
    #[serde(default)]
    pub start_time: f64,
    pub stop_time: f64,
    /// Documented communication step [s].
    pub step_size: f64,
    /// Recommended Gauss-Seidel order of the instances (each steps with the
    /// outputs of those before it at the end of the step); written into the
    /// SSP's experiment annotation. Empty: none recommended.
    #[serde(default)]
    pub gauss_seidel_order: Vec<String>,
}

/// A study description file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Study {
    pub name: String,
    #[serde(default)]
    pub title: String,
    #[serde(default)]
    pub description: String,
    /// Instance name -> FMU model identifier.
    pub components: BTreeMap<String, String>,
    #[serde(default)]
    pub inputs: BTreeMap<String, StudyInput>,
    /// `src_instance.output -> dst_instance.input`.
    pub connections: Vec<String>,
    /// `instance.variable` -> value (SI; integers and enumeration items as
    /// numbers).
    #[serde(default)]
    pub parameters: BTreeMap<String, f64>,
    /// Variables the study's script records and plots (`instance.variable`).
    #[serde(default)]
    pub record: Vec<String>,
    pub default_experiment: StudyExperiment,
}

/// One checked connection.
#[derive(Debug, Clone)]
struct Link {
    src: (String, String),
    dst: (String, String),
}

fn split<'a>(r: &'a str, file: &Path, what: &str) -> Result<(&'a str, &'a str), String> {
    r.split_once('.')
        .filter(|(a, b)| !a.is_empty() && !b.is_empty())
        .ok_or_else(|| {
            format!(
                "{}: {what} '{r}': expected instance.variable",
                file.display()
            )
        })
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Read and check a study file against the registries of its FMUs
/// (`registries`: model identifier -> registry). Returns the study and its
/// links; every error names the file and the entry.
fn check(
    path: &Path,
    registries: &BTreeMap<String, Registry>,
) -> Result<(Study, Vec<Link>), String> {
    let text =
        fs::read_to_string(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    let mut study: Study =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let signal_errors = signals_as_components(&mut study);
    let mut c = Checker {
        path,
        study: &study,
        registries,
        errors: Vec::new(),
        links: Vec::new(),
        fed: BTreeMap::new(),
    };
    c.errors.extend(signal_errors);
    c.connections();
    c.parameters();
    c.records();
    let e = &study.default_experiment;
    if !(e.step_size > 0.0 && e.stop_time > e.start_time) {
        c.errors
            .push("default_experiment: need step_size > 0 and stop_time > start_time".into());
    }
    for i in &e.gauss_seidel_order {
        if !study.components.contains_key(i) {
            c.errors.push(format!(
                "default_experiment.gauss_seidel_order: no component instance '{i}'"
            ));
        }
    }
    if !e.gauss_seidel_order.is_empty() && e.gauss_seidel_order.len() != study.components.len() {
        c.errors.push(format!(
            "default_experiment.gauss_seidel_order: name every instance once ({} of {})",
            e.gauss_seidel_order.len(),
            study.components.len()
        ));
    }
    let Checker { errors, links, .. } = c;
    if errors.is_empty() {
        Ok((study, links))
    } else {
        Err(errors
            .iter()
            .map(|m| format!("{}: {m}", path.display()))
            .collect::<Vec<_>>()
            .join("\n"))
    }
}

/// The checks of one study: every error is collected (a user sees all the
/// problems of a file at once), every good connection becomes a link.
struct Checker<'a> {
    path: &'a Path,
    study: &'a Study,
    registries: &'a BTreeMap<String, Registry>,
    errors: Vec<String>,
    links: Vec<Link>,
    /// Input -> what feeds it: SSP adds no signals, so an input is fed once.
    fed: BTreeMap<String, String>,
}

impl<'a> Checker<'a> {
    /// The registry of a component instance.
    fn reg_of(&self, inst: &str) -> Result<&'a Registry, String> {
        let study = self.study;
        let id = study.components.get(inst).ok_or_else(|| {
            format!(
                "no component instance '{inst}' (instances: {})",
                study
                    .components
                    .keys()
                    .cloned()
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })?;
        self.registries.get(id).ok_or_else(|| {
            format!("component '{inst}': no FMU with model identifier '{id}' in the library")
        })
    }

    fn feed(&mut self, dst: &str, src: &str) {
        if let Some(prev) = self.fed.insert(dst.to_string(), src.to_string()) {
            self.errors.push(format!(
                "input '{dst}' is fed twice ({prev} and {src}); SSP adds no signals: use a second input"
            ));
        }
    }

    /// The variable `r` (`instance.variable`, the `end` of a connection),
    /// if it is a Real of `causality`. Its errors start with `at_type` when
    /// it is not such a Real, with `at` otherwise.
    fn port(
        &mut self,
        r: &str,
        end: &str,
        causality: Causality,
        (at, at_type): (&str, &str),
    ) -> Option<(String, String)> {
        let (i, v) = match split(r, self.path, end) {
            Ok(x) => x,
            Err(e) => {
                self.errors.push(e);
                return None;
            }
        };
        let err = match self.reg_of(i) {
            Ok(reg) => match reg.by_name(v) {
                Some(var) if var.causality == causality && var.var_type.store() == Store::Real => {
                    return Some((i.to_string(), v.to_string()));
                }
                Some(_) => format!("{at_type}'{r}' is not a Real {}", causality.as_str()),
                None => format!(
                    "{at}{}",
                    no_variable(&self.study.components[i], reg, v, |x| {
                        x.causality == causality && x.var_type.store() == Store::Real
                    })
                ),
            },
            Err(e) => format!("{at}{e}"),
        };
        self.errors.push(err);
        None
    }

    /// A connection's end `r` (`instance.input`), if it is a Real input.
    fn dst(&mut self, r: &str) -> Option<(String, String)> {
        let at = format!("'{r}': ");
        self.port(r, "connection end", Causality::Input, (&at, ""))
    }

    /// The start `a` (`instance.output`) of connection `c`, if it is a Real
    /// output.
    fn src(&mut self, c: &str, a: &str) -> Option<(String, String)> {
        let at = format!("connection '{c}': ");
        self.port(a, "connection start", Causality::Output, (&at, &at))
    }

    fn connections(&mut self) {
        for c in &self.study.connections {
            let Some((a, b)) = c.split_once("->") else {
                self.errors.push(format!(
                    "connection '{c}': expected 'instance.output -> instance.input'"
                ));
                continue;
            };
            let (a, b) = (a.trim(), b.trim());
            let src = self.src(c, a);
            let dst = self.dst(b);
            if let (Some(s), Some(d)) = (src, dst) {
                self.feed(b, a);
                self.links.push(Link { src: s, dst: d });
            }
        }
    }

    /// Parameter values: of parameters or inputs, whole for integers, finite.
    fn parameters(&mut self) {
        for (name, value) in &self.study.parameters {
            let r = split(name, self.path, "parameter").and_then(|(i, v)| {
                let reg = self.reg_of(i)?;
                let var = reg.by_name(v).ok_or_else(|| {
                    no_variable(&self.study.components[i], reg, v, |x| {
                        matches!(x.causality, Causality::Parameter | Causality::Input)
                    })
                })?;
                if !matches!(var.causality, Causality::Parameter | Causality::Input) {
                    return Err(format!(
                        "'{v}' is a {}: only parameters and input start values can be set",
                        var.causality.as_str()
                    ));
                }
                if var.var_type.store() == Store::Integer && value.fract() != 0.0 {
                    return Err(format!("'{v}' is an integer; {value} is not"));
                }
                if let VarType::Enumeration(e) = var.var_type {
                    let items = reg
                        .enum_types
                        .get(e)
                        .map(|t| t.items.as_slice())
                        .unwrap_or(&[]);
                    if enum_item(items, *value).is_none() {
                        return Err(format!(
                            "'{v}' is an Enumeration; {value} is none of its items ({})",
                            items
                                .iter()
                                .enumerate()
                                .map(|(k, (n, _))| format!("{} = {n}", k + 1))
                                .collect::<Vec<_>>()
                                .join(", ")
                        ));
                    }
                }
                if !value.is_finite() {
                    return Err("the value must be finite".into());
                }
                Ok(())
            });
            if let Err(e) = r {
                self.errors.push(format!("parameter '{name}': {e}"));
            }
        }
    }

    /// Recorded variables: Real outputs.
    fn records(&mut self) {
        for r in &self.study.record {
            let ok = split(r, self.path, "record").and_then(|(i, v)| {
                let reg = self.reg_of(i)?;
                match reg.by_name(v) {
                    Some(var)
                        if var.causality == Causality::Output
                            && var.var_type.store() == Store::Real =>
                    {
                        Ok(())
                    }
                    Some(_) => Err(format!("'{r}' is not a Real output")),
                    None => Err(no_variable(&self.study.components[i], reg, v, |x| {
                        x.causality == Causality::Output && x.var_type.store() == Store::Real
                    })),
                }
            });
            if let Err(e) = ok {
                self.errors.push(format!("record: {e}"));
            }
        }
    }
}

/// "`component` has no variable 'v'", with "did you mean" among the
/// variables that `fits` the place `v` was named in (an input for a
/// connection's end, an output for a record, ...).
fn no_variable(
    component: &str,
    reg: &Registry,
    v: &str,
    fits: impl Fn(&Variable) -> bool,
) -> String {
    let names: Vec<String> = reg
        .variables
        .iter()
        .filter(|x| fits(x))
        .map(|x| x.name.clone())
        .collect();
    format!(
        "{component} has no variable '{v}'{}",
        did_you_mean(v, &names)
    )
}

/// The item name of Enumeration value `value` (items numbered from 1).
fn enum_item(items: &[(String, String)], value: f64) -> Option<&str> {
    if value.fract() != 0.0 || value < 1.0 {
        return None;
    }
    items.get(value as usize - 1).map(|(n, _)| n.as_str())
}

/// Each study signal becomes a signal-source instance named after it: its
/// table as parameters, its output `y` connected to the inputs it drives.
/// `study.inputs` is emptied. Returns the errors of the signals.
fn signals_as_components(study: &mut Study) -> Vec<String> {
    let mut errors = Vec::new();
    let inputs = std::mem::take(&mut study.inputs);
    let e = &study.default_experiment;
    for (name, inp) in &inputs {
        if axial_piston_fmu::units::lookup(&inp.unit).is_none() {
            errors.push(format!("input '{name}': unknown unit '{}'", inp.unit));
        }
        if study.components.contains_key(name) {
            errors.push(format!(
                "input '{name}': its signal source would be an instance named '{name}', which is a component already"
            ));
            continue;
        }
        let n = inp.signal.len();
        if n == 0 || n > MAX_POINTS {
            errors.push(format!(
                "input '{name}': the signal has {n} points; a signal source takes 1 to {MAX_POINTS}"
            ));
            continue;
        }
        if inp.signal.windows(2).any(|w| w[1][0] < w[0][0]) {
            errors.push(format!(
                "input '{name}': the signal's times must not decrease"
            ));
        }
        for w in inp.signal.windows(2).filter(|w| w[0][0] == w[1][0]) {
            let k = (w[0][0] - e.start_time) / e.step_size;
            if e.step_size > 0.0 && (k - k.round()).abs() > 1e-6 {
                errors.push(format!(
                    "input '{name}': the step at t = {} s is not on a communication point of the documented step {} s",
                    w[0][0], e.step_size
                ));
            }
        }
        study
            .components
            .insert(name.clone(), SIGNAL_SOURCE.to_string());
        study
            .parameters
            .insert(format!("{name}.signal.n_points"), n as f64);
        for (k, [t, y]) in inp.signal.iter().enumerate() {
            let p = |v: String| format!("{name}.{v}");
            study
                .parameters
                .insert(p(signal_source::time_name(k + 1)), *t);
            study
                .parameters
                .insert(p(signal_source::value_name(k + 1)), *y);
        }
        for dst in &inp.to {
            study.connections.push(format!("{name}.y -> {dst}"));
        }
    }
    errors
}

/// The enumeration types the study's parameter values use: SSD name ->
/// items. A type is named as in its FMU; where two FMUs declare types of one
/// name with other items, the second is named `<modelIdentifier>.<type>`.
/// Returns them with a map (model identifier, enum index) -> SSD name.
type EnumDecls = (
    BTreeMap<String, Vec<String>>,
    BTreeMap<(String, usize), String>,
);

fn enumerations(study: &Study, registries: &BTreeMap<String, Registry>) -> EnumDecls {
    let mut decls: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut names = BTreeMap::new();
    for name in study.parameters.keys() {
        let Some((i, v)) = name.split_once('.') else {
            continue;
        };
        let Some(id) = study.components.get(i) else {
            continue;
        };
        let Some(reg) = registries.get(id) else {
            continue;
        };
        let Some(VarType::Enumeration(e)) = reg.by_name(v).map(|var| var.var_type) else {
            continue;
        };
        let Some(t) = reg.enum_types.get(e) else {
            continue;
        };
        if names.contains_key(&(id.clone(), e)) {
            continue;
        }
        let items: Vec<String> = t.items.iter().map(|(n, _)| n.clone()).collect();
        let ssd_name = match decls.get(&t.name) {
            Some(other) if *other != items => format!("{id}.{}", t.name),
            _ => t.name.clone(),
        };
        decls.insert(ssd_name.clone(), items);
        names.insert((id.clone(), e), ssd_name);
    }
    (decls, names)
}

/// `SystemStructure.ssd` of a checked study.
fn ssd(study: &Study, links: &[Link], registries: &BTreeMap<String, Registry>) -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{}\" \
         generationTool=\"axial-piston-fmu {}\">\n",
        esc(&study.name),
        env!("CARGO_PKG_VERSION")
    ));
    x.push_str(&format!(
        "  <ssd:System name=\"{}\" description=\"{}\">\n",
        esc(&study.name),
        esc(if study.title.is_empty() {
            &study.description
        } else {
            &study.title
        })
    ));
    let (decls, enum_names) = enumerations(study, registries);
    elements(&mut x, study, links, registries, &enum_names);
    x.push_str("    <ssd:Connections>\n");
    for l in links {
        x.push_str(&format!(
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>\n",
            esc(&l.src.0),
            esc(&l.src.1),
            esc(&l.dst.0),
            esc(&l.dst.1)
        ));
    }
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    if !decls.is_empty() {
        x.push_str("  <ssd:Enumerations>\n");
        for (name, items) in &decls {
            x.push_str(&format!("    <ssc:Enumeration name=\"{}\">\n", esc(name)));
            for (k, item) in items.iter().enumerate() {
                x.push_str(&format!(
                    "      <ssc:Item name=\"{}\" value=\"{}\"/>\n",
                    esc(item),
                    k + 1
                ));
            }
            x.push_str("    </ssc:Enumeration>\n");
        }
        x.push_str("  </ssd:Enumerations>\n");
    }
    let e = &study.default_experiment;
    x.push_str(&format!(
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">\n",
        fmt_real(e.start_time),
        fmt_real(e.stop_time)
    ));
    let order = if e.gauss_seidel_order.is_empty() {
        String::new()
    } else {
        format!(
            " gaussSeidelOrder=\"{}\"",
            esc(&e.gauss_seidel_order.join(" "))
        )
    };
    // ours, and the same step in the form libcosim (Open Simulation
    // Platform) reads: its parser matches the `osp:` prefix literally and
    // takes every child of osp:Algorithm for an algorithm, so the namespace
    // is declared on the annotation
    x.push_str(&format!(
        "    <ssd:Annotations>\n      <ssc:Annotation type=\"{EXPERIMENT_ANNOTATION}\">\n        \
         <apf:Experiment xmlns:apf=\"{EXPERIMENT_NS}\" stepSize=\"{h}\"{order}/>\n      \
         </ssc:Annotation>\n      <ssc:Annotation type=\"com.opensimulationplatform\" xmlns:osp=\"{OSP_NS}\">\n        \
         <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{h}\"/></osp:Algorithm>\n      \
         </ssc:Annotation>\n    </ssd:Annotations>\n",
        h = fmt_real(e.step_size)
    ));
    x.push_str("  </ssd:DefaultExperiment>\n");
    x.push_str("</ssd:SystemStructureDescription>\n");
    x
}

/// `<ssc:Real>` with the unit, if it has one.
fn real(u: Option<&str>) -> String {
    match u {
        Some(u) if u != "1" => format!("<ssc:Real unit=\"{}\"/>", esc(u)),
        _ => "<ssc:Real/>".to_string(),
    }
}

/// The parameter values of one component instance as its own inline
/// parameter set (names without the instance prefix). Every component's set
/// is named after the study: a master that applies a named set (Ecos) applies
/// it to all components at once, one that takes the first (libcosim) finds it.
fn parameter_bindings(
    x: &mut String,
    inst: &str,
    id: &str,
    study: &Study,
    registries: &BTreeMap<String, Registry>,
    enum_names: &BTreeMap<(String, usize), String>,
) {
    let prefix = format!("{inst}.");
    let mine: Vec<(&str, f64)> = study
        .parameters
        .iter()
        .filter_map(|(n, v)| n.strip_prefix(&prefix).map(|n| (n, *v)))
        .collect();
    if mine.is_empty() {
        return;
    }
    x.push_str("        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n");
    x.push_str(&format!(
        "              <ssv:ParameterSet version=\"1.0\" name=\"{}\">\n                <ssv:Parameters>\n",
        esc(&study.name)
    ));
    let reg = registries.get(id);
    for (v, value) in mine {
        let var = reg.and_then(|r| r.by_name(v));
        let val = match var.map(|var| var.var_type) {
            Some(VarType::Enumeration(e)) => {
                let items = reg
                    .and_then(|r| r.enum_types.get(e))
                    .map(|t| t.items.as_slice())
                    .unwrap_or(&[]);
                let item = enum_item(items, value).unwrap_or("");
                let name = enum_names
                    .get(&(id.to_string(), e))
                    .map(|n| format!(" name=\"{}\"", esc(n)))
                    .unwrap_or_default();
                format!("<ssv:Enumeration value=\"{}\"{name}/>", esc(item))
            }
            Some(VarType::Integer) => format!("<ssv:Integer value=\"{}\"/>", value as i64),
            _ => format!("<ssv:Real value=\"{}\"/>", fmt_real(value)),
        };
        x.push_str(&format!(
            "                  <ssv:Parameter name=\"{}\">{val}</ssv:Parameter>\n",
            esc(v)
        ));
    }
    x.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n");
}

/// The components with their connectors (the connected variables and the
/// recorded outputs) and their parameter bindings.
fn elements(
    x: &mut String,
    study: &Study,
    links: &[Link],
    registries: &BTreeMap<String, Registry>,
    enum_names: &BTreeMap<(String, usize), String>,
) {
    let mut connectors: BTreeMap<&str, BTreeMap<&str, &str>> = BTreeMap::new();
    for l in links {
        connectors
            .entry(&l.src.0)
            .or_default()
            .insert(&l.src.1, "output");
        connectors
            .entry(&l.dst.0)
            .or_default()
            .insert(&l.dst.1, "input");
    }
    // recorded outputs are connectors too, so SSP masters report them
    for r in &study.record {
        if let Some((i, v)) = r.split_once('.') {
            connectors.entry(i).or_default().insert(v, "output");
        }
    }
    let unit_of = |inst: &str, var: &str| -> Option<&'static str> {
        registries
            .get(&study.components[inst])
            .and_then(|r| r.by_name(var))
            .and_then(|v| v.unit)
    };
    x.push_str("    <ssd:Elements>\n");
    for (inst, id) in &study.components {
        x.push_str(&format!(
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}.fmu\">\n",
            esc(inst),
            esc(id)
        ));
        if let Some(cs) = connectors.get(inst.as_str()) {
            x.push_str("        <ssd:Connectors>\n");
            for (v, kind) in cs {
                x.push_str(&format!(
                    "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{}</ssd:Connector>\n",
                    esc(v),
                    real(unit_of(inst, v))
                ));
            }
            x.push_str("        </ssd:Connectors>\n");
        }
        parameter_bindings(x, inst, id, study, registries, enum_names);
        x.push_str("      </ssd:Component>\n");
    }
    x.push_str("    </ssd:Elements>\n");
}

/// Check a study file and write `out_dir/<name>.ssp` with the FMUs from
/// `fmu_dir` (`<modelIdentifier>.fmu`). Nothing is written unless the whole
/// file could be built. Returns the SSP's path.
pub fn write_ssp(
    study_path: &Path,
    registries: &BTreeMap<String, Registry>,
    fmu_dir: &Path,
    out_dir: &Path,
) -> Result<PathBuf, String> {
    let (mut study, links) = check(study_path, registries)?;
    let read_fmu = |id: &str| {
        let f = fmu_dir.join(format!("{id}.fmu"));
        fs::read(&f).map_err(|e| {
            format!(
                "{}: FMU {}: {e} (run cargo xtask build-fmus)",
                study_path.display(),
                f.display()
            )
        })
    };
    let mut registries = registries.clone();
    let mut fmus: BTreeMap<String, Vec<u8>> = BTreeMap::new();
    for (inst, choices) in module_choices(&study, &registries) {
        let base = study.components[&inst].clone();
        let items: Vec<&str> = choices.iter().map(|(_, i)| i.as_str()).collect();
        let id = crate::ssp_variant::variant_id(&base, &items);
        if !fmus.contains_key(&id) {
            let v = crate::ssp_variant::build_variant(&read_fmu(&base)?, &base, &choices)
                .map_err(|e| format!("{}: {e}", study_path.display()))?;
            registries.insert(id.clone(), v.prepared.registry);
            fmus.insert(id.clone(), v.bytes);
        }
        study
            .parameters
            .retain(|n, _| !n.starts_with(&format!("{inst}.module.")));
        study.components.insert(inst, id);
    }
    let registries = &registries;
    let xml = ssd(&study, &links, registries);
    let zip_err = |e: zip::result::ZipError| format!("{}: writing zip: {e}", study_path.display());
    let mut zw = ZipWriter::new(io::Cursor::new(Vec::new()));
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .compression_level(Some(6))
        .last_modified_time(DateTime::DEFAULT)
        .unix_permissions(0o644)
        .system(System::Unix);
    zw.start_file("SystemStructure.ssd", opts)
        .map_err(zip_err)?;
    zw.write_all(xml.as_bytes())
        .map_err(|e| format!("{}: {e}", study_path.display()))?;
    let ids: std::collections::BTreeSet<&String> = study.components.values().collect();
    for id in ids {
        let data = match fmus.remove(id) {
            Some(v) => v,
            None => read_fmu(id)?,
        };
        // stored, not deflated again: the FMU is already a zip
        zw.start_file(
            format!("resources/{id}.fmu"),
            opts.compression_method(CompressionMethod::Stored)
                .compression_level(None),
        )
        .map_err(zip_err)?;
        zw.write_all(&data)
            .map_err(|e| format!("{}: {e}", study_path.display()))?;
    }
    let bytes = zw.finish().map_err(zip_err)?.into_inner();
    fs::create_dir_all(out_dir)
        .map_err(|e| format!("{}: cannot create: {e}", out_dir.display()))?;
    let dest = out_dir.join(format!("{}.ssp", study.name));
    write_atomically(&dest, &bytes)?;
    Ok(dest)
}

/// The module choices (`instance.module.*` Enumeration bindings) of each
/// instance that makes any, as (slot, item name) in slot order: the SSP
/// carries a study variant of that instance's FMU with them as its own
/// (`ssp_variant`) and binds none of them.
fn module_choices(
    study: &Study,
    registries: &BTreeMap<String, Registry>,
) -> Vec<(String, Vec<(String, String)>)> {
    let mut out: Vec<(String, Vec<(String, String)>)> = Vec::new();
    for (inst, id) in &study.components {
        let Some(reg) = registries.get(id) else {
            continue;
        };
        let prefix = format!("{inst}.module.");
        let mut choices = Vec::new();
        for (name, value) in &study.parameters {
            let Some(slot) = name.strip_prefix(&prefix) else {
                continue;
            };
            let Some(VarType::Enumeration(e)) =
                reg.by_name(&format!("module.{slot}")).map(|v| v.var_type)
            else {
                continue;
            };
            let items = reg
                .enum_types
                .get(e)
                .map(|t| t.items.as_slice())
                .unwrap_or(&[]);
            if let Some(item) = enum_item(items, *value) {
                choices.push((slot.to_string(), item.to_string()));
            }
        }
        if !choices.is_empty() {
            out.push((inst.clone(), choices));
        }
    }
    out
}

/// Study files in a folder, sorted.
pub fn study_files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    if !dir.exists() {
        return Ok(Vec::new());
    }
    let mut v: Vec<PathBuf> = fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    v.sort();
    Ok(v)
}
