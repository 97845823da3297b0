//! The `ModelStructure/InitialUnknowns` dependencies, checked by
//! observation for every FMU kind.

use std::path::PathBuf;

use crate::description::Description;
use crate::models;
use crate::registry::{Causality, Registry, Store, VarType, Variability, Variable};
use crate::slave::{NullLogger, SimModel};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn resources() -> PathBuf {
    repo().join("machines/resources")
}

fn load(file: &str) -> Description {
    let p = repo().join("machines").join(file);
    Description::parse(&std::fs::read_to_string(&p).unwrap())
        .unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// Relative perturbation of a known with a non-zero value.
const REL: f64 = 1e-3;
/// Relative change of an initial unknown that counts as a change: far above
/// the roundoff of the initialization (bisections to the last bit, sums of a
/// few terms), far below the effect of a `REL` perturbation on a dependent.
const CHANGE: f64 = 1e-8;

/// Each component description in the library (one of each kind) and the
/// test lag.
fn descriptions() -> Vec<(String, Description)> {
    let mut v = crate::components::tests::component_files();
    let kinds: Vec<&str> = v.iter().map(|(_, d)| d.kind.as_str()).collect();
    for k in crate::components::KINDS {
        assert!(kinds.contains(k), "no description of component kind {k}");
    }
    v.push((
        "test_lag".into(),
        Description::parse(
            r#"{"kind":"test_lag","model_identifier":"TestLag","parameters":{"tau":{"value":0.1,"unit":"s","provenance":"assumed"},"y0":{"value":0.5,"provenance":"assumed"}}}"#,
        )
        .unwrap(),
    ));
    v
}

/// Machines of different module choices: two setting chambers with ball
/// joints and a bent axis (C24); a pin-slider motor (V14); a p2 chain with
/// an inclined spring (P2); direct pistons with port-B pressure (VP1).
fn machine_descriptions() -> Vec<(String, Description)> {
    [
        "c24_195.json",
        "v14_110.json",
        "p2_060.json",
        "vp1_045.json",
    ]
    .iter()
    .map(|m| (m.to_string(), load(m)))
    .collect()
}

/// The start points each description is checked at: its own start values,
/// then start values an importer sets before Initialization Mode where the
/// description's own hide a dependency behind a closed edge, an end stop or
/// a clamp (a relief valve that is shut, a spool at its stop, a machine at
/// rest without pressure). Names the FMU does not have are left out. With
/// `false`, only the inputs are perturbed at that point: a machine's own
/// start values with its pulsation table, where a perturbed parameter of
/// the pumping group or the fluid regenerates the table (seconds each); its
/// other points run without a table and perturb every known.
fn start_points(file: &str) -> Vec<(bool, Vec<(&'static str, f64)>)> {
    let extra: Vec<Vec<(&'static str, f64)>> = match file {
        // partly open: p_crack 350 bar, full opening 20 bar above
        "relief_valve.json" => vec![vec![("p_1", 361e5), ("p_2", 2e5)]],
        // modulating: threshold 15 bar, range 25 bar; piston at mid stroke
        "hp.json" => vec![vec![
            ("p_pilot", 29e5),
            ("p_tank", 1.5e5),
            ("p_supply", 200e5),
            ("p_A", 60e5),
            ("x_piston", 0.026),
        ]],
        // spool at its control position, P->A open (p_ref 200 bar)
        "mmc.json" => vec![vec![
            ("p_sys", 203e5),
            ("p_ref", 200e5),
            ("p_tank", 1.5e5),
            ("p_A", 80e5),
        ]],
        "d1fb.json" => vec![vec![
            ("command", 0.4),
            ("p_P", 200e5),
            ("p_T", 2e5),
            ("p_A", 80e5),
            ("p_B", 60e5),
        ]],
        "angle_controller.json" => vec![vec![("angle_set", 0.2), ("angle", 0.1)]],
        "orifice.json" | "volume.json" | "accumulator.json" => vec![],
        f if f.ends_with(".json") && load(f).kind == "machine" => {
            let running = vec![
                ("shaft_speed", 150.0),
                ("p_A", 2e5),
                ("p_B", 200e5),
                ("p_case", 1.5e5),
                ("chamber_A.p_measured", 50e5),
                ("chamber_B.p_measured", 30e5),
            ];
            let mut running = running;
            // no pulsation table: a parameter of the pumping group or the
            // fluid would regenerate it (seconds per perturbation)
            running.push(("module.pulsation", 1.0));
            let mut valve = running.clone();
            valve.extend([
                ("module.control_mode", 2.0),
                ("valve.p_supply", 200e5),
                ("valve.p_tank", 1.5e5),
                ("valve.area_PA", 2e-6),
                ("valve.area_AT", 1e-6),
                ("valve.area_PB", 1e-6),
                ("valve.area_BT", 2e-6),
            ]);
            vec![running, valve]
        }
        _ => vec![],
    };
    let is_machine = file.ends_with(".json") && load(file).kind == "machine";
    let mut v = vec![(!is_machine, vec![])];
    v.extend(extra.into_iter().map(|p| (true, p)));
    v
}

/// A fresh instance with the start values `point` set (as an importer sets
/// them after `fmi2Instantiate`), in Initialization Mode
/// (`fmi2SetupExperiment`, `fmi2EnterInitializationMode`).
fn fresh(desc: &Description, point: &[(&str, f64)]) -> Box<dyn SimModel> {
    let mut m = models::instantiate(desc, Some(&resources())).unwrap();
    let reg = m.registry().clone();
    for (name, x) in point {
        if let Some(v) = reg.by_name(name) {
            set(m.as_mut(), v, *x);
        }
    }
    m.setup_experiment(None, 0.0);
    m.update_initial(&mut NullLogger).unwrap();
    m
}

/// The value of a variable as a number (Real, Integer, Enumeration,
/// Boolean), `None` for a String.
fn value(m: &dyn SimModel, v: &Variable) -> Option<f64> {
    let vals = m.values();
    match v.var_type.store() {
        Store::Real => Some(vals.reals[v.slot]),
        Store::Integer => Some(vals.integers[v.slot] as f64),
        Store::Boolean => Some(vals.booleans[v.slot] as u8 as f64),
        Store::String => None,
    }
}

/// The candidate perturbed values of a known, in order of preference: up
/// and down by `REL` of its value (or by `REL` of its declared range, or
/// `REL`, at zero), the neighbouring integers, the other items of an
/// enumeration, the other boolean. Values outside the declared range are
/// left out: an importer may not set them.
fn candidates(reg: &Registry, v: &Variable, x: f64) -> Vec<f64> {
    let (lo, hi) = (
        v.min.unwrap_or(f64::NEG_INFINITY),
        v.max.unwrap_or(f64::INFINITY),
    );
    let c: Vec<f64> = match v.var_type {
        VarType::Real => {
            let d = if x != 0.0 {
                REL * x.abs()
            } else if (hi - lo).is_finite() {
                REL * (hi - lo)
            } else {
                REL
            };
            vec![x + d, x - d]
        }
        VarType::Integer => vec![x + 1.0, x - 1.0],
        VarType::Enumeration(e) => (1..=reg.enum_types[e].items.len())
            .map(|k| k as f64)
            .filter(|&k| k != x)
            .collect(),
        VarType::Boolean => vec![1.0 - x],
        VarType::String => vec![],
    };
    c.into_iter().filter(|&y| y >= lo && y <= hi).collect()
}

fn set(m: &mut dyn SimModel, v: &Variable, y: f64) {
    let vals = m.values_mut();
    match v.var_type.store() {
        Store::Real => vals.reals[v.slot] = y,
        Store::Integer => vals.integers[v.slot] = y as i32,
        Store::Boolean => vals.booleans[v.slot] = y != 0.0,
        Store::String => {}
    }
}

fn changed(a: f64, b: f64) -> bool {
    if a.is_nan() || b.is_nan() {
        return a.is_nan() != b.is_nan();
    }
    (a - b).abs() > CHANGE * a.abs().max(b.abs())
}

/// The knowns an importer may set in Initialization Mode (FMI 2.0: inputs
/// and the non-constant variables with `initial="exact"`, here the
/// parameters of every variability), Strings left out (file names: no small
/// change of them exists).
fn knowns(reg: &Registry) -> Vec<usize> {
    (0..reg.variables.len())
        .filter(|&i| {
            let v = &reg.variables[i];
            let exact = v.effective_initial() == Some(crate::registry::Initial::Exact);
            (v.causality == Causality::Input || (exact && v.variability != Variability::Constant))
                && v.var_type != VarType::String
        })
        .collect()
}

/// Every initial unknown declares every known it is seen to depend on.
///
/// For each FMU kind ([`descriptions`], [`machine_descriptions`]) at each of
/// its start points ([`start_points`]) and each known an importer may set
/// in Initialization Mode (each input and each parameter, fixed or tunable,
/// of any type but String), a fresh instance in Initialization Mode (a copy
/// of one just instantiated, set up and entered into Initialization Mode) gets
/// that one known perturbed (relative `REL`, or `REL` of its range at zero;
/// the next integer or another enumeration item; booleans flipped; the
/// other direction when the first is refused) and recomputes its initial
/// values as a getter in Initialization Mode makes it. Every initial
/// unknown whose value changes by more than `CHANGE` (relative) against an
/// unperturbed fresh instance must list that known in
/// [`Registry::initial_unknowns`], the list the XML writer writes as
/// `InitialUnknowns`.
///
/// Independent of the declarations: the dependencies are observed from the
/// values the instance computes, not read from the code that declares them
/// (`depends_on`, `initial_depends_on`, the exact parameters), so a
/// dependency a declaration forgets shows here. It can miss a dependency
/// the start values hide (a clamp or an end stop saturated at the start
/// point), never report one that does not exist.
#[test]
fn initial_unknowns_declare_every_known_they_depend_on() {
    check(descriptions());
}

/// [`initial_unknowns_declare_every_known_they_depend_on`] for machines.
#[test]
fn machine_initial_unknowns_declare_every_known_they_depend_on() {
    check(machine_descriptions());
}

fn check(descriptions: Vec<(String, Description)>) {
    let mut missing = Vec::new();
    let cases = descriptions.into_iter().flat_map(|(f, d)| {
        start_points(&f)
            .into_iter()
            .enumerate()
            .map(move |(i, p)| (f.clone(), i, d.clone(), p))
    });
    // initial unknowns seen to change, per description over its points
    let mut seen: std::collections::BTreeMap<String, usize> = Default::default();
    for (name, i_point, desc, (parameters_too, point)) in cases {
        let file = format!("{name}, start point {i_point}");
        let base = fresh(&desc, &point);
        let reg = base.registry().clone();
        let unknowns = reg.initial_unknowns();
        assert!(!unknowns.is_empty(), "{file}: no initial unknowns");
        let base_vals: Vec<Option<f64>> = unknowns
            .iter()
            .map(|(i, _)| value(base.as_ref(), &reg.variables[*i]))
            .collect();
        let n_changes = seen.entry(name).or_default();
        let mut refused = Vec::new();
        for k in knowns(&reg) {
            let kv = &reg.variables[k];
            if !parameters_too && kv.causality != Causality::Input {
                continue;
            }
            let x = value(base.as_ref(), kv).unwrap();
            let mut done = None;
            for y in candidates(&reg, kv, x) {
                // a copy of the fresh instance, as if instantiated again
                let mut m = base.snapshot();
                set(m.as_mut(), kv, y);
                if m.update_initial(&mut NullLogger).is_ok() {
                    done = Some((m, y));
                    break;
                }
            }
            let Some((m, y)) = done else {
                refused.push(kv.name.clone());
                continue;
            };
            for ((u, deps), b) in unknowns.iter().zip(&base_vals) {
                let uv = &reg.variables[*u];
                let (Some(b), Some(a)) = (*b, value(m.as_ref(), uv)) else {
                    continue;
                };
                if changed(b, a) {
                    *n_changes += 1;
                    if !deps.contains(&k) {
                        missing.push(format!(
                            "{file}: initial unknown '{}' changes ({b:e} -> {a:e}) with '{}' ({} {x:e} -> {y:e}) but does not declare it",
                            uv.name,
                            kv.name,
                            kv.causality.as_str()
                        ));
                    }
                }
            }
        }
        if !refused.is_empty() {
            eprintln!("{file}: no settable perturbation for {refused:?}");
        }
        // a known no perturbation could be set for is named, so the test
        // cannot pass by refusing everything
        assert!(
            refused.len() * 4 <= knowns(&reg).len(),
            "{file}: perturbations refused for {refused:?}"
        );
    }
    for (name, n) in &seen {
        assert!(*n > 0, "{name}: no initial unknown changed at all");
    }
    assert!(
        missing.is_empty(),
        "{} missing InitialUnknowns dependencies:\n{}",
        missing.len(),
        missing.join("\n")
    );
}
