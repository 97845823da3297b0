//! A derived pulsation table over its operating range: the pistons'
//! resultant force and moment over one piston pitch of shaft angle, at the
//! nodes of a grid in swivel angle, pressure difference and shaft speed.
//!
//! Why a grid: the piston model's period-mean moment is far from linear in
//! the pressure difference (the pre-compression through the relief grooves
//! takes a time that does not scale with it) and changes by tens of percent
//! with the speed, so one reference cycle scaled by the pressure cannot
//! stand for the range (measured for the PVplus 360: at 20 deg and 350 bar
//! the mean moment is -287 N.m at 600 rpm, -444 N.m at 1800 rpm).
//!
//! Why one pitch: at a steady point every chamber runs the same cycle
//! shifted by `2 pi / z`, so the sums over the pistons repeat with that
//! period; storing one pitch keeps the files small.
//!
//! Stored per node: the resultant force `F = A sum (p_i - p_low)` and the
//! pistons' swivel moment by virtual work, `M = -A sum (p_i - p_low)
//! ds_i/dbeta` at the node's swivel angle (exact for every pumping group:
//! no resultant-and-lever form in between), each divided by the node's
//! pressure difference (per pascal), so the interpolation is defined down to
//! zero pressure difference (linear from zero below the first node) and
//! flat above the last. Interpolation:
//! linear in shaft angle within the pitch, trilinear in `|beta|`, `|dp|`,
//! `|w|` between nodes, held at the grid's ends in swivel angle and speed.
//!
//! File format (after the table's usual `#` header lines):
//! ```text
//! # grid.beta_deg: 0,5,10,15,20
//! # grid.dp_bar: 35,87.5,175,262.5,350
//! # grid.speed_rpm: 450,900,1350,1800
//! # grid.pitch_points: 60
//! shaft_angle_deg,force_N,swivel_moment_Nm
//! ```
//! then `pitch_points` rows per node, nodes in the order speed, swivel
//! angle, pressure difference (the last running fastest), each node's rows
//! at `k * 360 / (z * pitch_points)` deg, force and moment at the node's
//! pressure difference.

use std::f64::consts::TAU;

/// Header keys of the grid's axes.
pub const GRID_KEYS: [&str; 4] = [
    "grid.beta_deg",
    "grid.dp_bar",
    "grid.speed_rpm",
    "grid.pitch_points",
];
/// The grid's column header.
pub const GRID_HEADER: &str = "shaft_angle_deg,force_N,swivel_moment_Nm";

const RPM: f64 = TAU / 60.0;
const DEG: f64 = std::f64::consts::PI / 180.0;

/// The grid.
#[derive(Debug, Clone, PartialEq)]
pub struct PulsationGrid {
    /// Node swivel angles [rad] (ascending, >= 0).
    pub beta: Vec<f64>,
    /// Node pressure differences [Pa] (ascending, > 0).
    pub dp: Vec<f64>,
    /// Node shaft speeds [rad/s] (ascending, > 0).
    pub speed: Vec<f64>,
    /// Pistons: the pitch is `2 pi / z`.
    pub z: usize,
    /// Samples per pitch.
    pub points: usize,
    /// Force per pascal [N/Pa] and swivel moment per pascal [N.m/Pa],
    /// node-major.
    pub force: Vec<f64>,
    pub moment: Vec<f64>,
    /// Pitch means per node of the force and moment per pascal.
    pub mean_force: Vec<f64>,
    pub mean_moment: Vec<f64>,
}

/// Where a coordinate lies on an axis: the lower node and the weight of the
/// upper one (held at the ends).
#[inline]
fn locate(axis: &[f64], x: f64) -> (usize, f64) {
    let n = axis.len();
    // NaN lands on the first node (the caller's NaN then shows in the result
    // of the step, never as a panic)
    if n == 1 || x <= axis[0] || x.is_nan() {
        return (0, 0.0);
    }
    if x >= axis[n - 1] {
        return (n - 2, 1.0);
    }
    let i = axis
        .partition_point(|&a| a <= x)
        .saturating_sub(1)
        .min(n - 2);
    (i, (x - axis[i]) / (axis[i + 1] - axis[i]))
}

/// Where a shaft angle lies in the pitch: samples per pitch, the samples
/// before and after it, and the weight of the one after.
struct Pitch {
    n: usize,
    i0: usize,
    i1: usize,
    fr: f64,
}

/// The per-pascal samples `m` between two pressure nodes `(d0, d1, weight
/// of d1)` of the node row starting at `row`, at the angle `p`. Why a
/// function forced inline: as a closure called four times the compiler
/// kept it out of line (a call with spills per use, callgrind).
#[inline(always)]
fn along_dp(m: &[f64], p: &Pitch, row: usize, (d0, d1, fd): (usize, usize, f64)) -> f64 {
    let at = |node: usize| {
        let base = node * p.n;
        let (m0, m1) = (m[base + p.i0], m[base + p.i1]);
        m0 + p.fr * (m1 - m0)
    };
    let lo = at(row + d0);
    lo + fd * (at(row + d1) - lo)
}

/// A [`PulsationGrid`] at one pressure difference and speed
/// ([`PulsationGrid::slice_into`]): the moment per pascal over swivel angle
/// and shaft angle. Equal to [`PulsationGrid::moment`] at that pressure
/// difference and speed to rounding (the same linear interpolations in
/// another order; tested to 1e-13 of the grid's largest moment).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct GridSlice {
    beta: Vec<f64>,
    /// Samples per pitch.
    n: usize,
    /// Samples per radian of shaft angle.
    per_rad: f64,
    /// Node-major: `moment[ib * n + k]`.
    moment: Vec<f64>,
}

impl GridSlice {
    /// The swivel moment per pascal [m3/rad] at swivel angle `beta` [rad]
    /// (magnitude used) and shaft angle `phi` [rad].
    #[inline]
    pub fn moment(&self, beta: f64, phi: f64) -> f64 {
        let (ib, fb) = locate(&self.beta, beta.abs());
        let n = self.n;
        // as in `PulsationGrid::moment`
        let pos = phi * self.per_rad;
        let pos = pos - (pos / n as f64).floor() * n as f64;
        let i0 = (pos as usize).min(n - 1);
        let fr = pos - i0 as f64;
        let i1 = if i0 + 1 == n { 0 } else { i0 + 1 };
        let at = |ib: usize| {
            let (m0, m1) = (self.moment[ib * n + i0], self.moment[ib * n + i1]);
            m0 + fr * (m1 - m0)
        };
        let lo = at(ib);
        let hi = at((ib + 1).min(self.beta.len() - 1));
        lo + fb * (hi - lo)
    }
}

impl PulsationGrid {
    fn node(&self, is: usize, ib: usize, id: usize) -> usize {
        (is * self.beta.len() + ib) * self.dp.len() + id
    }

    /// The eight corners around `(beta, dp, w)` with their weights.
    #[inline]
    fn corners(&self, beta: f64, dp: f64, w: f64) -> [(usize, f64); 8] {
        let (ib, fb) = locate(&self.beta, beta);
        let (id, fd) = locate(&self.dp, dp);
        let (is, fs) = locate(&self.speed, w);
        let one = |n: usize, i: usize| (i + 1).min(n - 1);
        let (nb, nd, ns) = (self.beta.len(), self.dp.len(), self.speed.len());
        let mut c = [(0usize, 0.0f64); 8];
        for (k, slot) in c.iter_mut().enumerate() {
            let (s, b, d) = (k >> 2 & 1, k >> 1 & 1, k & 1);
            let ws = if s == 1 { fs } else { 1.0 - fs };
            let wb = if b == 1 { fb } else { 1.0 - fb };
            let wd = if d == 1 { fd } else { 1.0 - fd };
            let node = self.node(
                if s == 1 { one(ns, is) } else { is },
                if b == 1 { one(nb, ib) } else { ib },
                if d == 1 { one(nd, id) } else { id },
            );
            *slot = (node, ws * wb * wd);
        }
        c
    }

    /// Force per pascal [N/Pa] and swivel moment per pascal [N.m/Pa =
    /// m3/rad] at swivel angle `beta` [rad], pressure difference `dp` [Pa],
    /// speed `w` [rad/s] (magnitudes are used) and shaft angle `phi` [rad];
    /// the pitch means when `mean`.
    pub fn resultant(&self, beta: f64, dp: f64, w: f64, phi: f64, mean: bool) -> (f64, f64) {
        let (mut f, mut m) = (0.0, 0.0);
        let corners = self.corners(beta.abs(), dp.abs(), w.abs());
        if mean {
            for (node, wt) in corners {
                f += wt * self.mean_force[node];
                m += wt * self.mean_moment[node];
            }
        } else {
            let n = self.points;
            let pitch = TAU / self.z as f64;
            let pos = phi.rem_euclid(pitch) / pitch * n as f64;
            let i0 = (pos.floor() as usize).min(n - 1);
            let fr = pos - i0 as f64;
            let i1 = (i0 + 1) % n;
            for (node, wt) in corners {
                let base = node * n;
                let (f0, f1) = (self.force[base + i0], self.force[base + i1]);
                let (m0, m1) = (self.moment[base + i0], self.moment[base + i1]);
                f += wt * (f0 + fr * (f1 - f0));
                m += wt * (m0 + fr * (m1 - m0));
            }
        }
        (f, m)
    }

    /// The swivel moment per pascal [N.m/Pa = m3/rad] alone, at swivel
    /// angle `beta` [rad], pressure difference `dp` [Pa], speed `w` [rad/s]
    /// (magnitudes are used) and shaft angle `phi` [rad]: the moment of
    /// [`PulsationGrid::resultant`] (equal to rounding).
    ///
    /// Why a second lookup: `table` mode reads the grid at every
    /// right-hand side and needs only the moment. Here the force is not
    /// interpolated, the position in the pitch comes from one product and a
    /// `floor` instead of `rem_euclid` (a library `fmod` call), and the
    /// trilinear weights are nested lerps (pressure, then swivel angle, then
    /// speed): under half the instructions of `resultant` (callgrind, see
    /// docs/benchmarks.md).
    #[inline]
    pub fn moment(&self, beta: f64, dp: f64, w: f64, phi: f64) -> f64 {
        let (ib, fb) = locate(&self.beta, beta.abs());
        let (id, fd) = locate(&self.dp, dp.abs());
        let (is, fs) = locate(&self.speed, w.abs());
        let (nb, nd, ns) = (self.beta.len(), self.dp.len(), self.speed.len());
        let n = self.points;
        // samples from the pitch's start, wrapped into [0, n]; `n` itself
        // (rounding) reads the last interval's end, which is sample 0
        let pos = phi * (n as f64 * self.z as f64 / TAU);
        let pos = pos - (pos / n as f64).floor() * n as f64;
        // NaN casts to 0 (no panic; the NaN shows in the result)
        let i0 = (pos as usize).min(n - 1);
        let fr = pos - i0 as f64;
        let i1 = if i0 + 1 == n { 0 } else { i0 + 1 };
        let m = &self.moment;
        let next = |i: usize, len: usize| (i + 1).min(len - 1);
        let pitch = Pitch { n, i0, i1, fr };
        let dps = (id, next(id, nd), fd);
        let lo = along_dp(m, &pitch, (is * nb + ib) * nd, dps);
        let hi = along_dp(m, &pitch, (is * nb + next(ib, nb)) * nd, dps);
        let slow = lo + fb * (hi - lo);
        let is1 = next(is, ns);
        let lo = along_dp(m, &pitch, (is1 * nb + ib) * nd, dps);
        let hi = along_dp(m, &pitch, (is1 * nb + next(ib, nb)) * nd, dps);
        let fast = lo + fb * (hi - lo);
        slow + fs * (fast - slow)
    }

    /// The grid read at a held pressure difference `dp` [Pa] and speed `w`
    /// [rad/s] (magnitudes used) into `out`: one row per node swivel angle
    /// over the pitch, for [`GridSlice::moment`]. Why: over a
    /// communication step the inputs are held, so the pressure and speed
    /// interpolation of [`PulsationGrid::moment`] is the same at every
    /// right-hand side; done once per step, a right-hand side interpolates
    /// in swivel angle and shaft angle only. `out`'s buffer is reused (no
    /// allocation per step once it has grown).
    pub fn slice_into(&self, dp: f64, w: f64, out: &mut GridSlice) {
        let (id, fd) = locate(&self.dp, dp.abs());
        let (is, fs) = locate(&self.speed, w.abs());
        let (nb, nd, ns, n) = (
            self.beta.len(),
            self.dp.len(),
            self.speed.len(),
            self.points,
        );
        let next = |i: usize, len: usize| (i + 1).min(len - 1);
        let (id1, is1) = (next(id, nd), next(is, ns));
        out.beta.clear();
        out.beta.extend_from_slice(&self.beta);
        out.moment.clear();
        out.n = n;
        out.per_rad = n as f64 * self.z as f64 / TAU;
        // the four node rows around (dp, w) of each node swivel angle, as
        // slices zipped (no bounds check per sample: indexed, the loop cost
        // 70 instructions a sample, callgrind)
        let row = |is: usize, ib: usize, id: usize| {
            let start = ((is * nb + ib) * nd + id) * n;
            &self.moment[start..start + n]
        };
        for ib in 0..nb {
            let (a0, a1) = (row(is, ib, id), row(is, ib, id1));
            let (b0, b1) = (row(is1, ib, id), row(is1, ib, id1));
            let slow = a0.iter().zip(a1).map(|(&lo, &hi)| lo + fd * (hi - lo));
            let fast = b0.iter().zip(b1).map(|(&lo, &hi)| lo + fd * (hi - lo));
            out.moment
                .extend(slow.zip(fast).map(|(slow, fast)| slow + fs * (fast - slow)));
        }
    }

    /// The pitch-mean swivel moment per pascal [m3/rad] at swivel angle
    /// `beta` [rad], pressure difference `dp` [Pa] and speed `w` [rad/s]
    /// (`mean` mode: the moment of [`PulsationGrid::resultant`] with
    /// `mean`, without the force).
    pub fn mean_moment_at(&self, beta: f64, dp: f64, w: f64) -> f64 {
        self.corners(beta.abs(), dp.abs(), w.abs())
            .iter()
            .map(|&(node, wt)| wt * self.mean_moment[node])
            .sum()
    }

    /// A grid from per-node samples over one pitch: `force[node][k]` [N]
    /// and swivel moment `moment[node][k]` [N.m] at the node's pressure
    /// difference.
    pub fn from_nodes(
        beta: Vec<f64>,
        dp: Vec<f64>,
        speed: Vec<f64>,
        z: usize,
        force: Vec<Vec<f64>>,
        moment: Vec<Vec<f64>>,
    ) -> PulsationGrid {
        let points = force.first().map_or(0, |f| f.len());
        let nd = dp.len();
        let mut g = PulsationGrid {
            beta,
            dp,
            speed,
            z,
            points,
            force: Vec::new(),
            moment: Vec::new(),
            mean_force: Vec::new(),
            mean_moment: Vec::new(),
        };
        for (node, (f, m)) in force.iter().zip(&moment).enumerate() {
            let p = g.dp[node % nd];
            g.force.extend(f.iter().map(|x| x / p));
            g.moment.extend(m.iter().map(|x| x / p));
            g.mean_force.push(f.iter().sum::<f64>() / points as f64 / p);
            g.mean_moment
                .push(m.iter().sum::<f64>() / points as f64 / p);
        }
        g
    }

    /// The header lines of the axes and the rows, in the file format.
    pub fn to_csv_body(&self) -> String {
        let list = |v: &[f64], k: f64| v.iter().map(|x| fmt_g(x / k)).collect::<Vec<_>>().join(",");
        let mut s = String::new();
        s += &format!("# {}: {}\n", GRID_KEYS[0], list(&self.beta, DEG));
        s += &format!("# {}: {}\n", GRID_KEYS[1], list(&self.dp, 1e5));
        s += &format!("# {}: {}\n", GRID_KEYS[2], list(&self.speed, RPM));
        s += &format!("# {}: {}\n", GRID_KEYS[3], self.points);
        s += GRID_HEADER;
        s += "\n";
        let pitch_deg = 360.0 / self.z as f64;
        for node in 0..self.force.len() / self.points.max(1) {
            let p = self.dp[node % self.dp.len()];
            for k in 0..self.points {
                let i = node * self.points + k;
                s += &format!(
                    "{},{:.3},{:.4}\n",
                    fmt_g(pitch_deg * k as f64 / self.points as f64),
                    self.force[i] * p,
                    self.moment[i] * p
                );
            }
        }
        s
    }

    /// Parse the axes (`axes`: the four header values) and the data rows
    /// (angle, force, moment); errors name the file.
    pub fn parse(
        axes: [&str; 4],
        rows: &[[f64; 3]],
        z: usize,
        file: &str,
    ) -> Result<PulsationGrid, String> {
        let list = |i: usize, k: f64| -> Result<Vec<f64>, String> {
            let v: Result<Vec<f64>, _> = axes[i]
                .split(',')
                .map(|x| x.trim().parse::<f64>())
                .collect();
            let v = v.map_err(|_| {
                format!(
                    "{file}: {} '{}' is not a list of numbers",
                    GRID_KEYS[i], axes[i]
                )
            })?;
            if v.is_empty()
                || v.windows(2).any(|w| w[1] <= w[0])
                || v.iter().any(|x| !x.is_finite())
            {
                return Err(format!(
                    "{file}: {} must list ascending numbers",
                    GRID_KEYS[i]
                ));
            }
            Ok(v.into_iter().map(|x| x * k).collect())
        };
        let (beta, dp, speed) = (list(0, DEG)?, list(1, 1e5)?, list(2, RPM)?);
        if beta[0] < 0.0 || dp[0] <= 0.0 || speed[0] <= 0.0 {
            return Err(format!(
                "{file}: grid swivel angles must be >= 0, pressure differences and speeds > 0"
            ));
        }
        let points: usize = axes[3].trim().parse().map_err(|_| {
            format!(
                "{file}: {} '{}' is not a whole number",
                GRID_KEYS[3], axes[3]
            )
        })?;
        let nodes = beta.len() * dp.len() * speed.len();
        if points < 2 || rows.len() != nodes * points {
            return Err(format!(
                "{file}: the grid of {nodes} nodes with {points} points per pitch needs {} rows, found {}",
                nodes * points,
                rows.len()
            ));
        }
        let pitch_deg = 360.0 / z as f64;
        let mut force = Vec::with_capacity(nodes);
        let mut moment = Vec::with_capacity(nodes);
        for node in 0..nodes {
            let r = &rows[node * points..(node + 1) * points];
            for (k, row) in r.iter().enumerate() {
                let want = pitch_deg * k as f64 / points as f64;
                if (row[0] - want).abs() > 1e-6 * pitch_deg {
                    return Err(format!(
                        "{file}: row {} of node {} has shaft angle {} deg, expected {want} (one pitch of 360/z deg in {points} steps)",
                        k + 1,
                        node + 1,
                        row[0]
                    ));
                }
            }
            force.push(r.iter().map(|x| x[1]).collect());
            moment.push(r.iter().map(|x| x[2]).collect());
        }
        Ok(PulsationGrid::from_nodes(beta, dp, speed, z, force, moment))
    }
}

/// A number without float noise: up to 9 significant digits, trailing
/// zeros dropped.
fn fmt_g(x: f64) -> String {
    let s = format!("{x:.9}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Interpolation against values the test computes from a function
    /// trilinear in the axes and linear in angle (reproduced exactly), and
    /// the file round trip.
    #[test]
    fn trilinear_interpolation_and_round_trip() {
        let (beta, dp, speed) = (
            vec![0.0, 0.2, 0.35],
            vec![50e5, 200e5],
            vec![50.0, 150.0, 200.0],
        );
        let z = 9;
        let points = 8;
        let pitch = TAU / z as f64;
        // per-pascal force a + b beta + c dp + d w + e k: trilinear in the nodes
        let per_pa =
            |b: f64, p: f64, w: f64, k: f64| 100.0 + 50.0 * b + 1e-6 * p + 0.1 * w + 3.0 * k;
        let mut f = Vec::new();
        let mut m = Vec::new();
        for &w in &speed {
            for &b in &beta {
                for &p in &dp {
                    f.push(
                        (0..points)
                            .map(|k| p * per_pa(b, p, w, k as f64))
                            .collect::<Vec<_>>(),
                    );
                    m.push(
                        (0..points)
                            .map(|k| p * 0.01 * per_pa(b, p, w, k as f64))
                            .collect::<Vec<_>>(),
                    );
                }
            }
        }
        let g = PulsationGrid::from_nodes(beta, dp, speed, z, f, m);
        let (b, p, w) = (0.27, 120e5, 170.0);
        let k = 2.5;
        let (fx, mx) = g.resultant(b, p, w, k * pitch / points as f64, false);
        let want = per_pa(b, p, w, k);
        assert!((fx - want).abs() < 1e-9 * want, "{fx} vs {want}");
        assert!((mx - 0.01 * want).abs() < 1e-9 * want);
        // the moment-only lookup of `table` mode, against the same function
        let m_only = g.moment(b, p, w, k * pitch / points as f64);
        assert!(
            (m_only - 0.01 * want).abs() < 1e-9 * want,
            "{m_only} vs {want}"
        );
        // negative angles and whole pitches away read the same place
        let m_neg = g.moment(b, p, w, k * pitch / points as f64 - 5.0 * pitch);
        assert!(
            (m_neg - 0.01 * want).abs() < 1e-9 * want,
            "{m_neg} vs {want}"
        );
        // between the last sample and the next pitch's first: linear in
        // angle between them (the samples are periodic, not the function)
        let last = (points - 1) as f64;
        let wrap = 0.01 * (0.5 * per_pa(b, p, w, last) + 0.5 * per_pa(b, p, w, 0.0));
        let m_wrap = g.moment(b, p, w, (last + 0.5) * pitch / points as f64);
        assert!((m_wrap - wrap).abs() < 1e-9 * wrap, "{m_wrap} vs {wrap}");
        // held at the ends in every axis (below the first speed node too)
        let m_end = g.moment(0.5, 900e5, 20.0, 0.0);
        let end = 0.01 * per_pa(0.35, 200e5, 50.0, 0.0);
        assert!((m_end - end).abs() < 1e-9 * end, "{m_end} vs {end}");
        // the pitch mean: per_pa's mean over the samples k = 0..points-1
        let m_mean = g.mean_moment_at(b, p, w);
        let mean = 0.01 * per_pa(b, p, w, last / 2.0);
        assert!((m_mean - mean).abs() < 1e-9 * mean, "{m_mean} vs {mean}");
        assert!(g.moment(b, p, w, f64::NAN).is_nan());
        // held at the ends: beyond the largest pressure the per-pascal values stay
        let (f_hi, _) = g.resultant(b, 900e5, w, 0.0, false);
        assert!((f_hi - per_pa(b, 200e5, w, 0.0)).abs() < 1e-9 * f_hi);
        // periodic over the pitch
        let (a, _) = g.resultant(b, p, w, 0.1, false);
        let (c, _) = g.resultant(b, p, w, 0.1 + 3.0 * pitch, false);
        assert!((a - c).abs() < 1e-9 * a);
        // round trip through the file format
        let body = g.to_csv_body();
        let mut axes = ["", "", "", ""];
        let mut rows = Vec::new();
        for l in body.lines() {
            if let Some(r) = l.strip_prefix("# ") {
                let (key, v) = r.split_once(": ").unwrap();
                let i = GRID_KEYS.iter().position(|k| *k == key).unwrap();
                axes[i] = v;
            } else if l != GRID_HEADER {
                let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
                rows.push([v[0], v[1], v[2]]);
            }
        }
        let back = PulsationGrid::parse(axes, &rows, z, "g.csv").unwrap();
        let (fb, _) = back.resultant(b, p, w, 0.3, false);
        let (fa, _) = g.resultant(b, p, w, 0.3, false);
        assert!((fa - fb).abs() < 1e-6 * fa, "{fa} vs {fb}");
        let e = PulsationGrid::parse(axes, &rows[1..], z, "g.csv").unwrap_err();
        assert!(e.contains("g.csv") && e.contains("rows"), "{e}");
    }
}
