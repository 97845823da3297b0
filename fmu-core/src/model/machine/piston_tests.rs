//! The piston-resolved machine (`module.pulsation = pistons`): the
//! kinematic limit's closed forms, the delivered volume against the
//! geometric displacement, agreement with the derived tables at a held
//! swivel, independence of the communication step, the state's layout.

use super::tests::{get, model_with};
use crate::fmu::machine::MachineModel;
use crate::model::fluid::Fluid;
use crate::model::machine::{Inputs, Machine};
use crate::model::swivel::SwivelMode;
use crate::model::valve_plate::ValvePlate;
use crate::sim::machine_piece::{forces_at, Piece, IB, IPHI, IPIST, IQB, NP};
use crate::sim::{communication_step, Integrator, StepEnd};
use crate::slave::{SimModel, VecLogger};
use std::f64::consts::{PI, TAU};

const DEG: f64 = PI / 180.0;
const RTOL_K: f64 = 1e-7;

/// PVplus 360 in pulsation mode `mode` (3 table, 4 pistons) at 1500 rpm,
/// 200 bar at port B, 1 bar at A and the case, the setting chamber at
/// `pm`, with the values `more`.
fn pvplus(mode: f64, pm: f64, more: &[(&str, f64)]) -> MachineModel {
    let mut v = vec![
        ("module.pulsation", mode),
        ("shaft_speed", 157.08),
        ("p_A", 1e5),
        ("p_B", 201e5),
        ("p_case", 1e5),
        ("chamber_A.p_measured", pm),
    ];
    v.extend_from_slice(more);
    model_with("pvplus_360.json", &v)
}

/// The kinematic limit of a `z`-piston PVplus: stiff oil without air, no
/// leakage, dead volume 5 % of a piston's swept volume, ports switching
/// between closed and fully open at the dead centres, swivel at 15 deg.
fn kinematic_machine(z: usize) -> Machine {
    let m = pvplus(4.0, 64e5, &[("pumping_group.z", z as f64)]);
    let mut mach = m.machine().unwrap().clone();
    let swept = mach.group.displacement(20.0 * DEG) / z as f64;
    mach.valve_plate = ValvePlate::ideal_switching();
    mach.fluid = Fluid::oil_only(1e12, 870.0);
    let bank = mach.bank.as_mut().unwrap();
    bank.v_dead = 0.05 * swept;
    bank.k_gap = 0.0;
    mach.losses.k_int = 0.0;
    // held where it is put
    mach.friction.stiction = 1e12;
    mach.refresh_friction();
    mach
}

/// Port-B flow out of the machine at the communication points, its step
/// means (the volume delivered over each step divided by the step) and the
/// volume delivered over `revs` revolutions after `settle`, the swivel
/// held at `beta`, steps `1/(2 z n m)`.
fn held_run(
    mach: &Machine,
    inp: &Inputs,
    beta: f64,
    (m, settle, revs): (usize, usize, usize),
) -> (Vec<f64>, Vec<f64>, f64) {
    let z = mach.group.pistons();
    let n_rev = inp.w / TAU;
    let per_rev = 2 * z * m;
    let h = 1.0 / (n_rev * per_rev as f64);
    let mut y = [0.0; NP];
    y[IB] = beta;
    mach.piston_start(inp, 0.0, &mut y[IPIST..IPIST + z]);
    let mut piece = Piece::<NP> {
        m: mach,
        inp,
        mode: SwivelMode::Stuck,
        rtol: RTOL_K,
        lever: None,
    };
    let mut integ = Integrator::<NP>::new(h);
    let mut log = VecLogger::default();
    let (mut q, mut q_step, mut vol) = (Vec::new(), Vec::new(), 0.0);
    for k in 0..per_rev * (revs + settle) {
        let t = k as f64 * h;
        if k >= per_rev * settle {
            let f = forces_at(mach, inp, &y, 0.0);
            q.push(-mach.ports(inp, (beta, 0.0, 0.0, y[IPHI]), &f).q_b);
        }
        y[IQB] = 0.0;
        let end = communication_step(&mut piece, &mut y, &mut integ, t, h, RTOL_K, &mut log);
        assert_eq!(end, StepEnd::Reached, "{:?}", log.0.last());
        piece.mode = SwivelMode::Stuck;
        if k >= per_rev * settle {
            vol -= y[IQB];
            q_step.push(-y[IQB] / h);
        }
    }
    (q, q_step, vol)
}

/// Kinematic limit (the check): the port flow's non-uniformity
/// `(max - min)/mean` against the closed form of the ideal pump, odd z
/// `(pi/2z) tan(pi/4z)`, even z `(pi/z) tan(pi/2z)`, within 0.01
/// percentage points; no spectral line between the mean and `2 z n` (odd
/// z) or `z n` (even z) above 1e-6 of the mean, in the flow's step means
/// (the instantaneous flow follows the chamber pressure through the open
/// port's steep orifice law, so at rtol 1e-7 it carries about 1e-5 of
/// noise; the step mean, a volume, does not, and filtering by the step
/// mean removes no line below the sampling rate); and the volume delivered
/// over a revolution equals the geometric displacement (from the pumping
/// group's displacement, not from the flows) within 1e-6.
#[test]
fn kinematic_limit_port_flow_matches_the_closed_form() {
    for z in [9usize, 8] {
        let mach = kinematic_machine(z);
        let inp = Inputs {
            w: 157.08,
            pa: 100e5,
            pb: 100e5,
            pcase: 1e5,
            ..Default::default()
        };
        let beta = 15.0 * DEG;
        let (q, q_step, vol) = held_run(&mach, &inp, beta, (4, 1, 1));
        let mean = q.iter().sum::<f64>() / q.len() as f64;
        let (lo, hi) = q
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        let zf = z as f64;
        let closed = if z % 2 == 1 {
            PI / (2.0 * zf) * (PI / (4.0 * zf)).tan()
        } else {
            PI / zf * (PI / (2.0 * zf)).tan()
        };
        let got = (hi - lo) / mean;
        assert!(
            (got - closed).abs() <= 1e-4,
            "z = {z}: non-uniformity {:.4} % vs closed form {:.4} %",
            100.0 * got,
            100.0 * closed
        );
        // spectrum over the one revolution: lines below the first ripple
        // harmonic (in multiples of the shaft frequency)
        let first = if z % 2 == 1 { 2 * z } else { z };
        let n = q_step.len();
        for k in 1..first {
            let (re, im) = q_step
                .iter()
                .enumerate()
                .fold((0.0, 0.0), |(re, im), (j, &x)| {
                    let a = TAU * (k * j) as f64 / n as f64;
                    (re + x * a.cos(), im - x * a.sin())
                });
            let amp = 2.0 * (re * re + im * im).sqrt() / n as f64;
            assert!(
                amp <= 1e-6 * mean,
                "z = {z}: line {k} n of {:.3e} of the mean",
                amp / mean
            );
        }
        let disp = mach.group.displacement(beta);
        assert!(
            (vol - disp).abs() <= 1e-6 * disp,
            "z = {z}: delivered {vol:.6e} m3 per revolution, displacement {disp:.6e}"
        );
    }
}

/// Amplitudes of the harmonics of `x` (uniform samples over `revs` whole
/// revolutions) in multiples of the shaft frequency, by a direct DFT.
fn spectrum(x: &[f64], revs: usize) -> Vec<f64> {
    let n = x.len();
    (0..n / 2 / revs)
        .map(|k| {
            let (re, im) = x.iter().enumerate().fold((0.0, 0.0), |(re, im), (j, &v)| {
                let a = TAU * (k * revs * j) as f64 / n as f64;
                (re + v * a.cos(), im - v * a.sin())
            });
            2.0 * (re * re + im * im).sqrt() / n as f64
        })
        .collect()
}

/// Compressible case (the check): PVplus 360 with its default
/// valve plate, oil with air and gap leakage, 200 bar, swivel held at 20
/// deg, after three revolutions: the port flow's spectral energy off the
/// multiples of `z n` is at most 1e-6 of the ripple energy (every chamber
/// runs the same cycle shifted by a pitch: independent of how the cycle
/// looks), and the `z n` line of the odd piston count is at least 10 % of
/// the largest line.
#[test]
fn compressible_port_flow_has_lines_only_at_multiples_of_z_n() {
    let m = pvplus(4.0, 64e5, &[]);
    let mut mach = m.machine().unwrap().clone();
    mach.friction.stiction = 1e12;
    mach.refresh_friction();
    let inp = Inputs {
        w: 157.08,
        pa: 1e5,
        pb: 201e5,
        pcase: 1e5,
        ..Default::default()
    };
    let z = mach.group.pistons();
    let (_, q_step, _) = held_run(&mach, &inp, 20.0 * DEG, (2, 3, 1));
    let lines = spectrum(&q_step, 1);
    let energy = |pick: &dyn Fn(usize) -> bool| -> f64 {
        lines
            .iter()
            .enumerate()
            .skip(1)
            .filter(|(k, _)| pick(*k))
            .map(|(_, a)| a * a)
            .sum()
    };
    let (off, all) = (energy(&|k| k % z != 0), energy(&|_| true));
    assert!(
        off <= 1e-6 * all,
        "energy off the z n lines: {:.3e} of the ripple's",
        off / all
    );
    let largest = lines.iter().skip(1).fold(0.0f64, |a, &b| a.max(b));
    assert!(
        lines[z] >= 0.1 * largest,
        "z n line {:.3e}, largest {largest:.3e}",
        lines[z]
    );
}

/// Means over the last `revs` revolutions (steps of `h`) of outputs `names`
/// after `settle` seconds.
fn means(m: &mut MachineModel, h: f64, settle: f64, revs: usize, names: &[&str]) -> Vec<f64> {
    let mut log = VecLogger::default();
    let w = get(m, "shaft_speed");
    let n_settle = (settle / h).round() as usize;
    let n_avg = (revs as f64 * TAU / w / h).round() as usize;
    let mut sums = vec![0.0; names.len()];
    for k in 0..n_settle + n_avg {
        m.do_step(k as f64 * h, h, &mut log).unwrap();
        if k >= n_settle {
            for (s, n) in sums.iter_mut().zip(names) {
                *s += get(m, n);
            }
        }
    }
    sums.iter().map(|s| s / n_avg as f64).collect()
}

/// The derived table is the piston model's steady cycle: at a held swivel
/// (15 deg, a grid node; 1500 rpm between two speed nodes) the period
/// mean of the pulsation torque in `table` mode and in `pistons` mode (an
/// independent integration of all nine chambers together) agree within
/// 2 %, the bound the issue sets for the table's interpolation.
#[test]
fn pistons_and_the_derived_table_agree_at_a_held_swivel() {
    let held = [
        ("swivel.beta_start", 15.0 * DEG),
        ("friction.stiction", 1e5),
    ];
    let names = ["torque.pulsation", "Q_B_step", "shaft_torque"];
    let mut table = pvplus(3.0, 64e5, &held);
    let mut pistons = pvplus(4.0, 64e5, &held);
    let t = means(&mut table, 1e-4, 0.04, 2, &names);
    let p = means(&mut pistons, 1e-4, 0.04, 2, &names);
    println!("table {t:?}\npistons {p:?}");
    assert!((get(&pistons, "swivel_angle") - 15.0 * DEG).abs() < 1e-12);
    assert!(
        (t[0] - p[0]).abs() <= 0.02 * p[0].abs(),
        "pulsation torque: table {:.3} N.m, pistons {:.3} N.m",
        t[0],
        p[0]
    );
}

/// Communication steps 1e-4 and 5e-5 s (PVplus 360, 1500 rpm, 200 bar,
/// the swivel floating under 64 bar): the means over the last two
/// revolutions of the delivered flow, the shaft torque and the swivel
/// moment agree within 0.1 %.
#[test]
fn pistons_mode_is_independent_of_the_communication_step() {
    let names = ["Q_B_step", "shaft_torque", "torque.pulsation"];
    let mut a = pvplus(4.0, 64e5, &[]);
    let mut b = pvplus(4.0, 64e5, &[]);
    let ma = means(&mut a, 1e-4, 0.12, 2, &names);
    let mb = means(&mut b, 5e-5, 0.12, 2, &names);
    for ((x, y), n) in ma.iter().zip(&mb).zip(names) {
        assert!(
            (x - y).abs() <= 1e-3 * y.abs(),
            "{n}: {x} at 1e-4 s, {y} at 5e-5 s"
        );
    }
}

/// A serialized piston-resolved state continues the run exactly; a state
/// of another layout is refused with a message that names it.
#[test]
fn serialized_piston_state_reproduces_the_run_and_checks_its_layout() {
    let mut a = pvplus(4.0, 64e5, &[]);
    let mut log = VecLogger::default();
    for k in 0..100 {
        a.do_step(k as f64 * 1e-4, 1e-4, &mut log).unwrap();
    }
    let bytes = a.serialize_state();
    let mut b = pvplus(4.0, 64e5, &[]);
    b.deserialize_state(&bytes).unwrap();
    for k in 100..150 {
        a.do_step(k as f64 * 1e-4, 1e-4, &mut log).unwrap();
        b.do_step(k as f64 * 1e-4, 1e-4, &mut log).unwrap();
    }
    assert_eq!(a.values(), b.values());
    let mut w = crate::state_bytes::Writer::new("machine");
    w.u32(1);
    let e = b.deserialize_state(&w.finish()).unwrap_err().0;
    assert!(e.contains("layout 1"), "{e}");
}
