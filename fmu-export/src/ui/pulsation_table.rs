//! `fmu-export pulsation-table`: derive a machine's pulsation tables from
//! its piston model and write them into the library's resources folder.

use std::time::Instant;

use axial_piston_fmu::models::{derived_pulsation_tables, rated_cycle_csv};

use super::args::Opts;
use super::library::{indent, load, machines_dir, resolve, scan, shown_path};
use super::{failed, usage, R};

pub(super) fn cmd_pulsation_table(o: &Opts) -> R<()> {
    let dir = machines_dir(o)?;
    let all = o.flags.contains("--all");
    let check = o.flags.contains("--check");
    let paths = if all {
        if !o.positional.is_empty() {
            return usage("give machines or --all, not both");
        }
        scan(&dir)?
            .into_iter()
            .filter(|e| {
                e.desc.as_ref().is_ok_and(|d| {
                    d.kind == "machine"
                        && !d.generic
                        && d.resources.iter().any(|r| r.contains("pulsation"))
                })
            })
            .map(|e| e.path)
            .collect()
    } else if o.positional.is_empty() {
        return usage("pulsation-table needs a machine (or --all)");
    } else {
        o.positional
            .iter()
            .map(|m| resolve(m, &dir))
            .collect::<R<Vec<_>>>()?
    };
    if let Some(out) = o.single("--cycle")? {
        let [path] = paths.as_slice() else {
            return usage("--cycle takes one machine");
        };
        let l = load(path)?;
        let motor = o.flags.contains("--motor");
        let csv = rated_cycle_csv(&l.desc, &l.res_dir, motor)
            .map_err(|e| super::UiError::Failed(e.to_string()))?;
        std::fs::write(out, csv).or_else(|e| failed(format!("cannot write {out}: {e}")))?;
        say!(
            "{out}: one revolution of the {} cycle at the rated point",
            if motor { "motor" } else { "pump" }
        );
        return Ok(());
    }
    let mut differ = Vec::new();
    for path in paths {
        let l = load(&path)?;
        let file = shown_path(&path);
        let command = format!("fmu-export pulsation-table {file}");
        let t0 = Instant::now();
        let tables = derived_pulsation_tables(&l.desc, &l.res_dir, &command)
            .map_err(|e| super::UiError::Failed(format!("{file}:\n{}", indent(&e.to_string()))))?;
        for (name, text) in tables {
            let out = l.res_dir.join(&name);
            let same = std::fs::read_to_string(&out).is_ok_and(|t| t == text);
            if check {
                say!(
                    "{}: {}",
                    shown_path(&out),
                    if same { "up to date" } else { "DIFFERS" }
                );
                if !same {
                    differ.push(shown_path(&out));
                }
                continue;
            }
            // write atomically: a failed run keeps the previous table
            let tmp = out.with_extension("csv.tmp");
            std::fs::write(&tmp, &text)
                .and_then(|_| std::fs::rename(&tmp, &out))
                .or_else(|e| failed(format!("cannot write {}: {e}", shown_path(&out))))?;
            say!(
                "{}: {} ({:.2} s)",
                shown_path(&out),
                if same { "unchanged" } else { "written" },
                t0.elapsed().as_secs_f64(),
            );
        }
    }
    if !differ.is_empty() {
        return failed(format!(
            "{} table(s) differ from what the piston model gives: {}; run without --check to rewrite them",
            differ.len(),
            differ.join(", ")
        ));
    }
    Ok(())
}
