"""Crumpling: collapse times from R_g^2/R^2 series, censored survival estimates, Gamma_c."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats


def collapse_times(t: np.ndarray, rg2_over_R2: np.ndarray, threshold: float
                   ) -> tuple[np.ndarray, np.ndarray]:
    """tau_c per replica: the first time R_g^2/R^2 falls below ``threshold``.

    Parameters
    ----------
    t : (T,) tau0; rg2_over_R2 : (T, R)

    Returns
    -------
    times : (R,) collapse time, or the end of the window for a replica that did not collapse
    collapsed : (R,) bool; False marks a right-censored replica
    """
    y = np.asarray(rg2_over_R2)
    below = y < threshold
    collapsed = below.any(axis=0)
    first = np.argmax(below, axis=0)
    times = np.where(collapsed, np.asarray(t)[first], np.asarray(t)[-1])
    return times, collapsed


@dataclass(frozen=True)
class Survival:
    """Kaplan--Meier estimate of the collapse-time distribution (right-censored data).

    median : time at which the survival function reaches 1/2 (nan if it never does);
    ci_low, ci_high : its 95% confidence interval from the pointwise interval of S(t)
    (nan where not reached); n, events : replicas and observed collapses.
    """

    median: float
    ci_low: float
    ci_high: float
    n: int
    events: int


def km_median(times: np.ndarray, collapsed: np.ndarray, confidence: float = 0.95) -> Survival:
    """Kaplan--Meier median collapse time with censoring (``scipy.stats.ecdf``).

    A replica that has not collapsed by the end of its window is censored: neither
    dropped nor counted as collapsed.
    """
    times = np.asarray(times, float)
    collapsed = np.asarray(collapsed, bool)
    n, k = len(times), int(collapsed.sum())
    if n == 0:
        raise ValueError("no replicas")
    if k == 0:
        return Survival(np.nan, np.nan, np.nan, n, 0)
    data = stats.CensoredData(uncensored=times[collapsed], right=times[~collapsed])
    sf = stats.ecdf(data).sf
    q, p = sf.quantiles, sf.probabilities

    def crossing(prob):
        idx = np.flatnonzero(prob <= 0.5)
        return float(q[idx[0]]) if len(idx) else np.nan

    ci = sf.confidence_interval(confidence_level=confidence)
    lo_p = ci.low.evaluate(q)
    hi_p = ci.high.evaluate(q)
    return Survival(median=crossing(p), ci_low=crossing(lo_p), ci_high=crossing(hi_p),
                    n=n, events=k)


def critical_gamma(gammas: np.ndarray, fraction_collapsed: np.ndarray) -> float:
    """Gamma_c: the smallest Gamma at which at least half of the replicas collapse within the
    window, interpolated linearly in Gamma between the bracketing values (nan if never)."""
    g = np.asarray(gammas, float)
    f = np.asarray(fraction_collapsed, float)
    order = np.argsort(g)
    g, f = g[order], f[order]
    idx = np.flatnonzero(f >= 0.5)
    if len(idx) == 0:
        return float("nan")
    i = idx[0]
    if i == 0:
        return float(g[0])
    return float(g[i - 1] + (0.5 - f[i - 1]) * (g[i] - g[i - 1]) / (f[i] - f[i - 1]))


def fraction_collapsed_within(rows: list[dict], window_fraction: float
                              ) -> tuple[list[float], list[float]]:
    """(Gammas, fraction of replicas collapsed by ``window_fraction`` x each run's window)
    over ``rows`` of collapse records (``gamma``, ``replicas``, ``tau_c``, ``censored``,
    ``window``), pooling the rows of one Gamma."""
    gs = sorted({c["gamma"] for c in rows})
    f = []
    for g in gs:
        sel = [c for c in rows if c["gamma"] == g]
        n = sum(c["replicas"] for c in sel)
        k = sum(sum(1 for tc, cen in zip(c["tau_c"], c["censored"], strict=True)
                    if not cen and tc <= window_fraction * c["window"]) for c in sel)
        f.append(k / n)
    return gs, f


def gamma_c_by_window(rows: list[dict], fractions=(0.25, 0.5, 1.0)) -> dict:
    """Gamma_c (:func:`critical_gamma`) of pooled collapse records for windows cut to each
    fraction; ``upper_bound`` when half collapse already at the lowest Gamma (full window)."""
    out, f = {}, []
    for frac in fractions:
        gs, f = fraction_collapsed_within(rows, frac)
        out[f"{frac:g}"] = critical_gamma(gs, f)
    return {"gamma_c": out["1"], "by_window_fraction": out,
            "upper_bound": bool(f and f[0] >= 0.5)}
