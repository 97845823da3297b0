//! `fmu-export list`: the machines of the library, one row each.

use axial_piston_fmu::models::registry_for;
use fmu_export::fmt::fmt_human;

use super::args::Opts;
use super::library::{machines_dir, scan, shown_path};
use super::table::table;
use super::values::displacement_of;
use super::{usage, R};

fn size_key(s: &str) -> (u64, String) {
    let digits: String = s.chars().take_while(char::is_ascii_digit).collect();
    (digits.parse().unwrap_or(u64::MAX), s.to_string())
}

pub(super) fn cmd_list(o: &Opts) -> R<()> {
    if let Some(p) = o.positional.first() {
        return usage(format!("list takes no arguments, got '{p}'"));
    }
    let dir = machines_dir(o)?;
    let lib = scan(&dir)?;
    type Row = ((String, (u64, String), String), Vec<String>, Option<String>);
    let mut rows: Vec<Row> = Vec::new();
    for e in &lib {
        let file = shown_path(&e.path);
        match &e.desc {
            Ok(d) => {
                let reg = registry_for(d, Some(&fmu_export::pack::resources_dir_of(&e.path)));
                let disp = displacement_of(d, reg.as_ref().ok())
                    .map(|x| format!("{} cm3", fmt_human(x * 1e6)))
                    .unwrap_or_else(|| "-".into());
                let series = d.series.clone().unwrap_or_else(|| "-".into());
                let size = d.size.clone().unwrap_or_else(|| "-".into());
                let problem = reg.err().map(|e| {
                    let e = e.to_string();
                    let n = e.lines().count();
                    let first = e.lines().next().unwrap_or("").to_string();
                    if n > 1 {
                        format!("{first} (and {} more)", n - 1)
                    } else {
                        first
                    }
                });
                rows.push((
                    (
                        series.to_lowercase(),
                        size_key(&size),
                        d.model_identifier.clone(),
                    ),
                    vec![series, size, d.model_identifier.clone(), disp, file],
                    problem,
                ));
            }
            Err(err) => rows.push((
                (String::from("\u{10ffff}"), size_key(""), file.clone()),
                vec!["?".into(), "?".into(), "?".into(), "-".into(), file],
                Some(err.lines().next().unwrap_or("").to_string()),
            )),
        }
    }
    rows.sort_by(|a, b| a.0.cmp(&b.0));
    let mut t = vec![vec![
        "SERIES".to_string(),
        "SIZE".into(),
        "MODEL IDENTIFIER".into(),
        "DISPLACEMENT".into(),
        "FILE".into(),
    ]];
    t.extend(rows.iter().map(|r| r.1.clone()));
    for line in table(&t) {
        say!("{line}");
    }
    let bad: Vec<&Row> = rows.iter().filter(|r| r.2.is_some()).collect();
    for r in &bad {
        say!(
            "  ! {} does not build: {}",
            r.1[4],
            r.2.as_deref().unwrap_or("")
        );
    }
    say!(
        "\n{} machine(s) in {}. `fmu-export show <MODEL IDENTIFIER>` prints one's parameter sheet.",
        rows.len(),
        shown_path(&dir)
    );
    Ok(())
}
