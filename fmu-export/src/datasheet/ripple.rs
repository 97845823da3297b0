//! Flow ripple at the rated point from the piston-resolved model
//! (`module.pulsation = pistons`: every displacement chamber a state).
//!
//! Slow (several CPU seconds per simulated second), so a short run at a
//! looser tolerance: [`WARM_REVS`] revolutions to settle from the start
//! state, then [`REVS`] revolutions sampled [`SAMPLES_PER_PISTON`] times per
//! piston period; the spectrum is the discrete Fourier transform over those
//! whole revolutions, read at the shaft orders.

use std::f64::consts::TAU;

use super::rig::{Rig, PULSATION_PISTONS};
use super::Operation;

/// Relative tolerance of the ripple run.
pub const RTOL: f64 = 1e-4;
/// Revolutions run before sampling.
pub const WARM_REVS: usize = 2;
/// Revolutions sampled.
pub const REVS: usize = 3;
/// Samples per piston period (z of them per revolution).
pub const SAMPLES_PER_PISTON: usize = 32;
/// Highest shaft order in the spectrum, in multiples of z.
pub const ORDERS_PER_Z: usize = 4;

/// The sampled flow and its spectrum.
#[derive(Debug, Clone, PartialEq)]
pub struct Ripple {
    /// Number of pistons.
    pub z: usize,
    /// Shaft speed [rad/s].
    pub speed: f64,
    /// Communication step of the run [s].
    pub h: f64,
    /// Samples (shaft revolutions since sampling began, at the end of each
    /// step; flow on the high-pressure side [m3/s], the FMU's `Q_B_step` /
    /// `Q_A_step`: the volume of the step over its length, so the samples
    /// average the flow between them instead of aliasing its spikes).
    pub trace: Vec<(f64, f64)>,
    /// Mean flow [m3/s].
    pub mean: f64,
    /// Peak-to-peak flow [m3/s].
    pub peak_to_peak: f64,
    /// Amplitude of each shaft order 1 ..= ORDERS_PER_Z z [m3/s].
    pub orders: Vec<f64>,
}

/// Run the piston-resolved model at `dp` [Pa], `speed` [rad/s], full angle.
pub fn ripple(rig: &Rig, op: Operation, dp: f64, speed: f64, beta: f64) -> Result<Ripple, String> {
    let z = rig.start_int("pumping_group.z")?.max(1) as usize;
    let mut run = rig.operating_point(op, (dp, speed, beta), PULSATION_PISTONS)?;
    run.initialize(RTOL)?;
    let per_rev = z * SAMPLES_PER_PISTON;
    let h = TAU / speed.abs() / per_rev as f64;
    for _ in 0..WARM_REVS * per_rev {
        run.step(h)?;
    }
    let n = REVS * per_rev;
    let mut trace = Vec::with_capacity(n);
    for i in 0..n {
        run.step(h)?;
        let q = match op {
            Operation::Pump => -run.get("Q_B_step")?,
            Operation::Motor => run.get("Q_A_step")?,
        };
        trace.push(((i + 1) as f64 / per_rev as f64, q));
    }
    let flows: Vec<f64> = trace.iter().map(|s| s.1).collect();
    let mean = flows.iter().sum::<f64>() / n as f64;
    let max = flows.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let min = flows.iter().cloned().fold(f64::INFINITY, f64::min);
    let orders = (1..=ORDERS_PER_Z * z)
        .map(|k| amplitude(&flows, k * REVS))
        .collect();
    Ok(Ripple {
        z,
        speed,
        h,
        trace,
        mean,
        peak_to_peak: max - min,
        orders,
    })
}

/// Amplitude of the `bin`-th harmonic of the samples over their whole
/// length (bin = shaft order times the revolutions sampled).
pub fn amplitude(x: &[f64], bin: usize) -> f64 {
    let n = x.len() as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for (i, v) in x.iter().enumerate() {
        let a = TAU * (bin * i) as f64 / n;
        re += v * a.cos();
        im -= v * a.sin();
    }
    2.0 * (re * re + im * im).sqrt() / n
}
