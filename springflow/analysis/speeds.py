"""Speed distributions: Maxwell--Boltzmann fit, deviation delta_f(t), relaxation time."""

from __future__ import annotations

import numpy as np
from scipy import optimize


def maxwell_boltzmann(v: np.ndarray, A: float, vp: float) -> np.ndarray:
    """f0(v) = A v^2 exp(-v^2 / v_p^2)."""
    return A * v * v * np.exp(-(v * v) / (vp * vp))


def mb_normalized(v: np.ndarray, vp: float) -> np.ndarray:
    """Normalized Maxwell--Boltzmann speed density with most probable speed v_p."""
    return 4.0 / (np.sqrt(np.pi) * vp**3) * v * v * np.exp(-(v * v) / (vp * vp))


def speed_density(speeds: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Histogram density of speeds on the bins ``edges`` (integrates to the fraction inside)."""
    h, _ = np.histogram(speeds, bins=edges)
    return h / (len(speeds) * np.diff(edges))


def fit_maxwell_boltzmann(centres: np.ndarray, density: np.ndarray) -> tuple[float, float]:
    """Least-squares fit of A v^2 exp(-v^2/v_p^2) to a density (``scipy.optimize.curve_fit``).
    Returns (A, v_p)."""
    vp0 = centres[np.argmax(density)] or centres.mean()
    A0 = 4.0 / (np.sqrt(np.pi) * vp0**3)
    (A, vp), _ = optimize.curve_fit(maxwell_boltzmann, centres, density, p0=(A0, vp0))
    return float(A), float(abs(vp))


def delta_f(density: np.ndarray, reference: np.ndarray, widths: np.ndarray) -> float:
    """delta_f = int (f_t - f0)^2 dv / int f0^2 dv on common bins."""
    return float(np.sum((density - reference) ** 2 * widths) / np.sum(reference**2 * widths))


def relaxation_time(t: np.ndarray, df: np.ndarray, floor: float | None = None) -> float:
    """tau_r: the first time delta_f(t) falls to floor + (delta_f(0) - floor)/e.

    ``floor`` defaults to the median of the last quarter of the series (the sampling-noise
    level of an equilibrated histogram). Linear interpolation between samples.
    """
    return time_to_remaining(t, df, 1 / np.e, floor)


COMPLETION_REMAINING = 0.05
"""The completion time: 95% of the excess delta_f(0) - floor relaxed."""


def completion_time(t: np.ndarray, df: np.ndarray, remaining: float = COMPLETION_REMAINING,
                    floor: float | None = None) -> float:
    """The time the relaxation is complete: the first time the excess delta_f - floor is
    at most ``remaining`` of its start (tau0).

    Measured from the floor, not against it: a noisier histogram (fewer replicas, smaller
    V) raises the floor, which moves a "reaches the noise floor" time, but not the time by
    which 95% of the excess has gone, as long as the noise is below 5% of that excess.
    """
    return time_to_remaining(t, df, remaining, floor)


def time_to_remaining(t: np.ndarray, df: np.ndarray, remaining: float,
                      floor: float | None = None) -> float:
    """The first time delta_f(t) falls to floor + remaining x (delta_f(0) - floor), linearly
    interpolated (nan if it never does)."""
    t = np.asarray(t, float)
    df = np.asarray(df, float)
    if floor is None:
        floor = float(np.median(df[-max(1, len(df) // 4):]))
    target = floor + (df[0] - floor) * remaining
    idx = np.flatnonzero(df <= target)
    if len(idx) == 0:
        return float("nan")
    i = idx[0]
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (target - df[i - 1]) * (t[i] - t[i - 1]) / (df[i] - df[i - 1]))


def mb_cdf(v: np.ndarray, vp: float) -> np.ndarray:
    """Cumulative Maxwell--Boltzmann distribution of speeds with most probable speed v_p:
    erf(x) - (2/sqrt(pi)) x exp(-x^2), x = v/v_p."""
    from scipy.special import erf

    x = np.asarray(v, float) / vp
    return erf(x) - 2.0 / np.sqrt(np.pi) * x * np.exp(-x * x)


def chi2_maxwell_boltzmann(counts: np.ndarray, edges: np.ndarray, mean_v2: float,
                           min_expected: float = 5.0, over: float = 0.0
                           ) -> tuple[float, float, int]:
    """Chi-square test of binned speeds against Maxwell--Boltzmann with v_p from the measured
    kinetic energy (v_p^2 = 2 <v^2>/3, no fit): works on a histogram alone.

    Bins are merged from the top down until each expects ``min_expected`` counts; the last
    bin takes everything above the histogram range (``over``: the counts there). Degrees
    of freedom: bins - 2 (the total and v_p come from the data).

    Returns
    -------
    (statistic, p-value, degrees of freedom)
    """
    from scipy import stats

    counts = np.array(counts, float)
    counts[-1] += over
    n = counts.sum()
    vp = np.sqrt(2.0 * mean_v2 / 3.0)
    cdf = mb_cdf(np.asarray(edges, float), vp)
    p = np.diff(cdf)
    p[-1] += 1.0 - cdf[-1]  # the tail above the range
    p[0] += cdf[0]
    obs, exp = [], []
    o_acc = e_acc = 0.0
    for o, e in zip(counts[::-1], n * p[::-1], strict=True):
        o_acc, e_acc = o_acc + o, e_acc + e
        if e_acc >= min_expected:
            obs.append(o_acc)
            exp.append(e_acc)
            o_acc = e_acc = 0.0
    if e_acc > 0 and exp:
        obs[-1] += o_acc
        exp[-1] += e_acc
    obs, exp = np.array(obs), np.array(exp)
    dof = len(obs) - 2
    if dof < 1:
        return float("nan"), float("nan"), dof
    stat = float(np.sum((obs - exp) ** 2 / exp))
    return stat, float(stats.chi2.sf(stat, dof)), dof


def gof_time(t: np.ndarray, p_values: np.ndarray, alpha: float = 0.05) -> float:
    """The earliest frame time after which the chi-square test rejects Maxwell--Boltzmann
    (p < alpha) in at most a fraction alpha of the frames (nan if none)."""
    t = np.asarray(t, float)
    rej = np.asarray(p_values, float) < alpha
    for i in range(len(t)):
        if rej[i:].mean() <= alpha:
            return float(t[i])
    return float("nan")


def noise_floor_level(df: np.ndarray, sigmas: float = 2.0) -> float:
    """The noise floor of a delta_f series: the median of its last quarter plus ``sigmas``
    of that quarter's standard deviations."""
    df = np.asarray(df, float)
    late = df[-max(2, len(df) // 4):]
    return float(np.median(late) + sigmas * late.std(ddof=1))


def noise_floor_time(t: np.ndarray, df: np.ndarray, sigmas: float = 2.0) -> float:
    """The first time delta_f comes within ``sigmas`` standard deviations of its noise
    floor (:func:`noise_floor_level`)."""
    t = np.asarray(t, float)
    df = np.asarray(df, float)
    level = noise_floor_level(df, sigmas)
    idx = np.flatnonzero(df <= level)
    return float(t[idx[0]]) if len(idx) else float("nan")
