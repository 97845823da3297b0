//! The valve plate: the opening area of a cylinder port onto kidney A and
//! onto kidney B as a function of the port's angle.
//!
//! Angles `theta` are the piston's shaft angle from its bottom dead centre
//! (BDC) in the direction of positive rotation, as in
//! [`crate::model::pumping_group`]. With positive speed and swivel angle a
//! piston delivers over `0 < theta < pi`, so kidney B (the pump's outlet)
//! lies there and kidney A over `pi < theta < 2 pi`.
//!
//! ## Geometry (one parametrisation, every series)
//! - The cylinder port is a slot of angular width `port_width`; fully open
//!   onto a kidney its flow area is `port_area`.
//! - The kidneys are separated by a land (bridge) of angular width `land` at
//!   each dead centre. Kidney B spans `[land/2, pi - land/2]`, kidney A
//!   `[pi + land/2, 2 pi - land/2]`, both turned by `index` in the direction
//!   of rotation. One land width for both dead centres keeps the plate
//!   symmetric under a half-turn (kidney A is kidney B turned by `pi`): the
//!   machine's tables rely on that symmetry for port A (see
//!   `Machine::pulsation_lever`).
//! - A land wider than the port closes the port for `land - port_width` of
//!   its travel at each dead centre: the piston compresses (after BDC) or
//!   expands (after TDC) its trapped oil. A positive `index` moves that
//!   closed travel after the dead centre: pre-compression and
//!   pre-decompression of a pump at positive speed.
//! - A triangular (V) relief groove of angular length `groove_length` runs
//!   from each kidney's leading edge (in the direction of rotation) into the
//!   land. The port's leading edge, `x` into the groove, opens the flow
//!   area `groove_area (x/groove_length)^2` (a V-groove's cross-section at
//!   the port edge grows with both its depth and its width, so with `x^2`).
//!
//! Opening area onto a kidney: `min(port_area, port_area o/port_width +
//! groove)`, `o` the angular overlap of the port with the kidney, the groove
//! term counted while the port still covers the groove (it is continuous
//! where the port's trailing edge leaves the groove: the port is fully open
//! there).
//!
//! Provenance: no manufacturer valve-plate data exist in this project; every
//! default is `assumed` and the areas are given as ratios to the piston
//! area so that one rule serves every size.

use std::f64::consts::{PI, TAU};

use crate::params::{declare_params, Provenance};

const DEG: f64 = PI / 180.0;

declare_params! {
    /// The valve plate's geometry (names after the prefix `valve_plate.`).
    pub struct ValvePlate(group: &'static str) {
        port_width: "valve_plate.port_width", "rad", group, "Angular width of the cylinder port on the valve-plate face".range(1.0 * DEG, 60.0 * DEG).display("deg").default(24.0 * DEG, Provenance::Assumed, "typical kidney-shaped cylinder port; no manufacturer data");
        land: "valve_plate.land", "rad", group, "Angular width of the land between the kidneys at each dead centre (wider than the port: positive overlap)".range(1.0 * DEG, 90.0 * DEG).display("deg").default(28.0 * DEG, Provenance::Assumed, "4 deg positive overlap over the port; no manufacturer data");
        index: "valve_plate.index", "rad", group, "Rotation of both kidneys in the direction of rotation (positive: pre-compression of a pump at positive speed)".range(-20.0 * DEG, 20.0 * DEG).display("deg").default(2.0 * DEG, Provenance::Assumed, "pump timing; no manufacturer data");
        groove_length: "valve_plate.groove_length", "rad", group, "Angular length of the V relief groove ahead of each kidney's leading edge".range(0.0, 30.0 * DEG).display("deg").default(8.0 * DEG, Provenance::Assumed, "typical silencing groove; no manufacturer data");
        groove_area_ratio: "valve_plate.groove_area_ratio", "1", group, "Flow area of a relief groove at the kidney edge over the piston area".range(0.0, 0.5).default(0.005, Provenance::Assumed, "no manufacturer data");
        port_area_ratio: "valve_plate.port_area_ratio", "1", group, "Flow area of a fully open cylinder port over the piston area".range(0.01, 2.0).default(0.4, Provenance::Assumed, "no manufacturer data");
    }
}

/// Which kidney.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kidney {
    A,
    B,
}

impl ValvePlate {
    /// Start and end angle [rad] of a kidney (end > start, start in
    /// `[0, 2 pi)` up to the index).
    pub fn kidney(&self, k: Kidney) -> (f64, f64) {
        let half = 0.5 * self.land;
        let (a, b) = match k {
            Kidney::B => (half, PI - half),
            Kidney::A => (PI + half, TAU - half),
        };
        (a + self.index, b + self.index)
    }

    /// Opening area [m2] of the cylinder port at angle `theta` [rad] onto
    /// kidney `k`, for a piston of area `piston_area` [m2].
    pub fn opening(&self, k: Kidney, theta: f64, piston_area: f64) -> f64 {
        let (k1, k2) = self.kidney(k);
        let w = self.port_width;
        // the port's leading edge, measured from the groove tip, in [0, 2 pi);
        // its trailing edge may lie before the tip (negative)
        let tip = k1 - self.groove_length;
        let lead = (theta + 0.5 * w - tip).rem_euclid(TAU);
        let trail = lead - w;
        let port = self.port_area_ratio * piston_area;
        // overlap with the kidney, [L, L + (k2 - k1)] from the tip
        let (s, e) = (self.groove_length, self.groove_length + (k2 - k1));
        let overlap = (lead.min(e) - trail.max(s)).max(0.0);
        let mut area = port * overlap / w;
        if trail < self.groove_length && self.groove_length > 0.0 {
            let x = lead.min(self.groove_length) / self.groove_length;
            area += self.groove_area_ratio * piston_area * x * x;
        }
        area.min(port)
    }

    /// Angular travel [rad] over which the port is closed to both kidneys
    /// at each dead centre (0: they overlap).
    pub fn closed_travel(&self) -> f64 {
        (self.land - self.port_width - self.groove_length).max(0.0)
    }

    /// The parameters the pulsation tables derive from, as `(name, value)`
    /// in SI units (the table header's `derived_from` lines).
    pub fn fingerprint(&self) -> Vec<(&'static str, f64)> {
        vec![
            ("valve_plate.port_width", self.port_width),
            ("valve_plate.land", self.land),
            ("valve_plate.index", self.index),
            ("valve_plate.groove_length", self.groove_length),
            ("valve_plate.groove_area_ratio", self.groove_area_ratio),
            ("valve_plate.port_area_ratio", self.port_area_ratio),
        ]
    }

    /// A plate whose ports switch between closed and fully open exactly at
    /// the dead centres (vanishing port width and land, no grooves): the
    /// kinematic limit of the checks.
    pub fn ideal_switching() -> ValvePlate {
        ValvePlate {
            port_width: 1e-9,
            land: 1e-9,
            index: 0.0,
            groove_length: 0.0,
            groove_area_ratio: 0.0,
            port_area_ratio: 1.0,
        }
    }

    /// The plate's default geometry (every `assumed` default).
    pub fn assumed() -> ValvePlate {
        ValvePlate {
            port_width: 24.0 * DEG,
            land: 28.0 * DEG,
            index: 2.0 * DEG,
            groove_length: 8.0 * DEG,
            groove_area_ratio: 0.005,
            port_area_ratio: 0.4,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The opening areas against the geometry, each from the test's own
    /// reading of the drawing: fully open inside a kidney, closed on the
    /// land, the groove's quadratic start, the half-turn symmetry.
    #[test]
    fn opening_areas_follow_the_geometry() {
        let vp = ValvePlate::assumed();
        let a = 7.85e-4;
        let port = 0.4 * a;
        let deg = |d: f64| d * DEG;
        // mid-kidney: fully open onto B, closed to A
        assert_eq!(vp.opening(Kidney::B, deg(90.0), a), port);
        assert_eq!(vp.opening(Kidney::A, deg(90.0), a), 0.0);
        assert_eq!(vp.opening(Kidney::A, deg(270.0), a), port);
        // the port centred on BDC + index: land 28, port 24, groove 8 deg:
        // kidney B starts at 16 deg, its groove at 8 deg, the port's leading
        // edge at 14 deg: 6 of 8 deg into the groove, 2 deg short of the kidney
        let g = vp.opening(Kidney::B, deg(2.0), a);
        let want = 0.005 * a * (6.0f64 / 8.0).powi(2);
        assert!((g - want).abs() < 1e-12 * a, "{g} vs {want}");
        // closed to A there: A ends at 360 - 14 + 2 = 348 deg, the trailing edge at 350
        assert_eq!(vp.opening(Kidney::A, deg(2.0), a), 0.0);
        // 6 deg into kidney B directly: overlap 6/24 of the port plus the full groove
        let o = vp.opening(Kidney::B, deg(10.0), a);
        let want = port * 6.0 / 24.0 + 0.005 * a;
        assert!((o - want).abs() < 1e-12 * a, "{o} vs {want}");
        // half-turn symmetry
        for d in (0..360).map(|d| d as f64 + 0.37) {
            let (b, aa) = (
                vp.opening(Kidney::B, deg(d), a),
                vp.opening(Kidney::A, deg(d + 180.0), a),
            );
            assert!((b - aa).abs() < 1e-12 * a, "{d} deg: {b} vs {aa}");
        }
        // continuous everywhere (no jump larger than the slope allows)
        let mut prev = vp.opening(Kidney::B, 0.0, a);
        for i in 1..=36000 {
            let x = vp.opening(Kidney::B, TAU * i as f64 / 36000.0, a);
            assert!(
                (x - prev).abs() < 0.01 * port,
                "jump at {} deg",
                i as f64 / 100.0
            );
            prev = x;
        }
    }
}
