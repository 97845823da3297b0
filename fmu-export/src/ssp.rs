//! System studies as SSP 1.0 files: a study description (`studies/*.json`)
//! names FMU instances, the connections between them, the system inputs
//! that drive them and the parameter values; [`write_ssp`] checks all of it
//! against the FMUs' variable registries and writes `<name>.ssp` (the
//! `SystemStructure.ssd` with inline parameter bindings, the FMUs under
//! `resources/`).
//!
//! Connections carry no gains or transformations (fmpy's SSP runner would
//! ignore them): flows enter a volume at `Q_in_k` or leave it at `Q_out_k`,
//! so every source connects as it is named.

use std::collections::BTreeMap;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use axial_piston_fmu::registry::{Causality, Registry, Store};
use serde::Deserialize;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, System, ZipWriter};

use crate::fmt::fmt_real;
use crate::pack::write_atomically;

/// A system input: a connector of the SSP's system, fed by the master.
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
    /// a step), used by `scripts/run_ssp.py`.
    #[serde(default)]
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
    src: (Option<String>, String),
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
    let study: Study =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut c = Checker {
        path,
        study: &study,
        registries,
        errors: Vec::new(),
        links: Vec::new(),
        fed: BTreeMap::new(),
    };
    c.connections();
    c.inputs();
    c.parameters();
    c.records();
    let e = &study.default_experiment;
    if !(e.step_size > 0.0 && e.stop_time > e.start_time) {
        c.errors
            .push("default_experiment: need step_size > 0 and stop_time > start_time".into());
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
                None => format!("{at}{} has no variable '{v}'", self.study.components[i]),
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
    fn src(&mut self, c: &str, a: &str) -> Option<(Option<String>, String)> {
        let at = format!("connection '{c}': ");
        self.port(a, "connection start", Causality::Output, (&at, &at))
            .map(|(i, v)| (Some(i), v))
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

    /// System inputs: a known unit, Real inputs fed, times not decreasing.
    fn inputs(&mut self) {
        for (name, inp) in &self.study.inputs {
            if axial_piston_fmu::units::lookup(&inp.unit).is_none() {
                self.errors
                    .push(format!("input '{name}': unknown unit '{}'", inp.unit));
            }
            for t in &inp.to {
                if let Some(d) = self.dst(t) {
                    self.feed(t, &format!("system input {name}"));
                    self.links.push(Link {
                        src: (None, name.clone()),
                        dst: d,
                    });
                }
            }
            if inp.signal.windows(2).any(|w| w[1][0] < w[0][0]) {
                self.errors.push(format!(
                    "input '{name}': the signal's times must not decrease"
                ));
            }
        }
    }

    /// Parameter values: of parameters or inputs, whole for integers, finite.
    fn parameters(&mut self) {
        for (name, value) in &self.study.parameters {
            let r = split(name, self.path, "parameter").and_then(|(i, v)| {
                let reg = self.reg_of(i)?;
                let var = reg
                    .by_name(v)
                    .ok_or_else(|| format!("{} has no variable '{v}'", self.study.components[i]))?;
                if !matches!(var.causality, Causality::Parameter | Causality::Input) {
                    return Err(format!(
                        "'{v}' is a {}: only parameters and input start values can be set",
                        var.causality.as_str()
                    ));
                }
                if var.var_type.store() == Store::Integer && value.fract() != 0.0 {
                    return Err(format!("'{v}' is an integer; {value} is not"));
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
                    None => Err(format!(
                        "{} has no variable '{v}'",
                        self.study.components[i]
                    )),
                }
            });
            if let Err(e) = ok {
                self.errors.push(format!("record: {e}"));
            }
        }
    }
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
    if !study.inputs.is_empty() {
        x.push_str("    <ssd:Connectors>\n");
        for (n, i) in &study.inputs {
            x.push_str(&format!(
                "      <ssd:Connector name=\"{}\" kind=\"input\" description=\"{}\">{}</ssd:Connector>\n",
                esc(n),
                esc(&i.description),
                real(Some(&i.unit))
            ));
        }
        x.push_str("    </ssd:Connectors>\n");
    }
    if !study.parameters.is_empty() {
        parameter_bindings(&mut x, study, registries);
    }
    elements(&mut x, study, links, registries);
    x.push_str("    <ssd:Connections>\n");
    for l in links {
        let start = match &l.src.0 {
            Some(i) => format!(
                "startElement=\"{}\" startConnector=\"{}\"",
                esc(i),
                esc(&l.src.1)
            ),
            None => format!("startConnector=\"{}\"", esc(&l.src.1)),
        };
        x.push_str(&format!(
            "      <ssd:Connection {start} endElement=\"{}\" endConnector=\"{}\"/>\n",
            esc(&l.dst.0),
            esc(&l.dst.1)
        ));
    }
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    let e = &study.default_experiment;
    x.push_str(&format!(
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\"/>\n",
        fmt_real(e.start_time),
        fmt_real(e.stop_time)
    ));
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

/// The study's parameter values as one inline parameter set.
fn parameter_bindings(x: &mut String, study: &Study, registries: &BTreeMap<String, Registry>) {
    x.push_str("    <ssd:ParameterBindings>\n      <ssd:ParameterBinding>\n        <ssd:ParameterValues>\n");
    x.push_str(&format!(
        "          <ssv:ParameterSet version=\"1.0\" name=\"{}\">\n            <ssv:Parameters>\n",
        esc(&study.name)
    ));
    for (name, value) in &study.parameters {
        let (i, v) = name.split_once('.').unwrap_or(("", ""));
        let integer = registries
            .get(&study.components[i])
            .and_then(|r| r.by_name(v))
            .is_some_and(|var| var.var_type.store() == Store::Integer);
        let val = if integer {
            format!("<ssv:Integer value=\"{}\"/>", *value as i64)
        } else {
            format!("<ssv:Real value=\"{}\"/>", fmt_real(*value))
        };
        x.push_str(&format!(
            "              <ssv:Parameter name=\"{}\">{val}</ssv:Parameter>\n",
            esc(name)
        ));
    }
    x.push_str("            </ssv:Parameters>\n          </ssv:ParameterSet>\n        </ssd:ParameterValues>\n      </ssd:ParameterBinding>\n    </ssd:ParameterBindings>\n");
}

/// The components with their connectors: the connected variables and the
/// recorded outputs.
fn elements(
    x: &mut String,
    study: &Study,
    links: &[Link],
    registries: &BTreeMap<String, Registry>,
) {
    let mut connectors: BTreeMap<&str, BTreeMap<&str, &str>> = BTreeMap::new();
    for l in links {
        if let (Some(i), v) = (&l.src.0, &l.src.1) {
            connectors.entry(i).or_default().insert(v, "output");
        }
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
    let (study, links) = check(study_path, registries)?;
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
        let f = fmu_dir.join(format!("{id}.fmu"));
        let data = fs::read(&f).map_err(|e| {
            format!(
                "{}: FMU {}: {e} (run cargo xtask build-fmus)",
                study_path.display(),
                f.display()
            )
        })?;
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
