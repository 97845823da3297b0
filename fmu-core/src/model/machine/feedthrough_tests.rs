//! Direct feed-through as the FMU declares it (ModelStructure/Outputs):
//! after a few steps, each input is perturbed alone and the outputs brought
//! up to date without a step; every output that changes must list that
//! input. Independent of the declarations: it observes values only.

use super::tests::model_with;
use crate::fmu::machine::MachineModel;
use crate::registry::{Causality, Store};
use crate::slave::{SimModel, VecLogger};

/// The outputs of `m` that changed when input `input` moved, and did not
/// declare it.
fn undeclared(m: &MachineModel, input: &str) -> Vec<String> {
    let mut a = m.clone();
    let reg = m.registry().clone();
    let v = reg.by_name(input).unwrap();
    let x = a.values().reals[v.slot];
    let dx = if x == 0.0 { 1e-6 } else { 1e-3 * x.abs() };
    let hi = v.max.unwrap_or(f64::INFINITY);
    a.values_mut().reals[v.slot] = if x + dx <= hi { x + dx } else { x - dx };
    a.update_outputs(&mut VecLogger::default()).unwrap();
    let mut out = Vec::new();
    for o in reg
        .variables
        .iter()
        .filter(|o| o.causality == Causality::Output)
    {
        let (before, after) = match o.var_type.store() {
            Store::Real => (m.values().reals[o.slot], a.values().reals[o.slot]),
            Store::Integer => (
                m.values().integers[o.slot] as f64,
                a.values().integers[o.slot] as f64,
            ),
            _ => continue,
        };
        let changed = (after - before).abs() > 1e-9 * before.abs().max(1e-12);
        if changed && !o.depends_on.iter().any(|d| d == input) {
            out.push(o.name.clone());
        }
    }
    out
}

#[test]
fn outputs_that_follow_an_input_without_a_step_declare_it() {
    for mode in [2.0, 3.0, 4.0] {
        let mut m = model_with(
            "pvplus_360.json",
            &[
                ("module.pulsation", mode),
                ("p_B", 150e5),
                ("chamber_A.p_measured", 40e5),
            ],
        );
        let mut log = VecLogger::default();
        for k in 0..20 {
            m.do_step(k as f64 * 1e-4, 1e-4, &mut log).unwrap();
        }
        let inputs: Vec<String> = m
            .registry()
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input && v.var_type.store() == Store::Real)
            .map(|v| v.name.clone())
            .collect();
        for input in &inputs {
            let bad = undeclared(&m, input);
            assert!(
                bad.is_empty(),
                "pulsation {mode}: {bad:?} follow '{input}' without declaring it"
            );
        }
    }
}
