//! Reading a description file and packing the FMU zip.

use std::collections::BTreeMap;
use std::fs;
use std::io::{self, Write};
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use axial_piston_fmu::description::{guid_of, Description};
use axial_piston_fmu::registry::Registry;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, System, ZipArchive, ZipWriter};

use crate::binaries::PlatformBinary;
use crate::docs::documentation_html;
use crate::xml::model_description_xml;

/// Everything an FMU is made of, computed from one description file.
#[derive(Debug)]
pub struct Prepared {
    /// The description file as given.
    pub desc_path: PathBuf,
    /// Its exact bytes (shipped as `resources/model.json`; the GUID hashes them).
    pub bytes: Vec<u8>,
    /// The parsed description.
    pub desc: Description,
    /// The FMU's variables.
    pub registry: Registry,
    /// `guid_of(bytes)`.
    pub guid: String,
    /// `modelDescription.xml`.
    pub xml: String,
    /// `documentation/index.html`.
    pub html: String,
    /// The model's documentation fragment (equations), kept to re-render
    /// `html` with a datasheet.
    pub model_html: String,
    /// The datasheet section in `html`, once [`Prepared::add_datasheet`]
    /// has computed it.
    pub datasheet: Option<String>,
    /// Extra resources: (name inside `resources/`, source path).
    pub resources: Vec<(String, PathBuf)>,
    /// What builds but looks wrong, each message starting with the file
    /// name (the packer prints them; the FMU is built all the same).
    pub warnings: Vec<String>,
}

impl Prepared {
    /// Compute the datasheet section of a machine FMU (from `cache_dir`
    /// when it holds it) and put it into `html`; other kinds are left as
    /// they are. The error names the description file.
    pub fn add_datasheet(&mut self, cache_dir: Option<&Path>) -> Result<(), String> {
        let res_dir = resources_dir_of(&self.desc_path);
        let ds = crate::datasheet::section(&self.desc, &self.bytes, &res_dir, cache_dir)
            .map_err(|e| in_file(&self.desc_path, &format!("datasheet: {e}")))?;
        if ds
            .as_ref()
            .is_some_and(|d| d.contains(crate::datasheet::html::FAILED))
        {
            eprintln!(
                "warning: {}: a part of the datasheet could not be computed; the page says which",
                self.desc_path.display()
            );
        }
        if ds.is_some() {
            self.html =
                documentation_html(&self.desc, &self.registry, &self.model_html, ds.as_deref());
            self.datasheet = ds;
        }
        Ok(())
    }

    /// File name of the FMU: `<modelIdentifier>.fmu`.
    pub fn fmu_file_name(&self) -> String {
        format!("{}.fmu", self.desc.model_identifier)
    }
}

/// Prefix every line of a (possibly multi-line) error with the file name, so
/// each problem names the file it is in.
fn in_file(path: &Path, msg: &str) -> String {
    let p = path.display();
    msg.lines()
        .map(|l| format!("{p}: {l}"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The folder beside a description file that holds its resources.
pub fn resources_dir_of(desc_path: &Path) -> PathBuf {
    desc_path
        .parent()
        .unwrap_or_else(|| Path::new(""))
        .join("resources")
}

/// Check a `resources` entry: a relative path with forward slashes that
/// stays inside the resources folder.
fn check_resource_name(name: &str) -> Result<(), String> {
    let bad = |why: &str| Err(format!("field 'resources': entry '{name}' {why}"));
    if name.is_empty() {
        return bad("is empty");
    }
    if name.contains('\\') {
        return bad("contains a backslash; use '/'");
    }
    if name == "model.json" {
        return bad("is reserved (the FMU's own description is resources/model.json)");
    }
    let p = Path::new(name);
    if p.is_absolute() || !p.components().all(|c| matches!(c, Component::Normal(_))) {
        return bad("must be a relative path inside the resources folder, without '.' or '..'");
    }
    Ok(())
}

pub use axial_piston_fmu::fmu::unit::UNITS_DIR;

/// Read, parse and check one description file and compute the FMU's
/// contents (XML, documentation, list of resources). Nothing is written.
///
/// Every error message starts with the file name; parse and parameter
/// errors then name the field (`field 'parameters.tau': ...`).
pub fn prepare(desc_path: &Path) -> Result<Prepared, String> {
    let bytes =
        fs::read(desc_path).map_err(|e| in_file(desc_path, &format!("cannot read: {e}")))?;
    let text = std::str::from_utf8(&bytes)
        .map_err(|e| in_file(desc_path, &format!("not UTF-8 text: {e}")))?;
    let desc = Description::parse(text).map_err(|e| in_file(desc_path, &e))?;
    let (bytes, desc, part_resources, res_dir) = if desc.kind == "unit" {
        let i = axial_piston_fmu::fmu::unit::inline::inline_parts(desc_path, bytes)
            .map_err(|e| in_file(desc_path, &e))?;
        let text = std::str::from_utf8(&i.bytes).map_err(|e| in_file(desc_path, &e.to_string()))?;
        let desc = Description::parse(text).map_err(|e| in_file(desc_path, &e))?;
        let res = i
            .machine_resources
            .unwrap_or_else(|| resources_dir_of(desc_path));
        (i.bytes, desc, i.resources, res)
    } else {
        let res = resources_dir_of(desc_path);
        (bytes, desc, Vec::new(), res)
    };
    let (registry, warnings) =
        axial_piston_fmu::models::registry_and_warnings(&desc, Some(&res_dir))
            .map_err(|e| in_file(desc_path, &e.to_string()))?;
    let warnings = warnings.iter().map(|w| in_file(desc_path, w)).collect();
    let guid = guid_of(&bytes);
    let xml = model_description_xml(&desc, &registry, &guid).map_err(|e| in_file(desc_path, &e))?;
    let model_html = axial_piston_fmu::models::documentation_html(&desc, Some(&res_dir))
        .map_err(|e| in_file(desc_path, &e))?;
    let html = documentation_html(&desc, &registry, &model_html, None);
    let mut resources = part_resources;
    let mut problems = Vec::new();
    for name in &desc.resources {
        if let Err(e) = check_resource_name(name) {
            problems.push(e);
            continue;
        }
        let src = res_dir.join(name);
        if !src.is_file() {
            problems.push(format!(
                "field 'resources': file '{}' does not exist",
                src.display()
            ));
            continue;
        }
        resources.push((name.clone(), src));
    }
    if !problems.is_empty() {
        return Err(in_file(desc_path, &problems.join("\n")));
    }
    Ok(Prepared {
        desc_path: desc_path.to_path_buf(),
        bytes,
        desc,
        registry,
        guid,
        xml,
        html,
        model_html,
        datasheet: None,
        resources,
        warnings,
    })
}

/// The `modelDescription.xml` of the FMU a description file builds, and its
/// model identifier (for the committed snapshots in `modelDescription/`).
pub fn model_description_for_file(desc_path: &Path) -> Result<(String, String), String> {
    let p = prepare(desc_path)?;
    Ok((p.desc.model_identifier, p.xml))
}

/// The bytes of the FMU zip for prepared contents and a shared library.
///
/// Deterministic: entries sorted by name, fixed timestamp (1980-01-01),
/// Unix permissions 0o644 (0o755 for the binary), deflate level 6, forward
/// slashes; the same inputs give byte-identical output.
pub fn fmu_bytes(p: &Prepared, lib_bytes: &[u8]) -> Result<Vec<u8>, String> {
    fmu_bytes_with(p, lib_bytes, &[])
}

/// [`fmu_bytes`] with prebuilt binaries of other platforms, packed as
/// `binaries/<platform>/<modelIdentifier>.<ext>` (the same library under
/// each FMU's identifier, as for linux64).
pub fn fmu_bytes_with(
    p: &Prepared,
    lib_bytes: &[u8],
    extra: &[PlatformBinary],
) -> Result<Vec<u8>, String> {
    let id = &p.desc.model_identifier;
    let mut entries: BTreeMap<String, (Vec<u8>, u32)> = BTreeMap::new();
    entries.insert(
        "modelDescription.xml".into(),
        (p.xml.clone().into_bytes(), 0o644),
    );
    entries.insert(
        format!("binaries/linux64/{id}.so"),
        (lib_bytes.to_vec(), 0o755),
    );
    for b in extra {
        let name = format!("binaries/{}/{id}.{}", b.platform.name(), b.platform.ext());
        entries.insert(name, (b.bytes.clone(), 0o755));
    }
    entries.insert("resources/model.json".into(), (p.bytes.clone(), 0o644));
    entries.insert(
        "documentation/index.html".into(),
        (p.html.clone().into_bytes(), 0o644),
    );
    for (name, src) in &p.resources {
        let data = fs::read(src)
            .map_err(|e| in_file(&p.desc_path, &format!("resource '{}': {e}", src.display())))?;
        entries.insert(format!("resources/{name}"), (data, 0o644));
    }
    let zip_err = |e: zip::result::ZipError| in_file(&p.desc_path, &format!("writing zip: {e}"));
    let mut zw = ZipWriter::new(io::Cursor::new(Vec::new()));
    for (name, (data, mode)) in &entries {
        if data.len() >= REUSE_DEFLATE_FROM {
            let single = deflated_once(data, *mode).map_err(zip_err)?;
            let mut src = ZipArchive::new(io::Cursor::new(single)).map_err(zip_err)?;
            let file = src.by_index_raw(0).map_err(zip_err)?;
            zw.raw_copy_file_rename(file, name).map_err(zip_err)?;
            continue;
        }
        zw.start_file(name.as_str(), entry_options(*mode))
            .map_err(zip_err)?;
        zw.write_all(data)
            .map_err(|e| in_file(&p.desc_path, &format!("writing zip entry {name}: {e}")))?;
    }
    Ok(zw.finish().map_err(zip_err)?.into_inner())
}

/// How every entry is stored (see [`fmu_bytes`]).
fn entry_options(mode: u32) -> SimpleFileOptions {
    SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .compression_level(Some(6))
        .last_modified_time(DateTime::DEFAULT)
        .unix_permissions(mode)
        .system(System::Unix)
        .large_file(false)
}

/// Entries of at least this many bytes are deflated once per process and
/// copied compressed into every FMU that packs the same bytes: deflating the
/// same shared library (about 2.5 MB) into each of the 40 FMUs was most of a
/// no-change `cargo xtask build-fmus`. Deflate is deterministic, so the copy
/// is byte for byte what deflating again gives (test
/// `reused_deflate_gives_the_same_bytes`).
const REUSE_DEFLATE_FROM: usize = 256 * 1024;

/// One deflated entry kept for reuse: its data, its Unix mode and the
/// one-entry zip that holds it compressed.
struct Deflated {
    data: Vec<u8>,
    mode: u32,
    zip: Vec<u8>,
}

/// The deflated entries kept for reuse: a few at most (one library per
/// platform), the oldest dropped first.
static DEFLATED: Mutex<Vec<Deflated>> = Mutex::new(Vec::new());

/// A one-entry zip holding `data` stored as [`entry_options`]`(mode)`,
/// deflated on the first call for these bytes and reused after.
fn deflated_once(data: &[u8], mode: u32) -> zip::result::ZipResult<Vec<u8>> {
    // A poisoned lock only means another thread panicked while holding it;
    // the list is valid at every point, so keep using it.
    let mut memo = DEFLATED.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(d) = memo.iter().find(|d| d.mode == mode && d.data == data) {
        return Ok(d.zip.clone());
    }
    let mut zw = ZipWriter::new(io::Cursor::new(Vec::new()));
    zw.start_file("entry", entry_options(mode))?;
    zw.write_all(data)?;
    let z = zw.finish()?.into_inner();
    if memo.len() >= 4 {
        memo.remove(0);
    }
    memo.push(Deflated {
        data: data.to_vec(),
        mode,
        zip: z.clone(),
    });
    Ok(z)
}

/// Write `data` to `dest` atomically: into a temporary file in the same
/// folder, flushed, then renamed over `dest`. On failure `dest` is left as
/// it was and the temporary file is removed.
pub fn write_atomically(dest: &Path, data: &[u8]) -> Result<(), String> {
    let dir = dest
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or_else(|| Path::new("."));
    let name = dest
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    // Unique per process and call, so concurrent writers never share a temporary file.
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let tmp = dir.join(format!(".{name}.{}-{n}.tmp", std::process::id()));
    let result = (|| -> io::Result<()> {
        let mut f = fs::File::create(&tmp)?;
        f.write_all(data)?;
        f.sync_all()?;
        drop(f);
        fs::rename(&tmp, dest)
    })();
    if let Err(e) = result {
        let _ = fs::remove_file(&tmp);
        return Err(format!("{}: cannot write: {e}", dest.display()));
    }
    Ok(())
}

/// Build one FMU: check the description file, pack it with the shared
/// library `lib_so` into `out_dir/<modelIdentifier>.fmu`, and return that path.
///
/// The FMU contains `modelDescription.xml`, `binaries/linux64/<id>.so` (a
/// copy of `lib_so`), `resources/model.json` (the description file's exact
/// bytes, so the library recomputes the same GUID), the description's extra
/// resources and `documentation/index.html` (with the datasheet of a
/// machine, computed without a cache). Nothing is written unless the
/// whole FMU could be built; an FMU already in `out_dir` is replaced only by
/// a complete new one.
pub fn build_fmu(desc_path: &Path, lib_so: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let mut p = prepare(desc_path)?;
    p.add_datasheet(None)?;
    let lib = read_library(lib_so)?;
    write_fmu(&p, &lib, out_dir)
}

/// The bytes of the shared library to pack; the error names the file.
///
/// Shipped stripped: a release library is mostly debug information (about
/// 10 of its 12 MB). `objcopy` (binutils) moves it into `<lib_so>.debug`
/// beside the build output, for crash reports, and the shipped copy keeps
/// only a `.gnu_debuglink` to it plus the dynamic symbols the FMI ABI
/// needs. Both outputs depend only on the input, so FMUs stay
/// byte-reproducible. Without `objcopy` the library is shipped as built,
/// with a warning on stderr.
pub fn read_library(lib_so: &Path) -> Result<Vec<u8>, String> {
    let read = |p: &Path| {
        fs::read(p).map_err(|e| format!("{}: cannot read shared library: {e}", p.display()))
    };
    let bytes = read(lib_so)?;
    match strip(lib_so) {
        Ok(stripped) => {
            let out = read(&stripped);
            let _ = fs::remove_file(&stripped);
            out
        }
        Err(e) => {
            eprintln!("warning: shipping {} unstripped: {e}", lib_so.display());
            Ok(bytes)
        }
    }
}

/// `objcopy` the debug information of `lib_so` into `<lib_so>.debug` and
/// write a stripped copy linked to it; returns the copy's path.
fn strip(lib_so: &Path) -> Result<PathBuf, String> {
    let name = lib_so
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_default();
    let debug = lib_so.with_file_name(format!("{name}.debug"));
    // Unique per process and call: two packers stripping the same library
    // at once (parallel tests running build-one) must not share, and
    // remove, each other's copy.
    static STRIPPED: AtomicUsize = AtomicUsize::new(0);
    let n = STRIPPED.fetch_add(1, Ordering::Relaxed);
    let stripped =
        lib_so.with_file_name(format!(".{name}.{}-{n}.stripped.tmp", std::process::id()));
    let objcopy = |args: &[&std::ffi::OsStr]| -> Result<(), String> {
        let out = std::process::Command::new("objcopy")
            .args(args)
            .output()
            .map_err(|e| format!("cannot run objcopy: {e}"))?;
        if out.status.success() {
            Ok(())
        } else {
            Err(format!(
                "objcopy failed: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            ))
        }
    };
    let os = |s: &'static str| std::ffi::OsStr::new(s);
    objcopy(&[
        os("--only-keep-debug"),
        lib_so.as_os_str(),
        debug.as_os_str(),
    ])?;
    let link = format!("--add-gnu-debuglink={}", debug.display());
    objcopy(&[
        os("--strip-all"),
        std::ffi::OsStr::new(&link),
        lib_so.as_os_str(),
        stripped.as_os_str(),
    ])?;
    Ok(stripped)
}

/// Pack prepared contents with the library bytes and write
/// `out_dir/<modelIdentifier>.fmu` atomically (see [`build_fmu`]).
pub fn write_fmu(p: &Prepared, lib_bytes: &[u8], out_dir: &Path) -> Result<PathBuf, String> {
    write_fmu_with(p, lib_bytes, &[], out_dir)
}

/// [`write_fmu`] with prebuilt binaries of other platforms
/// ([`fmu_bytes_with`]).
pub fn write_fmu_with(
    p: &Prepared,
    lib_bytes: &[u8],
    extra: &[PlatformBinary],
    out_dir: &Path,
) -> Result<PathBuf, String> {
    let data = fmu_bytes_with(p, lib_bytes, extra)?;
    fs::create_dir_all(out_dir)
        .map_err(|e| format!("{}: cannot create output folder: {e}", out_dir.display()))?;
    let dest = out_dir.join(p.fmu_file_name());
    write_atomically(&dest, &data)?;
    Ok(dest)
}

/// [`Prepared::add_datasheet`] for many FMUs on `jobs` threads; the
/// errors, in the order of `preps`. Each FMU's section depends only on its
/// own description, so the result does not depend on the scheduling.
pub fn add_datasheets(
    preps: &mut [Prepared],
    cache_dir: Option<&Path>,
    jobs: usize,
) -> Vec<String> {
    let next = AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<&mut Prepared>> =
        preps.iter_mut().map(std::sync::Mutex::new).collect();
    let errors: std::sync::Mutex<Vec<(usize, String)>> = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..jobs.clamp(1, slots.len().max(1)) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(slot) = slots.get(i) else { break };
                let mut p = match slot.lock() {
                    Ok(g) => g,
                    Err(poisoned) => poisoned.into_inner(),
                };
                if let Err(e) = p.add_datasheet(cache_dir) {
                    if let Ok(mut v) = errors.lock() {
                        v.push((i, e));
                    }
                }
            });
        }
    });
    let mut errors = errors.into_inner().unwrap_or_else(|p| p.into_inner());
    errors.sort();
    errors.into_iter().map(|(_, e)| e).collect()
}
