"""Crumpling: collapse times from R_g^2/R^2 series, censored survival estimates, Gamma_c."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats

from ..defaults import DEFAULTS
from .collapse import collapse_times
from .gamma_c import (  # noqa: F401 - the crumpling analyses' one namespace
    _divergence_fit,
    _logistic_fit,
    _logistic_fits,
    critical_gamma,
    family_ratio,
    fraction_collapsed_within,
    gamma_c_by_window,
    gamma_c_readings,
)
from .stats import mc_interval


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


def onset_to_end(t: np.ndarray, rg2_over_R2: np.ndarray, deepest: float,
                 plateau: float = DEFAULTS["crumpling"]["plateau"]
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


TOST_LEVELS = (5.0, 95.0)
"""The percentiles of the dt check's 90% interval (two one-sided tests at 5%)."""


def _resampled_means(t_r: np.ndarray, t_t: np.ndarray, paired: bool, bootstrap: int,
                     rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """(reference, test) means of ``bootstrap`` replica resamples: the same replicas of
    both arms when they are ``paired`` (the same seeds), each arm its own otherwise."""
    if paired:
        idx = rng.integers(0, len(t_r), (bootstrap, len(t_r)))
        return t_r[idx].mean(axis=1), t_t[idx].mean(axis=1)
    return (t_r[rng.integers(0, len(t_r), (bootstrap, len(t_r)))].mean(axis=1),
            t_t[rng.integers(0, len(t_t), (bootstrap, len(t_t)))].mean(axis=1))


def _tost(ratios: np.ndarray, margin: float) -> dict:
    """The 90% percentile interval of resampled ratios, its Monte Carlo extent and whether
    that extent lies inside 1 +- ``margin`` (two one-sided tests at 5%)."""
    lo, hi = (float(v) for v in np.percentile(ratios, TOST_LEVELS))
    mc = mc_interval(ratios, TOST_LEVELS) or [lo, hi]
    return {"low": lo, "high": hi, "mc_low": mc[0], "mc_high": mc[1],
            "equivalent": bool(1 - margin <= mc[0] and mc[1] <= 1 + margin)}


def dt_equivalence(arms: list[dict], margin: float = 0.1, bootstrap: int = 2000,
                   min_fraction: float = 0.5, seed: int = 0) -> dict:
    """Whether collapse times at a larger time step agree with a reference time step.

    Each arm pairs the replicas of one Gamma at the two time steps. The statistic is the
    mean collapse time restricted to the window (the area under the Kaplan--Meier survival
    curve up to the window; with censoring only at the window's end, the mean of
    min(tau_c, window)), which is the plain mean when every replica collapsed. The ratio
    test / reference is judged by two one-sided tests at 5% each: equivalent when its 90%
    percentile bootstrap interval, at its Monte Carlo extent
    (:func:`springflow.analysis.stats.mc_interval`), lies inside [1 - margin, 1 + margin]:
    the resampling's own noise cannot make a check pass. Replicas are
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
        b_r, b_t = _resampled_means(t_r, t_t, paired, bootstrap, rng)
        counts = min(c_r.mean(), c_t.mean()) >= min_fraction
        rows.append({"gamma": arm["gamma"], "window": w, "dt_reference": ref.get("dt"),
                     "dt_test": test.get("dt"), "replicas": [len(t_r), len(t_t)],
                     "fraction_collapsed": [float(c_r.mean()), float(c_t.mean())],
                     "restricted_mean": [float(t_r.mean()), float(t_t.mean())],
                     "mean_collapsed": [float(t_r[c_r].mean()) if c_r.any() else None,
                                        float(t_t[c_t].mean()) if c_t.any() else None],
                     "ratio": float(t_t.mean() / t_r.mean()),
                     **_tost(b_t / b_r, margin), "paired": paired, "counts": bool(counts)})
        if counts:
            pooled_ref.append(b_r)
            pooled_test.append(b_t)
            used.append((arm["gamma"], float(t_r.mean()), float(t_t.mean())))
    pooled = None
    if used:
        ratio = sum(m for _, _, m in used) / sum(m for _, m, _ in used)
        b = np.sum(pooled_test, axis=0) / np.sum(pooled_ref, axis=0)
        pooled = {"ratio": float(ratio), **_tost(b, margin),
                  "gammas": [g for g, _, _ in used]}
    return {"per_gamma": rows, "pooled": pooled, "margin": margin, "bootstrap": bootstrap,
            "min_fraction": min_fraction, "interval": "90% percentile bootstrap (TOST, 5%); "
            "equivalent when its Monte Carlo extent (mc_low, mc_high: the 95% bounds of each "
            "end over the resamples) lies inside 1 +- margin",
            "statistic": "restricted mean collapse time (mean of min(tau_c, window))"}


def first_below(t: np.ndarray, y: np.ndarray, threshold: float) -> np.ndarray:
    """Per replica (column of ``y``), the first time ``y`` drops below ``threshold``, inf
    where it never does (tau0)."""
    y = np.asarray(y)
    return np.array([t[np.argmax(y[:, r] < threshold)] if (y[:, r] < threshold).any()
                     else np.inf for r in range(y.shape[1])])


def rms_bond_strain(frames, bonds: np.ndarray, onset: np.ndarray, late: float) -> dict:
    """rms of (l_b(t) - l_b(0))/l0 over bonds, per replica, averaged over the frames with
    ``late <= t < onset[r]`` (against the lengths of the first frame, the relaxed start, so
    prestress does not count).

    Parameters
    ----------
    frames : iterable of (t, positions (R, V, 3)), the first one the start (tau0, l0)
    bonds : (E, 2) particle indices of one replica
    onset : (R,) per replica, the time its averaging stops (tau0; inf: never)
    late : first time averaged (tau0)
    """
    R = len(onset)
    l_start, acc = None, [[] for _ in range(R)]
    for t, xr in frames:
        if l_start is not None and np.all(t >= onset):
            break  # every replica's averaging has stopped: the later frames are not read
        ln = np.linalg.norm(xr[:, bonds[:, 1]] - xr[:, bonds[:, 0]], axis=2)
        if l_start is None:
            l_start = ln
            continue
        for r in range(R):
            if late <= t < onset[r]:
                acc[r].append(float(np.sqrt(np.mean((ln[r] - l_start[r]) ** 2))))
    per = [float(np.mean(a)) if a else None for a in acc]
    ok = [v for v in per if v is not None]
    return {"per_replica": per, "mean": float(np.mean(ok)) if ok else None,
            "frames_used": [len(a) for a in acc], "from": late}


def tau_c_readings(t, y, thresholds: list[float], plateau: float, window: float) -> dict:
    """Every reading of tau_c for one run's replicas (keyed "0.75", ..., "onset_to_end")."""
    out = {}
    for thr in thresholds:
        times, collapsed = collapse_times(t, y, thr)
        out[f"{thr:g}"] = {**collapse_statistics(times, collapsed, window),
                           "times": times.tolist(), "censored": (~collapsed).tolist()}
    times, collapsed = onset_to_end(t, y, min(thresholds), plateau)
    out["onset_to_end"] = {**collapse_statistics(times, collapsed, window),
                           "times": times.tolist(), "censored": (~collapsed).tolist(),
                           "plateau": plateau, "deepest": min(thresholds)}
    return out


def duration_mean(times: np.ndarray, collapsed: np.ndarray, window: float) -> dict:
    """The paper's statistic of a collapse duration over replicas, honest about censoring.

    Every replica collapsed within ``window``: the mean and standard deviation over all of
    them (the paper's error bars), ``complete``. Some did not: the mean of
    min(tau_c, window), which is the restricted mean (the area under the Kaplan--Meier
    survival curve up to the window, censoring being at the window's end only), with its
    standard deviation and the censored count; never the mean over the collapsed ones as if
    they were all. ``sem``: the standard error of the mean.
    """
    t = np.asarray(times, float)
    c = np.asarray(collapsed, bool)
    n = len(t)
    capped = np.where(c, t, float(window))
    sd = float(capped.std(ddof=1)) if n > 1 else float("nan")
    return {"statistic": "mean" if c.all() else f"restricted mean up to {window:g}",
            "mean": float(capped.mean()) if n else float("nan"), "sd": sd,
            "sem": sd / np.sqrt(n) if n > 1 else float("nan"),
            "replicas": int(n), "censored": int((~c).sum()), "complete": bool(c.all()),
            "window": float(window)}


def deepest_reading(keys) -> str | None:
    """The deepest threshold among the tau_c readings ``keys`` (the end of the collapse;
    ``onset_to_end`` is not a threshold), or None."""
    thresholds = [k for k in keys if k != "onset_to_end"]
    return min(thresholds, key=float) if thresholds else None
