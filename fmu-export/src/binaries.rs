//! Prebuilt binaries of other platforms (win64, darwin64), built by a
//! maintainer with those toolchains and packed beside the linux64 library
//! as `binaries/<platform>/<modelIdentifier>.<ext>`.

use std::fs;
use std::path::{Path, PathBuf};

/// A platform of FMI 2.0 this packer takes prebuilt binaries for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Platform {
    Win64,
    Darwin64,
}

impl Platform {
    pub const ALL: [Platform; 2] = [Platform::Win64, Platform::Darwin64];

    /// The folder name in `binaries/`.
    pub fn name(self) -> &'static str {
        match self {
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
        }
    }

    /// File extension of the shared library.
    pub fn ext(self) -> &'static str {
        match self {
            Platform::Win64 => "dll",
            Platform::Darwin64 => "dylib",
        }
    }

    /// The file cargo writes for fmu-core on this platform.
    pub fn cargo_file(self) -> &'static str {
        match self {
            Platform::Win64 => "axial_piston_fmu.dll",
            Platform::Darwin64 => "libaxial_piston_fmu.dylib",
        }
    }

    fn format(self) -> &'static str {
        match self {
            Platform::Win64 => "a Windows PE library (starting with 'MZ')",
            Platform::Darwin64 => {
                "a 64-bit Mach-O library (magic 0xfeedfacf, or a universal 0xcafebabe)"
            }
        }
    }

    /// Whether `bytes` start with this platform's executable magic.
    fn has_magic(self, bytes: &[u8]) -> bool {
        match self {
            Platform::Win64 => bytes.starts_with(b"MZ"),
            Platform::Darwin64 => {
                bytes.starts_with(&[0xcf, 0xfa, 0xed, 0xfe])
                    || bytes.starts_with(&[0xca, 0xfe, 0xba, 0xbe])
            }
        }
    }

    /// The platform named `name`; the error lists the allowed names.
    pub fn parse(name: &str) -> Result<Platform, String> {
        Platform::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| {
                format!(
                    "unknown platform '{name}'; allowed: win64, darwin64 (linux64 is the --lib library)"
                )
            })
    }
}

/// A prebuilt binary read and checked.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlatformBinary {
    pub platform: Platform,
    pub bytes: Vec<u8>,
}

/// Read and check the binary of `platform` at `path`: it must exist, end
/// in the platform's extension and start with its executable magic.
pub fn read_binary(platform: Platform, path: &Path) -> Result<PlatformBinary, String> {
    let shown = path.display();
    if path.extension().and_then(|e| e.to_str()) != Some(platform.ext()) {
        return Err(format!(
            "{shown}: a {} binary must be a .{} file",
            platform.name(),
            platform.ext()
        ));
    }
    let bytes = fs::read(path)
        .map_err(|e| format!("{shown}: cannot read {} binary: {e}", platform.name()))?;
    if !platform.has_magic(&bytes) {
        return Err(format!(
            "{shown}: not {}; is it the {} build of fmu-core?",
            platform.format(),
            platform.name()
        ));
    }
    Ok(PlatformBinary { platform, bytes })
}

/// Parse `--binary PLATFORM=PATH` and read the file.
pub fn parse_binary_arg(spec: &str) -> Result<PlatformBinary, String> {
    let (name, path) = spec.split_once('=').ok_or_else(|| {
        format!("--binary '{spec}': give PLATFORM=PATH, e.g. win64=axial_piston_fmu.dll")
    })?;
    read_binary(Platform::parse(name)?, Path::new(path))
}

/// Several `--binary` values; one binary per platform.
pub fn parse_binary_args(specs: &[&str]) -> Result<Vec<PlatformBinary>, String> {
    let mut out: Vec<PlatformBinary> = Vec::new();
    for s in specs {
        let b = parse_binary_arg(s)?;
        if out.iter().any(|o| o.platform == b.platform) {
            return Err(format!(
                "--binary: platform '{}' is given twice; give one binary per platform",
                b.platform.name()
            ));
        }
        out.push(b);
    }
    out.sort_by_key(|b| b.platform);
    Ok(out)
}

/// The convention of `cargo xtask build-fmus --binaries DIR`: the files
/// cargo writes, under a folder per platform (`DIR/win64/axial_piston_fmu.dll`,
/// `DIR/darwin64/libaxial_piston_fmu.dylib`); the platforms present are
/// packed, and a folder with neither is an error.
pub fn binaries_in(dir: &Path) -> Result<Vec<PlatformBinary>, String> {
    if !dir.is_dir() {
        return Err(format!("--binaries '{}': no such folder", dir.display()));
    }
    let mut out = Vec::new();
    let mut looked: Vec<PathBuf> = Vec::new();
    for p in Platform::ALL {
        let f = dir.join(p.name()).join(p.cargo_file());
        if f.exists() {
            out.push(read_binary(p, &f)?);
        }
        looked.push(f);
    }
    if out.is_empty() {
        let names: Vec<String> = looked.iter().map(|p| p.display().to_string()).collect();
        return Err(format!(
            "--binaries '{}': found none of {}",
            dir.display(),
            names.join(", ")
        ));
    }
    Ok(out)
}
