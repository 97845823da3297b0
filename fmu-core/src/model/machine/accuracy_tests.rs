//! The accuracy the speed work may not trade (issue 20), on the benchmark's
//! own case (`examples/bench_step.rs`: PVplus 360, 1500 rpm, 200 bar at
//! port B, the setting chamber stepped from 30 to 64 bar at 0.05 s, where
//! the swivel floats at about 7 deg): at each benchmark row the swivel
//! angle agrees with an rtol 1e-10 run of the same case within the bound
//! of `step_response_independent_of_communication_step` (RMS 1e-3 of the
//! 20 deg range), and in `table` mode the ripple of the floating swivel
//! has the reference's peak-to-peak within 1 % (so that averaging the
//! table could not pass for resolving it).
//!
//! Independent of what it checks: the reference is the same model at a
//! tolerance 1e4 times tighter and a communication step of 1e-4 s, so the
//! integrator's error and the communication step's effect, which the
//! speed work changes, are what the comparison sees; the statistics are
//! computed here from the sampled outputs only.

use super::tests::{get, model};
use crate::fmu::machine::declarations::DEG;
use crate::slave::{SimModel, VecLogger};

/// Swivel angle [rad] at every communication point of the benchmark case in
/// pulsation mode `mode` (1 off, 2 mean, 3 table) at step `h` and relative
/// tolerance `rtol`, 0.4 s.
fn bench_case(mode: i32, h: f64, rtol: f64) -> Vec<f64> {
    let mut m = model("pvplus_360.json");
    let reg = m.registry().clone();
    let slot = |n: &str| reg.by_name(n).unwrap().slot;
    m.values_mut().integers[slot("module.pulsation")] = mode;
    m.values_mut().reals[slot("p_B")] = 200e5;
    let sp = slot("chamber_A.p_measured");
    m.values_mut().reals[sp] = 30e5;
    m.setup_experiment(Some(rtol), 0.0);
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    let mut log = VecLogger::default();
    let n = (0.4 / h).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    for i in 0..n {
        let t = i as f64 * h;
        if t >= 0.05 - 1e-12 {
            m.values_mut().reals[sp] = 64e5;
        }
        out.push(get(&m, "swivel_angle"));
        m.do_step(t, h, &mut log).unwrap();
    }
    out.push(get(&m, "swivel_angle"));
    out
}

/// Peak-to-peak of `x` over the samples from `from` on.
fn peak_to_peak(x: &[f64], from: usize) -> f64 {
    let w = &x[from..];
    w.iter().cloned().fold(f64::MIN, f64::max) - w.iter().cloned().fold(f64::MAX, f64::min)
}

#[test]
fn benchmark_rows_agree_with_a_tight_tolerance_run() {
    const H_REF: f64 = 1e-4;
    let range = 20.0 * DEG;
    for (mode, name) in [(1, "off"), (2, "mean"), (3, "table")] {
        let reference = bench_case(mode, H_REF, 1e-10);
        let last = *reference.last().unwrap();
        println!("{name}: {} -> {} deg", reference[0] / DEG, last / DEG);
        if mode == 1 {
            // without the pulsation torque 64 bar does not overcome the
            // servo spring: the swivel stays at the max stop (the row
            // measures the held swivel's cost)
            assert!(reference.iter().all(|&b| (b - 20.0 * DEG).abs() < 1e-9));
        } else {
            // the step must move the swivel, and it must come to float
            // inside the range (at a stop there would be no ripple)
            // (with the setting pistons' seal friction the swivel moves
            // 3.4 deg within the run; 5.2 deg before it was added)
            assert!(
                reference[0] - last > 0.1 * range,
                "{name}: moved too little"
            );
            assert!(last > 2.0 * DEG && last < 18.0 * DEG, "{name}: {last} rad");
        }
        for h in [1e-4, 1e-3] {
            let every = (h / H_REF).round() as usize;
            // the reference at this row's communication points
            let r_ref: Vec<f64> = reference.iter().step_by(every).cloned().collect();
            let r = bench_case(mode, h, 1e-6);
            assert_eq!(r.len(), r_ref.len());
            let rms = (r
                .iter()
                .zip(&r_ref)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                / r.len() as f64)
                .sqrt();
            println!(
                "{name} at h = {h}: swivel-angle RMS {:.3e} of the range",
                rms / range
            );
            assert!(rms < 1e-3 * range, "{name}, h = {h}: rms {rms} rad");
            if mode == 3 {
                // the floating swivel's ripple over the last 0.1 s (from 0.3 s:
                // the step response has settled), sampled at the row's
                // communication points in both runs
                let from = (0.3 / h).round() as usize;
                let (pp, pp_ref) = (peak_to_peak(&r, from), peak_to_peak(&r_ref, from));
                println!(
                    "table at h = {h}: ripple peak-to-peak {:.4e} deg, reference {:.4e} deg ({:+.3} %)",
                    pp / DEG,
                    pp_ref / DEG,
                    100.0 * (pp / pp_ref - 1.0)
                );
                // a ripple to resolve: well above the tolerance's noise
                assert!(pp_ref > 1e-4 * DEG, "reference ripple {pp_ref} rad");
                assert!(
                    (pp - pp_ref).abs() <= 0.01 * pp_ref,
                    "table, h = {h}: ripple peak-to-peak {pp} rad, reference {pp_ref} rad"
                );
            }
        }
    }
}
