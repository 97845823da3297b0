//! Helpers shared by the tests that run the `fmu-export` binary.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A new empty folder `fmu-export-<group>-<pid>-<tag>` in the temporary folder.
pub fn scratch(group: &str, tag: &str) -> PathBuf {
    let p = std::env::temp_dir().join(format!("fmu-export-{group}-{}-{tag}", std::process::id()));
    let _ = fs::remove_dir_all(&p);
    fs::create_dir_all(&p).unwrap();
    p
}

/// Run the binary with `args`, in folder `dir` if one is given.
pub fn run_in(dir: Option<&Path>, args: &[&str]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_fmu-export"));
    c.args(args);
    if let Some(d) = dir {
        c.current_dir(d);
    }
    c.output().unwrap()
}

pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}
