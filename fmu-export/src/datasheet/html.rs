//! The datasheet section: charts (SVG, inline) with the numbers in a
//! table beside each, and how every figure was obtained.

use std::f64::consts::TAU;
use std::fmt::Write as _;

use super::efficiency::{self, Point};
use super::response::{self, Transition};
use super::ripple::{self, Ripple};
use super::svg::{bar_chart, line_chart, Axes, Series};
use super::{Datasheet, Operation};
use crate::fmt::html_escape as esc;

/// Layout of the section (added to the page's style sheet).
pub const STYLE: &str =
    ".ds-row{display:flex;flex-wrap:wrap;gap:1rem;align-items:flex-start;margin:.5rem 0 1rem}\
.ds-row svg{max-width:100%;height:auto;border:1px solid #ddd}.ds-row table{margin:0}";

fn bar(p: f64) -> f64 {
    p / 1e5
}
fn rpm(w: f64) -> f64 {
    w * 60.0 / TAU
}
fn lpm(q: f64) -> f64 {
    q * 6e4
}
fn deg(b: f64) -> f64 {
    b.to_degrees()
}
fn pct(x: f64) -> String {
    if x.is_finite() {
        format!("{:.1}", 100.0 * x)
    } else {
        "-".into()
    }
}
/// `x` with `d` decimals, or a dash when not finite.
fn fx(x: f64, d: usize) -> String {
    if x.is_finite() {
        let s = format!("{x:.d$}");
        if s.starts_with('-') && s.trim_start_matches(['-', '0', '.']).is_empty() {
            s[1..].to_string()
        } else {
            s
        }
    } else {
        "-".into()
    }
}
/// Three significant digits (at least none after the point for large values).
fn sig3(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return fx(x, 0);
    }
    let d = (2 - x.abs().log10().floor() as i32).max(0) as usize;
    fx(x, d)
}

/// The whole section.
pub fn section(ds: &Datasheet) -> String {
    let mut h = String::new();
    h.push_str("<h2 id=\"datasheet\">Datasheet</h2>\n");
    let _ = writeln!(
        h,
        "<p>Computed when this FMU was built, by simulating the FMU's own model (the same code the FMI \
         functions run) through its inputs and outputs, as {} ({}). Rated point: pressure difference \
         {} bar (<code>machine.pressure_rated</code>), speed {} rpm (<code>machine.speed_rated</code>), \
         full swivel angle {}&deg; (<code>swivel.beta_max</code>); low-pressure port and case at {} bar \
         absolute. These are the model's figures with the parameter values of this FMU; where those \
         are assumed (see the data basis above), so are the figures.</p>",
        ds.op.name(),
        match ds.op {
            Operation::Pump => "port A inlet, port B outlet, positive speed and angle",
            Operation::Motor => "fed at port A, returning at port B, positive speed and angle",
        },
        fx(bar(ds.grid.dp_rated), 0),
        fx(rpm(ds.grid.speed_rated), 0),
        fx(deg(ds.grid.beta_max), 1),
        fx(bar(efficiency::P_LOW), 0),
    );
    definitions(&mut h, ds.op);
    rated(&mut h, ds);
    over_pressure(&mut h, ds);
    over_angle(&mut h, ds);
    responses(&mut h, ds);
    ripple_part(&mut h, ds);
    h
}

fn definitions(h: &mut String, op: Operation) {
    h.push_str("<p>Efficiencies: with the geometric flow <i>Q</i><sub>g</sub> = <i>V</i>(&beta;) <i>n</i> \
        and the ideal torque <i>T</i><sub>i</sub> = <i>V</i>(&beta;) &Delta;p / 2&pi;, ");
    h.push_str(match op {
        Operation::Pump => "&eta;<sub>v</sub> = <i>Q</i><sub>out</sub> / <i>Q</i><sub>g</sub>, \
            &eta;<sub>hm</sub> = <i>T</i><sub>i</sub> / <i>T</i>, &eta;<sub>t</sub> = &eta;<sub>v</sub> \
            &eta;<sub>hm</sub> = &Delta;p <i>Q</i><sub>out</sub> / (<i>T</i> &omega;)",
        Operation::Motor => "&eta;<sub>v</sub> = <i>Q</i><sub>g</sub> / <i>Q</i><sub>in</sub>, \
            &eta;<sub>hm</sub> = <i>T</i><sub>out</sub> / <i>T</i><sub>i</sub>, &eta;<sub>t</sub> = \
            &eta;<sub>v</sub> &eta;<sub>hm</sub> = <i>T</i><sub>out</sub> &omega; / (&Delta;p <i>Q</i><sub>in</sub>)",
    });
    h.push_str(". Each point is a fresh instance with the swivel held at rest at the angle \
        (<code>swivel.beta_start</code>) and <code>module.pulsation = off</code>; the values are the outputs \
        after <code>fmi2ExitInitializationMode</code>, the steady state at that angle (the port flows and the \
        shaft torque depend only on the angle, the speed and the port pressures).</p>\n");
}

/// Class of the note that stands for a part that could not be computed
/// (the packer warns of sections that hold one).
pub const FAILED: &str = "ds-failed";

fn error_note(h: &mut String, what: &str, e: &str) {
    let _ = writeln!(
        h,
        "<p class=\"note {FAILED}\">The {what} could not be computed: {}</p>",
        esc(e)
    );
}

fn rated(h: &mut String, ds: &Datasheet) {
    h.push_str("<h3>Rated point</h3>\n");
    let p = match &ds.rated {
        Ok(p) => p,
        Err(e) => return error_note(h, "rated point", e),
    };
    let p_hyd = p.dp * p.flow;
    let (p_in, in_name) = match ds.op {
        Operation::Pump => (p.power_shaft, "shaft"),
        Operation::Motor => (p_hyd, "hydraulic, &Delta;p Q<sub>in</sub>"),
    };
    let rows: [(&str, String, &str); 8] = [
        ("Pressure difference", fx(bar(p.dp), 0), "bar"),
        ("Speed", fx(rpm(p.speed), 0), "rpm"),
        (
            match ds.op {
                Operation::Pump => "Flow delivered (port B)",
                Operation::Motor => "Flow taken in (port A)",
            },
            sig3(lpm(p.flow)),
            "L/min",
        ),
        ("Shaft torque (into the machine)", sig3(p.torque), "N.m"),
        ("Input power", sig3(p_in / 1e3), "kW"),
        ("Power lost (power.loss)", sig3(p.power_loss / 1e3), "kW"),
        (
            "Volumetric / hydromechanical efficiency",
            format!("{} / {}", pct(p.eta_v), pct(p.eta_hm)),
            "%",
        ),
        ("Overall efficiency", pct(p.eta_t), "%"),
    ];
    h.push_str("<table>\n<tr><th>Quantity</th><th>Value</th><th>Unit</th></tr>\n");
    for (q, v, u) in rows {
        let _ = writeln!(
            h,
            "<tr><td>{q}</td><td class=\"num\">{v}</td><td>{u}</td></tr>"
        );
    }
    let _ = writeln!(
        h,
        "</table>\n<p>Input power: {in_name}. The shaft torque is the FMU's <code>shaft_torque</code> \
         (positive: the shaft drives the machine).</p>"
    );
}

/// Reads one efficiency of a point.
type Getter = fn(&Point) -> f64;

fn speed_label(w: f64) -> String {
    format!("{} rpm", fx(rpm(w), 0))
}

fn over_pressure(h: &mut String, ds: &Datasheet) {
    h.push_str("<h3>Efficiency over pressure</h3>\n");
    let rows = match &ds.over_pressure {
        Ok(r) => r,
        Err(e) => return error_note(h, "efficiency over pressure", e),
    };
    let Some(first) = rows.first() else { return };
    let labels: Vec<String> = first.iter().map(|p| speed_label(p.speed)).collect();
    let _ = writeln!(
        h,
        "<p>At full swivel angle {}&deg;, three speeds.</p>\n<div class=\"ds-row\">",
        fx(deg(ds.grid.beta_max), 1)
    );
    let charts: [(&str, Getter); 3] = [
        ("Volumetric efficiency", |p| p.eta_v),
        ("Hydromechanical efficiency", |p| p.eta_hm),
        ("Overall efficiency", |p| p.eta_t),
    ];
    for (title, get) in charts {
        let series: Vec<Series> = (0..3)
            .map(|k| Series {
                label: &labels[k],
                points: rows
                    .iter()
                    .map(|r| (bar(r[k].dp), 100.0 * get(&r[k])))
                    .collect(),
            })
            .collect();
        let axes = Axes {
            title,
            x_label: "pressure difference [bar]",
            y_label: "efficiency [%]",
            y_range: None,
        };
        h.push_str(&line_chart(&axes, &series));
        h.push('\n');
    }
    h.push_str("<table>\n<tr><th rowspan=\"2\">&Delta;p [bar]</th><th colspan=\"3\">&eta;<sub>v</sub> [%]</th>\
        <th colspan=\"3\">&eta;<sub>hm</sub> [%]</th><th colspan=\"3\">&eta;<sub>t</sub> [%]</th></tr>\n<tr>");
    for _ in 0..3 {
        for l in &labels {
            let _ = write!(h, "<th>{}</th>", esc(l));
        }
    }
    h.push_str("</tr>\n");
    for r in rows {
        let _ = write!(h, "<tr><td class=\"num\">{}</td>", fx(bar(r[0].dp), 0));
        for get in [
            |p: &Point| p.eta_v,
            |p: &Point| p.eta_hm,
            |p: &Point| p.eta_t,
        ] {
            for p in r {
                let _ = write!(h, "<td class=\"num\">{}</td>", pct(get(p)));
            }
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n</div>\n");
}

fn over_angle(h: &mut String, ds: &Datasheet) {
    h.push_str("<h3>Efficiency over swivel angle</h3>\n");
    let pts = match &ds.over_angle {
        Ok(p) => p,
        Err(e) => return error_note(h, "efficiency over swivel angle", e),
    };
    let _ = writeln!(
        h,
        "<p>At rated pressure difference {} bar and rated speed {} rpm.</p>\n<div class=\"ds-row\">",
        fx(bar(ds.grid.dp_rated), 0),
        fx(rpm(ds.grid.speed_rated), 0)
    );
    let mk = |label, get: fn(&Point) -> f64| Series {
        label,
        points: pts.iter().map(|p| (deg(p.beta), 100.0 * get(p))).collect(),
    };
    let series = [
        mk("volumetric", |p| p.eta_v),
        mk("hydromechanical", |p| p.eta_hm),
        mk("overall", |p| p.eta_t),
    ];
    let axes = Axes {
        title: "Efficiency over swivel angle",
        x_label: "swivel angle [deg]",
        y_label: "efficiency [%]",
        y_range: None,
    };
    h.push_str(&line_chart(&axes, &series));
    h.push_str("\n<table>\n<tr><th>&beta; [deg]</th><th>&eta;<sub>v</sub> [%]</th><th>&eta;<sub>hm</sub> [%]</th>\
        <th>&eta;<sub>t</sub> [%]</th><th>flow [L/min]</th><th>shaft torque [N.m]</th></tr>\n");
    for p in pts {
        let _ = writeln!(
            h,
            "<tr><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>\
             <td class=\"num\">{}</td><td class=\"num\">{}</td></tr>",
            fx(deg(p.beta), 1),
            pct(p.eta_v),
            pct(p.eta_hm),
            pct(p.eta_t),
            sig3(lpm(p.flow)),
            sig3(p.torque)
        );
    }
    h.push_str("</table>\n</div>\n");
}

fn ms(t: Option<f64>) -> String {
    t.map(|t| fx(t * 1e3, 1))
        .unwrap_or_else(|| "not reached".into())
}

fn responses(h: &mut String, ds: &Datasheet) {
    h.push_str("<h3>Setting system response</h3>\n");
    let _ = writeln!(
        h,
        "<p class=\"note\">In the machine's own <code>control_mode = measured_pressure</code>: the setting-chamber \
         pressure <code>chamber_A.p_measured</code> is stepped between {} bar and the working pressure, at rated \
         pressure difference and speed, with the machine's own pulsation choice. No controller FMU (MMC, HP, D1FB) \
         is wired, so these times are those of the swivel mechanics (setting pistons, springs, inertia, friction) \
         for an ideal pressure step; with a controller, its valve and the filling of the setting chamber add to \
         them. Communication step {} ms (crossings interpolated), relative tolerance {}; each window ends {} s \
         after the step or once the swivel has rested at a stop or stuck for 10 ms (after at least 50 ms).</p>",
        fx(bar(efficiency::P_LOW), 0),
        fx(response::H * 1e3, 2),
        response::RTOL,
        response::WINDOW
    );
    let tr = match &ds.response {
        Ok(t) => t,
        Err(e) => return error_note(h, "setting-system response", e),
    };
    h.push_str("<div class=\"ds-row\">");
    let label = |t: &Transition| t.kind();
    // up to twice the slower 90 % time: the motion, not the rest after it
    let t_end = tr
        .iter()
        .filter_map(|t| t.t90)
        .fold(0.0, f64::max)
        .max(1e-3)
        * 2.0;
    let series: Vec<Series> = tr
        .iter()
        .map(|t| Series {
            label: label(t),
            points: t
                .trace
                .iter()
                .filter(|(s, _)| *s <= t_end)
                .map(|(s, b)| (s * 1e3, deg(*b)))
                .collect(),
        })
        .collect();
    let axes = Axes {
        title: "Swivel angle after the pressure step",
        x_label: "time after the step [ms]",
        y_label: "swivel angle [deg]",
        y_range: None,
    };
    h.push_str(&line_chart(&axes, &series));
    h.push_str(
        "\n<table>\n<tr><th>Transition</th><th>p chamber [bar]</th><th>&beta; [deg]</th>\
        <th>t<sub>10</sub> [ms]</th><th>t<sub>90</sub> [ms]</th><th>10-90 % [ms]</th></tr>\n",
    );
    for t in tr {
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td class=\"num\">{} &rarr; {}</td><td class=\"num\">{} &rarr; {}</td>\
             <td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>",
            label(t),
            fx(bar(t.p_from), 0),
            fx(bar(t.p_to), 0),
            fx(deg(t.beta_from), 1),
            fx(deg(t.beta_to), 1),
            ms(t.t10),
            ms(t.t90),
            ms(t.rise())
        );
    }
    h.push_str("</table>\n</div>\n");
}

fn ripple_part(h: &mut String, ds: &Datasheet) {
    h.push_str("<h3>Flow ripple at the rated point</h3>\n");
    let _ = writeln!(
        h,
        "<p>From the piston-resolved model (<code>module.pulsation = pistons</code>: every displacement chamber \
         a state) at rated pressure difference and speed, full angle. Run settings, chosen to keep the build \
         short: relative tolerance {}, {} revolution(s) to settle, then {} revolutions sampled {} times per piston \
         period (each sample the FMU's <code>Q_B_step</code> / <code>Q_A_step</code>, the volume of the step over its length); the spectrum is the discrete Fourier transform over the sampled revolutions, at the shaft orders.</p>",
        ripple::RTOL,
        ripple::WARM_REVS,
        ripple::REVS,
        ripple::SAMPLES_PER_PISTON
    );
    let r = match &ds.ripple {
        Ok(r) => r,
        Err(e) => return error_note(h, "flow ripple", e),
    };
    flow_trace(h, ds.op, r);
    spectrum(h, r);
}

fn flow_trace(h: &mut String, op: Operation, r: &Ripple) {
    h.push_str("<div class=\"ds-row\">");
    // the last sampled revolution, over the shaft angle
    let last = (ripple::REVS - 1) as f64;
    let series = [Series {
        label: "",
        points: r
            .trace
            .iter()
            .filter(|(rev, _)| *rev >= last)
            .map(|(rev, q)| ((rev - last) * 360.0, lpm(*q)))
            .collect(),
    }];
    let axes = Axes {
        title: match op {
            Operation::Pump => "Flow delivered at port B",
            Operation::Motor => "Flow taken in at port A",
        },
        x_label: "shaft angle in the last sampled revolution [deg]",
        y_label: "flow [L/min]",
        y_range: None,
    };
    h.push_str(&line_chart(&axes, &series));
    let f_piston = r.z as f64 * r.speed / TAU;
    let rows: [(&str, String, &str); 6] = [
        ("Mean flow", sig3(lpm(r.mean)), "L/min"),
        (
            "Peak-to-peak of the samples",
            sig3(lpm(r.peak_to_peak)),
            "L/min",
        ),
        (
            "Peak-to-peak / mean",
            fx(100.0 * r.peak_to_peak / r.mean.abs(), 1),
            "%",
        ),
        ("Pistons z", r.z.to_string(), ""),
        ("Piston frequency z n", fx(f_piston, 0), "Hz"),
        ("Communication step", sig3(r.h * 1e6), "&micro;s"),
    ];
    h.push_str("\n<table>\n<tr><th>Quantity</th><th>Value</th><th>Unit</th></tr>\n");
    for (q, v, u) in rows {
        let _ = writeln!(
            h,
            "<tr><td>{q}</td><td class=\"num\">{v}</td><td>{u}</td></tr>"
        );
    }
    h.push_str("</table>\n</div>\n");
}

fn spectrum(h: &mut String, r: &Ripple) {
    h.push_str("<div class=\"ds-row\">");
    let mean = r.mean.abs().max(f64::MIN_POSITIVE);
    let bars: Vec<(f64, f64)> = r
        .orders
        .iter()
        .enumerate()
        .map(|(i, a)| ((i + 1) as f64, 100.0 * a / mean))
        .collect();
    let axes = Axes {
        title: "Flow ripple spectrum",
        x_label: "shaft order [1]",
        y_label: "amplitude / mean flow [%]",
        y_range: None,
    };
    h.push_str(&bar_chart(&axes, &bars));
    h.push_str("\n<table>\n<tr><th>Order</th><th>Frequency [Hz]</th><th>Amplitude [L/min]</th><th>of mean [%]</th></tr>\n");
    let f1 = r.speed / TAU;
    // the piston orders and whatever else stands out
    for (i, a) in r.orders.iter().enumerate() {
        let k = i + 1;
        let rel = a / mean;
        if k % r.z != 0 && rel < 0.005 {
            continue;
        }
        let _ = writeln!(
            h,
            "<tr><td class=\"num\">{k}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>",
            fx(k as f64 * f1, 0),
            sig3(lpm(*a)),
            fx(100.0 * rel, 2)
        );
    }
    h.push_str("</table>\n</div>\n");
}
