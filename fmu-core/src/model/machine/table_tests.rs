//! Pulsation tables follow the machine they act in: the Generic FMU set to
//! another geometry, and a description whose table was made for other
//! pumping-group parameters.
//!
//! Independent of the table files and of the regeneration: the expected mean
//! torque is the closed form of the step profile's mean moment
//! (`pulsation::mean_moment_closed_form`, a formula, not a sum over pistons)
//! for the machine's own geometry, times the ideal inline moment arm
//! `1/cos^2 beta`.

use crate::description::Description;
use crate::fmu::machine::MachineModel;
use crate::model::pulsation::{mean_moment_closed_form, ValvePlateTiming};
use crate::slave::{SimModel, VecLogger};
use std::f64::consts::PI;
use std::path::PathBuf;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn model(file: &str) -> MachineModel {
    let text = std::fs::read_to_string(repo().join("machines").join(file)).unwrap();
    let d = Description::parse(&text).unwrap();
    MachineModel::new(&d, Some(&repo().join("machines/resources"))).unwrap()
}

fn slot(m: &MachineModel, n: &str) -> usize {
    m.registry()
        .by_name(n)
        .unwrap_or_else(|| panic!("no {n}"))
        .slot
}

fn get(m: &MachineModel, n: &str) -> f64 {
    m.values().reals[slot(m, n)]
}

fn set(m: &mut MachineModel, n: &str, x: f64) {
    let s = slot(m, n);
    m.values_mut().reals[s] = x;
}

/// The Generic FMU (whose default table is the PVplus 360's) set to the
/// PVplus 040's geometry gives the mean pulsation torque of that geometry,
/// not the PVplus 360's scaled by pressure.
#[test]
fn generic_fmu_at_another_geometry_gives_that_geometrys_pulsation_torque() {
    let own = model("pvplus_040.json");
    let mut g = model("generic.json");
    for n in [
        "pumping_group.Rb",
        "pumping_group.d_piston",
        "swivel.beta_max",
        "swivel.beta_start",
    ] {
        set(&mut g, n, get(&own, n));
    }
    let k = slot(&g, "module.pulsation");
    g.values_mut().integers[k] = 2; // mean
    set(&mut g, "p_B", 201e5);
    set(&mut g, "p_A", 1e5);
    g.exit_initialization(&mut VecLogger::default()).unwrap();
    let (d, rb, beta) = (
        get(&own, "pumping_group.d_piston"),
        get(&own, "pumping_group.Rb"),
        get(&own, "swivel.beta_start"),
    );
    // the shipped pump timing (header of every pump table)
    let t = ValvePlateTiming {
        d1: 5.0 * PI / 180.0,
        d2: 5.0 * PI / 180.0,
        ramp: 15.0 * PI / 180.0,
    };
    let expected = mean_moment_closed_form(9, PI * d * d / 4.0, rb, 200e5, &t) / beta.cos().powi(2);
    let got = get(&g, "torque.pulsation");
    assert!(expected.abs() > 10.0);
    assert!(
        (got - expected).abs() < 2e-3 * expected.abs(),
        "Generic at the 40 cm3 geometry: {got} N.m, its own geometry {expected} N.m"
    );
}

/// A table that no generator wrote, made for other parameters, is refused
/// at initialization with the parameters that differ.
#[test]
fn foreign_table_of_another_machine_is_refused() {
    let dir = std::env::temp_dir().join(format!("issue14_tables_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let shipped =
        std::fs::read_to_string(repo().join("machines/resources/pvplus_360_pulsation.csv"))
            .unwrap();
    // the same samples without the generator's timing: a "measured" table
    let foreign: String = shipped
        .lines()
        .filter(|l| !l.starts_with("# generator."))
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(dir.join("pvplus_040_pulsation.csv"), foreign).unwrap();
    let text = std::fs::read_to_string(repo().join("machines/pvplus_040.json")).unwrap();
    let d = Description::parse(&text).unwrap();
    let e = MachineModel::new(&d, Some(&dir)).err().unwrap_or_default();
    std::fs::remove_dir_all(&dir).ok();
    assert!(
        e.contains("pumping_group.d_piston") && e.contains("pumping_group.Rb"),
        "{e}"
    );
}

/// With nothing set, the Generic FMU is the PVplus 360 in motor operation
/// too (its motor table was the C24's): the same pulsation torque as the
/// library's PVplus 360, motoring on port A at several shaft angles.
#[test]
fn generic_defaults_are_the_pvplus_360_in_motor_operation() {
    let mut g = model("generic.json");
    let mut p = model("pvplus_360.json");
    let names = |m: &MachineModel| {
        ["pulsation.table", "pulsation.table_motor"].map(|n| m.values().strings[slot(m, n)].clone())
    };
    assert_eq!(names(&g), names(&p));
    for m in [&mut g, &mut p] {
        set(m, "p_A", 201e5);
        set(m, "p_B", 1e5);
        m.exit_initialization(&mut VecLogger::default()).unwrap();
    }
    let (mg, mp) = (g.machine().unwrap(), p.machine().unwrap());
    let inp = super::Inputs {
        w: 150.0,
        pa: 201e5,
        pb: 1e5,
        ..super::Inputs::default()
    };
    for k in 0..36 {
        let phi = k as f64 * PI / 18.0;
        let (a, b) = (
            mg.pulsation_torque(&inp, 0.3, phi),
            mp.pulsation_torque(&inp, 0.3, phi),
        );
        assert!(
            b.abs() > 1.0 && a == b,
            "phi {phi}: Generic {a}, PVplus 360 {b}"
        );
    }
}
