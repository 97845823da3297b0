//! Cache of finished datasheet sections, one file per key in a folder
//! (`target/datasheet-cache/` under `cargo xtask build-fmus`).
//!
//! The key hashes everything the section depends on: the description
//! file's bytes, the resource files it ships (pulsation tables), and the
//! build of the library that simulated it — the running executable, which
//! links fmu-core and this crate, so any change of the model, the solver
//! or the page's layout gives a new key. A cached section therefore has
//! the same bytes a fresh computation would give.

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use sha2::{Digest, Sha256};

use crate::pack::write_atomically;

/// SHA-256 of the running executable, computed once per process.
fn build_hash() -> Result<&'static [u8; 32], String> {
    static HASH: OnceLock<Result<[u8; 32], String>> = OnceLock::new();
    HASH.get_or_init(|| {
        let exe = std::env::current_exe()
            .map_err(|e| format!("datasheet cache: cannot locate the running executable: {e}"))?;
        let bytes = fs::read(&exe)
            .map_err(|e| format!("{}: cannot read (datasheet cache key): {e}", exe.display()))?;
        Ok(Sha256::digest(&bytes).into())
    })
    .as_ref()
    .map_err(Clone::clone)
}

/// The cache key (hex) of a description (a unit's with its parts inlined)
/// with the resources its FMU ships, (name inside `resources/`, path).
pub fn key(desc_bytes: &[u8], resources: &[(String, PathBuf)]) -> Result<String, String> {
    let mut h = Sha256::new();
    h.update(b"fmu-export datasheet 1\n");
    h.update(build_hash()?);
    h.update((desc_bytes.len() as u64).to_le_bytes());
    h.update(desc_bytes);
    for (name, p) in resources {
        let data = fs::read(p)
            .map_err(|e| format!("{}: cannot read (datasheet cache key): {e}", p.display()))?;
        h.update((name.len() as u64).to_le_bytes());
        h.update(name.as_bytes());
        h.update((data.len() as u64).to_le_bytes());
        h.update(&data);
    }
    Ok(h.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

fn path_of(dir: &Path, key: &str) -> PathBuf {
    dir.join(format!("{key}.html"))
}

/// A cached section, if there is one (an unreadable entry is a miss).
pub fn load(dir: &Path, key: &str) -> Option<String> {
    fs::read_to_string(path_of(dir, key)).ok()
}

/// Store a section (atomically, so a concurrent reader never sees half).
pub fn store(dir: &Path, key: &str, section: &str) -> Result<(), String> {
    fs::create_dir_all(dir)
        .map_err(|e| format!("{}: cannot create the datasheet cache: {e}", dir.display()))?;
    write_atomically(&path_of(dir, key), section.as_bytes())
}

/// Remove the cached sections whose key is not in `keep` (those of older
/// builds or changed descriptions), so the folder does not grow with every
/// change; returns how many were removed. Only `<64 hex digits>.html`
/// files are touched.
pub fn prune(dir: &Path, keep: &[String]) -> Result<usize, String> {
    let Ok(rd) = fs::read_dir(dir) else {
        return Ok(0);
    };
    let mut removed = 0;
    for entry in rd.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let Some(stem) = name.strip_suffix(".html") else {
            continue;
        };
        let is_key = stem.len() == 64 && stem.bytes().all(|b| b.is_ascii_hexdigit());
        if is_key && !keep.iter().any(|k| k == stem) {
            fs::remove_file(entry.path())
                .map_err(|e| format!("{}: cannot remove: {e}", entry.path().display()))?;
            removed += 1;
        }
    }
    Ok(removed)
}
