//! `table` mode's lever read once per communication step
//! (`Machine::lever_slice`, `LeverSlice::lever`) against the lookup it
//! stands for, `Machine::pulsation_lever` at every right-hand side.
//!
//! Independent of what it checks: the reference is the per-call grid
//! lookup (`PulsationGrid::moment`, itself tested against the analytic
//! trilinear function in `pulsation_grid`), which shares no code with the
//! slice but the axis search; the slice interpolates the same samples in
//! another order, so the two may differ by rounding only, bounded here at
//! 1e-13 of the largest lever the grid holds.

use super::tests::{machine_files, model};
use crate::model::machine::{Inputs, LeverSlice};
use crate::model::pulsation::PulsationMode;
use crate::slave::{SimModel, VecLogger};

#[test]
fn lever_slice_equals_the_lookup_to_rounding() {
    let mut checked = 0;
    for file in machine_files() {
        let mut mm = model(&file);
        mm.exit_initialization(&mut VecLogger::default()).unwrap();
        let mut m = mm.machine().unwrap().clone();
        m.pulsation = PulsationMode::Table;
        let mut slice = LeverSlice::default();
        let probe = Inputs {
            w: 157.0,
            pb: 200e5,
            ..Default::default()
        };
        if !m.lever_slice(&probe, &mut slice) {
            // only derived grids are sliced
            let grids = [&m.tables.pump, &m.tables.motor]
                .iter()
                .all(|t| t.as_ref().is_some_and(|t| t.grid.is_some()));
            assert!(!grids, "{file}: derived grids must be sliced");
            continue;
        }
        let largest = [&m.tables.pump, &m.tables.motor]
            .iter()
            .filter_map(|t| t.as_ref().and_then(|t| t.grid.as_ref()))
            .flat_map(|g| g.moment.iter())
            .fold(0.0f64, |a, x| a.max(x.abs()))
            * m.scale[3].abs();
        // port B or A pressurised, at zero difference, below the first
        // pressure node and above the last; speeds from standstill to
        // beyond the grid, backwards too
        for (pa, pb) in [
            (1e5, 201e5),
            (301e5, 2e5),
            (50e5, 50e5),
            (1e5, 3e5),
            (0.0, 900e5),
        ] {
            // (1.0: within the pump and motor tables' blend)
            for w in [0.0, 1.0, 40.0, 157.0, -157.0, 400.0] {
                let inp = Inputs {
                    w,
                    pa,
                    pb,
                    ..Default::default()
                };
                assert!(m.lever_slice(&inp, &mut slice));
                for k in 0..200 {
                    // swivel angles over and beyond the grid, either sign;
                    // shaft angles over several turns, negative too
                    let beta = -0.5 + 1.0 * (k as f64 * 0.618_034).fract();
                    let phi = -20.0 + 40.0 * (k as f64 * 0.414_214).fract();
                    let a = m.sliced_lever(&slice, &inp, beta, phi);
                    let b = m.pulsation_lever(&inp, beta, phi);
                    assert!(
                        (a - b).abs() <= 1e-13 * largest,
                        "{file}: pa {pa}, pb {pb}, w {w}, beta {beta}, phi {phi}: {a:e} vs {b:e}"
                    );
                }
            }
        }
        // not in the modes whose lever is not the table's at the shaft angle
        for mode in [
            PulsationMode::Off,
            PulsationMode::Mean,
            PulsationMode::Pistons,
        ] {
            m.pulsation = mode;
            assert!(!m.lever_slice(&probe, &mut slice), "{file}: {mode:?}");
        }
        checked += 1;
    }
    assert!(checked >= 2, "only {checked} machines with derived grids");
}
