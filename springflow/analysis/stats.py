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
