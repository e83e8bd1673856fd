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


def onset_to_end(t: np.ndarray, rg2_over_R2: np.ndarray, deepest: float, plateau: float = 0.9
                 ) -> tuple[np.ndarray, np.ndarray]:
    """The duration of the collapse process per replica: the first crossing of ``deepest``
    minus the last time before it that R_g^2/R^2 was above ``plateau`` (tau0).

    A replica that never crosses ``deepest`` is right-censored at the end of the window
    minus its last time above ``plateau``.
    """
    t = np.asarray(t, float)
    y = np.asarray(rg2_over_R2, float)
    end, collapsed = collapse_times(t, y, deepest)
    out = np.empty(y.shape[1])
    for r in range(y.shape[1]):
        upto = t <= end[r]
        above = np.flatnonzero(upto & (y[:, r] > plateau))
        start = t[above[-1]] if len(above) else t[0]
        out[r] = end[r] - start
    return out, collapsed


def restricted_mean(times: np.ndarray, collapsed: np.ndarray, horizon: float) -> float:
    """Restricted mean collapse time: the area under the Kaplan--Meier survival function
    from 0 to ``horizon`` (tau0; ``scipy.stats.ecdf`` on censored data)."""
    times = np.asarray(times, float)
    collapsed = np.asarray(collapsed, bool)
    if not collapsed.any():
        return float(horizon)
    data = stats.CensoredData(uncensored=times[collapsed], right=times[~collapsed])
    sf = stats.ecdf(data).sf
    q = np.clip(np.concatenate([[0.0], sf.quantiles, [horizon]]), 0.0, horizon)
    s = sf.evaluate(q[:-1])  # right-continuous steps: the value on [q_i, q_i+1)
    return float(np.sum(s * np.diff(q)))


def collapse_statistics(times: np.ndarray, collapsed: np.ndarray, window: float) -> dict:
    """The statistics of one reading of tau_c over replicas: the paper's (mean and standard
    deviation over the collapsed replicas), the Kaplan--Meier median with its 95% interval,
    and the restricted mean up to ``window``."""
    times = np.asarray(times, float)
    collapsed = np.asarray(collapsed, bool)
    km = km_median(times, collapsed)
    done = times[collapsed]
    nan = float("nan")
    return {"collapsed": int(collapsed.sum()), "replicas": int(len(times)),
            "mean_collapsed": float(done.mean()) if len(done) else nan,
            "sd_collapsed": float(done.std(ddof=1)) if len(done) > 1 else nan,
            "km_median": km.median, "km_low": km.ci_low, "km_high": km.ci_high,
            "restricted_mean": restricted_mean(times, collapsed, window),
            "window": float(window)}


def _logistic_fit(g: np.ndarray, k: np.ndarray, n: np.ndarray) -> float:
    """Maximum-likelihood midpoint of p(Gamma) = 1/(1 + exp(-(Gamma - Gamma_c)/w))
    for k of n collapsed at each Gamma (nan if the data do not bracket 1/2)."""
    from scipy import optimize

    f = k / n
    if not (f.min() <= 0.5 <= f.max() and f.min() < f.max()):
        return float("nan")  # the grid does not bracket the transition
    span = g.max() - g.min()

    def nll(p):
        gc, logw = p
        z = np.clip((g - gc) / np.exp(logw), -50, 50)
        lp = -np.logaddexp(0, -z)
        lq = -np.logaddexp(0, z)
        return -np.sum(k * lp + (n - k) * lq)

    start = [float(np.interp(0.5, np.sort(f), g[np.argsort(f)])), np.log(span / 10)]
    res = optimize.minimize(nll, start, method="Nelder-Mead",
                            options={"xatol": 1e-8, "fatol": 1e-10, "maxiter": 4000})
    gc = float(res.x[0])
    return gc if g.min() - span <= gc <= g.max() + span else float("nan")


def _divergence_fit(g: np.ndarray, tau: np.ndarray) -> float:
    """Gamma where a straight line through 1/tau_c against Gamma reaches zero (nan with
    fewer than two finite points or a non-positive slope)."""
    ok = np.isfinite(tau) & (tau > 0)
    if ok.sum() < 2:
        return float("nan")
    fit = stats.linregress(g[ok], 1.0 / tau[ok])
    if not fit.slope > 0:
        return float("nan")
    return float(-fit.intercept / fit.slope)


def gamma_c_readings(rows: list[dict], threshold: str, min_replicas: int = 20,
                     bootstrap: int = 500, seed: int = 0) -> dict[str, dict]:
    """Gamma_c of pooled collapse records (``gamma``, ``tau_c_by_reading[threshold]`` with
    ``times``, ``censored``) under two readings: ``half_collapsed`` (logistic fit of the
    fraction collapsed within the window) and ``divergence`` (where 1/tau_c, the mean over
    collapsed replicas, extrapolates to zero). Intervals are percentile bootstraps over
    replicas (resampled within each Gamma) when every Gamma has at least ``min_replicas``
    replicas; otherwise the value is a point estimate (``interval: false``)."""
    gs = np.array(sorted({r["gamma"] for r in rows}), float)
    per = []
    for g in gs:
        t, c = [], []
        for r in rows:
            if r["gamma"] == g:
                rd = r["tau_c_by_reading"][threshold]
                t += list(rd["times"])
                c += [not x for x in rd["censored"]]
        per.append((np.array(t, float), np.array(c, bool)))
    n = np.array([len(t) for t, _ in per], float)

    def estimate(samples):
        k = np.array([c.sum() for _, c in samples], float)
        nn = np.array([len(c) for _, c in samples], float)
        tau = np.array([t[c].mean() if c.any() and c.mean() >= 0.5 else np.nan
                        for t, c in samples])
        return _logistic_fit(gs, k, nn), _divergence_fit(gs, tau)

    point = estimate(per)
    interval = bool(len(gs) and n.min() >= min_replicas)
    lows, highs = [None, None], [None, None]
    if interval:
        rng = np.random.default_rng(seed)
        boots = []
        for _ in range(bootstrap):
            res = []
            for t, c in per:
                idx = rng.integers(0, len(t), len(t))
                res.append((t[idx], c[idx]))
            boots.append(estimate(res))
        b = np.array(boots, float)
        for j in range(2):
            col = b[:, j][np.isfinite(b[:, j])]
            if len(col) >= 0.9 * bootstrap:
                lows[j], highs[j] = (float(v) for v in np.percentile(col, [2.5, 97.5]))
    fk = [float(c.mean()) if len(c) else float("nan") for _, c in per]
    return {name: {"gamma_c": None if not np.isfinite(point[j]) else float(point[j]),
                   "low": lows[j], "high": highs[j], "interval": interval and lows[j] is not None,
                   "replicas_per_gamma": n.tolist(), "gammas": gs.tolist(),
                   "fraction_collapsed": fk,
                   "bracketed": bool(fk and min(fk) < 0.5 <= max(fk))}
            for j, name in enumerate(("half_collapsed", "divergence"))}
