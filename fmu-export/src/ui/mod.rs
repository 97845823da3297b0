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
//!
//! One file per command (`list`, `show`, `build_one`, `transform` with its
//! pure [`transform::plan`]), beside the pieces they share: option parsing
//! (`args`), the library folder (`library`) (name suggestions are
//! `axial_piston_fmu::suggest`, shared with the description-file checks),
//! values and units (`values`), column tables (`table`), `--set` values
//! (`set`) and writing description files (`write`).

use std::process::ExitCode;

/// Print a line to stdout; a closed pipe (`fmu-export show X | head`) ends
/// the output quietly instead of panicking.
macro_rules! say {
    ($($t:tt)*) => { $crate::ui::emit(&format!("{}\n", format_args!($($t)*))) };
}

macro_rules! say_raw {
    ($($t:tt)*) => { $crate::ui::emit(&format!($($t)*)) };
}

mod args;
mod build_one;
mod datasheet;
mod help;
mod library;
mod list;
mod pulsation_table;
mod set;
mod show;
mod table;
mod transform;
mod unit_files;
mod values;
mod write;

use args::{parse_opts, Opts};
use help::{
    BUILD_ONE_HELP, DATASHEET_HELP, LIST_HELP, PULSATION_TABLE_HELP, SHOW_HELP, TRANSFORM_HELP,
    UNIT_FILES_HELP,
};

fn emit(s: &str) {
    use std::io::Write;
    let mut so = std::io::stdout().lock();
    let _ = so.write_all(s.as_bytes());
}

/// A subcommand: its name, the options that take a value, the flags, its
/// help text, and what it does with the parsed options.
struct Command {
    name: &'static str,
    with_value: &'static [&'static str],
    flags: &'static [&'static str],
    help: &'static str,
    run: fn(&Opts) -> R<()>,
}

/// The subcommands this module handles.
const COMMANDS: [Command; 7] = [
    Command {
        name: "list",
        with_value: &["--machines"],
        flags: &[],
        help: LIST_HELP,
        run: list::cmd_list,
    },
    Command {
        name: "show",
        with_value: &["--machines", "--group", "--units"],
        flags: &[],
        help: SHOW_HELP,
        run: show::cmd_show,
    },
    Command {
        name: "build-one",
        with_value: &["--machines", "--out", "--lib", "--set", "--id", "--binary"],
        flags: &[],
        help: BUILD_ONE_HELP,
        run: build_one::cmd_build_one,
    },
    Command {
        name: "transform",
        with_value: &[
            "--machines",
            "--modules",
            "--out",
            "--id",
            "--title",
            "--series",
            "--size",
        ],
        flags: &["--force"],
        help: TRANSFORM_HELP,
        run: transform::cmd_transform,
    },
    Command {
        name: "pulsation-table",
        with_value: &["--machines", "--cycle"],
        flags: &["--all", "--check", "--motor"],
        help: PULSATION_TABLE_HELP,
        run: pulsation_table::cmd_pulsation_table,
    },
    Command {
        name: "datasheet",
        with_value: &["--machines", "--out", "--cache"],
        flags: &[],
        help: DATASHEET_HELP,
        run: datasheet::cmd_datasheet,
    },
    Command {
        name: "unit-files",
        with_value: &["--machines"],
        flags: &["--check"],
        help: UNIT_FILES_HELP,
        run: unit_files::cmd_unit_files,
    },
];

fn command(name: &str) -> Option<&'static Command> {
    COMMANDS.iter().find(|c| c.name == name)
}

/// Whether `name` is a subcommand this module handles.
pub fn is_command(name: &str) -> bool {
    command(name).is_some()
}

/// Default shared library, relative to the workspace.
const DEFAULT_LIB: &str = "target/release/libaxial_piston_fmu.so";

/// Note written on a value given with `--set`.
pub const SET_NOTE: &str = "set on the command line";

/// Help text of a subcommand.
pub fn help_of(cmd: &str) -> Option<&'static str> {
    command(cmd).map(|c| c.help)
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
/// (or its help) and any error, and returns the exit status.
pub fn main(cmd: &str, args: &[String]) -> ExitCode {
    let r = match command(cmd) {
        Some(c) => parse_opts(args, c.with_value, c.flags).and_then(|o| {
            if o.help {
                say_raw!("{}", c.help);
                Ok(())
            } else {
                (c.run)(&o)
            }
        }),
        None => usage(format!("unknown command '{cmd}'")),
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
