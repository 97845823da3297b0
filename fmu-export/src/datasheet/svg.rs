//! Small SVG charts written by hand: line charts (several series over one
//! x axis) and bar charts, with axis labels, units, ticks and a legend.
//! Coordinates are printed with one decimal, so the same data give the
//! same bytes.

use std::fmt::Write as _;

use crate::fmt::html_escape as esc;

/// Chart size [px].
const W: f64 = 480.0;
const HGT: f64 = 320.0;
/// Plot area margins [px]: left, right, top, bottom.
const ML: f64 = 62.0;
const MR: f64 = 14.0;
const MT: f64 = 28.0;
const MB: f64 = 62.0;
/// Series colours (colour-blind safe).
const COLOURS: [&str; 4] = ["#0072b2", "#d55e00", "#009e73", "#cc79a7"];
/// Series dash patterns, so the curves differ in print too.
const DASHES: [&str; 4] = ["", "6 3", "2 3", "8 3 2 3"];

/// One curve.
pub struct Series<'a> {
    pub label: &'a str,
    pub points: Vec<(f64, f64)>,
}

/// What a chart shows.
pub struct Axes<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    /// Fixed y range, or `None` to fit the data.
    pub y_range: Option<(f64, f64)>,
}

/// Round tick spacing for a span: 1, 2 or 5 times a power of ten.
pub fn nice_step(span: f64, max_ticks: usize) -> f64 {
    if !(span.is_finite() && span > 0.0) {
        return 1.0;
    }
    let raw = span / max_ticks.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag)
}

/// Tick label: as many decimals as the step needs, no float noise.
pub fn tick_label(v: f64, step: f64) -> String {
    let dec = (-step.log10().floor()).max(0.0) as usize;
    let s = format!("{v:.dec$}");
    if s.starts_with('-') && s.trim_start_matches(['-', '0', '.']).is_empty() {
        s[1..].to_string()
    } else {
        s
    }
}

/// A range widened to whole tick steps.
fn padded(lo: f64, hi: f64) -> (f64, f64, f64) {
    let (lo, hi) = if hi > lo {
        (lo, hi)
    } else {
        (
            lo - 0.5 * lo.abs().max(1e-12),
            hi + 0.5 * hi.abs().max(1e-12),
        )
    };
    let step = nice_step(hi - lo, 6);
    ((lo / step).floor() * step, (hi / step).ceil() * step, step)
}

fn extent(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        })
}

/// Frame, ticks, grid and labels; returns the data-to-pixel maps.
struct Frame {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl Frame {
    fn px(&self, x: f64) -> f64 {
        ML + (x - self.x0) / (self.x1 - self.x0) * (W - ML - MR)
    }
    fn py(&self, y: f64) -> f64 {
        HGT - MB - (y - self.y0) / (self.y1 - self.y0) * (HGT - MT - MB)
    }
}

fn open(s: &mut String, axes: &Axes) {
    let _ = write!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {W} {HGT}\" width=\"{W}\" height=\"{HGT}\" \
         role=\"img\" aria-label=\"{t}\" font-family=\"sans-serif\" font-size=\"11\">\
         <rect width=\"{W}\" height=\"{HGT}\" fill=\"white\"/>\
         <text x=\"{cx:.1}\" y=\"16\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">{t}</text>",
        t = esc(axes.title),
        cx = W / 2.0
    );
}

fn axes_and_grid(s: &mut String, f: &Frame, xs: f64, ys: f64, axes: &Axes) {
    let mut x = (f.x0 / xs).ceil() * xs;
    while x <= f.x1 + 1e-9 * xs {
        let p = f.px(x);
        let _ = write!(
            s,
            "<line x1=\"{p:.1}\" y1=\"{:.1}\" x2=\"{p:.1}\" y2=\"{:.1}\" stroke=\"#ddd\"/>\
             <text x=\"{p:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>",
            MT,
            HGT - MB,
            HGT - MB + 14.0,
            tick_label(x, xs)
        );
        x += xs;
    }
    let mut y = (f.y0 / ys).ceil() * ys;
    while y <= f.y1 + 1e-9 * ys {
        let p = f.py(y);
        let _ = write!(
            s,
            "<line x1=\"{ML}\" y1=\"{p:.1}\" x2=\"{:.1}\" y2=\"{p:.1}\" stroke=\"#ddd\"/>\
             <text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            W - MR,
            ML - 5.0,
            p + 4.0,
            tick_label(y, ys)
        );
        y += ys;
    }
    let _ = write!(
        s,
        "<rect x=\"{ML}\" y=\"{MT}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"none\" stroke=\"#333\"/>\
         <text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>\
         <text transform=\"translate(14 {:.1}) rotate(-90)\" text-anchor=\"middle\">{}</text>",
        W - ML - MR,
        HGT - MT - MB,
        ML + (W - ML - MR) / 2.0,
        HGT - MB + 30.0,
        esc(axes.x_label),
        MT + (HGT - MT - MB) / 2.0,
        esc(axes.y_label)
    );
}

/// A line chart of several series with markers and a legend.
pub fn line_chart(axes: &Axes, series: &[Series]) -> String {
    let (xa, xb) = extent(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let (ya, yb) = axes
        .y_range
        .unwrap_or_else(|| extent(series.iter().flat_map(|s| s.points.iter().map(|p| p.1))));
    let (x0, x1, xs) = padded(xa, xb);
    let (y0, y1, ys) = padded(ya, yb);
    let f = Frame { x0, x1, y0, y1 };
    let mut s = String::new();
    open(&mut s, axes);
    axes_and_grid(&mut s, &f, xs, ys, axes);
    let markers = series.iter().all(|c| c.points.len() <= 40);
    for (i, c) in series.iter().enumerate() {
        let col = COLOURS[i % COLOURS.len()];
        let path: Vec<String> = c
            .points
            .iter()
            .filter(|p| p.1.is_finite())
            .map(|p| format!("{:.1},{:.1}", f.px(p.0), f.py(p.1)))
            .collect();
        let _ = write!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{col}\" stroke-width=\"2\" stroke-dasharray=\"{}\"/>",
            path.join(" "),
            DASHES[i % DASHES.len()]
        );
        if markers {
            for p in &path {
                let (x, y) = p.split_once(',').unwrap_or(("0", "0"));
                let _ = write!(
                    s,
                    "<circle cx=\"{x}\" cy=\"{y}\" r=\"2.5\" fill=\"{col}\"/>"
                );
            }
        }
        if series.len() > 1 {
            // one row under the axis label, so the legend never hides a curve
            let ly = HGT - 8.0;
            let lx = ML + i as f64 * (W - ML - MR) / series.len() as f64;
            let _ = write!(
                s,
                "<line x1=\"{lx:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{col}\" stroke-width=\"2\" \
                 stroke-dasharray=\"{}\"/><text x=\"{:.1}\" y=\"{ly:.1}\">{}</text>",
                ly - 4.0,
                lx + 22.0,
                ly - 4.0,
                DASHES[i % DASHES.len()],
                lx + 27.0,
                esc(c.label)
            );
        }
    }
    s.push_str("</svg>");
    s
}

/// A bar chart over integer x positions (e.g. shaft orders).
pub fn bar_chart(axes: &Axes, bars: &[(f64, f64)]) -> String {
    let (xa, xb) = extent(bars.iter().map(|b| b.0));
    let (_, yb) = extent(bars.iter().map(|b| b.1));
    let (x0, x1, xs) = padded(xa - 1.0, xb + 1.0);
    let (y0, y1, ys) = padded(0.0, yb.max(1e-12));
    let f = Frame { x0, x1, y0, y1 };
    let mut s = String::new();
    open(&mut s, axes);
    axes_and_grid(&mut s, &f, xs, ys, axes);
    let bw = ((f.px(1.0) - f.px(0.0)) * 0.6).max(1.5);
    for (x, y) in bars {
        let top = f.py(*y);
        let _ = write!(
            s,
            "<rect x=\"{:.1}\" y=\"{top:.1}\" width=\"{bw:.1}\" height=\"{:.1}\" fill=\"{}\"/>",
            f.px(*x) - bw / 2.0,
            f.py(0.0) - top,
            COLOURS[0]
        );
    }
    s.push_str("</svg>");
    s
}
