//! `fmu-export unit-files`: write the unit description files of the
//! library (a machine with its controller, sized per size) into
//! `machines/units/`.

use axial_piston_fmu::fmu::unit::sizing::library_unit_files;

use super::args::Opts;
use super::library::{machines_dir, shown_path};
use super::{failed, R};

pub(super) fn cmd_unit_files(o: &Opts) -> R<()> {
    let dir = machines_dir(o)?;
    let check = o.flags.contains("--check");
    let files = library_unit_files(&dir).or_else(failed)?;
    let mut differ = Vec::new();
    for (path, text) in files {
        let same = std::fs::read_to_string(&path).is_ok_and(|t| t == text);
        let shown = shown_path(&path);
        if check {
            say!("{shown}: {}", if same { "up to date" } else { "DIFFERS" });
            if !same {
                differ.push(shown);
            }
            continue;
        }
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .or_else(|e| failed(format!("cannot create {}: {e}", parent.display())))?;
        }
        // atomically: a failed run keeps the previous file
        let tmp = path.with_extension("json.tmp");
        std::fs::write(&tmp, &text)
            .and_then(|_| std::fs::rename(&tmp, &path))
            .or_else(|e| failed(format!("cannot write {shown}: {e}")))?;
        say!("{shown}: {}", if same { "unchanged" } else { "written" });
    }
    if !differ.is_empty() {
        return failed(format!(
            "{} unit file(s) differ from what the sizing rule gives: {}; run without --check to rewrite them",
            differ.len(),
            differ.join(", ")
        ));
    }
    Ok(())
}
