//! Pressure-pulsation torque from periodic tables, in the thesis's form
//! (4.3.1): a resultant axial force of the piston pressures and the
//! y-coordinate of its point of application, both against shaft angle, read
//! from files in the FMU's `resources/` and turned into a torque by the
//! pumping group's moment arm.
//!
//! File format (CSV, `#` lines are metadata `key: value`):
//! ```text
//! # provenance: assumed
//! # source: step pressure profile with linear ramps, timing assumed ...
//! # command: <the command that wrote the file>
//! # made_for.pumping_group.z: 9
//! # made_for.pumping_group.d_piston_m: 0.031615
//! # made_for.pumping_group.Rb_m: 0.07
//! # generator.rise_deg: 5            (only in tables `generate` wrote)
//! # generator.fall_deg: 5
//! # generator.ramp_deg: 15
//! # dp_ref_bar: 200
//! shaft_angle_deg,force_N,y_m
//! 0,..., ...
//! ```
//! Rows cover [0, 360) deg on a uniform grid; the table is periodic.
//!
//! Tables follow the machine: the `made_for` lines record the pumping-group
//! parameters the table was made for, and [`PulsationTable::for_group`]
//! compares them with the machine's. A table `generate` wrote (its
//! `generator` lines give the timing) is regenerated from the machine's own
//! parameters when they differ; any other table of other parameters is
//! refused with an error naming them. A table without `made_for` lines is
//! refused (it cannot be checked).
//!
//! Scaling (documented in every FMU): the force is linear in the port pressure
//! difference, `F = F_table |pB - pA| / dp_ref`; the point of application does
//! not move with pressure or swivel angle; the swivel angle enters only
//! through the pumping group's moment arm (`1/cos^2 beta` for the ideal axis).
//! Pump or motor equation: the pressurised kidney is the one at the higher port
//! pressure. With port B pressurised the table is read at the shaft angle;
//! with port A pressurised at the shaft angle + 180 deg with the point of
//! application mirrored, `y -> -y` (the valve plate's half-turn symmetry:
//! see `Machine::pulsation_torque`). A machine may give separate tables for
//! pump and motor operation (C24).
//!
//! Provenance: the shipped tables are derived from each machine's piston
//! model over a grid of operating points (`model::pulsation_derive`,
//! `model::pulsation_grid`: its own file format, read by the same parser).
//! The step-profile generator here (`generate`, `provenance: assumed`)
//! stays for tables a user gives in the one-cycle format and for the tests.

use std::collections::BTreeMap;
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

use crate::model::pulsation_grid::{PulsationGrid, GRID_HEADER, GRID_KEYS};

/// Pulsation switch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PulsationMode {
    /// No pulsation torque.
    Off = 1,
    /// The period mean of the table only (long duty cycles: no ripple to resolve).
    Mean = 2,
    /// The full table at the current shaft angle.
    Table = 3,
    /// Every displacement chamber resolved: one pressure state per piston
    /// (`model::piston_bank`); no table.
    Pistons = 4,
}

impl PulsationMode {
    pub fn from_index(i: i32) -> Option<PulsationMode> {
        match i {
            1 => Some(PulsationMode::Off),
            2 => Some(PulsationMode::Mean),
            3 => Some(PulsationMode::Table),
            4 => Some(PulsationMode::Pistons),
            _ => None,
        }
    }
}

/// One periodic table.
#[derive(Debug, Clone, PartialEq)]
pub struct PulsationTable {
    /// Resultant force [N] at the grid angles.
    pub force: Vec<f64>,
    /// y-coordinate of the resultant [m].
    pub y: Vec<f64>,
    /// Port pressure difference the table was computed at [Pa].
    pub dp_ref: f64,
    /// Period means of F [N] and F*y [N.m].
    pub mean_force: f64,
    pub mean_moment: f64,
    /// The pumping-group parameters the table was made for (header
    /// `made_for` lines); `None`: not recorded.
    pub made_for: Option<MadeFor>,
    /// The step-profile timing `generate` used (header `generator` lines);
    /// `None`: not a generated table, it cannot be regenerated.
    pub timing: Option<ValvePlateTiming>,
    /// The inputs of the piston model a derived table was made from (header
    /// `derived_from.*` lines, SI units; see `model::pulsation_derive`);
    /// `None`: not a derived table.
    pub derived_from: Option<Vec<(String, f64)>>,
    /// A derived table's grid over the operating range; `None`: a table
    /// of one cycle, scaled with the pressure difference. With a grid,
    /// `force`, `y` and the means above are its node at the largest swivel
    /// angle, pressure difference and speed, over a whole revolution.
    pub grid: Option<PulsationGrid>,
    /// Where the table came from (file name, or `generated`), for messages.
    pub origin: String,
}

/// The pumping-group parameters a table is made for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MadeFor {
    /// Number of pistons (`pumping_group.z`).
    pub z: usize,
    /// Piston diameter [m] (`pumping_group.d_piston`).
    pub d_piston: f64,
    /// Pitch radius of the bores on the valve plate [m] (`pumping_group.Rb`).
    pub rb: f64,
}

/// Header keys of the `made_for` and `generator` records.
const MADE_FOR_KEYS: [&str; 3] = [
    "made_for.pumping_group.z",
    "made_for.pumping_group.d_piston_m",
    "made_for.pumping_group.Rb_m",
];
const TIMING_KEYS: [&str; 3] = [
    "generator.rise_deg",
    "generator.fall_deg",
    "generator.ramp_deg",
];

/// Header key prefix of a derived table's inputs.
const DERIVED_FROM: &str = "derived_from.";

/// Relative tolerance of the `made_for` comparison: the header prints nine
/// decimals of a metre, far below any geometric difference that matters.
const MATCH_RTOL: f64 = 1e-6;

impl PulsationTable {
    /// Parse a table file; errors name the file and the line.
    pub fn parse(text: &str, file: &str) -> Result<PulsationTable, String> {
        // metadata: key -> (line number, value)
        let mut meta: BTreeMap<String, (usize, String)> = BTreeMap::new();
        let mut rows: Vec<[f64; 3]> = Vec::new();
        let mut header_seen = false;
        let mut grid_rows = false;
        for (ln, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() {
                continue;
            }
            if let Some(m) = line.strip_prefix('#') {
                if let Some((k, v)) = m.split_once(':') {
                    meta.insert(k.trim().to_string(), (ln + 1, v.trim().to_string()));
                }
                continue;
            }
            if !header_seen {
                if line == GRID_HEADER {
                    grid_rows = true;
                } else if line != "shaft_angle_deg,force_N,y_m" {
                    return Err(format!("{file}:{}: expected the header 'shaft_angle_deg,force_N,y_m' (or '{GRID_HEADER}' for a derived grid), found '{line}'", ln + 1));
                }
                header_seen = true;
                continue;
            }
            rows.push(parse_row(line, file, ln + 1)?);
        }
        let dp_ref = meta_number(&meta, "dp_ref_bar", file)?
            .ok_or_else(|| format!("{file}: metadata line '# dp_ref_bar: <value>' is missing"))?
            * 1e5;
        if dp_ref <= 0.0 {
            return Err(format!("{file}: dp_ref_bar must be > 0"));
        }
        if grid_rows {
            return Self::parse_grid(&meta, &rows, file);
        }
        check_grid(&rows, file)?;
        let mut t = PulsationTable::from_samples(
            rows.iter().map(|r| r[1]).collect(),
            rows.iter().map(|r| r[2]).collect(),
            dp_ref,
        );
        t.made_for = read_made_for(&meta, file)?;
        t.timing = read_timing(&meta, file)?;
        t.derived_from = read_derived_from(&meta, file)?;
        t.origin = file.to_string();
        Ok(t)
    }

    /// A derived grid table (its records filled in by the parser).
    fn parse_grid(
        meta: &BTreeMap<String, (usize, String)>,
        rows: &[[f64; 3]],
        file: &str,
    ) -> Result<PulsationTable, String> {
        let made_for = read_made_for(meta, file)?.ok_or_else(|| {
            format!(
                "{file}: a grid table needs the made_for record (its piston count sets the pitch)"
            )
        })?;
        let mut axes = [""; 4];
        for (i, k) in GRID_KEYS.iter().enumerate() {
            axes[i] = meta
                .get(*k)
                .map(|(_, v)| v.as_str())
                .ok_or_else(|| format!("{file}: metadata line '# {k}: ...' is missing"))?;
        }
        let grid = PulsationGrid::parse(axes, rows, made_for.z, file)?;
        let mut t = PulsationTable::from_grid(grid);
        t.made_for = Some(made_for);
        t.derived_from = read_derived_from(meta, file)?;
        t.origin = file.to_string();
        Ok(t)
    }

    /// A table of a grid: the 1-D samples are its node at the largest
    /// swivel angle, pressure difference and speed over a revolution (360
    /// points), the force at that pressure difference; `y` is not kept (the
    /// grid holds the swivel moment itself) and reads 0.
    pub fn from_grid(grid: PulsationGrid) -> PulsationTable {
        let (b, dp, w) = (
            grid.beta[grid.beta.len() - 1],
            grid.dp[grid.dp.len() - 1],
            grid.speed[grid.speed.len() - 1],
        );
        let force = (0..360)
            .map(|k| grid.resultant(b, dp, w, TAU * k as f64 / 360.0, false).0 * dp)
            .collect::<Vec<_>>();
        let y = vec![0.0; 360];
        let mut t = PulsationTable::from_samples(force, y, dp);
        t.grid = Some(grid);
        t
    }

    /// A table of samples on a uniform grid over [0, 360) deg; `force` [N],
    /// `y` [m], `dp_ref` [Pa]. It records no parameters it was made for.
    pub fn from_samples(force: Vec<f64>, y: Vec<f64>, dp_ref: f64) -> PulsationTable {
        let n = force.len() as f64;
        let mean_force = force.iter().sum::<f64>() / n;
        let mean_moment = force.iter().zip(&y).map(|(f, y)| f * y).sum::<f64>() / n;
        PulsationTable {
            force,
            y,
            dp_ref,
            mean_force,
            mean_moment,
            made_for: None,
            timing: None,
            derived_from: None,
            grid: None,
            origin: "samples".into(),
        }
    }

    /// The table for a pumping group with the parameters `want`: this table
    /// when it was made for them; regenerated from them with this table's
    /// timing (on its grid) when it is a generated table; otherwise an error
    /// naming the parameters that differ.
    pub fn for_group(self: &Arc<Self>, want: &MadeFor) -> Result<Arc<PulsationTable>, String> {
        let Some(have) = &self.made_for else {
            return Err(format!(
                "{}: the table does not record the pumping-group parameters it was made for (header lines '# {}: <n>', '# {}: <m>', '# {}: <m>'), so it cannot be checked against this machine",
                self.origin, MADE_FOR_KEYS[0], MADE_FOR_KEYS[1], MADE_FOR_KEYS[2]
            ));
        };
        let differ = have.differences(want);
        if differ.is_empty() {
            return Ok(self.clone());
        }
        match &self.timing {
            Some(t) => Ok(Arc::new(generate(
                want.z,
                PI * want.d_piston * want.d_piston / 4.0,
                want.rb,
                self.dp_ref,
                t,
                self.force.len(),
            ))),
            None => Err(format!(
                "{}: the pulsation table was made for other pumping-group parameters than this machine's ({}) and is not a generated table that could be remade for them; give a table made for this machine, or set module.pulsation = off",
                self.origin,
                differ.join(", ")
            )),
        }
    }

    /// Force [N] and y [m] at shaft angle `phi` [rad] (periodic, linear).
    #[inline]
    pub fn at(&self, phi: f64) -> (f64, f64) {
        let n = self.force.len();
        let pos = phi.rem_euclid(TAU) / TAU * n as f64;
        let i0 = (pos.floor() as usize).min(n - 1);
        let f = pos - i0 as f64;
        let i1 = (i0 + 1) % n;
        // Interpolate the moment F*y rather than y, so that the moment is
        // continuous where the force passes near zero.
        let fa = self.force[i0] + f * (self.force[i1] - self.force[i0]);
        let ma = self.force[i0] * self.y[i0]
            + f * (self.force[i1] * self.y[i1] - self.force[i0] * self.y[i0]);
        let y = if fa.abs() > 1e-12 { ma / fa } else { 0.0 };
        (fa, y)
    }

    /// Write in the file format.
    pub fn to_csv(&self, header: &[(&str, String)]) -> String {
        let mut s = String::new();
        for (k, v) in header {
            s += &format!("# {k}: {v}\n");
        }
        if let Some(m) = &self.made_for {
            s += &format!("# {}: {}\n", MADE_FOR_KEYS[0], m.z);
            s += &format!("# {}: {:.9}\n", MADE_FOR_KEYS[1], m.d_piston);
            s += &format!("# {}: {:.9}\n", MADE_FOR_KEYS[2], m.rb);
        }
        for (k, v) in self.derived_from.iter().flatten() {
            s += &format!("# {DERIVED_FROM}{k}: {v:e}\n");
        }
        if let Some(t) = &self.timing {
            for (k, v) in TIMING_KEYS.iter().zip([t.d1, t.d2, t.ramp]) {
                s += &format!("# {k}: {:.6}\n", v.to_degrees());
            }
        }
        s += &format!("# dp_ref_bar: {}\n", self.dp_ref / 1e5);
        if let Some(g) = &self.grid {
            s += &g.to_csv_body();
            return s;
        }
        s += "shaft_angle_deg,force_N,y_m\n";
        let n = self.force.len();
        for i in 0..n {
            s += &format!(
                "{},{:.6},{:.9}\n",
                360.0 * i as f64 / n as f64,
                self.force[i],
                self.y[i]
            );
        }
        s
    }
}

impl MadeFor {
    /// The parameters of `self` that differ from `other`'s, each as
    /// `name: table <value>, machine <value>`.
    pub fn differences(&self, other: &MadeFor) -> Vec<String> {
        let mut v = Vec::new();
        if self.z != other.z {
            v.push(format!(
                "pumping_group.z: table {}, machine {}",
                self.z, other.z
            ));
        }
        for (name, a, b) in [
            ("pumping_group.d_piston", self.d_piston, other.d_piston),
            ("pumping_group.Rb", self.rb, other.rb),
        ] {
            if (a - b).abs() > MATCH_RTOL * a.abs().max(b.abs()) {
                v.push(format!(
                    "{name}: table {:.4} mm, machine {:.4} mm",
                    a * 1e3,
                    b * 1e3
                ));
            }
        }
        v
    }
}

/// One data row `angle, force, y`; errors name the file and line.
fn parse_row(line: &str, file: &str, ln: usize) -> Result<[f64; 3], String> {
    let f: Vec<&str> = line.split(',').collect();
    if f.len() != 3 {
        return Err(format!(
            "{file}:{ln}: expected 3 columns, found {}",
            f.len()
        ));
    }
    let mut v = [0.0f64; 3];
    for (i, s) in f.iter().enumerate() {
        v[i] = s.trim().parse().map_err(|_| {
            format!(
                "{file}:{ln}: column {} '{}' is not a number",
                i + 1,
                s.trim()
            )
        })?;
        if !v[i].is_finite() {
            return Err(format!("{file}:{ln}: column {} is not finite", i + 1));
        }
    }
    Ok(v)
}

/// The rows cover [0, 360) deg on a uniform grid of at least 8 points.
fn check_grid(rows: &[[f64; 3]], file: &str) -> Result<(), String> {
    let n = rows.len();
    if n < 8 {
        return Err(format!(
            "{file}: needs at least 8 rows over 0..360 deg, found {n}"
        ));
    }
    let step = 360.0 / n as f64;
    for (i, r) in rows.iter().enumerate() {
        if (r[0] - step * i as f64).abs() > 1e-6 * step.max(1.0) {
            return Err(format!(
                "{file}: row {} has shaft angle {} deg; rows must cover [0, 360) on a uniform grid of {} deg",
                i + 1,
                r[0],
                step
            ));
        }
    }
    Ok(())
}

/// A numeric metadata value, if the key is present.
fn meta_number(
    meta: &BTreeMap<String, (usize, String)>,
    key: &str,
    file: &str,
) -> Result<Option<f64>, String> {
    match meta.get(key) {
        None => Ok(None),
        Some((ln, v)) => match v.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(Some(x)),
            _ => Err(format!("{file}:{ln}: {key} '{v}' is not a number")),
        },
    }
}

/// All of `keys` or none of them; errors name the missing ones.
fn record(
    meta: &BTreeMap<String, (usize, String)>,
    keys: &[&str; 3],
    file: &str,
) -> Result<Option<[f64; 3]>, String> {
    let vals = keys
        .iter()
        .map(|k| meta_number(meta, k, file))
        .collect::<Result<Vec<_>, _>>()?;
    if vals.iter().all(|v| v.is_none()) {
        return Ok(None);
    }
    let missing: Vec<&str> = keys
        .iter()
        .zip(&vals)
        .filter(|(_, v)| v.is_none())
        .map(|(k, _)| *k)
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "{file}: metadata line(s) {} missing (a record needs all of {})",
            missing.join(", "),
            keys.join(", ")
        ));
    }
    Ok(Some([0, 1, 2].map(|i| vals[i].unwrap_or(0.0))))
}

fn read_made_for(
    meta: &BTreeMap<String, (usize, String)>,
    file: &str,
) -> Result<Option<MadeFor>, String> {
    let Some([z, d, rb]) = record(meta, &MADE_FOR_KEYS, file)? else {
        return Ok(None);
    };
    if z < 1.0 || z.fract() != 0.0 || d <= 0.0 || rb <= 0.0 {
        return Err(format!(
            "{file}: made_for record needs a whole piston count >= 1 and positive lengths, found z = {z}, d_piston = {d} m, Rb = {rb} m"
        ));
    }
    Ok(Some(MadeFor {
        z: z as usize,
        d_piston: d,
        rb,
    }))
}

/// The `derived_from.*` lines in file order (the metadata map is sorted by
/// key, which is the order `to_csv` writes them in too).
fn read_derived_from(
    meta: &BTreeMap<String, (usize, String)>,
    file: &str,
) -> Result<Option<Vec<(String, f64)>>, String> {
    let mut v = Vec::new();
    for (k, (ln, x)) in meta.range(DERIVED_FROM.to_string()..) {
        let Some(name) = k.strip_prefix(DERIVED_FROM) else {
            break;
        };
        match x.parse::<f64>() {
            Ok(x) if x.is_finite() => v.push((name.to_string(), x)),
            _ => return Err(format!("{file}:{ln}: {k} '{x}' is not a number")),
        }
    }
    Ok((!v.is_empty()).then_some(v))
}

/// Whether a derived table's recorded inputs are `want` (same names in the
/// same order, values within 1e-12 relative); the first difference if not.
pub fn derived_difference(have: &[(String, f64)], want: &[(String, f64)]) -> Option<String> {
    for (k, x) in want {
        match have.iter().find(|(h, _)| h == k) {
            None => return Some(format!("{k} not recorded")),
            Some((_, y)) if (x - y).abs() > 1e-12 * x.abs().max(y.abs()) => {
                return Some(format!("{k}: table {y:e}, machine {x:e}"))
            }
            _ => {}
        }
    }
    (have.len() != want.len()).then(|| "the table records other inputs".to_string())
}

fn read_timing(
    meta: &BTreeMap<String, (usize, String)>,
    file: &str,
) -> Result<Option<ValvePlateTiming>, String> {
    let Some([d1, d2, ramp]) = record(meta, &TIMING_KEYS, file)? else {
        return Ok(None);
    };
    if ramp <= 0.0 || ramp >= 180.0 {
        return Err(format!(
            "{file}: generator.ramp_deg = {ramp} must lie in (0, 180)"
        ));
    }
    Ok(Some(ValvePlateTiming {
        d1: d1.to_radians(),
        d2: d2.to_radians(),
        ramp: ramp.to_radians(),
    }))
}

/// Valve-plate timing for the generated default table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValvePlateTiming {
    /// Pressure rise centred `d1` after bottom dead centre [rad].
    pub d1: f64,
    /// Pressure fall centred `d2` after top dead centre [rad].
    pub d2: f64,
    /// Width of each linear pressure ramp [rad].
    pub ramp: f64,
}

/// Pressure of a piston at shaft angle `phi` (0 low, 1 high), for a kidney
/// pressurised from `d1` after BDC to `d2` after TDC with linear ramps.
pub fn piston_pressure_fraction(phi: f64, t: &ValvePlateTiming) -> f64 {
    let p = phi.rem_euclid(TAU);
    let ramp = |x: f64| (x / t.ramp + 0.5).clamp(0.0, 1.0);
    // rising around d1, falling around pi + d2; evaluate on the shortest way
    let wrap = |x: f64| (x + PI).rem_euclid(TAU) - PI;
    let up = ramp(wrap(p - t.d1));
    let down = ramp(wrap(p - (PI + t.d2)));
    // between the two ramps: high; outside: low
    let in_arc = {
        let a = (p - t.d1).rem_euclid(TAU);
        let b = (PI + t.d2 - t.d1).rem_euclid(TAU);
        a < b
    };
    if wrap(p - t.d1).abs() < t.ramp / 2.0 {
        up
    } else if wrap(p - (PI + t.d2)).abs() < t.ramp / 2.0 {
        1.0 - down
    } else if in_arc {
        1.0
    } else {
        0.0
    }
}

/// Generate a table from a simple valve-plate model: z pistons of area `area`
/// on pitch radius `r` [m], high-pressure kidney at `dp_ref` [Pa] above the
/// low one, `n` grid points. The table records the parameters and the
/// timing it was made from. It is the `assumed` default shipped with each
/// machine (no physics chose the profile or its timing); a valve-plate
/// model's tables replace it.
pub fn generate(
    z: usize,
    area: f64,
    r: f64,
    dp_ref: f64,
    timing: &ValvePlateTiming,
    n: usize,
) -> PulsationTable {
    let mut force = Vec::with_capacity(n);
    let mut y = Vec::with_capacity(n);
    for k in 0..n {
        let phi = TAU * k as f64 / n as f64;
        let (mut f, mut m) = (0.0, 0.0);
        for i in 0..z {
            let pi = phi + TAU * i as f64 / z as f64;
            let fi = area * dp_ref * piston_pressure_fraction(pi, timing);
            f += fi;
            m += fi * r * pi.cos();
        }
        force.push(f);
        y.push(if f.abs() > 0.0 { m / f } else { 0.0 });
    }
    let mut t = PulsationTable::from_samples(force, y, dp_ref);
    t.made_for = Some(MadeFor {
        z,
        d_piston: (4.0 * area / PI).sqrt(),
        rb: r,
    });
    t.timing = Some(*timing);
    t.origin = "generated".into();
    t
}

/// The mean moment `mean(F y)` of the step-profile valve plate with linear
/// ramps, in closed form: `-(z A R dp / 2 pi) (sin d1 + sin d2) sinc(ramp/2)`
/// where `sinc(u) = sin u / u`.
pub fn mean_moment_closed_form(z: usize, area: f64, r: f64, dp: f64, t: &ValvePlateTiming) -> f64 {
    let h = t.ramp / 2.0;
    let sinc = if h > 0.0 { h.sin() / h } else { 1.0 };
    -(z as f64 * area * r * dp / TAU) * (t.d1.sin() + t.d2.sin()) * sinc
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_moment_matches_closed_form() {
        let t = ValvePlateTiming {
            d1: 4f64.to_radians(),
            d2: 6f64.to_radians(),
            ramp: 12f64.to_radians(),
        };
        let (z, a, r, dp) = (9, 9.0e-4, 0.07, 2e7);
        let tab = generate(z, a, r, dp, &t, 3600);
        let cf = mean_moment_closed_form(z, a, r, dp, &t);
        assert!(
            (tab.mean_moment - cf).abs() < 1e-4 * cf.abs(),
            "{} vs {}",
            tab.mean_moment,
            cf
        );
        // half the pistons pressurised on average: mean force = z A dp / 2 (+ timing shift)
        let mf = z as f64 * a * dp * (PI + t.d2 - t.d1) / TAU;
        assert!((tab.mean_force - mf).abs() < 1e-3 * mf);
    }

    #[test]
    fn symmetric_timing_gives_zero_mean() {
        let t = ValvePlateTiming {
            d1: 0.0,
            d2: 0.0,
            ramp: 10f64.to_radians(),
        };
        let tab = generate(9, 9.0e-4, 0.07, 2e7, &t, 3600);
        assert!(tab.mean_moment.abs() < 1e-6 * 9.0 * 9.0e-4 * 0.07 * 2e7);
    }

    #[test]
    fn csv_round_trip_and_errors() {
        let t = ValvePlateTiming {
            d1: 0.05,
            d2: 0.05,
            ramp: 0.2,
        };
        let tab = generate(9, 9.0e-4, 0.07, 2e7, &t, 360);
        let csv = tab.to_csv(&[("equation", "pump".into())]);
        let back = PulsationTable::parse(&csv, "t.csv").unwrap();
        assert_eq!(back.force.len(), 360);
        assert!((back.mean_moment - tab.mean_moment).abs() < 1e-3 * tab.mean_moment.abs());
        let e = PulsationTable::parse("# dp_ref_bar: 200\nangle,F\n", "bad.csv").unwrap_err();
        assert!(e.contains("bad.csv:2") && e.contains("header"), "{e}");
        let e =
            PulsationTable::parse(&csv.replace("# dp_ref_bar: 200\n", ""), "m.csv").unwrap_err();
        assert!(e.contains("dp_ref_bar"), "{e}");
    }

    fn sample_timing() -> ValvePlateTiming {
        ValvePlateTiming {
            d1: 5f64.to_radians(),
            d2: 5f64.to_radians(),
            ramp: 15f64.to_radians(),
        }
    }

    #[test]
    fn header_records_round_trip() {
        let tab = generate(9, 7.85e-4, 0.07, 2e7, &sample_timing(), 360);
        let back = PulsationTable::parse(&tab.to_csv(&[]), "t.csv").unwrap();
        let (m, t) = (back.made_for.unwrap(), back.timing.unwrap());
        assert_eq!(m.z, 9);
        // nine decimals of a metre: the diameter to 5e-10 m
        assert!((PI * m.d_piston * m.d_piston / 4.0 - 7.85e-4).abs() < 1e-7 * 7.85e-4);
        assert!((m.rb - 0.07).abs() < 1e-12);
        assert!(
            (t.d1 - 5f64.to_radians()).abs() < 1e-9 && (t.ramp - 15f64.to_radians()).abs() < 1e-9
        );
        // half a record is refused, naming what is missing
        let csv = tab
            .to_csv(&[])
            .replace("# made_for.pumping_group.Rb_m: 0.070000000\n", "");
        let e = PulsationTable::parse(&csv, "h.csv").unwrap_err();
        assert!(
            e.contains("h.csv") && e.contains("made_for.pumping_group.Rb_m"),
            "{e}"
        );
    }

    /// A generated table made for another geometry is remade for the
    /// machine's; checked against the closed-form mean moment of the
    /// machine's own geometry (independent of the generator's sum).
    #[test]
    fn generated_table_follows_the_machine() {
        let t = sample_timing();
        let tab = Arc::new(generate(9, 7.85e-4, 0.07, 2e7, &t, 360));
        let same = MadeFor {
            z: 9,
            d_piston: (4.0 * 7.85e-4 / PI).sqrt(),
            rb: 0.07,
        };
        assert!(Arc::ptr_eq(&tab.for_group(&same).unwrap(), &tab));
        let other = MadeFor {
            z: 7,
            d_piston: 0.02,
            rb: 0.045,
        };
        let remade = tab.for_group(&other).unwrap();
        let area = PI * 0.02 * 0.02 / 4.0;
        let cf = mean_moment_closed_form(7, area, 0.045, 2e7, &t);
        assert!((remade.mean_moment - cf).abs() < 1e-3 * cf.abs());
        assert_eq!(remade.made_for, Some(other));
    }

    /// A table that is not a generator's output is refused when made for
    /// other parameters (naming them), and when it records none.
    #[test]
    fn foreign_table_of_other_parameters_is_refused() {
        let gen = generate(9, 7.85e-4, 0.07, 2e7, &sample_timing(), 360);
        let mut foreign = PulsationTable::from_samples(gen.force.clone(), gen.y.clone(), 2e7);
        foreign.origin = "measured.csv".into();
        let other = MadeFor {
            z: 9,
            d_piston: 0.02,
            rb: 0.07,
        };
        let e = Arc::new(foreign.clone()).for_group(&other).unwrap_err();
        assert!(e.contains("measured.csv") && e.contains("record"), "{e}");
        foreign.made_for = gen.made_for;
        let e = Arc::new(foreign).for_group(&other).unwrap_err();
        assert!(
            e.contains("pumping_group.d_piston")
                && !e.contains("pumping_group.Rb")
                && !e.contains("pumping_group.z"),
            "{e}"
        );
    }
}
