//! The warnings a user meets at the inputs: which port is below the
//! cavitation warning level (once per port until it recovers), and the
//! probable unit mistake behind a shaft speed or a pressure far off.

use super::tests::{model_with, set};
use crate::slave::{SimModel, VecLogger};

/// The warning texts of `n` steps of 1 ms of the PVplus 360 with `values`,
/// the values `later` set after the first `n / 2` steps.
fn warnings(values: &[(&str, f64)], later: &[(&str, f64)], n: usize) -> Vec<String> {
    let mut m = model_with("pvplus_360.json", values);
    let mut log = VecLogger::default();
    for i in 0..n {
        if i == n / 2 {
            for (k, x) in later {
                set(&mut m, k, *x);
            }
        }
        m.do_step(i as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    log.0
        .into_iter()
        .filter(|(s, _, _)| *s == crate::error::Severity::Warning)
        .map(|(_, _, t)| t)
        .collect()
}

#[test]
fn low_port_pressure_names_the_port_and_is_logged_once_per_excursion() {
    let w = warnings(
        &[("p_A", 0.0), ("p_B", 100e5), ("chamber_A.p_measured", 30e5)],
        &[("p_A", 1e5)],
        20,
    );
    let low: Vec<_> = w.iter().filter(|t| t.contains("may cavitate")).collect();
    assert_eq!(low.len(), 1, "{w:?}");
    assert!(low[0].contains("port A pressure 0.00 bar"), "{}", low[0]);
    assert!(low[0].contains("starts its connectors at 0"), "{}", low[0]);
    // back in range, then low again on the other port: a new line naming it
    let w = warnings(
        &[("p_A", 1e5), ("p_B", 100e5), ("chamber_A.p_measured", 30e5)],
        &[("p_B", 0.5e5)],
        20,
    );
    let low: Vec<_> = w.iter().filter(|t| t.contains("may cavitate")).collect();
    assert_eq!(low.len(), 1, "{w:?}");
    assert!(low[0].contains("port B pressure 0.50 bar"), "{}", low[0]);
}

#[test]
fn likely_unit_mistakes_are_named() {
    // 1500 given as rad/s: it is the rated speed in rpm
    let w = warnings(&[("shaft_speed", 1500.0), ("p_B", 100e5)], &[], 2);
    assert!(
        w.iter()
            .any(|t| t.contains("did you pass rpm?") && t.contains("157.1 rad/s")),
        "{w:?}"
    );
    // 200 given as Pa: 200 bar
    let w = warnings(&[("p_B", 200.0)], &[], 2);
    assert!(
        w.iter()
            .any(|t| t.contains("port B") && t.contains("did you pass bar?")),
        "{w:?}"
    );
    // a plausible low pressure gets no such hint
    let w = warnings(&[("p_A", 0.5e5), ("p_B", 100e5)], &[], 2);
    assert!(w.iter().all(|t| !t.contains("did you pass")), "{w:?}");
}
