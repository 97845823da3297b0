//! Steady efficiencies at a held swivel angle: volumetric, hydromechanical
//! and overall, over pressure at three speeds and over swivel angle.
//!
//! Each point is one fresh instance of the FMU's model with
//! `swivel.beta_start` at the angle, the ports at the operating pressures
//! and `module.pulsation = off` (mean flows: the ripple is the subject of
//! the flow-ripple section); the values are the outputs after
//! `fmi2ExitInitializationMode`, where the swivel is at rest: the steady
//! state at that angle, since the port flows and the shaft torque depend
//! only on the angle, the speed and the port pressures.

use std::f64::consts::TAU;

use super::rig::{Rig, PULSATION_OFF};
use super::Operation;

/// Low-pressure side (inlet of a pump, outlet of a motor) and case [Pa abs].
pub const P_LOW: f64 = 1e5;

/// Relative tolerance of the runs (the outputs at t = 0 do not depend on it).
const RTOL: f64 = 1e-6;

/// One operating point: what was set and what the model gave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Pressure difference across the ports [Pa].
    pub dp: f64,
    /// Shaft speed [rad/s].
    pub speed: f64,
    /// Swivel angle [rad].
    pub beta: f64,
    /// Volumetric efficiency [1].
    pub eta_v: f64,
    /// Hydromechanical efficiency [1].
    pub eta_hm: f64,
    /// Overall efficiency [1].
    pub eta_t: f64,
    /// Shaft torque (the FMU's `shaft_torque`, positive into the machine) [N.m].
    pub torque: f64,
    /// Mechanical power into the machine at the shaft (`power.shaft`) [W].
    pub power_shaft: f64,
    /// Flow on the high-pressure side: delivered (pump) or taken in (motor) [m3/s].
    pub flow: f64,
    /// `power.loss` [W].
    pub power_loss: f64,
}

/// Evaluate one point: `dp` [Pa], `speed` [rad/s], `beta` [rad].
pub fn point(rig: &Rig, op: Operation, dp: f64, speed: f64, beta: f64) -> Result<Point, String> {
    // the case is at the low pressure, so the net hydraulic power is dp
    // times the flow
    let mut run = rig.operating_point(op, (dp, speed, beta), PULSATION_OFF)?;
    run.initialize(RTOL)?;
    let disp = run.get("displacement")?;
    let torque = run.get("shaft_torque")?;
    let q_geo = disp * speed / TAU;
    let t_ideal = disp * dp / TAU;
    let (flow, eta_v, eta_hm) = match op {
        Operation::Pump => {
            let q_out = -run.get("Q_B")?;
            (q_out, q_out / q_geo, t_ideal / torque)
        }
        Operation::Motor => {
            let q_in = run.get("Q_A")?;
            (q_in, q_geo / q_in, -torque / t_ideal)
        }
    };
    Ok(Point {
        dp,
        speed,
        beta,
        eta_v,
        eta_hm,
        eta_t: eta_v * eta_hm,
        torque,
        power_shaft: run.get("power.shaft")?,
        flow,
        power_loss: run.get("power.loss")?,
    })
}

/// The operating grid: rated pressure and speed, the swivel range.
#[derive(Debug, Clone, Copy)]
pub struct Grid {
    /// Rated pressure difference [Pa].
    pub dp_rated: f64,
    /// Rated speed [rad/s].
    pub speed_rated: f64,
    /// Largest positive swivel angle [rad].
    pub beta_max: f64,
    /// Smallest swivel angle of the sweep [rad] (> 0).
    pub beta_low: f64,
}

/// Fractions of the rated pressure of the pressure sweep.
pub const PRESSURE_FRACTIONS: [f64; 10] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0];
/// Fractions of the rated speed of the three speed curves (see [`speed_at`]).
pub const SPEED_FRACTIONS: [f64; 3] = [1.0 / 3.0, 2.0 / 3.0, 1.0];
/// Points of the swivel sweep.
pub const N_ANGLES: usize = 8;

/// The speed of a curve [rad/s]: the rated speed, or a fraction of it
/// rounded to 100 rpm as a catalogue would give it (1167 rpm -> 1200 rpm).
pub fn speed_at(g: &Grid, fraction: f64) -> f64 {
    if fraction >= 1.0 {
        return g.speed_rated;
    }
    let rpm = fraction * g.speed_rated * 60.0 / TAU;
    let rounded = ((rpm / 100.0).round() * 100.0).max(100.0);
    rounded * TAU / 60.0
}

/// Efficiencies over pressure at full angle, one row per pressure, one
/// column per speed of [`SPEED_FRACTIONS`].
pub fn over_pressure(rig: &Rig, op: Operation, g: &Grid) -> Result<Vec<[Point; 3]>, String> {
    PRESSURE_FRACTIONS
        .iter()
        .map(|f| {
            let row = SPEED_FRACTIONS
                .iter()
                .map(|s| point(rig, op, f * g.dp_rated, speed_at(g, *s), g.beta_max))
                .collect::<Result<Vec<Point>, String>>()?;
            Ok([row[0], row[1], row[2]])
        })
        .collect()
}

/// Efficiencies over the swivel angle at rated pressure and speed.
pub fn over_angle(rig: &Rig, op: Operation, g: &Grid) -> Result<Vec<Point>, String> {
    (0..N_ANGLES)
        .map(|i| {
            let f = i as f64 / (N_ANGLES - 1) as f64;
            let beta = g.beta_low + f * (g.beta_max - g.beta_low);
            point(rig, op, g.dp_rated, g.speed_rated, beta)
        })
        .collect()
}
