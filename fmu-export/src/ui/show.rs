//! `fmu-export show`: a machine's parameter sheet.

use std::collections::BTreeMap;
use std::path::Path;

use axial_piston_fmu::registry::{Causality, Provenance, Registry, Variable};

use super::args::Opts;
use super::library::{load, machines_dir, resolve, shown_path, Loaded};
use super::table::{table, table_capped};
use super::values::{
    enum_items, is_module_choice, module_vars, range_text, shown_unit, value_text, UnitMode,
};
use super::{failed, usage, R};

fn provenance_text(v: &Variable) -> &'static str {
    v.provenance.map_or("-", Provenance::as_str)
}

/// A parameter section: its name and its parameters in model order.
type Section<'a> = (String, Vec<&'a Variable>);

pub(super) fn cmd_show(o: &Opts) -> R<()> {
    let mode = match o.single("--units")? {
        None | Some("file") => UnitMode::File,
        Some("display") => UnitMode::Display,
        Some("si") => UnitMode::Si,
        Some(other) => {
            return usage(format!(
                "--units '{other}' is not a unit mode; allowed: file, display, si"
            ))
        }
    };
    let dir = machines_dir(o)?;
    let path = resolve(o.machine("show")?, &dir)?;
    let m = load(&path)?;
    let groups = sections(&m, o.single("--group")?)?;
    print_header(&m);
    print_modules(&m.registry);
    let tally = print_parameters(&m, &groups, mode);
    print_provenance(&tally, &m.path);
    Ok(())
}

/// The parameter sections in the order of their first parameter; with
/// `--group`, only those whose name contains it.
fn sections<'a>(m: &'a Loaded, group: Option<&str>) -> R<Vec<Section<'a>>> {
    let mut groups: Vec<Section> = Vec::new();
    for v in &m.registry.variables {
        let is_param = matches!(
            v.causality,
            Causality::Parameter | Causality::CalculatedParameter
        );
        if !is_param || is_module_choice(v) {
            continue;
        }
        let g = v.group.clone().unwrap_or_else(|| "other".into());
        match groups.iter_mut().find(|(n, _)| *n == g) {
            Some((_, list)) => list.push(v),
            None => groups.push((g, vec![v])),
        }
    }
    if let Some(want) = group {
        let w = want.to_lowercase();
        let all: Vec<String> = groups.iter().map(|(g, _)| g.clone()).collect();
        groups.retain(|(g, _)| g.to_lowercase().contains(&w));
        if groups.is_empty() {
            return failed(format!(
                "no section of {} matches --group '{want}'; sections: {}",
                m.desc.model_identifier,
                all.join("; ")
            ));
        }
    }
    Ok(groups)
}

/// Title, file, series and size, description and resources.
fn print_header(m: &Loaded) {
    let d = &m.desc;
    let title = if d.title.is_empty() {
        d.model_identifier.clone()
    } else {
        format!("{} - {}", d.model_identifier, d.title)
    };
    say!("{title}");
    say!("file: {}", shown_path(&m.path));
    if d.series.is_some() || d.size.is_some() {
        say!(
            "series: {}   size: {}",
            d.series.as_deref().unwrap_or("-"),
            d.size.as_deref().unwrap_or("-")
        );
    }
    if !d.description.is_empty() {
        say!("{}", d.description);
    }
    if !d.resources.is_empty() {
        say!("resources: {}", d.resources.join(", "));
    }
}

/// The module slots: the choice, what it is, and the alternatives.
fn print_modules(reg: &Registry) {
    let modules = module_vars(reg);
    if modules.is_empty() {
        return;
    }
    say!("\nMODULES (change with `fmu-export transform`)");
    let mut t = Vec::new();
    for (slot, v) in &modules {
        let items = enum_items(reg, v);
        let chosen = value_text(reg, v, None);
        let what = items
            .iter()
            .find(|(n, _)| *n == chosen)
            .map_or(String::new(), |(_, dsc)| dsc.clone());
        let others: Vec<&str> = items
            .iter()
            .map(|(n, _)| n.as_str())
            .filter(|n| *n != chosen)
            .collect();
        let alt = if others.is_empty() {
            "alternatives: none yet".to_string()
        } else {
            format!("alternatives: {}", others.join(", "))
        };
        t.push(vec![slot.to_string(), chosen, what, alt]);
    }
    for line in table(&t) {
        say!("  {line}");
    }
}

/// How many parameter values the sheet showed, by provenance.
#[derive(Default)]
struct Tally {
    count: BTreeMap<&'static str, usize>,
    /// Parameter values with a provenance.
    values: usize,
    /// Of those, the model's defaults (not in the file).
    defaults: usize,
}

/// One line of the parameter sheet.
enum Line {
    Section(String),
    Row(Vec<String>),
    Note(String),
}

/// The parameter sheet: one table over all sections so the columns line up.
fn print_parameters(m: &Loaded, groups: &[Section], mode: UnitMode) -> Tally {
    let (d, reg) = (&m.desc, &m.registry);
    let unit_label = match mode {
        UnitMode::File => "unit as in the file",
        UnitMode::Display => "display units",
        UnitMode::Si => "SI units",
    };
    say!("\nPARAMETERS (values and ranges in {unit_label}; 'default': not in the file, the model's own value)");
    let mut lines = Vec::new();
    let mut tally = Tally::default();
    for (g, vars) in groups {
        lines.push(Line::Section(g.clone()));
        for v in vars {
            let unit = shown_unit(v, d, mode);
            let in_file = d.parameters.contains_key(&v.name);
            let mut prov = provenance_text(v).to_string();
            if v.provenance.is_some() && v.causality == Causality::Parameter {
                *tally.count.entry(provenance_text(v)).or_insert(0) += 1;
                tally.values += 1;
                if !in_file {
                    tally.defaults += 1;
                    prov.push_str(", default");
                }
            }
            lines.push(Line::Row(vec![
                v.name.clone(),
                value_text(reg, v, unit),
                unit.unwrap_or("-").to_string(),
                range_text(v, unit),
                prov,
                v.description.clone(),
            ]));
            if let Some(n) = v.provenance_note.as_deref().filter(|n| !n.is_empty()) {
                lines.push(Line::Note(n.to_string()));
            }
        }
    }
    let mut rows = vec![vec![
        "NAME".to_string(),
        "VALUE".into(),
        "UNIT".into(),
        "RANGE".into(),
        "PROVENANCE".into(),
        "DESCRIPTION".into(),
    ]];
    rows.extend(lines.iter().filter_map(|l| match l {
        Line::Row(r) => Some(r.clone()),
        _ => None,
    }));
    let mut formatted = table_capped(&rows, &[usize::MAX, 14]).into_iter();
    say!("  {}", formatted.next().unwrap_or_default());
    let note_indent = rows.iter().map(|r| r[0].chars().count()).max().unwrap_or(0) + 4;
    for l in &lines {
        match l {
            Line::Section(g) => say!("\n[{g}]"),
            Line::Row(_) => say!("  {}", formatted.next().unwrap_or_default()),
            Line::Note(n) => say!("{}note: {n}", " ".repeat(note_indent)),
        }
    }
    tally
}

/// The count of values by provenance, so you see how much is assumed.
fn print_provenance(tally: &Tally, path: &Path) {
    let count = &tally.count;
    let n_values = tally.values;
    let parts: Vec<String> = ["thesis", "catalogue", "derived", "assumed"]
        .iter()
        .map(|p| format!("{p} {}", count.get(p).copied().unwrap_or(0)))
        .collect();
    let assumed = count.get("assumed").copied().unwrap_or(0);
    let pct = if n_values > 0 {
        (100.0 * assumed as f64 / n_values as f64).round()
    } else {
        0.0
    };
    say!(
        "\nPROVENANCE of {n_values} parameter values: {} ({pct}% assumed; {} model default(s) not in the file)",
        parts.join(", "),
        tally.defaults
    );
    if assumed > 0 {
        say!(
            "'assumed' values are stand-ins: replace them with real data in {}.",
            shown_path(path)
        );
    }
}
