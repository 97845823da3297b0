//! Command-line options of one subcommand: positionals, `--name VALUE`
//! (or `--name=VALUE`) and flags.

use std::collections::BTreeSet;

use super::{usage, R};

/// Parsed options of one subcommand.
#[derive(Debug, Default)]
pub(super) struct Opts {
    pub(super) positional: Vec<String>,
    values: Vec<(String, String)>,
    pub(super) flags: BTreeSet<String>,
    pub(super) help: bool,
}

impl Opts {
    pub(super) fn all(&self, name: &str) -> Vec<&str> {
        self.values
            .iter()
            .filter(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
            .collect()
    }
    pub(super) fn single(&self, name: &str) -> R<Option<&str>> {
        let v = self.all(name);
        if v.len() > 1 {
            return usage(format!("{name} is given {} times; give it once", v.len()));
        }
        Ok(v.first().copied())
    }
    /// An option that must be given once; `missing` is the usage error
    /// without it.
    pub(super) fn required(&self, name: &str, missing: &str) -> R<&str> {
        match self.single(name)? {
            Some(v) => Ok(v),
            None => usage(missing),
        }
    }
    pub(super) fn machine(&self, cmd: &str) -> R<&str> {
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
pub(super) fn parse_opts(args: &[String], with_value: &[&str], flags: &[&str]) -> R<Opts> {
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
