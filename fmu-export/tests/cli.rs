//! The `fmu-export` binary: exit codes, messages, partial builds.

mod common;

use std::fs;
use std::path::PathBuf;
use std::process::Output;

use common::text;

const LAG: &str = r#"{"kind":"test_lag","model_identifier":"CliLag","parameters":{"tau":{"value":0.1,"unit":"s","provenance":"assumed"},"y0":{"value":0.0,"provenance":"assumed"}}}"#;

fn scratch(tag: &str) -> PathBuf {
    common::scratch("cli", tag)
}

fn run(args: &[&str]) -> Output {
    common::run_in(None, args)
}

#[test]
fn help_explains_every_option() {
    let o = run(&["--help"]);
    assert!(o.status.success());
    let h = text(&o.stdout);
    for w in [
        "build",
        "xml",
        "--lib",
        "--out",
        "<DESC.json>",
        "EXIT STATUS",
    ] {
        assert!(h.contains(w), "help lacks {w}");
    }
}

#[test]
fn usage_errors_exit_2() {
    for args in [
        &[][..],
        &["frobnicate"],
        &["build", "x.json"],
        &["build", "--lib", "a.so", "x.json"],
        &["xml"],
    ] {
        let o = run(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(text(&o.stderr).contains("error:"), "{args:?}");
    }
}

#[test]
fn builds_good_files_reports_bad_ones_and_fails() {
    let d = scratch("partial");
    let good = d.join("good.json");
    let bad = d.join("bad.json");
    let dup = d.join("dup.json");
    fs::write(&good, LAG).unwrap();
    fs::write(
        &bad,
        LAG.replace("CliLag", "CliBad")
            .replace("\"value\":0.1", "\"value\":\"fast\""),
    )
    .unwrap();
    fs::write(&dup, LAG).unwrap();
    let so = d.join("lib.so");
    fs::write(&so, b"not really a library").unwrap();
    let out = d.join("out");
    let args = [
        "build",
        "--lib",
        so.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        bad.to_str().unwrap(),
        good.to_str().unwrap(),
        dup.to_str().unwrap(),
    ];
    let o = run(&args);
    assert_eq!(o.status.code(), Some(1));
    let (so_txt, se) = (text(&o.stdout), text(&o.stderr));
    assert!(
        so_txt.contains("packed") && so_txt.contains("CliLag.fmu"),
        "{so_txt}"
    );
    assert!(se.contains("bad.json: field 'parameters.tau'"), "{se}");
    assert!(
        se.contains("dup.json: field 'model_identifier': 'CliLag' is already used by"),
        "{se}"
    );
    assert!(se.contains("2 of 3 description file(s) failed"), "{se}");
    assert!(out.join("CliLag.fmu").is_file());
    assert!(!out.join("CliBad.fmu").exists());

    // xml prints the description; on a bad file it names it and fails
    let o = run(&["xml", good.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(text(&o.stdout).contains("modelIdentifier=\"CliLag\""));
    let o = run(&["xml", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("bad.json"));

    // a missing library fails every file and names the library
    let o = run(&[
        "build",
        "--lib",
        "/nonexistent/lib.so",
        "--out",
        out.to_str().unwrap(),
        good.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("/nonexistent/lib.so"));
    let _ = fs::remove_dir_all(&d);
}
