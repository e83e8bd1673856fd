"""Spectra of kinetic-energy curves: Fourier transform, dominant and maximum frequency,
separations of adjacent maxima."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal


@dataclass(frozen=True)
class Spectrum:
    """One-sided amplitude spectrum of a uniformly sampled series.

    omega : angular frequencies, tau0^-1; amplitude : |FFT| / N of the mean-removed series
    """

    omega: np.ndarray
    amplitude: np.ndarray


def amplitude_spectrum(t: np.ndarray, y: np.ndarray, window: tuple[float, float]) -> Spectrum:
    """Amplitude spectrum of y(t) for t in [window[0], window[1]] (mean removed, Hann window).

    Raises ValueError if the samples are not uniform in time or the window holds < 16.
    """
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    sel = (t >= window[0]) & (t <= window[1])
    ts, ys = t[sel], y[sel]
    if len(ts) < 16:
        raise ValueError(f"window {window} holds {len(ts)} samples; need at least 16")
    dt = np.diff(ts)
    if np.ptp(dt) > 1e-6 * dt.mean():
        raise ValueError("samples are not uniformly spaced in time")
    w = signal.windows.hann(len(ys))
    amp = np.abs(np.fft.rfft((ys - ys.mean()) * w)) * 2.0 / w.sum()
    omega = 2 * np.pi * np.fft.rfftfreq(len(ys), dt.mean())
    return Spectrum(omega=omega, amplitude=amp)


def dominant_frequencies(spec: Spectrum, count: int = 5, prominence: float = 0.05) -> np.ndarray:
    """The ``count`` highest spectral peaks (``signal.find_peaks``; prominence relative to the
    highest peak), sorted by frequency."""
    a = spec.amplitude
    peaks, props = signal.find_peaks(a, prominence=prominence * a.max())
    top = peaks[np.argsort(props["prominences"])[::-1][:count]]
    return np.sort(spec.omega[top])


def maximum_frequency(spec: Spectrum, fraction: float = 0.01, prominence: float = 0.01) -> float:
    """omega_M: the highest-frequency spectral peak whose amplitude is at least ``fraction``
    of the largest peak's (peaks from ``signal.find_peaks`` with relative ``prominence``).

    The rule bounds the spectrum from above while ignoring the noise floor between peaks.
    """
    a = spec.amplitude
    peaks, _ = signal.find_peaks(a, prominence=prominence * a.max())
    if len(peaks) == 0:
        raise ValueError("no spectral peak found")
    strong = peaks[a[peaks] >= fraction * a[peaks].max()]
    return float(spec.omega[strong].max())


def weight_edge(spec: Spectrum, fraction: float = 0.99) -> float:
    """The frequency below which ``fraction`` of the spectrum's weight (power, amplitude^2,
    the zero-frequency bin left out) lies: a top of the spectrum that needs no amplitude cut
    on its peaks (tau0^-1).

    Raises ValueError for a spectrum without weight or a fraction outside (0, 1].
    """
    if not 0 < fraction <= 1:
        raise ValueError(f"fraction must be in (0, 1], got {fraction!r}")
    w = np.asarray(spec.amplitude, float)[1:] ** 2
    if not w.sum() > 0:
        raise ValueError("the spectrum has no weight")
    c = np.cumsum(w) / w.sum()
    return float(np.asarray(spec.omega)[1:][int(np.searchsorted(c, fraction))])


def maxima_separations(t: np.ndarray, y: np.ndarray, interpolate: bool = True
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Times of the local maxima of y(t) (``signal.find_peaks``) and the separations T_i of
    adjacent maxima. Returns (times of the i-th maximum, T_i).

    With ``interpolate`` each maximum is placed at the vertex of the parabola through the
    sample and its two neighbours (uniform sampling), so T_i is not quantized to the
    sampling interval.
    """
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    peaks, _ = signal.find_peaks(y)
    tp = t[peaks]
    if interpolate and len(peaks):
        a, b, c = y[peaks - 1], y[peaks], y[peaks + 1]
        den = a - 2 * b + c
        shift = np.where(den != 0, 0.5 * (a - c) / np.where(den != 0, den, 1.0), 0.0)
        tp = tp + np.clip(shift, -0.5, 0.5) * (t[peaks + 1] - t[peaks - 1]) / 2
    return tp[:-1], np.diff(tp)


def omega_from_separations(T: np.ndarray) -> dict:
    """omega_M read from the separations of adjacent maxima: 2 pi over their median, and
    over their 5th percentile (the shortest typical separation), tau0^-1."""
    T = np.asarray(T, float)
    if not len(T):
        return {"median": None, "p05": None, "count": 0}
    return {"median": float(2 * np.pi / np.median(T)),
            "p05": float(2 * np.pi / np.percentile(T, 5)), "count": int(len(T))}
