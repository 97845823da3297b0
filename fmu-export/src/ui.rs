//! The parameter library's command-line interface (the thesis's Excel user
//! interface, section 5.2): `list`, `show`, `build-one`, `transform`.
//!
//! Everything here is driven by the variable registry that
//! `axial_piston_fmu::models::registry_for` builds from a description file and
//! by the description files themselves: no parameter name, group or module
//! slot is written into this file, so new series, slots and renamed
//! parameters appear here without a change.
//!
//! The library files are never written: `build-one` packs a modified copy
//! from a temporary folder (the thesis's "current model" sheet) and
//! `transform` writes a new file and refuses to overwrite its source.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};

use axial_piston_fmu::description::{Description, ParamEntry};
use axial_piston_fmu::registry::{Causality, Provenance, Registry, Start, VarType, Variable};
use axial_piston_fmu::units;
use fmu_export::fmt::fmt_human;

/// `models::registry_for` with its error as message text (what this file
/// parses today; the typed `BuildError` problems replace that parsing).
fn registry_for(desc: &Description, res_dir: Option<&Path>) -> Result<Registry, String> {
    axial_piston_fmu::models::registry_for(desc, res_dir).map_err(|e| e.to_string())
}

/// Print a line to stdout; a closed pipe (`fmu-export show X | head`) ends
/// the output quietly instead of panicking.
macro_rules! say {
    ($($t:tt)*) => { emit(&format!("{}\n", format_args!($($t)*))) };
}

macro_rules! say_raw {
    ($($t:tt)*) => { emit(&format!($($t)*)) };
}

fn emit(s: &str) {
    use std::io::Write;
    let mut so = std::io::stdout().lock();
    let _ = so.write_all(s.as_bytes());
}

/// The subcommands this module handles.
pub const COMMANDS: &[&str] = &["list", "show", "build-one", "transform"];

/// Default shared library, relative to the workspace.
const DEFAULT_LIB: &str = "target/release/libaxial_piston_fmu.so";

/// Note written on a value given with `--set`.
pub const SET_NOTE: &str = "set on the command line";

pub const LIST_HELP: &str = "\
fmu-export list: the machines in the parameter library

USAGE:
    fmu-export list [--machines <DIR>]

Prints one row per description file in the library folder, sorted by series and
size: series, size, model identifier (what the other commands take), the
catalogue displacement when the file gives one, and the file. A file that does
not build is listed with the first problem found in it.

OPTIONS:
    --machines <DIR>   The library folder (default: <workspace>/machines).
    -h, --help         Print this help.
";

pub const SHOW_HELP: &str = "\
fmu-export show: a machine's parameter sheet

USAGE:
    fmu-export show <MACHINE> [--group <G>] [--units file|display|si] [--machines <DIR>]

Prints the module choices (with the alternatives each slot allows), then every
parameter grouped into the sections of the thesis's parameter sheet, in model
order: name, value, unit, allowed range, provenance (thesis, catalogue,
derived, assumed) with its note, and description. A parameter the file does
not give is marked 'default' (the model's own value). The sheet ends with a
count of the values by provenance, so you see how much is assumed.

ARGUMENTS:
    <MACHINE>          A model identifier from `fmu-export list` (e.g. PVplus_360),
                       or the path of a description file (*.json).

OPTIONS:
    --group <G>        Only the sections whose name contains G (case-insensitive),
                       e.g. --group spring.
    --units <U>        Unit of the values and ranges:
                         file     the unit the description file writes (default;
                                  the display unit for values the file omits),
                         display  the display unit the FMU proposes (bar, deg, mm, ...),
                         si       SI units (Pa, rad, m, ...), as inside the FMU.
    --machines <DIR>   The library folder (default: <workspace>/machines).
    -h, --help         Print this help.
";

pub const BUILD_ONE_HELP: &str = "\
fmu-export build-one: build an FMU of a library machine with changed parameters

USAGE:
    fmu-export build-one <MACHINE> --out <DIR> [--set <NAME>=<VALUE>[UNIT]]...
                         [--id <IDENTIFIER>] [--lib <LIB.so>] [--machines <DIR>]

Copies the machine's description with your changes into a temporary folder (the
thesis's 'current model' sheet) and packs it into <DIR>/<IDENTIFIER>.fmu. The
library file is never modified. Each changed value gets provenance 'assumed' with
the note 'set on the command line'; the FMU's documentation shows it.

ARGUMENTS:
    <MACHINE>          A model identifier from `fmu-export list` (e.g. PVplus_360),
                       or the path of a description file (*.json).

OPTIONS:
    --out <DIR>        Folder the FMU is written to; created if missing.
    --set <N>=<V>[U]   Change parameter N to value V in unit U; repeat for more.
                       Examples: --set swivel.beta_max=18deg
                                 --set machine.pressure_rated=320bar
                                 --set friction.coulomb=12
                       Without a unit the value is in the unit the description file
                       writes for that parameter (SI if the file omits it). The unit
                       must be the parameter's SI unit or one of its display units;
                       the value must lie in the parameter's range. `fmu-export show`
                       lists the names, units and ranges.
    --id <IDENTIFIER>  Model identifier of the new FMU (letters, digits, '_'); default
                       <MACHINE's identifier>_custom, so the library's own FMU name is
                       used only when you ask for it here.
    --lib <LIB.so>     The shared library built from fmu-core (default:
                       <workspace>/target/release/libaxial_piston_fmu.so; build it with
                       cargo build --release -p fmu-core).
    --machines <DIR>   The library folder (default: <workspace>/machines).
    -h, --help         Print this help.
";

pub const TRANSFORM_HELP: &str = "\
fmu-export transform: a new machine from a library machine with other modules

USAGE:
    fmu-export transform <MACHINE> --modules <SLOT>=<CHOICE>[,<SLOT>=<CHOICE>]... --out <FILE>
                         [--id <IDENTIFIER>] [--title <T>] [--series <S>] [--size <S>]
                         [--force] [--machines <DIR>]

Writes a description file for a new machine: <MACHINE>'s description with the
module choices switched. Parameters the new modules no longer use are dropped;
those they keep are kept. Parameters the new modules need are copied from another
library machine that has them (provenance 'assumed', note 'copied from <machine>
as a starting point'); any that no library machine has are written with value
null and listed: fill them in, the file does not build until then.
`fmu-export show <MACHINE>` lists the slots and the choices each allows.

ARGUMENTS:
    <MACHINE>          A model identifier from `fmu-export list` (e.g. PVplus_360),
                       or the path of a description file (*.json).

OPTIONS:
    --modules <LIST>   Module choices to switch, e.g. --modules servo_spring=none or
                       --modules servo_spring=none,pulsation=off; may be repeated.
    --out <FILE>       The description file to write. An existing file is not
                       replaced unless --force is given; <MACHINE>'s own file never.
    --id <IDENTIFIER>  Model identifier of the new machine; default: the file name
                       of <FILE> without .json if it is a valid identifier, else
                       <MACHINE's identifier>_transformed.
    --title <T>        Title of the new machine (default: derived from <MACHINE>'s).
    --series <S>       Series of the new machine (default: none).
    --size <S>         Size of the new machine (default: none).
    --force            Replace <FILE> if it exists.
    --machines <DIR>   The library folder, also searched for parameter values
                       (default: <workspace>/machines).
    -h, --help         Print this help.

Extra resources (the pulsation table) stay listed as in <MACHINE>; they are
looked up in the folder resources/ beside <FILE>.
";

/// Help text of a subcommand.
pub fn help_of(cmd: &str) -> Option<&'static str> {
    match cmd {
        "list" => Some(LIST_HELP),
        "show" => Some(SHOW_HELP),
        "build-one" => Some(BUILD_ONE_HELP),
        "transform" => Some(TRANSFORM_HELP),
        _ => None,
    }
}

/// A command's failure: a usage error (exit status 2) or a failure (1).
#[derive(Debug)]
pub enum UiError {
    Usage(String),
    Failed(String),
}

type R<T> = Result<T, UiError>;

fn failed<T>(msg: impl Into<String>) -> R<T> {
    Err(UiError::Failed(msg.into()))
}

fn usage<T>(msg: impl Into<String>) -> R<T> {
    Err(UiError::Usage(msg.into()))
}

/// Run a subcommand of [`COMMANDS`] with its arguments; prints its output
/// and any error, and returns the exit status.
pub fn main(cmd: &str, args: &[String]) -> ExitCode {
    let r = match cmd {
        "list" => cmd_list(args),
        "show" => cmd_show(args),
        "build-one" => cmd_build_one(args),
        "transform" => cmd_transform(args),
        other => usage(format!("unknown command '{other}'")),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(UiError::Usage(e)) => {
            eprintln!("error: {e}\n\nRun `fmu-export {cmd} --help` for usage.");
            ExitCode::from(2)
        }
        Err(UiError::Failed(e)) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

// ---------------------------------------------------------------- arguments

/// Parsed options of one subcommand.
#[derive(Debug, Default)]
struct Opts {
    positional: Vec<String>,
    values: Vec<(String, String)>,
    flags: BTreeSet<String>,
    help: bool,
}

impl Opts {
    fn all(&self, name: &str) -> Vec<&str> {
        self.values
            .iter()
            .filter(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
            .collect()
    }
    fn single(&self, name: &str) -> R<Option<&str>> {
        let v = self.all(name);
        if v.len() > 1 {
            return usage(format!("{name} is given {} times; give it once", v.len()));
        }
        Ok(v.first().copied())
    }
    fn machine(&self, cmd: &str) -> R<&str> {
        match self.positional.as_slice() {
            [m] => Ok(m),
            [] => usage(format!(
                "{cmd} needs a machine: a model identifier from `fmu-export list` or a description file"
            )),
            more => usage(format!(
                "{cmd} takes one machine, got {}: {}",
                more.len(),
                more.join(" ")
            )),
        }
    }
}

/// Split `args` into positionals, options with a value (`--x V` or
/// `--x=V`) and flags; an unknown option is a usage error naming it.
fn parse_opts(args: &[String], with_value: &[&str], flags: &[&str]) -> R<Opts> {
    let mut o = Opts::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "-h" || a == "--help" {
            o.help = true;
            continue;
        }
        if a.starts_with("--") {
            let (name, inline) = match a.split_once('=') {
                Some((n, v)) => (n, Some(v.to_string())),
                None => (a.as_str(), None),
            };
            if with_value.contains(&name) {
                let v = match inline {
                    Some(v) => v,
                    None => match it.next() {
                        Some(v) => v.clone(),
                        None => return usage(format!("{name} needs a value")),
                    },
                };
                o.values.push((name.to_string(), v));
            } else if flags.contains(&name) && inline.is_none() {
                o.flags.insert(name.to_string());
            } else {
                let known: Vec<&str> = with_value.iter().chain(flags).copied().collect();
                return usage(format!(
                    "unknown option '{a}'; options: {}",
                    known.join(", ")
                ));
            }
        } else if a.starts_with('-') && a.len() > 1 {
            return usage(format!("unknown option '{a}'"));
        } else {
            o.positional.push(a.clone());
        }
    }
    Ok(o)
}

// ---------------------------------------------------------------- library

/// The workspace: the first folder above the current one with a
/// `Cargo.toml` and a `machines/` folder, else the one this binary was
/// built from.
pub fn workspace_root() -> PathBuf {
    if let Ok(cwd) = std::env::current_dir() {
        for d in cwd.ancestors() {
            if d.join("Cargo.toml").is_file() && d.join("machines").is_dir() {
                return d.to_path_buf();
            }
        }
    }
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap_or_else(|| Path::new("."))
        .to_path_buf()
}

fn machines_dir(o: &Opts) -> R<PathBuf> {
    match o.single("--machines")? {
        Some(d) => Ok(PathBuf::from(d)),
        None => Ok(workspace_root().join("machines")),
    }
}

/// A path for people: relative to the current folder when inside it.
fn shown_path(p: &Path) -> String {
    if let Ok(cwd) = std::env::current_dir() {
        if let Ok(rel) = p.strip_prefix(&cwd) {
            return rel.display().to_string();
        }
    }
    p.display().to_string()
}

/// One description file of the library.
struct LibEntry {
    path: PathBuf,
    desc: Result<Description, String>,
}

fn read_description(path: &Path) -> Result<Description, String> {
    let text = fs::read_to_string(path).map_err(|e| format!("cannot read: {e}"))?;
    Description::parse(&text)
}

/// Every `*.json` in the library folder, by file name.
fn scan(dir: &Path) -> R<Vec<LibEntry>> {
    let rd = match fs::read_dir(dir) {
        Ok(rd) => rd,
        Err(e) => {
            return failed(format!(
                "cannot read the machine library folder '{}': {e} (give it with --machines <DIR>)",
                dir.display()
            ))
        }
    };
    let mut paths: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "json"))
        .collect();
    paths.sort();
    Ok(paths
        .into_iter()
        .map(|path| LibEntry {
            desc: read_description(&path),
            path,
        })
        .collect())
}

fn looks_like_path(arg: &str) -> bool {
    arg.ends_with(".json") || arg.contains('/') || arg.contains(std::path::MAIN_SEPARATOR)
}

/// The description file a machine argument names: a path, or a model
/// identifier of the library (exact, then ignoring case, then the file name).
fn resolve(arg: &str, dir: &Path) -> R<PathBuf> {
    if looks_like_path(arg) {
        let p = PathBuf::from(arg);
        if p.is_file() {
            return Ok(p);
        }
        return failed(format!("description file '{arg}' does not exist"));
    }
    let lib = scan(dir)?;
    let ids: Vec<(String, &LibEntry)> = lib
        .iter()
        .filter_map(|e| {
            e.desc
                .as_ref()
                .ok()
                .map(|d| (d.model_identifier.clone(), e))
        })
        .collect();
    if let Some((_, e)) = ids.iter().find(|(id, _)| id == arg) {
        return Ok(e.path.clone());
    }
    let lower = arg.to_lowercase();
    let by_case: Vec<&(String, &LibEntry)> = ids
        .iter()
        .filter(|(id, _)| id.to_lowercase() == lower)
        .collect();
    if let [(_, e)] = by_case.as_slice() {
        return Ok(e.path.clone());
    }
    if let Some(e) = lib.iter().find(|e| {
        e.path
            .file_stem()
            .is_some_and(|s| s.to_string_lossy().to_lowercase() == lower)
    }) {
        if e.desc.is_ok() {
            return Ok(e.path.clone());
        }
    }
    let names: Vec<String> = ids.iter().map(|(id, _)| id.clone()).collect();
    let close = close_matches(arg, &names);
    let hint = if close.is_empty() {
        if names.is_empty() {
            " (the folder has no description files)".to_string()
        } else {
            format!("; the library has: {}", names.join(", "))
        }
    } else {
        format!("; did you mean {}?", close.join(", "))
    };
    failed(format!(
        "unknown machine '{arg}' in {}{hint} (`fmu-export list` shows them all)",
        shown_path(dir)
    ))
}

/// A description with its registry.
struct Loaded {
    path: PathBuf,
    /// The file as JSON (fields this tool does not know are kept from it).
    raw: serde_json::Value,
    desc: Description,
    res_dir: PathBuf,
    registry: Registry,
}

fn indent(text: &str) -> String {
    text.lines()
        .map(|l| format!("  {l}"))
        .collect::<Vec<_>>()
        .join("\n")
}

fn load(path: &Path) -> R<Loaded> {
    let desc = match read_description(path) {
        Ok(d) => d,
        Err(e) => return failed(format!("{}: {e}", shown_path(path))),
    };
    let res_dir = fmu_export::pack::resources_dir_of(path);
    match registry_for(&desc, Some(&res_dir)) {
        Ok(registry) => Ok(Loaded {
            path: path.to_path_buf(),
            raw: fs::read_to_string(path)
                .ok()
                .and_then(|t| serde_json::from_str(&t).ok())
                .unwrap_or(serde_json::Value::Null),
            desc,
            res_dir,
            registry,
        }),
        Err(e) => failed(format!(
            "{} does not build:\n{}",
            shown_path(path),
            indent(&e)
        )),
    }
}

// ---------------------------------------------------------------- suggestions

/// Edit distance (Levenshtein) between two strings.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// Names close to `wanted`: a small edit distance (of the whole name or
/// its last dotted part) or one containing the other; best first, at most 5.
pub fn close_matches(wanted: &str, names: &[String]) -> Vec<String> {
    let w = wanted.to_lowercase();
    let w_last = w.rsplit('.').next().unwrap_or(&w).to_string();
    let limit = |s: &str| (s.chars().count() / 3).max(2);
    let mut scored: Vec<(usize, &String)> = names
        .iter()
        .filter_map(|n| {
            let l = n.to_lowercase();
            let last = l.rsplit('.').next().unwrap_or(&l);
            let d_full = edit_distance(&w, &l);
            let d_last = edit_distance(&w_last, last);
            if d_full <= limit(&w) {
                Some((d_full, n))
            } else if d_last <= limit(&w_last).min(2) {
                Some((d_last + 1, n))
            } else if w.len() >= 3 && (l.contains(&w) || (w.contains(&l) && l.len() >= 3)) {
                Some((limit(&w) + 1, n))
            } else {
                None
            }
        })
        .collect();
    scored.sort();
    scored.into_iter().take(5).map(|(_, n)| n.clone()).collect()
}

// ---------------------------------------------------------------- values and units

fn is_module_choice(v: &Variable) -> bool {
    matches!(v.var_type, VarType::Enumeration(_)) && v.causality == Causality::Parameter
}

/// The module slot an Enumeration parameter chooses (its last dotted part,
/// as in `module.<slot>`).
fn slot_of(v: &Variable) -> &str {
    v.name.rsplit('.').next().unwrap_or(&v.name)
}

/// Items (name, description) of an Enumeration variable.
fn enum_items<'a>(reg: &'a Registry, v: &Variable) -> &'a [(String, String)] {
    match v.var_type {
        VarType::Enumeration(i) => reg.enum_types.get(i).map_or(&[], |t| &t.items[..]),
        _ => &[],
    }
}

/// The module-choice variables of a registry: (slot, variable).
fn module_vars(reg: &Registry) -> Vec<(&str, &Variable)> {
    reg.variables
        .iter()
        .filter(|v| is_module_choice(v))
        .map(|v| (slot_of(v), v))
        .collect()
}

/// SI unit and the units a value may be given in (SI first).
fn allowed_units(si: &str) -> Vec<&'static str> {
    match units::lookup(si) {
        Some(u) => std::iter::once(u.name)
            .chain(u.displays.iter().map(|d| d.name))
            .collect(),
        None => Vec::new(),
    }
}

/// The display unit of a real variable (its SI unit if it has none).
fn display_unit(v: &Variable) -> Option<&'static str> {
    v.display_unit.or(v.unit)
}

/// A value (SI) in a unit of its variable.
fn in_unit(x: f64, v: &Variable, unit: &str) -> f64 {
    match v.unit {
        Some(si) => units::from_si(x, si, unit).unwrap_or(x),
        None => x,
    }
}

/// A bound for people: 7 significant digits.
fn fmt_bound(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return fmt_human(x);
    }
    let rounded: f64 = format!("{x:.6e}").parse().unwrap_or(x);
    fmt_human(rounded)
}

/// "lo .. hi" (or ">= lo", "<= hi", "") in `unit`.
fn range_text(v: &Variable, unit: Option<&str>) -> String {
    let conv = |x: f64| match unit {
        Some(u) => fmt_bound(in_unit(x, v, u)),
        None => fmt_bound(x),
    };
    match (v.min, v.max) {
        (Some(lo), Some(hi)) => format!("{} .. {}", conv(lo), conv(hi)),
        (Some(lo), None) => format!(">= {}", conv(lo)),
        (None, Some(hi)) => format!("<= {}", conv(hi)),
        (None, None) => String::new(),
    }
}

/// Which unit `show` prints a value in.
#[derive(Debug, Clone, Copy, PartialEq)]
enum UnitMode {
    File,
    Display,
    Si,
}

fn shown_unit(v: &Variable, desc: &Description, mode: UnitMode) -> Option<&'static str> {
    let si = v.unit?;
    match mode {
        UnitMode::Si => Some(si),
        UnitMode::Display => display_unit(v),
        UnitMode::File => {
            let given = desc.parameters.get(&v.name).and_then(|e| e.unit.as_deref());
            match given.and_then(|g| allowed_units(si).into_iter().find(|u| *u == g)) {
                Some(u) => Some(u),
                None => display_unit(v),
            }
        }
    }
}

fn value_text(reg: &Registry, v: &Variable, unit: Option<&str>) -> String {
    if v.causality == Causality::CalculatedParameter {
        return "(calculated)".into();
    }
    match (&v.start, v.var_type) {
        (Some(Start::Integer(i)), VarType::Enumeration(_)) => enum_items(reg, v)
            .get((*i as usize).wrapping_sub(1))
            .map_or_else(|| i.to_string(), |(n, _)| n.clone()),
        (Some(Start::Real(x)), _) => match unit {
            Some(u) => fmt_human(in_unit(*x, v, u)),
            None => fmt_human(*x),
        },
        (Some(Start::Integer(i)), _) => i.to_string(),
        (Some(Start::Boolean(b)), _) => b.to_string(),
        (Some(Start::String(s)), _) => s.clone(),
        (None, _) => "-".into(),
    }
}

/// The displacement a library row shows: a parameter whose name contains
/// "displacement" with a volume unit (from the registry, else the file).
fn displacement_of(desc: &Description, reg: Option<&Registry>) -> Option<f64> {
    if let Some(reg) = reg {
        let found = reg.variables.iter().find_map(|v| match (&v.start, v.unit) {
            (Some(Start::Real(x)), Some("m3"))
                if v.causality == Causality::Parameter && v.name.contains("displacement") =>
            {
                Some(*x)
            }
            _ => None,
        });
        if found.is_some() {
            return found;
        }
    }
    desc.parameters.iter().find_map(|(k, e)| {
        if !k.contains("displacement") {
            return None;
        }
        let x = e.value.as_f64()?;
        units::to_si(x, e.unit.as_deref()?, "m3").ok()
    })
}

// ---------------------------------------------------------------- tables

/// Left-aligned columns; the last column is not padded.
fn table(rows: &[Vec<String>]) -> Vec<String> {
    table_capped(rows, &[])
}

/// As [`table`], but column `i` is sized by its cells of at most `caps[i]`
/// characters; a longer cell (a file name among numbers) shifts the rest of
/// its own row only.
fn table_capped(rows: &[Vec<String>], caps: &[usize]) -> Vec<String> {
    let n = rows.iter().map(Vec::len).max().unwrap_or(0);
    let mut w = vec![0usize; n];
    for r in rows {
        for (i, c) in r.iter().enumerate() {
            let len = c.chars().count();
            if caps.get(i).is_none_or(|cap| len <= *cap) {
                w[i] = w[i].max(len);
            }
        }
    }
    rows.iter()
        .map(|r| {
            let mut line = String::new();
            let mut target = 0usize;
            for (i, c) in r.iter().enumerate() {
                let col = line.chars().count();
                if col < target {
                    line.push_str(&" ".repeat(target - col));
                } else if i > 0 && !line.ends_with("  ") {
                    line.push_str("  ");
                }
                line.push_str(c);
                target += w[i] + 2;
            }
            line.trim_end().to_string()
        })
        .collect()
}

// ---------------------------------------------------------------- list

fn size_key(s: &str) -> (u64, String) {
    let digits: String = s.chars().take_while(char::is_ascii_digit).collect();
    (digits.parse().unwrap_or(u64::MAX), s.to_string())
}

fn cmd_list(args: &[String]) -> R<()> {
    let o = parse_opts(args, &["--machines"], &[])?;
    if o.help {
        say_raw!("{LIST_HELP}");
        return Ok(());
    }
    if let Some(p) = o.positional.first() {
        return usage(format!("list takes no arguments, got '{p}'"));
    }
    let dir = machines_dir(&o)?;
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

// ---------------------------------------------------------------- show

fn provenance_text(v: &Variable) -> &'static str {
    v.provenance.map_or("-", Provenance::as_str)
}

fn cmd_show(args: &[String]) -> R<()> {
    let o = parse_opts(args, &["--machines", "--group", "--units"], &[])?;
    if o.help {
        say_raw!("{SHOW_HELP}");
        return Ok(());
    }
    let mode = match o.single("--units")? {
        None | Some("file") => UnitMode::File,
        Some("display") => UnitMode::Display,
        Some("si") => UnitMode::Si,
        Some(other) => {
            return usage(format!(
                "--units '{other}' is not a unit mode; allowed: file, display, si"
            ))
        }
    };
    let dir = machines_dir(&o)?;
    let path = resolve(o.machine("show")?, &dir)?;
    let m = load(&path)?;
    let (d, reg) = (&m.desc, &m.registry);

    // Sections in the order of their first parameter.
    let mut groups: Vec<(String, Vec<&Variable>)> = Vec::new();
    for v in &reg.variables {
        let is_param = matches!(
            v.causality,
            Causality::Parameter | Causality::CalculatedParameter
        );
        if !is_param || is_module_choice(v) {
            continue;
        }
        let g = v.group.clone().unwrap_or_else(|| "other".into());
        match groups.iter_mut().find(|(n, _)| *n == g) {
            Some((_, list)) => list.push(v),
            None => groups.push((g, vec![v])),
        }
    }
    if let Some(want) = o.single("--group")? {
        let w = want.to_lowercase();
        let all: Vec<String> = groups.iter().map(|(g, _)| g.clone()).collect();
        groups.retain(|(g, _)| g.to_lowercase().contains(&w));
        if groups.is_empty() {
            return failed(format!(
                "no section of {} matches --group '{want}'; sections: {}",
                d.model_identifier,
                all.join("; ")
            ));
        }
    }

    let title = if d.title.is_empty() {
        d.model_identifier.clone()
    } else {
        format!("{} - {}", d.model_identifier, d.title)
    };
    say!("{title}");
    say!("file: {}", shown_path(&m.path));
    if d.series.is_some() || d.size.is_some() {
        say!(
            "series: {}   size: {}",
            d.series.as_deref().unwrap_or("-"),
            d.size.as_deref().unwrap_or("-")
        );
    }
    if !d.description.is_empty() {
        say!("{}", d.description);
    }
    if !d.resources.is_empty() {
        say!("resources: {}", d.resources.join(", "));
    }

    let modules = module_vars(reg);
    if !modules.is_empty() {
        say!("\nMODULES (change with `fmu-export transform`)");
        let mut t = Vec::new();
        for (slot, v) in &modules {
            let items = enum_items(reg, v);
            let chosen = value_text(reg, v, None);
            let what = items
                .iter()
                .find(|(n, _)| *n == chosen)
                .map_or(String::new(), |(_, dsc)| dsc.clone());
            let others: Vec<&str> = items
                .iter()
                .map(|(n, _)| n.as_str())
                .filter(|n| *n != chosen)
                .collect();
            let alt = if others.is_empty() {
                "alternatives: none yet".to_string()
            } else {
                format!("alternatives: {}", others.join(", "))
            };
            t.push(vec![slot.to_string(), chosen, what, alt]);
        }
        for line in table(&t) {
            say!("  {line}");
        }
    }

    // One table over all sections so the columns line up.
    let unit_label = match mode {
        UnitMode::File => "unit as in the file",
        UnitMode::Display => "display units",
        UnitMode::Si => "SI units",
    };
    say!("\nPARAMETERS (values and ranges in {unit_label}; 'default': not in the file, the model's own value)");
    enum Line {
        Section(String),
        Row(Vec<String>),
        Note(String),
    }
    let mut lines = Vec::new();
    let mut count: BTreeMap<&'static str, usize> = BTreeMap::new();
    let (mut n_values, mut n_default) = (0usize, 0usize);
    for (g, vars) in &groups {
        lines.push(Line::Section(g.clone()));
        for v in vars {
            let unit = shown_unit(v, d, mode);
            let in_file = d.parameters.contains_key(&v.name);
            let mut prov = provenance_text(v).to_string();
            if v.provenance.is_some() && v.causality == Causality::Parameter {
                *count.entry(provenance_text(v)).or_insert(0) += 1;
                n_values += 1;
                if !in_file {
                    n_default += 1;
                    prov.push_str(", default");
                }
            }
            lines.push(Line::Row(vec![
                v.name.clone(),
                value_text(reg, v, unit),
                unit.unwrap_or("-").to_string(),
                range_text(v, unit),
                prov,
                v.description.clone(),
            ]));
            if let Some(n) = v.provenance_note.as_deref().filter(|n| !n.is_empty()) {
                lines.push(Line::Note(n.to_string()));
            }
        }
    }
    let mut rows = vec![vec![
        "NAME".to_string(),
        "VALUE".into(),
        "UNIT".into(),
        "RANGE".into(),
        "PROVENANCE".into(),
        "DESCRIPTION".into(),
    ]];
    rows.extend(lines.iter().filter_map(|l| match l {
        Line::Row(r) => Some(r.clone()),
        _ => None,
    }));
    let mut formatted = table_capped(&rows, &[usize::MAX, 14]).into_iter();
    say!("  {}", formatted.next().unwrap_or_default());
    let note_indent = rows.iter().map(|r| r[0].chars().count()).max().unwrap_or(0) + 4;
    for l in &lines {
        match l {
            Line::Section(g) => say!("\n[{g}]"),
            Line::Row(_) => say!("  {}", formatted.next().unwrap_or_default()),
            Line::Note(n) => say!("{}note: {n}", " ".repeat(note_indent)),
        }
    }

    let parts: Vec<String> = ["thesis", "catalogue", "derived", "assumed"]
        .iter()
        .map(|p| format!("{p} {}", count.get(p).copied().unwrap_or(0)))
        .collect();
    let assumed = count.get("assumed").copied().unwrap_or(0);
    let pct = if n_values > 0 {
        (100.0 * assumed as f64 / n_values as f64).round()
    } else {
        0.0
    };
    say!(
        "\nPROVENANCE of {n_values} parameter values: {} ({pct}% assumed; {n_default} model default(s) not in the file)",
        parts.join(", ")
    );
    if assumed > 0 {
        say!(
            "'assumed' values are stand-ins: replace them with real data in {}.",
            shown_path(&m.path)
        );
    }
    Ok(())
}

// ---------------------------------------------------------------- --set

/// One `--set NAME=VALUE[UNIT]`.
#[derive(Debug, Clone, PartialEq)]
pub struct SetArg {
    pub name: String,
    pub value: f64,
    pub unit: Option<String>,
}

/// Parse `NAME=VALUE[UNIT]` (`setting_piston.lchain=62mm`, `x=1e-13 m3/(s.Pa)`).
pub fn parse_set(s: &str) -> Result<SetArg, String> {
    let bad = |why: &str| {
        Err(format!(
            "malformed --set '{s}': {why}; expected NAME=VALUE[UNIT], e.g. --set swivel.beta_max=18deg"
        ))
    };
    let Some((name, rest)) = s.split_once('=') else {
        return bad("no '='");
    };
    let name = name.trim();
    if name.is_empty() {
        return bad("no parameter name before '='");
    }
    if name.contains(char::is_whitespace) {
        return bad("the parameter name contains a space");
    }
    let rest = rest.trim();
    if rest.is_empty() {
        return bad("no value after '='");
    }
    // The longest prefix that is a number is the value, the rest the unit.
    let mut split = None;
    for (i, _) in rest.char_indices().skip(1).chain([(rest.len(), ' ')]) {
        let head = &rest[..i];
        let numeric = head
            .chars()
            .all(|c| c.is_ascii_digit() || "+-.eE".contains(c));
        if numeric && head.parse::<f64>().is_ok() {
            split = Some(i);
        }
    }
    let Some(i) = split else {
        return bad(&format!("'{rest}' does not start with a number"));
    };
    let value: f64 = rest[..i].parse().map_err(|_| "unreachable".to_string())?;
    if !value.is_finite() {
        return bad("the value is not finite");
    }
    let unit = rest[i..].trim();
    if unit.is_empty() {
        return Ok(SetArg {
            name: name.into(),
            value,
            unit: None,
        });
    }
    if !unit.starts_with(|c: char| c.is_alphabetic() || c == '%' || c == '(') {
        return bad(&format!("'{rest}' is not a number followed by a unit"));
    }
    Ok(SetArg {
        name: name.into(),
        value,
        unit: Some(unit.into()),
    })
}

/// A JSON number: an integer when the value is whole.
fn json_number(x: f64) -> serde_json::Value {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        serde_json::Value::from(x as i64)
    } else {
        serde_json::Number::from_f64(x).map_or(serde_json::Value::Null, serde_json::Value::Number)
    }
}

/// Names that `--set` accepts: numeric parameters (not module choices).
fn settable_names(reg: &Registry) -> Vec<String> {
    reg.variables
        .iter()
        .filter(|v| {
            v.causality == Causality::Parameter
                && matches!(v.var_type, VarType::Real | VarType::Integer)
        })
        .map(|v| v.name.clone())
        .collect()
}

/// Check a `--set` against the machine's registry and return the entry to
/// write into the description (value in the unit given) and its SI value.
fn entry_for_set(m: &Loaded, s: &SetArg) -> Result<(ParamEntry, f64), String> {
    let id = &m.desc.model_identifier;
    let Some(v) = m.registry.by_name(&s.name) else {
        let close = close_matches(&s.name, &settable_names(&m.registry));
        let hint = if close.is_empty() {
            " (`fmu-export show` lists them)".to_string()
        } else {
            format!("; did you mean {}?", close.join(", "))
        };
        return Err(format!("unknown parameter '{}' of {id}{hint}", s.name));
    };
    if is_module_choice(v) {
        return Err(format!(
            "'{}' is a module choice, not a value; switch modules with `fmu-export transform {id} --modules {}=<CHOICE> --out <FILE>`",
            s.name,
            slot_of(v)
        ));
    }
    match v.causality {
        Causality::Parameter => {}
        Causality::CalculatedParameter => {
            return Err(format!(
                "'{}' is calculated from other parameters and cannot be set",
                s.name
            ))
        }
        other => {
            return Err(format!(
                "'{}' is an {} of the FMU, not a parameter; set it from the importer at run time",
                s.name,
                other.as_str()
            ))
        }
    }
    let file_entry = m.desc.parameters.get(&s.name);
    let (si_value, unit_written) = match v.var_type {
        VarType::Integer => {
            if let Some(u) = s.unit.as_deref().filter(|u| *u != "1") {
                return Err(format!(
                    "wrong unit '{u}' for '{}': it is a whole number without a unit",
                    s.name
                ));
            }
            if s.value.fract() != 0.0 {
                return Err(format!(
                    "'{}' must be a whole number, got {}",
                    s.name, s.value
                ));
            }
            (s.value, None)
        }
        VarType::Real => {
            let si = v.unit.unwrap_or("1");
            let allowed = allowed_units(si);
            let given = s
                .unit
                .clone()
                .or_else(|| file_entry.and_then(|e| e.unit.clone()))
                .unwrap_or_else(|| si.to_string());
            if !allowed.contains(&given.as_str()) {
                return Err(format!(
                    "wrong unit '{given}' for '{}'; allowed units: {}",
                    s.name,
                    allowed.join(", ")
                ));
            }
            let x = units::to_si(s.value, &given, si)?;
            (x, Some(given))
        }
        _ => {
            return Err(format!(
                "'{}' is not a numeric parameter and cannot be set with --set",
                s.name
            ))
        }
    };
    let lo = v.min.unwrap_or(f64::NEG_INFINITY);
    let hi = v.max.unwrap_or(f64::INFINITY);
    if si_value < lo || si_value > hi {
        let du = display_unit(v);
        let shown = du.map_or(s.value, |u| in_unit(si_value, v, u));
        let mut msg = format!(
            "value {} {} of '{}' is out of range; allowed {} {}",
            fmt_human(shown),
            du.unwrap_or(""),
            s.name,
            range_text(v, du),
            du.unwrap_or("")
        );
        if let (Some(given), Some(du)) = (unit_written.as_deref(), du) {
            if given != du {
                msg.push_str(&format!(" (= {} {given})", range_text(v, Some(given))));
            }
        }
        return Err(msg.trim_end().to_string());
    }
    Ok((
        ParamEntry {
            value: json_number(s.value),
            unit: unit_written,
            provenance: Provenance::Assumed,
            note: Some(SET_NOTE.into()),
        },
        si_value,
    ))
}

/// `value unit` of a file entry for messages.
fn entry_text(e: &ParamEntry) -> String {
    match e.unit.as_deref() {
        Some("1") | None => e.value.to_string(),
        Some(u) => format!("{} {u}", e.value),
    }
}

// ---------------------------------------------------------------- writing descriptions

fn js(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| "\"\"".into())
}

/// Where an object sits in a description file (for the key order).
#[derive(Clone, Copy, PartialEq)]
enum At {
    Top,
    Modules,
    Parameters,
    Entry,
    Other,
}

const TOP_ORDER: &[&str] = &[
    "kind",
    "model_identifier",
    "title",
    "description",
    "series",
    "size",
    "generic",
    "modules",
    "parameters",
    "resources",
    "default_experiment",
];
const ENTRY_ORDER: &[&str] = &["value", "unit", "provenance", "note"];

fn write_json(
    out: &mut String,
    v: &serde_json::Value,
    level: usize,
    at: At,
    modules: &[String],
    params: &[String],
) {
    use serde_json::Value;
    let pad = "  ".repeat(level + 1);
    match v {
        Value::Object(map) if !map.is_empty() => {
            let preferred: Vec<&str> = match at {
                At::Top => TOP_ORDER.to_vec(),
                At::Modules => modules.iter().map(String::as_str).collect(),
                At::Parameters => params.iter().map(String::as_str).collect(),
                At::Entry => ENTRY_ORDER.to_vec(),
                At::Other => Vec::new(),
            };
            let mut keys: Vec<&String> = Vec::new();
            for k in preferred {
                if let Some((key, _)) = map.get_key_value(k) {
                    if !keys.contains(&key) {
                        keys.push(key);
                    }
                }
            }
            let rest: Vec<&String> = map.keys().filter(|k| !keys.contains(k)).collect();
            keys.extend(rest);
            out.push_str("{\n");
            for (i, k) in keys.iter().enumerate() {
                let child = match (at, k.as_str()) {
                    (At::Top, "modules") => At::Modules,
                    (At::Top, "parameters") => At::Parameters,
                    (At::Parameters, _) => At::Entry,
                    _ => At::Other,
                };
                out.push_str(&pad);
                out.push_str(&js(k));
                out.push_str(": ");
                write_json(out, &map[k.as_str()], level + 1, child, modules, params);
                out.push_str(if i + 1 < keys.len() { ",\n" } else { "\n" });
            }
            out.push_str(&"  ".repeat(level));
            out.push('}');
        }
        Value::Array(items) if !items.is_empty() => {
            out.push_str("[\n");
            for (i, x) in items.iter().enumerate() {
                out.push_str(&pad);
                write_json(out, x, level + 1, At::Other, modules, params);
                out.push_str(if i + 1 < items.len() { ",\n" } else { "\n" });
            }
            out.push_str(&"  ".repeat(level));
            out.push(']');
        }
        other => out.push_str(&serde_json::to_string(other).unwrap_or_else(|_| "null".into())),
    }
}

/// A description as JSON text in the library's layout, starting from the
/// file it came from (`raw`), so fields this tool does not know survive:
/// the fields of `desc` replace those of `raw`. Modules are written in
/// `module_order`, parameters in `param_order` (the parameter sheet's
/// order), anything else after them.
pub fn description_json(
    desc: &Description,
    raw: &serde_json::Value,
    module_order: &[String],
    param_order: &[String],
) -> String {
    use serde_json::{Map, Value};
    let mut top: Map<String, Value> = raw.as_object().cloned().unwrap_or_default();
    let s = |x: &str| Value::String(x.to_string());
    top.insert("kind".into(), s(&desc.kind));
    top.insert("model_identifier".into(), s(&desc.model_identifier));
    top.insert("title".into(), s(&desc.title));
    top.insert("description".into(), s(&desc.description));
    for (k, v) in [("series", &desc.series), ("size", &desc.size)] {
        match v {
            Some(x) => top.insert(k.into(), s(x)),
            None => top.remove(k),
        };
    }
    top.insert(
        "modules".into(),
        Value::Object(
            desc.modules
                .iter()
                .map(|(k, v)| (k.clone(), s(v)))
                .collect(),
        ),
    );
    let raw_params = raw.get("parameters").and_then(Value::as_object);
    let mut params = Map::new();
    for (k, e) in &desc.parameters {
        // Keep what the file's entry has beyond the four known fields.
        let mut m: Map<String, Value> = raw_params
            .and_then(|p| p.get(k))
            .and_then(Value::as_object)
            .cloned()
            .unwrap_or_default();
        m.insert("value".into(), e.value.clone());
        match &e.unit {
            Some(u) => m.insert("unit".into(), s(u)),
            None => m.remove("unit"),
        };
        m.insert("provenance".into(), s(e.provenance.as_str()));
        match &e.note {
            Some(n) => m.insert("note".into(), s(n)),
            None => m.remove("note"),
        };
        params.insert(k.clone(), Value::Object(m));
    }
    top.insert("parameters".into(), Value::Object(params));
    top.insert(
        "resources".into(),
        Value::Array(desc.resources.iter().map(|r| s(r)).collect()),
    );
    if desc.default_experiment.is_none() {
        top.remove("default_experiment");
    }
    let mut out = String::new();
    write_json(
        &mut out,
        &Value::Object(top),
        0,
        At::Top,
        module_order,
        param_order,
    );
    out.push('\n');
    out
}

fn registry_order(reg: &Registry) -> (Vec<String>, Vec<String>) {
    let modules = module_vars(reg)
        .iter()
        .map(|(s, _)| s.to_string())
        .collect();
    let params = reg.variables.iter().map(|v| v.name.clone()).collect();
    (modules, params)
}

fn check_identifier(id: &str, option: &str) -> R<()> {
    let ok = !id.is_empty()
        && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !id.starts_with(|c: char| c.is_ascii_digit());
    if ok {
        Ok(())
    } else {
        usage(format!(
            "{option} '{id}' is not a model identifier; use letters, digits and '_', not starting with a digit"
        ))
    }
}

/// A temporary folder, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> Result<TempDir, String> {
        static N: AtomicUsize = AtomicUsize::new(0);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let p = std::env::temp_dir().join(format!(
            "fmu-export-{tag}-{}-{nanos}-{}",
            std::process::id(),
            N.fetch_add(1, Ordering::Relaxed)
        ));
        fs::create_dir_all(&p)
            .map_err(|e| format!("cannot create temporary folder {}: {e}", p.display()))?;
        Ok(TempDir(p))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

// ---------------------------------------------------------------- build-one

fn cmd_build_one(args: &[String]) -> R<()> {
    let o = parse_opts(
        args,
        &["--machines", "--out", "--lib", "--set", "--id"],
        &[],
    )?;
    if o.help {
        say_raw!("{BUILD_ONE_HELP}");
        return Ok(());
    }
    let machine = o.machine("build-one")?;
    let Some(out) = o.single("--out")?.map(PathBuf::from) else {
        return usage("build-one needs --out <DIR>, the folder to write the FMU to");
    };
    let explicit_id = o.single("--id")?;
    if let Some(id) = explicit_id {
        check_identifier(id, "--id")?;
    }
    let mut sets = Vec::new();
    for s in o.all("--set") {
        sets.push(parse_set(s).map_err(UiError::Usage)?);
    }
    let mut seen = BTreeSet::new();
    for s in &sets {
        if !seen.insert(s.name.as_str()) {
            return usage(format!("parameter '{}' is set twice", s.name));
        }
    }
    let dir = machines_dir(&o)?;
    let path = resolve(machine, &dir)?;
    let m = load(&path)?;
    let lib = match o.single("--lib")? {
        Some(l) => PathBuf::from(l),
        None => workspace_root().join(DEFAULT_LIB),
    };
    if !lib.is_file() {
        return failed(format!(
            "shared library {} not found; build it with cargo build --release -p fmu-core (or give --lib <LIB.so>)",
            lib.display()
        ));
    }

    let src_id = m.desc.model_identifier.clone();
    let mut desc = m.desc.clone();
    let mut changes = Vec::new();
    let mut problems = Vec::new();
    for s in &sets {
        match entry_for_set(&m, s) {
            Ok((entry, _)) => {
                let before = desc
                    .parameters
                    .get(&s.name)
                    .map_or_else(|| "model default".to_string(), entry_text);
                changes.push(format!("{}: {before} -> {}", s.name, entry_text(&entry)));
                desc.parameters.insert(s.name.clone(), entry);
            }
            Err(e) => problems.push(e),
        }
    }
    if !problems.is_empty() {
        return failed(problems.join("\nerror: "));
    }
    let id = explicit_id.map_or_else(|| format!("{src_id}_custom"), str::to_string);
    desc.model_identifier = id.clone();
    let base_title = if m.desc.title.is_empty() {
        src_id.clone()
    } else {
        m.desc.title.clone()
    };
    desc.title = format!("{base_title} (custom)");
    let note = if changes.is_empty() {
        format!("Custom build of {src_id} without changes (fmu-export build-one).")
    } else {
        format!(
            "Custom build of {src_id} (fmu-export build-one): {}.",
            changes.join("; ")
        )
    };
    desc.description = if m.desc.description.is_empty() {
        note
    } else {
        format!("{} {note}", m.desc.description)
    };
    let (mo, po) = registry_order(&m.registry);
    let text = description_json(&desc, &m.raw, &mo, &po);

    // The "current model" sheet: a copy with its resources, in a temporary folder.
    let tmp = TempDir::new("build-one").map_err(UiError::Failed)?;
    let tmp_desc = tmp.0.join(format!("{id}.json"));
    let tmp_res = tmp.0.join("resources");
    for r in &desc.resources {
        let src = m.res_dir.join(r);
        let dst = tmp_res.join(r);
        if let Some(parent) = dst.parent() {
            fs::create_dir_all(parent).map_err(|e| UiError::Failed(e.to_string()))?;
        }
        if let Err(e) = fs::copy(&src, &dst) {
            return failed(format!(
                "{}: resource '{}': {e}",
                shown_path(&m.path),
                src.display()
            ));
        }
    }
    fs::write(&tmp_desc, &text)
        .map_err(|e| UiError::Failed(format!("cannot write {}: {e}", tmp_desc.display())))?;
    let tmp_prefix = format!("{}: ", tmp_desc.display());
    let prepared = fmu_export::prepare(&tmp_desc).map_err(|e| {
        UiError::Failed(format!(
            "{src_id} with the changes does not build:\n{}",
            indent(&e.replace(&tmp_prefix, ""))
        ))
    })?;
    let lib_bytes = fmu_export::read_library(&lib).map_err(UiError::Failed)?;
    let dest = fmu_export::write_fmu(&prepared, &lib_bytes, &out).map_err(UiError::Failed)?;

    say!("{src_id} -> {id}");
    if changes.is_empty() {
        say!("  no parameter changed (give --set NAME=VALUE[UNIT])");
    }
    for c in &changes {
        say!("  {c}   (provenance assumed: {SET_NOTE})");
    }
    say!("packed {}", shown_path(&dest));
    say!("the library file {} is unchanged", shown_path(&m.path));
    Ok(())
}

// ---------------------------------------------------------------- transform

/// What the model says about one line of a description's errors.
#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    /// A parameter the modules need is missing: (name, what the model says it is).
    Missing(String, String),
    /// A parameter in the file no module uses.
    Unused(String),
    /// A parameter's value is wrong: (name, message).
    Value(String, String),
    /// A module slot has no choice: (slot, message with the allowed choices).
    SlotMissing(String, String),
    Other(String),
}

fn quoted_after<'a>(line: &'a str, prefix: &str) -> Option<(&'a str, &'a str)> {
    let i = line.find(prefix)? + prefix.len();
    let rest = &line[i..];
    let j = rest.find('\'')?;
    Some((&rest[..j], &rest[j + 1..]))
}

/// Classify one error line of `registry_for` (the messages of
/// `axial_piston_fmu::params::ParamReader` and the module-slot checks).
pub fn classify(line: &str) -> Problem {
    if let Some((name, rest)) = quoted_after(line, "field 'parameters.") {
        if let Some(what) = rest.strip_prefix(" is missing") {
            let what = what.trim();
            let what = what.strip_prefix('(').unwrap_or(what);
            let what = what.strip_suffix(')').unwrap_or(what);
            return Problem::Missing(name.into(), what.to_string());
        }
        if rest.starts_with(" is not a parameter") {
            return Problem::Unused(name.into());
        }
        return Problem::Value(name.into(), line.into());
    }
    if let Some((slot, rest)) = quoted_after(line, "field 'modules.") {
        if rest.starts_with(" is missing") {
            return Problem::SlotMissing(slot.into(), line.into());
        }
    }
    Problem::Other(line.into())
}

fn problems_of(desc: &Description, res_dir: &Path) -> Vec<Problem> {
    match registry_for(desc, Some(res_dir)) {
        Ok(_) => Vec::new(),
        Err(e) => e.lines().map(classify).collect(),
    }
}

/// (SI unit, description) from a missing-parameter message
/// "Description text, unit m".
fn split_missing(what: &str) -> (Option<String>, String) {
    match what.rsplit_once(", unit ") {
        Some((d, u)) => (Some(u.trim().to_string()), d.trim().to_string()),
        None => (None, what.trim().to_string()),
    }
}

fn prefix_of(name: &str) -> &str {
    name.split('.').next().unwrap_or(name)
}

fn cmd_transform(args: &[String]) -> R<()> {
    let o = parse_opts(
        args,
        &[
            "--machines",
            "--modules",
            "--out",
            "--id",
            "--title",
            "--series",
            "--size",
        ],
        &["--force"],
    )?;
    if o.help {
        say_raw!("{TRANSFORM_HELP}");
        return Ok(());
    }
    let machine = o.machine("transform")?;
    let Some(out) = o.single("--out")?.map(PathBuf::from) else {
        return usage("transform needs --out <FILE>, the description file to write");
    };
    let mut wanted: Vec<(String, String)> = Vec::new();
    for list in o.all("--modules") {
        for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            let Some((slot, choice)) = item.split_once('=') else {
                return usage(format!(
                    "malformed --modules item '{item}'; expected SLOT=CHOICE, e.g. --modules servo_spring=none"
                ));
            };
            let (slot, choice) = (slot.trim(), choice.trim());
            if slot.is_empty() || choice.is_empty() {
                return usage(format!(
                    "malformed --modules item '{item}'; expected SLOT=CHOICE"
                ));
            }
            if wanted.iter().any(|(s, _)| s == slot) {
                return usage(format!("module slot '{slot}' is given twice"));
            }
            wanted.push((slot.into(), choice.into()));
        }
    }
    if wanted.is_empty() {
        return usage("transform needs --modules SLOT=CHOICE[,SLOT=CHOICE]");
    }
    let dir = machines_dir(&o)?;
    let path = resolve(machine, &dir)?;
    let src = load(&path)?;
    let src_id = src.desc.model_identifier.clone();

    // Slots and choices from the source's Enumeration parameters.
    let slots = module_vars(&src.registry);
    let slot_names: Vec<String> = slots.iter().map(|(s, _)| s.to_string()).collect();
    let mut switched = Vec::new();
    for (slot, choice) in &wanted {
        let Some((_, v)) = slots.iter().find(|(s, _)| s == slot) else {
            let close = close_matches(slot, &slot_names);
            let hint = if close.is_empty() {
                String::new()
            } else {
                format!("did you mean {}? ", close.join(", "))
            };
            return failed(format!(
                "unknown module slot '{slot}'; {hint}slots: {}",
                slot_names.join(", ")
            ));
        };
        let items: Vec<String> = enum_items(&src.registry, v)
            .iter()
            .map(|(n, _)| n.clone())
            .collect();
        if !items.contains(choice) {
            return failed(format!(
                "'{choice}' is not a choice of module slot '{slot}'; allowed: {}",
                items.join(", ")
            ));
        }
        let before = value_text(&src.registry, v, None);
        if before == *choice {
            say!("note: {src_id} already uses {slot}={choice}");
        } else {
            switched.push(format!("{slot}: {before} -> {choice}"));
        }
    }

    // Output file and identifier.
    let out_abs = fs::canonicalize(&out).ok();
    if out_abs.is_some() && out_abs == fs::canonicalize(&src.path).ok() {
        return failed(format!(
            "--out {} is {src_id}'s own file; the library is never overwritten, choose another file",
            out.display()
        ));
    }
    if out.exists() && !o.flags.contains("--force") {
        return failed(format!(
            "{} exists; give --force to replace it, or choose another --out",
            out.display()
        ));
    }
    let id = match o.single("--id")? {
        Some(id) => {
            check_identifier(id, "--id")?;
            id.to_string()
        }
        None => {
            let stem = out
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            if check_identifier(&stem, "").is_ok() && stem != src_id {
                stem
            } else {
                format!("{src_id}_transformed")
            }
        }
    };
    if let Ok(lib) = scan(&dir) {
        for e in &lib {
            let same_file = out_abs.is_some() && fs::canonicalize(&e.path).ok() == out_abs;
            if let (Ok(d), false) = (&e.desc, same_file) {
                if d.model_identifier == id {
                    return failed(format!(
                        "model identifier '{id}' is already used by {}; choose another with --id",
                        shown_path(&e.path)
                    ));
                }
            }
        }
    }

    // The candidate: the source with the modules switched.
    let mut cand = src.desc.clone();
    for (slot, choice) in &wanted {
        cand.modules.insert(slot.clone(), choice.clone());
    }
    cand.model_identifier = id.clone();
    let mut dropped = Vec::new();
    let mut needed: Vec<(String, Option<String>, String)> = Vec::new();
    for p in problems_of(&cand, &src.res_dir) {
        match p {
            Problem::Unused(n) => {
                cand.parameters.remove(&n);
                dropped.push(n);
            }
            Problem::Missing(n, what) => {
                let (unit, d) = split_missing(&what);
                needed.push((n, unit, d));
            }
            Problem::SlotMissing(_, msg) => {
                return failed(format!(
                    "{msg}\n(the new modules need a choice for this slot: add it to --modules)"
                ))
            }
            // Value problems are checked again once the file is complete.
            Problem::Value(..) | Problem::Other(_) => {}
        }
    }

    // Fill in what the new modules need, from library machines that have it:
    // those using more of the switched choices first, then the one closest
    // in displacement, then the one sharing more values with the source.
    let lib = scan(&dir).unwrap_or_default();
    let src_canon = fs::canonicalize(&src.path).ok();
    let own_disp = displacement_of(&src.desc, Some(&src.registry));
    let mut donors: Vec<((usize, u64, usize), &Description)> = lib
        .iter()
        .filter(|e| fs::canonicalize(&e.path).ok() != src_canon)
        .filter_map(|e| e.desc.as_ref().ok())
        .map(|d| {
            let hits = wanted
                .iter()
                .filter(|(s, c)| d.modules.get(s) == Some(c))
                .count();
            let distance = match (own_disp, displacement_of(d, None)) {
                (Some(a), Some(b)) if a > 0.0 && b > 0.0 => ((a / b).ln().abs() * 1e6) as u64,
                _ => u64::MAX,
            };
            let shared = d
                .parameters
                .iter()
                .filter(|(k, e)| src.desc.parameters.get(*k) == Some(*e))
                .count();
            ((hits, distance, shared), d)
        })
        .collect();
    donors.sort_by(|a, b| {
        let ((ha, da, sa), (hb, db, sb)) = (a.0, b.0);
        hb.cmp(&ha)
            .then(da.cmp(&db))
            .then(sb.cmp(&sa))
            .then(a.1.model_identifier.cmp(&b.1.model_identifier))
    });
    let mut copied = Vec::new();
    let mut to_fill: Vec<(String, String)> = Vec::new();
    for (name, unit, what) in &needed {
        let donor = donors.iter().find_map(|(_, d)| {
            d.parameters
                .get(name)
                .filter(|e| !e.value.is_null())
                .map(|e| (d, e))
        });
        match donor {
            Some((d, e)) => {
                let mut entry = e.clone();
                entry.provenance = Provenance::Assumed;
                entry.note = Some(format!(
                    "copied from {} as a starting point",
                    d.model_identifier
                ));
                copied.push(format!(
                    "{name} = {} (from {})",
                    entry_text(&entry),
                    d.model_identifier
                ));
                cand.parameters.insert(name.clone(), entry);
            }
            None => {
                let shown = unit
                    .as_deref()
                    .and_then(units::lookup)
                    .map(|u| u.default_display.unwrap_or(u.name).to_string())
                    .or_else(|| unit.clone());
                cand.parameters.insert(
                    name.clone(),
                    ParamEntry {
                        value: serde_json::Value::Null,
                        unit: shown.clone(),
                        provenance: Provenance::Assumed,
                        note: Some(format!("FILL IN: {what}")),
                    },
                );
                to_fill.push((
                    name.clone(),
                    format!(
                        "{name}{}  - {what}",
                        shown.map_or(String::new(), |u| format!(" [{u}]"))
                    ),
                ));
            }
        }
    }

    cand.title = match o.single("--title")? {
        Some(t) => t.to_string(),
        None => {
            let base = if src.desc.title.is_empty() {
                src_id.clone()
            } else {
                src.desc.title.clone()
            };
            let switches: Vec<String> = wanted.iter().map(|(s, c)| format!("{s}={c}")).collect();
            format!("{base}, {}", switches.join(", "))
        }
    };
    cand.series = o.single("--series")?.map(str::to_string);
    cand.size = o.single("--size")?.map(str::to_string);
    cand.description = format!(
        "Transformed from {src_id} by fmu-export transform ({}). {}",
        if switched.is_empty() {
            "no module changed".to_string()
        } else {
            switched.join("; ")
        },
        if to_fill.is_empty() {
            "Replace the assumed values with the machine's data."
        } else {
            "Fill in the parameters with value null and replace the assumed values with the machine's data."
        }
    );

    // Check the result; its registry gives the parameter sheet's order.
    let filled: BTreeSet<&str> = to_fill.iter().map(|(n, _)| n.as_str()).collect();
    let (mut module_order, mut param_order) = registry_order(&src.registry);
    let mut remaining = Vec::new();
    match registry_for(&cand, Some(&src.res_dir)) {
        Ok(reg) => (module_order, param_order) = registry_order(&reg),
        Err(e) => {
            for p in e.lines().map(classify) {
                match p {
                    Problem::Value(n, _) if filled.contains(n.as_str()) => {}
                    Problem::Value(_, m) | Problem::Other(m) => remaining.push(m),
                    Problem::Missing(n, w) => remaining.push(format!("{n} is missing ({w})")),
                    Problem::Unused(n) => remaining.push(format!("{n} is not used")),
                    Problem::SlotMissing(_, m) => remaining.push(m),
                }
            }
            // Sections together: by name prefix, in the order they first appear.
            let mut base: Vec<String> = param_order.clone();
            base.extend(needed.iter().map(|(n, _, _)| n.clone()));
            let mut prefixes: Vec<&str> = Vec::new();
            for n in &base {
                if !prefixes.contains(&prefix_of(n)) {
                    prefixes.push(prefix_of(n));
                }
            }
            let mut sorted: Vec<String> = base.clone();
            sorted.sort_by_key(|n| {
                (
                    prefixes.iter().position(|p| *p == prefix_of(n)),
                    base.iter().position(|b| b == n),
                )
            });
            param_order = sorted;
        }
    }
    let text = description_json(&cand, &src.raw, &module_order, &param_order);
    if let Err(e) = Description::parse(&text) {
        return failed(format!(
            "internal error: the written description does not parse: {e}"
        ));
    }
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(parent)
            .map_err(|e| UiError::Failed(format!("cannot create {}: {e}", parent.display())))?;
    }
    fmu_export::write_atomically(&out, text.as_bytes()).map_err(UiError::Failed)?;

    say!("{src_id} -> {id}: wrote {}", shown_path(&out));
    for s in &switched {
        say!("  module {s}");
    }
    let kept = cand.parameters.len() - copied.len() - to_fill.len();
    say!("  kept {kept} parameter(s) of {src_id}");
    if !dropped.is_empty() {
        say!(
            "  dropped {} parameter(s) the new modules do not use: {}",
            dropped.len(),
            dropped.join(", ")
        );
    }
    if !copied.is_empty() {
        say!(
            "  copied {} parameter(s) from other library machines (provenance assumed):",
            copied.len()
        );
        for c in &copied {
            say!("    {c}");
        }
    }
    if !to_fill.is_empty() {
        say!(
            "  FILL IN {} parameter(s) no library machine has (written with value null; the file does not build until they are filled in):",
            to_fill.len()
        );
        for (_, f) in &to_fill {
            say!("    {f}");
        }
    }
    if !remaining.is_empty() {
        say!("  the model also reports:");
        for r in &remaining {
            say!("    {r}");
        }
    }
    // Resources are looked up beside the new file: copy those missing there.
    let res_dir = fmu_export::pack::resources_dir_of(&out);
    for r in &cand.resources {
        let (src_file, dst) = (src.res_dir.join(r), res_dir.join(r));
        if dst.is_file() || !src_file.is_file() {
            continue;
        }
        let copied = dst
            .parent()
            .map_or(Ok(()), fs::create_dir_all)
            .and_then(|_| fs::copy(&src_file, &dst));
        match copied {
            Ok(_) => say!(
                "  copied resource {} to {} (replace it with the new machine's own)",
                shown_path(&src_file),
                shown_path(&dst)
            ),
            Err(e) => say!(
                "  note: could not copy resource {} to {}: {e}; copy it before building",
                shown_path(&src_file),
                shown_path(&dst)
            ),
        }
    }
    if to_fill.is_empty() && remaining.is_empty() {
        say!(
            "next: fmu-export show {0}; fmu-export build-one {0} --out <DIR>",
            shown_path(&out)
        );
    } else {
        say!("next: edit {}, then fmu-export show it", shown_path(&out));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_arguments() {
        let s = parse_set("setting_piston.lchain=62mm").unwrap();
        assert_eq!(s.name, "setting_piston.lchain");
        assert_eq!(s.value, 62.0);
        assert_eq!(s.unit.as_deref(), Some("mm"));
        let s = parse_set("x = 1e-13 m3/(s.Pa)").unwrap();
        assert_eq!((s.value, s.unit.as_deref()), (1e-13, Some("m3/(s.Pa)")));
        let s = parse_set("friction.coulomb=12").unwrap();
        assert_eq!((s.value, s.unit), (12.0, None));
        assert_eq!(parse_set("a=-2.5e3bar").unwrap().value, -2500.0);
        assert_eq!(parse_set("a=.5%").unwrap().unit.as_deref(), Some("%"));
        for bad in ["lchain", "=5", "a=", "a=mm", "a=inf", "a=1,5", "a b=1"] {
            let e = parse_set(bad).unwrap_err();
            assert!(
                e.contains("malformed --set") && e.contains(bad),
                "{bad}: {e}"
            );
        }
    }

    #[test]
    fn suggestions() {
        let names: Vec<String> = ["setting_piston.lchain", "setting_piston.Lact", "swivel.J"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        assert_eq!(
            close_matches("setting_piston.lchian", &names)[0],
            "setting_piston.lchain"
        );
        assert_eq!(close_matches("lchain", &names)[0], "setting_piston.lchain");
        assert!(close_matches("zzzzzzzz", &names).is_empty());
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }

    #[test]
    fn error_lines_classified() {
        assert_eq!(
            classify("field 'parameters.a.b' is missing (Spring rate, unit N/m)"),
            Problem::Missing("a.b".into(), "Spring rate, unit N/m".into())
        );
        assert_eq!(
            split_missing("Spring rate, unit N/m"),
            (Some("N/m".into()), "Spring rate".into())
        );
        assert_eq!(
            classify("field 'parameters.x' is not a parameter of this model (modules: a=b)"),
            Problem::Unused("x".into())
        );
        assert!(matches!(
            classify("field 'parameters.x': value null is not a number"),
            Problem::Value(n, _) if n == "x"
        ));
        assert!(matches!(
            classify("field 'modules.s' is missing; allowed: a, b"),
            Problem::SlotMissing(s, _) if s == "s"
        ));
        assert!(matches!(
            classify("inconsistent machine"),
            Problem::Other(_)
        ));
    }

    #[test]
    fn written_description_parses_and_keeps_everything() {
        let text = fs::read_to_string(workspace_root().join("machines/pvplus_360.json")).unwrap();
        let d = Description::parse(&text).unwrap();
        let raw: serde_json::Value = serde_json::from_str(&text).unwrap();
        let back = Description::parse(&description_json(&d, &raw, &[], &[])).unwrap();
        assert_eq!(back.parameters, d.parameters);
        assert_eq!(back.modules, d.modules);
        assert_eq!(back.resources, d.resources);
        assert_eq!(back.default_experiment, d.default_experiment);
        assert_eq!(back.title, d.title);
    }

    #[test]
    fn fields_this_tool_does_not_know_survive() {
        let raw: serde_json::Value = serde_json::from_str(
            r#"{"kind":"test_lag","model_identifier":"A","future_field":{"x":[1,2]},
                "parameters":{"tau":{"value":0.1,"unit":"s","provenance":"assumed","source_page":12}}}"#,
        )
        .unwrap();
        let mut d = Description::parse(r#"{"kind":"test_lag","model_identifier":"B"}"#).unwrap();
        d.parameters.insert(
            "tau".to_string(),
            ParamEntry {
                value: serde_json::Value::from(0.2),
                unit: Some("s".into()),
                provenance: Provenance::Assumed,
                note: Some(SET_NOTE.into()),
            },
        );
        let text = description_json(&d, &raw, &[], &[]);
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["model_identifier"], "B");
        assert_eq!(v["future_field"]["x"][1], 2);
        assert_eq!(v["parameters"]["tau"]["source_page"], 12);
        assert_eq!(v["parameters"]["tau"]["value"], 0.2);
        assert_eq!(v["parameters"]["tau"]["note"], SET_NOTE);
        assert!(text.starts_with("{\n  \"kind\": \"test_lag\",\n  \"model_identifier\""));
    }
}
