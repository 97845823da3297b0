//! Checks of the piston model (issue 16, part 3), each against something the
//! model does not compute: closed forms of the kinematic flow ripple, finite
//! differences of the chamber volumes, the energy balance's separately
//! integrated terms.

use std::f64::consts::{PI, TAU};

use super::*;
use crate::model::pumping_group::bent_axis::BentAxisGroup;
use crate::model::pumping_group::inline::InlineGroup;

const DEG: f64 = PI / 180.0;

fn inline(z: usize) -> InlineGroup {
    InlineGroup {
        z,
        r: 0.07,
        area: PI * 0.0316 * 0.0316 / 4.0,
        m: 0.5,
        a: 0.0,
        e: 0.0,
    }
}

/// A chamber of `g` with the swivel range `[0, beta_max]`, dead volume 5 %
/// of one piston's swept volume at `beta_max`, stiff oil without air, no
/// leakage, ports switching at the dead centres.
fn kinematic_chamber(g: &dyn PumpingGroup, beta_max: f64) -> DisplacementChamber<'_> {
    let swept = g.displacement(beta_max).abs() / g.pistons() as f64;
    // a test's chamber lives for the test: leaked so that it can borrow
    let plate: &'static ValvePlate = Box::leak(Box::new(ValvePlate::ideal_switching()));
    let fluid: &'static Fluid = Box::leak(Box::new(Fluid::oil_only(1e12, 870.0)));
    DisplacementChamber {
        group: g,
        plate,
        fluid,
        v_dead: 0.05 * swept,
        s_max: innermost_position(g, 0.0, beta_max),
        cd: 0.7,
        dp_t: 0.2e5,
        k_gap: 0.0,
    }
}

/// The port-B flow out of the machine at `n` shaft angles, summed over the
/// pistons from one chamber's cycle (`n` a multiple of `z`).
fn port_b_flow(c: &SteadyCycle, z: usize) -> Vec<f64> {
    let n = c.flows.len();
    (0..n)
        .map(|j| (0..z).map(|i| -c.flows[(j + i * n / z) % n].q_b).sum())
        .collect()
}

/// Kinematic limit: the port flow's non-uniformity `(max - min)/mean`
/// against the closed form of the sum of half-sines (odd z
/// `(pi/2z) tan(pi/4z)`, even z `(pi/z) tan(pi/2z)`), with every kink and
/// maximum on the sample grid (`n = 2 z m`); and its spectrum over a
/// revolution (a plain DFT of the samples): no line below `2 z` (odd) or `z`
/// (even) harmonics of the shaft speed apart from the mean.
#[test]
fn kinematic_limit_reproduces_the_closed_form_ripple() {
    for (z, want_pct) in [(7usize, 2.528), (8, 7.811), (9, 1.527)] {
        let g = inline(z);
        let beta = 15.0 * DEG;
        let ch = kinematic_chamber(&g, 20.0 * DEG);
        let op = OperatingPoint {
            beta,
            w: 157.0,
            p_a: 100e5,
            p_b: 100e5,
            p_case: 1e5,
        };
        let m = 40;
        let t0 = std::time::Instant::now();
        let cyc = steady_cycle(&ch, &op, 2 * z * m, 1e-8, false).unwrap();
        println!(
            "z = {z}: {} revolutions, {} steps, {} rhs, {:?}",
            cyc.revolutions,
            cyc.steps,
            cyc.rhs_evals,
            t0.elapsed()
        );
        let q = port_b_flow(&cyc, z);
        let mean = q.iter().sum::<f64>() / q.len() as f64;
        let (lo, hi) = q
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        let pct = 100.0 * (hi - lo) / mean;
        let zf = z as f64;
        let closed = if z % 2 == 1 {
            PI / (2.0 * zf) * (PI / (4.0 * zf)).tan()
        } else {
            PI / zf * (PI / (2.0 * zf)).tan()
        } * 100.0;
        println!(
            "z = {z}: non-uniformity {pct:.4} % (closed form {closed:.4} %, issue {want_pct} %)"
        );
        assert!((pct - closed).abs() < 0.01, "z = {z}: {pct} vs {closed}");
        assert!((closed - want_pct).abs() < 1e-3);
        // the mean is the geometric flow z A 2 R tan(beta) n, up to the
        // rectangle rule's error over the kinks (O(1/n^2): 1e-5 here)
        let geo = g.displacement(beta) * op.w / TAU;
        assert!((mean / geo - 1.0).abs() < 1e-4, "mean {mean} vs {geo}");
        let first = if z % 2 == 1 { 2 * z } else { z };
        let nq = q.len() as f64;
        for k in 1..first {
            let (mut re, mut im) = (0.0, 0.0);
            for (j, x) in q.iter().enumerate() {
                let a = TAU * (k * j) as f64 / nq;
                re += x * a.cos();
                im += x * a.sin();
            }
            let amp = 2.0 * (re * re + im * im).sqrt() / nq;
            assert!(
                amp <= 1e-6 * mean,
                "z = {z}: harmonic {k} at {:.2e} of the mean",
                amp / mean
            );
        }
    }
}

/// Virtual work: the pistons' swivel moment `sum p_i dV_i/dbeta` against a
/// central finite difference of `sum p_i V_i(beta)` at frozen pressures,
/// inline and bent axis, both signs of beta; and, for the inline group, the
/// table form `pressure_torque(beta, F, y)` (its own closed form) against
/// the same per-piston sum.
#[test]
fn swivel_moment_is_the_virtual_work_of_the_chamber_pressures() {
    let bent = BentAxisGroup::new(
        "pumping_group.",
        9,
        0.0405,
        0.03915,
        0.022,
        0.1,
        0.085,
        0.03,
        45.0 * DEG,
    )
    .unwrap();
    let inl = inline(9);
    let groups: [&dyn PumpingGroup; 2] = [&inl, &bent];
    for g in groups {
        let ch = kinematic_chamber(g, 25.0 * DEG);
        let z = g.pistons();
        for beta in [18.0 * DEG, -12.0 * DEG] {
            // pressures of a plausible cycle: high over the delivery half
            let p = |theta: f64| 1e5 + 250e5 * (0.5 + 0.5 * (theta - 0.3).sin()).powi(3);
            let phi = 0.37;
            let angles: Vec<f64> = (0..z).map(|i| phi + TAU * i as f64 / z as f64).collect();
            let moment: f64 = angles
                .iter()
                .map(|&t| -p(t) * g.piston_area() * g.piston(beta, t).s_b)
                .sum();
            let work = |b: f64| -> f64 {
                angles
                    .iter()
                    .map(|&t| p(t) * ch.volume(b, 0.0, t, 0.0).0)
                    .sum()
            };
            let h = 1e-6;
            let fd = (work(beta + h) - work(beta - h)) / (2.0 * h);
            let scale: f64 = angles
                .iter()
                .map(|&t| (p(t) * g.piston_area() * g.piston(beta, t).s_b).abs())
                .sum();
            let rel = (moment - fd).abs() / scale;
            println!(
                "{} at {:.0} deg: moment {moment:.3} N.m, FD {fd:.3}: {rel:.2e}",
                g.kind(),
                beta.to_degrees()
            );
            assert!(rel < 1e-7, "{}: {rel:.2e}", g.kind());
            if g.kind() == "inline" {
                let f: f64 = angles.iter().map(|&t| g.piston_area() * p(t)).sum();
                let fy: f64 = angles
                    .iter()
                    .map(|&t| g.piston_area() * p(t) * g.valve_plate_radius() * t.cos())
                    .sum();
                let tab = g.pressure_torque(beta, f, fy / f);
                assert!((tab - moment).abs() < 1e-9 * scale, "{tab} vs {moment}");
            }
        }
    }
}

/// Energy over a steady revolution (200 bar, the assumed valve plate, oil
/// with air, gap leakage): the piston work equals the ports' work done on
/// the oil plus the dissipation plus the change of stored energy, each
/// integrated as its own state; residual at most 1e-6 of the piston work at
/// rtol 1e-10. The stored energy's cyclic integral does not vanish: it is a
/// named term of its own.
#[test]
fn cycle_energy_balance_closes() {
    let g = inline(9);
    let (plate, fluid) = (
        ValvePlate::assumed(),
        Fluid {
            k_oil: 1.6e9,
            r0: 0.001,
            p0: 1e5,
            n: 1.0,
            p_release: 1e4,
            rho0: 870.0,
        },
    );
    let ch = DisplacementChamber {
        group: &g,
        plate: &plate,
        fluid: &fluid,
        v_dead: 11e-6,
        s_max: innermost_position(&g, 0.0, 20.0 * DEG),
        cd: 0.7,
        dp_t: 0.2e5,
        k_gap: 5e-13,
    };
    for (p_a, p_b, w) in [
        (1e5, 201e5, 157.0),
        (201e5, 1e5, 157.0),
        (1e5, 201e5, -157.0),
    ] {
        let op = OperatingPoint {
            beta: 18.0 * DEG,
            w,
            p_a,
            p_b,
            p_case: 1e5,
        };
        let c = steady_cycle(&ch, &op, 3600, 1e-10, true).unwrap();
        let e = c.energy;
        let residual = e.piston + e.ports - e.dissipated - e.stored;
        println!(
            "p_A {:.0} bar, p_B {:.0} bar, w {w}: piston {:.4} J, ports {:.4} J, dissipated {:.4e} J, stored {:.4e} J, residual {:.2e} ({} revolutions, {} steps)",
            p_a / 1e5, p_b / 1e5, e.piston, e.ports, e.dissipated, e.stored,
            residual / e.piston.abs(), c.revolutions, c.steps
        );
        assert!(residual.abs() <= 1e-6 * e.piston.abs(), "{residual:.3e}");
        assert!(e.dissipated > 0.0, "openings and gap dissipate");
    }
}
