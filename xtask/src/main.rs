//! `cargo xtask`: maintainer tasks (alias in `.cargo/config.toml`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use fmu_export::snapshots::{check_snapshots, description_files, snapshot_files};

const HELP: &str = "\
cargo xtask: maintainer tasks for the axial piston FMUs

USAGE:
    cargo xtask <COMMAND> [OPTIONS]

COMMANDS:
    build-fmus [--native | --debug] [--binaries <DIR>]
        Build the shared library (cargo build --release -p fmu-core), then pack every
        machines/*.json into build/fmus/<modelIdentifier>.fmu (and the system
        studies studies/*.json into build/ssp/<name>.ssp) and write the interface
        snapshot modelDescription/<modelIdentifier>.xml (commit those). Every good
        description is packed even if others fail; failures are listed with the file
        and field at fault and the exit status is non-zero. Each FMU and snapshot is
        written atomically, so a failed build leaves earlier results intact. When every
        description could be read, snapshots that no description produces any more are
        removed.
        The shipped library is built a second time against the glibc 2.17 baseline
        (target x86_64-unknown-linux-gnu.2.17, cargo-zigbuild from PATH or
        .venv-build/bin, installed by scripts/demo.sh and scripts/test.sh), so the
        FMUs load on older Linux hosts; without cargo-zigbuild a warning says the
        host-built library is shipped. The library is packed stripped; its debug
        information stays beside it as <library>.debug.
        --native  pack the host-built release library (faster while developing).
        --debug   build and pack the debug library (target/debug) instead of release.
        --binaries <DIR>
                  also pack prebuilt libraries of other platforms, built by a
                  maintainer with those toolchains (README, section Other platforms):
                  <DIR>/win64/axial_piston_fmu.dll and
                  <DIR>/darwin64/libaxial_piston_fmu.dylib, whichever exist, go
                  into every FMU as binaries/win64/<id>.dll and
                  binaries/darwin64/<id>.dylib (checked: PE / Mach-O magic).
        Every machine FMU's documentation gets a datasheet simulated at build
        time (fmu-export datasheet --help), cached in target/datasheet-cache.

    check-snapshots
        Regenerate every modelDescription.xml in memory and compare it with the
        committed modelDescription/*.xml. Fails (non-zero) if a snapshot is missing,
        differs (the first differing lines are printed) or has no description file.
        Writes nothing; run `cargo xtask build-fmus` to update the snapshots.

    help, -h, --help
        Print this help.

ENVIRONMENT:
    CARGO             cargo to run (set by cargo itself when run as `cargo xtask`).
    CARGO_TARGET_DIR  where cargo puts the library (default: <workspace>/target).
";

/// Workspace root: the parent of this crate's folder.
fn workspace_root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent().unwrap_or(here).to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                root.join(d)
            }
        }
        _ => root.join("target"),
    }
}

/// Path relative to the workspace root for messages.
fn rel(root: &Path, p: &Path) -> String {
    p.strip_prefix(root).unwrap_or(p).display().to_string()
}

/// A message with the workspace root taken off its paths.
fn rel_text(root: &Path, msg: &str) -> String {
    msg.replace(&format!("{}/", root.display()), "")
}

fn size_text(bytes: u64) -> String {
    if bytes >= 1 << 20 {
        format!("{:.1} MB", bytes as f64 / (1u64 << 20) as f64)
    } else {
        format!("{:.1} kB", bytes as f64 / 1024.0)
    }
}

/// Build the cdylib and return its path.
fn build_library(root: &Path, debug: bool) -> Result<PathBuf, String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(root).args(["build", "-p", "fmu-core"]);
    if !debug {
        // `cargo xtask` has just built xtask (release) and with it fmu-core:
        // selecting xtask too gives fmu-core's dependencies the same features
        // (cargo unifies them over the selected packages), so that build is
        // reused. With `-p fmu-core` alone serde_json, memchr and syn get
        // other features, fmu-core is rebuilt, and the next `cargo xtask`
        // rebuilds it again (`dirty: UnitDependencyInfoChanged`).
        cmd.args(["-p", "xtask", "--release"]);
    }
    let profile = if debug { "debug" } else { "release" };
    println!("building the shared library ({profile}) ...");
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {}: {e}", Path::new(&cargo).display()))?;
    if !status.success() {
        return Err(format!("cargo build -p fmu-core failed ({status})"));
    }
    let lib = target_dir(root)
        .join(profile)
        .join("libaxial_piston_fmu.so");
    if !lib.is_file() {
        return Err(format!(
            "{}: the library was not produced by the build",
            lib.display()
        ));
    }
    Ok(lib)
}

/// The glibc baseline of the shipped linux64 library (manylinux2014).
const GLIBC_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";

/// `cargo-zigbuild` on PATH or in `<root>/.venv-build/bin` (where
/// `scripts/venv.sh` installs it), with the PATH that finds its zig.
fn zigbuild(root: &Path) -> Option<(PathBuf, std::ffi::OsString)> {
    let tools = root.join(".venv-build").join("bin");
    let path = std::env::var_os("PATH").unwrap_or_default();
    let mut dirs = vec![tools];
    dirs.extend(std::env::split_paths(&path));
    let exe = dirs
        .iter()
        .map(|d| d.join("cargo-zigbuild"))
        .find(|p| p.is_file())?;
    let path = std::env::join_paths(&dirs).ok()?;
    Some((exe, path))
}

/// Build the library to ship against the glibc 2.17 baseline with
/// cargo-zigbuild; `None` (and a warning) when it is not installed.
/// Paths are remapped so that the library does not depend on where the
/// workspace and the cargo registry live.
fn build_baseline_library(root: &Path) -> Result<Option<PathBuf>, String> {
    let Some((exe, path)) = zigbuild(root) else {
        eprintln!(
            "warning: cargo-zigbuild not found (PATH, .venv-build/bin): the FMUs ship the \
             host-built library, which needs the host's glibc; `source scripts/venv.sh && \
             ensure_build_tools` installs it"
        );
        return Ok(None);
    };
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))
        .unwrap_or_default();
    let flags = format!(
        "--remap-path-prefix={}=/workspace --remap-path-prefix={}=/cargo",
        root.display(),
        cargo_home.display()
    );
    println!(
        "building the shipped library against glibc 2.17 ({GLIBC_TARGET}, cargo-zigbuild) ..."
    );
    let status = Command::new(&exe)
        .current_dir(root)
        .env("PATH", path)
        .env("RUSTFLAGS", flags)
        .args([
            "zigbuild",
            "--release",
            "-p",
            "fmu-core",
            "--target",
            GLIBC_TARGET,
        ])
        .status()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    if !status.success() {
        return Err(format!("cargo zigbuild -p fmu-core failed ({status})"));
    }
    let lib = target_dir(root)
        .join("x86_64-unknown-linux-gnu")
        .join("release")
        .join("libaxial_piston_fmu.so");
    if !lib.is_file() {
        return Err(format!(
            "{}: the library was not produced by the build",
            lib.display()
        ));
    }
    Ok(Some(lib))
}

/// Add the datasheet to every machine FMU's documentation, on all cores,
/// cached in `target/datasheet-cache`; prints the time taken.
/// When `all_read` (every description could be read), cached sections no
/// description of this build uses are removed.
fn datasheets(root: &Path, preps: &mut [fmu_export::Prepared], all_read: bool) -> Vec<String> {
    let cache = target_dir(root).join("datasheet-cache");
    let jobs = std::thread::available_parallelism().map_or(1, |n| n.get());
    let t0 = std::time::Instant::now();
    let mut errors = fmu_export::add_datasheets(preps, Some(&cache), jobs);
    let n = preps.iter().filter(|p| p.datasheet.is_some()).count();
    println!(
        "datasheets of {n} machine and unit FMU(s) in {:.1} s ({jobs} thread(s), cache {})",
        t0.elapsed().as_secs_f64(),
        rel(root, &cache)
    );
    if all_read && errors.is_empty() {
        // keep only the sections of this build's descriptions
        let keys: Result<Vec<String>, String> = preps
            .iter()
            .filter(|p| p.datasheet.is_some())
            .map(|p| fmu_export::datasheet::cache::key(&p.bytes, &p.resources))
            .collect();
        match keys.and_then(|k| fmu_export::datasheet::cache::prune(&cache, &k)) {
            Ok(0) => {}
            Ok(r) => println!("removed {r} datasheet(s) of earlier builds from the cache"),
            Err(e) => errors.push(e),
        }
    }
    errors
}

fn build_fmus(debug: bool, native: bool, binaries: Option<&str>) -> Result<(), String> {
    let root = workspace_root();
    let extra = match binaries {
        Some(d) => fmu_export::binaries::binaries_in(Path::new(d))?,
        None => Vec::new(),
    };
    let machines = root.join("machines");
    let snap_dir = root.join("modelDescription");
    let out_dir = root.join("build").join("fmus");
    let files = description_files(&machines)?;
    let mut lib = build_library(&root, debug)?;
    if !debug && !native {
        if let Some(baseline) = build_baseline_library(&root)? {
            lib = baseline;
        }
    }
    println!("shipping {}", rel(&root, &lib));
    if files.is_empty() {
        println!(
            "no description files in {}; nothing to pack",
            rel(&root, &machines)
        );
        return Ok(());
    }
    let lib_bytes = fmu_export::read_library(&lib)?;
    std::fs::create_dir_all(&snap_dir)
        .map_err(|e| format!("{}: cannot create: {e}", snap_dir.display()))?;
    let mut failures: Vec<String> = Vec::new();
    let mut owner: BTreeMap<String, PathBuf> = BTreeMap::new();
    let mut registries = BTreeMap::new();
    let mut all_read = true;
    let mut paths = Vec::new();
    let mut preps = Vec::new();
    for f in &files {
        match fmu_export::prepare(f) {
            Ok(p) => {
                paths.push(f);
                preps.push(p);
            }
            Err(e) => {
                all_read = false;
                failures.push(e);
            }
        }
    }
    failures.extend(datasheets(&root, &mut preps, all_read));
    for (f, p) in paths.into_iter().zip(preps) {
        for w in &p.warnings {
            eprintln!("warning: {}", rel_text(&root, w));
        }
        let id = p.desc.model_identifier.clone();
        if let Some(first) = owner.get(&id) {
            failures.push(format!(
                "{}: field 'model_identifier': '{id}' is already used by {}",
                rel(&root, f),
                rel(&root, first)
            ));
            continue;
        }
        owner.insert(id.clone(), f.clone());
        registries.insert(id.clone(), p.registry.clone());
        let fmu = match fmu_export::write_fmu_with(&p, &lib_bytes, &extra, &out_dir) {
            Ok(fmu) => fmu,
            Err(e) => {
                failures.push(e);
                continue;
            }
        };
        let size = std::fs::metadata(&fmu)
            .map(|m| size_text(m.len()))
            .unwrap_or_default();
        println!("packed {} ({size})", rel(&root, &fmu));
        let snap = snap_dir.join(format!("{id}.xml"));
        if std::fs::read_to_string(&snap).ok().as_deref() != Some(p.xml.as_str()) {
            match fmu_export::write_atomically(&snap, p.xml.as_bytes()) {
                Ok(()) => println!("updated {}", rel(&root, &snap)),
                Err(e) => failures.push(e),
            }
        }
    }
    if all_read {
        for (id, p) in snapshot_files(&snap_dir)? {
            if !owner.contains_key(&id) {
                match std::fs::remove_file(&p) {
                    Ok(()) => println!(
                        "removed stale {} (no description has model_identifier '{id}')",
                        rel(&root, &p)
                    ),
                    Err(e) => failures.push(format!(
                        "{}: cannot remove stale snapshot: {e}",
                        p.display()
                    )),
                }
            }
        }
    }
    // System studies (SSP) from studies/*.json, with the FMUs just packed.
    let ssp_dir = root.join("build").join("ssp");
    let studies = fmu_export::ssp::study_files(&root.join("studies"))?;
    let mut n_ssp = 0;
    for s in &studies {
        match fmu_export::ssp::write_ssp(s, &registries, &out_dir, &ssp_dir) {
            Ok(p) => {
                n_ssp += 1;
                println!("wrote {}", rel(&root, &p));
            }
            Err(e) => failures.push(e),
        }
    }
    if failures.is_empty() {
        println!("{} FMU(s) in {}", owner.len(), rel(&root, &out_dir));
        if n_ssp > 0 {
            println!("{n_ssp} system stud(ies) in {}", rel(&root, &ssp_dir));
        }
        Ok(())
    } else {
        for f in &failures {
            eprintln!("error: {f}");
        }
        Err(format!(
            "{} problem(s); {} of {} description file(s) packed",
            failures.len(),
            owner.len(),
            files.len()
        ))
    }
}

fn check() -> Result<(), String> {
    let root = workspace_root();
    let machines = root.join("machines");
    let c = check_snapshots(&machines, &root.join("modelDescription"))?;
    if c.checked == 0 {
        println!("no description files in {}", rel(&root, &machines));
    }
    if c.problems.is_empty() {
        println!("{} snapshot(s) up to date", c.checked);
        return Ok(());
    }
    for p in &c.problems {
        eprintln!("error: {p}");
    }
    Err(format!(
        "{} snapshot problem(s); run `cargo xtask build-fmus` and commit modelDescription/",
        c.problems.len()
    ))
}

/// `build-fmus` options: (debug, native, binaries folder).
fn build_options<'a>(args: &[&'a str]) -> Result<(bool, bool, Option<&'a str>), String> {
    let (mut debug, mut native, mut bins) = (false, false, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match *a {
            "--native" => native = true,
            "--debug" => {
                debug = true;
                native = true;
            }
            "--binaries" => bins = Some(*it.next().ok_or("--binaries needs a folder")?),
            s if s.starts_with("--binaries=") => bins = Some(&s["--binaries=".len()..]),
            other => return Err(format!("unknown option for build-fmus: {other}")),
        }
    }
    Ok((debug, native, bins))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        [] | ["help" | "-h" | "--help"] | [_, "-h" | "--help"] => {
            print!("{HELP}");
            return if args.is_empty() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
        ["build-fmus", rest @ ..] => match build_options(rest) {
            Ok((debug, native, bins)) => build_fmus(debug, native, bins),
            Err(e) => {
                eprintln!("error: {e}\n\nRun `cargo xtask --help` for usage.");
                return ExitCode::from(2);
            }
        },
        ["check-snapshots"] => check(),
        other => {
            eprintln!(
                "error: unknown command or option: {}\n\nRun `cargo xtask --help` for usage.",
                other.join(" ")
            );
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
