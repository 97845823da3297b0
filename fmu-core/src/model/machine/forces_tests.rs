//! `Machine::forces` shares one `sin_cos` of the swivel angle among the
//! mechanisms and the pumping group (`Mechanism::kinematics_sc`,
//! `PumpingGroup::inertia_sc`): the values must be bitwise those of each
//! module evaluated on its own at that angle.
//!
//! Independent of what it checks: the expected values come from each
//! module's own `kinematics` and `inertia` (which compute their own
//! `sin_cos` and are verified against independent closures in the modules'
//! tests), assembled here into the setting pistons' positions and rates,
//! the servo spring's torque and the pumping group's share of the
//! inertia, not through `forces`.

use super::tests::{machine_files, model};
use crate::slave::{SimModel, VecLogger};
use std::f64::consts::PI;

#[test]
fn forces_share_the_angle_bitwise() {
    let deg = PI / 180.0;
    for file in machine_files() {
        let mut mm = model(&file);
        mm.exit_initialization(&mut VecLogger::default()).unwrap();
        let m = mm.machine().unwrap().clone();
        let inp = crate::model::machine::Inputs {
            w: 157.0,
            pa: 1e5,
            pb: 200e5,
            pcase: 1e5,
            p_meas: [40e5, 30e5],
            ..Default::default()
        };
        let (dbeta, phi) = (0.4, 0.3);
        for k in 0..=8 {
            let beta = m.beta_min + (m.beta_max - m.beta_min) * k as f64 / 8.0 + 1e-3 * deg;
            let f = m.forces(&inp, beta, dbeta, phi, [0.0; 2]);
            for (i, sp) in m.pistons.iter().enumerate() {
                let kin = sp.mechanism.kinematics(beta);
                assert_eq!(
                    f.pistons[i].x.to_bits(),
                    kin.x.to_bits(),
                    "{file}, piston {i}"
                );
                assert_eq!(
                    f.pistons[i].dx.to_bits(),
                    kin.dx.to_bits(),
                    "{file}, piston {i}"
                );
            }
            if let Some(s) = &m.spring {
                let ks = s.mechanism.kinematics(beta);
                assert_eq!(
                    (f.f_spring * ks.dx).to_bits(),
                    f.t_spring.to_bits(),
                    "{file}"
                );
                let free = m.scale[1] * s.k * (s.free_length - s.length(ks.x)).max(0.0);
                assert_eq!(free.to_bits(), f.f_spring.to_bits(), "{file}");
            }
            let (j_pg, t_pg) = m.group.inertia(beta, dbeta, phi, inp.w, 0.0);
            assert_eq!((m.scale[2] * t_pg).to_bits(), f.t_group.to_bits(), "{file}");
            let j_sp: f64 = f.pistons[..m.pistons.len()]
                .iter()
                .zip(&m.pistons)
                .map(|(p, sp)| sp.mass * p.dx * p.dx)
                .sum();
            let j_eff = m.j_swivel + j_sp + m.scale[2] * j_pg;
            assert_eq!(j_eff.to_bits(), f.j_eff.to_bits(), "{file}");
        }
    }
}
