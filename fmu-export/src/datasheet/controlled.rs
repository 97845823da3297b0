//! The datasheet of a unit FMU: the setting system's response under the
//! unit's own controller (stroke and destroke, 10-90 % of the swivel-angle
//! change), simulated at build time through the unit's variables with
//! `UnitModel`, the model behind the unit FMU's FMI functions.
//!
//! The command each unit family is stepped by is what a user sets on the
//! real unit:
//! - a pressure compensator (input `pressure_setting`): the outlet pressure
//!   `p_B` steps from 20 bar below the setting to 10 bar above it (the pump
//!   destrokes) and back (it strokes);
//! - a hydraulic proportional control (input `p_pilot`): the pilot pressure
//!   steps from 0 to 60 bar (full to least displacement) and back;
//! - a swivel-angle controller (input `angle_set`): the set point steps
//!   from its start to a quarter of it on the other side of centre and
//!   back.

use std::fmt::Write as _;
use std::path::Path;

use axial_piston_fmu::description::Description;
use axial_piston_fmu::fmu::unit::UnitModel;
use axial_piston_fmu::slave::{NullLogger, SimModel, StepOutcome};

use super::response::crossing;
use super::svg::{line_chart, Axes, Series};
use crate::fmt::html_escape as esc;

/// Communication step of the runs [s] (the unit has no coupling error, so
/// the step only sets the sampling of the crossings).
pub const H: f64 = 2e-4;
/// Relative tolerance of the runs.
pub const RTOL: f64 = 1e-6;
/// Time after each step [s] (the slowest unit, the HP's stroke, reaches
/// 90 % in about 0.2 s).
pub const WINDOW: f64 = 0.35;
/// Time at rest before the first step [s].
const SETTLE: f64 = 0.2;

/// Marks around the table a machine's page repeats (`machine_part`).
const TABLE_START: &str = "<!-- unit-response-table -->";
const TABLE_END: &str = "<!-- /unit-response-table -->";

/// The command a unit is stepped by: input, its two values, what the
/// values mean, and its display (unit name, factor from SI).
struct Command {
    input: &'static str,
    from: f64,
    to: f64,
    what: &'static str,
    unit: &'static str,
    scale: f64,
}

/// One transition after a command step.
pub struct Step {
    pub from: f64,
    pub to: f64,
    pub beta_from: f64,
    pub beta_to: f64,
    pub t10: Option<f64>,
    pub t90: Option<f64>,
    /// (time since the step [s], swivel angle [rad]).
    pub trace: Vec<(f64, f64)>,
}

fn start_of(u: &UnitModel, name: &str) -> Result<f64, String> {
    let v = u
        .registry()
        .by_name(name)
        .ok_or_else(|| format!("the unit has no variable '{name}'"))?;
    Ok(u.values().reals[v.slot])
}

fn set(u: &mut UnitModel, name: &str, x: f64) -> Result<(), String> {
    let v = u
        .registry()
        .by_name(name)
        .ok_or_else(|| format!("the unit has no variable '{name}'"))?;
    let slot = v.slot;
    u.values_mut().reals[slot] = x;
    Ok(())
}

/// The command of a unit, from the inputs it has.
fn command_of(u: &UnitModel) -> Result<Command, String> {
    if let Ok(setting) = start_of(u, "pressure_setting") {
        let p = start_of(u, "p_case")? + setting;
        return Ok(Command {
            input: "p_B",
            from: p - 20e5,
            to: p + 10e5,
            what: "outlet pressure p_B",
            unit: "bar",
            scale: 1e-5,
        });
    }
    if start_of(u, "p_pilot").is_ok() {
        return Ok(Command {
            input: "p_pilot",
            from: 0.0,
            to: 60e5,
            what: "pilot pressure p_pilot",
            unit: "bar",
            scale: 1e-5,
        });
    }
    if let Ok(a) = start_of(u, "angle_set") {
        return Ok(Command {
            input: "angle_set",
            from: a,
            to: -a / 4.0,
            what: "swivel-angle set point angle_set",
            unit: "deg",
            scale: 180.0 / std::f64::consts::PI,
        });
    }
    Err("the unit has none of the inputs pressure_setting, p_pilot, angle_set".into())
}

fn step(u: &mut UnitModel, t: &mut f64) -> Result<(), String> {
    match u.do_step(*t, H, &mut NullLogger) {
        Ok(StepOutcome::Ok | StepOutcome::Warning) => {
            *t += H;
            Ok(())
        }
        Ok(StepOutcome::Discard { .. }) => Err(format!("the step from t = {t} s was discarded")),
        Err(e) => Err(format!("step at t = {t} s failed: {}", e.0)),
    }
}

/// Step the command to `to` and record the swivel angle for a window.
fn transition(
    u: &mut UnitModel,
    t: &mut f64,
    c: &Command,
    from: f64,
    to: f64,
    angle: &str,
) -> Result<Step, String> {
    let beta_from = start_of(u, angle)?;
    set(u, c.input, to)?;
    let n = (WINDOW / H).round() as usize;
    let mut trace = vec![(0.0, beta_from)];
    for i in 1..=n {
        step(u, t)?;
        trace.push((i as f64 * H, start_of(u, angle)?));
    }
    let beta_to = trace.last().map_or(beta_from, |s| s.1);
    let cross = |f: f64| crossing(&trace, beta_from + f * (beta_to - beta_from));
    Ok(Step {
        from,
        to,
        beta_from,
        beta_to,
        t10: cross(0.1),
        t90: cross(0.9),
        trace,
    })
}

/// The machine part's name in a unit description.
fn machine_part(desc: &Description) -> Result<String, String> {
    desc.parts
        .iter()
        .find(|(_, p)| p.description.as_ref().is_some_and(|d| d.kind == "machine"))
        .map(|(n, _)| n.clone())
        .ok_or_else(|| "the unit has no machine part".into())
}

/// The two transitions of a unit (inlined description, `res_dir`: the
/// machine's resources) and its command.
fn responses(desc: &Description, res_dir: &Path) -> Result<(Command, [Step; 2]), String> {
    let angle = format!("{}.swivel_angle", machine_part(desc)?);
    let mut u = UnitModel::new(desc, Some(res_dir))?;
    let c = command_of(&u)?;
    u.setup_experiment(Some(RTOL), 0.0);
    set(&mut u, c.input, c.from)?;
    u.exit_initialization(&mut NullLogger)
        .map_err(|e| format!("initialization failed: {}", e.0))?;
    let mut t = 0.0;
    for _ in 0..(SETTLE / H).round() as usize {
        step(&mut u, &mut t)?;
    }
    let a = transition(&mut u, &mut t, &c, c.from, c.to, &angle)?;
    let b = transition(&mut u, &mut t, &c, c.to, c.from, &angle)?;
    Ok((c, [a, b]))
}

/// One decimal, without a minus sign on a value that rounds to zero.
fn d1(x: f64) -> String {
    let s = format!("{x:.1}");
    if s == "-0.0" {
        "0.0".into()
    } else {
        s
    }
}

fn ms(t: Option<f64>) -> String {
    t.map_or_else(|| "not reached".into(), |t| format!("{:.1}", t * 1e3))
}

fn kind(s: &Step) -> &'static str {
    let (a, b) = (s.beta_from, s.beta_to);
    // a pump destroked to its leakage may rest a hair below zero
    let over = a.abs().min(b.abs()) > 0.5f64.to_radians() && a * b < 0.0;
    if (b - a).abs() < 1e-4 {
        "no movement"
    } else if over {
        "over centre"
    } else if b.abs() > a.abs() {
        "stroke"
    } else {
        "destroke"
    }
}

/// The section of a unit FMU's documentation (the error is stated on the
/// page, so a failed run does not stop the build).
pub fn section(desc: &Description, res_dir: &Path) -> String {
    let mut h = String::from(
        "<h2 id=\"datasheet\">Datasheet</h2>\n<h3>Setting system response under the unit's controller</h3>\n",
    );
    let (c, steps) = match responses(desc, res_dir) {
        Ok(r) => r,
        Err(e) => {
            let _ = writeln!(
                h,
                "<p class=\"note {}\">The response could not be computed: {}</p>",
                super::html::FAILED,
                esc(&e)
            );
            return h;
        }
    };
    let _ = writeln!(
        h,
        "<p class=\"note\">Simulated at build time through the unit's own variables: the {} steps from {:.1} to \
         {:.1} {} after {} s at rest and back, every other input at its start value; the machine and its \
         controller in one solver (relative tolerance {RTOL}), sampled every {} ms (crossings interpolated), \
         each window {WINDOW} s. The times include the controller's valve and the filling of the setting \
         chamber.</p>",
        esc(c.what),
        c.from * c.scale,
        c.to * c.scale,
        c.unit,
        SETTLE,
        H * 1e3
    );
    let t_end = steps
        .iter()
        .filter_map(|s| s.t90)
        .fold(0.0, f64::max)
        .max(1e-3)
        * 2.0;
    let series: Vec<Series> = steps
        .iter()
        .map(|s| Series {
            label: kind(s),
            points: s
                .trace
                .iter()
                .filter(|(t, _)| *t <= t_end.min(WINDOW))
                .map(|(t, b)| (t * 1e3, b.to_degrees()))
                .collect(),
        })
        .collect();
    let axes = Axes {
        title: "Swivel angle after the command step",
        x_label: "time after the step [ms]",
        y_label: "swivel angle [deg]",
        y_range: None,
    };
    h.push_str("<div class=\"ds-row\">");
    h.push_str(&line_chart(&axes, &series));
    h.push_str(&table(&c, &steps));
    h.push_str("</div>\n");
    h
}

fn table(c: &Command, steps: &[Step; 2]) -> String {
    let mut h = format!(
        "\n{TABLE_START}<table>\n<tr><th>Transition</th><th>{} [{}]</th><th>&beta; [deg]</th>\
         <th>t<sub>10</sub> [ms]</th><th>t<sub>90</sub> [ms]</th><th>10-90 % [ms]</th></tr>\n",
        esc(c.input),
        c.unit
    );
    for s in steps {
        let rise = s.t90.zip(s.t10).map(|(a, b)| a - b);
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td class=\"num\">{} &rarr; {}</td><td class=\"num\">{} &rarr; {}</td>\
             <td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>",
            kind(s),
            d1(s.from * c.scale),
            d1(s.to * c.scale),
            d1(s.beta_from.to_degrees()),
            d1(s.beta_to.to_degrees()),
            ms(s.t10),
            ms(s.t90),
            ms(rise)
        );
    }
    h.push_str("</table>");
    h.push_str(TABLE_END);
    h
}

/// The part of a machine's datasheet that repeats the response table of
/// the unit FMU `unit_id` (its section `unit_section`); None when that
/// section holds no table (its run failed).
pub fn machine_part_of(unit_id: &str, unit_section: &str) -> Option<String> {
    let a = unit_section.find(TABLE_START)?;
    let b = unit_section.find(TABLE_END)?;
    let table = &unit_section[a..b + TABLE_END.len()];
    Some(format!(
        "<h3>Setting system response under its usual controller</h3>\n<p class=\"note\">From the unit FMU \
         <code>{}</code> (this machine with its controller in one solver; its documentation shows the traces \
         and how they were run).</p>\n<div class=\"ds-row\">{table}</div>\n",
        esc(unit_id)
    ))
}

/// The two transitions of a unit (for tests and other tools).
pub fn steps(desc: &Description, res_dir: &Path) -> Result<[Step; 2], String> {
    Ok(responses(desc, res_dir)?.1)
}
