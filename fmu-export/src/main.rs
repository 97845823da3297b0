//! `fmu-export`: pack description files into FMI 2.0 Co-Simulation FMUs,
//! and the parameter library's command-line interface (see [`ui`]).

mod ui;

use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const HELP: &str = "\
fmu-export: pack description files (machines/*.json) into FMI 2.0 Co-Simulation FMUs

USAGE:
    fmu-export build --lib <LIB.so> --out <DIR> [--binary <PLATFORM>=<FILE>]... <DESC.json>...
    fmu-export xml <DESC.json>
    fmu-export list [--machines <DIR>]
    fmu-export show <MACHINE> [--group <G>] [--units file|display|si]
    fmu-export build-one <MACHINE> --out <DIR> [--set <NAME>=<VALUE>[UNIT]]... [--id <ID>] [--lib <LIB.so>]
    fmu-export transform <MACHINE> --modules <SLOT>=<CHOICE>[,...] --out <FILE> [--id <ID>]
    fmu-export pulsation-table <MACHINE>... | --all [--check]
    fmu-export build-ssp <STUDY.json>... [--fmu-dir <DIR>] [--out <DIR>]
    fmu-export datasheet <MACHINE> [--out <FILE.html>] [--cache <DIR>]
    fmu-export unit-files [--check]
    fmu-export <COMMAND> --help
    fmu-export --help

PARAMETER LIBRARY (the thesis's user interface; <MACHINE> is a model identifier such
as PVplus_360 or the path of a description file; the library folder is
<workspace>/machines unless --machines <DIR> is given):
    list        The series and sizes in the library, with their model identifiers.
    show        A machine's parameter sheet: module choices and alternatives, every
                parameter by section with value, unit, range, provenance and note.
    build-one   Build an FMU of a machine with parameters changed by --set, into a new
                file (<ID>_custom.fmu by default); the library file is never modified.
    transform   Write a description file for a new machine: another machine with its
                module choices switched, parameters added and dropped to suit.
    pulsation-table
                Derive a machine's pulsation tables from its piston model and write
                them into the library (provenance 'derived').
    datasheet   Write a machine FMU's documentation page with its datasheet
                (efficiencies, rated point, response times, flow ripple), simulated.
    unit-files  Write the library's unit description files (machines/units/): each
                machine with its usual controller, sized for the size.
    Run `fmu-export <COMMAND> --help` for every option of a command.

PACKING:
    build   Check each description file and pack it into <DIR>/<modelIdentifier>.fmu.
            Every good file is built even when others fail; each failure is reported
            with the file and field at fault, and the exit status is then non-zero.
            An FMU is written atomically (temporary file, then rename), so a failed
            build never damages an FMU built before.
    xml     Print the modelDescription.xml a description file gives, without packing.

OPTIONS (build):
    --lib <LIB.so>   The shared library built from fmu-core
                     (target/release/libaxial_piston_fmu.so); copied into each FMU as
                     binaries/linux64/<modelIdentifier>.so.
    --out <DIR>      Folder the FMUs are written to; created if missing.
    --binary <PLATFORM>=<FILE>
                     A prebuilt fmu-core library of another platform, packed into each
                     FMU as binaries/<PLATFORM>/<modelIdentifier>.<ext>: win64=<x.dll>
                     (a PE file), darwin64=<x.dylib> (Mach-O). Repeat per platform.
                     See the README, section Other platforms.
    <DESC.json>...   One or more description files. Extra resources a file lists are
                     taken from the folder 'resources/' beside it.
    -h, --help       Print this help.

EXIT STATUS:
    0 when every file was handled, 1 when any failed, 2 on a usage error.

Maintainers normally run `cargo xtask build-fmus`, which builds the library and packs
every machines/*.json into build/fmus/.
";

enum Cmd {
    Help,
    SubHelp(&'static str),
    Build {
        lib: PathBuf,
        out: PathBuf,
        binaries: Vec<String>,
        files: Vec<PathBuf>,
    },
    Xml {
        file: PathBuf,
    },
}

fn parse_args(args: &[String]) -> Result<Cmd, String> {
    let Some(cmd) = args.first() else {
        return Err("no command given".into());
    };
    match cmd.as_str() {
        "-h" | "--help" => Ok(Cmd::Help),
        "help" => match args.get(1).and_then(|c| ui::help_of(c)) {
            Some(h) => Ok(Cmd::SubHelp(h)),
            None => Ok(Cmd::Help),
        },
        "build" => {
            let (mut lib, mut out, mut files) = (None, None, Vec::new());
            let mut binaries = Vec::new();
            let mut it = args[1..].iter();
            while let Some(a) = it.next() {
                match a.as_str() {
                    "-h" | "--help" => return Ok(Cmd::Help),
                    "--lib" => lib = Some(it.next().ok_or("--lib needs a path")?.into()),
                    "--out" => out = Some(it.next().ok_or("--out needs a folder")?.into()),
                    "--binary" => {
                        binaries.push(it.next().ok_or("--binary needs PLATFORM=FILE")?.to_string())
                    }
                    s if s.starts_with("--binary=") => binaries.push(s["--binary=".len()..].into()),
                    s if s.starts_with("--lib=") => lib = Some(s["--lib=".len()..].into()),
                    s if s.starts_with("--out=") => out = Some(s["--out=".len()..].into()),
                    s if s.starts_with('-') && s != "-" => {
                        return Err(format!("unknown option '{s}'"))
                    }
                    s => files.push(PathBuf::from(s)),
                }
            }
            let lib = lib.ok_or("build needs --lib <LIB.so>")?;
            let out = out.ok_or("build needs --out <DIR>")?;
            if files.is_empty() {
                return Err("build needs at least one description file".into());
            }
            Ok(Cmd::Build {
                lib,
                out,
                binaries,
                files,
            })
        }
        "xml" => match &args[1..] {
            [h] if h == "-h" || h == "--help" => Ok(Cmd::Help),
            [f] => Ok(Cmd::Xml { file: f.into() }),
            _ => Err("xml needs exactly one description file".into()),
        },
        other => Err(format!("unknown command '{other}'")),
    }
}

/// Human-readable size.
fn size_of(path: &Path) -> String {
    match std::fs::metadata(path) {
        Ok(m) if m.len() >= 1 << 20 => format!("{:.1} MB", m.len() as f64 / (1u64 << 20) as f64),
        Ok(m) => format!("{:.1} kB", m.len() as f64 / 1024.0),
        Err(_) => "size unknown".into(),
    }
}

/// Build every file; returns the number of failures.
fn build_all(lib: &Path, out: &Path, binaries: &[String], files: &[PathBuf]) -> usize {
    let mut failed = 0;
    let specs: Vec<&str> = binaries.iter().map(String::as_str).collect();
    let extra = match fmu_export::binaries::parse_binary_args(&specs) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("error: {e}");
            return files.len();
        }
    };
    let lib_bytes = match fmu_export::read_library(lib) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("error: {e}");
            return files.len();
        }
    };
    // Two files with the same model identifier would overwrite each other.
    let mut owner: HashMap<String, PathBuf> = HashMap::new();
    for f in files {
        let prepared = match fmu_export::prepare(f).and_then(|mut p| {
            p.add_datasheet(None)?;
            Ok(p)
        }) {
            Ok(p) => p,
            Err(e) => {
                eprintln!("error: {e}");
                failed += 1;
                continue;
            }
        };
        let id = prepared.desc.model_identifier.clone();
        if let Some(first) = owner.get(&id) {
            eprintln!(
                "error: {}: field 'model_identifier': '{id}' is already used by {}",
                f.display(),
                first.display()
            );
            failed += 1;
            continue;
        }
        owner.insert(id, f.clone());
        match fmu_export::write_fmu_with(&prepared, &lib_bytes, &extra, out) {
            Ok(p) => println!("packed {} ({})", p.display(), size_of(&p)),
            Err(e) => {
                eprintln!("error: {e}");
                failed += 1;
            }
        }
    }
    failed
}

const SSP_HELP: &str = "\
fmu-export build-ssp <STUDY.json>... [--fmu-dir <DIR>] [--out <DIR>] [--machines <DIR>]

Check system-study descriptions (studies/*.json: FMU instances, connections,
system inputs, parameter values) against the variables of their FMUs and write
<DIR>/<name>.ssp (SSP 1.0: SystemStructure.ssd with inline parameter bindings,
the FMUs under resources/). Errors name the file and the entry.
    --fmu-dir <DIR>    folder of the built FMUs (default build/fmus)
    --out <DIR>        output folder (default build/ssp)
    --machines <DIR>   description files of the FMUs (default machines)
`cargo xtask build-fmus` runs this for every studies/*.json.
";

/// `fmu-export build-ssp`: exit 0 when every study was written, 1 when one
/// failed, 2 on a usage error.
fn build_ssp(args: &[String]) -> ExitCode {
    let (mut files, mut fmu_dir, mut out, mut machines) = (
        Vec::new(),
        PathBuf::from("build/fmus"),
        PathBuf::from("build/ssp"),
        PathBuf::from("machines"),
    );
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut val = |name: &str| {
            it.next()
                .map(PathBuf::from)
                .ok_or_else(|| format!("{name} needs a value"))
        };
        let r = match a.as_str() {
            "-h" | "--help" => {
                print!("{SSP_HELP}");
                return ExitCode::SUCCESS;
            }
            "--fmu-dir" => val("--fmu-dir").map(|v| fmu_dir = v),
            "--out" => val("--out").map(|v| out = v),
            "--machines" => val("--machines").map(|v| machines = v),
            f if !f.starts_with('-') => {
                files.push(PathBuf::from(f));
                Ok(())
            }
            other => Err(format!("unknown option '{other}'")),
        };
        if let Err(e) = r {
            eprintln!("error: {e}\n\n{SSP_HELP}");
            return ExitCode::from(2);
        }
    }
    if files.is_empty() {
        eprintln!("error: no study file given\n\n{SSP_HELP}");
        return ExitCode::from(2);
    }
    let descs = match fmu_export::snapshots::description_files(&machines) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut registries = std::collections::BTreeMap::new();
    for d in descs {
        if let Ok(p) = fmu_export::prepare(&d) {
            registries.insert(p.desc.model_identifier.clone(), p.registry);
        }
    }
    let mut failed = false;
    for f in &files {
        match fmu_export::ssp::write_ssp(f, &registries, &fmu_dir, &out) {
            Ok(p) => println!("wrote {}", p.display()),
            Err(e) => {
                eprintln!("error: {e}");
                failed = true;
            }
        }
    }
    if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().is_some_and(|c| c == "build-ssp") {
        return build_ssp(&args[1..]);
    }
    if let Some(c) = args.first().filter(|c| ui::is_command(c)) {
        return ui::main(c, &args[1..]);
    }
    let cmd = match parse_args(&args) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("error: {e}\n\nRun `fmu-export --help` for usage.");
            return ExitCode::from(2);
        }
    };
    match cmd {
        Cmd::Help => {
            print!("{HELP}");
            ExitCode::SUCCESS
        }
        Cmd::SubHelp(h) => {
            print!("{h}");
            ExitCode::SUCCESS
        }
        Cmd::Xml { file } => match fmu_export::model_description_for_file(&file) {
            Ok((_, xml)) => {
                let mut so = std::io::stdout().lock();
                if so
                    .write_all(xml.as_bytes())
                    .and_then(|_| so.flush())
                    .is_err()
                {
                    return ExitCode::FAILURE;
                }
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::FAILURE
            }
        },
        Cmd::Build {
            lib,
            out,
            binaries,
            files,
        } => {
            let failed = build_all(&lib, &out, &binaries, &files);
            if failed > 0 {
                eprintln!(
                    "{failed} of {} description file(s) failed; their FMUs were not written",
                    files.len()
                );
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            }
        }
    }
}
