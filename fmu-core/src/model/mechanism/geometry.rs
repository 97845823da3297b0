//! Loop closure of a rigid link between a swash-plate point and a slider.
//!
//! A point `P0` fixed to the swash plate turns with the swivel angle; a link of
//! length `L` joins it to a slider moving on the line `O + u e`. The closure
//! `|O + u e - P(beta)| = L` gives `u(beta)` and, by implicit differentiation,
//! `du/dbeta` and `d2u/dbeta2` exactly.

/// Swash-plate point at swivel angle `beta` (rotation by `-beta`), and its
/// first and second derivatives with respect to `beta`.
#[inline]
pub fn body_point(p0: [f64; 2], beta: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
    body_point_sc(p0, beta.sin_cos())
}

/// [`body_point`] from `beta.sin_cos()` (see
/// [`super::Mechanism::kinematics_sc`] for why).
#[inline]
pub fn body_point_sc(p0: [f64; 2], (s, c): (f64, f64)) -> ([f64; 2], [f64; 2], [f64; 2]) {
    let p = [p0[0] * c + p0[1] * s, -p0[0] * s + p0[1] * c];
    let dp = [p[1], -p[0]];
    let ddp = [-p[0], -p[1]];
    (p, dp, ddp)
}

/// Slider solution: `u`, `du/dbeta`, `d2u/dbeta2`, and whether the link reaches.
///
/// `branch = +1` takes the slider position further along `e` (the link points
/// along `+e` from the plate point), `-1` the other.
#[inline]
pub fn slider(
    p0: [f64; 2],
    origin: [f64; 2],
    e: [f64; 2],
    link: f64,
    branch: f64,
    beta: f64,
) -> (f64, f64, f64, bool) {
    slider_sc(p0, origin, e, link, branch, beta.sin_cos())
}

/// [`slider`] from `beta.sin_cos()` (see
/// [`super::Mechanism::kinematics_sc`] for why).
#[inline]
pub fn slider_sc(
    p0: [f64; 2],
    origin: [f64; 2],
    e: [f64; 2],
    link: f64,
    branch: f64,
    sc: (f64, f64),
) -> (f64, f64, f64, bool) {
    let (p, dp, ddp) = body_point_sc(p0, sc);
    let d = [origin[0] - p[0], origin[1] - p[1]];
    let de = d[0] * e[0] + d[1] * e[1];
    let disc = de * de - (d[0] * d[0] + d[1] * d[1]) + link * link;
    let valid = disc > 0.0;
    let u = -de + branch * disc.max(0.0).sqrt();
    // w = S - P, the link vector.
    let w = [d[0] + u * e[0], d[1] + u * e[1]];
    let we = w[0] * e[0] + w[1] * e[1];
    if we.abs() < 1e-300 {
        return (u, 0.0, 0.0, false);
    }
    let n = w[0] * dp[0] + w[1] * dp[1];
    let du = n / we;
    // Differentiate du = N/D with w' = du e - P'.
    let wd = [du * e[0] - dp[0], du * e[1] - dp[1]];
    let nd = wd[0] * dp[0] + wd[1] * dp[1] + w[0] * ddp[0] + w[1] * ddp[1];
    let dd = wd[0] * e[0] + wd[1] * e[1];
    let ddu = (nd * we - n * dd) / (we * we);
    (u, du, ddu, valid)
}
