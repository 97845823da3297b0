//! The pulsation torque of kidney A and kidney B against an explicit
//! per-piston sum of the same pressure profile, built in memory.
//!
//! Independent of what it checks: the reference never forms the table's
//! resultant `(F, y)`, never reads a table, never applies the kidney-A rule
//! of `Machine::pulsation_torque` and never calls a group's
//! `pressure_torque` or its `s_b`. It sums, piston by piston, the chamber
//! force `A |dp| p(phi_i)` of the step profile (`phi_i + pi` on kidney A, the
//! valve plate's half-turn symmetry) times `-ds/dbeta`, the virtual work of
//! the piston's own position `s` differentiated numerically.

use super::*;
use crate::description::Description;
use crate::fmu::machine::MachineModel;
use crate::model::pulsation::{generate, piston_pressure_fraction, ValvePlateTiming};
use crate::model::pumping_group::bent_axis::BentAxisGroup;
use crate::model::pumping_group::inline::InlineGroup;
use crate::slave::{SimModel, VecLogger};
use std::f64::consts::{PI, TAU};
use std::path::PathBuf;

/// Grid of the in-memory tables (the shipped tables' grid).
const N: usize = 360;
const DP_REF: f64 = 200e5;
const DEG: f64 = PI / 180.0;

/// Pump and motor timings differ, so that reading the wrong table shows.
fn timings() -> (ValvePlateTiming, ValvePlateTiming) {
    let pump = ValvePlateTiming {
        d1: 5.0 * DEG,
        d2: 5.0 * DEG,
        ramp: 15.0 * DEG,
    };
    let motor = ValvePlateTiming {
        d1: -7.0 * DEG,
        d2: -3.0 * DEG,
        ramp: 10.0 * DEG,
    };
    (pump, motor)
}

/// A library machine with its pumping group replaced by `group` (when
/// given) and tables generated in memory for that group (no CSV rounding).
fn machine(file: &str, group: Option<Arc<dyn PumpingGroup>>, mode: PulsationMode) -> Machine {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let text = std::fs::read_to_string(repo.join("machines").join(file)).unwrap();
    let desc = Description::parse(&text).unwrap();
    let mut mm = MachineModel::new(&desc, Some(&repo.join("machines/resources"))).unwrap();
    mm.exit_initialization(&mut VecLogger::default()).unwrap();
    let mut m = mm.machine().unwrap().clone();
    if let Some(g) = group {
        m.group = g;
    }
    let (pump, motor) = timings();
    let g = &m.group;
    let r = pitch_radius(file);
    let table = |t| Arc::new(generate(g.pistons(), g.piston_area(), r, DP_REF, &t, N));
    m.tables = Tables {
        pump: Some(table(pump)),
        motor: Some(table(motor)),
    };
    m.pulsation = mode;
    m.scale[3] = 1.0;
    m
}

/// Radius of the bores on the valve plate [m] (both groups: `Rb`).
fn pitch_radius(file: &str) -> f64 {
    if file.starts_with("c24") {
        39.15e-3
    } else {
        70e-3
    }
}

/// `ds/dbeta` of one piston by a fourth-order central difference of `s`.
fn ds_dbeta(g: &dyn PumpingGroup, beta: f64, phi: f64) -> f64 {
    let h = 1e-4;
    let s = |b: f64| g.piston(b, phi).s;
    (8.0 * (s(beta + h) - s(beta - h)) - (s(beta + 2.0 * h) - s(beta - 2.0 * h))) / (12.0 * h)
}

/// The reference: sum over the pistons of `-F_i ds_i/dbeta`, the forces of
/// the step profile of the operating mode (pump when the geometric flow
/// leaves the machine at the high-pressure port).
fn per_piston_sum(m: &Machine, inp: &Inputs, beta: f64, phi: f64) -> f64 {
    let g = m.group.as_ref();
    let z = g.pistons();
    let dp = (inp.pb - inp.pa).abs();
    let kidney_a = inp.pa > inp.pb;
    // geometric flow out of the machine at B is V w / 2 pi
    let out_of_b = g.displacement(beta) * inp.w > 0.0;
    let pumping = out_of_b != kidney_a;
    let (pump, motor) = timings();
    let t = if pumping { pump } else { motor };
    (0..z)
        .map(|i| {
            let p = phi + TAU * i as f64 / z as f64;
            let on_kidney = if kidney_a { p + PI } else { p };
            let f = g.piston_area() * dp * piston_pressure_fraction(on_kidney, &t);
            -f * ds_dbeta(g, beta, p)
        })
        .sum()
}

/// Every combination of kidney, rotation direction and swivel-angle sign.
fn cases(beta0: f64) -> Vec<(Inputs, f64)> {
    let mut v = Vec::new();
    for (pa, pb) in [(1e5, 201e5), (251e5, 1e5)] {
        for w in [150.0, -150.0] {
            for beta in [beta0, -beta0] {
                let inp = Inputs {
                    w,
                    pa,
                    pb,
                    ..Inputs::default()
                };
                v.push((inp, beta));
            }
        }
    }
    v
}

/// Largest |machine - reference| and largest |reference| over the grid.
fn compare(m: &Machine, inp: &Inputs, beta: f64) -> (f64, f64) {
    let (mut err, mut max) = (0.0f64, 0.0f64);
    for k in 0..N {
        let phi = TAU * k as f64 / N as f64;
        let reference = per_piston_sum(m, inp, beta, phi);
        let t = m.pulsation_torque(inp, beta, phi);
        err = err.max((t - reference).abs());
        max = max.max(reference.abs());
    }
    (err, max)
}

#[test]
fn inline_table_torque_is_the_per_piston_sum_on_both_kidneys() {
    let offset = Arc::new(InlineGroup {
        z: 9,
        r: 70e-3,
        area: 7.85e-4,
        m: 0.25,
        a: 12e-3,
        e: -4e-3,
    });
    // the PVplus 360's ideal axis, and the same group with axis offsets
    for group in [None, Some(offset as Arc<dyn PumpingGroup>)] {
        let m = machine("pvplus_360.json", group, PulsationMode::Table);
        for (inp, beta) in cases(15.0 * DEG) {
            let (err, max) = compare(&m, &inp, beta);
            assert!(max > 100.0, "the case loads the swivel: {max}");
            assert!(
                err <= 1e-9 * max,
                "pa {} pb {} w {} beta {}: error {err} of max {max}",
                inp.pa,
                inp.pb,
                inp.w,
                beta
            );
        }
    }
}

#[test]
fn inline_mean_torque_is_the_period_mean_of_the_per_piston_sum() {
    let m = machine("pvplus_360.json", None, PulsationMode::Mean);
    for (inp, beta) in cases(15.0 * DEG) {
        let mean = (0..N)
            .map(|k| per_piston_sum(&m, &inp, beta, TAU * k as f64 / N as f64))
            .sum::<f64>()
            / N as f64;
        let t = m.pulsation_torque(&inp, beta, 0.3);
        assert!(mean.abs() > 10.0, "a mean moment to check: {mean}");
        assert!((t - mean).abs() <= 1e-9 * mean.abs(), "{t} vs {mean}");
    }
}

/// The bent-axis group evaluates the tilt term of a resultant from an
/// estimate of `sum F_i cos^2 phi_i`; its documented error bound is the tilt
/// term's largest value `|F (Rb - Rf cos b) Rf sin b| / sqrt(lp^2 - delta_max^2)`.
#[test]
fn bent_axis_table_torque_is_the_per_piston_sum_within_the_tilt_estimate() {
    let m = machine("c24_195.json", None, PulsationMode::Table);
    let g = BentAxisGroup::new("", 9, 44.336e-3, 39.15e-3, 22e-3, 0.14, 55e-3, 30e-3, 0.7).unwrap();
    for beta0 in [10.0 * DEG, 40.0 * DEG] {
        for (inp, beta) in cases(beta0) {
            let dp = (inp.pb - inp.pa).abs();
            let f_max = 9.0 * g.area * dp;
            let a2 = g.rb - g.rf * beta.cos();
            let w_min = (g.lp * g.lp - g.max_offset(beta.abs()).powi(2)).sqrt();
            let bound = f_max * (a2 * g.rf * beta.sin()).abs() / w_min;
            let (err, max) = compare(&m, &inp, beta);
            // At 10 deg the bound is tight enough that a kidney-A sign error
            // (twice the linear term) would break it; at 40 deg the tilt
            // term dominates the bound, and the half-turn test below checks
            // the sign exactly.
            let discriminates = beta0 > 20.0 * DEG || bound < 0.5 * max;
            assert!(
                err <= bound && discriminates,
                "pa {} pb {} w {} beta {}: error {err}, bound {bound}, max {max}",
                inp.pa,
                inp.pb,
                inp.w,
                beta
            );
        }
    }
}

/// Half-turn symmetry (independent of the per-piston sum): the machine
/// turned half a turn about its shaft axis is the same machine with the
/// swivel angle negated (the swivel axis now points the other way), kidney B
/// where kidney A was, every piston half a turn on, and the swivel torque
/// negated: `M_A(-b, phi) = -M_B(b, phi + pi)`. Exact for the ideal inline
/// axis and for the bent-axis group, its tilt term included (the C24's
/// `T(-b, F, -y) = -T(b, F, y)`).
#[test]
fn machine_turned_half_a_turn_gives_the_opposite_torque() {
    for file in ["pvplus_360.json", "c24_195.json"] {
        let m = machine(file, None, PulsationMode::Table);
        let on_b = Inputs {
            w: 150.0,
            pa: 1e5,
            pb: 201e5,
            ..Inputs::default()
        };
        let on_a = Inputs {
            pa: 201e5,
            pb: 1e5,
            ..on_b
        };
        let beta = 10.0 * DEG;
        for k in 0..N {
            let phi = TAU * k as f64 / N as f64;
            let b = m.pulsation_torque(&on_b, beta, phi + PI);
            let a = m.pulsation_torque(&on_a, -beta, phi);
            assert!(
                (a + b).abs() <= 1e-9 * b.abs().max(1.0),
                "{file}: {a} vs {b}"
            );
        }
    }
}
