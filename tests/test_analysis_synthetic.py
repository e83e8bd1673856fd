"""Analysis functions on synthetic signals with known answers."""

import numpy as np
import pytest
from scipy import stats

from springflow.analysis.crumpling import collapse_times, critical_gamma, km_median
from springflow.analysis.spectra import (
    amplitude_spectrum,
    dominant_frequencies,
    maxima_separations,
    maximum_frequency,
)
from springflow.analysis.speeds import (
    delta_f,
    fit_maxwell_boltzmann,
    mb_normalized,
    relaxation_time,
    speed_density,
)


def test_spectrum_of_a_sum_of_sines():
    t = np.arange(0, 1000, 0.05)
    omegas, amps = [0.7, 1.9, 4.5], [1.0, 0.5, 0.2]
    y = sum(a * np.sin(w * t + k) for k, (w, a) in enumerate(zip(omegas, amps, strict=True)))
    spec = amplitude_spectrum(t, y, (0, 1000))
    dom = dominant_frequencies(spec, count=3)
    np.testing.assert_allclose(dom, omegas, atol=2 * np.pi / 1000)
    assert maximum_frequency(spec, fraction=0.05) == pytest.approx(4.5, abs=2 * np.pi / 1000)
    # a component below the fraction does not count
    assert maximum_frequency(spec, fraction=0.5) == pytest.approx(1.9, abs=2 * np.pi / 1000)
    big = np.argmax(spec.amplitude)
    # amplitude of the strongest tone, up to the Hann window's scalloping loss (< 1.42 dB)
    assert 0.84 <= spec.amplitude[big] <= 1.0


def test_maxima_separations_of_a_pure_tone():
    t = np.arange(0, 200, 0.01)
    _, T = maxima_separations(t, np.cos(2 * np.pi * t / 1.4))
    np.testing.assert_allclose(T, 1.4, atol=0.011)


def test_nonuniform_sampling_rejected():
    with pytest.raises(ValueError, match="uniform"):
        amplitude_spectrum(np.r_[np.arange(0, 10, 0.1), 10.5], np.zeros(101), (0, 11))


def test_collapse_times_and_censoring():
    t = np.linspace(0, 100, 101)
    y = np.ones((101, 3))
    y[40:, 0] = 0.1
    y[70:, 1] = 0.2
    times, collapsed = collapse_times(t, y, 0.5)
    assert list(times) == [40.0, 70.0, 100.0] and list(collapsed) == [True, True, False]


def test_kaplan_meier_median_on_censored_exponentials():
    rng = np.random.default_rng(5)
    scale, window = 100.0, 150.0
    x = rng.exponential(scale, 4000)
    collapsed = x <= window
    times = np.minimum(x, window)
    s = km_median(times, collapsed)
    # censoring at 150 > median leaves the median identifiable: KM recovers the median of
    # the uncensored sample, which estimates scale ln 2 to its sampling error
    assert s.median == pytest.approx(np.median(x), rel=0.01)
    assert s.median == pytest.approx(scale * np.log(2), abs=4 * scale / np.sqrt(len(x)))
    assert s.ci_low <= s.median <= s.ci_high
    assert s.ci_high - s.ci_low < 0.2 * s.median
    # dropping the censored replicas would bias the median low: KM must not
    naive = np.median(times[collapsed])
    assert naive < s.median
    none = km_median(np.full(5, window), np.zeros(5, bool))
    assert np.isnan(none.median) and none.events == 0


def test_critical_gamma_interpolates():
    assert critical_gamma([0.1, 0.12, 0.14], [0.0, 0.25, 0.75]) == pytest.approx(0.13)
    assert np.isnan(critical_gamma([0.1, 0.12], [0.0, 0.2]))


def test_delta_f_of_exact_maxwell_boltzmann_samples():
    rng = np.random.default_rng(6)
    sigma = 0.05
    v = np.linalg.norm(rng.normal(0, sigma, (200_000, 3)), axis=1)
    vp = np.sqrt(2) * sigma
    edges = np.linspace(0, 5 * sigma, 81)
    c = 0.5 * (edges[1:] + edges[:-1])
    dens = speed_density(v, edges)
    A, vp_fit = fit_maxwell_boltzmann(c, dens)
    assert vp_fit == pytest.approx(vp, rel=0.01)
    assert delta_f(dens, mb_normalized(c, vp), np.diff(edges)) < 2e-3
    # a uniform-cube start is far from Maxwell--Boltzmann
    u = np.linalg.norm(rng.uniform(-0.1, 0.1, (200_000, 3)), axis=1)
    assert delta_f(speed_density(u, edges), mb_normalized(c, vp), np.diff(edges)) > 0.1
    # stats agrees that the MB samples are MB
    assert stats.kstest(v, stats.maxwell(scale=sigma).cdf).pvalue > 1e-3


def test_relaxation_time_of_an_exponential_decay():
    t = np.linspace(0, 20, 2001)
    df = 0.01 + 0.5 * np.exp(-t / 1.3)
    assert relaxation_time(t, df, floor=0.01) == pytest.approx(1.3, rel=0.01)
