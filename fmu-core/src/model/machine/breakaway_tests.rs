//! Shaft breakaway of the assembled machine: at zero shaft speed the shaft
//! holds the hydraulic torque less the starting (breakaway) torque. The
//! expected values come from the description file's parameters and the
//! closed form of the documentation, not from the loss model's code.

use super::tests::{get, model_with};
use crate::fmu::machine::MachineModel;
use crate::slave::{SimModel, VecLogger};
use std::f64::consts::{PI, TAU};

/// PVplus 360 at standstill, pulsation mode `mode` (2 mean, 3 table,
/// 4 pistons), port B at `pb`, A and the case at 1 bar, no control
/// pressure (held at the max stop), with the values `more`; settled 20 ms.
fn standstill(mode: f64, pb: f64, more: &[(&str, f64)]) -> MachineModel {
    let mut v = vec![
        ("module.pulsation", mode),
        ("shaft_speed", 0.0),
        ("p_A", 1e5),
        ("p_B", pb),
        ("p_case", 1e5),
        ("chamber_A.p_measured", 1e5),
    ];
    v.extend_from_slice(more);
    let mut m = model_with("pvplus_360.json", &v);
    let mut log = VecLogger::default();
    for i in 0..20 {
        m.do_step(i as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    m
}

/// pvplus_360.json: z = 9, d = 31.615 mm, Rb = 70 mm, beta_max = 20 deg,
/// so Vmax = z (pi d^2/4) 2 Rb tan(beta_max) [m3/rev].
fn v_max() -> f64 {
    let d = 31.615e-3;
    9.0 * PI * d * d / 4.0 * 2.0 * 70e-3 * (20.0 * PI / 180.0).tan()
}

#[test]
fn standstill_shaft_torque_is_the_hydraulic_torque_less_the_breakaway() {
    // Vmax dp / 2 pi = 1146 N.m at 200 bar; the description file's
    // losses.friction_coulomb 5 N.m and losses.friction_pressure 0.01
    let load = v_max() * 200e5 / TAU;
    let t_c = 5.0 + 0.01 * load;
    for mode in [2.0, 3.0] {
        // breakaway defaults (0, 0): the starting torque is the Coulomb torque
        let m = standstill(mode, 201e5, &[]);
        let t = get(&m, "shaft_torque");
        assert!(
            (t - (load - t_c)).abs() < 1e-6 * load,
            "{mode}: {t} vs {}",
            load - t_c
        );
        assert_eq!(get(&m, "power.loss_friction"), 0.0);
        // set: T_b = 20 + 0.03 Vmax dp / 2 pi
        let set = [
            ("losses.friction_breakaway", 20.0),
            ("losses.friction_breakaway_pressure", 0.03),
        ];
        let m = standstill(mode, 201e5, &set);
        let t_b = 20.0 + 0.03 * load;
        let t = get(&m, "shaft_torque");
        assert!(
            (t - (load - t_b)).abs() < 1e-6 * load,
            "{mode}: {t} vs {}",
            load - t_b
        );
        // 0.5 bar: hydraulic torque 2.9 N.m < T_b: friction alone holds
        let m = standstill(mode, 1.5e5, &set);
        assert!(
            get(&m, "shaft_torque").abs() < 1e-9,
            "{}",
            get(&m, "shaft_torque")
        );
    }
}

/// `pistons` mode holds against the pistons' own torque sum: two machines
/// that differ only in the breakaway torque differ at standstill by exactly
/// the difference of the starting torques, whatever the pistons' ripple.
#[test]
fn pistons_mode_holds_with_the_same_breakaway() {
    let load = v_max() * 200e5 / TAU;
    let t_c = 5.0 + 0.01 * load;
    let a = standstill(4.0, 201e5, &[]);
    let b = standstill(4.0, 201e5, &[("losses.friction_breakaway", 100.0)]);
    let d = get(&b, "shaft_torque") - get(&a, "shaft_torque");
    assert!(
        (d + (100.0 - t_c)).abs() < 1e-6 * load,
        "{d} vs {}",
        -(100.0 - t_c)
    );
    assert!(
        get(&a, "shaft_torque") > 0.5 * load,
        "{}",
        get(&a, "shaft_torque")
    );
    assert_eq!(get(&a, "power.loss_friction"), 0.0);
}
