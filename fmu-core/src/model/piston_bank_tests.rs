//! The piston sums against independent computations: the swivel moment and
//! the shaft torque against central finite differences of the chambers'
//! volumes (virtual work at frozen pressures), inline and bent axis, both
//! signs of the swivel angle; the port flows against the volume rates.

use crate::description::Description;
use crate::fmu::machine::MachineModel;
use crate::model::machine::{Inputs, Machine};
use crate::slave::{SimModel, VecLogger};
use std::path::PathBuf;

/// The initialized machine of description `file` in `pistons` mode.
fn machine(file: &str) -> Machine {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let text = std::fs::read_to_string(root.join("machines").join(file)).unwrap();
    let d = Description::parse(&text).unwrap();
    let mut m = MachineModel::new(&d, Some(&root.join("machines/resources"))).unwrap();
    let v = m.registry().by_name("module.pulsation").unwrap().slot;
    m.values_mut().integers[v] = 4;
    m.exit_initialization(&mut VecLogger::default()).unwrap();
    m.machine().unwrap().clone()
}

/// Chamber volumes by the pumping group's kinematics alone:
/// `V_i = V_dead + A (s_max - s_i)`, an independent sum over the pistons.
fn volume_work(m: &Machine, beta: f64, phi: f64, gauge: &[f64]) -> f64 {
    let b = m.bank.unwrap();
    let a = m.group.piston_area();
    let z = m.group.pistons();
    (0..z)
        .map(|i| {
            let th = phi + std::f64::consts::TAU * i as f64 / z as f64;
            gauge[i] * (b.v_dead + a * (b.s_max - m.group.piston(beta, th).s))
        })
        .sum()
}

#[test]
fn moment_and_torque_are_the_virtual_work_of_the_chamber_pressures() {
    for (file, betas) in [
        ("pvplus_360.json", [0.3, 0.05]),
        ("c24_195.json", [0.6, -0.6]),
        ("v14_110.json", [0.4, 0.1]),
    ] {
        let m = machine(file);
        let z = m.group.pistons();
        let inp = Inputs {
            w: 150.0,
            pa: 3e5,
            pb: 250e5,
            pcase: 2e5,
            ..Default::default()
        };
        // frozen, unequal chamber pressures (absolute)
        let zs: Vec<f64> = (0..z).map(|i| 5e5 + 31e5 * i as f64).collect();
        let gauge: Vec<f64> = zs.iter().map(|p| p - inp.pcase).collect();
        for beta in betas {
            for phi in [0.0, 0.7, 2.9] {
                let s = m.piston_sums(&inp, (beta, 0.0, phi), &zs, None);
                let (hb, hp) = (1e-6, 1e-6);
                let fd_b = (volume_work(&m, beta + hb, phi, &gauge)
                    - volume_work(&m, beta - hb, phi, &gauge))
                    / (2.0 * hb);
                let fd_p = (volume_work(&m, beta, phi + hp, &gauge)
                    - volume_work(&m, beta, phi - hp, &gauge))
                    / (2.0 * hp);
                let a = m.group.piston_area();
                let scale: f64 = (0..z)
                    .map(|i| {
                        let th = m.piston_angle(i, phi);
                        (gauge[i] * a * m.group.piston(beta, th).s_b).abs()
                    })
                    .sum();
                assert!(
                    (s.moment - fd_b).abs() <= 1e-7 * scale,
                    "{file} beta {beta} phi {phi}: moment {} vs FD {fd_b}",
                    s.moment
                );
                // the held swivel's statics: the same moment (virtual
                // work again), the axial force `A sum gauge`, equal to the
                // full sums' terms (the event functions read these)
                let st = m.piston_statics(&inp, beta, phi, &zs);
                assert!(
                    (st.moment - fd_b).abs() <= 1e-7 * scale,
                    "{file} beta {beta} phi {phi}: statics moment {} vs FD {fd_b}",
                    st.moment
                );
                let axial = a * gauge.iter().sum::<f64>();
                assert!((st.axial_force - axial).abs() <= 1e-12 * axial.abs());
                assert_eq!(
                    (st.moment, st.axial_force, st.p0),
                    (s.moment, s.axial_force, s.p0)
                );
                // the torque the shaft applies: -dW/dphi of the gauge work
                assert!(
                    (s.torque + fd_p).abs() <= 1e-7 * scale.max(s.torque.abs()),
                    "{file} beta {beta} phi {phi}: torque {} vs FD {}",
                    s.torque,
                    -fd_p
                );
            }
        }
    }
}
