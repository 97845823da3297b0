//! The datasheet of the machine FMUs (`documentation/index.html`), the
//! `fmu-export datasheet` command, and prebuilt binaries of other
//! platforms (`--binary`).

mod common;

use std::f64::consts::{PI, TAU};
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

use axial_piston_fmu::description::Description;
use fmu_export::datasheet::efficiency::{self, Point};
use fmu_export::datasheet::response::crossing;
use fmu_export::datasheet::rig::Rig;
use fmu_export::datasheet::ripple::amplitude;
use fmu_export::datasheet::{self, Operation};

use common::text;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn res_dir() -> PathBuf {
    root().join("machines/resources")
}

fn load(file: &str) -> (Description, Vec<u8>, serde_json::Value) {
    let bytes = fs::read(root().join("machines").join(file)).unwrap();
    let text = String::from_utf8(bytes.clone()).unwrap();
    let desc = Description::parse(&text).unwrap();
    let raw: serde_json::Value = serde_json::from_str(&text).unwrap();
    (desc, bytes, raw)
}

/// A parameter of the raw description file in SI, read here with its own
/// small unit table (not through the crate's unit conversion).
fn si(raw: &serde_json::Value, name: &str) -> f64 {
    let p = &raw["parameters"][name];
    let v = p["value"].as_f64().unwrap_or_else(|| panic!("{name}"));
    let factor = match p["unit"].as_str().unwrap_or("1") {
        "bar" => 1e5,
        "cm3" => 1e-6,
        "mm" => 1e-3,
        "deg" => PI / 180.0,
        "rpm" => TAU / 60.0,
        "m3/(s.Pa)" | "1" | "N.m" | "N.m.s/rad" | "kg" => 1.0,
        u => panic!("{name}: unit {u} not in the test's table"),
    };
    v * factor
}

/// Geometric displacement per revolution at `beta` from the description's
/// piston geometry: inline `z A 2 Rb tan(beta)`, bent-axis `z A 2 Rf sin(beta)`.
fn displacement(raw: &serde_json::Value, beta: f64) -> f64 {
    let z = raw["parameters"]["pumping_group.z"]["value"]
        .as_f64()
        .unwrap();
    let d = si(raw, "pumping_group.d_piston");
    let area = PI * d * d / 4.0;
    match raw["modules"]["pumping_group"].as_str().unwrap() {
        "inline" => z * area * 2.0 * si(raw, "pumping_group.Rb") * beta.tan(),
        "bent_axis" => z * area * 2.0 * si(raw, "pumping_group.Rf") * beta.sin(),
        other => panic!("pumping group {other}"),
    }
}

/// The pressure sweep of a machine.
fn sweep(file: &str) -> (Operation, serde_json::Value, Vec<[Point; 3]>) {
    let (desc, _, raw) = load(file);
    let rig = Rig::new(&desc, &res_dir()).unwrap();
    let op = Operation::of(&desc);
    let g = efficiency::Grid {
        dp_rated: si(&raw, "machine.pressure_rated"),
        speed_rated: si(&raw, "machine.speed_rated"),
        beta_max: si(&raw, "swivel.beta_max"),
        beta_low: 0.1 * si(&raw, "swivel.beta_max"),
    };
    (op, raw, efficiency::over_pressure(&rig, op, &g).unwrap())
}

/// Volumetric efficiency against the leakage closed form of the loss
/// model's documentation, from the description's coefficients and
/// geometry read here: independent of the model's loss code and of the
/// datasheet's efficiency formulas (which divide the FMU's port flow by
/// its `displacement` output). With the case at the low pressure the
/// leakage is `(k_int + k_ext) dp + V_c dp / K n` (internal, external of
/// the high-pressure port, compression of the dead volume).
#[test]
fn volumetric_efficiency_is_the_leakage_closed_form() {
    for (file, expect) in [
        ("pvplus_360.json", Operation::Pump),
        ("v14_110.json", Operation::Motor),
    ] {
        let (op, raw, rows) = sweep(file);
        assert_eq!(op, expect, "{file}");
        let k = si(&raw, "losses.leak_internal") + si(&raw, "losses.leak_external");
        let vc_over_k = si(&raw, "losses.compression_volume") / si(&raw, "fluid.K_oil");
        let v = displacement(&raw, si(&raw, "swivel.beta_max"));
        for p in rows.iter().flatten() {
            let n = p.speed / TAU;
            let q_geo = v * n;
            let leak = k * p.dp + vc_over_k * p.dp * n;
            let eta = match op {
                Operation::Pump => (q_geo - leak) / q_geo,
                Operation::Motor => q_geo / (q_geo + leak),
            };
            assert!(
                (p.eta_v - eta).abs() < 1e-6,
                "{file} dp {} speed {}: eta_v {} vs closed form {eta}",
                p.dp,
                p.speed,
                p.eta_v
            );
        }
    }
}

/// Overall efficiency against the energy balance: with the case at the
/// low pressure the hydraulic power is dp Q, and input = output +
/// `power.loss`, so eta_t = 1 - loss / input. Independent of the
/// datasheet's eta_v eta_hm product (it uses the FMU's `power.loss`
/// output, not its flows and torque).
#[test]
fn overall_efficiency_closes_the_energy_balance() {
    for file in ["pvplus_360.json", "v14_110.json", "vp1_045.json"] {
        let (op, _, rows) = sweep(file);
        for p in rows.iter().flatten() {
            let input = match op {
                Operation::Pump => p.power_shaft,
                Operation::Motor => p.dp * p.flow,
            };
            let eta = 1.0 - p.power_loss / input;
            assert!(
                (p.eta_t - eta).abs() < 1e-9,
                "{file} dp {}: eta_t {} vs 1 - loss/input {eta}",
                p.dp,
                p.eta_t
            );
            assert!(p.eta_t > 0.0 && p.eta_t < 1.0, "{file}: {}", p.eta_t);
        }
    }
}

/// 10 % / 90 % crossings against closed forms: a ramp and a first-order
/// lag 1 - exp(-t/tau), whose 10-90 % time is tau ln 9.
#[test]
fn crossings_match_closed_forms() {
    let ramp: Vec<(f64, f64)> = (0..=100)
        .map(|i| (i as f64 * 0.01, i as f64 * 0.01))
        .collect();
    let t = crossing(&ramp, 0.9).unwrap() - crossing(&ramp, 0.1).unwrap();
    assert!((t - 0.8).abs() < 1e-12, "{t}");
    let tau = 0.02;
    let lag: Vec<(f64, f64)> = (0..=20000)
        .map(|i| {
            let t = i as f64 * 1e-5;
            (t, 2.0 - 1.5 * (1.0 - (-t / tau).exp())) // falling 2 -> 0.5
        })
        .collect();
    let t10 = crossing(&lag, 2.0 - 0.15).unwrap();
    let t90 = crossing(&lag, 2.0 - 1.35).unwrap();
    assert!(
        ((t90 - t10) - tau * 9f64.ln()).abs() < 1e-6,
        "{}",
        t90 - t10
    );
    assert_eq!(crossing(&lag, 0.1), None, "never reached");
}

/// The spectrum's amplitude of a sampled sum of cosines is each cosine's
/// amplitude (closed form); other orders are zero.
#[test]
fn spectrum_amplitudes_of_known_signal() {
    let n = 144 * 3; // 3 revolutions, 144 samples per revolution
    let x: Vec<f64> = (0..n)
        .map(|i| {
            let rev = i as f64 / 144.0;
            5.0 + 0.7 * (TAU * 9.0 * rev + 0.3).cos() + 0.2 * (TAU * 18.0 * rev).sin()
        })
        .collect();
    assert!((amplitude(&x, 9 * 3) - 0.7).abs() < 1e-9);
    assert!((amplitude(&x, 18 * 3) - 0.2).abs() < 1e-9);
    assert!(amplitude(&x, 5 * 3) < 1e-9);
}

/// The mean flow of the piston-resolved model (every chamber a state,
/// gap leakage per piston) against the lumped loss model's flow at the
/// same point: two separate models of the same machine agree within 3 %.
#[test]
fn piston_model_mean_flow_agrees_with_the_lumped_model() {
    let (desc, _, _) = load("pvplus_360.json");
    let ds = datasheet::compute(&desc, &res_dir()).unwrap();
    let r = ds.ripple.as_ref().unwrap();
    let rated = ds.rated.as_ref().unwrap();
    let rel = (r.mean - rated.flow).abs() / rated.flow;
    assert!(
        rel < 0.03,
        "pistons {} vs lumped {} m3/s",
        r.mean,
        rated.flow
    );
    assert_eq!(r.z, 9);
    // the ripple's strongest order is a multiple of the piston count
    let (k, _) = r
        .orders
        .iter()
        .enumerate()
        .fold((0, 0.0), |b, (i, a)| if *a > b.1 { (i + 1, *a) } else { b });
    assert_eq!(k % 9, 0, "strongest order {k}");
    assert!(ds.response.is_ok(), "{:?}", ds.response.as_ref().err());
}

/// The resources a machine FMU ships: (name, path in the library).
fn shipped(desc: &Description) -> Vec<(String, PathBuf)> {
    desc.resources
        .iter()
        .map(|n| (n.clone(), res_dir().join(n)))
        .collect()
}

/// Every number in the datasheet's tables is rounded (no float noise such
/// as 0.10715000000000001), and the same input gives the same bytes,
/// computed or read from the cache.
#[test]
fn section_is_rounded_and_reproducible_through_the_cache() {
    let (desc, bytes, _) = load("vp1_045.json");
    let res = shipped(&desc);
    let a = datasheet::section(&desc, &bytes, &res_dir(), &res, None)
        .unwrap()
        .unwrap();
    let b = datasheet::section(&desc, &bytes, &res_dir(), &res, None)
        .unwrap()
        .unwrap();
    assert_eq!(a, b, "two computations differ");
    let cache = common::scratch("datasheet", "cache");
    let c = datasheet::section(&desc, &bytes, &res_dir(), &res, Some(&cache))
        .unwrap()
        .unwrap();
    assert_eq!(fs::read_dir(&cache).unwrap().count(), 1, "one cache entry");
    let d = datasheet::section(&desc, &bytes, &res_dir(), &res, Some(&cache))
        .unwrap()
        .unwrap();
    assert_eq!(a, c);
    assert_eq!(a, d);
    // a different description is a different key
    let mut other = bytes.clone();
    other.extend_from_slice(b"\n");
    datasheet::section(&desc, &other, &res_dir(), &res, Some(&cache)).unwrap();
    assert_eq!(fs::read_dir(&cache).unwrap().count(), 2);
    // pruning keeps the given key (and files that are no cache entries)
    fs::write(cache.join("notes.txt"), b"kept").unwrap();
    let keep = datasheet::cache::key(&bytes, &res).unwrap();
    assert_eq!(
        datasheet::cache::prune(&cache, std::slice::from_ref(&keep)).unwrap(),
        1
    );
    assert!(cache.join(format!("{keep}.html")).is_file());
    assert!(cache.join("notes.txt").is_file());
    assert_eq!(fs::read_dir(&cache).unwrap().count(), 2);
    let mut cells = 0;
    for cell in a.split("<td class=\"num\">").skip(1) {
        let v = &cell[..cell.find("</td>").unwrap()];
        for num in v.split(|c: char| !(c.is_ascii_digit() || c == '.')) {
            if let Some((_, frac)) = num.split_once('.') {
                assert!(frac.len() <= 2, "float noise in '{v}'");
            }
        }
        cells += 1;
    }
    assert!(cells > 100, "{cells} numeric cells");
    assert!(!a.contains(datasheet::html::FAILED), "a part failed");
    assert_eq!(a.matches("<svg").count(), 7, "seven charts");
    for label in ["[bar]", "[%]", "[deg]", "[ms]", "[L/min]", "shaft order"] {
        assert!(a.contains(label), "axis label {label}");
    }
    // components have none
    let (mmc, mb, _) = load("mmc.json");
    assert_eq!(
        datasheet::section(&mmc, &mb, &res_dir(), &[], None).unwrap(),
        None
    );
}

fn zip_entry(fmu: &Path, name: &str) -> Option<Vec<u8>> {
    let mut z = zip::ZipArchive::new(fs::File::open(fmu).unwrap()).unwrap();
    let mut e = z.by_name(name).ok()?;
    let mut v = Vec::new();
    e.read_to_end(&mut v).unwrap();
    Some(v)
}

/// `fmu-export datasheet` writes the page the FMU carries, byte for byte;
/// two builds of the FMU are byte-identical.
#[test]
fn command_writes_the_fmus_page_and_builds_are_reproducible() {
    let s = common::scratch("datasheet", "cmd");
    let lib = s.join("lib.so");
    fs::write(&lib, b"\x7fELF stand-in for the shared library").unwrap();
    let desc = root().join("machines/pvplus_016.json");
    let mut fmus = Vec::new();
    for tag in ["a", "b"] {
        let out = s.join(tag);
        let o = common::run_in(
            None,
            &[
                "build",
                "--lib",
                lib.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
                desc.to_str().unwrap(),
            ],
        );
        assert!(o.status.success(), "{}", text(&o.stderr));
        fmus.push(fs::read(out.join("PVplus_016.fmu")).unwrap());
    }
    assert!(fmus[0] == fmus[1], "two builds differ");
    let page = s.join("page.html");
    let o = common::run_in(
        Some(&root()),
        &["datasheet", "PVplus_016", "--out", page.to_str().unwrap()],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let fmu_page = zip_entry(&s.join("a/PVplus_016.fmu"), "documentation/index.html").unwrap();
    assert!(
        fs::read(&page).unwrap() == fmu_page,
        "page differs from the FMU's"
    );
    assert!(text(&fmu_page).contains("id=\"datasheet\""));
}

#[test]
fn command_errors_name_the_problem() {
    let s = common::scratch("datasheet", "errors");
    let run = |args: &[&str]| common::run_in(Some(&root()), args);
    let o = run(&["datasheet", "--help"]);
    assert!(o.status.success() && text(&o.stdout).contains("USAGE"));
    let o = run(&["datasheet"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("datasheet needs a machine"),
        "{}",
        text(&o.stderr)
    );
    let o = run(&["datasheet", "PVplus_999"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("PVplus_999"),
        "{}",
        text(&o.stderr)
    );
    let o = run(&["datasheet", "MMC"]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    assert!(
        e.contains("mmc.json") && e.contains("machine and unit descriptions"),
        "{e}"
    );
    let missing = s.join("nope/page.html");
    let o = run(&[
        "datasheet",
        "PVplus_016",
        "--out",
        missing.to_str().unwrap(),
    ]);
    let e = text(&o.stderr);
    assert!(e.contains("does not exist") && e.contains("nope"), "{e}");
    let o = run(&["datasheet", "PVplus_016", "--out", s.to_str().unwrap()]);
    assert!(
        text(&o.stderr).contains("is a folder"),
        "{}",
        text(&o.stderr)
    );
    let o = run(&["datasheet", "PVplus_016", "--bogus"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--bogus"));
}

/// `--binary PLATFORM=FILE`: packed under the FMU's identifier, checked
/// for extension and executable magic, errors naming the file.
#[test]
fn prebuilt_binaries_of_other_platforms() {
    let s = common::scratch("datasheet", "binaries");
    let lib = s.join("lib.so");
    fs::write(&lib, b"\x7fELF stand-in").unwrap();
    let dll = s.join("axial_piston_fmu.dll");
    fs::write(&dll, b"MZ\x90\x00 stand-in PE").unwrap();
    let dylib = s.join("libaxial_piston_fmu.dylib");
    fs::write(&dylib, [0xcf, 0xfa, 0xed, 0xfe, 7, 0, 0, 1]).unwrap();
    let desc = root().join("machines/mmc.json");
    let out = s.join("out");
    let build = |bins: &[String]| {
        let mut a = vec![
            "build".to_string(),
            "--lib".into(),
            lib.display().to_string(),
            "--out".into(),
            out.display().to_string(),
        ];
        for b in bins {
            a.push("--binary".into());
            a.push(b.clone());
        }
        a.push(desc.display().to_string());
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        common::run_in(None, &a)
    };
    let o = build(&[
        format!("win64={}", dll.display()),
        format!("darwin64={}", dylib.display()),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let fmu = out.join("MMC.fmu");
    assert_eq!(
        zip_entry(&fmu, "binaries/win64/MMC.dll").unwrap(),
        fs::read(&dll).unwrap()
    );
    assert_eq!(
        zip_entry(&fmu, "binaries/darwin64/MMC.dylib").unwrap(),
        fs::read(&dylib).unwrap()
    );
    assert!(zip_entry(&fmu, "binaries/linux64/MMC.so").is_some());
    // errors: wrong magic, wrong extension, missing file, platform, twice
    let elf_as_dll = s.join("elf.dll");
    fs::write(&elf_as_dll, b"\x7fELF").unwrap();
    let cases: Vec<(String, &str)> = vec![
        (
            format!("win64={}", elf_as_dll.display()),
            "not a Windows PE library",
        ),
        (
            format!("darwin64={}", dll.display()),
            "must be a .dylib file",
        ),
        (
            format!("win64={}", s.join("absent.dll").display()),
            "cannot read win64 binary",
        ),
        (
            format!("win32={}", dll.display()),
            "unknown platform 'win32'",
        ),
        ("win64".to_string(), "give PLATFORM=PATH"),
    ];
    for (arg, want) in cases {
        let o = build(std::slice::from_ref(&arg));
        assert!(!o.status.success(), "{arg}");
        let e = text(&o.stderr);
        assert!(e.contains(want), "{arg}: {e}");
    }
    let o = build(&[
        format!("win64={}", dll.display()),
        format!("win64={}", dll.display()),
    ]);
    assert!(text(&o.stderr).contains("given twice"));
    // the xtask folder convention
    let dir = s.join("bins");
    assert!(fmu_export::binaries::binaries_in(&dir)
        .unwrap_err()
        .contains("no such folder"));
    fs::create_dir_all(dir.join("win64")).unwrap();
    let e = fmu_export::binaries::binaries_in(&dir).unwrap_err();
    assert!(
        e.contains("found none of") && e.contains("axial_piston_fmu.dll"),
        "{e}"
    );
    fs::copy(&dll, dir.join("win64/axial_piston_fmu.dll")).unwrap();
    let found = fmu_export::binaries::binaries_in(&dir).unwrap();
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].platform.name(), "win64");
}

/// A unit's inlined description and its machine's resources folder.
fn unit(file: &str) -> (Description, PathBuf) {
    let path = res_dir().parent().unwrap().join("units").join(file);
    let i =
        axial_piston_fmu::fmu::unit::inline::inline_parts(&path, fs::read(&path).unwrap()).unwrap();
    let d = Description::parse(std::str::from_utf8(&i.bytes).unwrap()).unwrap();
    (d, i.machine_resources.unwrap())
}

/// The response under the MMC against what it must be physically, not
/// against the code that computes it: after the outlet pressure steps above
/// the setting the pump ends near zero displacement (it delivers only its
/// leakage, a small angle), after the step back at full angle (the stop);
/// each crossing lies inside its window, and the controlled destroke is
/// slower than the ideal setting-chamber pressure step of the machine's
/// own datasheet (the MMC's valve must first fill the setting chamber).
#[test]
fn unit_response_under_the_mmc_destrokes_and_strokes() {
    let (d, res) = unit("pvplus_360_mmc.json");
    let [a, b] = datasheet::controlled::steps(&d, &res).unwrap();
    let beta_max = 20f64.to_radians();
    let (t10, t90, from, to) = (a.t10, a.t90, a.beta_from, a.beta_to);
    assert!(
        (from - beta_max).abs() < 0.01 * beta_max,
        "starts at full angle: {from}"
    );
    assert!(to.abs() < 0.1 * beta_max, "destroked: {to}");
    let (t10, t90) = (t10.unwrap(), t90.unwrap());
    assert!(0.0 < t10 && t10 < t90 && t90 < datasheet::controlled::WINDOW);
    let (back90, from2, to2) = (b.t90, b.beta_from, b.beta_to);
    assert!(
        (from2 - to).abs() < 1e-9 && (to2 - beta_max).abs() < 0.01 * beta_max,
        "{from2} -> {to2}"
    );
    assert!(back90.is_some());
    let (desc, _, _) = load("pvplus_360.json");
    let ideal = datasheet::compute(&desc, &res_dir())
        .unwrap()
        .response
        .unwrap();
    let ideal_destroke = ideal.iter().find(|t| t.kind() == "destroke").unwrap();
    assert!(
        t90 > ideal_destroke.t90.unwrap(),
        "{t90} s against the ideal {:?}",
        ideal_destroke.t90
    );
    let page = datasheet::controlled::section(&d, &res);
    assert!(
        page.contains("destroke") && !page.contains(datasheet::html::FAILED),
        "{page}"
    );
    assert!(datasheet::controlled::machine_part_of("PVplus_360_MMC", &page).is_some());
}
