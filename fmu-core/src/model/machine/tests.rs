//! Verification of the modules against independent computations, and of the
//! assembled machine against limits and conservation laws.

use super::*;
use crate::description::Description;
use crate::fmu::machine::declarations::DEG;
use crate::fmu::machine::{registry, MachineModel};
use crate::model::mechanism;
use crate::model::mechanism::chain_link::ChainLink;
use crate::model::mechanism::geometry;
use crate::model::mechanism::spring_pin::SpringPin;
use crate::model::mechanism::test_kit::solve_slider;
use crate::model::modules::SLOTS;
use crate::model::pulsation::PulsationMode;
use crate::model::pumping_group::inline::InlineGroup;
use crate::registry::Store;
use crate::slave::VecLogger;
use crate::slave::{SimModel, StepOutcome};
use nalgebra::{Rotation2, Vector2};
use std::path::PathBuf;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

pub(super) fn load(name: &str) -> (Description, PathBuf) {
    let p = repo().join("machines").join(name);
    let text = std::fs::read_to_string(&p).unwrap();
    (
        Description::parse(&text).unwrap(),
        repo().join("machines/resources"),
    )
}

/// Every machine description in the library.
pub(super) fn machine_files() -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(repo().join("machines"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.ends_with(".json"))
        // controllers and circuit components live beside the machines
        .filter(|n| load(n).0.kind == "machine")
        .collect();
    v.sort();
    assert!(v.len() >= 2);
    v
}

fn si(desc: &Description, name: &str, unit: &str) -> f64 {
    let e = &desc.parameters[name];
    crate::units::to_si(
        e.value.as_f64().unwrap(),
        e.unit.as_deref().unwrap_or("1"),
        unit,
    )
    .unwrap()
}

fn pv360_chain() -> (ChainLink, f64, f64, Description) {
    let (d, _) = load("pvplus_360.json");
    let c = ChainLink::new(
        si(&d, "setting_piston_A.Rswash", "m"),
        si(&d, "setting_piston_A.dess", "m"),
        si(&d, "setting_piston_A.dl2s", "m"),
        si(&d, "setting_piston_A.Lact", "m"),
        si(&d, "setting_piston_A.lchain", "m"),
        0.0,
        si(&d, "swivel.beta_max", "rad"),
    );
    (
        c,
        si(&d, "swivel.beta_min", "rad"),
        si(&d, "swivel.beta_max", "rad"),
        d,
    )
}

fn chain_indep(c: &ChainLink, beta: f64) -> f64 {
    let a0 = Vector2::new(c.dess - c.rswash, c.dl2s);
    let a = Rotation2::new(-beta) * a0;
    let e = Vector2::new(c.alpha.cos(), c.alpha.sin());
    let o = Vector2::new(0.0, c.lact);
    let a_ref = Rotation2::new(-c.beta_ref) * a0;
    solve_slider(a_ref, o, e, c.lchain) - solve_slider(a, o, e, c.lchain)
}

#[test]
fn chain_link_matches_independent_loop_closure() {
    for alpha in [0.0, 0.2] {
        let (mut c, bmin, bmax, _) = pv360_chain();
        c = ChainLink::new(
            c.rswash, c.dess, c.dl2s, c.lact, c.lchain, alpha, c.beta_ref,
        );
        let stroke = (chain_indep(&c, bmin) - chain_indep(&c, bmax)).abs();
        assert!(stroke > 0.02, "stroke {stroke}");
        let force = 12_000.0;
        let n = 200;
        for i in 0..=n {
            let b = bmin + (bmax - bmin) * i as f64 / n as f64;
            let k = c.kinematics(b);
            assert!(k.valid);
            let xi = chain_indep(&c, b);
            assert!(
                (k.x - xi).abs() <= 1e-9 * stroke,
                "x at {b}: {} vs {xi}",
                k.x
            );
            // torque from the lever arm vs force x finite difference of the independent x
            let h = 1e-6;
            let fd = (chain_indep(&c, b + h) - chain_indep(&c, b - h)) / (2.0 * h);
            let t_mod = force * k.dx;
            let t_fd = force * fd;
            assert!(
                (t_mod - t_fd).abs() <= 1e-6 * t_fd.abs().max(1.0),
                "torque at {b}: {t_mod} vs {t_fd}"
            );
            // destroking: the piston force gives a negative torque
            assert!(t_mod < 0.0);
            // second derivative vs finite difference of the module's lever arm
            let fd2 = (c.kinematics(b + h).dx - c.kinematics(b - h).dx) / (2.0 * h);
            assert!(
                (k.ddx - fd2).abs() <= 1e-5 * fd2.abs().max(1e-3),
                "ddx {} vs {fd2}",
                k.ddx
            );
        }
        // velocity vs finite difference in time under beta(t) = b0 + A sin(W t)
        let (b0, amp, w) = (0.5 * (bmin + bmax), 0.3 * (bmax - bmin), 40.0);
        for j in 0..50 {
            let t = j as f64 * 0.003;
            let beta = b0 + amp * (w * t).sin();
            let dbeta = amp * w * (w * t).cos();
            let v = c.kinematics(beta).dx * dbeta;
            let h = 1e-7;
            let xp = chain_indep(&c, b0 + amp * (w * (t + h)).sin());
            let xm = chain_indep(&c, b0 + amp * (w * (t - h)).sin());
            let vfd = (xp - xm) / (2.0 * h);
            assert!(
                (v - vfd).abs() < 1e-5 * vfd.abs().max(1e-3),
                "v {v} vs {vfd}"
            );
        }
    }
}

#[test]
fn servo_spring_matches_independent_geometry_and_energy() {
    let (d, _) = load("pvplus_360.json");
    let g = |n: &str| si(&d, n, "m");
    let sp = SpringPin::new(
        g("servo_spring.d1"),
        g("servo_spring.d3"),
        g("servo_spring.dsspring"),
        g("servo_spring.lpinspring"),
        g("servo_spring.x0primespring"),
        g("servo_spring.x0prime"),
    )
    .unwrap();
    let k = si(&d, "servo_spring.k", "N/m");
    let free = g("servo_spring.x0uncompressed");
    let (bmin, bmax) = (
        si(&d, "swivel.beta_min", "rad"),
        si(&d, "swivel.beta_max", "rad"),
    );
    let q0 = Vector2::new(
        g("servo_spring.d3") - g("servo_spring.d1"),
        -g("servo_spring.dsspring"),
    );
    let lpin = g("servo_spring.lpinspring");
    let x0ps = g("servo_spring.x0primespring");
    let ys = q0.y - (lpin * lpin - (x0ps - q0.x).powi(2)).sqrt();
    let length = |b: f64| {
        let q = Rotation2::new(-b) * q0;
        let u = solve_slider(q, Vector2::new(0.0, ys), Vector2::new(1.0, 0.0), lpin);
        x0ps + g("servo_spring.x0prime") - u
    };
    assert!((length(0.0) - g("servo_spring.x0prime")).abs() < 1e-12);
    let energy = |b: f64| 0.5 * k * (free - length(b)).max(0.0).powi(2);
    let stroke = (length(bmax) - length(bmin)).abs();
    for i in 0..=100 {
        let b = bmin + (bmax - bmin) * i as f64 / 100.0;
        let kin = sp.kinematics(b);
        let l_mod = sp.length(kin.x);
        assert!(
            (l_mod - length(b)).abs() <= 1e-9 * stroke,
            "length {l_mod} vs {}",
            length(b)
        );
        let f = k * (free - l_mod).max(0.0);
        let t_mod = f * kin.dx;
        let h = 1e-6;
        let t_energy = -(energy(b + h) - energy(b - h)) / (2.0 * h);
        assert!(
            (t_mod - t_energy).abs() <= 1e-6 * t_energy.abs().max(1.0),
            "spring torque {t_mod} vs -dU/dbeta {t_energy}"
        );
        assert!(t_mod > 0.0, "the servo spring strokes up");
    }
}

#[test]
fn pumping_group_closed_form_and_per_piston_sum() {
    for z in [3usize, 5, 7, 9, 11] {
        let g = InlineGroup {
            z,
            r: 0.07,
            area: 7.85e-4,
            m: 0.25,
            a: 0.0,
            e: 0.0,
        };
        let w = 157.0;
        for bi in 0..10 {
            let beta = -0.3 + 0.07 * bi as f64;
            for pi in 0..37 {
                let phi = pi as f64 * 0.17;
                let closed =
                    0.5 * z as f64 * g.m * g.r * g.r * w * w * beta.tan() / beta.cos().powi(2);
                let (_, t_sum) = g.per_piston_inertia(beta, 0.0, phi, w, 0.0);
                let (_, t_cf) = g.inertia(beta, 0.0, phi, w, 0.0);
                let scale = closed.abs().max(1e-9 * g.m * g.r * g.r * w * w);
                assert!(
                    (t_sum - closed).abs() <= 1e-9 * scale,
                    "z={z} beta={beta} phi={phi}: {t_sum} vs {closed}"
                );
                assert!((t_cf - closed).abs() <= 1e-9 * scale);
            }
        }
    }
    // With offsets and swivel rate, the module's closed-form sum equals the per-piston sum.
    let g = InlineGroup {
        z: 9,
        r: 0.07,
        area: 7.85e-4,
        m: 0.25,
        a: 0.004,
        e: -0.003,
    };
    for &(b, db, phi) in &[(0.2, 1.5, 0.3), (-0.1, -3.0, 2.0), (0.33, 0.0, 5.0)] {
        let (j1, t1) = g.per_piston_inertia(b, db, phi, 140.0, 0.0);
        let (j2, t2) = g.inertia(b, db, phi, 140.0, 0.0);
        assert!(
            (j1 - j2).abs() < 1e-12 * j1.abs() && (t1 - t2).abs() < 1e-9 * t1.abs().max(1.0),
            "{j1} {j2} {t1} {t2}"
        );
        // the shaft's side: the closed form against the per-piston sum
        let (x1, s1) = g.per_piston_shaft_inertia(b, db, phi, 140.0, 25.0);
        let (x2, s2) = g.shaft_inertia(b, db, phi, 140.0, 25.0);
        let unit = g.m * g.r * g.r;
        assert!(
            (x1 - x2).abs() < 1e-12 * unit && (s1 - s2).abs() < 1e-9 * s1.abs().max(unit),
            "{x1} {x2} {s1} {s2}"
        );
    }
}

/// Exact piston position from the plane-line intersection, independent of the
/// module: the slipper plane through the foot point turned about the offset
/// swivel axis, intersected with the piston axis at radius y.
fn piston_position(beta: f64, y: f64, a: f64, e: f64) -> f64 {
    // plane: n . (q - c) = d0, n = (cos b, sin b), c = (a, e), d0 = -a
    let (s, c) = beta.sin_cos();
    // solve for x in c*(x - a) + s*(y - e) = -a
    a + (-a - s * (y - e)) / c
}

#[test]
fn pumping_group_matches_numerical_differentiation_under_moving_swivel() {
    let g = InlineGroup {
        z: 9,
        r: 0.07,
        area: 7.85e-4,
        m: 0.25,
        a: 0.003,
        e: 0.002,
    };
    let w = 150.0;
    let (b0, amp, om) = (0.15, 0.08, 60.0);
    let beta = |t: f64| b0 + amp * (om * t).sin();
    let dbeta = |t: f64| amp * om * (om * t).cos();
    let ddbeta = |t: f64| -amp * om * om * (om * t).sin();
    for k in 0..40 {
        let t = 0.0011 * k as f64;
        let phi = w * t;
        // generalized force from per-piston finite differences
        let h = 1e-5;
        let mut q = 0.0;
        for i in 0..g.z {
            let phi_i = |tt: f64| w * tt + std::f64::consts::TAU * i as f64 / g.z as f64;
            let s = |tt: f64| piston_position(beta(tt), g.r * phi_i(tt).cos(), g.a, g.e);
            let acc = (s(t + h) - 2.0 * s(t) + s(t - h)) / (h * h);
            let hb = 1e-6;
            let y = g.r * phi_i(t).cos();
            let ds_db = (piston_position(beta(t) + hb, y, g.a, g.e)
                - piston_position(beta(t) - hb, y, g.a, g.e))
                / (2.0 * hb);
            q -= g.m * acc * ds_db;
        }
        let (j, tq) = g.inertia(beta(t), dbeta(t), phi, w, 0.0);
        let model = tq - j * ddbeta(t);
        assert!(
            (model - q).abs() < 2e-4 * q.abs().max(1.0),
            "t={t}: model {model} vs numerical {q}"
        );
    }
}

#[test]
fn displacement_at_max_angle_matches_catalogue() {
    for f in machine_files() {
        let (d, res) = load(&f);
        let m = MachineModel::new(&d, Some(&res)).unwrap();
        let mach = m.machine().unwrap();
        let cat = si(&d, "machine.displacement_catalogue", "m3");
        let v = mach.group.displacement(mach.beta_max);
        assert!((v / cat - 1.0).abs() < 0.005, "{f}: {v} vs {cat}");
    }
}

/// Set variable `n` (Real, or Integer/Enumeration rounded down) to `x`.
pub(super) fn set(m: &mut MachineModel, n: &str, x: f64) {
    let v = m.registry().by_name(n).unwrap_or_else(|| panic!("no {n}"));
    let s = v.slot;
    if v.var_type == crate::registry::VarType::Real {
        m.values_mut().reals[s] = x;
    } else {
        m.values_mut().integers[s] = x as i32;
    }
}

/// The machine of description file `f`, not initialized.
pub(super) fn model(f: &str) -> MachineModel {
    let (d, res) = load(f);
    MachineModel::new(&d, Some(&res)).unwrap()
}

/// The machine of `f` with the values `set`, initialized.
pub(super) fn model_with(f: &str, set_values: &[(&str, f64)]) -> MachineModel {
    let mut m = model(f);
    for (n, x) in set_values {
        set(&mut m, n, *x);
    }
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    m
}

/// The initialization error of `f` with `n` set to `x`.
fn exit_error(f: &str, n: &str, x: f64) -> String {
    let mut m = model(f);
    set(&mut m, n, x);
    m.exit_initialization(&mut VecLogger::default())
        .unwrap_err()
        .0
}

/// Steps of 1 ms numbered `steps`; the range of variable `var` over them.
fn steps_range(
    m: &mut MachineModel,
    log: &mut VecLogger,
    steps: std::ops::Range<usize>,
    var: &str,
) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    for i in steps {
        m.do_step(i as f64 * 1e-3, 1e-3, log).unwrap();
        let x = get(m, var);
        lo = lo.min(x);
        hi = hi.max(x);
    }
    (lo, hi)
}

/// Inputs of the PVplus 360 at 157 rad/s, port A and case at 1 bar, port B
/// at `pb`, control pressure `pm` [Pa].
fn inputs_at(pb: f64, pm: f64) -> Inputs {
    Inputs {
        w: 157.0,
        pa: 1e5,
        pb,
        pcase: 1e5,
        p_meas: [pm, 0.0],
        ..Default::default()
    }
}

/// Bisection for the boundary where `above` turns false, in `n` halvings
/// of `[lo, hi]`; the last point where it held.
fn bisect(mut lo: f64, mut hi: f64, n: usize, above: impl Fn(f64) -> bool) -> f64 {
    for _ in 0..n {
        let mid = 0.5 * (lo + hi);
        if above(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

pub(super) fn get(m: &MachineModel, n: &str) -> f64 {
    m.values().reals[m.registry().by_name(n).unwrap().slot]
}

fn state(m: &MachineModel) -> i32 {
    m.values().integers[m.registry().by_name("swivel_state").unwrap().slot]
}

fn run(m: &mut MachineModel, t_end: f64, h: f64) {
    let mut t = 0.0;
    let mut log = VecLogger::default();
    while t < t_end - 1e-12 {
        m.do_step(t, h, &mut log).unwrap();
        t += h;
    }
}

fn held_balance(m: &MachineModel) {
    let active = get(m, "torque.active");
    let fr = get(m, "torque.friction");
    let stop = get(m, "torque.stop_reaction");
    let st = state(m);
    let stiction = get(m, "friction.stiction");
    assert!(st != 0, "swivel should be held");
    assert!(
        (fr + stop + active).abs() <= 1e-9 * active.abs().max(1.0),
        "held: reaction {stop} + friction {fr} != -active {active}"
    );
    assert!(
        fr.abs() <= stiction + 1e-9,
        "|friction| {fr} > stiction {stiction}"
    );
    assert!(get(m, "torque.resultant").abs() < 1e-9 * active.abs().max(1.0));
}

#[test]
fn no_control_pressure_servo_spring_strokes_to_max_stop() {
    let deg = DEG;
    let mut m = model_with(
        "pvplus_360.json",
        &[
            ("swivel.beta_start", 8.0 * deg),
            ("chamber_A.p_measured", 1e5),
            ("p_B", 1e5),
        ],
    );
    run(&mut m, 0.3, 1e-3);
    assert_eq!(state(&m), 3, "at max stop");
    assert!((get(&m, "swivel_angle") - 20.0 * deg).abs() < 1e-9);
    held_balance(&m);
    assert!(get(&m, "torque.stop_reaction") < 0.0);
    run(&mut m, 0.2, 1e-3);
    assert_eq!(state(&m), 3, "stays there");
}

#[test]
fn high_control_pressure_destrokes_to_min_stop() {
    let mut m = model_with(
        "pvplus_360.json",
        &[("chamber_A.p_measured", 150e5), ("p_B", 150e5)],
    );
    run(&mut m, 0.3, 1e-3);
    assert_eq!(state(&m), 2, "at min stop");
    assert!(get(&m, "swivel_angle").abs() < 1e-9);
    held_balance(&m);
    assert!(get(&m, "torque.stop_reaction") > 0.0);
}

#[test]
fn stick_holds_with_friction_within_stiction() {
    // Find a control pressure that balances the machine mid-stroke, then let
    // it come to rest there: it must stick with |friction| <= stiction.
    let deg = DEG;
    let base = [("swivel.beta_start", 10.0 * deg), ("p_B", 100e5)];
    let mut mach = model("pvplus_360.json").machine().unwrap().clone();
    // pulsation off: its ripple (hundreds of N.m at 100 bar) would break stiction
    mach.pulsation = PulsationMode::Off;
    // bisection on the active torque at 10 deg
    let lo = bisect(1e5, 100e5, 80, |pm| {
        mach.forces(&inputs_at(100e5, pm), 10.0 * deg, 0.0, 0.0, [0.0; 2])
            .active()
            > 0.0
    });
    let mut m = model_with(
        "pvplus_360.json",
        &[
            base[0],
            base[1],
            ("chamber_A.p_measured", lo + 0.3e5),
            ("module.pulsation", 1.0),
        ],
    );
    run(&mut m, 0.5, 1e-3);
    assert_eq!(
        state(&m),
        1,
        "stuck, angle {}",
        get(&m, "swivel_angle").to_degrees()
    );
    held_balance(&m);
}

#[test]
fn power_balance_in_pump_and_motor_operation() {
    for (pa, pb, w) in [
        (1e5, 250e5, 157.0),
        (250e5, 1e5, 157.0),
        (1e5, 250e5, -100.0),
        (1e5, 300e5, 0.0),
    ] {
        let mut m = model_with(
            "pvplus_360.json",
            &[
                ("p_A", pa),
                ("p_B", pb),
                ("shaft_speed", w),
                ("chamber_A.p_measured", 1e5),
            ],
        );
        run(&mut m, 0.02, 1e-3);
        let p_in = get(&m, "shaft_torque") * w
            + pa * get(&m, "Q_A")
            + pb * get(&m, "Q_B")
            + 1e5 * get(&m, "Q_case");
        let loss = get(&m, "power.loss");
        assert!(loss >= 0.0);
        assert!(
            (p_in - loss).abs() <= 1e-9 * (p_in.abs() + 1.0) + 1e-6,
            "pA {pa} pB {pb}: {p_in} vs {loss}"
        );
        if w != 0.0 && pa > pb {
            assert!(
                get(&m, "shaft_torque") * w < 0.0,
                "motoring gives shaft power out"
            );
        }
    }
}

/// PV 360 step response: control pressure step at t = 0.05 s (on both grids).
fn step_response(h: f64, rtol: f64) -> Vec<f64> {
    let mut m = model("pvplus_360.json");
    m.setup_experiment(Some(rtol), 0.0);
    let s = |m: &MachineModel, n: &str| m.registry().by_name(n).unwrap().slot;
    let (sp, sb) = (s(&m, "chamber_A.p_measured"), s(&m, "p_B"));
    m.values_mut().reals[sb] = 200e5;
    m.values_mut().reals[sp] = 30e5;
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    let mut out = Vec::new();
    let mut log = VecLogger::default();
    let n = (0.4 / h).round() as usize;
    let every = (1e-3 / h).round() as usize;
    for i in 0..n {
        let t = i as f64 * h;
        m.values_mut().reals[sp] = if t >= 0.05 - 1e-12 { 75e5 } else { 30e5 };
        if i % every == 0 {
            out.push(get(&m, "swivel_angle"));
        }
        m.do_step(t, h, &mut log).unwrap();
    }
    out
}

#[test]
fn step_response_independent_of_communication_step() {
    let reference = step_response(1e-3, 1e-10);
    let range = 20.0 * DEG;
    // it must actually move: a step response that stays put tests nothing
    let moved = reference.iter().cloned().fold(f64::MIN, f64::max)
        - reference.iter().cloned().fold(f64::MAX, f64::min);
    assert!(moved > 0.2 * range, "moved only {moved} rad");
    for h in [1e-4, 1e-3] {
        let r = step_response(h, 1e-6);
        let rms = (r
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            / r.len() as f64)
            .sqrt();
        assert!(rms < 1e-3 * range, "h = {h}: rms {rms} rad");
    }
}

#[test]
fn bad_machine_files_are_rejected_with_field_names() {
    let (d, res) = load("pvplus_360.json");
    let text = std::fs::read_to_string(repo().join("machines/pvplus_360.json")).unwrap();
    // chain that cannot reach
    let bad = text.replace("\"value\": 60,\n      \"unit\": \"mm\",\n      \"provenance\": \"assumed\",\n      \"note\": \"no CAD data; representative value\"\n    },\n    \"setting_piston_A.mass\"", "\"value\": 5,\n      \"unit\": \"mm\",\n      \"provenance\": \"assumed\"\n    },\n    \"setting_piston_A.mass\"");
    assert_ne!(bad, text, "test edit did not apply");
    let e = registry(&Description::parse(&bad).unwrap(), Some(&res))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("setting piston A mechanism") && e.contains("cannot be assembled"),
        "{e}"
    );
    // out of range and wrong unit
    let mut d2 = d.clone();
    d2.parameters.get_mut("swivel.beta_max").unwrap().value = serde_json::json!(80.0);
    d2.parameters.get_mut("fluid.rho").unwrap().unit = Some("psi".into());
    let e = registry(&d2, Some(&res)).unwrap_err().to_string();
    assert!(
        e.contains("parameters.swivel.beta_max") && e.contains("allowed"),
        "{e}"
    );
    assert!(
        e.contains("parameters.fluid.rho") && e.contains("psi"),
        "{e}"
    );
    // unknown parameter and module
    let mut d3 = d.clone();
    d3.parameters.insert(
        "servo_spring.kk".into(),
        d.parameters["servo_spring.k"].clone(),
    );
    d3.modules.insert("pumping_group".into(), "radial".into());
    let e = registry(&d3, Some(&res)).unwrap_err().to_string();
    assert!(
        e.contains("servo_spring.kk") && e.contains("modules.pumping_group"),
        "{e}"
    );
    // a replaced parameter name: the error names it and its replacement
    let mut d5 = d.clone();
    let k = d5.parameters.remove("fluid.K_oil").unwrap();
    d5.parameters
        .insert("chamber.bulk_modulus".into(), k.clone());
    d5.parameters.insert("chamber.p_knee".into(), k);
    let e = registry(&d5, Some(&res)).unwrap_err().to_string();
    assert!(
        e.contains("parameters.chamber.p_knee")
            && e.contains("fluid.air_ratio")
            && e.contains("parameters.chamber.bulk_modulus")
            && e.contains("fluid.K_oil"),
        "{e}"
    );
    // spring with negative length
    let mut d4 = d.clone();
    d4.parameters.get_mut("servo_spring.x0prime").unwrap().value = serde_json::json!(1.0);
    d4.parameters.get_mut("swivel.beta_min").unwrap().value = serde_json::json!(-3.0);
    let e = registry(&d4, Some(&res)).unwrap_err().to_string();
    assert!(e.contains("spring length"), "{e}");
}

#[test]
fn defaults_read_back_as_start_values() {
    let m = model_with("pvplus_360.json", &[]);
    for v in &m.registry().variables {
        if let (Some(crate::registry::Start::Real(x)), crate::registry::Causality::Parameter) =
            (&v.start, v.causality)
        {
            assert_eq!(m.values().reals[v.slot], *x, "{}", v.name);
        }
    }
}

#[test]
fn serialized_state_reproduces_the_run() {
    let mut a = model_with(
        "pvplus_360.json",
        &[("chamber_A.p_measured", 60e5), ("p_B", 200e5)],
    );
    run(&mut a, 0.05, 1e-3);
    let bytes = a.serialize_state();
    let mut b = model_with("pvplus_360.json", &[]);
    b.deserialize_state(&bytes).unwrap();
    let mut log = VecLogger::default();
    for i in 0..50 {
        let t = 0.05 + i as f64 * 1e-3;
        a.do_step(t, 1e-3, &mut log).unwrap();
        b.do_step(t, 1e-3, &mut log).unwrap();
    }
    assert_eq!(a.values(), b.values());
    assert!(b.deserialize_state(&bytes[..bytes.len() - 3]).is_err());
}

#[test]
fn body_point_rotation_direction() {
    // positive beta turns a point on the top of the plate towards +x
    let (p, _, _) = geometry::body_point([0.0, 0.1], 0.1);
    assert!(p[0] > 0.0);
}

#[test]
fn short_chain_cannot_assemble() {
    let c = ChainLink::new(0.11, 0.08, 0.12, 0.135, 0.005, 0.0, 0.35);
    assert!(!c.kinematics(0.0).valid);
    assert!(mechanism::check_range(&c, 0.0, 0.35, "x").is_err());
}

#[test]
fn direct_feedthrough_outputs_follow_inputs_without_a_step() {
    let mut m = model_with("pvplus_360.json", &[("p_B", 100e5)]);
    run(&mut m, 0.01, 1e-3);
    let q1 = get(&m, "Q_B");
    let s = m.registry().by_name("p_B").unwrap().slot;
    m.values_mut().reals[s] = 300e5;
    m.update_outputs(&mut VecLogger::default()).unwrap();
    let q2 = get(&m, "Q_B");
    // more leakage at higher pressure: less delivered (Q_B is flow into the machine)
    assert!(q2 > q1, "{q1} -> {q2}");
}

#[test]
fn valve_mode_owns_the_chamber_pressure() {
    // P->A open at 200 bar supply: the chamber fills and the pump destrokes;
    // then A->T open: the chamber drains to tank and the servo spring strokes
    // it back up. The chamber pressure stays between the release pressure
    // and the supply, apart from what the swivel's pulsation ripple pumps
    // into the chamber through the setting piston (the nearly undamped loop
    // of the setting circuit: measured 213 bar with the derived tables).
    let mut m = model_with(
        "pvplus_360.json",
        &[
            ("module.control_mode", 2.0),
            ("p_B", 200e5),
            ("valve.p_supply", 200e5),
            ("valve.area_PA", 2e-6),
            ("valve.p_tank", 1e5),
        ],
    );
    let mut log = VecLogger::default();
    let (pmin, pmax) = steps_range(&mut m, &mut log, 0..300, "chamber_A.pressure");
    assert_eq!(
        state(&m),
        2,
        "destroked to min stop, angle {}",
        get(&m, "swivel_angle").to_degrees()
    );
    assert!(
        get(&m, "chamber_A.pressure") > 150e5,
        "chamber near supply: {}",
        get(&m, "chamber_A.pressure")
    );
    assert!(get(&m, "valve.Q_supply") >= 0.0);
    let s_pa = m.registry().by_name("valve.area_PA").unwrap().slot;
    let s_at = m.registry().by_name("valve.area_AT").unwrap().slot;
    m.values_mut().reals[s_pa] = 0.0;
    m.values_mut().reals[s_at] = 2e-6;
    let (lo, hi) = steps_range(&mut m, &mut log, 300..800, "chamber_A.pressure");
    let (pmin, pmax) = (pmin.min(lo), pmax.max(hi));
    assert_eq!(
        state(&m),
        3,
        "back at max stop, angle {}",
        get(&m, "swivel_angle").to_degrees()
    );
    assert!(get(&m, "chamber_A.pressure") < 20e5);
    assert!(
        pmin > 0.0 && pmax < 1.1 * 200e5,
        "pressure range {pmin} .. {pmax}"
    );
}

#[test]
fn huge_step_is_discarded_not_hung() {
    let mut m = model_with(
        "pvplus_360.json",
        &[("p_B", 200e5), ("chamber_A.p_measured", 60e5)],
    );
    let mut log = VecLogger::default();
    let t0 = std::time::Instant::now();
    let r = m.do_step(0.0, 1e5, &mut log).unwrap();
    match r {
        StepOutcome::Discard {
            last_successful_time,
        } => {
            assert!(last_successful_time > 0.0 && last_successful_time < 1e5);
            assert!(get(&m, "swivel_angle").is_finite());
        }
        other => panic!("expected a discard, got {other:?}"),
    }
    assert!(
        log.0.iter().any(|(_, _, t)| t.contains("internal steps")),
        "{:?}",
        log.0
    );
    // bounded work: the budget, not the step, sets the time taken
    assert!(t0.elapsed().as_secs_f64() < 60.0);
}

#[test]
fn unusual_but_legal_inputs_run_with_warnings() {
    // reverse rotation of a unidirectional pump, inlet below atmospheric,
    // pressure above the rating, zero speed
    for (w, pa, pb) in [
        (-150.0, 1e5, 100e5),
        (157.0, 0.5e5, 100e5),
        (157.0, 1e5, 420e5),
        (0.0, 1e5, 100e5),
    ] {
        let mut m = model_with(
            "pvplus_360.json",
            &[
                ("shaft_speed", w),
                ("p_A", pa),
                ("p_B", pb),
                ("chamber_A.p_measured", 30e5),
            ],
        );
        let mut log = VecLogger::default();
        let mut warned = false;
        for i in 0..50 {
            let r = m.do_step(i as f64 * 1e-3, 1e-3, &mut log).unwrap();
            warned |= r == StepOutcome::Warning;
        }
        let expect_warning = w < 0.0 || pa < 0.8e5 || pb > 350e5;
        assert_eq!(warned, expect_warning, "w {w} pA {pa} pB {pb}: {:?}", log.0);
        for v in m.registry().outputs() {
            if v.var_type == crate::registry::VarType::Real {
                assert!(m.values().reals[v.slot].is_finite(), "{}", v.name);
            }
        }
    }
}

#[test]
fn end_stop_chatter_stays_bounded() {
    // Pulsation ripple around a near-zero mean torque at the max stop: the
    // swivel leaves and hits the stop repeatedly; it must never pass it.
    let deg = DEG;
    let mach = model("pvplus_360.json").machine().unwrap().clone();
    let mean_active = |pm: f64| {
        (0..360)
            .map(|k| {
                mach.forces(
                    &inputs_at(200e5, pm),
                    20.0 * deg,
                    0.0,
                    k as f64 * DEG,
                    [0.0; 2],
                )
                .active()
            })
            .sum::<f64>()
            / 360.0
    };
    let lo = bisect(1e5, 150e5, 60, |pm| mean_active(pm) > 0.0);
    let mut m = model_with(
        "pvplus_360.json",
        &[
            ("p_B", 200e5),
            ("chamber_A.p_measured", lo),
            ("friction.stiction", 0.0),
            ("friction.coulomb", 0.0),
            // the seal's viscous friction damps the ripple response off
            // the stop: off, so the swivel returns to it often
            ("setting_piston_A.seal_viscous", 0.0),
        ],
    );
    let mut log = VecLogger::default();
    let (bmin, bmax) = steps_range(&mut m, &mut log, 0..200, "swivel_angle");
    let contacts = log
        .0
        .iter()
        .filter(|(_, _, t)| t.contains("hits the max stop"))
        .count();
    assert!(
        contacts >= 5,
        "expected repeated stop contacts, got {contacts}"
    );
    assert!(
        bmax <= 20.0 * deg + crate::model::swivel::STOP_TOLERANCE,
        "passed the stop: {}",
        bmax.to_degrees()
    );
    assert!(bmin > 15.0 * deg);
}

#[test]
fn importer_parameters_that_break_the_mechanism_fail_initialization_clearly() {
    let e = exit_error("pvplus_360.json", "setting_piston_A.lchain", 0.005);
    assert!(
        e.contains("setting piston A mechanism") && e.contains("cannot be assembled"),
        "{e}"
    );
}

/// The PVplus 360 description with a second setting piston B: a chain link
/// mirrored below the swivel axis (it strokes up), fed by `pressure`.
fn two_piston_desc(pressure: &str, valve: bool) -> (Description, PathBuf) {
    let text = std::fs::read_to_string(repo().join("machines/pvplus_360.json")).unwrap();
    let mut j: serde_json::Value = serde_json::from_str(&text).unwrap();
    let m = j["modules"].as_object_mut().unwrap();
    m.insert("setting_piston_B".into(), "chain_link".into());
    m.insert("setting_piston_B_pressure".into(), pressure.into());
    if valve {
        m.insert("control_mode".into(), "valve".into());
    }
    let p = j["parameters"].as_object_mut().unwrap();
    let mm = |v: f64| serde_json::json!({"value": v, "unit": "mm", "provenance": "assumed"});
    for (n, v) in [
        ("Rswash", 110.0),
        ("dess", 80.0),
        ("dl2s", -120.0),
        ("Lact", -135.0),
        ("lchain", 60.0),
        ("d_control", 30.0),
    ] {
        p.insert(format!("setting_piston_B.{n}"), mm(v));
    }
    p.insert(
        "setting_piston_B.mass".into(),
        serde_json::json!({"value": 0.8, "unit": "kg", "provenance": "assumed"}),
    );
    if pressure == "chamber_B" {
        p.insert(
            "chamber_B.dead_volume".into(),
            serde_json::json!({"value": 40, "unit": "cm3", "provenance": "assumed"}),
        );
        p.insert(
            "chamber_B.leak_conductance".into(),
            serde_json::json!({"value": 0.0, "unit": "m3/(s.Pa)", "provenance": "assumed"}),
        );
        p.insert(
            "chamber_B.p_start".into(),
            serde_json::json!({"value": 1, "unit": "bar", "provenance": "assumed"}),
        );
    }
    (
        Description::parse(&j.to_string()).unwrap(),
        repo().join("machines/resources"),
    )
}

#[test]
fn second_setting_piston_under_system_pressure_adds_its_torque() {
    let (d, res) = two_piston_desc("port_B", false);
    let mut m = MachineModel::new(&d, Some(&res)).unwrap();
    set(&mut m, "p_B", 150e5);
    set(&mut m, "chamber_A.p_measured", 1e5);
    set(&mut m, "swivel.beta_start", 10.0 * DEG);
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    assert!(
        m.registry().by_name("chamber_B.p_measured").is_none(),
        "piston B has no chamber"
    );
    let mach = m.machine().unwrap().clone();
    assert_eq!(mach.pistons.len(), 2);
    let kb = mach.pistons[1].mechanism.kinematics(10.0 * DEG);
    let fb = get(&m, "setting_piston_B.force");
    let area = std::f64::consts::PI * 0.03f64.powi(2) / 4.0;
    assert!((fb - (150e5 - 1e5) * area).abs() < 1e-6 * fb, "force {fb}");
    // lower piston strokes up: positive torque = F dx/dbeta (at rest: no velocity term)
    assert!(kb.dx > 0.0);
    assert!((get(&m, "setting_piston_B.torque") - fb * kb.dx).abs() < 1e-9 * fb.abs());
    let sum = get(&m, "setting_piston_A.torque") + get(&m, "setting_piston_B.torque");
    assert!((get(&m, "torque.setting_piston") - sum).abs() < 1e-9 * sum.abs());
    run(&mut m, 0.3, 1e-3);
    assert_eq!(state(&m), 3, "system pressure on B strokes the pump up");
}

#[test]
fn two_setting_chambers_in_valve_mode_fill_and_drain_independently() {
    let (d, res) = two_piston_desc("chamber_B", true);
    let mut m = MachineModel::new(&d, Some(&res)).unwrap();
    set(&mut m, "p_B", 100e5);
    set(&mut m, "valve.p_supply", 100e5);
    set(&mut m, "swivel.beta_start", 10.0 * DEG);
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    // fill B (strokes up), keep A drained
    set(&mut m, "valve.area_PB", 2e-6);
    set(&mut m, "valve.area_AT", 2e-6);
    let mut log = VecLogger::default();
    steps_range(&mut m, &mut log, 0..300, "swivel_angle");
    assert_eq!(state(&m), 3, "B strokes up to the max stop");
    assert!(get(&m, "chamber_B.pressure") > 80e5 && get(&m, "chamber_A.pressure") < 10e5);
    // now the other way round
    set(&mut m, "valve.area_PB", 0.0);
    set(&mut m, "valve.area_BT", 2e-6);
    set(&mut m, "valve.area_AT", 0.0);
    set(&mut m, "valve.area_PA", 2e-6);
    steps_range(&mut m, &mut log, 300..700, "swivel_angle");
    assert_eq!(
        state(&m),
        2,
        "A destrokes to the min stop, angle {}",
        get(&m, "swivel_angle").to_degrees()
    );
    assert!(get(&m, "chamber_A.pressure") > 80e5 && get(&m, "chamber_B.pressure") < 10e5);
    assert!(get(&m, "valve.Q_supply").is_finite());
}

fn run_outputs(m: &mut MachineModel, changes: &[(&str, f64)], steps: usize) -> Vec<Vec<f64>> {
    let mut out = Vec::new();
    let mut log = VecLogger::default();
    for i in 0..steps {
        if i == 20 {
            for (n, x) in changes {
                set(m, n, *x);
            }
        }
        m.do_step(i as f64 * 1e-3, 1e-3, &mut log).unwrap();
        let names = [
            "swivel_angle",
            "Q_B",
            "shaft_torque",
            "torque.active",
            "setting_piston_A.position",
        ];
        out.push(names.iter().map(|n| get(m, n)).collect());
    }
    out
}

#[test]
fn generic_machine_set_to_a_machine_reproduces_it() {
    let (d, res) = load("pvplus_360.json");
    let mut a = MachineModel::new(&d, Some(&res)).unwrap();
    let (g, _) = load("generic.json");
    assert!(g.generic);
    let mut b = MachineModel::new(&g, Some(&res)).unwrap();
    // the generic FMU has every module's parameters, including piston B's
    assert!(b.registry().by_name("setting_piston_B.lchain").is_some());
    assert!(a.registry().by_name("setting_piston_B.lchain").is_none());
    a.exit_initialization(&mut VecLogger::default()).unwrap();
    b.exit_initialization(&mut VecLogger::default()).unwrap();
    let set = [("p_B", 200e5), ("chamber_A.p_measured", 64e5)];
    let ra = run_outputs(&mut a, &set, 200);
    let rb = run_outputs(&mut b, &set, 200);
    for (x, y) in ra.iter().zip(&rb) {
        for (p, q) in x.iter().zip(y) {
            assert!((p - q).abs() <= 1e-9 * p.abs().max(1e-6), "{p} vs {q}");
        }
    }
    // transformed to two setting pistons (B under system pressure) it
    // reproduces the machine built with that module choice
    let (d2, _) = two_piston_desc("port_B", false);
    let mut c = MachineModel::new(&d2, Some(&res)).unwrap();
    let mut g2 = MachineModel::new(&g, Some(&res)).unwrap();
    let e = |m: &MachineModel, n: &str| m.registry().by_name(n).unwrap().slot;
    let (sb, sbp) = (
        e(&g2, "module.setting_piston_B"),
        e(&g2, "module.setting_piston_B_pressure"),
    );
    g2.values_mut().integers[sb] = 2; // chain_link
    g2.values_mut().integers[sbp] = 2; // port_B
    let b_params: Vec<String> = c
        .registry()
        .variables
        .iter()
        .filter(|v| {
            v.name.starts_with("setting_piston_B.")
                && v.causality == crate::registry::Causality::Parameter
        })
        .map(|v| v.name.clone())
        .collect();
    assert!(b_params.len() >= 6);
    for n in &b_params {
        let v = c.values().reals[e(&c, n)];
        let s = e(&g2, n);
        g2.values_mut().reals[s] = v;
    }
    c.exit_initialization(&mut VecLogger::default()).unwrap();
    g2.exit_initialization(&mut VecLogger::default()).unwrap();
    assert_eq!(g2.machine().unwrap().pistons.len(), 2);
    let rc = run_outputs(&mut c, &set, 150);
    let rg = run_outputs(&mut g2, &set, 150);
    for (x, y) in rc.iter().zip(&rg) {
        for (p, q) in x.iter().zip(y) {
            assert!((p - q).abs() <= 1e-9 * p.abs().max(1e-6), "{p} vs {q}");
        }
    }
}

#[test]
fn module_choice_without_its_parameters_is_refused() {
    let e = exit_error("pvplus_360.json", "module.setting_piston_B", 2.0);
    assert!(
        e.contains("setting_piston_B.lchain") && e.contains("Generic"),
        "{e}"
    );
}

#[test]
fn every_pump_in_the_library_strokes_up_unpressurised_and_down_under_control_pressure() {
    for f in machine_files() {
        let mach = model(&f).machine().unwrap().clone();
        if mach.beta_min < 0.0 || mach.spring.is_none() {
            continue; // motors and pump-motors have no servo spring
        }
        let mid = 0.5 * (mach.beta_min + mach.beta_max);
        let mut up = model_with(
            &f,
            &[
                ("swivel.beta_start", mid),
                ("chamber_A.p_measured", 1e5),
                ("p_B", 1e5),
            ],
        );
        run(&mut up, 0.4, 1e-3);
        assert_eq!(
            state(&up),
            3,
            "{f}: unpressurised the servo spring strokes to the max stop"
        );
        held_balance(&up);
        let mut down = model_with(&f, &[("chamber_A.p_measured", 200e5), ("p_B", 200e5)]);
        run(&mut down, 0.4, 1e-3);
        assert_eq!(
            state(&down),
            2,
            "{f}: control pressure destrokes to the min stop, at {}",
            get(&down, "swivel_angle").to_degrees()
        );
        held_balance(&down);
        // power balance at the operating point
        let w = get(&down, "shaft_speed");
        let p_in = get(&down, "shaft_torque") * w
            + 1e5 * get(&down, "Q_A")
            + 200e5 * get(&down, "Q_B")
            + 1e5 * get(&down, "Q_case");
        // the swivel side at rest takes only the chambers' leakage (out at
        // case pressure, from the chambers' own outputs) and, in a bent-axis
        // group, the pistons' inertia ripple
        let leak: f64 = ["chamber_A.Q_leak", "chamber_B.Q_leak"]
            .iter()
            .filter(|n| down.registry().by_name(n).is_some())
            .map(|n| get(&down, n))
            .sum();
        let rest = p_in - get(&down, "power.loss") + 1e5 * leak;
        let bound = match down.machine().unwrap().group.kind() {
            "inline" => 1e-6,
            _ => 1e-3,
        };
        assert!(
            rest.abs() < bound * p_in.abs().max(1.0),
            "{f}: {rest} W of {p_in} W"
        );
    }
}

#[test]
fn c24_goes_over_centre_from_motor_to_pump_with_consistent_signs() {
    // Port A at 200 bar, shaft turning forwards: at positive angle the C24
    // motors (oil from A to B), over centre it pumps into A.
    let mut m = model_with(
        "c24_195.json",
        &[
            ("p_A", 200e5),
            ("p_B", 5e5),
            ("chamber_A.p_measured", 1e5),
            ("chamber_B.p_measured", 1e5),
        ],
    );
    let mut log = VecLogger::default();
    m.do_step(0.0, 1e-3, &mut log).unwrap();
    assert!(get(&m, "swivel_angle") > 0.6);
    let op = |m: &MachineModel| {
        m.values().integers[m.registry().by_name("operating_mode").unwrap().slot]
    };
    assert_eq!(op(&m), -1, "motor at +40 deg");
    assert!(
        get(&m, "Q_A") > 0.0 && get(&m, "shaft_torque") < 0.0,
        "motor: oil into A, torque out"
    );
    // pressurise chamber A: piston A pushes the yoke over centre
    let s = m.registry().by_name("chamber_A.p_measured").unwrap().slot;
    m.values_mut().reals[s] = 150e5;
    let (mut crossed_at, mut mx_seen) = (None, false);
    for i in 1..800 {
        let before = get(&m, "swivel_angle");
        m.do_step(i as f64 * 1e-3, 1e-3, &mut log).unwrap();
        let after = get(&m, "swivel_angle");
        if before > 0.0 && after <= 0.0 {
            crossed_at = Some(i);
        }
        mx_seen |= get(&m, "torque.Mx").abs() > 1.0;
    }
    assert!(crossed_at.is_some(), "crosses zero");
    assert!(mx_seen, "the ball-joint pistons load the yoke bearing (Mx)");
    assert!(
        get(&m, "swivel_angle") < -0.6,
        "ends on the pump side at {}",
        get(&m, "swivel_angle").to_degrees()
    );
    assert_eq!(op(&m), 1, "pump over centre");
    assert!(
        get(&m, "Q_A") < 0.0 && get(&m, "shaft_torque") > 0.0,
        "pump: oil out of A, torque in"
    );
    assert!(get(&m, "displacement") < 0.0);
    let p_in = get(&m, "shaft_torque") * get(&m, "shaft_speed")
        + 200e5 * get(&m, "Q_A")
        + 5e5 * get(&m, "Q_B")
        + 1e5 * get(&m, "Q_case");
    // at rest on the stop the swivel side takes the chambers' leakage (out
    // at case pressure) and the bent-axis pistons' inertia ripple
    let leak = get(&m, "chamber_A.Q_leak") + get(&m, "chamber_B.Q_leak");
    let rest = p_in - get(&m, "power.loss") + 1e5 * leak;
    assert!(rest.abs() < 1e-3 * p_in.abs(), "{rest} W of {p_in} W");
    assert!(log
        .0
        .iter()
        .any(|(_, _, t)| t.contains("operating as pump")));
}

#[test]
fn bent_axis_motors_stroke_between_their_stops() {
    for f in [
        "v14_110.json",
        "v14_160.json",
        "v12_060.json",
        "v12_080.json",
    ] {
        // motoring: reverse shaft speed with port B at system pressure
        let mut up = model_with(
            f,
            &[
                ("shaft_speed", -150.0),
                ("p_B", 200e5),
                ("chamber_A.p_measured", 1e5),
                ("swivel.beta_start", 20.0 * DEG),
            ],
        );
        run(&mut up, 0.3, 1e-3);
        assert_eq!(state(&up), 3, "{f}: the system-pressure face strokes up");
        held_balance(&up);
        assert_eq!(
            up.values().integers[up.registry().by_name("operating_mode").unwrap().slot],
            -1,
            "{f} motors"
        );
        let mut down = model_with(
            f,
            &[
                ("shaft_speed", -150.0),
                ("p_B", 200e5),
                ("chamber_A.p_measured", 200e5),
            ],
        );
        run(&mut down, 0.3, 1e-3);
        assert_eq!(
            state(&down),
            2,
            "{f}: control pressure sets the min displacement"
        );
        assert!((get(&down, "swivel_angle") - 6.5 * DEG).abs() < 1e-9);
    }
}

/// The Generic machine set to each library machine's modules, parameters and
/// pulsation tables reproduces that machine.
#[test]
fn generic_machine_reproduces_every_library_machine() {
    let (g, res) = load("generic.json");
    let mut compared = 0;
    for f in machine_files() {
        if f == "generic.json" {
            continue;
        }
        let (d, _) = load(&f);
        let mut a = MachineModel::new(&d, Some(&res)).unwrap();
        let mut b = MachineModel::new(&g, Some(&res)).unwrap();
        for v in a.registry().variables.clone() {
            if v.causality != crate::registry::Causality::Parameter {
                continue;
            }
            let w = b
                .registry()
                .by_name(&v.name)
                .unwrap_or_else(|| panic!("Generic lacks {} of {f}", v.name))
                .clone();
            match v.var_type.store() {
                Store::Real => b.values_mut().reals[w.slot] = a.values().reals[v.slot],
                Store::Integer => b.values_mut().integers[w.slot] = a.values().integers[v.slot],
                Store::String => {
                    b.values_mut().strings[w.slot] = a.values().strings[v.slot].clone()
                }
                Store::Boolean => b.values_mut().booleans[w.slot] = a.values().booleans[v.slot],
            }
        }
        // the default choice of slots the machine does not list
        for s in SLOTS {
            let name = format!("module.{}", s.key);
            if let (Some(va), Some(vb)) = (
                a.registry().by_name(&name).cloned(),
                b.registry().by_name(&name).cloned(),
            ) {
                b.values_mut().integers[vb.slot] = a.values().integers[va.slot];
            }
        }
        a.exit_initialization(&mut VecLogger::default()).unwrap();
        b.exit_initialization(&mut VecLogger::default())
            .unwrap_or_else(|e| panic!("{f}: {}", e.0));
        let set = [("p_B", 150e5), ("p_A", 3e5), ("chamber_A.p_measured", 40e5)];
        let ra = run_outputs(&mut a, &set, 60);
        let rb = run_outputs(&mut b, &set, 60);
        for (x, y) in ra.iter().zip(&rb) {
            for (p, q) in x.iter().zip(y) {
                assert!((p - q).abs() <= 1e-9 * p.abs().max(1e-6), "{f}: {p} vs {q}");
            }
        }
        compared += 1;
    }
    assert!(compared >= 28);
}

#[test]
fn serialized_states_with_bad_values_are_rejected() {
    let m = model_with("pvplus_360.json", &[]);
    let good = m.serialize_state();
    let mut n = model_with("pvplus_360.json", &[]);
    n.deserialize_state(&good).unwrap();
    // find the bytes of swivel.J (first Real parameter values follow the header)
    let j = m.values().reals[m.registry().by_name("swivel.J").unwrap().slot];
    let pat = j.to_le_bytes();
    let pos = good
        .windows(8)
        .position(|w| w == pat)
        .expect("swivel.J in the state");
    for bad in [f64::NAN, -5.0, f64::INFINITY] {
        let mut b = good.clone();
        b[pos..pos + 8].copy_from_slice(&bad.to_le_bytes());
        let e = n.deserialize_state(&b).unwrap_err();
        assert!(e.0.contains("swivel.J"), "{}", e.0);
    }
}

#[test]
fn drained_chamber_pressure_is_never_negative() {
    let mut m = model_with(
        "pvplus_360.json",
        &[
            ("module.control_mode", 2.0),
            ("p_B", 200e5),
            ("valve.p_tank", 0.0),
        ],
    );
    let s = m.registry().by_name("valve.area_AT").unwrap().slot;
    m.values_mut().reals[s] = 5e-6;
    let mut log = VecLogger::default();
    for i in 0..400 {
        m.do_step(i as f64 * 1e-3, 1e-3, &mut log).unwrap();
        assert!(
            get(&m, "chamber_A.pressure") >= 0.0,
            "step {i}: {}",
            get(&m, "chamber_A.pressure")
        );
    }
}

#[test]
fn lubrication_orifice_drains_the_chamber_by_the_orifice_law() {
    // measured-pressure mode holds the chamber pressure: the reported leak
    // is the laminar leakage plus the orifice law at the lubrication area
    let d = 0.8e-3;
    let m = model_with(
        "pvplus_360.json",
        &[
            ("chamber_A.p_measured", 120e5),
            ("p_case", 2e5),
            ("chamber_A.lubrication_d", d),
        ],
    );
    let g = m
        .registry()
        .by_name("chamber_A.leak_conductance")
        .unwrap()
        .slot;
    let g = m.values().reals[g];
    let dp = 118e5;
    let a = std::f64::consts::PI * d * d / 4.0;
    let expect = g * dp + crate::model::chamber::orifice_flow(a, dp, 0.7, 870.0, 0.2e5);
    assert!((get(&m, "chamber_A.Q_leak") / expect - 1.0).abs() < 1e-12);
    // valve mode: a larger lubrication orifice makes the pump stroke back
    // faster when the chamber is vented only through it (setting time study)
    let settle = |d: f64| {
        let mut m = model_with(
            "pvplus_360.json",
            &[
                ("module.control_mode", 2.0),
                ("p_B", 100e5),
                ("valve.p_supply", 100e5),
                ("chamber_A.p_start", 100e5),
                ("swivel.beta_start", 0.0),
                ("chamber_A.lubrication_d", d),
            ],
        );
        let mut log = VecLogger::default();
        for i in 0..4000 {
            m.do_step(i as f64 * 1e-3, 1e-3, &mut log).unwrap();
            if state(&m) == 3 {
                return i;
            }
        }
        4000
    };
    let (slow, fast) = (settle(0.5e-3), settle(1.0e-3));
    assert!(
        fast < slow && fast < 4000,
        "setting time {slow} ms vs {fast} ms"
    );
}
