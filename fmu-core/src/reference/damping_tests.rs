//! The PVplus 360 under its MMC with the full pulsation table (`module.
//! pulsation = table`): the setting loop damped by physics (seal friction,
//! clearance shear, damping bore, transient flow forces), no artificial
//! spool damping.
//!
//! The criterion for "no limit cycle" is independent of the model: a
//! response forced by the pulsation alone is periodic with the piston pitch
//! (the table repeats every `2 pi / z` of shaft angle), so samples taken
//! once per pitch are constant; a limit cycle (or an unsettled transient)
//! is not synchronous with the pitch and spreads them. The same criterion
//! is shown to fail on the loop without its damping.

use super::mmc::mmc_load_steps_with;

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Piston pitch of the PVplus 360 at the study's shaft speed [s]: z = 9
/// pistons (its pulsation table's period), 1500 rpm.
const PITCH: f64 = 60.0 / 1500.0 / 9.0;
/// Samples per pitch.
const PER_PITCH: usize = 40;
/// Pitches in the judged window (the last 0.1 s of the run).
const PITCHES: usize = 22;

/// Columns of the study's rows (time first, then `MMC_RECORD`).
const BETA: usize = 2;
const CHAMBER: usize = 6;

struct Judged {
    /// Spread of the once-per-pitch samples of the swivel angle over the
    /// window, over its peak-to-peak there.
    strobe_ratio: f64,
    /// Highest chamber pressure after the start-up (t > 0.1 s) [Pa].
    chamber_peak_late: f64,
    /// Highest chamber pressure of the whole run [Pa].
    chamber_peak: f64,
}

fn judge(p_ref: f64, set: &[(&str, f64)]) -> Judged {
    let mut s = vec![("pump.module.pulsation", 3.0), ("mmc.p_ref", p_ref)];
    s.extend_from_slice(set);
    let rows = mmc_load_steps_with(&root(), PITCH / PER_PITCH as f64, None, 1e-7, &s).unwrap();
    let n = rows.len();
    let strobe: Vec<f64> = (0..PITCHES)
        .map(|k| rows[n - 1 - PER_PITCH * k][BETA])
        .collect();
    let span = |v: &mut dyn Iterator<Item = f64>| {
        let (lo, hi) = v.fold((f64::MAX, f64::MIN), |(l, h), x| (l.min(x), h.max(x)));
        hi - lo
    };
    let window = span(&mut rows[n - PER_PITCH * PITCHES..].iter().map(|r| r[BETA]));
    let peak = |from: f64| {
        rows.iter()
            .filter(|r| r[0] > from)
            .map(|r| r[CHAMBER])
            .fold(f64::MIN, f64::max)
    };
    Judged {
        strobe_ratio: span(&mut strobe.into_iter()) / window,
        chamber_peak_late: peak(0.1),
        chamber_peak: peak(-1.0),
    }
}

#[test]
fn pvplus_360_under_the_mmc_with_the_pulsation_table_has_no_limit_cycle() {
    // the study's load steps (100 -> 350 -> 100 L/min at 200 bar) at the
    // settings 100, 200, 300 bar, the library's parameters (MMC spool
    // damping: the clearance shear and the damping bore)
    for p_ref in [100e5, 200e5, 300e5] {
        let j = judge(p_ref, &[]);
        eprintln!(
            "{:.0} bar: once-per-pitch spread {:.3}, chamber peak {:.1} bar (after 0.1 s {:.1} bar)",
            p_ref * 1e-5,
            j.strobe_ratio,
            j.chamber_peak * 1e-5,
            j.chamber_peak_late * 1e-5
        );
        // a limit cycle gives 0.8 .. 0.96 (docs/controllers.md)
        assert!(
            j.strobe_ratio < 0.25,
            "{} bar: once-per-pitch spread {:.3} of the ripple",
            p_ref * 1e-5,
            j.strobe_ratio
        );
        // issue 17: no chamber pressure above 1.2 x the setting (the load
        // orifice is sized for 200 bar, so at 100 bar the start-up
        // pressurises the line to 160 bar: judged after it there, over the
        // whole run at the study's own 200 bar)
        let peak = if p_ref == 200e5 {
            j.chamber_peak
        } else {
            j.chamber_peak_late
        };
        assert!(
            peak <= 1.2 * p_ref,
            "{} bar: chamber peak {} bar",
            p_ref * 1e-5,
            peak * 1e-5
        );
    }
    // the criterion can fail: without the seal's viscous friction, the
    // damping bore and the transient flow forces the spool, chamber and
    // swivel limit-cycle
    let j = judge(
        300e5,
        &[
            ("pump.setting_piston_A.seal_viscous", 0.0),
            ("mmc.flow_force.damping_length_PA", 0.0),
            ("mmc.flow_force.damping_length_AT", 0.0),
            ("mmc.damping_orifice.d", 0.0),
        ],
    );
    eprintln!(
        "300 bar undamped: once-per-pitch spread {:.3}",
        j.strobe_ratio
    );
    assert!(j.strobe_ratio > 0.5, "{:.3}", j.strobe_ratio);
}
