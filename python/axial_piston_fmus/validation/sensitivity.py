"""Sensitivity and identifiability of the tuned parameters.

At the tuned point x* the residual vector r (sqrt-weighted angle errors,
sum r^2 = objective) and its finite-difference Jacobian J = dr/dx are
formed (in parallel, see tuning.fd_jacobian). Then:

  - normalised sensitivity of parameter j: S_j = ||J_j|| |x_j| / ||r_ref||
    where r_ref is the measured angle's sqrt-weighted deviation from its
    mean: the relative change of the fit per relative change of x_j;
  - Fisher information F = J^T J / s^2 with the residual variance
    s^2 = r.r / (n_eff - p); the residuals of filtered data are correlated,
    so n_eff = n / (1 + 2 sum rho_k) (autocorrelation summed to its first
    zero crossing) - otherwise the standard errors would be far too small;
  - covariance C = F^-1 (pseudo-inverse when singular), relative standard
    error RSE_j = sqrt(C_jj) / |x_j|, correlation matrix, condition number of
    F scaled by the parameter values;
  - a parameter is *unidentifiable* from this data when RSE_j exceeds
    ``rse_limit`` (default 5 %: the twin experiment's accuracy goal), when
    its sensitivity is zero, or when it correlates with another by
    |rho| > ``corr_limit`` (0.98): the data then only fixes a combination.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .tuning import Pool

from dataclasses import dataclass

import numpy as np


@dataclass
class Sensitivity:
    names: list[str]
    x: np.ndarray
    normalized: np.ndarray
    rse: np.ndarray
    correlation: np.ndarray
    condition: float
    n: int
    n_eff: float
    identifiable: list[bool]
    reasons: list[str]
    rse_limit: float
    corr_limit: float

    def table(self) -> str:
        lines = [
            "sensitivity at the tuned point:",
            f"  residuals n = {self.n}, effective n = {self.n_eff:.0f} (autocorrelated residuals), "
            f"condition number of the scaled Fisher information = {self.condition:.3g}",
            f"  {'parameter':22s} {'value':>10s} {'norm. sens.':>11s} {'rel. std err':>12s}  verdict",
        ]
        for i, n in enumerate(self.names):
            v = "identifiable" if self.identifiable[i] else f"UNIDENTIFIABLE: {self.reasons[i]}"
            lines.append(f"  {n:22s} {self.x[i]:10.4g} {self.normalized[i]:11.4g} {100 * self.rse[i]:11.3g}%  {v}")
        lines.append("  correlation matrix:")
        for i, n in enumerate(self.names):
            lines.append(f"    {n:22s} " + " ".join(f"{c:+.3f}" for c in self.correlation[i]))
        return "\n".join(lines)


def effective_samples(r: np.ndarray) -> float:
    r = r - r.mean()
    n = len(r)
    if n < 4 or not np.any(r):
        return float(n)
    f = np.fft.rfft(r, 2 * n)
    ac = np.fft.irfft(f * np.conj(f))[:n]
    ac /= ac[0]
    s = 0.0
    for k in range(1, n):
        if ac[k] <= 0:
            break
        s += ac[k]
    return float(n / (1 + 2 * s))


def analyse(
    names: list[str],
    x: np.ndarray,
    r: np.ndarray,
    jac: np.ndarray,
    r_ref: np.ndarray,
    rse_limit: float = 0.05,
    corr_limit: float = 0.98,
) -> Sensitivity:
    """``jac`` = dr/dx (physical units), ``r`` residuals at x, ``r_ref`` reference for normalisation."""
    x = np.asarray(x, float)
    n, p = jac.shape
    n_eff = max(effective_samples(r), p + 1.0)
    s2 = float(r @ r) / max(n_eff - p, 1.0)
    # information of n correlated samples ~ that of n_eff independent ones
    F = jac.T @ jac / s2 * (n_eff / n)
    C = np.linalg.pinv(F)
    sd = np.sqrt(np.maximum(np.diag(C), 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        rse = np.where(np.abs(x) > 0, sd / np.abs(x), np.inf)
        corr = C / np.outer(sd, sd)
    corr = np.nan_to_num(corr)
    scale = np.where(np.abs(x) > 0, np.abs(x), 1.0)
    Fs = F * np.outer(scale, scale)
    ev = np.linalg.eigvalsh(Fs)
    cond = float(ev.max() / ev.min()) if ev.min() > 0 else float("inf")
    col = np.linalg.norm(jac, axis=0)
    normalized = col * np.abs(x) / max(float(np.linalg.norm(r_ref)), 1e-300)
    ident, why = [], []
    for j in range(p):
        rs = []
        if col[j] == 0:
            rs.append("the data does not depend on it (zero sensitivity)")
        elif rse[j] > rse_limit:
            rs.append(f"relative standard error {100 * rse[j]:.3g} % > {100 * rse_limit:g} %")
        for k in range(p):
            if k != j and abs(corr[j, k]) > corr_limit:
                rs.append(f"correlated with {names[k]} (rho = {corr[j, k]:+.3f})")
        ident.append(not rs)
        why.append("; ".join(rs))
    return Sensitivity(list(names), x, normalized, rse, corr, cond, n, n_eff, ident, why, rse_limit, corr_limit)


def sensitivity_at(
    pool: Pool, x: np.ndarray, fd_step: float = 0.01, rse_limit: float = 0.05, corr_limit: float = 0.98
) -> Sensitivity:
    """Jacobian at x (SI) through the pool, then ``analyse``."""
    from .tuning import fd_jacobian

    lo = np.array([s.lower for s in pool.specs])
    rg = np.array([s.range for s in pool.specs])
    z = np.clip((np.asarray(x, float) - lo) / rg, 0, 1)
    r, jz, _ = fd_jacobian(pool, z, None, fd_step)
    jac = jz / rg
    refs = []
    for s in pool.setups:
        m = s.time >= s.weight_start
        t = s.time[m]
        w = np.zeros(len(t))
        w[:-1] += np.diff(t) / 2
        w[1:] += np.diff(t) / 2
        a = s.angle_measured[m]
        refs.append(np.sqrt(w) * (a - a.mean()))
    return analyse(pool.names, np.asarray(x, float), r, jac, np.concatenate(refs), rse_limit, corr_limit)
