//! Tests of the bent-axis pumping group against an independent geometry
//! (nalgebra rotations, the head found by bisection), finite differences and
//! virtual work.

use super::*;
use crate::model::mechanism::test_kit::{bisect, central, central2, central_mixed, DEG, H_BETA};
use nalgebra::{Rotation3, Vector3};
use std::f64::consts::{PI, TAU};

/// Sample groups (assumed, no CAD; other sizes of a series derived by
/// similarity): name, group, beta_max [rad], catalogue displacement [m3].
fn samples() -> Vec<(&'static str, BentAxisGroup, f64, f64)> {
    // name, displacement [m3], beta_max [deg] and the pistons' d_piston,
    // mp, lp, cgheight: nine pistons, Rf from the displacement, Rb where the
    // tilt is constant at beta_max
    let sample = |name, v: f64, bmax_deg: f64, [d, mp, lp, cg]: [f64; 4]| {
        let bmax = bmax_deg * DEG;
        let z = 9;
        let area = PI * d * d / 4.0;
        let rf = v / (z as f64 * area * 2.0 * bmax.sin());
        let rb = rf * (1.0 + bmax.cos()) / 2.0;
        let g = BentAxisGroup::new("pumping_group.", z, rf, rb, d, mp, lp, cg, 45.0 * DEG);
        (name, g.unwrap(), bmax, v)
    };
    // another size of a series: lengths ~ V^(1/3), mass ~ V
    let derive = |v: f64, v_ref: f64, [d, mp, lp, cg]: [f64; 4]| {
        let k = (v / v_ref).cbrt();
        [d * k, mp * v / v_ref, lp * k, cg * k]
    };
    let v14 = [0.019, 0.080, 0.048, 0.026];
    let v12 = [0.016, 0.045, 0.040, 0.022];
    vec![
        sample("C24-195", 195e-6, 40.0, [0.022, 0.14, 0.055, 0.030]),
        sample("V14-110", 110e-6, 35.0, v14),
        sample("V14-160", 160e-6, 35.0, derive(160.0, 110.0, v14)),
        sample("V12-060", 60e-6, 35.0, v12),
        sample("V12-080", 80e-6, 35.0, derive(80.0, 60.0, v12)),
    ]
}

fn c24() -> BentAxisGroup {
    samples()[0].1.clone()
}

/// Independent positions with nalgebra: ball turned about the shaft axis,
/// bore turned about the barrel axis and with the yoke (Rotation3), the
/// head found by bisection on |H(u) - B| = lp.
fn indep(g: &BentAxisGroup, beta: f64, phi: f64) -> (Vector3<f64>, Vector3<f64>, f64) {
    let ball = Rotation3::from_axis_angle(&Vector3::x_axis(), -phi) * Vector3::new(0.0, 0.0, g.rf);
    let yoke = Rotation3::from_axis_angle(&Vector3::y_axis(), beta);
    let bore = Rotation3::from_axis_angle(&Vector3::x_axis(), -phi) * Vector3::new(0.0, 0.0, g.rb);
    let h = |u: f64| yoke * (Vector3::new(u, 0.0, 0.0) + bore);
    let axis = yoke * Vector3::x();
    let foot = (ball - h(0.0)).dot(&axis);
    let f = |u: f64| (h(u) - ball).norm() - g.lp;
    let u = bisect(f, foot, foot + g.lp + 1e-3);
    let head = h(u);
    let cg = ball + (head - ball) * (g.cgheight / g.lp);
    (cg, head, u)
}

#[test]
fn displacement_closed_form_and_exact_stroke() {
    for (name, g, bmax, cat) in samples() {
        let v = g.displacement(bmax);
        assert!((v / cat - 1.0).abs() < 1e-12, "{name}: {v} vs {cat}");
        for bi in -9..=9 {
            let beta = bmax * bi as f64 / 9.0;
            let closed = g.z as f64 * g.area * 2.0 * g.rf * beta.sin();
            assert!((g.displacement(beta) - closed).abs() <= 1e-15 * cat);
            // independent: stroke between phi = 0 and pi, and these are the extremes
            let (u0, upi) = (indep(&g, beta, 0.0).2, indep(&g, beta, PI).2);
            let exact = g.z as f64 * g.area * (upi - u0);
            assert!(
                (exact - closed).abs() <= 1e-9 * cat,
                "{name} {beta}: {exact} vs {closed}"
            );
            let (lo, hi) = (u0.min(upi), u0.max(upi));
            for k in 0..72 {
                let u = indep(&g, beta, k as f64 * 5.0 * DEG).2;
                assert!(u >= lo - 1e-12 && u <= hi + 1e-12);
            }
            // module's s agrees with the independent closure
            for k in 0..12 {
                let phi = k as f64 * 0.53;
                assert!((g.piston(beta, phi).s - indep(&g, beta, phi).2).abs() < 1e-12);
            }
        }
        assert!(g.displacement(-0.2) < 0.0 && g.displacement(0.0) == 0.0);
        let tilt = (0..=36)
            .map(|k| {
                g.tilt(bmax, k as f64 * 10.0 * DEG)
                    .max(g.tilt(0.0, k as f64 * 10.0 * DEG))
            })
            .fold(0.0f64, f64::max);
        println!(
            "{name}: z {}, Rf {:.3} mm, Rb {:.3} mm, d_piston {:.3} mm, mp {:.4} kg, lp {:.3} mm, cgheight {:.3} mm, beta_max {:.0} deg, V {:.2} cm3, max piston tilt {:.2} deg",
            g.z,
            g.rf * 1e3,
            g.rb * 1e3,
            (4.0 * g.area / PI).sqrt() * 1e3,
            g.mp,
            g.lp * 1e3,
            g.cgheight * 1e3,
            bmax / DEG,
            v * 1e6,
            tilt / DEG
        );
    }
}

#[test]
fn piston_partials_match_finite_differences() {
    let g = c24();
    let h = 1e-5;
    for &(b, p) in &[
        (0.3, 0.4),
        (-0.5, 2.0),
        (0.0, 1.1),
        (0.69, 4.0),
        (-0.1, 5.9),
    ] {
        let k = g.piston(b, p);
        let s = |bb: f64, pp: f64| g.piston(bb, pp).s;
        let sc = g.rf;
        for (m, f) in [
            (k.s_b, central(|bb| s(bb, p), b, h)),
            (k.s_p, central(|pp| s(b, pp), p, h)),
            (k.s_bb, central2(|bb| s(bb, p), b, h)),
            (k.s_pp, central2(|pp| s(b, pp), p, h)),
            (k.s_bp, central_mixed(s, b, p, h)),
        ] {
            assert!((m - f).abs() < 1e-5 * sc, "{m} vs {f}");
        }
        // vector partials of the centre of gravity
        let st = g.state(b, p);
        let r = |bb: f64, pp: f64| Vector3::from(g.state(bb, pp).r);
        let chk = |m: V3, f: Vector3<f64>| {
            assert!((Vector3::from(m) - f).norm() < 1e-5 * sc, "{m:?} vs {f}")
        };
        chk(st.r_b, central(|bb| r(bb, p), b, h));
        chk(st.r_p, central(|pp| r(b, pp), p, h));
        chk(st.r_bb, central2(|bb| r(bb, p), b, h));
        chk(st.r_pp, central2(|pp| r(b, pp), p, h));
        chk(st.r_bp, central_mixed(r, b, p, h));
        assert!((Vector3::from(st.r) - indep(&g, b, p).0).norm() < 1e-12);
    }
}

/// Generalized force on the swivel of one piston's mass by differences of
/// the independent positions: `Q = -mp r'' . dr/dbeta`, the acceleration
/// from the motion `r(t)` (time step 1e-5 s) at time `t`, the partial from
/// `r_beta(beta)` at that instant's shaft angle (angle step 1e-6 rad) at
/// `beta`.
fn generalized_force(
    g: &BentAxisGroup,
    r: impl Fn(f64) -> Vector3<f64>,
    t: f64,
    r_beta: impl Fn(f64) -> Vector3<f64>,
    beta: f64,
) -> f64 {
    let acc = central2(r, t, 1e-5);
    let dr_db = central(r_beta, beta, 1e-6);
    -g.mp * acc.dot(&dr_db)
}

#[test]
fn inertia_matches_numerical_differentiation_under_moving_swivel() {
    let g = c24();
    let w = 150.0;
    // swings through centre: -0.4 .. 0.6 rad
    let (b0, amp, om) = (0.1, 0.5, 60.0);
    let beta = |t: f64| b0 + amp * (om * t).sin();
    let dbeta = |t: f64| amp * om * (om * t).cos();
    let ddbeta = |t: f64| -amp * om * om * (om * t).sin();
    let mut emax = 0.0f64;
    for k in 0..40 {
        let t = 0.0013 * k as f64;
        let phi = w * t;
        let mut q_sum = 0.0;
        for i in 0..g.z {
            let phi_i = |tt: f64| w * tt + TAU * i as f64 / g.z as f64;
            let q = generalized_force(
                &g,
                |tt| indep(&g, beta(tt), phi_i(tt)).0,
                t,
                |bb| indep(&g, bb, phi_i(t)).0,
                beta(t),
            );
            let (j, tq) = g.piston_inertia(beta(t), dbeta(t), phi_i(t), w, 0.0);
            let model = tq - j * ddbeta(t);
            let sc = g.mp * g.rf * g.rf * w * w;
            emax = emax.max((model - q).abs() / sc);
            assert!(
                (model - q).abs() < 2e-4 * sc,
                "piston {i} t={t}: model {model} vs numerical {q}"
            );
            q_sum += q;
        }
        let (j, tq) = g.inertia(beta(t), dbeta(t), phi, w, 0.0);
        let model = tq - j * ddbeta(t);
        assert!(
            (model - q_sum).abs() < 2e-4 * q_sum.abs().max(g.mp * g.rf * g.rf * w * w),
            "sum: {model} vs {q_sum}"
        );
    }
    println!("bent axis inertia vs time differences: max error {emax:.1e} of mp Rf^2 w^2");
    // with shaft acceleration: the r_p w' term against a time difference at varying w
    let (w0, aw) = (120.0, 800.0);
    let phi_t = |t: f64| w0 * t + 0.5 * aw * t * t;
    for k in 0..10 {
        let t = 0.002 * k as f64;
        let q = generalized_force(
            &g,
            |tt| indep(&g, beta(tt), phi_t(tt) + 0.7).0,
            t,
            |bb| indep(&g, bb, phi_t(t) + 0.7).0,
            beta(t),
        );
        let (j, tq) = g.piston_inertia(beta(t), dbeta(t), phi_t(t) + 0.7, w0 + aw * t, aw);
        let sc = g.mp * g.rf * g.rf * w0 * w0;
        assert!((tq - j * ddbeta(t) - q).abs() < 2e-4 * sc);
    }
}

#[test]
fn inertial_torque_ripple_symmetry_and_over_centre() {
    let g = c24();
    let w = 2000.0 * TAU / 60.0;
    // symmetric sign: mirrored configuration (-beta, pi - phi), reversed time
    for &(b, db) in &[(0.3, 0.0), (0.5, 2.0), (-0.2, -1.5), (0.05, 4.0)] {
        for k in 0..20 {
            let phi = 0.31 * k as f64;
            let (j1, t1) = g.piston_inertia(b, db, phi, w, 30.0);
            let (j2, t2) = g.piston_inertia(-b, -db, PI - phi, -w, -30.0);
            assert!(
                (j1 - j2).abs() < 1e-12 * j1.max(1e-12)
                    && (t1 + t2).abs() < 1e-9 * t1.abs().max(1.0),
                "{t1} {t2}"
            );
            let (js1, ts1) = g.inertia(b, db, phi, w, 30.0);
            let (js2, ts2) = g.inertia(-b, -db, PI - phi, -w, -30.0);
            assert!(
                (js1 - js2).abs() < 1e-12 * js1 && (ts1 + ts2).abs() < 1e-9 * ts1.abs().max(1.0)
            );
            // at constant speed and rest the shaft direction does not matter
            let (_, ta) = g.inertia(-b, 0.0, PI - phi, w, 0.0);
            let (_, tb) = g.inertia(b, 0.0, phi, w, 0.0);
            assert!((ta + tb).abs() < 1e-9 * tb.abs().max(1.0));
        }
    }
    // ripple over a revolution, and the closed form of the mean
    let bstar = (2.0 * g.rb / g.rf - 1.0).acos(); // tilt constant: 40 deg
    assert!((bstar - 40.0 * DEG).abs() < 1e-9);
    for z in [3usize, 4, 5, 7, 9] {
        let mut gz = g.clone();
        gz.z = z;
        for bdeg in [5.0, 25.0, 40.0] {
            let b = bdeg * DEG;
            let n = 360;
            let ts: Vec<f64> = (0..n)
                .map(|k| gz.inertia(b, 0.0, TAU * k as f64 / n as f64, w, 0.0).1)
                .collect();
            let (lo, hi) = ts
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, c), &t| (a.min(t), c.max(t)));
            let mean = ts.iter().sum::<f64>() / n as f64;
            let mean_neg = (0..n)
                .map(|k| gz.inertia(-b, 0.0, TAU * k as f64 / n as f64, w, 0.0).1)
                .sum::<f64>()
                / n as f64;
            assert!((mean + mean_neg).abs() < 1e-9 * mean.abs());
            let cf = gz.inertia_torque_closed_form(b, w);
            let ripple = (hi - lo) / mean.abs();
            println!(
                "C24-195 group with z = {z}, 2000 rpm, beta = {bdeg} deg: mean {mean:.4} N.m, closed form {cf:.4} N.m, ripple peak-peak {ripple:.1e} of the mean, reflected inertia {:.3e} kg.m2",
                gz.inertia(b, 0.0, 0.0, w, 0.0).0
            );
            assert!(mean > 0.0, "strokes up");
            if z >= 4 {
                assert!(
                    (cf - mean).abs() < 1e-3 * mean,
                    "closed form {cf} vs {mean}"
                );
                if bdeg == 40.0 {
                    // constant tilt: the closed form is exact at every shaft angle
                    for t in &ts {
                        assert!((t - cf).abs() < 1e-11 * cf, "{t} vs {cf}");
                    }
                }
            }
            if bdeg == 25.0 && z <= 4 {
                assert!(ripple > 1e-5, "z = {z}: the tilt variation gives a ripple");
            }
        }
    }
    // over-centre continuity: smooth through beta = 0, antisymmetric mean
    let phi = 0.37;
    let t = |b: f64| g.inertia(b, 0.8, phi, w, 0.0).1;
    let j = |b: f64| g.inertia(b, 0.8, phi, w, 0.0).0;
    let e = 1e-7;
    let slope = (t(1e-3) - t(-1e-3)) / 2e-3;
    assert!((t(e) - t(-e) - 2.0 * e * slope).abs() < 1e-6 * t(0.0).abs().max(slope.abs() * 1e-3));
    assert!((j(e) - j(-e)).abs() < 1e-9 * j(0.0));
    for k in -20..20 {
        let (b1, b2, b3) = (
            k as f64 * 1e-3,
            (k + 1) as f64 * 1e-3,
            (k + 2) as f64 * 1e-3,
        );
        let second = t(b1) - 2.0 * t(b2) + t(b3);
        assert!(
            second.abs() < 1e-4 * slope.abs().max(1.0),
            "kink near centre"
        );
    }
}

#[test]
fn pressure_torque_by_virtual_work() {
    let g = c24();
    let f = 12_000.0;
    for &b in &[-0.6, -0.2, 0.0, 0.15, 0.45, 0.69] {
        for k in 0..24 {
            let phi = k as f64 * 15.0 * DEG;
            let fd = central(|bb| indep(&g, bb, phi).2, b, H_BETA);
            let vw = -f * fd;
            let t1 = g.piston_pressure_torque(b, phi, f);
            let t2 = g.pressure_torque(b, f, g.rb * phi.cos());
            assert!((t1 - vw).abs() < 1e-6 * f * g.rf, "{t1} vs {vw}");
            if phi.cos().abs() >= 0.5f64.sqrt() + 1e-12 {
                assert!(
                    (t2 - t1).abs() < 1e-9 * f * g.rf,
                    "single piston: {t2} vs {t1}"
                );
            }
            // mirrored: T(-beta, F, -y) = -T(beta, F, y)
            let t3 = g.pressure_torque(-b, f, -g.rb * phi.cos());
            assert!((t3 + t2).abs() < 1e-9 * f * g.rf);
            assert!((g.piston_pressure_torque(-b, PI - phi, f) + t1).abs() < 1e-9 * f * g.rf);
        }
    }
    // resultant of the pistons on a pressurised half ring (BDC to TDC,
    // shifted by a timing angle), over a revolution: the linear part is
    // exact, the tilt part is estimated; compare with the exact sum and
    // with evaluating the tilt term at the resultant (the naive estimate)
    for bdeg in [10.0, 25.0, 40.0] {
        let b = bdeg * DEG;
        let (sb, cb) = b.sin_cos();
        let a2 = g.rb - g.rf * cb;
        let (mut worst, mut worst_naive, mut mean_exact, mut mean_lin) = (0.0f64, 0.0f64, 0.0, 0.0);
        let n = 72;
        for timing in [0.0, 8.0 * DEG] {
            for k in 0..n {
                let phi0 = TAU * (k as f64 + 0.5) / n as f64;
                let (mut fsum, mut msum, mut exact) = (0.0, 0.0, 0.0);
                for i in 0..g.z {
                    let phi = phi0 + TAU * i as f64 / g.z as f64;
                    if (phi - timing).rem_euclid(TAU) < PI {
                        fsum += f;
                        msum += f * g.rb * phi.cos();
                        exact += g.piston_pressure_torque(b, phi, f);
                    }
                }
                let y = msum / fsum;
                let approx = g.pressure_torque(b, fsum, y);
                let c = y / g.rb;
                let dd = (1.0 - c * c) * (g.rb - g.rf).powi(2) + c * c * a2 * a2;
                let naive =
                    fsum * (g.rf * cb * c + c * c * a2 * g.rf * sb / (g.lp * g.lp - dd).sqrt());
                worst = worst.max((approx - exact).abs() / (fsum * g.rf));
                worst_naive = worst_naive.max((naive - exact).abs() / (fsum * g.rf));
                if timing == 0.0 {
                    mean_exact += exact / n as f64;
                    mean_lin += fsum * g.rf * cb * c / n as f64;
                }
            }
        }
        println!(
            "C24 half-ring resultant, F = {f} N per piston, at {bdeg} deg: max error {:.2} % of F_total Rf (tilt evaluated at the resultant instead: {:.2} %); mean moment over a revolution {mean_exact:.1} N.m, of which the linear term {mean_lin:.1} N.m",
            100.0 * worst,
            100.0 * worst_naive
        );
        assert!(worst < worst_naive && worst < 0.01);
    }
}

#[test]
fn default_axial_inertia_differs_from_exact() {
    // the trait's default (axial coordinate only, head mass) is not the
    // exact vector sum; report the difference
    #[derive(Debug)]
    struct Axial(BentAxisGroup);
    impl PumpingGroup for Axial {
        fn kind(&self) -> &'static str {
            "axial"
        }
        fn pistons(&self) -> usize {
            self.0.z
        }
        fn piston_mass(&self) -> f64 {
            self.0.mp
        }
        fn piston_area(&self) -> f64 {
            self.0.area
        }
        fn valve_plate_radius(&self) -> f64 {
            self.0.rb
        }
        fn piston(&self, b: f64, p: f64) -> PistonKinematics {
            self.0.piston(b, p)
        }
        fn displacement(&self, b: f64) -> f64 {
            self.0.displacement(b)
        }
        fn pressure_torque(&self, b: f64, f: f64, y: f64) -> f64 {
            self.0.pressure_torque(b, f, y)
        }
        fn parameters(&self) -> Vec<(&'static str, f64)> {
            self.0.parameters()
        }
        fn equations_html(&self) -> String {
            String::new()
        }
    }
    let mut g = c24();
    g.cgheight = g.lp; // all mass at the head
    let ax = Axial(g.clone());
    let w = 200.0;
    let (j1, t1) = g.inertia(0.5, 2.0, 0.1, w, 0.0);
    let (j2, t2) = ax.inertia(0.5, 2.0, 0.1, w, 0.0);
    println!(
        "head mass, 28.6 deg, dbeta 2 rad/s: exact (j, t) = ({j1:.4e} kg.m2, {t1:.3} N.m), axial-only default = ({j2:.4e}, {t2:.3})"
    );
    // the torques agree closely here (the rigid turn of the heads about C
    // adds no velocity-squared torque), the reflected inertia does not
    assert!(j1 > 2.0 * j2, "the heads turn with the yoke about C");
    assert!((t1 - t2).abs() < 1e-2 * t1.abs());
}

#[test]
fn validation_names_the_parameter() {
    let ok = |rf: f64, rb: f64, d: f64, lp: f64, cg: f64| {
        BentAxisGroup::new("pumping_group.", 9, rf, rb, d, 0.1, lp, cg, 40.0 * DEG)
    };
    assert!(ok(0.044, 0.039, 0.022, 0.055, 0.03).is_ok());
    let e = ok(-0.044, 0.039, 0.022, 0.055, 0.03).unwrap_err();
    assert!(e.contains("pumping_group.Rf"), "{e}");
    let e = ok(0.044, 0.039, 0.0, 0.055, 0.03).unwrap_err();
    assert!(e.contains("pumping_group.d_piston"), "{e}");
    let e = ok(0.044, 0.039, 0.022, 0.055, 0.2).unwrap_err();
    assert!(e.contains("pumping_group.cgheight"), "{e}");
    let e = ok(0.044, 0.010, 0.022, 0.055, 0.03).unwrap_err();
    assert!(e.contains("pumping_group.Rb") && e.contains("tilt"), "{e}");
    let e = BentAxisGroup::new(
        "pumping_group.",
        0,
        0.044,
        0.039,
        0.022,
        0.1,
        0.055,
        0.03,
        0.7,
    )
    .unwrap_err();
    assert!(e.contains("pumping_group.z"), "{e}");
    let e = BentAxisGroup::new(
        "pumping_group.",
        9,
        0.044,
        0.039,
        0.022,
        f64::NAN,
        0.055,
        0.03,
        0.7,
    )
    .unwrap_err();
    assert!(e.contains("pumping_group.mp"), "{e}");
    assert!(c24().equations_html().contains("ellipse"));
    let g = c24();
    let pts = g.points(0.4);
    let (_, h, _) = indep(&g, 0.4, 0.0);
    assert_eq!(pts.len(), 5);
    assert!((pts[1].1[0] - h.x).abs() < 1e-12 && (pts[1].1[1] - h.z).abs() < 1e-12);
    // the stroke seen in the drawing: heads differ by 2 Rf sin(beta) along the axis
    let d = [0.4f64.cos(), -0.4f64.sin()];
    let along = |p: [f64; 2]| p[0] * d[0] + p[1] * d[1];
    assert!((along(pts[3].1) - along(pts[1].1) - 2.0 * g.rf * 0.4f64.sin()).abs() < 1e-12);
    assert_eq!(c24().kind(), "bent_axis");
}
