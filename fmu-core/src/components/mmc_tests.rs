//! Tests of the MMC compensator: statics in closed form, leakage under the
//! machine's orifice law, the damping's parts against their own formulas
//! (clearance shear written out, transient flow force by finite differences
//! of the orifice law) and the spool's energy balance.

use super::mmc::Mmc;
use super::tests::{assert_energy_balance, change, desc, get, model, run, set, trapz};
use crate::model::chamber::orifice_flow;

/// The MMC of the library with flow forces and leakage off (statics in
/// closed form).
fn mmc_ideal() -> Mmc {
    let mut c = model::<Mmc>(
        "mmc.json",
        &[("flow_force.scale", 0.0), ("leak.conductance", 0.0)],
    )
    .component()
    .unwrap()
    .clone();
    c.flow_force_scale = 0.0;
    c
}

#[test]
fn mmc_control_position_follows_from_the_force_balance() {
    let c = mmc_ideal();
    let (d, dp, f1, k1) = (10e-3, 15e5, 40.0, 30e3);
    let a_s = std::f64::consts::PI * d * d / 4.0;
    let x_c = (dp * a_s - f1) / k1;
    assert!((c.x_c - x_c).abs() < 1e-15, "{} vs {x_c}", c.x_c);
    assert!(
        c.x_c > 2e-3 && c.x_c < 3e-3,
        "a plausible travel: {} mm",
        c.x_c * 1e3
    );
    // at rest at x_c the forces balance with p_sys = p_ref (any setting)
    for p_ref in [100e5, 200e5, 300e5] {
        let u = [p_ref, p_ref, 1e5, 50e5];
        let f = c.forces(&u, c.x_c, 0.0);
        assert!(f.total().abs() < 1e-9, "p_ref {p_ref}: {}", f.total());
        assert!((c.equilibrium(&u) - c.x_c).abs() < 1e-9);
        // the spool leaves the neutral stop at p_ref - dp + F1/A_s
        let p_crack = p_ref - dp + f1 / a_s;
        assert!(c.equilibrium(&[p_crack - 0.2e5, p_ref, 1e5, 1e5]) < 1e-6);
        assert!(c.equilibrium(&[p_crack + 0.2e5, p_ref, 1e5, 1e5]) > 1e-5);
        // above p_ref both springs: A_s / (k1 + k2) per Pa
        let x = c.equilibrium(&[p_ref + 3e5, p_ref, 1e5, 1e5]);
        let slope = a_s / (k1 + 150e3);
        assert!((x - c.x_c - 3e5 * slope).abs() < 1e-9, "{x}");
    }
}

#[test]
fn mmc_metering_vents_below_and_feeds_above_the_setting() {
    let mut m = model::<Mmc>("mmc.json", &[("p_sys", 150e5), ("p_A", 20e5)]);
    let c = m.component().unwrap().clone();
    // well below: spool on the neutral stop, A->T fully open, P->A leakage only
    assert!(get(&m, "spool.position").abs() < 1e-6);
    assert!((get(&m, "valve.area_AT") - c.area_max - c.leak_area(19e5)).abs() < 1e-12);
    assert!((get(&m, "valve.area_PA") - c.leak_area(130e5)).abs() < 1e-15);
    assert!(get(&m, "valve.area_PA") < 1e-8);
    // 5 bar above the setting: P->A opens, A->T closed
    set(&mut m, "p_sys", 205e5);
    run(&mut m, 0.0, 0.05, 1e-4, &[]);
    let x = get(&m, "spool.position");
    assert!(x > c.x_c + c.overlap, "{x}");
    assert!(get(&m, "valve.area_PA") > 1e-6);
    assert!(get(&m, "valve.area_AT") < 1e-8);
    assert!(get(&m, "spool.velocity").abs() < 1e-6, "settled");
    // regulated pressure offset of the calculated parameters
    let off = get(&m, "control.regulation_offset");
    assert!(
        (off - (30e3 + 150e3) * 0.02e-3 / c.a_s).abs() < 1e-6 && off < 1e5,
        "{off}"
    );
    assert_eq!(get(&m, "spool.x_control"), c.x_c);
}

#[test]
fn mmc_leak_area_gives_the_laminar_leakage_under_the_machine_orifice_law() {
    let c = model::<Mmc>("mmc.json", &[]).component().unwrap().clone();
    assert!(c.leak > 0.0);
    for dp in [-3e7, -1e5, -10.0, 0.0, 1.0, 1e3, 2e4, 1e6, 3e7] {
        let q = orifice_flow(c.leak_area(dp), dp, c.cd, c.rho, c.dp_t);
        assert!(
            (q - c.leak * dp).abs() <= 1e-12 * (c.leak * dp).abs() + 1e-30,
            "dp {dp}: {q} vs {}",
            c.leak * dp
        );
    }
}

#[test]
fn mmc_damping_is_the_clearance_shear_plus_the_damping_bore_plus_the_extra() {
    // machines/mmc.json: mu 0.04 Pa.s, d 10 mm, lands 24 mm, clearance 8 um:
    // Couette shear mu pi d L / h written out; damping bore 1.2 mm x 5 mm:
    // Hagen-Poiseuille dp = 128 mu l Q / (pi d^4) with Q = A_s v on A_s
    let m = model::<Mmc>("mmc.json", &[]);
    let pi = std::f64::consts::PI;
    let shear = 0.04 * pi * 10e-3 * 24e-3 / 8e-6;
    let a_s = pi * 0.01f64.powi(2) / 4.0;
    let bore = a_s * a_s * 128.0 * 0.04 * 5e-3 / (pi * 1.2e-3f64.powi(4));
    assert!((shear - 3.7699).abs() < 1e-4, "{shear}");
    assert!((bore - 24.2407).abs() < 1e-4, "{bore}");
    assert!((get(&m, "spool.damping_shear") - shear).abs() < 1e-12);
    assert!((get(&m, "spool.damping_orifice") - bore).abs() < 1e-9);
    assert!((get(&m, "spool.damping_total") - shear - bore).abs() < 1e-9);
    // halving the clearance doubles the shear, doubling the bore length
    // doubles its part, 20 % more bore diameter divides it by 1.2^4; the
    // extra damping adds
    let m = model::<Mmc>(
        "mmc.json",
        &[
            ("spool.clearance", 4e-6),
            ("damping_orifice.length", 10e-3),
            ("spool.damping", 10.0),
        ],
    );
    assert!((get(&m, "spool.damping_shear") - 2.0 * shear).abs() < 1e-9);
    assert!((get(&m, "spool.damping_orifice") - 2.0 * bore).abs() < 1e-9);
    let total = 2.0 * shear + 2.0 * bore + 10.0;
    assert!((get(&m, "spool.damping_total") - total).abs() < 1e-9);
    let wide = model::<Mmc>("mmc.json", &[("damping_orifice.d", 1.44e-3)]);
    assert!((get(&wide, "spool.damping_orifice") * 1.2f64.powi(4) - bore).abs() < 1e-9);
    let none = model::<Mmc>("mmc.json", &[("damping_orifice.d", 0.0)]);
    assert_eq!(get(&none, "spool.damping_orifice"), 0.0);
    // the total is what the spool feels: the damping force at a velocity
    let c = m.component().unwrap();
    let u = [150e5, 200e5, 1e5, 50e5];
    let f = c.forces(&u, 0.5e-3, 0.1);
    assert!((f.damping + 0.1 * total).abs() < 1e-9, "{}", f.damping);
}

#[test]
fn mmc_transient_flow_force_is_rho_l_dq_dt_of_the_orifice_law() {
    // independent of the model's formula: dQ/dt = (dQ/dx) v by central
    // differences of the machine's orifice law over the open area, and the
    // sign by the flow direction (Merritt 5.4): damping where the oil leaves
    // the annulus through the edge (L > 0), feeding the motion where it
    // enters through it (L < 0)
    for (l_pa, l_at) in [(-3e-3, 10e-3), (4e-3, -2e-3)] {
        let m = model::<Mmc>(
            "mmc.json",
            &[
                ("flow_force.damping_length_PA", l_pa),
                ("flow_force.damping_length_AT", l_at),
            ],
        );
        let c = m.component().unwrap().clone();
        let (p_sys, p_a, p_t) = (300e5, 110e5, 1e5);
        let u = [p_sys, 285e5, p_t, p_a];
        let q = |x: f64, edge: usize| {
            let (a_pa, a_at) = c.areas_geo(x);
            if edge == 0 {
                orifice_flow(a_pa, p_sys - p_a, c.cd, c.rho, c.dp_t)
            } else {
                // the A->T flow out of the chamber
                orifice_flow(a_at, p_a - p_t, c.cd, c.rho, c.dp_t)
            }
        };
        let dx = 1e-9;
        for v in [0.05, -0.03] {
            // P->A open, A->T open, and both closed (inside the overlap)
            for (x, edge) in [
                (c.x_c + c.overlap + 0.3e-3, Some((0, l_pa))),
                (c.x_c - c.overlap - 0.3e-3, Some((1, l_at))),
                (c.x_c, None),
            ] {
                let f = c.forces(&u, x, v);
                let expect = match edge {
                    Some((e, l)) => {
                        let dq_dt = (q(x + dx, e) - q(x - dx, e)) / (2.0 * dx) * v;
                        -c.rho * l * dq_dt.abs() * v.signum()
                    }
                    None => 0.0,
                };
                assert!(
                    (f.flow_transient - expect).abs() <= 1e-6 * expect.abs() + 1e-12,
                    "x {x}, v {v}: {} vs {expect}",
                    f.flow_transient
                );
                if let Some((_, l)) = edge {
                    assert!(f.flow_transient * v * l < 0.0, "damps for L > 0 only");
                }
            }
        }
        // well inside the turbulent range (dp >> dp_t) the closed form
        // rho L Cd w sqrt(2 dp / rho), written out
        let x = c.x_c + c.overlap + 0.3e-3;
        let closed = c.rho * l_pa * c.cd * c.w_pa * (2.0 * (p_sys - p_a) / c.rho).sqrt();
        let ct = c.transient_damping(&u, x);
        assert!((ct / closed - 1.0).abs() < 1e-6, "{ct} vs {closed}");
    }
}

#[test]
fn mmc_spool_energy_balance_in_a_transient() {
    // a step from 150 to 215 bar: the spool travels through both springs
    // and hits the far stop region; flow forces on (p_A held)
    let mut m = model::<Mmc>("mmc.json", &[("p_sys", 150e5), ("p_A", 80e5)]);
    set(&mut m, "p_sys", 230e5);
    let (ts, ys) = run(
        &mut m,
        0.0,
        0.03,
        // the lightly damped spool (clearance shear and transient flow
        // force only) bounces on its stop: sampled finely enough for the
        // trapezoidal integrals
        5e-7,
        &[
            "power.hydraulic",
            "power.loss",
            "energy.stored",
            "spool.position",
        ],
    );
    let w_in = trapz(&ts, &ys, 0);
    let w_loss = trapz(&ts, &ys, 1);
    assert!(w_in > 0.01, "the spool moved against the springs: {w_in} J");
    assert!(w_loss > 0.0);
    assert_energy_balance(w_in, w_loss, change(&ys, 2));
    let xmax = ys.iter().map(|y| y[3]).fold(0.0, f64::max);
    assert!(xmax > m.component().unwrap().x_c, "{xmax}");
}

#[test]
fn mmc_output_count_is_its_declared_outputs() {
    use super::framework::Component;
    assert_eq!(Mmc::N_OUTPUTS, Mmc::outputs().len());
}

#[test]
fn mmc_inconsistent_springs_are_named() {
    let mut d = desc("mmc.json");
    d.parameters.get_mut("spring1.preload").unwrap().value = serde_json::json!(500.0);
    let e = super::registry(&d, None).unwrap_err().to_string();
    assert!(
        e.contains("spring1.preload") && e.contains("control position"),
        "{e}"
    );
    let mut d = desc("mmc.json");
    d.parameters.get_mut("spool.stroke").unwrap().value = serde_json::json!(2.0);
    let e = super::registry(&d, None).unwrap_err().to_string();
    assert!(e.contains("spool.stroke"), "{e}");
}
