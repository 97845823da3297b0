//! Tests of the component framework and of each component's physics:
//! closed forms, conservation (energy balances) and independent checks.

use std::path::PathBuf;

use super::accumulator::Accumulator;
use super::angle_controller::AngleController;
use super::d1fb::D1fb;
use super::framework::{Component, ComponentModel, ParamValues};
use super::hp::Hp;
use super::mmc::Mmc;
use super::orifice::Orifice;
use super::prime_mover::PrimeMover;
use super::relief_valve::ReliefValve;
use super::rotary_load::RotaryLoad;
use super::volume::Volume;
use crate::description::Description;
use crate::model::chamber::orifice_flow;
use crate::registry::{Causality, Store};
use crate::slave::{NullLogger, SimModel, StepOutcome, VecLogger};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

pub(super) fn desc(file: &str) -> Description {
    let p = repo().join("machines").join(file);
    Description::parse(&std::fs::read_to_string(&p).unwrap()).unwrap()
}

/// The component descriptions in the library, sorted by file name.
pub(crate) fn component_files() -> Vec<(String, Description)> {
    let mut v: Vec<(String, Description)> = std::fs::read_dir(repo().join("machines"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.ends_with(".json"))
        .map(|n| {
            let d = desc(&n);
            (n, d)
        })
        .filter(|(_, d)| super::KINDS.contains(&d.kind.as_str()))
        .collect();
    v.sort_by(|a, b| a.0.cmp(&b.0));
    v
}

pub(super) fn set<C: Component>(m: &mut ComponentModel<C>, name: &str, x: f64) {
    let v = m
        .registry()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .clone();
    match v.var_type.store() {
        Store::Real => m.values_mut().reals[v.slot] = x,
        Store::Integer => m.values_mut().integers[v.slot] = x as i32,
        _ => panic!("{name} is not numeric"),
    }
}

pub(super) fn get(m: &(impl SimModel + ?Sized), name: &str) -> f64 {
    let v = m
        .registry()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"));
    m.values().reals[v.slot]
}

/// A component model from a library description, parameters and input
/// start values set, initialized.
pub(super) fn model<C: Component>(file: &str, values: &[(&str, f64)]) -> ComponentModel<C> {
    let mut m = ComponentModel::<C>::new(&desc(file)).unwrap();
    m.setup_experiment(Some(1e-8), 0.0);
    for (n, x) in values {
        set(&mut m, n, *x);
    }
    m.exit_initialization(&mut NullLogger).unwrap();
    m
}

/// Step to `t_end` with communication step `h`, inputs held; returns the
/// sample times and the given outputs after every step (and at the start).
pub(super) fn run<C: Component>(
    m: &mut ComponentModel<C>,
    t0: f64,
    t_end: f64,
    h: f64,
    outs: &[&str],
) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = ((t_end - t0) / h).round() as usize;
    let mut ts = vec![t0];
    let mut ys = vec![outs.iter().map(|o| get(m, o)).collect::<Vec<_>>()];
    for k in 0..n {
        let t = t0 + k as f64 * h;
        let r = m.do_step(t, h, &mut NullLogger).unwrap();
        assert!(
            !matches!(r, StepOutcome::Discard { .. }),
            "step discarded at {t}"
        );
        ts.push(t + h);
        ys.push(outs.iter().map(|o| get(m, o)).collect());
    }
    (ts, ys)
}

/// Trapezoidal integral of column `i`.
pub(super) fn trapz(ts: &[f64], ys: &[Vec<f64>], i: usize) -> f64 {
    ts.windows(2)
        .zip(ys.windows(2))
        .map(|(t, y)| 0.5 * (t[1] - t[0]) * (y[0][i] + y[1][i]))
        .sum()
}

/// Change of column `i` over a run: last sample minus first.
pub(super) fn change(ys: &[Vec<f64>], i: usize) -> f64 {
    ys.last().unwrap()[i] - ys[0][i]
}

/// Energy balance of a transient [J]: the work put in equals the energy
/// lost plus the change of the stored energy, within 1e-3 of the work in.
pub(super) fn assert_energy_balance(w_in: f64, w_loss: f64, de: f64) {
    assert!(
        (w_in - w_loss - de).abs() < 1e-3 * w_in,
        "in {w_in} J, loss {w_loss} J, stored {de} J"
    );
}

// ------------------------------------------------------------- framework

#[test]
fn every_component_description_builds_steps_and_documents() {
    let files = component_files();
    let kinds: Vec<&str> = files.iter().map(|(_, d)| d.kind.as_str()).collect();
    for k in super::KINDS {
        assert!(
            kinds.contains(k),
            "no description in machines/ for kind {k}"
        );
    }
    for (f, d) in &files {
        let reg = super::registry(d, None).unwrap_or_else(|e| panic!("{f}: {e}"));
        for v in &reg.variables {
            // the FMU's own setting (not data) has no provenance
            if v.causality == Causality::Parameter && v.name != crate::registry::INPUT_RANGE {
                assert!(v.provenance.is_some(), "{f}: {} has no provenance", v.name);
                assert!(v.start.is_some(), "{f}: {} has no start value", v.name);
            }
        }
        let mut m = super::instantiate(d, None).unwrap();
        m.setup_experiment(None, 0.0);
        m.exit_initialization(&mut NullLogger).unwrap();
        for k in 0..20 {
            m.do_step(k as f64 * 1e-3, 1e-3, &mut NullLogger).unwrap();
        }
        for v in reg.outputs() {
            let x = m.values().reals[v.slot];
            assert!(x.is_finite(), "{f}: output {} = {x}", v.name);
        }
        let html = super::documentation_html(d, None).unwrap();
        assert!(html.contains("Equations"), "{f}");
    }
}

#[test]
fn description_sets_input_start_values_and_names_unknown_entries() {
    let reg = super::registry(&desc("orifice.json"), None).unwrap();
    let a = reg.by_name("area").unwrap();
    assert_eq!(a.causality, Causality::Input);
    assert_eq!(a.start, Some(crate::registry::Start::Real(100e-6)));
    let mmc = super::registry(&desc("mmc.json"), None).unwrap();
    assert_eq!(
        mmc.by_name("p_ref").unwrap().start,
        Some(crate::registry::Start::Real(200e5))
    );
    let bad = Description::parse(
        r#"{"kind":"orifice","model_identifier":"X","parameters":{
            "orifice.Cd":{"value":0.7,"provenance":"assumed"},
            "fluid.rho":{"value":870,"unit":"kg/m3","provenance":"assumed"},
            "orifice.cd_typo":{"value":1,"provenance":"assumed"},
            "area":{"value":-1,"unit":"mm2","provenance":"assumed"}}}"#,
    )
    .unwrap();
    let e = super::registry(&bad, None).unwrap_err().to_string();
    assert!(e.contains("orifice.cd_typo"), "{e}");
    assert!(
        e.contains("parameters.area") && e.contains("out of range"),
        "{e}"
    );
    let unknown = Description::parse(r#"{"kind":"valve_x","model_identifier":"X"}"#).unwrap();
    let e = super::registry(&unknown, None).unwrap_err().to_string();
    assert!(e.contains("valve_x") && e.contains("controller_mmc"), "{e}");
}

#[test]
fn state_serializes_restores_and_resets() {
    let mut a = model::<Mmc>("mmc.json", &[("p_sys", 150e5)]);
    set(&mut a, "p_sys", 205e5);
    run(&mut a, 0.0, 5e-3, 1e-4, &[]);
    let bytes = a.serialize_state();
    let snap = a.snapshot();
    let mut b = model::<Mmc>("mmc.json", &[]);
    b.deserialize_state(&bytes).unwrap();
    let mut c = model::<Mmc>("mmc.json", &[]);
    c.restore(snap.as_ref()).unwrap();
    let (_, ya) = run(
        &mut a,
        5e-3,
        1e-2,
        1e-4,
        &["spool.position", "valve.area_PA"],
    );
    let (_, yb) = run(
        &mut b,
        5e-3,
        1e-2,
        1e-4,
        &["spool.position", "valve.area_PA"],
    );
    let (_, yc) = run(
        &mut c,
        5e-3,
        1e-2,
        1e-4,
        &["spool.position", "valve.area_PA"],
    );
    assert_eq!(ya, yb, "deserialized state continues identically");
    assert_eq!(ya, yc, "restored snapshot continues identically");
    // foreign bytes are refused
    let v = model::<Volume>("volume.json", &[]);
    assert!(b.deserialize_state(&v.serialize_state()).is_err());
    assert!(b.deserialize_state(&bytes[..bytes.len() - 3]).is_err());
    // a state whose values break the declared ranges is refused, naming them
    let mass = get(&a, "spool.mass");
    let pos = bytes
        .windows(8)
        .position(|w| w == mass.to_le_bytes())
        .expect("spool.mass in the state");
    let mut bad = bytes.clone();
    bad[pos..pos + 8].copy_from_slice(&(-1.0f64).to_le_bytes());
    let e = b.deserialize_state(&bad).unwrap_err();
    assert!(e.0.contains("spool.mass"), "{}", e.0);
    // reset: start values and the initial state
    a.reset();
    assert_eq!(get(&a, "p_sys"), 1e5);
    assert_eq!(get(&a, "p_ref"), 200e5);
    assert_eq!(get(&a, "spool.velocity"), 0.0);
}

// ---------------------------------------------------------------- volume

#[test]
fn volume_energy_is_the_integral_of_p_dv() {
    let m = model::<Volume>("volume.json", &[]);
    let v = m.component().unwrap().clone();
    for p in [2e4, 5e4, 1e5, 3e5, 1e6, 2e7, 3e7] {
        let d = 1e-4 * p;
        let de = (v.energy(p + d) - v.energy(p - d)) / (2.0 * d);
        let exact = v.v * p / v.k_eff(p);
        assert!(
            (de / exact - 1.0).abs() < 1e-6,
            "p = {p}: dE/dp {de} vs V p/K_eff {exact}"
        );
    }
    // high pressure: V p^2 / 2K plus the isothermal air's r0 p0 ln(p/p_r)
    let (p, f) = (300e5, &v.fluid);
    let ideal = v.v * (p * p / (2.0 * f.k_oil) + f.r0 * f.p0 * (p / f.p_release).ln() / f.n);
    assert!((v.energy(p) / ideal - 1.0).abs() < 1e-3);
    assert_eq!(v.energy(v.fluid.p_release), 0.0);
    // with a void: -p_release V_void, continuous at the release pressure
    let z = v.fluid.p_release - 1e3;
    assert_eq!(v.energy(z), -v.fluid.p_release * v.void_volume(z));
}

#[test]
fn volume_pressure_rise_and_energy_balance_under_constant_inflow() {
    let q = 2e-3; // 120 L/min into 10 L
    let mut m = model::<Volume>(
        "volume.json",
        &[
            ("volume.p_start", 50e5),
            ("fluid.air_ratio", 0.0),
            ("Q_in_1", 3e-3),
            ("Q_in_3", -1e-3),
        ],
    );
    let vol = m.component().unwrap().clone();
    let (ts, ys) = run(
        &mut m,
        0.0,
        0.1,
        1e-4,
        &["pressure", "power.in", "energy.stored", "Q_net"],
    );
    assert!(
        (ys[5][3] - q).abs() < 1e-15,
        "Q_net is the sum of the port flows"
    );
    // without air K_eff = K_oil: dp/dt = K Q / V
    let p_end = ys.last().unwrap()[0];
    let ideal = 50e5 + vol.fluid.k_oil * q / vol.v * 0.1;
    assert!((p_end / ideal - 1.0).abs() < 1e-6, "{p_end} vs {ideal}");
    // energy: int p Q dt = E(end) - E(start)
    let w_in = trapz(&ts, &ys, 1);
    let de = change(&ys, 2);
    assert!(
        (w_in / de - 1.0).abs() < 1e-5,
        "work in {w_in} J vs stored {de} J"
    );
}

// --------------------------------------------------------------- orifice

#[test]
fn orifice_follows_the_orifice_law_and_dissipates() {
    let mut m = model::<Orifice>("orifice.json", &[]);
    let o = m.component().unwrap().clone();
    for (p1, p2, a) in [
        (200e5, 1e5, 1e-4),
        (1e5, 150e5, 2e-5),
        (10.0e5, 9.99e5, 5e-5),
        (3e5, 3e5, 1e-4),
    ] {
        set(&mut m, "p_1", p1);
        set(&mut m, "p_2", p2);
        set(&mut m, "area", a);
        m.update_outputs(&mut NullLogger).unwrap();
        let q = get(&m, "Q");
        assert_eq!(q, orifice_flow(a, p1 - p2, o.cd, o.rho, o.dp_t));
        assert!(get(&m, "power.loss") >= 0.0);
        assert_eq!(get(&m, "power.loss"), q * (p1 - p2));
        if (p1 - p2).abs() > 1e6 {
            let turb = o.cd * a * (2.0 * (p1 - p2).abs() / o.rho).sqrt() * (p1 - p2).signum();
            assert!((q / turb - 1.0).abs() < 1e-4, "{q} vs {turb}");
        }
    }
}

// ------------------------------------------------------------------- MMC

// ------------------------------------------------------ other components

#[test]
fn relief_valve_opens_above_cracking_with_its_lag() {
    let mut m = model::<ReliefValve>("relief_valve.json", &[("p_1", 300e5)]);
    assert_eq!(get(&m, "Q"), 0.0);
    let r = m.component().unwrap().clone();
    set(&mut m, "p_1", 360e5);
    let (_, ys) = run(&mut m, 0.0, 0.02, 1e-4, &["opening", "Q", "power.loss"]);
    let s_static = (359e5 - r.p_crack) / r.dp_full;
    // first-order lag: 1 - exp(-t/tau) after one time constant
    let k_tau = (r.tau / 1e-4).round() as usize;
    assert!(
        (ys[k_tau][0] / s_static - (1.0 - (-1f64).exp())).abs() < 1e-3,
        "{}",
        ys[k_tau][0]
    );
    let last = ys.last().unwrap();
    assert!((last[0] - s_static).abs() < 1e-4);
    let q = orifice_flow(last[0] * r.area_max, 359e5, r.cd, r.rho, r.dp_t);
    assert!((last[1] - q).abs() < 1e-12);
    assert!(last[2] > 0.0);
}

#[test]
fn accumulator_gas_is_polytropic_and_its_energy_is_int_p_dv() {
    let m = model::<Accumulator>("accumulator.json", &[]);
    let a = m.component().unwrap().clone();
    for p in [140e5, 200e5, 300e5] {
        let vg = a.v0 - a.v_oil(p);
        assert!((p * vg.powf(a.n) / (a.p0 * a.v0.powf(a.n)) - 1.0).abs() < 1e-12);
        let d = 1e-4 * p;
        let de = (a.gas_energy(p + d) - a.gas_energy(p - d)) / (2.0 * d);
        assert!((de / (p * a.dv_oil(p)) - 1.0).abs() < 1e-6);
    }
    assert_eq!(a.v_oil(100e5), 0.0);
    // charging: energy balance through the model
    let mut m = model::<Accumulator>("accumulator.json", &[("Q_in_1", 2e-3)]);
    let (ts, ys) = run(
        &mut m,
        0.0,
        1.0,
        1e-3,
        &["power.in", "energy.stored", "pressure", "V_oil"],
    );
    let last = ys.last().unwrap();
    assert!(
        last[2] > a.p0,
        "charged above the precharge: {} bar",
        last[2] * 1e-5
    );
    let w_in = trapz(&ts, &ys, 0);
    assert!(
        (w_in / (last[1] - ys[0][1]) - 1.0).abs() < 1e-3,
        "{w_in} vs {}",
        last[1]
    );
    // the oil taken up is the flow integral (less the port compression)
    assert!((last[3] / 2e-3 - 1.0).abs() < 0.02, "{}", last[3]);
}

#[test]
fn rotary_load_spin_down_dissipates_its_kinetic_energy() {
    let mut m = model::<RotaryLoad>("rotary_load.json", &[("load.speed_start", 150.0)]);
    let (ts, ys) = run(
        &mut m,
        0.0,
        2.0,
        1e-3,
        &["energy.stored", "power.loss", "speed"],
    );
    let e0 = ys[0][0];
    assert!((e0 - 0.5 * 5.0 * 150.0f64.powi(2)).abs() < 1e-9);
    let lost = trapz(&ts, &ys, 1);
    let de = e0 - ys.last().unwrap()[0];
    assert!(de > 0.0 && (lost / de - 1.0).abs() < 1e-4, "{lost} vs {de}");
    assert!(ys.last().unwrap()[2] < 150.0);
}

#[test]
fn prime_mover_integrates_the_delivered_energy() {
    let w = 150.0;
    let mut m = model::<PrimeMover>(
        "prime_mover.json",
        &[
            ("drive.speed_start", w),
            ("speed_set", w),
            ("torque_load", 800.0),
        ],
    );
    run(&mut m, 0.0, 0.5, 1e-3, &[]);
    assert!((get(&m, "energy.delivered") - 800.0 * w * 0.5).abs() < 1e-6 * 800.0 * w);
    assert!((get(&m, "speed") - w).abs() < 1e-9);
    assert_eq!(get(&m, "power.shaft"), 800.0 * w);
}

#[test]
fn params_missing_from_a_component_read_as_nan() {
    let reg = super::registry(&desc("volume.json"), None).unwrap();
    let values = reg.start_values();
    let p = ParamValues::new(&reg, &values);
    assert!(p.get("no.such").is_nan());
    assert_eq!(p.get("volume.V"), 10e-3);
}

// ------------------------------------------- events through the framework

/// A ball falling onto a floor, restitution e: exercises `events` and
/// `on_event` of the framework (the controllers with end stops or
/// stick-slip use them).
#[derive(Debug, Clone)]
struct Ball {
    e: f64,
}

impl Component for Ball {
    const KIND: &'static str = "test_ball";
    fn params() -> Vec<crate::params::ParamSpec> {
        vec![crate::params::ParamSpec::new("ball.e", "1", "ball", "restitution").range(0.0, 1.0)]
    }
    fn inputs() -> Vec<crate::registry::VarSpec> {
        vec![crate::registry::VarSpec::real_input(
            "g",
            crate::units::u("1"),
            9.81,
        )]
    }
    fn outputs() -> Vec<crate::registry::VarSpec> {
        vec![crate::registry::VarSpec::real_output(
            "height",
            crate::units::u("m"),
        )]
    }
    fn n_states() -> usize {
        2
    }
    fn equations_html() -> String {
        "<h2>Equations</h2>".into()
    }
    fn build(p: &ParamValues) -> Result<Self, String> {
        Ok(Ball { e: p.get("ball.e") })
    }
    fn init(&self, _u: &[f64], x: &mut [f64]) {
        x[0] = 1.0;
        x[1] = 0.0;
    }
    fn rhs(&self, u: &[f64], x: &[f64], dx: &mut [f64]) {
        dx[0] = x[1];
        dx[1] = -u[0];
    }
    fn outputs_at(&self, _u: &[f64], x: &[f64], y: &mut [f64]) {
        y[0] = x[0];
    }
    fn state_scale(&self, _i: usize) -> f64 {
        1.0
    }
    fn events(&self, _u: &[f64], x: &[f64], g: &mut [f64; crate::sim::NEVENT]) -> usize {
        g[0] = -x[0];
        1
    }
    fn on_event(&self, _k: usize, _u: &[f64], x: &mut [f64], _t: f64) -> Option<String> {
        x[0] = 0.0;
        x[1] *= -self.e;
        Some(format!("bounce at {:.4} m/s", x[1]))
    }
}

#[test]
fn framework_locates_events_and_applies_their_handler() {
    let d = Description::parse(
        r#"{"kind":"test_ball","model_identifier":"Ball","parameters":{"ball.e":{"value":0.5,"provenance":"assumed"}}}"#,
    )
    .unwrap();
    let mut m = ComponentModel::<Ball>::new(&d).unwrap();
    m.setup_experiment(Some(1e-9), 0.0);
    m.exit_initialization(&mut NullLogger).unwrap();
    let mut log = VecLogger::default();
    // first impact at t1 = sqrt(2/g); apex after it (e v)^2 / 2g = e^2 * 1 m
    let t1 = (2.0 / 9.81f64).sqrt();
    let v1 = 9.81 * t1;
    let mut apex: f64 = 0.0;
    for k in 0..100 {
        m.do_step(k as f64 * 1e-2, 1e-2, &mut log).unwrap();
        if (k as f64 + 1.0) * 1e-2 > t1 + 0.05
            && (k as f64 + 1.0) * 1e-2 < t1 + 0.5 * v1 / 9.81 * 2.0
        {
            apex = apex.max(m.state()[0]);
        }
        assert!(m.state()[0] >= -1e-9, "through the floor at step {k}");
    }
    let bounce = log
        .0
        .iter()
        .find(|(_, _, s)| s.contains("bounce"))
        .expect("event logged");
    let t_logged: f64 = bounce.2[4..bounce.2.find(" s:").unwrap()]
        .trim()
        .parse()
        .unwrap();
    assert!(
        (t_logged - t1).abs() < 1e-6,
        "impact at {t_logged} s, expected {t1} s"
    );
    assert!(
        (apex - 0.25).abs() < 2e-3,
        "apex after the bounce {apex} m, expected 0.25 m"
    );
}

// ------------------------------------------------------------------- D1FB

/// Q_A of a D1FB settled at `command`, inputs `p_P, p_T, p_A, p_B` [Pa].
fn d1fb_settled(m: &mut ComponentModel<D1fb>, command: f64, p: [f64; 4]) -> f64 {
    set(m, "command", command);
    for (n, x) in ["p_P", "p_T", "p_A", "p_B"].iter().zip(p) {
        set(m, n, x);
    }
    run(m, 0.0, 0.3, 1e-3, &[]);
    assert!(get(m, "spool.velocity").abs() < 1e-9, "settled");
    get(m, "Q_A")
}

#[test]
fn d1fb_flow_vs_command_is_monotonic_with_the_configured_overlap() {
    // 5 bar across each metering edge (below the E01H limit's first point)
    let p = [11e5, 1e5, 6e5, 6e5];
    let q_nom = 20e-3 / 60.0;
    for shape in [1.0, 2.0] {
        for ctype in [1.0, 2.0] {
            for overlap in [0.0, 0.3e-3, -0.1e-3] {
                let mut m = model::<D1fb>(
                    "d1fb.json",
                    &[
                        ("metering.hole_shape", shape),
                        ("command.type", ctype),
                        ("metering.overlap", overlap),
                    ],
                );
                let c = m.component().unwrap().clone();
                let case = format!("shape {shape}, type {ctype}, overlap {overlap}");
                // threshold from the data alone (independent of the model's
                // own opening_threshold)
                let dead = if ctype == 2.0 { 0.05 } else { 0.0 };
                let th = dead + (1.0 - dead) * (overlap / (overlap + c.hole_size)).max(0.0);
                assert!(
                    (get(&m, "command.opening_threshold") - th).abs() < 1e-12,
                    "{case}"
                );
                let leak = 2e-14 * 5e5;
                let cmds: Vec<f64> = (0..=80).map(|k| -1.0 + k as f64 / 40.0).collect();
                let qs: Vec<f64> = cmds.iter().map(|&s| d1fb_settled(&mut m, s, p)).collect();
                for w in qs.windows(2) {
                    assert!(w[1] >= w[0] - 1e-15, "{case}: not monotonic {w:?}");
                }
                for (&s, &q) in cmds.iter().zip(&qs) {
                    if overlap >= 0.0 && s.abs() < th - 1e-9 {
                        // closed: only the clearance leakage of both lands
                        assert!(q.abs() <= 2.0 * leak * 1.001, "{case}: s {s} q {q}");
                    }
                    if s > th + 0.02 {
                        assert!(q > 10.0 * leak, "{case}: s {s} opened: {q}");
                    }
                    if shape == 2.0 && overlap >= 0.0 && s >= th {
                        // square holes: area linear in the opening
                        let lin = q_nom * (s - th) / (1.0 - th);
                        assert!(
                            (q - lin).abs() < 2e-3 * q_nom,
                            "{case}: s {s}: {q} vs {lin}"
                        );
                    }
                }
                // full command: the nominal flow (turbulent law, 5 bar/5 bar)
                let q1 = *qs.last().unwrap();
                assert!((q1 / q_nom - 1.0).abs() < 2e-3, "{case}: {q1} vs {q_nom}");
                // symmetric: full negative command sends A to tank at 5 bar
                assert!((qs[0] / q_nom + 1.0).abs() < 2e-3, "{case}: {}", qs[0]);
                if overlap < 0.0 {
                    // underlap: at centre all four edges pass flow
                    d1fb_settled(&mut m, 0.0, p);
                    assert!(get(&m, "Q_P") > 10.0 * leak, "{case}: underlap");
                }
            }
        }
    }
}

#[test]
fn d1fb_flow_follows_the_square_root_law_and_saturates_at_the_e01h_limit() {
    let mut m = model::<D1fb>("d1fb.json", &[]);
    let q_nom = 20e-3 / 60.0;
    // the E01H table as written in machines/d1fb.json, converted here
    let dp_tab = [10e5, 25e5, 50e5, 100e5, 200e5, 350e5];
    let q_tab = [30.0, 40.0, 45.0, 42.0, 36.0, 30.0].map(|q| q * 1e-3 / 60.0);
    let table = |dp: f64| {
        if dp < dp_tab[0] {
            return f64::INFINITY;
        }
        for i in 1..6 {
            if dp <= dp_tab[i] {
                return q_tab[i - 1]
                    + (q_tab[i] - q_tab[i - 1]) * (dp - dp_tab[i - 1])
                        / (dp_tab[i] - dp_tab[i - 1]);
            }
        }
        q_tab[5]
    };
    let (mut limited, mut free) = (0, 0);
    for k in 0..=120 {
        let dp = 2e5 * 1.05f64.powi(k);
        if dp > 400e5 {
            break;
        }
        // one edge: P->A at full command, A held at tank pressure
        let q = d1fb_settled(&mut m, 1.0, [1e5 + dp, 1e5, 1e5, 1e5]);
        let sqrt_law = q_nom * (dp / 5e5).sqrt();
        let expect = sqrt_law.min(table(dp));
        assert!(
            (q / expect - 1.0).abs() < 3e-3,
            "dp {:.2} bar: {q} vs {expect}",
            dp * 1e-5
        );
        // never above the limit (the clearance leakage comes on top)
        assert!(
            q - 2e-14 * dp <= table(dp) * (1.0 + 1e-9),
            "dp {dp}: {q} above the limit"
        );
        if table(dp) < sqrt_law {
            limited += 1;
        } else {
            free += 1;
            if dp < 12e5 {
                assert!(
                    (q / sqrt_law - 1.0).abs() < 3e-3,
                    "square root around 5 bar"
                );
            }
        }
    }
    assert!(
        limited > 10 && free > 10,
        "both regimes crossed: {limited} {free}"
    );
}

#[test]
fn d1fb_spool_answers_a_step_as_its_second_order_closed_form() {
    let mut m = model::<D1fb>("d1fb.json", &[("command.type", 1.0)]);
    let c = m.component().unwrap().clone();
    set(&mut m, "command", 0.6);
    let (ts, ys) = run(&mut m, 0.0, 0.1, 1e-4, &["spool.position"]);
    let (w, z) = (c.omega, c.zeta);
    let wd = w * (1.0 - z * z).sqrt();
    let xt = 0.6 * c.stroke;
    for (t, y) in ts.iter().zip(&ys) {
        let x = xt
            * (1.0
                - (-z * w * t).exp()
                    * ((wd * t).cos() + z / (1.0 - z * z).sqrt() * (wd * t).sin()));
        assert!((y[0] - x).abs() < 1e-5 * c.stroke, "t {t}: {} vs {x}", y[0]);
    }
}

#[test]
fn d1fb_bad_table_and_hole_shape_are_named() {
    let mut d = desc("d1fb.json");
    d.parameters.get_mut("flow_limit.dp_3").unwrap().value = serde_json::json!(20.0);
    let e = super::registry(&d, None).unwrap_err().to_string();
    assert!(
        e.contains("flow_limit.dp_3") && e.contains("increase"),
        "{e}"
    );
    let mut d = desc("d1fb.json");
    d.parameters.get_mut("metering.overlap").unwrap().value = serde_json::json!(-1.9);
    d.parameters.get_mut("flow.Q_nom").unwrap().value = serde_json::json!(1.0);
    let e = super::registry(&d, None).unwrap_err().to_string();
    assert!(e.contains("metering.overlap"), "{e}");
}

// --------------------------------------------------------------------- HP

#[test]
fn hp_spool_null_follows_the_threshold_and_range_force_balance() {
    for (p_th, p_range) in [(15e5, 25e5), (10e5, 40e5)] {
        let m = model::<Hp>(
            "hp.json",
            &[("control.p_threshold", p_th), ("control.p_range", p_range)],
        );
        let c = m.component().unwrap().clone();
        let a_x = std::f64::consts::PI * 8e-3 * 8e-3 / 4.0;
        let s_p = 53.902e-3;
        assert!((get(&m, "feedback.preload") - p_th * a_x).abs() < 1e-9);
        assert!((get(&m, "feedback.k") - p_range * a_x / (0.2 * s_p)).abs() < 1e-6);
        for f in [0.0, 0.25, 0.5, 1.0] {
            let x_p = f * s_p;
            // the pilot pressure that holds the spool at its null there
            let p_null = 1e5 + p_th + f * p_range;
            let u = [p_null, 200e5, 1e5, 80e5, x_p];
            assert!(c.equilibrium(&u).abs() < 1e-9, "null at f = {f}");
            assert!((c.piston_target(&u) - x_p).abs() < 1e-12);
            // 1 mm of piston beyond: the lever pushes the spool r * 1 mm back
            let u2 = [p_null, 200e5, 1e5, 80e5, x_p + 1e-3];
            assert!((c.equilibrium(&u2) + 0.2e-3).abs() < 1e-9);
            let (pa, at) = c.areas_geo(c.equilibrium(&u2));
            assert!(pa == 0.0 && (at - 5e-3 * (0.2e-3 - 0.02e-3)).abs() < 1e-12);
        }
    }
}

#[test]
fn hp_spool_energy_balance_in_a_transient() {
    let mut m = model::<Hp>("hp.json", &[("p_pilot", 10e5), ("x_piston", 0.02)]);
    set(&mut m, "p_pilot", 60e5);
    let (ts, ys) = run(
        &mut m,
        0.0,
        0.05,
        2e-7,
        &[
            "force.pilot",
            "spool.velocity",
            "power.loss",
            "energy.stored",
            "spool.position",
        ],
    );
    let p_in: Vec<Vec<f64>> = ys.iter().map(|y| vec![y[0] * y[1]]).collect();
    let w_in = trapz(&ts, &p_in, 0);
    assert!(w_in > 1e-3, "{w_in}");
    assert_energy_balance(w_in, trapz(&ts, &ys, 2), change(&ys, 3));
    // it went to the P->A stop region (pilot far above the null)
    assert!(ys.last().unwrap()[4] > 0.99e-3);
}

#[test]
fn hp_piston_stroke_is_the_v14_110_setting_piston_stroke() {
    let d = desc("v14_110.json");
    let mut machine =
        crate::models::instantiate(&d, Some(&repo().join("machines").join("resources"))).unwrap();
    machine.setup_experiment(None, 0.0);
    machine.exit_initialization(&mut NullLogger).unwrap();
    let stroke = get(&*machine, "setting_piston_A.stroke");
    let hp = model::<Hp>("hp.json", &[]);
    assert!(
        (hp.component().unwrap().piston_stroke - stroke).abs() < 1e-6,
        "hp.json feedback.piston_stroke {} mm, V14-110 {} mm",
        hp.component().unwrap().piston_stroke * 1e3,
        stroke * 1e3
    );
}

// -------------------------------------------------------- angle controller

#[test]
fn angle_controller_pi_law_clamp_and_anti_windup() {
    let deg = std::f64::consts::PI / 180.0;
    // small error: unsaturated, the integral ramps at kp e / ti
    let mut m = model::<AngleController>(
        "angle_controller.json",
        &[("angle_set", 10.0 * deg), ("angle", 9.0 * deg)],
    );
    let (kp, ti) = (8.0, 0.1);
    let e = 1.0 * deg;
    // direction -1: a positive error asks for a negative command
    assert!((get(&m, "command") + kp * e).abs() < 1e-12);
    run(&mut m, 0.0, 0.02, 1e-3, &[]);
    let i = get(&m, "command.integral");
    assert!((i - kp * e * 0.02 / ti).abs() < 1e-9, "{i}");
    assert!((get(&m, "command") + kp * e + i).abs() < 1e-9);
    // large error: clamped, and the integral does not wind up
    let mut m = model::<AngleController>(
        "angle_controller.json",
        &[("angle_set", -10.0 * deg), ("angle", 40.0 * deg)],
    );
    run(&mut m, 0.0, 0.5, 1e-3, &[]);
    assert_eq!(get(&m, "command"), 1.0);
    assert!(
        get(&m, "command.integral").abs() < 1e-12,
        "held while clamped"
    );
    // error gone: the output is the (zero) integral, no windup kick
    set(&mut m, "angle", -10.0 * deg);
    run(&mut m, 0.5, 0.51, 1e-3, &[]);
    assert!(get(&m, "command").abs() < 1e-12);
}

#[test]
fn volume_outflow_inputs_subtract_as_inflows_with_the_sign_changed() {
    let q = 2e-3;
    let mut a = model::<Volume>("volume.json", &[("Q_in_1", -q), ("Q_in_2", 0.5 * q)]);
    let mut b = model::<Volume>("volume.json", &[("Q_out_1", q), ("Q_out_4", -0.5 * q)]);
    let (_, ya) = run(&mut a, 0.0, 0.02, 1e-3, &["pressure", "Q_net"]);
    let (_, yb) = run(&mut b, 0.0, 0.02, 1e-3, &["pressure", "Q_net"]);
    assert_eq!(ya, yb);
    assert!((ya[0][1] + 0.5 * q).abs() < 1e-15);
    let mut c = model::<Accumulator>("accumulator.json", &[("Q_in_1", q), ("Q_out_1", q)]);
    let p0 = get(&c, "pressure");
    run(&mut c, 0.0, 0.02, 1e-3, &[]);
    assert_eq!(
        get(&c, "pressure"),
        p0,
        "balanced in and out flows hold the pressure"
    );
}
