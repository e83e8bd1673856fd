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
    t = np.asarray(t, float)
    df = np.asarray(df, float)
    if floor is None:
        floor = float(np.median(df[-max(1, len(df) // 4):]))
    target = floor + (df[0] - floor) / np.e
    idx = np.flatnonzero(df <= target)
    if len(idx) == 0:
        return float("nan")
    i = idx[0]
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (target - df[i - 1]) * (t[i] - t[i - 1]) / (df[i] - df[i - 1]))
