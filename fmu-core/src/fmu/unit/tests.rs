//! Unit FMUs against references that do not use the unit's wiring code
//! (`layout`, `circuit`): a hand-written circuit of the same parts in the
//! same monolithic solver, and the co-simulated pair of separate FMUs.

use std::path::{Path, PathBuf};

use crate::components::mmc::Mmc;
use crate::components::{Component, ComponentModel};
use crate::description::Description;
use crate::fmu::machine::MachineModel;
use crate::fmu::unit::inline::inline_parts;
use crate::fmu::unit::UnitModel;
use crate::model::machine::Inputs;
use crate::sim::coupled::{Circuit, CoupledFlows, CoupledSolver, MachineView};
use crate::slave::{NullLogger, SimModel};

fn machines() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../machines")
}

/// The unit description `file` (in machines/units) with its parts inlined.
pub(crate) fn unit_description(file: &str) -> (Description, PathBuf) {
    let path = machines().join("units").join(file);
    let bytes = std::fs::read(&path).unwrap();
    let i = inline_parts(&path, bytes).unwrap();
    let d = Description::parse(std::str::from_utf8(&i.bytes).unwrap()).unwrap();
    (d, i.machine_resources.unwrap())
}

fn set(m: &mut dyn SimModel, name: &str, v: f64) {
    let s = m
        .registry()
        .by_name(name)
        .unwrap_or_else(|| panic!("{name}"))
        .slot;
    m.values_mut().reals[s] = v;
}

fn get(m: &dyn SimModel, name: &str) -> f64 {
    m.values().reals[m
        .registry()
        .by_name(name)
        .unwrap_or_else(|| panic!("{name}"))
        .slot]
}

/// Outlet pressure of the test [Pa]: below the setting (200 bar absolute
/// with the 1 bar drain), a step above it at 0.05 s and back below at
/// 0.15 s; both at communication points of every step tested.
fn p_outlet(t: f64) -> f64 {
    if t < 0.05 - 1e-12 {
        190e5
    } else if t < 0.15 - 1e-12 {
        206e5
    } else {
        195e5
    }
}

const STOP: f64 = 0.3;
const SAMPLE: f64 = 0.01;

/// The PVplus 360 in valve mode (mean pulsation) with an MMC, written out
/// by hand: the MMC reads the held outlet pressure and the chamber
/// pressure, its areas go to the machine.
struct PvMmc {
    mmc: Mmc,
    p_b: f64,
    p_ref: f64,
    p_tank: f64,
}

impl PvMmc {
    fn u(&self, p_a: f64) -> [f64; 4] {
        [self.p_b, self.p_ref, self.p_tank, p_a]
    }
}

impl Circuit for PvMmc {
    fn dim(&self) -> usize {
        Mmc::n_states()
    }
    fn machine_inputs(&self, _k: usize, base: &Inputs, x: &[f64], v: &[MachineView]) -> Inputs {
        let mut y = [0.0; Mmc::N_OUTPUTS];
        self.mmc.outputs_at(&self.u(v[0].p_chamber[0]), x, &mut y);
        let mut inp = *base;
        inp.a_p[0] = y[0];
        inp.a_t[0] = y[1];
        inp
    }
    fn rhs(&self, x: &[f64], f: &[CoupledFlows], dx: &mut [f64]) {
        self.mmc.rhs(&self.u(f[0].view.p_chamber[0]), x, dx);
    }
    fn atol(&self, i: usize, rtol: f64) -> f64 {
        rtol * self.mmc.state_scale(i)
    }
}

/// The pump of the unit, built by itself from its own description file.
fn pump(rtol: f64, p_b: f64) -> MachineModel {
    let mut d = crate::reference::study::description_of(&machines(), "PVplus_360")
        .unwrap()
        .0;
    d.modules.insert("control_mode".into(), "valve".into());
    d.modules.insert("pulsation".into(), "mean".into());
    let mut m = MachineModel::new(&d, Some(&machines().join("resources"))).unwrap();
    m.setup_experiment(Some(rtol), 0.0);
    for (n, v) in [
        ("p_B", p_b),
        ("valve.p_supply", p_b),
        ("p_A", 1e5),
        ("p_case", 1e5),
        ("valve.p_tank", 1e5),
    ] {
        set(&mut m, n, v);
    }
    m
}

fn mmc_model(p_b: f64, p_chamber: f64) -> ComponentModel<Mmc> {
    let d = crate::reference::study::description_of(&machines(), "MMC")
        .unwrap()
        .0;
    let mut c = ComponentModel::<Mmc>::new(&d).unwrap();
    for (n, v) in [
        ("p_sys", p_b),
        ("p_ref", 200e5),
        ("p_tank", 1e5),
        ("p_A", p_chamber),
    ] {
        set(&mut c, n, v);
    }
    c
}

/// Swivel angle every `SAMPLE` s of the hand-written monolithic system at
/// relative tolerance 1e-9 (the reference).
fn reference() -> Vec<f64> {
    let mut m = pump(1e-9, p_outlet(0.0));
    m.exit_initialization(&mut NullLogger).unwrap();
    let mut c = mmc_model(p_outlet(0.0), get(&m, "chamber_A.pressure"));
    c.setup_experiment(Some(1e-9), 0.0);
    c.exit_initialization(&mut NullLogger).unwrap();
    let mut circuit = PvMmc {
        mmc: c.component().unwrap().clone(),
        p_b: 0.0,
        p_ref: 200e5,
        p_tank: 1e5,
    };
    let mut x = c.state().to_vec();
    let mut solver = CoupledSolver::new(1e-9);
    let h = 5e-4;
    let mut out = Vec::new();
    let n = (STOP / h).round() as usize;
    for k in 0..n {
        let t = k as f64 * h;
        circuit.p_b = p_outlet(t);
        set(&mut m, "p_B", circuit.p_b);
        set(&mut m, "valve.p_supply", circuit.p_b);
        solver
            .step(&mut [&mut m], t, h, &circuit, &mut x, &mut NullLogger)
            .unwrap();
        if (k + 1) % ((SAMPLE / h).round() as usize) == 0 {
            out.push(get(&m, "swivel_angle"));
        }
    }
    out
}

/// Swivel angle every `SAMPLE` s of the unit FMU at communication step `h`.
fn unit_run(h: f64) -> Vec<f64> {
    let (d, res) = unit_description("pvplus_360_mmc.json");
    let mut u = UnitModel::new(&d, Some(&res)).unwrap();
    u.setup_experiment(None, 0.0);
    set(&mut u, "p_B", p_outlet(0.0));
    u.exit_initialization(&mut NullLogger).unwrap();
    let n = (STOP / h).round() as usize;
    let every = (SAMPLE / h).round() as usize;
    let mut out = Vec::new();
    for k in 0..n {
        let t = k as f64 * h;
        set(&mut u, "p_B", p_outlet(t));
        u.do_step(t, h, &mut NullLogger).unwrap();
        if (k + 1) % every == 0 {
            out.push(get(&u, "pump.swivel_angle"));
        }
    }
    out
}

/// The pump FMU and the MMC FMU co-simulated (Jacobi: each reads the
/// other's outputs of the last communication point).
fn cosim_run(h: f64) -> Vec<f64> {
    let mut m = pump(1e-6, p_outlet(0.0));
    m.exit_initialization(&mut NullLogger).unwrap();
    let mut c = mmc_model(p_outlet(0.0), get(&m, "chamber_A.pressure"));
    c.exit_initialization(&mut NullLogger).unwrap();
    let n = (STOP / h).round() as usize;
    let every = (SAMPLE / h).round() as usize;
    let mut out = Vec::new();
    for k in 0..n {
        let t = k as f64 * h;
        let p = p_outlet(t);
        let (a_pa, a_at, p_ch) = (
            get(&c, "valve.area_PA"),
            get(&c, "valve.area_AT"),
            get(&m, "chamber_A.pressure"),
        );
        for (nm, v) in [
            ("p_B", p),
            ("valve.p_supply", p),
            ("valve.area_PA", a_pa),
            ("valve.area_AT", a_at),
        ] {
            set(&mut m, nm, v);
        }
        set(&mut c, "p_sys", p);
        set(&mut c, "p_A", p_ch);
        m.do_step(t, h, &mut NullLogger).unwrap();
        c.do_step(t, h, &mut NullLogger).unwrap();
        if (k + 1) % every == 0 {
            out.push(get(&m, "swivel_angle"));
        }
    }
    out
}

fn rms(a: &[f64], b: &[f64]) -> f64 {
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
}

/// The unit FMU follows the hand-written monolithic system within 1e-3 of
/// the swivel range (largest deviation at the samples) at every
/// communication step from 5e-5 to 1e-2 s; the co-simulated pair's error
/// at the same steps is printed beside it.
#[test]
fn unit_matches_the_monolithic_reference_at_every_step() {
    let r = reference();
    let m = pump(1e-6, 190e5);
    let range = get(&m, "swivel.beta_max") - get(&m, "swivel.beta_min");
    // the test moves the pump: from full stroke towards zero and back
    let (lo, hi) = r
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(
        hi - lo > 0.3 * range,
        "the test does not move the swivel: {lo}..{hi}"
    );
    eprintln!("comm step [s] | unit: max error / range | co-simulated pair: max error / range, RMS / range");
    for h in [5e-5, 1e-4, 1e-3, 1e-2] {
        let u = unit_run(h);
        let c = cosim_run(h);
        let max = |v: &[f64]| {
            v.iter()
                .zip(&r)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
                / range
        };
        eprintln!(
            "{h:>9.0e} | {:.2e} | {:.2e}, {:.2e}",
            max(&u),
            max(&c),
            rms(&c, &r) / range
        );
        assert!(
            max(&u) <= 1e-3,
            "unit at h = {h}: max error {:.3e} of the range",
            max(&u)
        );
    }
}

/// The unit at communication step `h`, with `inputs(t)` set before each
/// step; `record` sampled every `every` steps.
fn run_unit(
    file: &str,
    params: &[(&str, f64)],
    h: f64,
    stop: f64,
    every: usize,
    inputs: &dyn Fn(f64) -> Vec<(&'static str, f64)>,
    record: &str,
) -> Vec<f64> {
    let (d, res) = unit_description(file);
    let mut u = UnitModel::new(&d, Some(&res)).unwrap();
    u.setup_experiment(None, 0.0);
    for (n, v) in params {
        set(&mut u, n, *v);
    }
    for (n, v) in inputs(0.0) {
        set(&mut u, n, v);
    }
    u.exit_initialization(&mut NullLogger).unwrap();
    let mut out = Vec::new();
    for k in 0..(stop / h).round() as usize {
        let t = k as f64 * h;
        for (n, v) in inputs(t) {
            set(&mut u, n, v);
        }
        u.do_step(t, h, &mut NullLogger).unwrap();
        if (k + 1) % every == 0 {
            out.push(get(&u, record));
        }
    }
    out
}

/// The C24-195 unit reproduces the monolithic reference of the system
/// study `c24_over_centre` (its D1FB and angle controller written out by
/// hand in `reference/c24.rs`) through the over-centre swing, within 1e-3
/// of the swivel range at communication steps 1e-4 and 1e-3 s.
#[test]
fn c24_unit_reproduces_the_over_centre_reference() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let stop = 0.4;
    let r = crate::reference::c24_over_centre(&root, 1e-3, Some(stop), 1e-8).unwrap();
    // row k of the reference is at t = k·1e-3 s (row 0: the start); the
    // unit records the end of each step
    let beta_r: Vec<f64> = r.iter().skip(1).map(|row| row[1]).collect();
    let set_point = |t: f64| {
        vec![(
            "angle_set",
            if t < 0.05 - 1e-12 {
                40f64.to_radians()
            } else {
                -10f64.to_radians()
            },
        )]
    };
    let params = [("c24.swivel.beta_start", 40f64.to_radians())];
    let range = 80f64.to_radians();
    assert!(
        beta_r[0] > 0.6 && beta_r[beta_r.len() - 1] < 0.0,
        "the reference goes over centre"
    );
    for h in [1e-4f64, 1e-3] {
        let every = (1e-3 / h).round() as usize;
        let b = run_unit(
            "c24_195_d1fb.json",
            &params,
            h,
            stop,
            every,
            &set_point,
            "c24.swivel_angle",
        );
        let err = b
            .iter()
            .zip(&beta_r)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "C24 unit at h = {h:.0e}: max |beta - beta_ref| = {:.2e} rad = {:.2e} of 80 deg",
            err,
            err / range
        );
        assert!(err / range <= 1e-3, "h = {h}: {err}");
    }
}

/// The V14-110 unit holds the HP's static characteristic: at rest the
/// setting piston stands where the HP's own calculated target puts it
/// (`hp.control.piston_target`, from the threshold and the modulating
/// range), within 2 % of the stroke, at pilot pressures below, inside and
/// above the modulating range.
#[test]
fn v14_unit_settles_on_the_hp_characteristic() {
    for dp in [5e5, 25e5, 32e5, 60e5] {
        let (d, res) = unit_description("v14_110_hp.json");
        let mut u = UnitModel::new(&d, Some(&res)).unwrap();
        u.setup_experiment(None, 0.0);
        set(&mut u, "p_pilot", dp);
        u.exit_initialization(&mut NullLogger).unwrap();
        let h = 1e-3;
        for k in 0..2000 {
            u.do_step(k as f64 * h, h, &mut NullLogger).unwrap();
        }
        let (x, target) = (
            get(&u, "motor.setting_piston_A.position"),
            get(&u, "hp.control.piston_target"),
        );
        let stroke = get(&u, "motor.setting_piston_A.stroke");
        eprintln!(
            "p_pilot {:.0} bar: piston {:.2} mm, target {:.2} mm (stroke {:.1} mm)",
            dp / 1e5,
            x * 1e3,
            target * 1e3,
            stroke * 1e3
        );
        assert!(
            (x - target).abs() <= 0.02 * stroke,
            "p_pilot {dp}: {x} against {target}"
        );
    }
}

/// The committed unit files are what `fmu-export unit-files` writes from
/// the library (the sizing rule applied to each size).
#[test]
fn unit_files_are_up_to_date() {
    for (path, text) in crate::fmu::unit::sizing::library_unit_files(&machines()).unwrap() {
        let have = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            have == text,
            "{} differs: run `fmu-export unit-files`",
            path.display()
        );
    }
}

/// The sizing rule: the scaled metering of a smaller size equals the
/// reference value times the ratio of the setting piston swept volumes,
/// computed here from the two machines' parameter sheets (d_control) and
/// their calculated strokes.
#[test]
fn controller_metering_scales_with_the_setting_piston_volume() {
    let (d16, _) = unit_description("pvplus_016_mmc.json");
    let u16 = UnitModel::new(&d16, Some(&machines().join("resources"))).unwrap();
    let (d360, _) = unit_description("pvplus_360_mmc.json");
    let u360 = UnitModel::new(&d360, Some(&machines().join("resources"))).unwrap();
    let vol = |u: &UnitModel| {
        let d = get(u, "pump.setting_piston_A.d_control");
        std::f64::consts::PI / 4.0 * d * d * get(u, "pump.setting_piston_A.stroke")
    };
    let r = vol(&u16) / vol(&u360);
    assert!(r > 0.01 && r < 0.5, "{r}");
    for n in ["mmc.metering.w_PA", "mmc.metering.area_max"] {
        assert!((get(&u16, n) / get(&u360, n) / r - 1.0).abs() < 1e-9, "{n}");
    }
    // the spool and springs are the same: the same static characteristic
    for n in [
        "mmc.control.regulation_offset",
        "mmc.control.p_band",
        "mmc.spool.x_control",
    ] {
        assert_eq!(get(&u16, n), get(&u360, n), "{n}");
    }
}

/// A unit description written in the test: the PVplus 360 with `parts`
/// and `connections` given as JSON.
fn custom_unit(
    parts: &str,
    connections: &str,
    inputs: &str,
) -> Result<crate::registry::Registry, String> {
    let text = format!(
        r#"{{"kind": "unit", "model_identifier": "T", "parts": {parts}, "connections": {connections}, "inputs": {inputs}}}"#
    );
    let path = machines().join("units").join("test.json");
    let i = inline_parts(&path, text.into_bytes())?;
    let d = Description::parse(std::str::from_utf8(&i.bytes).unwrap())?;
    crate::fmu::unit::assemble(&d, i.machine_resources.as_deref())
        .map(|a| a.registry)
        .map_err(|e| e.to_string())
}

/// A direct feed-through loop between two parts is refused at build time,
/// with the loop spelt out.
#[test]
fn a_feed_through_loop_is_a_build_error() {
    let e = custom_unit(
        r#"{"pump": {"model": "PVplus_360"}, "a": {"model": "AngleController"}, "b": {"model": "AngleController"}}"#,
        r#"["a.command -> b.angle", "b.command -> a.angle"]"#,
        "{}",
    )
    .unwrap_err();
    assert!(
        e.contains("feed-through loop") && e.contains("a.command") && e.contains("b.command"),
        "{e}"
    );
}

/// A controller feeding the machine may not read what the machine computes
/// from its inputs (the port flows): refused with the reason.
#[test]
fn a_controller_feeding_the_machine_from_its_flows_is_refused() {
    let e = custom_unit(
        r#"{"pump": {"model": "PVplus_360", "modules": {"control_mode": "valve"}}, "o": {"model": "Orifice"}}"#,
        r#"["pump.Q_B -> o.p_1", "o.Q -> pump.valve.area_PA"]"#,
        "{}",
    );
    let e = e.unwrap_err();
    assert!(
        e.contains("pump.Q_B") && e.contains("after the machine's inputs"),
        "{e}"
    );
    let e = custom_unit(
        r#"{"pump": {"model": "PVplus_360"}}"#,
        r#"["pump.Q_B -> pump.p_A"]"#,
        "{}",
    )
    .unwrap_err();
    assert!(e.contains("feeds itself"), "{e}");
    let e = custom_unit(
        r#"{"pump": {"model": "PVplus_360"}, "m": {"model": "MMC"}}"#,
        r#"["m.valve.area_PX -> pump.valve.area_PA"]"#,
        "{}",
    )
    .unwrap_err();
    assert!(
        e.contains("has no variable 'valve.area_PX'") && e.contains("valve.area_PA"),
        "{e}"
    );
    let e = custom_unit(
        r#"{"pump": {"model": "PVplus_360"}, "m": {"model": "MMC"}}"#,
        r#"["m.valve.area_PA -> pump.valve.area_PA"]"#,
        "{}",
    )
    .unwrap_err();
    assert!(
        e.contains("parts.pump.modules") && e.contains("\"control_mode\": \"valve\""),
        "{e}"
    );
}

/// The ModelStructure through the internal connections, against the
/// dependencies read off the wiring by hand: the MMC's metering areas
/// depend on its system pressure (the unit's p_B) and tank (p_case) and
/// not on the setting; the pump's supply flow through them too; the
/// swivel angle on nothing.
#[test]
fn unit_dependencies_follow_the_internal_connections() {
    let (d, res) = unit_description("pvplus_360_mmc.json");
    let u = UnitModel::new(&d, Some(&res)).unwrap();
    let deps = |n: &str| u.registry().by_name(n).unwrap().depends_on.clone();
    assert_eq!(deps("mmc.valve.area_PA"), ["p_B", "p_case"]);
    assert!(deps("mmc.p_spring").contains(&"pressure_setting".to_string()));
    let q_sup = deps("pump.valve.Q_supply");
    assert!(
        q_sup.contains(&"p_B".to_string()) && q_sup.contains(&"p_case".to_string()),
        "{q_sup:?}"
    );
    assert!(deps("pump.swivel_angle").is_empty());
    // the inputs fed inside the unit are not the unit's
    // a metered machine stays in valve mode (its chamber pressures are
    // states): no control-mode parameter, no measured-pressure input
    for n in [
        "pump.valve.area_PA",
        "mmc.p_A",
        "mmc.p_ref",
        "pump.p_B",
        "pump.module.control_mode",
        "pump.chamber_A.p_measured",
    ] {
        assert!(u.registry().by_name(n).is_none(), "{n}");
    }
}

/// A serialized state restored gives the same continuation (the unit's
/// values, the controllers' states, the machine's state, the solver's
/// step memory).
#[test]
fn unit_state_round_trip_continues_identically() {
    let (d, res) = unit_description("pvplus_360_mmc.json");
    let mut u = UnitModel::new(&d, Some(&res)).unwrap();
    u.setup_experiment(None, 0.0);
    set(&mut u, "p_B", 205e5);
    u.exit_initialization(&mut NullLogger).unwrap();
    let h = 1e-3;
    for k in 0..20 {
        u.do_step(k as f64 * h, h, &mut NullLogger).unwrap();
    }
    let bytes = u.serialize_state();
    let run = |u: &mut UnitModel| {
        (20..40)
            .map(|k| {
                u.do_step(k as f64 * h, h, &mut NullLogger).unwrap();
                get(u, "pump.swivel_angle")
            })
            .collect::<Vec<_>>()
    };
    let a = run(&mut u);
    u.deserialize_state(&bytes).unwrap();
    assert_eq!(run(&mut u), a);
    assert!(u.deserialize_state(&bytes[..bytes.len() - 3]).is_err());
}

/// Time [s] after the outlet pressure steps from 190 to 215 bar (setting
/// 200 bar above a 1 bar drain) until the pump's displacement falls below
/// 10 % of its full value, at a 1e-4 s communication step.
fn destroke_time(file: &str, unscaled: bool) -> f64 {
    let (mut d, res) = unit_description(file);
    if unscaled {
        d.parts.get_mut("mmc").unwrap().parameters.clear();
    }
    let mut u = UnitModel::new(&d, Some(&res)).unwrap();
    u.setup_experiment(None, 0.0);
    set(&mut u, "p_B", 190e5);
    u.exit_initialization(&mut NullLogger).unwrap();
    let h = 1e-4;
    let full = get(&u, "pump.displacement");
    for k in 0..5000 {
        let t = k as f64 * h;
        if t >= 0.05 - 1e-12 {
            set(&mut u, "p_B", 215e5);
        }
        u.do_step(t, h, &mut NullLogger).unwrap();
        if t > 0.05 && get(&u, "pump.displacement") < 0.1 * full {
            return t + h - 0.05;
        }
    }
    f64::INFINITY
}

/// What the sizing rule states it keeps: with the MMC's metering scaled by
/// the setting piston's control-face swept volume, a small and a large
/// pump cross their stroke in about the same time after a pressure step
/// above the setting. Measured here by simulating each unit (independent
/// of the rule's arithmetic); within a factor 1.7 of the PVplus 360's
/// (the bias piston, spring and friction differ per size and are not
/// scaled), and closer to it than with the PVplus 360's MMC unscaled.
#[test]
fn sized_units_destroke_in_about_the_same_time() {
    let t_ref = destroke_time("pvplus_360_mmc.json", false);
    assert!(t_ref.is_finite() && t_ref > 1e-3, "PVplus 360: {t_ref}");
    for f in [
        "pvplus_016_mmc.json",
        "pvplus_063_mmc.json",
        "pvplus_180_mmc.json",
    ] {
        let t = destroke_time(f, false);
        let t0 = destroke_time(f, true);
        eprintln!(
            "{f}: destroke in {:.1} ms, with the PVplus 360's MMC {:.1} ms (PVplus 360: {:.1} ms)",
            t * 1e3,
            t0 * 1e3,
            t_ref * 1e3
        );
        // measured: 33.6 / 36.9 / 44.3 ms against 56.0 ms; unscaled 4.4 /
        // 11.4 / 28.7 ms
        assert!(
            t / t_ref < 1.7 && t_ref / t < 1.7,
            "{f}: {t} s against {t_ref} s"
        );
        assert!(
            (t / t_ref).ln().abs() < (t0 / t_ref).ln().abs(),
            "{f}: the rule brings it closer"
        );
    }
}

/// `pistons` mode is refused when the unit leaves Initialization Mode, with
/// the reason and what to choose, not at the first step.
#[test]
fn pistons_mode_is_refused_at_initialization_with_the_choice() {
    let (d, res) = unit_description("pvplus_360_mmc.json");
    let mut u = UnitModel::new(&d, Some(&res)).unwrap();
    u.setup_experiment(None, 0.0);
    let slot = u.registry().by_name("pump.module.pulsation").unwrap().slot;
    u.values_mut().integers[slot] = 4;
    let e = u.exit_initialization(&mut NullLogger).unwrap_err().0;
    assert!(
        e.contains("pump.module.pulsation = pistons") && e.contains("mean or table"),
        "{e}"
    );
}

/// Set an Integer variable (a module choice) by name.
fn set_integer(m: &mut dyn SimModel, name: &str, v: i32) {
    let s = m
        .registry()
        .by_name(name)
        .unwrap_or_else(|| panic!("{name}"))
        .slot;
    m.values_mut().integers[s] = v;
}

/// The PVplus 360 + MMC unit with `module.pulsation = table` feeding a
/// 10 L line and a load orifice passing 200 L/min at the setting (both
/// written out here: `dp/dt = K (Q_in - Q_out) / V`, explicit at the
/// communication step, which is 1/40 of the piston pitch, far below the
/// line's time constant of about 0.1 s), extra `params` on the unit.
/// Returns the once-per-pitch spread of the swivel angle over the last
/// 0.1 s divided by its peak-to-peak there, and the highest chamber
/// pressure after the start-up (t > 0.1 s) [Pa].
fn unit_with_line(setting: f64, params: &[(&str, f64)]) -> (f64, f64) {
    // z = 9 pistons at 1500 rpm (the unit's shaft_speed start)
    let pitch = 60.0 / 1500.0 / 9.0;
    let (per_pitch, pitches) = (40usize, 22usize);
    let h = pitch / per_pitch as f64;
    let (volume, k_oil, cd, rho) = (10e-3, 1.6e9, 0.7, 870.0);
    let p_case = 1e5;
    let p_set = setting + p_case;
    let q_load = 200.0 / 60_000.0;
    let area = q_load / (cd * (2.0 * (p_set - p_case) / rho).sqrt());
    let (d, res) = unit_description("pvplus_360_mmc.json");
    let mut u = UnitModel::new(&d, Some(&res)).unwrap();
    u.setup_experiment(None, 0.0);
    set_integer(&mut u, "pump.module.pulsation", 3); // table
    for (n, v) in params {
        set(&mut u, n, *v);
    }
    set(&mut u, "pressure_setting", setting);
    set(&mut u, "p_case", p_case);
    let mut p = p_set - 5e5;
    set(&mut u, "p_B", p);
    u.exit_initialization(&mut NullLogger).unwrap();
    assert_eq!(
        get(&u, "shaft_speed"),
        1500.0 * std::f64::consts::TAU / 60.0
    );
    let stop = 0.6;
    let n = (stop / h).round() as usize;
    let (mut beta, mut peak) = (Vec::new(), f64::MIN);
    for k in 0..n {
        let t = k as f64 * h;
        set(&mut u, "p_B", p);
        u.do_step(t, h, &mut NullLogger).unwrap();
        // flows into the machine are positive: the delivery is -Q_B_step
        let q_in = -get(&u, "pump.Q_B_step") - get(&u, "pump.valve.Q_supply");
        let q_out = cd * area * (2.0 * (p - p_case).max(0.0) / rho).sqrt();
        p += k_oil * (q_in - q_out) / volume * h;
        beta.push(get(&u, "pump.swivel_angle"));
        if t > 0.1 {
            peak = peak.max(get(&u, "pump.chamber_A.pressure"));
        }
    }
    let m = beta.len();
    let span = |v: &mut dyn Iterator<Item = f64>| {
        let (lo, hi) = v.fold((f64::MAX, f64::MIN), |(l, h), x| (l.min(x), h.max(x)));
        hi - lo
    };
    let strobe = span(&mut (0..pitches).map(|k| beta[m - 1 - per_pitch * k]));
    let window = span(&mut beta[m - per_pitch * pitches..].iter().copied());
    (strobe / window, peak)
}

/// Issue 18 part 1 with the setting circuit's physical damping: the PVplus
/// 360 + MMC unit settles without a limit cycle at 100, 200 and 300 bar
/// with the full pulsation table. Criterion independent of the model: a
/// response forced by the pulsation alone repeats every piston pitch (the
/// table's period), so once-per-pitch samples of the swivel angle are
/// constant; a limit cycle or an unsettled transient spreads them. The
/// criterion is shown to fail on the loop without its damping.
#[test]
fn pvplus_360_unit_with_the_pulsation_table_settles_without_a_limit_cycle() {
    for setting in [100e5, 200e5, 300e5] {
        let (ratio, peak) = unit_with_line(setting, &[]);
        eprintln!(
            "unit {:.0} bar: once-per-pitch spread {ratio:.4}, chamber peak {:.1} bar",
            setting * 1e-5,
            peak * 1e-5
        );
        assert!(
            ratio < 0.25,
            "{} bar: once-per-pitch spread {ratio:.3} of the ripple",
            setting * 1e-5
        );
        // issue 17: the chamber stays below 1.2 x the setting
        assert!(
            peak <= 1.2 * (setting + 1e5),
            "{} bar: chamber peak {} bar",
            setting * 1e-5,
            peak * 1e-5
        );
    }
    let (ratio, _) = unit_with_line(
        300e5,
        &[
            ("pump.setting_piston_A.seal_viscous", 0.0),
            ("mmc.flow_force.damping_length_PA", 0.0),
            ("mmc.flow_force.damping_length_AT", 0.0),
            ("mmc.damping_orifice.d", 0.0),
        ],
    );
    eprintln!("unit 300 bar undamped: once-per-pitch spread {ratio:.3}");
    assert!(ratio > 0.5, "without the damping: {ratio:.3}");
}
