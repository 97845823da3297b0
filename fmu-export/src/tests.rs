//! Unit tests of the packer, on the `test_lag` model kind.

use std::collections::HashMap;
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

use axial_piston_fmu::description::{guid_of, Description};
use axial_piston_fmu::registry::{
    Causality, EnumType, Initial, Provenance, Registry, Start, VarSpec, Variability,
};
use axial_piston_fmu::units::u;
use quick_xml::events::Event;
use quick_xml::Reader;

use crate::{build_fmu, model_description_xml, prepare};

const LAG: &str = r#"{"kind":"test_lag","model_identifier":"TestLag","title":"Test lag","parameters":{"tau":{"value":0.1,"unit":"s","provenance":"assumed"},"y0":{"value":0.0,"provenance":"assumed"}}}"#;

/// A scratch folder removed on drop.
struct Scratch(PathBuf);

impl Scratch {
    fn new(tag: &str) -> Scratch {
        let p = std::env::temp_dir().join(format!("fmu-export-{}-{tag}", std::process::id()));
        let _ = fs::remove_dir_all(&p);
        fs::create_dir_all(&p).unwrap();
        Scratch(p)
    }
    fn file(&self, name: &str, content: &[u8]) -> PathBuf {
        let p = self.0.join(name);
        if let Some(d) = p.parent() {
            fs::create_dir_all(d).unwrap();
        }
        fs::write(&p, content).unwrap();
        p
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

/// One element of the parsed XML: name, attributes, path of ancestors.
#[derive(Debug, Clone)]
struct El {
    name: String,
    attrs: HashMap<String, String>,
    parents: Vec<String>,
}

/// Parse the XML fully (fails on any well-formedness error) into a flat list
/// of elements in document order.
fn parse(xml: &str) -> Vec<El> {
    let mut r = Reader::from_str(xml);
    r.config_mut().check_end_names = true;
    let mut stack: Vec<String> = Vec::new();
    let mut out = Vec::new();
    loop {
        let ev = r
            .read_event()
            .unwrap_or_else(|e| panic!("XML error at {}: {e}", r.error_position()));
        match ev {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let name = e.name().as_ref().to_string();
                let mut attrs = HashMap::new();
                for a in e.attributes() {
                    let a = a.unwrap();
                    let k = a.key.as_ref().to_string();
                    // what a conforming XML parser sees (attribute-value normalisation)
                    let v = a
                        .normalized_value(quick_xml::XmlVersion::Explicit1_0)
                        .unwrap()
                        .into_owned();
                    assert!(
                        attrs.insert(k.clone(), v).is_none(),
                        "duplicate attribute {k} on {name}"
                    );
                }
                out.push(El {
                    name: name.clone(),
                    attrs,
                    parents: stack.clone(),
                });
                if matches!(ev, Event::Start(_)) {
                    stack.push(name);
                }
            }
            Event::End(_) => {
                stack.pop();
            }
            Event::Eof => break,
            _ => {}
        }
    }
    assert!(stack.is_empty(), "unclosed elements {stack:?}");
    out
}

/// ScalarVariables with their type element, in document order.
/// The `<Unknown>` elements of a `ModelStructure` list (`Outputs`, `InitialUnknowns`).
fn unknowns<'a>(els: &'a [El], list: &str) -> Vec<&'a El> {
    els.iter()
        .filter(|e| e.name == "Unknown" && e.parents.last().unwrap() == list)
        .collect()
}

fn scalar_variables(els: &[El]) -> Vec<(El, El)> {
    let mut out = Vec::new();
    for (i, e) in els.iter().enumerate() {
        if e.name == "ScalarVariable" {
            let t = els[i + 1].clone();
            assert_eq!(t.parents.last().map(String::as_str), Some("ScalarVariable"));
            out.push((e.clone(), t));
        }
    }
    out
}

fn lag_registry() -> (Description, Registry) {
    let d = Description::parse(LAG).unwrap();
    let r = axial_piston_fmu::models::registry_for(&d, None).unwrap();
    (d, r)
}

#[test]
fn xml_is_well_formed_and_lists_every_variable() {
    let (d, r) = lag_registry();
    let guid = guid_of(LAG.as_bytes());
    let xml = model_description_xml(&d, &r, &guid).unwrap();
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
    let els = parse(&xml);
    let root = &els[0];
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(root.attrs["fmiVersion"], "2.0");
    assert_eq!(root.attrs["guid"], guid);
    assert_eq!(root.attrs["modelName"], "Test lag");
    assert_eq!(root.attrs["variableNamingConvention"], "structured");
    assert_eq!(root.attrs["numberOfEventIndicators"], "0");
    assert!(root.attrs["generationTool"].starts_with("axial-piston-fmu "));
    assert!(!root.attrs.contains_key("generationDateAndTime"));
    // top-level order required by the schema
    let top: Vec<&str> = els
        .iter()
        .filter(|e| e.parents.len() == 1)
        .map(|e| e.name.as_str())
        .collect();
    assert_eq!(
        top,
        [
            "CoSimulation",
            "UnitDefinitions",
            // every FMU's fmu.input_range
            "TypeDefinitions",
            "LogCategories",
            "ModelVariables",
            "ModelStructure"
        ]
    );
    let cs = els.iter().find(|e| e.name == "CoSimulation").unwrap();
    assert_eq!(cs.attrs["modelIdentifier"], "TestLag");
    for (k, v) in [
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canInterpolateInputs", "false"),
        ("needsExecutionTool", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("providesDirectionalDerivative", "false"),
    ] {
        assert_eq!(cs.attrs[k], v, "{k}");
    }
    let cats: Vec<&str> = els
        .iter()
        .filter(|e| e.name == "Category")
        .map(|e| e.attrs["name"].as_str())
        .collect();
    let want: Vec<&str> = axial_piston_fmu::slave::Category::ALL
        .iter()
        .map(|c| c.name())
        .collect();
    assert_eq!(cats, want);

    let svs = scalar_variables(&els);
    assert_eq!(svs.len(), r.variables.len());
    // the lag's own Real variables (the registry adds fmu.input_range last)
    let own = r
        .variables
        .iter()
        .filter(|v| v.var_type == axial_piston_fmu::registry::VarType::Real);
    for (v, (sv, t)) in own.zip(&svs) {
        assert_eq!(sv.attrs["name"], v.name);
        assert_eq!(sv.attrs["valueReference"], v.value_reference.to_string());
        assert_eq!(sv.attrs["causality"], v.causality.as_str());
        assert_eq!(sv.attrs["variability"], v.variability.as_str());
        if v.causality == Causality::Input {
            assert!(!sv.attrs.contains_key("initial"), "{}", v.name);
        } else {
            assert_eq!(
                sv.attrs.get("initial").map(String::as_str),
                v.initial.map(|i| i.as_str())
            );
        }
        assert_eq!(t.name, "Real");
        assert_eq!(t.attrs.get("unit").map(String::as_str), v.unit);
        match &v.start {
            Some(Start::Real(x)) => assert_eq!(
                t.attrs["start"].parse::<f64>().unwrap().to_bits(),
                x.to_bits()
            ),
            None => assert!(!t.attrs.contains_key("start"), "{}", v.name),
            other => panic!("{other:?}"),
        }
    }
    // ModelStructure: y (index 4) is the only output, with no direct feedthrough;
    // at initialization it depends on the exact parameters tau (1), y0 (2)
    // and fmu.input_range (5).
    let outs: Vec<&El> = unknowns(&els, "Outputs");
    assert_eq!(outs.len(), 1);
    assert_eq!(outs[0].attrs["index"], "4");
    assert_eq!(outs[0].attrs["dependencies"], "");
    assert!(!outs[0].attrs.contains_key("dependenciesKind"));
    let inits: Vec<&El> = unknowns(&els, "InitialUnknowns");
    assert_eq!(inits.len(), 1);
    assert_eq!(inits[0].attrs["index"], "4");
    assert_eq!(inits[0].attrs["dependencies"], "1 2 5");
}

/// A registry exercising every type, awkward numbers, display units,
/// enumerations and direct feedthrough.
fn rich_registry() -> Registry {
    let specs = vec![
        VarSpec::real_parameter("p.third", u("m"), 1.0 / 3.0, Variability::Fixed)
            .range(Some(1e-9), Some(0.7))
            .describe("a third of a metre, <&> \"quoted\"\nsecond line")
            .group("geometry")
            .provenance(Provenance::Derived, Some("L/3".into())),
        VarSpec::real_parameter("p.tiny", u("m3/(s.Pa)"), 2.2e-12, Variability::Tunable)
            .range(Some(0.0), Some(1.0))
            .group("leakage")
            .provenance(Provenance::Assumed, None),
        VarSpec::real_parameter(
            "p.angle",
            u("rad"),
            0.349_065_850_398_865_9,
            Variability::Fixed,
        )
        .range(Some(-0.35), Some(0.35))
        .group("geometry")
        .provenance(Provenance::Catalogue, Some("data sheet".into())),
        VarSpec::integer_parameter("p.n", 9, Variability::Fixed).range(Some(1.0), Some(15.5)),
        VarSpec::enum_parameter("mech", 0, 2).describe("setting mechanism"),
        VarSpec::string_parameter("label", "a & b"),
        VarSpec::real_input("pA", u("Pa"), 1e5).range(Some(0.0), Some(6e7)),
        VarSpec::real_input("n", u("rad/s"), 157.079_632_679_489_66),
        VarSpec::real_output("q", u("m3/s")).depends(&["n", "pA"]),
        VarSpec::real_output("beta", u("rad")),
        VarSpec::integer_output("contact"),
    ];
    let enums = vec![EnumType {
        name: "Mechanism".into(),
        description: "kinematics".into(),
        items: vec![
            ("chain_link".into(), "chain link".into()),
            ("pin_slider".into(), "pin in slider".into()),
        ],
    }];
    Registry::build(specs, enums).unwrap()
}

#[test]
fn start_values_and_bounds_round_trip_exactly() {
    let r = rich_registry();
    let d = Description::parse(r#"{"kind":"test_lag","model_identifier":"Rich"}"#).unwrap();
    let xml = model_description_xml(&d, &r, "{x}").unwrap();
    let els = parse(&xml);
    let svs = scalar_variables(&els);
    assert_eq!(svs.len(), r.variables.len());
    for (v, (sv, t)) in r.variables.iter().zip(&svs) {
        assert_eq!(sv.attrs["name"], v.name);
        match &v.start {
            Some(Start::Real(x)) => assert_eq!(
                t.attrs["start"].parse::<f64>().unwrap().to_bits(),
                x.to_bits()
            ),
            Some(Start::Integer(i)) => assert_eq!(t.attrs["start"], i.to_string()),
            Some(Start::Boolean(b)) => assert_eq!(t.attrs["start"], b.to_string()),
            Some(Start::String(s)) => assert_eq!(&t.attrs["start"], s),
            None => assert!(!t.attrs.contains_key("start")),
        }
        if t.name == "Real" {
            for (k, b) in [("min", v.min), ("max", v.max)] {
                match b {
                    Some(x) => assert_eq!(
                        t.attrs[k].parse::<f64>().unwrap().to_bits(),
                        x.to_bits(),
                        "{k} {}",
                        v.name
                    ),
                    None => assert!(!t.attrs.contains_key(k)),
                }
            }
        }
    }
    let by_name: HashMap<&str, &(El, El)> = svs
        .iter()
        .map(|p| (p.0.attrs["name"].as_str(), p))
        .collect();
    // description escaped and cleaned
    assert_eq!(
        by_name["p.third"].0.attrs["description"],
        "a third of a metre, <&> \"quoted\" second line"
    );
    assert_eq!(by_name["label"].1.attrs["start"], "a & b");
    // integer bound rounded inwards
    assert_eq!(by_name["p.n"].1.attrs["max"], "15");
    // enumeration
    assert_eq!(by_name["mech"].1.name, "Enumeration");
    assert_eq!(by_name["mech"].1.attrs["declaredType"], "Mechanism");
    let items: Vec<(&str, &str)> = els
        .iter()
        .filter(|e| e.name == "Item")
        .map(|e| (e.attrs["name"].as_str(), e.attrs["value"].as_str()))
        .collect();
    // the registry's own InputRangePolicy (fmu.input_range) follows
    assert_eq!(
        items,
        [
            ("chain_link", "1"),
            ("pin_slider", "2"),
            ("error", "1"),
            ("clamp", "2")
        ]
    );
    // display units used by variables are declared under their unit
    let mut declared: HashMap<String, Vec<String>> = HashMap::new();
    let mut current = String::new();
    for e in &els {
        if e.name == "Unit" {
            current = e.attrs["name"].clone();
            declared.insert(current.clone(), vec![]);
        } else if e.name == "DisplayUnit" {
            declared
                .get_mut(&current)
                .unwrap()
                .push(e.attrs["name"].clone());
        }
    }
    for (_, t) in &svs {
        if let Some(un) = t.attrs.get("unit") {
            assert!(declared.contains_key(un), "unit {un} not declared");
            if let Some(du) = t.attrs.get("displayUnit") {
                assert!(
                    declared[un].contains(du),
                    "display unit {du} not under {un}"
                );
            }
        }
    }
    let pa = els
        .iter()
        .position(|e| e.name == "Unit" && e.attrs["name"] == "Pa")
        .unwrap();
    assert_eq!(els[pa + 1].name, "BaseUnit");
    assert_eq!(els[pa + 1].attrs["kg"], "1");
    assert_eq!(els[pa + 1].attrs["m"], "-1");
    assert_eq!(els[pa + 1].attrs["s"], "-2");
    assert!(!els[pa + 1].attrs.contains_key("rad"));
    // ModelStructure: q depends on both inputs (indices 7, 8), sorted
    let index_of =
        |n: &str| (svs.iter().position(|p| p.0.attrs["name"] == n).unwrap() + 1).to_string();
    let outs: Vec<&El> = unknowns(&els, "Outputs");
    assert_eq!(outs.len(), 3);
    assert_eq!(outs[0].attrs["index"], index_of("q"));
    assert_eq!(
        outs[0].attrs["dependencies"],
        format!("{} {}", index_of("pA"), index_of("n"))
    );
    assert_eq!(outs[1].attrs["dependencies"], "");
    let inits: Vec<&El> = unknowns(&els, "InitialUnknowns");
    assert_eq!(inits.len(), 3);
    // exact parameters 1..6 and 12 (fmu.input_range) plus the inputs of q
    assert_eq!(inits[0].attrs["dependencies"], "1 2 3 4 5 6 7 8 12");
    assert_eq!(inits[1].attrs["dependencies"], "1 2 3 4 5 6 12");
}

#[test]
fn registry_mistakes_are_refused_with_the_variable_named() {
    let d = Description::parse(r#"{"kind":"test_lag","model_identifier":"Bad"}"#).unwrap();
    let check = |spec: VarSpec, want: &str| {
        let r = Registry::build(vec![VarSpec::real_input("u", u("1"), 0.0), spec], vec![]).unwrap();
        let e = model_description_xml(&d, &r, "{x}").unwrap_err();
        assert!(e.contains("'bad'") && e.contains(want), "{e}");
    };
    let mut s = VarSpec::real_output("bad", u("m"));
    s.start = Some(Start::Real(1.0));
    check(s, "calculated");
    let mut s = VarSpec::real_input("bad", u("m"), 0.0);
    s.initial = Some(Initial::Exact);
    check(s, "initial");
    check(
        VarSpec::real_parameter("bad", u("m"), 2.0, Variability::Fixed).range(Some(0.0), Some(1.0)),
        "range",
    );
    check(
        VarSpec::real_parameter("bad", u("m"), 0.5, Variability::Fixed).display("bar"),
        "display unit 'bar'",
    );
    check(
        VarSpec::real_parameter("bad", u("m"), f64::NAN, Variability::Fixed),
        "not finite",
    );
    let mut s = VarSpec::real_input("bad", u("m"), 0.0);
    s.variability = Variability::Fixed;
    check(s, "causality 'input' with variability 'fixed'");
    let mut s = VarSpec::integer_parameter("bad", 1, Variability::Fixed);
    s.variability = Variability::Continuous;
    s.causality = Causality::Local;
    check(s, "cannot be continuous");
    let mut s = VarSpec::real_input("bad", u("m"), 0.0);
    s.start = None;
    check(s, "start value");
    // index 0 is the registry's own InputRangePolicy; 7 is none
    check(VarSpec::enum_parameter("bad", 7, 1), "enumeration type");
}

const GOOD_SO: &[u8] = b"\x7fELF dummy shared library bytes";

fn build_lag(s: &Scratch, json: &str) -> (PathBuf, PathBuf, Result<PathBuf, String>) {
    let desc = s.file("machines/test_lag.json", json.as_bytes());
    let so = s.file("lib/libaxial_piston_fmu.so", GOOD_SO);
    let out = s.0.join("out");
    let r = build_fmu(&desc, &so, &out);
    (desc, out, r)
}

fn zip_entries(path: &Path) -> Vec<(String, Vec<u8>, Option<u32>, zip::DateTime)> {
    let f = fs::File::open(path).unwrap();
    let mut z = zip::ZipArchive::new(f).unwrap();
    let mut out = Vec::new();
    for i in 0..z.len() {
        let mut e = z.by_index(i).unwrap();
        let mut data = Vec::new();
        e.read_to_end(&mut data).unwrap();
        let t = e.last_modified().unwrap();
        out.push((e.name().unwrap().into_owned(), data, e.unix_mode(), t));
    }
    out
}

#[test]
fn fmu_has_the_fmi_layout_and_exact_copies() {
    let s = Scratch::new("layout");
    let (desc, out, r) = build_lag(&s, LAG);
    let fmu = r.unwrap();
    assert_eq!(fmu, out.join("TestLag.fmu"));
    let entries = zip_entries(&fmu);
    let names: Vec<&str> = entries.iter().map(|e| e.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "binaries/linux64/TestLag.so",
            "documentation/index.html",
            "modelDescription.xml",
            "resources/model.json"
        ]
    );
    let get = |n: &str| entries.iter().find(|e| e.0 == n).unwrap();
    assert_eq!(get("binaries/linux64/TestLag.so").1, GOOD_SO);
    assert_eq!(
        get("binaries/linux64/TestLag.so").2.map(|m| m & 0o777),
        Some(0o755)
    );
    assert_eq!(get("resources/model.json").1, fs::read(&desc).unwrap());
    assert_eq!(
        get("resources/model.json").2.map(|m| m & 0o777),
        Some(0o644)
    );
    for e in &entries {
        assert!(!e.0.contains('\\'));
        assert_eq!(
            (e.3.year(), e.3.month(), e.3.day()),
            (1980, 1, 1),
            "{}",
            e.0
        );
    }
    // the GUID in the XML is the one the library recomputes from model.json
    let xml = String::from_utf8(get("modelDescription.xml").1.clone()).unwrap();
    let root = &parse(&xml)[0];
    assert_eq!(root.attrs["guid"], guid_of(&get("resources/model.json").1));
    // no temporary files left behind
    let left: Vec<_> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, [std::ffi::OsString::from("TestLag.fmu")]);
}

#[test]
fn building_twice_gives_identical_bytes() {
    let s = Scratch::new("determinism");
    let (desc, out, r) = build_lag(&s, LAG);
    let first = fs::read(r.unwrap()).unwrap();
    let so = s.0.join("lib/libaxial_piston_fmu.so");
    let out2 = s.0.join("out2");
    let second = fs::read(build_fmu(&desc, &so, &out2).unwrap()).unwrap();
    assert_eq!(first, second);
    // and rebuilding in place as well
    let third = fs::read(build_fmu(&desc, &so, &out).unwrap()).unwrap();
    assert_eq!(first, third);
}

#[test]
fn extra_resources_are_packed_and_missing_ones_named() {
    let s = Scratch::new("resources");
    s.file("machines/resources/curves/valve.csv", b"x,y\n0,0\n");
    let json = LAG.replacen(
        "\"parameters\"",
        "\"resources\":[\"curves/valve.csv\"],\"parameters\"",
        1,
    );
    let (_, _, r) = build_lag(&s, &json);
    let entries = zip_entries(&r.unwrap());
    let e = entries
        .iter()
        .find(|e| e.0 == "resources/curves/valve.csv")
        .unwrap();
    assert_eq!(e.1, b"x,y\n0,0\n");

    // Another machine listing `resource`: why it does not build.
    let other_with = |resource: &str| {
        let json = LAG.replacen(
            "\"parameters\"",
            &format!("\"resources\":[\"{resource}\"],\"parameters\""),
            1,
        );
        let desc = s.file(
            "machines/other.json",
            json.replace("TestLag", "Other").as_bytes(),
        );
        build_fmu(
            &desc,
            &s.0.join("lib/libaxial_piston_fmu.so"),
            &s.0.join("out"),
        )
        .unwrap_err()
    };
    let e = other_with("curves/missing.csv");
    assert!(
        e.contains("other.json") && e.contains("missing.csv") && e.contains("resources"),
        "{e}"
    );
    assert!(!s.0.join("out/Other.fmu").exists());

    let e = other_with("../secret");
    assert!(
        e.contains("field 'resources'") && e.contains("../secret"),
        "{e}"
    );
}

#[test]
fn bad_descriptions_name_file_and_field_and_leave_old_fmu_untouched() {
    let s = Scratch::new("bad");
    let (desc, out, r) = build_lag(&s, LAG);
    let fmu = r.unwrap();
    let before = fs::read(&fmu).unwrap();
    let so = s.0.join("lib/libaxial_piston_fmu.so");
    let cases: Vec<(String, Vec<&str>)> = vec![
        (
            r#"{"kind":"test_lag","model_identifier":"TestLag","parameters":{"#.into(),
            vec!["line 1"],
        ),
        (
            LAG.replace("\"test_lag\"", "\"gear_pump\""),
            vec!["field 'kind'", "gear_pump"],
        ),
        (
            LAG.replace(r#","y0":{"value":0.0,"provenance":"assumed"}"#, ""),
            vec!["field 'parameters.y0'", "missing"],
        ),
        (
            LAG.replace("\"value\":0.1", "\"value\":1e9"),
            vec!["field 'parameters.tau'", "out of range"],
        ),
        (
            LAG.replace("\"unit\":\"s\"", "\"unit\":\"bar\""),
            vec!["field 'parameters.tau'", "bar"],
        ),
        (LAG.replace("\"title\"", "\"titel\""), vec!["titel"]),
        (
            LAG.replace("TestLag", "Test Lag"),
            vec!["field 'model_identifier'"],
        ),
        (
            LAG.replace("\"y0\"", "\"y1\""),
            vec!["field 'parameters.y1'", "field 'parameters.y0'"],
        ),
        // a misspelt parameter: the close name is suggested
        (
            LAG.replace("\"tau\"", "\"tua\""),
            vec!["field 'parameters.tua'", "did you mean tau?"],
        ),
        // an entry without its value: the parameter is named
        (
            LAG.replace("\"value\":0.1,", ""),
            vec!["field 'parameters.tau'", "missing field `value`"],
        ),
    ];
    for (json, wants) in cases {
        fs::write(&desc, &json).unwrap();
        let e = build_fmu(&desc, &so, &out).unwrap_err();
        for line in e.lines() {
            assert!(
                line.starts_with(&desc.display().to_string()),
                "line without file name: {line}"
            );
        }
        for w in wants {
            assert!(e.contains(w), "error for {json}\nshould contain {w:?}: {e}");
        }
        assert_eq!(
            fs::read(&fmu).unwrap(),
            before,
            "FMU changed by failed build of {json}"
        );
        let left: Vec<_> = fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(
            left,
            [std::ffi::OsString::from("TestLag.fmu")],
            "after {json}"
        );
    }
    // a good description under a new identifier builds beside it, a bad one does not
    fs::write(
        &desc,
        LAG.replace("TestLag", "Fresh")
            .replace("\"value\":0.1", "\"value\":-1"),
    )
    .unwrap();
    assert!(build_fmu(&desc, &so, &out).is_err());
    assert!(!out.join("Fresh.fmu").exists());
    // a missing library is named
    fs::write(&desc, LAG).unwrap();
    let e = build_fmu(&desc, &s.0.join("nope.so"), &out).unwrap_err();
    assert!(e.contains("nope.so"), "{e}");
    assert_eq!(fs::read(&fmu).unwrap(), before);
    // a missing description is named
    let e = build_fmu(&s.0.join("machines/absent.json"), &so, &out).unwrap_err();
    assert!(e.contains("absent.json"), "{e}");
}

#[test]
fn documentation_lists_parameters_with_provenance() {
    let s = Scratch::new("docs");
    let desc = s.file("m.json", LAG.as_bytes());
    let p = prepare(&desc).unwrap();
    let h = &p.html;
    assert!(h.starts_with("<!DOCTYPE html>"));
    assert!(h.contains("No manufacturer CAD data was available"));
    assert!(h.contains("<code>tau</code>") && h.contains("<code>y0</code>"));
    assert!(h.contains("class=\"prov-assumed\">assumed"));
    assert!(h.contains("2 parameters; 2 of them are assumed"));
    assert!(h.contains("<h3>lag</h3>"));
    assert!(
        h.contains("tau dy/dt = u - y"),
        "model html included verbatim"
    );
    assert!(h.contains("0.1 s"), "SI start shown");
    // self-contained: no external references
    assert!(!h.contains("http://") && !h.contains("https://") && !h.contains("src="));

    let r = rich_registry();
    let d = Description::parse(
        r#"{"kind":"x","model_identifier":"Rich","modules":{"setting":"chain_link"}}"#,
    )
    .unwrap();
    let h = crate::documentation_html(&d, &r, "<svg></svg>", None);
    assert!(h.contains("&lt;&amp;&gt;"), "descriptions escaped");
    assert!(
        h.contains("<td class=\"num\">20</td><td>deg</td>"),
        "angle shown in degrees: {h}"
    );
    assert!(
        h.contains("<td class=\"num\">pin_slider</td>"),
        "enumeration shown by item name"
    );
    assert!(h.contains("n, pA"), "direct feedthrough listed");
    assert!(h.contains("<code>chain_link</code>"));
    assert!(h.contains("<svg></svg>"));
}

/// An output's `initial_depends_on` inputs (those its initial state is
/// computed from) appear in its `InitialUnknowns` dependencies, not in its
/// `Outputs` ones.
#[test]
fn initial_dependencies_are_written_to_initial_unknowns_only() {
    let d = Description::parse(r#"{"kind":"test_lag","model_identifier":"Init"}"#).unwrap();
    let r = Registry::build(
        vec![
            VarSpec::real_parameter("k", u("1"), 2.0, Variability::Fixed),
            VarSpec::real_input("u", u("1"), 0.0),
            VarSpec::real_input("w", u("1"), 0.0),
            VarSpec::real_output("x", u("1")).initial_depends(&["w"]),
            VarSpec::real_output("y", u("1"))
                .depends(&["u"])
                .initial_depends(&["u", "w"]),
        ],
        vec![],
    )
    .unwrap();
    assert_eq!(r.by_name("y").unwrap().initial_depends_on, vec!["w"]);
    let xml = model_description_xml(&d, &r, "{x}").unwrap();
    let els = parse(&xml);
    let outs: Vec<&El> = unknowns(&els, "Outputs");
    assert_eq!(outs[0].attrs["dependencies"], "");
    assert_eq!(outs[1].attrs["dependencies"], "2");
    let inits: Vec<&El> = unknowns(&els, "InitialUnknowns");
    assert_eq!(inits[0].attrs["index"], "4");
    // 6: fmu.input_range, every FMU's exact parameter
    assert_eq!(inits[0].attrs["dependencies"], "1 3 6");
    assert_eq!(inits[1].attrs["dependencies"], "1 2 3 6");
    // an initial dependency on a non-input is refused
    let bad = Registry::build(
        vec![
            VarSpec::real_parameter("k", u("1"), 2.0, Variability::Fixed),
            VarSpec::real_output("x", u("1")).initial_depends(&["k"]),
        ],
        vec![],
    );
    assert!(bad.is_err());
}

/// A large library is deflated once and copied compressed into each FMU:
/// the FMU must be byte for byte the zip written entry by entry with the
/// documented options (deflate level 6, 1980-01-01, Unix modes), on the
/// first call (deflated now) and the second (copied).
#[test]
fn reused_deflate_gives_the_same_bytes() {
    use std::io::Write;
    use zip::write::SimpleFileOptions;
    let s = Scratch::new("reuse-deflate");
    let desc = s.file("machines/test_lag.json", LAG.as_bytes());
    let p = prepare(&desc).unwrap();
    // 1 MB, half noise and half text, so deflate has work of both kinds
    let mut x: u64 = 12345;
    let lib: Vec<u8> = (0..1usize << 20)
        .map(|i| {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            if i % 2 == 0 {
                (x >> 56) as u8
            } else {
                b"fmi2DoStep "[i % 11]
            }
        })
        .collect();
    let mut entries = vec![
        (
            "binaries/linux64/TestLag.so".to_string(),
            lib.clone(),
            0o755,
        ),
        (
            "documentation/index.html".into(),
            p.html.clone().into_bytes(),
            0o644,
        ),
        (
            "modelDescription.xml".into(),
            p.xml.clone().into_bytes(),
            0o644,
        ),
        ("resources/model.json".into(), p.bytes.clone(), 0o644),
    ];
    entries.sort();
    let mut zw = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for (name, data, mode) in &entries {
        let o = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .compression_level(Some(6))
            .last_modified_time(zip::DateTime::DEFAULT)
            .unix_permissions(*mode)
            .system(zip::System::Unix)
            .large_file(false);
        zw.start_file(name.as_str(), o).unwrap();
        zw.write_all(data).unwrap();
    }
    let expected = zw.finish().unwrap().into_inner();
    let first = crate::pack::fmu_bytes(&p, &lib).unwrap();
    let second = crate::pack::fmu_bytes(&p, &lib).unwrap();
    assert!(
        first == expected,
        "first packing differs from the plain zip"
    );
    assert!(
        second == expected,
        "reused deflate differs from the plain zip"
    );
}
