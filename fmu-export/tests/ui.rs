//! The parameter library's command-line interface: `list`, `show`,
//! `build-one`, `transform`, run as the binary.
//!
//! Parameter names are taken from the registry and the description files,
//! never written here, so the tests follow renamed parameters and new slots.

mod common;

use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Output;

use common::text;

use axial_piston_fmu::description::Description;
use axial_piston_fmu::models::registry_for;
use axial_piston_fmu::registry::{Causality, Registry, VarType, Variable};
use axial_piston_fmu::units;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn machines() -> PathBuf {
    root().join("machines")
}

fn scratch(tag: &str) -> PathBuf {
    common::scratch("ui", tag)
}

fn run(args: &[&str]) -> Output {
    common::run_in(Some(&root()), args)
}

/// `fmu-export build-one PVplus_360 --out OUT --lib LIB EXTRA...`
fn build_one(out: &Path, lib: &str, extra: &[&str]) -> Output {
    let mut a = vec![
        "build-one",
        "PVplus_360",
        "--out",
        out.to_str().unwrap(),
        "--lib",
        lib,
    ];
    a.extend_from_slice(extra);
    run(&a)
}

/// `fmu-export transform SRC --modules MODULES --out OUT EXTRA...`
fn transform(src: &str, modules: &str, out: &str, extra: &[&str]) -> Output {
    let mut a = vec!["transform", src, "--modules", modules, "--out", out];
    a.extend_from_slice(extra);
    run(&a)
}

fn pv360_path() -> PathBuf {
    machines().join("pvplus_360.json")
}

fn pv360() -> (Description, Registry) {
    let d = Description::parse(&fs::read_to_string(pv360_path()).unwrap()).unwrap();
    let r = registry_for(&d, Some(&machines().join("resources"))).unwrap();
    (d, r)
}

/// A library folder with copies of PVplus 360 (and its resources) only.
fn lib_with_360(tag: &str) -> PathBuf {
    let d = scratch(tag);
    fs::create_dir_all(d.join("resources")).unwrap();
    fs::copy(pv360_path(), d.join("pvplus_360.json")).unwrap();
    let (desc, _) = pv360();
    for r in &desc.resources {
        fs::copy(
            machines().join("resources").join(r),
            d.join("resources").join(r),
        )
        .unwrap();
    }
    d
}

/// The shared library to pack: the release build if there is one, else a
/// stand-in (the packer only copies its bytes).
fn lib_so(dir: &Path) -> PathBuf {
    let real = root().join("target/release/libaxial_piston_fmu.so");
    if real.is_file() {
        return real;
    }
    let fake = dir.join("lib.so");
    fs::write(&fake, b"stand-in for the shared library").unwrap();
    fake
}

fn settable(r: &Registry) -> impl Iterator<Item = &Variable> {
    r.variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.var_type == VarType::Real)
}

fn model_json(fmu: &Path) -> Description {
    let mut z = zip::ZipArchive::new(fs::File::open(fmu).unwrap()).unwrap();
    let mut s = String::new();
    z.by_name("resources/model.json")
        .unwrap()
        .read_to_string(&mut s)
        .unwrap();
    Description::parse(&s).unwrap()
}

#[test]
fn list_shows_the_library_sorted() {
    let o = run(&["list"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    let i016 = s.find("PVplus_016").expect("PVplus_016 listed");
    let i360 = s.find("PVplus_360").expect("PVplus_360 listed");
    assert!(i016 < i360, "sorted by size:\n{s}");
    assert!(s.contains("360 cm3"), "{s}");
    assert!(s.contains("pvplus_360.json"), "{s}");
    for h in ["SERIES", "SIZE", "MODEL IDENTIFIER", "DISPLACEMENT", "FILE"] {
        assert!(s.contains(h), "{h}: {s}");
    }
    // --machines: another folder
    let lib = lib_with_360("list");
    let o = run(&["list", "--machines", lib.to_str().unwrap()]);
    let s = text(&o.stdout);
    assert!(o.status.success());
    assert!(s.contains("PVplus_360") && !s.contains("PVplus_016"), "{s}");
    let o = run(&["list", "--machines", "/nonexistent/folder"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("/nonexistent/folder"));
    let _ = fs::remove_dir_all(&lib);
}

#[test]
fn show_prints_every_parameter_with_provenance_and_section() {
    let o = run(&["show", "PVplus_360"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    let (d, r) = pv360();
    let lines: Vec<&str> = s.lines().collect();
    let row = |name: &str| {
        lines
            .iter()
            .position(|l| l.split_whitespace().next() == Some(name))
    };
    for (name, entry) in &d.parameters {
        let i = row(name).unwrap_or_else(|| panic!("{name} not shown:\n{s}"));
        assert!(
            lines[i].contains(entry.provenance.as_str()),
            "{name}: {}",
            lines[i]
        );
        if let Some(note) = &entry.note {
            assert!(
                lines[i + 1].contains("note:") && lines[i + 1].contains(note.as_str()),
                "{name}: note missing"
            );
        }
        // Under the header of its section.
        let group = r.by_name(name).unwrap().group.clone().unwrap();
        let header = lines[..i]
            .iter()
            .rev()
            .find(|l| l.starts_with('['))
            .unwrap();
        assert_eq!(*header, format!("[{group}]"), "{name}");
    }
    // Module choices with their alternatives, provenance count at the end.
    for (slot, choice) in &d.modules {
        assert!(
            lines
                .iter()
                .any(|l| l.trim_start().starts_with(slot.as_str()) && l.contains(choice.as_str())),
            "module {slot}"
        );
    }
    assert!(s.contains("alternatives:"));
    let last = lines
        .iter()
        .find(|l| l.starts_with("PROVENANCE of"))
        .unwrap();
    for p in ["thesis", "catalogue", "derived", "assumed"] {
        assert!(last.contains(p), "{last}");
    }

    // Units: the file's by default, SI on request.
    let beta = settable(&r).find(|v| v.unit == Some("rad")).unwrap();
    let si = text(&run(&["show", "PVplus_360", "--units", "si"]).stdout);
    let l = si
        .lines()
        .find(|l| l.trim_start().starts_with(&format!("{} ", beta.name)))
        .unwrap();
    assert!(l.contains(" rad "), "{l}");

    // --group narrows to the matching sections; a wrong one lists them.
    let group = beta.group.clone().unwrap();
    let o = run(&["show", "PVplus_360", "--group", &group]);
    let g = text(&o.stdout);
    assert!(g.contains(&format!("[{group}]")));
    assert!(
        g.lines().filter(|l| l.starts_with('[')).count()
            < s.lines().filter(|l| l.starts_with('[')).count()
    );
    let o = run(&["show", "PVplus_360", "--group", "no such section"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains(&group));

    // A path works as well as an identifier.
    let o = run(&["show", pv360_path().to_str().unwrap()]);
    assert!(o.status.success());
}

#[test]
fn build_one_overrides_into_a_new_fmu_and_leaves_the_library_alone() {
    let out = scratch("build-one");
    let lib = lib_so(&out);
    let before = fs::read(pv360_path()).unwrap();
    let (d, r) = pv360();
    // A pressure given in another display unit, and a torque without a unit.
    let p = settable(&r)
        .find(|v| v.unit == Some("Pa") && d.parameters.contains_key(&v.name))
        .unwrap();
    let t = settable(&r)
        .find(|v| v.unit == Some("N.m") && d.parameters.contains_key(&v.name))
        .unwrap();
    let p_new = match p.start {
        Some(axial_piston_fmu::registry::Start::Real(x)) => x * 0.9 / 1e6,
        _ => unreachable!(),
    };
    let set_p = format!("{}={p_new}MPa", p.name);
    let set_t = format!("{}=12", t.name);
    let o = build_one(
        &out,
        lib.to_str().unwrap(),
        &["--set", &set_p, "--set", &set_t],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(
        fs::read(pv360_path()).unwrap(),
        before,
        "library file changed"
    );
    let fmu = out.join("PVplus_360_custom.fmu");
    assert!(fmu.is_file(), "{}", text(&o.stdout));
    assert!(!out.join("PVplus_360.fmu").exists());
    let m = model_json(&fmu);
    assert_eq!(m.model_identifier, "PVplus_360_custom");
    let e = &m.parameters[&p.name];
    let si = units::to_si(e.value.as_f64().unwrap(), e.unit.as_deref().unwrap(), "Pa").unwrap();
    assert!((si - p_new * 1e6).abs() <= 1e-9 * si, "{si}");
    assert_eq!(e.provenance.as_str(), "assumed");
    assert_eq!(e.note.as_deref(), Some("set on the command line"));
    let e = &m.parameters[&t.name];
    assert_eq!(e.value.as_f64(), Some(12.0));
    assert_eq!(e.unit, d.parameters[&t.name].unit, "the file's unit");
    // Everything else as in the library file.
    for (k, v) in &d.parameters {
        if *k != p.name && *k != t.name {
            assert_eq!(&m.parameters[k], v, "{k}");
        }
    }
    // The packed registry agrees (the FMU builds from model.json).
    let reg =
        registry_for(&m, Some(&machines().join("resources"))).unwrap_or_else(|e| panic!("{e}"));
    match reg.by_name(&p.name).unwrap().start {
        Some(axial_piston_fmu::registry::Start::Real(x)) => {
            assert!((x - p_new * 1e6).abs() <= 1e-9 * x)
        }
        ref s => panic!("{s:?}"),
    }

    // --id names the FMU.
    let o = build_one(&out, lib.to_str().unwrap(), &["--id", "My_PV360"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(out.join("My_PV360.fmu").is_file());

    // A missing library says how to build it.
    let o = build_one(&out, "/nonexistent/lib.so", &[]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("cargo build --release -p fmu-core"));
    assert_eq!(fs::read(pv360_path()).unwrap(), before);
    let _ = fs::remove_dir_all(&out);
}

#[test]
fn errors_name_the_thing_and_fail() {
    let out = scratch("errors");
    let lib = lib_so(&out);
    let (_, r) = pv360();
    let build = |extra: &[&str]| build_one(&out, lib.to_str().unwrap(), extra);

    // Unknown machine: close matches.
    let o = run(&["show", "PVplus_36"]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    assert!(
        e.contains("unknown machine 'PVplus_36'") && e.contains("PVplus_360"),
        "{e}"
    );

    // Unknown parameter: close names.
    let real = settable(&r).next().unwrap();
    let typo = format!("{}x", real.name);
    let o = build(&["--set", &format!("{typo}=1")]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    assert!(e.contains(&format!("unknown parameter '{typo}'")), "{e}");
    assert!(e.contains(&real.name), "suggestion: {e}");

    // Wrong unit: the allowed ones.
    let p = settable(&r).find(|v| v.unit == Some("Pa")).unwrap();
    let o = build(&["--set", &format!("{}=3psi", p.name)]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    assert!(
        e.contains("psi") && e.contains(&p.name) && e.contains("bar") && e.contains("Pa"),
        "{e}"
    );
    assert!(e.contains("1 psi = 0.0689476 bar"), "the conversion: {e}");

    // Out of range: the range in display units.
    let v = settable(&r)
        .find(|v| v.unit == Some("rad") && v.max.is_some())
        .unwrap();
    let too_big = v.max.unwrap() * 2.0 + 1.0;
    let o = build(&["--set", &format!("{}={too_big}rad", v.name)]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    let max_deg = units::from_si(v.max.unwrap(), "rad", "deg").unwrap();
    assert!(
        e.contains("out of range") && e.contains(&v.name) && e.contains("deg"),
        "{e}"
    );
    assert!(e.contains(&format!("{}", max_deg.round())), "{e}");

    // Malformed --set: a usage error.
    for bad in ["nothing", "=3", "x=", "x=abc"] {
        let o = build(&["--set", bad]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(text(&o.stderr).contains("malformed --set"), "{bad}");
    }
    // Unknown option, missing --out.
    let o = build(&["--frob"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--frob"));
    let o = run(&["build-one", "PVplus_360"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--out"));
    // Nothing was written.
    assert!(!out.join("PVplus_360_custom.fmu").exists());
    let _ = fs::remove_dir_all(&out);
}

#[test]
fn every_command_explains_its_options() {
    for (cmd, words) in [
        ("list", &["--machines"][..]),
        ("show", &["--group", "--units", "--machines", "<MACHINE>"]),
        (
            "build-one",
            &[
                "--out",
                "--set",
                "--id",
                "--lib",
                "--machines",
                "cargo build --release -p fmu-core",
            ],
        ),
        (
            "transform",
            &[
                "--modules",
                "--out",
                "--id",
                "--force",
                "--title",
                "--series",
                "--size",
                "--machines",
            ],
        ),
    ] {
        let o = run(&[cmd, "--help"]);
        assert!(o.status.success(), "{cmd}");
        let h = text(&o.stdout);
        for w in words {
            assert!(h.contains(w), "{cmd} --help lacks {w}");
        }
        assert_eq!(text(&run(&["help", cmd]).stdout), h);
    }
    let h = text(&run(&["--help"]).stdout);
    for cmd in ["list", "show", "build-one", "transform"] {
        assert!(h.contains(cmd), "--help lacks {cmd}");
    }
}

/// The parameters a description gives with value null (to fill in).
fn nulls(d: &Description) -> Vec<&String> {
    d.parameters
        .iter()
        .filter(|(_, e)| e.value.is_null())
        .map(|(k, _)| k)
        .collect()
}

/// (slot, current choice, alternatives) of every module slot.
fn slots(r: &Registry, d: &Description) -> Vec<(String, String, Vec<String>)> {
    r.variables
        .iter()
        .filter_map(|v| match v.var_type {
            // module choices are `module.<slot>`; `fmu.input_range` is a
            // setting of every FMU, not a slot
            VarType::Enumeration(i)
                if v.causality == Causality::Parameter && v.name.starts_with("module.") =>
            {
                let slot = v.name.rsplit('.').next().unwrap().to_string();
                let items: Vec<String> = r.enum_types[i]
                    .items
                    .iter()
                    .map(|(n, _)| n.clone())
                    .collect();
                let cur = d
                    .modules
                    .get(&slot)
                    .cloned()
                    .unwrap_or_else(|| match v.start {
                        Some(axial_piston_fmu::registry::Start::Integer(k)) => {
                            items[k as usize - 1].clone()
                        }
                        _ => unreachable!(),
                    });
                let alt = items.into_iter().filter(|c| *c != cur).collect();
                Some((slot, cur, alt))
            }
            _ => None,
        })
        .collect()
}

#[test]
fn transform_writes_files_that_parse() {
    let dir = scratch("transform");
    let before = fs::read(pv360_path()).unwrap();
    let (d, r) = pv360();
    let mut written = 0;
    let mut round_trip = None;
    for (slot, cur, alts) in slots(&r, &d) {
        for alt in alts {
            let out = dir.join(format!("t_{slot}_{alt}.json"));
            let o = transform(
                "PVplus_360",
                &format!("{slot}={alt}"),
                out.to_str().unwrap(),
                &[],
            );
            if !o.status.success() {
                // Only a slot the new choice needs may stop it, and it is named.
                assert!(text(&o.stderr).contains("modules."), "{}", text(&o.stderr));
                continue;
            }
            written += 1;
            let t = Description::parse(&fs::read_to_string(&out).unwrap())
                .unwrap_or_else(|e| panic!("{slot}={alt}: {e}"));
            assert_eq!(t.modules[&slot], alt);
            assert_eq!(t.model_identifier, format!("t_{slot}_{alt}"));
            let s = text(&o.stdout);
            // A switch that only drops parameters: the file builds, and
            // switching back must bring them back.
            // (Copied starting values may not fit the new geometry: only a
            // file that builds can be transformed back.)
            let builds = run(&["show", out.to_str().unwrap()]).status.success();
            if s.contains("dropped") && !s.contains("FILL IN") && builds && round_trip.is_none() {
                round_trip = Some((slot.clone(), cur.clone(), out.clone()));
            }
            // Parameters with value null are listed and make the file fail.
            let nulls: Vec<&String> = nulls(&t);
            for n in &nulls {
                assert!(s.contains(n.as_str()), "{n} not listed:\n{s}");
            }
            if !nulls.is_empty() {
                assert!(s.contains("FILL IN"));
                assert_eq!(run(&["show", out.to_str().unwrap()]).status.code(), Some(1));
            }
        }
    }
    assert!(written > 0, "no transform succeeded");
    assert_eq!(
        fs::read(pv360_path()).unwrap(),
        before,
        "library file changed"
    );

    // Back again: the dropped parameters come from a library machine that
    // uses the module, as assumed starting points.
    let (slot, cur, there) = round_trip.expect("a switch that drops parameters");
    let back = dir.join("back.json");
    let o = transform(
        there.to_str().unwrap(),
        &format!("{slot}={cur}"),
        back.to_str().unwrap(),
        &["--id", "Back_again"],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let b = Description::parse(&fs::read_to_string(&back).unwrap()).unwrap();
    let t = Description::parse(&fs::read_to_string(&there).unwrap()).unwrap();
    let restored: Vec<&String> = b
        .parameters
        .keys()
        .filter(|k| !t.parameters.contains_key(*k))
        .collect();
    assert!(!restored.is_empty());
    for k in restored {
        let e = &b.parameters[k];
        assert_eq!(e.provenance.as_str(), "assumed", "{k}");
        let note = e.note.as_deref().unwrap();
        assert!(
            note.starts_with("copied from ") && note.ends_with(" as a starting point"),
            "{note}"
        );
        assert!(!e.value.is_null());
    }
    assert!(registry_for(&b, Some(&machines().join("resources"))).is_ok());

    // Without a donor in the library the same parameters are left to fill in.
    let lonely = lib_with_360("transform-lonely");
    let out = dir.join("fill.json");
    let o = transform(
        there.to_str().unwrap(),
        &format!("{slot}={cur}"),
        out.to_str().unwrap(),
        &["--machines", lonely.to_str().unwrap()],
    );
    // The only library machine is the one `there` came from: it still
    // counts as a donor (it is not the source file).
    assert!(o.status.success(), "{}", text(&o.stderr));
    fs::remove_file(lonely.join("pvplus_360.json")).unwrap();
    let o = transform(
        there.to_str().unwrap(),
        &format!("{slot}={cur}"),
        out.to_str().unwrap(),
        &["--force", "--machines", lonely.to_str().unwrap()],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    let f = Description::parse(&fs::read_to_string(&out).unwrap()).unwrap();
    let nulls: Vec<&String> = nulls(&f);
    assert!(!nulls.is_empty() && s.contains("FILL IN"), "{s}");
    for n in nulls {
        assert!(s.contains(n.as_str()), "{n}");
    }

    // Errors: unknown slot or choice, existing file, the source itself.
    let o = transform("PVplus_360", &format!("{slot}x={cur}"), "/tmp/x.json", &[]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains(&format!("{slot}x")) && text(&o.stderr).contains(&slot));
    let o = transform(
        "PVplus_360",
        &format!("{slot}=nonesuch"),
        "/tmp/x.json",
        &[],
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("nonesuch") && text(&o.stderr).contains(&cur));
    let o = transform(
        "PVplus_360",
        &format!("{slot}={cur}"),
        back.to_str().unwrap(),
        &[],
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("--force"));
    let o = transform(
        "PVplus_360",
        &format!("{slot}={cur}"),
        pv360_path().to_str().unwrap(),
        &["--force"],
    );
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(fs::read(pv360_path()).unwrap(), before);
    let _ = fs::remove_dir_all(&dir);
    let _ = fs::remove_dir_all(&lonely);
}

/// A description that fails the consistency check (a start angle outside the
/// end stops) builds once `--set` repairs it: the values are applied before
/// the file is checked. Without the repair it is refused, naming the value.
#[test]
fn build_one_repairs_a_file_that_does_not_build() {
    let lib_dir = lib_with_360("repair");
    let out = lib_dir.join("out");
    let lib = lib_so(&lib_dir);
    let (d, r) = pv360();
    // the start angle, found by what its description says it must satisfy
    let start = settable(&r)
        .find(|v| v.description.contains("must lie between"))
        .unwrap();
    let entry = &d.parameters[&start.name];
    let unit = entry.unit.clone().unwrap();
    let good = entry.value.as_f64().unwrap();
    let max_si = r.by_name(&start.name).unwrap().max.unwrap();
    // above the end stop but inside the parameter's own range
    let hi = units::from_si(max_si, "rad", &unit).unwrap();
    let bad = good + 0.5 * (hi - good);
    let broken = fs::read_to_string(pv360_path())
        .unwrap()
        .parse::<serde_json::Value>()
        .map(|mut j| {
            j["parameters"][&start.name]["value"] = serde_json::json!(bad);
            j.to_string()
        })
        .unwrap();
    let file = lib_dir.join("pvplus_360.json");
    fs::write(&file, &broken).unwrap();
    let run_one = |extra: &[&str]| {
        let mut a = vec![
            "build-one",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--lib",
            lib.to_str().unwrap(),
        ];
        a.extend_from_slice(extra);
        run(&a)
    };
    let o = run_one(&[]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    assert!(
        e.contains("does not build") && e.contains(&start.name),
        "{e}"
    );
    // a --set of another parameter does not repair it, and says so
    let other = settable(&r)
        .find(|v| v.name != start.name && d.parameters.contains_key(&v.name))
        .unwrap();
    let same = format!(
        "{}={}",
        other.name,
        d.parameters[&other.name].value.as_f64().unwrap()
    );
    let o = run_one(&["--set", &same]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("with the --set values"));
    assert!(!out.join("PVplus_360_custom.fmu").exists());
    // the repair builds, and the FMU carries the repaired value
    let fix = format!("{}={good}{unit}", start.name);
    let o = run_one(&["--set", &fix]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let m = model_json(&out.join("PVplus_360_custom.fmu"));
    assert_eq!(m.parameters[&start.name].value.as_f64(), Some(good));
    assert_eq!(fs::read_to_string(&file).unwrap(), broken, "file changed");
    let _ = fs::remove_dir_all(&lib_dir);
}

/// A module choice given by its item name (`--set module.<slot>=<item>`)
/// gets the module-choice message with the `transform` to run, as a number
/// does; a model without module slots says so on `transform`.
#[test]
fn module_choices_are_named_as_such() {
    let out = scratch("module-set");
    let lib = lib_so(&out);
    let (d, r) = pv360();
    let (slot, _, alts) = slots(&r, &d).into_iter().next().unwrap();
    for value in [alts[0].clone(), "2".to_string()] {
        let set = format!("module.{slot}={value}");
        let o = build_one(&out, lib.to_str().unwrap(), &["--set", &set]);
        assert_eq!(o.status.code(), Some(1), "{set}");
        let e = text(&o.stderr);
        assert!(
            e.contains("is a module choice") && e.contains(&format!("--modules {slot}=")),
            "{set}: {e}"
        );
        assert!(
            !e.contains("malformed") && !e.contains("number"),
            "{set}: {e}"
        );
    }
    // a model whose only Enumeration parameter is fmu.input_range has no slots
    let mmc = machines().join("mmc.json");
    let md = Description::parse(&fs::read_to_string(&mmc).unwrap()).unwrap();
    assert!(md.modules.is_empty());
    let o = transform(
        mmc.to_str().unwrap(),
        "input_range=clamp",
        out.join("m.json").to_str().unwrap(),
        &[],
    );
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    assert!(e.contains("has no module slots"), "{e}");
    assert!(!out.join("m.json").exists());
    let o = run(&["show", mmc.to_str().unwrap()]);
    assert!(!text(&o.stdout).contains("MODULES"), "{}", text(&o.stdout));
    let _ = fs::remove_dir_all(&out);
}

/// An end stop raised past the catalogue displacement builds, with a
/// warning naming the angle, the catalogue displacement and the angle that
/// reaches it; the library value gives none.
#[test]
fn end_stop_above_the_catalogue_displacement_warns() {
    let out = lib_with_360("beta-max");
    let lib = lib_so(&out);
    let (d, _) = pv360();
    let e = &d.parameters["swivel.beta_max"];
    let beta = e.value.as_f64().unwrap();
    let unit = e.unit.clone().unwrap();
    // without pulsation tables, which another end stop would derive anew (slow)
    let file = out.join("pvplus_360.json");
    let mut j: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(&file).unwrap()).unwrap();
    j["modules"]["pulsation"] = serde_json::json!("off");
    fs::write(&file, j.to_string()).unwrap();
    let warned = |set: &[&str]| {
        let mut a = vec![
            "build-one",
            file.to_str().unwrap(),
            "--lib",
            lib.to_str().unwrap(),
        ];
        a.extend_from_slice(&["--out", out.to_str().unwrap()]);
        a.extend_from_slice(set);
        let o = run(&a);
        assert!(o.status.success(), "{}", text(&o.stderr));
        text(&o.stderr)
    };
    let e = warned(&[]);
    assert!(!e.contains("warning"), "{e}");
    let raised = format!("swivel.beta_max={}{unit}", beta * 1.25);
    let e = warned(&["--set", &raised]);
    assert!(
        e.contains("warning")
            && e.contains("swivel.beta_max")
            && e.contains("above machine.displacement_catalogue"),
        "{e}"
    );
    // the angle that gives the catalogue displacement is the library's (to 0.5 %)
    let at: f64 = e
        .split("reached at ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("{e}"));
    let beta_deg = units::to_si(beta, &unit, "rad").unwrap().to_degrees();
    assert!((at / beta_deg - 1.0).abs() < 0.005, "{at} vs {beta_deg}");
    let _ = fs::remove_dir_all(&out);
}
