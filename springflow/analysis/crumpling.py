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
    from scipy import optimize, special

    f = k / n
    if not (f.min() <= 0.5 <= f.max() and f.min() < f.max()):
        return float("nan")  # the grid does not bracket the transition
    span = g.max() - g.min()

    def nll(p):
        gc, logw = p
        w = np.exp(logw)
        u = (g - gc) / w
        z = np.clip(u, -50, 50)
        lp = -np.logaddexp(0, -z)
        lq = -np.logaddexp(0, z)
        # d(-log L)/dz = n sigma(z) - k; z = (Gamma - Gamma_c)/w, zero slope where clipped
        dz = (n * special.expit(z) - k) * (np.abs(u) < 50)
        return -np.sum(k * lp + (n - k) * lq), np.array([-dz.sum() / w, -(dz * z).sum()])

    start = [float(np.interp(0.5, np.sort(f), g[np.argsort(f)])), np.log(span / 10)]
    # the analytic gradient: a bootstrap of a few hundred fits per reading takes seconds
    res = optimize.minimize(nll, start, jac=True, method="BFGS", options={"gtol": 1e-9})
    gc = float(res.x[0])
    return gc if g.min() - span <= gc <= g.max() + span else float("nan")


def _logistic_fits(g: np.ndarray, k: np.ndarray, n: np.ndarray,
                   max_iter: int = 100) -> np.ndarray:
    """:func:`_logistic_fit` of many samples at once, (B, G) counts ``k`` of ``n`` (G,):
    Newton's method on the concave log-likelihood of logit p = b0 + b1 (Gamma - mean)/span
    (the same maximum, Gamma_c = mean - b0 span / b1), with step halving; a sample where it
    does not converge to b1 > 0 (separated data) is fitted by :func:`_logistic_fit`."""
    from scipy import special

    k = np.atleast_2d(np.asarray(k, float))
    f = k / n
    fmin, fmax = f.min(axis=1), f.max(axis=1)
    ok = (fmin <= 0.5) & (0.5 <= fmax) & (fmin < fmax)
    gm, span = g.mean(), g.max() - g.min()
    u = (g - gm) / span
    X = np.stack([np.ones_like(u), u], axis=1)  # (G, 2)

    def loglik(th, kk=k):
        z = th @ X.T
        return (kk * z - n * np.logaddexp(0, z)).sum(axis=1)

    start = np.array([float(np.interp(0.5, np.sort(fi), g[np.argsort(fi)])) for fi in f])
    th = np.stack([(gm - start) * 10 / span, np.full(len(k), 10.0)], axis=1)
    ll = loglik(th)
    converged = np.zeros(len(k), bool)
    for _ in range(max_iter):
        p = special.expit(th @ X.T)
        grad = (k - n * p) @ X  # (B, 2)
        W = n * p * (1 - p)
        # (the tiny ridge keeps separated samples, p -> 0 or 1 everywhere, solvable; they
        # do not converge and are refitted below)
        H = np.einsum("bg,gi,gj->bij", W, X, X) + 1e-12 * n.max() * np.eye(2)
        step = np.linalg.solve(H, grad[:, :, None])[:, :, 0]
        t = np.ones(len(k))
        new = th + step
        lnew = loglik(new)
        for _ in range(30):  # halve the steps that lower the likelihood
            worse = lnew < ll - 1e-12 * np.abs(ll)
            if not worse.any():
                break
            t[worse] /= 2
            new[worse] = th[worse] + t[worse, None] * step[worse]
            lnew[worse] = loglik(new[worse], k[worse])
        converged = np.abs(new - th).max(axis=1) < 1e-11 * (1 + np.abs(th).max(axis=1))
        th, ll = new, lnew
        if converged[ok].all():
            break
    with np.errstate(divide="ignore", invalid="ignore"):
        gc = gm - th[:, 0] * span / th[:, 1]
    good = ok & converged & (th[:, 1] > 0) & np.isfinite(gc)
    out = np.full(len(k), np.nan)
    inside = good & (g.min() - span <= gc) & (gc <= g.max() + span)
    out[inside] = gc[inside]
    for b in np.flatnonzero(ok & ~good):
        out[b] = _logistic_fit(g, k[b], n)
    return out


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

    def tau_of(samples):
        return np.array([t[c].mean() if c.any() and c.mean() >= 0.5 else np.nan
                         for t, c in samples])

    k0 = np.array([c.sum() for _, c in per], float)
    point = (_logistic_fit(gs, k0, n), _divergence_fit(gs, tau_of(per)))
    interval = bool(len(gs) and n.min() >= min_replicas)
    lows, highs = [None, None], [None, None]
    if interval:
        rng = np.random.default_rng(seed)
        ks, div = np.empty((bootstrap, len(gs))), np.empty(bootstrap)
        for i in range(bootstrap):
            res = []
            for t, c in per:
                idx = rng.integers(0, len(t), len(t))
                res.append((t[idx], c[idx]))
            ks[i] = [c.sum() for _, c in res]
            div[i] = _divergence_fit(gs, tau_of(res))
        # every resample's logistic fit at once (the same maximum as _logistic_fit's)
        b = np.stack([_logistic_fits(gs, ks, n), div], axis=1)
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


def dt_equivalence(arms: list[dict], margin: float = 0.1, bootstrap: int = 2000,
                   min_fraction: float = 0.5, seed: int = 0) -> dict:
    """Whether collapse times at a larger time step agree with a reference time step.

    Each arm pairs the replicas of one Gamma at the two time steps. The statistic is the
    mean collapse time restricted to the window (the area under the Kaplan--Meier survival
    curve up to the window; with censoring only at the window's end, the mean of
    min(tau_c, window)), which is the plain mean when every replica collapsed. The ratio
    test / reference is judged by two one-sided tests at 5% each: equivalent when its 90%
    percentile bootstrap interval lies inside [1 - margin, 1 + margin]. Replicas are
    resampled in pairs when both arms ran the same seeds (the same initial velocities),
    independently otherwise. A Gamma enters the pooled ratio (sum over Gamma of the test's
    restricted means over the reference's) only when at least ``min_fraction`` of the
    replicas of both arms collapsed: below that the window, not tau_c, sets the mean.

    Parameters
    ----------
    arms : list of dict with ``gamma``, ``window`` (tau0), ``reference`` and ``test``,
        each ``{"times": (R,) tau0, "collapsed": (R,) bool, "seeds": list, "dt": tau0}``
    margin : equivalence margin on the ratio of means
    bootstrap : bootstrap resamples
    min_fraction : fraction of replicas collapsed, in both arms, for a Gamma to count

    Returns
    -------
    dict with ``per_gamma`` rows (means, ratio, interval, equivalent), ``pooled`` (ratio,
    interval, equivalent, gammas used) and the test's parameters
    """
    rng = np.random.default_rng(seed)
    rows, pooled_ref, pooled_test, used = [], [], [], []
    for arm in sorted(arms, key=lambda a: a["gamma"]):
        w = float(arm["window"])
        ref, test = arm["reference"], arm["test"]
        t_r = np.asarray(ref["times"], float)
        c_r = np.asarray(ref["collapsed"], bool)
        t_t = np.asarray(test["times"], float)
        c_t = np.asarray(test["collapsed"], bool)
        for t, c in ((t_r, c_r), (t_t, c_t)):
            if (t[~c] < w * (1 - 1e-9)).any():
                raise ValueError(f"Gamma = {arm['gamma']}: a replica censored before the "
                                 f"window's end {w:g}")
        t_r, t_t = np.minimum(t_r, w), np.minimum(t_t, w)
        paired = list(ref.get("seeds") or []) == list(test.get("seeds") or []) and \
            len(t_r) == len(t_t) and ref.get("seeds") is not None
        if paired:
            idx = rng.integers(0, len(t_r), (bootstrap, len(t_r)))
            b_r, b_t = t_r[idx].mean(axis=1), t_t[idx].mean(axis=1)
        else:
            b_r = t_r[rng.integers(0, len(t_r), (bootstrap, len(t_r)))].mean(axis=1)
            b_t = t_t[rng.integers(0, len(t_t), (bootstrap, len(t_t)))].mean(axis=1)
        ratio = float(t_t.mean() / t_r.mean())
        lo, hi = (float(v) for v in np.percentile(b_t / b_r, [5.0, 95.0]))
        counts = min(c_r.mean(), c_t.mean()) >= min_fraction
        rows.append({"gamma": arm["gamma"], "window": w, "dt_reference": ref.get("dt"),
                     "dt_test": test.get("dt"), "replicas": [len(t_r), len(t_t)],
                     "fraction_collapsed": [float(c_r.mean()), float(c_t.mean())],
                     "restricted_mean": [float(t_r.mean()), float(t_t.mean())],
                     "mean_collapsed": [float(t_r[c_r].mean()) if c_r.any() else None,
                                        float(t_t[c_t].mean()) if c_t.any() else None],
                     "ratio": ratio, "low": lo, "high": hi, "paired": paired,
                     "equivalent": bool(1 - margin <= lo and hi <= 1 + margin),
                     "counts": bool(counts)})
        if counts:
            pooled_ref.append(b_r)
            pooled_test.append(b_t)
            used.append((arm["gamma"], float(t_r.mean()), float(t_t.mean())))
    pooled = None
    if used:
        ratio = sum(m for _, _, m in used) / sum(m for _, m, _ in used)
        b = np.sum(pooled_test, axis=0) / np.sum(pooled_ref, axis=0)
        lo, hi = (float(v) for v in np.percentile(b, [5.0, 95.0]))
        pooled = {"ratio": float(ratio), "low": lo, "high": hi,
                  "equivalent": bool(1 - margin <= lo and hi <= 1 + margin),
                  "gammas": [g for g, _, _ in used]}
    return {"per_gamma": rows, "pooled": pooled, "margin": margin, "bootstrap": bootstrap,
            "min_fraction": min_fraction, "interval": "90% percentile bootstrap (TOST, 5%)",
            "statistic": "restricted mean collapse time (mean of min(tau_c, window))"}
