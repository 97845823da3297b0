//! The structured Jacobian of a machine piece (`Piece::jacobian`: only the
//! columns the right-hand side reads, and in `pistons` mode the piston
//! columns from one piston evaluation each) against the full
//! forward-difference Jacobian, and the held swivel's right-hand side
//! against the free one's at rest.
//!
//! Independent of what it checks: the full Jacobian is formed here, by the
//! test's own loop over every column (not `fd_column`, not
//! `read_columns`), from nothing but `OdeSystem::rhs`; so a column the
//! piece skips although the right-hand side reads it, or a wrong piston
//! column, shows as a difference. The held right-hand side is compared
//! with the general path of a free swivel at zero rate, which shares no
//! code with `held_rhs` above the machine's force and piston sums.

use super::tests::model_with;
use crate::model::machine::{Inputs, Machine};
use crate::model::swivel::SwivelMode;
use crate::sim::machine_piece::{piston_count, Piece, IB, IP, IPHI, IPIST, IQA, IQB, IV, NP};
use crate::sim::{Matrix, OdeSystem, State, NMAX};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

/// The PVplus 360 in pulsation mode `mode` (1 off, 2 mean, 3 table, 4
/// pistons), in valve mode if `valve`.
fn machine(mode: f64, valve: bool) -> Machine {
    let mm = model_with("pvplus_360.json", &[("module.pulsation", mode)]);
    let mut m = mm.machine().unwrap().clone();
    m.valve_mode = valve;
    m
}

/// Inputs at 1500 rpm, 200 bar at port B, the chamber measured at 64 bar,
/// both control edges of chamber A part open (valve mode).
fn inputs() -> Inputs {
    Inputs {
        w: 157.08,
        pa: 1e5,
        pb: 201e5,
        pcase: 1.5e5,
        p_meas: [64e5, 0.0],
        a_p: [2e-6, 0.0],
        a_t: [1e-6, 0.0],
        p_sup: 201e5,
        p_tank: 1e5,
    }
}

/// A state away from any symmetry: 9 deg, moving, an odd shaft angle,
/// the chambers at 58 and 41 bar, in `pistons` mode the chambers a few
/// percent off where the machine starts them (there, at their ports'
/// pressures, the port flows would be zero).
fn state<const N: usize>(m: &Machine, inp: &Inputs, beta: f64) -> State<N> {
    let mut y = [0.0; N];
    y[IB] = beta;
    y[IV] = 0.37;
    y[IPHI] = 0.713;
    y[IP] = 58e5;
    y[IP + 1] = 41e5;
    let np = piston_count(m);
    if np > 0 {
        m.piston_start(inp, y[IPHI], &mut y[IPIST..IPIST + np]);
        for (i, z) in y[IPIST..IPIST + np].iter_mut().enumerate() {
            *z *= 1.0 + 0.01 * (i + 1) as f64;
        }
    }
    y
}

/// The full Jacobian by forward differences of every column, each by the
/// test's own perturbation (relative 1.5e-8, as the integrator's, so that
/// a column the right-hand side reads compares equal to rounding).
fn full_fd<const N: usize>(p: &Piece<N>, y: &State<N>) -> Matrix<N> {
    let n = p.dim();
    let atol = p.atol();
    let mut f0 = [0.0; N];
    p.rhs(y, &mut f0);
    let mut j = [[0.0; N]; N];
    for c in 0..n {
        let d = 1.5e-8 * y[c].abs().max(atol[c] * 1e3).max(1e-12);
        let mut yp = *y;
        yp[c] += d;
        let mut fp = [0.0; N];
        p.rhs(&yp, &mut fp);
        for r in 0..n {
            j[r][c] = (fp[r] - f0[r]) / d;
        }
    }
    j
}

/// Compare `Piece::jacobian` with [`full_fd`] in every swivel mode: a
/// column the piece skips must be exactly zero in the full one (the
/// right-hand side does not read that state); the differenced columns are
/// the same differences; the piston columns (`pistons` mode) agree to the
/// differences' rounding, 1e-6 of the row's largest entry.
fn check<const N: usize>(m: &Machine, label: &str) {
    let inp = inputs();
    let modes = [
        SwivelMode::Free { dir: 1.0 },
        SwivelMode::Free { dir: -1.0 },
        SwivelMode::Stuck,
        SwivelMode::AtMax,
        SwivelMode::AtMin,
    ];
    for mode in modes {
        let beta = match mode {
            SwivelMode::AtMax => m.beta_max,
            SwivelMode::AtMin => m.beta_min,
            _ => 9.0 * DEG,
        };
        let y: State<N> = state(m, &inp, beta);
        let p = Piece::<N> {
            m,
            inp: &inp,
            mode,
            rtol: 1e-6,
            lever: None,
        };
        let n = p.dim();
        let mut f0 = [0.0; N];
        p.rhs(&y, &mut f0);
        let mut j = [[0.0; N]; N];
        let evals = p.jacobian(&y, &f0, n, &mut j).unwrap();
        let full = full_fd(&p, &y);
        let skipped = (0..n).filter(|&c| (0..n).all(|r| j[r][c] == 0.0)).count();
        for r in 0..n {
            let scale = (0..n).map(|c| full[r][c].abs()).fold(0.0, f64::max);
            for c in 0..n {
                let tol = if c >= IPIST { 1e-6 * scale } else { 0.0 };
                assert!(
                    (j[r][c] - full[r][c]).abs() <= tol,
                    "{label}, {}: J[{r}][{c}] = {:e}, full differences {:e}",
                    mode.name(),
                    j[r][c],
                    full[r][c]
                );
            }
        }
        // the skipping must save something where it claims to: a held
        // swivel with measured pressures and no pistons reads no state
        if !m.valve_mode && piston_count(m) == 0 && !matches!(mode, SwivelMode::Free { .. }) {
            assert_eq!(evals, 0, "{label}, {}", mode.name());
            assert_eq!(skipped, n, "{label}, {}", mode.name());
        }
    }
}

#[test]
fn structured_jacobian_equals_the_full_differences() {
    for valve in [false, true] {
        for (mode, name) in [(1.0, "off"), (2.0, "mean"), (3.0, "table")] {
            let m = machine(mode, valve);
            check::<NMAX>(&m, &format!("{name}, valve {valve}"));
        }
        let m = machine(4.0, valve);
        assert!(piston_count(&m) > 0);
        check::<NP>(&m, &format!("pistons, valve {valve}"));
    }
}

/// A held swivel's right-hand side (`held_rhs`, measured pressures) is the
/// general one of a free swivel at zero rate in every state but the
/// swivel's own two, which are zero; bitwise, as both evaluate the same
/// piston sums at the same arguments.
#[test]
fn held_right_hand_side_is_the_free_one_at_rest() {
    let inp = inputs();
    for mode in [1.0, 3.0, 4.0] {
        let m = machine(mode, false);
        let mut y: State<NP> = state(&m, &inp, 9.0 * DEG);
        y[IV] = 0.0;
        let piece = |mode| Piece::<NP> {
            m: &m,
            inp: &inp,
            mode,
            rtol: 1e-6,
            lever: None,
        };
        let (mut held, mut free) = ([f64::NAN; NP], [f64::NAN; NP]);
        piece(SwivelMode::Stuck).rhs(&y, &mut held);
        piece(SwivelMode::Free { dir: 1.0 }).rhs(&y, &mut free);
        assert_eq!((held[IB], held[IV]), (0.0, 0.0));
        assert!(free[IV] != 0.0, "the free swivel must accelerate");
        for k in (IPHI..NP).filter(|&k| k != IV) {
            assert_eq!(held[k].to_bits(), free[k].to_bits(), "mode {mode}, y'[{k}]");
        }
        if piston_count(&m) > 0 {
            assert!(held[IQA] != 0.0 && held[IQB] != 0.0, "{:?}", &held[..IPIST]);
        }
    }
}
