//! The committed `modelDescription/<modelIdentifier>.xml` snapshots: one per
//! description file, so every interface change shows in a diff.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use crate::pack::model_description_for_file;

/// The description files (`*.json`) in `dir` and in its `units/` folder,
/// sorted by name within each. A missing folder gives an empty list.
pub fn description_files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut out = json_files(dir)?;
    // unit FMUs (a machine with its controllers) live in `units/`
    out.extend(json_files(&dir.join(crate::pack::UNITS_DIR))?);
    Ok(out)
}

/// The `*.json` files in `dir`, sorted; none if it does not exist.
fn json_files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let rd = match fs::read_dir(dir) {
        Ok(rd) => rd,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(format!("{}: cannot list: {e}", dir.display())),
    };
    let mut out = Vec::new();
    for entry in rd {
        let entry = entry.map_err(|e| format!("{}: cannot list: {e}", dir.display()))?;
        let p = entry.path();
        if p.is_file() && p.extension().is_some_and(|x| x == "json") {
            out.push(p);
        }
    }
    out.sort();
    Ok(out)
}

/// The snapshot files (`*.xml`) in `dir` by model identifier.
pub fn snapshot_files(dir: &Path) -> Result<BTreeMap<String, PathBuf>, String> {
    let mut out = BTreeMap::new();
    let rd = match fs::read_dir(dir) {
        Ok(rd) => rd,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(out),
        Err(e) => return Err(format!("{}: cannot list: {e}", dir.display())),
    };
    for entry in rd {
        let entry = entry.map_err(|e| format!("{}: cannot list: {e}", dir.display()))?;
        let p = entry.path();
        if p.is_file() && p.extension().is_some_and(|x| x == "xml") {
            if let Some(stem) = p.file_stem() {
                out.insert(stem.to_string_lossy().into_owned(), p);
            }
        }
    }
    Ok(out)
}

/// Result of comparing the snapshots with what the descriptions generate.
#[derive(Debug, Default)]
pub struct SnapshotCheck {
    /// Description files compared.
    pub checked: usize,
    /// One message per problem: a description that fails, a snapshot that is
    /// missing, differs (with a diff excerpt) or has no description.
    pub problems: Vec<String>,
}

/// Compare every description in `machines_dir` with its snapshot in
/// `snapshot_dir`, in memory (nothing is written).
pub fn check_snapshots(machines_dir: &Path, snapshot_dir: &Path) -> Result<SnapshotCheck, String> {
    let files = description_files(machines_dir)?;
    let mut snaps = snapshot_files(snapshot_dir)?;
    let mut check = SnapshotCheck::default();
    let mut all_parsed = true;
    let mut seen: BTreeMap<String, PathBuf> = BTreeMap::new();
    for f in &files {
        check.checked += 1;
        let (id, xml) = match model_description_for_file(f) {
            Ok(x) => x,
            Err(e) => {
                all_parsed = false;
                check.problems.push(e);
                continue;
            }
        };
        if let Some(first) = seen.insert(id.clone(), f.clone()) {
            check.problems.push(format!(
                "{}: field 'model_identifier': '{id}' is already used by {}",
                f.display(),
                first.display()
            ));
            continue;
        }
        let snap_path = snapshot_dir.join(format!("{id}.xml"));
        snaps.remove(&id);
        match fs::read_to_string(&snap_path) {
            Ok(committed) if committed == xml => {}
            Ok(committed) => check.problems.push(format!(
                "{} differs from what {} generates:\n{}",
                snap_path.display(),
                f.display(),
                diff_excerpt(&committed, &xml)
            )),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => check.problems.push(format!(
                "{} is missing (generated from {})",
                snap_path.display(),
                f.display()
            )),
            Err(e) => check
                .problems
                .push(format!("{}: cannot read: {e}", snap_path.display())),
        }
    }
    // A snapshot whose description failed to parse may still be current;
    // only call snapshots stale when every description could be read.
    if all_parsed {
        for (id, p) in snaps {
            check.problems.push(format!(
                "{} is stale: no description file in {} has model_identifier '{id}'",
                p.display(),
                machines_dir.display()
            ));
        }
    }
    Ok(check)
}

/// A unified-diff-like excerpt of the first differing block between the
/// committed text (`-`) and the generated text (`+`), with 3 lines of
/// context and at most 20 changed lines per side.
pub fn diff_excerpt(committed: &str, generated: &str) -> String {
    let a: Vec<&str> = committed.lines().collect();
    let b: Vec<&str> = generated.lines().collect();
    let prefix = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let suffix = a[prefix..]
        .iter()
        .rev()
        .zip(b[prefix..].iter().rev())
        .take_while(|(x, y)| x == y)
        .count();
    let (a_mid, b_mid) = (&a[prefix..a.len() - suffix], &b[prefix..b.len() - suffix]);
    const CONTEXT: usize = 3;
    const MAX: usize = 20;
    let start = prefix.saturating_sub(CONTEXT);
    let mut out = format!("--- committed\n+++ generated\n@@ line {} @@\n", prefix + 1);
    for l in &a[start..prefix] {
        out.push_str(&format!(" {l}\n"));
    }
    for l in a_mid.iter().take(MAX) {
        out.push_str(&format!("-{l}\n"));
    }
    if a_mid.len() > MAX {
        out.push_str(&format!("-... ({} more lines)\n", a_mid.len() - MAX));
    }
    for l in b_mid.iter().take(MAX) {
        out.push_str(&format!("+{l}\n"));
    }
    if b_mid.len() > MAX {
        out.push_str(&format!("+... ({} more lines)\n", b_mid.len() - MAX));
    }
    let after = a.len() - suffix;
    for l in a.iter().skip(after).take(CONTEXT) {
        out.push_str(&format!(" {l}\n"));
    }
    if a_mid.is_empty() && b_mid.is_empty() {
        out.push_str("(the texts differ only in line endings or a final newline)\n");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diff_shows_first_changed_block_with_context() {
        let a = "1\n2\n3\n4\n5\n6\n7\n";
        let b = "1\n2\n3\n4\nfive\n6\n7\n";
        let d = diff_excerpt(a, b);
        assert!(d.contains("@@ line 5 @@"), "{d}");
        assert!(d.contains("\n 2\n 3\n 4\n-5\n+five\n 6\n 7\n"), "{d}");
        let d = diff_excerpt("a\nb\n", "a\nb\nc\n");
        assert!(d.contains("+c"), "{d}");
        let d = diff_excerpt("a\n", "a");
        assert!(d.contains("final newline"), "{d}");
    }

    #[test]
    fn snapshot_check_finds_missing_differing_and_stale() {
        let root = std::env::temp_dir().join(format!("fmu-export-snap-{}", std::process::id()));
        let _ = fs::remove_dir_all(&root);
        let (m, s) = (root.join("machines"), root.join("modelDescription"));
        fs::create_dir_all(&m).unwrap();
        fs::create_dir_all(&s).unwrap();
        let lag = r#"{"kind":"test_lag","model_identifier":"Lag","parameters":{"tau":{"value":0.1,"unit":"s","provenance":"assumed"},"y0":{"value":0.0,"provenance":"assumed"}}}"#;
        fs::write(m.join("lag.json"), lag).unwrap();
        let c = check_snapshots(&m, &s).unwrap();
        assert_eq!(c.checked, 1);
        assert_eq!(c.problems.len(), 1);
        assert!(
            c.problems[0].contains("Lag.xml is missing"),
            "{:?}",
            c.problems
        );

        let (_, xml) = model_description_for_file(&m.join("lag.json")).unwrap();
        fs::write(s.join("Lag.xml"), &xml).unwrap();
        assert!(check_snapshots(&m, &s).unwrap().problems.is_empty());

        fs::write(
            s.join("Lag.xml"),
            xml.replace("time constant", "time const"),
        )
        .unwrap();
        let c = check_snapshots(&m, &s).unwrap();
        assert!(
            c.problems[0].contains("differs")
                && c.problems[0].contains("+")
                && c.problems[0].contains("time constant")
        );

        fs::write(s.join("Lag.xml"), &xml).unwrap();
        fs::write(s.join("Gone.xml"), "<x/>").unwrap();
        let c = check_snapshots(&m, &s).unwrap();
        assert_eq!(c.problems.len(), 1);
        assert!(
            c.problems[0].contains("Gone.xml is stale"),
            "{:?}",
            c.problems
        );

        // a failing description is reported, and no snapshot is called stale
        fs::write(m.join("broken.json"), "{").unwrap();
        let c = check_snapshots(&m, &s).unwrap();
        assert_eq!(c.problems.len(), 1, "{:?}", c.problems);
        assert!(c.problems[0].contains("broken.json"));
        let _ = fs::remove_dir_all(&root);
    }
}
