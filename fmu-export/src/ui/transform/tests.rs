//! The transform plan, built in memory: no files are read or written.

use super::plan::*;

use axial_piston_fmu::description::{Description, DescriptionError};
use axial_piston_fmu::models::registry_for;
use axial_piston_fmu::registry::{Provenance, Registry, Start};
use axial_piston_fmu::units;

// The library files, compiled in: the plan is built without reading files.
// Parameter names are taken from the registries, never written here.
const PV360: &str = include_str!("../../../../machines/pvplus_360.json");
const C24: &str = include_str!("../../../../machines/c24_195.json");
const SLOT: &str = "setting_piston_A";

/// A library machine without its pulsation table (a resource file).
fn desc(text: &str) -> Description {
    let mut d = Description::parse(text).unwrap();
    d.modules.insert("pulsation".into(), "off".into());
    d
}

/// A description and its registry (no resource folder: tables not read).
fn machine(text: &str) -> (Description, Registry) {
    let d = desc(text);
    let r = registry_for(&d, None).unwrap();
    (d, r)
}

fn named(id: &str) -> Naming {
    Naming {
        id: id.into(),
        ..Naming::default()
    }
}

/// PVplus 360 switched to the C24's setting mechanism (ball joint), with
/// `library` to copy from.
fn to_ball_joint(library: &[&Description]) -> (Description, Registry, Plan) {
    let (src, reg) = machine(PV360);
    let c24 = desc(C24);
    let ch = change(&reg, SLOT, &c24.modules[SLOT]).unwrap();
    assert_ne!(
        ch.from, ch.to,
        "the C24 uses another mechanism than the PVplus"
    );
    let p = plan(&src, &reg, None, library, &[ch], &named("PV360_ball")).unwrap();
    (src, reg, p)
}

#[test]
fn switching_the_mechanism_drops_its_parameters_and_lists_the_new_ones_with_units() {
    let c24 = desc(C24);
    let (src, _, p) = to_ball_joint(&[]);
    assert_eq!(p.switched.len(), 1);
    assert_eq!(p.desc.modules[SLOT], c24.modules[SLOT]);
    assert!(p.copied.is_empty(), "no library to copy from");

    // Filled in with the C24's values the new description builds; that
    // registry says which parameters the new mechanism has.
    let mut done = p.desc.clone();
    for m in &p.missing {
        done.parameters
            .insert(m.name.clone(), c24.parameters[&m.name].clone());
    }
    let new_reg = registry_for(&done, None).expect("builds once filled in");

    // Dropped: exactly the source's parameters the new modules do not have.
    let gone: Vec<&String> = src
        .parameters
        .keys()
        .filter(|k| new_reg.by_name(k).is_none())
        .collect();
    assert!(!gone.is_empty());
    assert_eq!(p.dropped.iter().collect::<Vec<_>>(), gone);
    for d in &p.dropped {
        assert!(!p.desc.parameters.contains_key(d), "{d} still written");
    }
    // Kept: the rest, unchanged.
    assert_eq!(p.kept.len() + p.dropped.len(), src.parameters.len());
    for k in &p.kept {
        assert_eq!(p.desc.parameters[k], src.parameters[k], "{k}");
    }

    // Missing: the new parameters the model cannot do without (leaving one
    // out of the completed file breaks it), each with its unit and meaning.
    let required: Vec<&String> = new_reg
        .variables
        .iter()
        .map(|v| &v.name)
        .filter(|n| !src.parameters.contains_key(*n) && done.parameters.contains_key(*n))
        .filter(|n| {
            let mut less = done.clone();
            less.parameters.remove(*n);
            registry_for(&less, None).is_err()
        })
        .collect();
    assert!(!required.is_empty());
    assert_eq!(
        p.missing.iter().map(|m| &m.name).collect::<Vec<_>>(),
        required
    );
    for m in &p.missing {
        let v = new_reg.by_name(&m.name).unwrap();
        let si = v.unit.expect("a unit");
        let unit = m.unit.as_deref().expect("written with a unit");
        // In the unit people read it in (the registry's display unit).
        assert_eq!(Some(unit), v.display_unit.or(Some(si)), "{}", m.name);
        assert!(units::to_si(1.0, unit, si).is_ok(), "{}: {unit}", m.name);
        assert_eq!(m.description, v.description, "{}", m.name);
        let e = &p.desc.parameters[&m.name];
        assert!(e.value.is_null());
        assert_eq!(e.unit.as_deref(), Some(unit));
        assert_eq!(e.provenance, Provenance::Assumed);
        assert_eq!(
            e.note.as_deref(),
            Some(&*format!("FILL IN: {}", m.description))
        );
    }
    // The parameters left to fill in are not reported again.
    assert!(p.remaining.is_empty(), "{:?}", p.remaining);
    assert!(p
        .desc
        .description
        .contains("Fill in the parameters with value null"));
}

#[test]
fn needed_parameters_come_from_a_machine_with_the_new_module() {
    let mut c24 = desc(C24);
    // Copied values become assumed whatever the donor's provenance.
    for e in c24.parameters.values_mut() {
        e.provenance = Provenance::Thesis;
    }
    // A decoy with other values that does not use the new mechanism.
    let mut decoy = c24.clone();
    decoy.model_identifier = "Decoy".into();
    decoy
        .modules
        .insert(SLOT.into(), desc(PV360).modules[SLOT].clone());
    for e in decoy.parameters.values_mut() {
        e.value = serde_json::Value::from(e.value.as_f64().unwrap_or(0.0) + 1.0);
    }
    let (src, _, p) = to_ball_joint(&[&decoy, &c24]);
    assert!(p.missing.is_empty());
    assert!(!p.copied.is_empty());
    for c in &p.copied {
        assert_eq!(c.from, "C24_195", "{}", c.name);
        assert!(!src.parameters.contains_key(&c.name));
        let e = &p.desc.parameters[&c.name];
        assert_eq!(e, &c.entry);
        assert_eq!(e.value, c24.parameters[&c.name].value);
        assert_eq!(e.unit, c24.parameters[&c.name].unit);
        assert_eq!(e.provenance, Provenance::Assumed);
        assert_eq!(
            e.note.as_deref(),
            Some("copied from C24_195 as a starting point")
        );
    }
    // The result builds, and is written in the order of its parameter sheet.
    let reg = registry_for(&p.desc, None).expect("builds");
    assert!(p.remaining.is_empty(), "{:?}", p.remaining);
    let sheet: Vec<String> = reg.variables.iter().map(|v| v.name.clone()).collect();
    assert_eq!(p.param_order, sheet);
    assert_eq!(p.desc.model_identifier, "PV360_ball");
    assert!(p
        .desc
        .description
        .starts_with("Transformed from PVplus_360"));
    assert!(p
        .desc
        .description
        .ends_with("Replace the assumed values with the machine's data."));

    // Of two machines with the module, the one closer in displacement.
    let disp_key = src
        .parameters
        .keys()
        .find(|k| k.contains("displacement"))
        .unwrap();
    let mut near = c24.clone();
    near.model_identifier = "Near".into();
    near.parameters
        .insert(disp_key.clone(), src.parameters[disp_key].clone());
    let (_, _, p) = to_ball_joint(&[&c24, &near]);
    assert!(p.copied.iter().all(|c| c.from == "Near"));
}

#[test]
fn a_copied_value_out_of_range_is_reported_with_the_sheet_order_kept() {
    let (src, reg) = machine(PV360);
    let (_, _, good) = to_ball_joint(&[&desc(C24)]);
    let built = registry_for(&good.desc, None).unwrap();
    // A needed parameter with an upper bound, given far above it.
    let (name, max) = good
        .copied
        .iter()
        .find_map(|c| built.by_name(&c.name)?.max.map(|m| (c.name.clone(), m)))
        .unwrap();
    let mut donor = desc(C24);
    let e = donor.parameters.get_mut(&name).unwrap();
    e.unit = built.by_name(&name).unwrap().unit.map(str::to_string);
    e.value = serde_json::Value::from(max * 10.0 + 1.0);
    let ch = change(&reg, SLOT, &donor.modules[SLOT]).unwrap();
    let p = plan(&src, &reg, None, &[&donor], &[ch], &named("X")).unwrap();
    assert_eq!(p.remaining.len(), 1, "{:?}", p.remaining);
    assert!(
        p.remaining[0].contains(&name) && p.remaining[0].contains("out of range"),
        "{}",
        p.remaining[0]
    );
    // Not built: every parameter written, each section together.
    for k in p.desc.parameters.keys() {
        assert!(p.param_order.contains(k), "{k}");
    }
    let prefix = |n: &String| n.split('.').next().unwrap().to_string();
    let mut seen: Vec<String> = Vec::new();
    for n in &p.param_order {
        if seen.last() != Some(&prefix(n)) {
            assert!(!seen.contains(&prefix(n)), "section {} split", prefix(n));
            seen.push(prefix(n));
        }
    }
}

#[test]
fn a_choice_already_made_changes_nothing() {
    let (src, reg) = machine(PV360);
    let ch = change(&reg, SLOT, &src.modules[SLOT]).unwrap();
    assert!(ch.is_noop());
    let naming = Naming {
        id: "Same".into(),
        title: Some("My title".into()),
        series: Some("S".into()),
        size: Some("1".into()),
    };
    let p = plan(&src, &reg, None, &[], &[ch], &naming).unwrap();
    assert!(p.switched.is_empty() && p.dropped.is_empty());
    assert!(p.copied.is_empty() && p.missing.is_empty() && p.remaining.is_empty());
    assert_eq!(p.desc.parameters, src.parameters);
    assert_eq!(p.desc.modules, src.modules);
    assert_eq!(p.kept.len(), src.parameters.len());
    assert!(p.desc.description.contains("(no module changed)"));
    assert_eq!(p.desc.title, "My title");
    assert_eq!(p.desc.series.as_deref(), Some("S"));
    assert_eq!(p.desc.size.as_deref(), Some("1"));

    // Without a title: the source's with the switches.
    let ch = change(&reg, SLOT, &src.modules[SLOT]).unwrap();
    let p = plan(&src, &reg, None, &[], &[ch], &named("Same")).unwrap();
    assert_eq!(
        p.desc.title,
        format!("{}, {SLOT}={}", src.title, src.modules[SLOT])
    );
    assert_eq!((p.desc.series, p.desc.size), (None, None));
}

#[test]
fn unknown_slots_and_choices_name_the_allowed_ones() {
    let (src, reg) = machine(PV360);
    let e = change(&reg, &format!("{SLOT}x"), "none").unwrap_err();
    assert!(
        e.contains(&format!("unknown module slot '{SLOT}x'"))
            && e.contains(&format!("did you mean {SLOT}")),
        "{e}"
    );
    let e = change(&reg, SLOT, "nonesuch").unwrap_err();
    assert!(
        e.contains("'nonesuch'") && e.contains(&src.modules[SLOT]),
        "{e}"
    );
    // The source's choice is read from its registry.
    let Some(Start::Integer(_)) = reg
        .by_name(&format!("module.{SLOT}"))
        .and_then(|v| v.start.clone())
    else {
        panic!("module.{SLOT} is an enumeration parameter");
    };
}

#[test]
fn the_model_states_its_problems_typed() {
    // What the plan acts on: a missing parameter with its description and
    // unit, and a parameter no module uses, as variants (no message parsing).
    let (src, reg) = machine(PV360);
    let without = |k: &str| {
        let mut d = src.clone();
        d.parameters.remove(k);
        d
    };
    // A parameter the model cannot do without.
    let name = src
        .parameters
        .keys()
        .find(|k| registry_for(&without(k), None).is_err())
        .unwrap()
        .clone();
    let mut d = without(&name);
    d.parameters
        .insert("nosuch.x".into(), src.parameters[&name].clone());
    let problems = registry_for(&d, None).unwrap_err().problems();
    let v = reg.by_name(&name).unwrap();
    assert!(
        problems.contains(&DescriptionError::MissingParameter {
            name: name.clone(),
            description: v.description.clone(),
            unit: v.unit.unwrap_or("1").to_string(),
        }),
        "{problems:?}"
    );
    assert!(
        problems.iter().any(
            |p| matches!(p, DescriptionError::UnknownParameter { name, .. } if name == "nosuch.x")
        ),
        "{problems:?}"
    );
}
