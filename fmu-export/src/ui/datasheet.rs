//! `fmu-export datasheet`: write a machine or unit FMU's documentation page, with
//! its datasheet, as a standalone HTML file (the bytes the FMU carries as
//! `documentation/index.html`).

use std::path::{Path, PathBuf};
use std::time::Instant;

use super::args::Opts;
use super::library::{machines_dir, resolve, shown_path};
use super::{failed, R};

pub(super) fn cmd_datasheet(o: &Opts) -> R<()> {
    let dir = machines_dir(o)?;
    let path = resolve(o.machine("datasheet")?, &dir)?;
    let mut p = fmu_export::prepare(&path).or_else(failed)?;
    if p.desc.kind != "machine" && p.desc.kind != "unit" {
        return failed(format!(
            "{}: kind '{}' has no datasheet; machine and unit descriptions (kinds 'machine', 'unit') have one",
            shown_path(&path),
            p.desc.kind
        ));
    }
    let out = match o.single("--out")? {
        Some(f) => PathBuf::from(f),
        None => PathBuf::from(format!("{}_datasheet.html", p.desc.model_identifier)),
    };
    check_out(&out)?;
    let cache = o.single("--cache")?.map(Path::new);
    let t0 = Instant::now();
    p.add_datasheet(cache).or_else(failed)?;
    fmu_export::write_atomically(&out, p.html.as_bytes()).or_else(failed)?;
    say!(
        "wrote {} (datasheet of {} computed in {:.1} s)",
        shown_path(&out),
        shown_path(&path),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The output must be an HTML file in an existing folder, and not a folder.
fn check_out(out: &Path) -> R<()> {
    if out.is_dir() {
        return failed(format!(
            "--out '{}' is a folder; give the HTML file to write",
            out.display()
        ));
    }
    let parent = out.parent().filter(|d| !d.as_os_str().is_empty());
    if let Some(d) = parent {
        if !d.is_dir() {
            return failed(format!(
                "--out '{}': folder '{}' does not exist",
                out.display(),
                d.display()
            ));
        }
    }
    Ok(())
}
