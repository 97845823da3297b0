//! Higher-port selection (`bias_pressure = higher_port`, the V12/V14
//! default): a motor fed at either port keeps its stroke-back force, and the
//! selection is smooth where the port pressures meet.

use super::tests::model_with;
use crate::model::machine::{BiasPressure, Inputs};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn ports(pa: f64, pb: f64) -> Inputs {
    Inputs {
        w: 150.0,
        pa,
        pb,
        pcase: 1e5,
        p_meas: [80e5, 80e5],
        ..Inputs::default()
    }
}

/// Fed at A or at B, the V14-110's setting piston feels the same bias
/// force, `(max(p_A, p_B) - p_case) A_bias` within half the smoothing band
/// (computed here from the piston's area and the pressures alone); with
/// `port_B` a motor fed at A loses it.
#[test]
fn a_motor_fed_at_either_port_keeps_its_stroke_back_force() {
    let m = model_with("v14_110.json", &[("module.pulsation", 1.0)]);
    let mach = m.machine().unwrap().clone();
    let BiasPressure::HigherPort { dp } = mach.bias else {
        panic!("V14-110 should default to higher_port: {:?}", mach.bias)
    };
    let sp = &mach.pistons[0];
    let (p_hi, p_lo, p_ch) = (250e5, 5e5, 80e5);
    let force = |mach: &crate::model::machine::Machine, pa: f64, pb: f64| {
        mach.forces(&ports(pa, pb), 10.0 * DEG, 0.0, 0.0, [0.0; 2])
            .pistons[0]
            .force
    };
    let control = (p_ch - 1e5) * sp.a_control;
    let bias_hi = (p_hi - 1e5) * sp.a_bias;
    for (pa, pb) in [(p_lo, p_hi), (p_hi, p_lo)] {
        let f = force(&mach, pa, pb);
        let want = control - bias_hi;
        assert!(
            (f - want).abs() <= 0.5 * dp * sp.a_bias * 1.0001,
            "fed at {}: {f} N vs {want} N",
            if pa > pb { "A" } else { "B" }
        );
    }
    let mut port_b = mach.clone();
    port_b.bias = BiasPressure::PortB;
    let f = force(&port_b, p_hi, p_lo);
    let want = control - (p_lo - 1e5) * sp.a_bias;
    assert!((f - want).abs() < 1e-9 * want.abs(), "{f} vs {want}");
}

/// Across `p_A = p_B` the bias pressure is a smooth maximum: never below
/// the higher port nor more than `dp/2` above it, and (by central
/// differences) rising with each port at a rate in [0, 1], so no chatter
/// where the ports meet. Independent of the formula: properties checked.
#[test]
fn higher_port_selection_is_smooth_where_the_ports_meet() {
    let dp = 1e5;
    let b = BiasPressure::HigherPort { dp };
    let pb = 100e5;
    for k in -50..=50 {
        let pa = pb + k as f64 * 0.1 * dp;
        let p = b.at(pa, pb);
        let hi = pa.max(pb);
        assert!(p >= hi && p <= hi + 0.5 * dp + 1e-6, "{pa}: {p}");
        let h = 10.0;
        let da = (b.at(pa + h, pb) - b.at(pa - h, pb)) / (2.0 * h);
        let db = (b.at(pa, pb + h) - b.at(pa, pb - h)) / (2.0 * h);
        assert!((-1e-9..=1.0 + 1e-9).contains(&da), "{pa}: dp/dpA {da}");
        assert!(
            (da + db - 1.0).abs() < 1e-6,
            "{pa}: the rates sum to {}",
            da + db
        );
    }
}
