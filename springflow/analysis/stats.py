"""Small statistics helpers."""

from __future__ import annotations

import numpy as np
from scipy import stats


def wilson_interval(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion k/n (scipy's binomtest)."""
    if n <= 0:
        raise ValueError(f"n must be positive, got {n}")
    if not 0 <= k <= n:
        raise ValueError(f"k must be in 0..n, got k={k}, n={n}")
    ci = stats.binomtest(int(k), int(n)).proportion_ci(confidence, method="wilson")
    return float(ci.low), float(ci.high)


def binned_fractions(rows: list[dict], key: str, bins, flag: str) -> list[dict]:
    """Fraction of ``rows`` with ``row[flag]`` true in each bin of ``row[key]`` (inclusive
    edges), with its 95% Wilson interval; empty bins are left out."""
    out = []
    for lo_edge, hi_edge in bins:
        sel = [r for r in rows if lo_edge <= r[key] <= hi_edge]
        if not sel:
            continue
        k = sum(r[flag] for r in sel)
        lo, hi = wilson_interval(k, len(sel))
        out.append({key: float(np.mean([r[key] for r in sel])), f"{key}_range":
                    [lo_edge, hi_edge if np.isfinite(hi_edge) else None],
                    "networks": len(sel), flag: k, "fraction": k / len(sel),
                    "ci95_low": lo, "ci95_high": hi})
    return out


def bootstrap_interval(samples: np.ndarray, failed_max: float = 0.1) -> list[float] | None:
    """The 95% percentile interval of bootstrap resamples; None when more than
    ``failed_max`` of them failed (non-finite)."""
    samples = np.asarray(samples, float)
    ok = samples[np.isfinite(samples)]
    return [float(x) for x in np.percentile(ok, [2.5, 97.5])] \
        if len(ok) >= (1 - failed_max) * len(samples) else None


def percentile_bounds(samples: np.ndarray, q: float,
                      confidence: float = 0.95) -> tuple[float, float]:
    """Distribution-free ``confidence`` bounds on the ``q``-th percentile (0 to 100) of the
    distribution ``samples`` were drawn from (order statistics: ``scipy.stats.quantile_test``).

    For bootstrap resamples this is the Monte Carlo error of a percentile interval's end:
    with B resamples the 2.5th percentile rests on about 0.025 B of them. Where B is too
    small for a finite bound, the resamples' extreme on that side stands in for it.
    """
    x = np.asarray(samples, float)
    ci = stats.quantile_test(x, p=q / 100.0).confidence_interval(confidence)
    lo, hi = float(ci.low), float(ci.high)
    return (lo if np.isfinite(lo) else float(x.min()),
            hi if np.isfinite(hi) else float(x.max()))


def mc_interval(samples: np.ndarray, levels: tuple[float, float] = (2.5, 97.5),
                failed_max: float = 0.1) -> list[float] | None:
    """The percentile interval of bootstrap resamples (``levels``) at its Monte Carlo
    extent: the lower bound of its low end and the upper bound of its high end
    (:func:`percentile_bounds`, 95% each). It contains the plain percentile interval, and
    a verdict judged on it cannot be decided by the resampling's own noise. None when
    more than ``failed_max`` of the resamples failed (non-finite)."""
    samples = np.asarray(samples, float)
    ok = samples[np.isfinite(samples)]
    if len(ok) < (1 - failed_max) * len(samples) or len(ok) < 2:
        return None
    return [percentile_bounds(ok, levels[0])[0], percentile_bounds(ok, levels[1])[1]]
