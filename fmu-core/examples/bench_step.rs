//! Benchmark: microseconds per doStep and real-time factor of the PV 360
//! step response (setting chamber pressure 30 -> 64 bar at 0.05 s, p_B = 200
//! bar, 0.4 s, 1500 rpm), at communication steps 1e-4 s and 1e-3 s,
//! pulsation table, off and its mean, and the piston-resolved machine (`pistons`)
//! at 1e-4 s. Medians over repeated runs; the integrator's internal steps
//! per shaft revolution and right-hand-side evaluations per internal step
//! of the last run, and its final swivel angle (old and new builds compared
//! side by side should agree to the integrator's tolerance).
//!
//! Run: `cargo run --release -p fmu-core --example bench_step [repeats]
//! [pulsation] [step]`; the optional `pulsation` (`table`, `off`, `mean`,
//! `pistons`) and `step` [s] run one case only, so that callgrind can count
//! each case in a process of its own (`--toggle-collect` sums over every
//! `do_step` of the process).

use std::path::PathBuf;
use std::time::Instant;

use axial_piston_fmu::description::Description;
use axial_piston_fmu::fmu::machine::MachineModel;
use axial_piston_fmu::slave::{NullLogger, SimModel};

fn main() {
    let repeats: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(7);
    let only_mode = std::env::args().nth(2);
    let only_step: Option<f64> = std::env::args().nth(3).and_then(|s| s.parse().ok());
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let text = std::fs::read_to_string(root.join("machines/pvplus_360.json"))
        .expect("machines/pvplus_360.json");
    let desc = Description::parse(&text).expect("description");
    let res = root.join("machines/resources");
    println!("PV 360 step response, 0.4 s simulated, median of {repeats} runs");
    println!(
        "{:>10} {:>10} {:>14} {:>16} {:>12} {:>12} {:>10} {:>16}",
        "step [s]",
        "pulsation",
        "us per doStep",
        "real-time factor",
        "doSteps",
        "steps/rev",
        "rhs/step",
        "beta_end [deg]"
    );
    let cases: [(i32, &str, &[f64]); 4] = [
        (3, "table", &[1e-4, 1e-3]),
        (1, "off", &[1e-4, 1e-3]),
        (2, "mean", &[1e-4, 1e-3]),
        (4, "pistons", &[1e-4]),
    ];
    for (pulsation, label, steps) in cases {
        if only_mode.as_deref().is_some_and(|m| m != label) {
            continue;
        }
        for &h in steps {
            if only_step.is_some_and(|s| (s - h).abs() > 1e-12 * h) {
                continue;
            }
            let mut times = Vec::new();
            let mut isteps = 0;
            let mut counts = (0, 0, 0);
            let mut beta_end = f64::NAN;
            for _ in 0..repeats {
                let mut m = MachineModel::new(&desc, Some(&res)).expect("model");
                let reg = m.registry().clone();
                let slot = |n: &str| reg.by_name(n).expect(n).slot;
                m.values_mut().integers[slot("module.pulsation")] = pulsation;
                m.values_mut().reals[slot("p_B")] = 200e5;
                let sp = slot("chamber_A.p_measured");
                m.values_mut().reals[sp] = 30e5;
                m.setup_experiment(None, 0.0);
                m.exit_initialization(&mut NullLogger).expect("init");
                let n = (0.4 / h).round() as usize;
                let t0 = Instant::now();
                for i in 0..n {
                    let t = i as f64 * h;
                    if t >= 0.05 - 1e-12 {
                        m.values_mut().reals[sp] = 64e5;
                    }
                    m.do_step(t, h, &mut NullLogger).expect("step");
                }
                times.push(t0.elapsed().as_secs_f64());
                isteps = n;
                counts = m.integrator_counts();
                beta_end = m.values().reals[slot("swivel_angle")].to_degrees();
            }
            times.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
            let med = times[times.len() / 2];
            // 0.4 s at 1500 rpm (the description's shaft speed start)
            let revs = 0.4 * 25.0;
            let (steps, _, rhs) = counts;
            println!(
                "{:>10} {:>10} {:>14.2} {:>16.1} {:>12} {:>12.0} {:>10.2} {:>16.10}",
                h,
                label,
                med / isteps as f64 * 1e6,
                0.4 / med,
                isteps,
                steps as f64 / revs,
                rhs as f64 / steps.max(1) as f64,
                beta_end
            );
        }
    }
}
