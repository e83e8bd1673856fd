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


# --- the definitions issue: each new statistic on synthetic data with a known answer ---


def test_collapse_readings_on_censored_exponential_times():
    from springflow.analysis.crumpling import collapse_statistics, onset_to_end, restricted_mean

    rng = np.random.default_rng(3)
    t = rng.exponential(100.0, 4000)
    horizon = 150.0
    seen = t < horizon
    times = np.minimum(t, horizon)
    st = collapse_statistics(times, seen, horizon)
    # restricted mean of an exponential: tau (1 - exp(-h/tau))
    assert st["restricted_mean"] == pytest.approx(100 * (1 - np.exp(-1.5)), rel=0.03)
    assert restricted_mean(times, seen, horizon) == st["restricted_mean"]
    # KM median of an exponential: tau ln 2 (reached inside the window)
    assert st["km_median"] == pytest.approx(100 * np.log(2), rel=0.05)
    # the paper's statistic is biased low by censoring: the mean of the collapsed only
    assert st["mean_collapsed"] < st["km_median"] * 1.2 < 100
    assert st["collapsed"] == seen.sum() and st["replicas"] == 4000
    # onset to end: a ramp from the plateau at t = 40 down through 0.25 at t = 70
    tt = np.arange(0, 100, 1.0)
    y = np.clip(1.0 - 0.025 * np.clip(tt - 40, 0, None), 0, 1)[:, None]
    dur, done = onset_to_end(tt, y, deepest=0.25, plateau=0.9)
    assert done[0] and dur[0] == pytest.approx(71.0 - 43.0)  # first < 0.25, last > 0.9


def _collapse_rows(rng, gc=0.142, width=0.008, replicas=60):
    rows = []
    for g in [0.10, 0.12, 0.14, 0.16, 0.18]:
        c = rng.random(replicas) < 1 / (1 + np.exp(-(g - gc) / width))
        tau = np.where(c, 50.0 / (g - 0.09), 2000.0)
        rows.append({"gamma": g, "tau_c_by_reading": {"0.5": {"times": tau.tolist(),
                                                              "censored": (~c).tolist()}}})
    return rows


def test_gamma_c_half_collapsed_recovers_a_logistic_midpoint():
    """Over 16 synthetic 60-replica grids the bootstrap interval covers the true midpoint
    0.142 in at least 12 (a 95% interval: P(fewer than 12) ~ 1e-3); 1/tau_c = (Gamma -
    0.09)/50 extrapolates to 0.09; fewer than 20 replicas give a point value."""
    from springflow.analysis.crumpling import gamma_c_readings

    rng = np.random.default_rng(4)
    covered, est = 0, []
    for _ in range(16):
        res = gamma_c_readings(_collapse_rows(rng), "0.5", min_replicas=20, bootstrap=100)
        half = res["half_collapsed"]
        assert half["interval"] and half["bracketed"]
        covered += half["low"] <= 0.142 <= half["high"]
        est.append(half["gamma_c"])
        assert res["divergence"]["gamma_c"] == pytest.approx(0.09, abs=1e-6)
    assert covered >= 12
    assert np.mean(est) == pytest.approx(0.142, abs=0.003)
    few = gamma_c_readings(_collapse_rows(rng, replicas=4), "0.5")
    assert few["half_collapsed"]["interval"] is False  # a point value with 4 replicas


def test_vectorized_logistic_fits_equal_the_one_at_a_time_fit():
    """The bootstrap's vectorized Newton fits give _logistic_fit's maximum (to 1e-8 in
    Gamma), nan where the counts do not bracket 1/2, and the one-at-a-time fit where the
    data are (quasi-)separated; a steep and a shallow transition, 60 replicas per Gamma."""
    from springflow.analysis.crumpling import _logistic_fit, _logistic_fits

    rng = np.random.default_rng(7)
    g = np.array([0.10, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.18, 0.2])
    n = np.full(len(g), 60.0)
    width = rng.uniform(0.001, 0.03, 300)
    k = rng.binomial(60, 1 / (1 + np.exp(-(g[None, :] - 0.14) / width[:, None]))).astype(float)
    k[0] = 0.0  # nothing collapsed: not bracketed
    k[1] = [0, 0, 0, 21, 60, 60, 60, 60, 60]  # one intermediate count: quasi-separated
    one = np.array([_logistic_fit(g, ki, n) for ki in k])
    many = _logistic_fits(g, k, n)
    np.testing.assert_array_equal(np.isnan(one), np.isnan(many))
    assert np.isnan(many[0]) and np.isfinite(many[1])
    np.testing.assert_allclose(many[np.isfinite(one)], one[np.isfinite(one)], atol=1e-8)


def test_omega_M_by_cut_on_a_spectrum_with_known_peaks():
    from springflow.analysis.spectra import (
        amplitude_spectrum,
        maxima_separations,
        maximum_frequency,
        omega_from_separations,
    )

    t = np.arange(0, 2000, 0.01)
    y = np.cos(1.0 * t) + 0.07 * np.cos(3.0 * t) + 0.02 * np.cos(4.5 * t)
    spec = amplitude_spectrum(t, y, (0, 2000))
    tol = 2 * np.pi / 2000 * 2
    assert maximum_frequency(spec, 0.01) == pytest.approx(4.5, abs=tol)
    assert maximum_frequency(spec, 0.05) == pytest.approx(3.0, abs=tol)
    assert maximum_frequency(spec, 0.1) == pytest.approx(1.0, abs=tol)
    # maxima of a pure tone sampled coarsely: interpolation recovers the period
    tc = np.arange(0, 500, 0.3)
    _, T = maxima_separations(tc, np.cos(2.0 * tc))
    assert np.median(T) == pytest.approx(np.pi, rel=1e-3)
    assert omega_from_separations(T)["median"] == pytest.approx(2.0, rel=1e-3)
    _, T0 = maxima_separations(tc, np.cos(2.0 * tc), interpolate=False)
    assert np.abs(T0 - np.pi).max() > np.abs(T - np.pi).max()


def test_chi_square_against_maxwell_boltzmann_is_calibrated_and_rejects_a_shell():
    from springflow.analysis.speeds import chi2_maxwell_boltzmann, gof_time, noise_floor_time

    rng = np.random.default_rng(5)
    edges = np.linspace(0, 0.6, 61)
    p = []
    for _ in range(300):
        v = np.linalg.norm(rng.normal(0, 0.1, (2000, 3)), axis=1)
        p.append(chi2_maxwell_boltzmann(np.histogram(v, edges)[0], edges, np.mean(v * v))[1])
    assert 0.02 < np.mean(np.array(p) < 0.05) < 0.09  # rejects about alpha of true MB frames
    shell = np.full(2000, 0.15)  # every speed equal: the uniform start
    assert chi2_maxwell_boltzmann(np.histogram(shell, edges)[0], edges, 0.15 ** 2)[1] < 1e-12
    t = np.arange(20.0)
    pv = np.where(t < 5, 0.0, 0.5)
    pv[12] = 0.01  # one rejection late: 1 of 15 > alpha, 1 of 8 > alpha, none after 12
    assert gof_time(t, pv, 0.05) == 13.0
    df = np.where(t < 5, 1.0 / (1 + t), 0.01)
    assert noise_floor_time(t, df) == 5.0


def test_duration_mean_is_the_mean_or_an_honest_restricted_mean():
    """Exponential durations of mean 100: without censoring the mean and sd of all; cut at
    a window of 80 the restricted mean E[min(T, 80)] = 100 (1 - exp(-0.8)), censored
    count said, never the mean of the collapsed ones alone (which would be biased low)."""
    from springflow.analysis.crumpling import duration_mean

    rng = np.random.default_rng(5)
    t = rng.exponential(100.0, 20000)
    d = duration_mean(t, np.ones_like(t, bool), 1e9)
    assert d["complete"] and d["statistic"] == "mean"
    assert d["mean"] == pytest.approx(100.0, rel=0.03) and d["sd"] == pytest.approx(100.0,
                                                                                    rel=0.05)
    collapsed = t < 80.0
    d = duration_mean(np.minimum(t, 80.0), collapsed, 80.0)
    assert not d["complete"] and d["censored"] == int((~collapsed).sum())
    assert d["statistic"] == "restricted mean up to 80"
    assert d["mean"] == pytest.approx(100.0 * (1 - np.exp(-0.8)), rel=0.02)
    assert t[collapsed].mean() < 0.8 * d["mean"]  # the biased statistic it avoids


def _diverging_rows(name, family, V, gamma_c, gammas, replicas=20, A=20.0, noise=0.05,
                   seed=0):
    """Collapse records whose collapse times follow tau_c = A / (Gamma - Gamma_c) with a
    relative scatter ``noise`` (1/tau_c is then linear in Gamma and reaches 0 at Gamma_c)."""
    rng = np.random.default_rng(seed)
    rows = []
    for g in gammas:
        t = A / (g - gamma_c) * (1 + noise * rng.standard_normal(replicas))
        rows.append({"name": name, "family": family, "V": V, "gamma": g,
                     "tau_c_by_reading": {"0.5": {"times": t.tolist(),
                                                  "censored": [False] * replicas}}})
    return rows


def test_family_ratio_of_size_matched_networks_recovers_a_known_ratio():
    """Two regular networks (Gamma_c 0.12) and two amorphous ones of the same sizes
    (Gamma_c 0.10): the divergence reading gives the ratio 1.2 inside its bootstrap interval;
    an amorphous network of another size (Gamma_c 0.05) is left out, not pooled."""
    from springflow.analysis.gamma_c import family_ratio

    gam = [0.14, 0.16, 0.18, 0.20]
    rows = (_diverging_rows("reg_a", "regular", 492, 0.12, gam, seed=1)
            + _diverging_rows("reg_b", "regular", 792, 0.12, gam, seed=2)
            + _diverging_rows("am_a", "amorphous", 492, 0.10, gam, seed=3)
            + _diverging_rows("am_b", "amorphous", 792, 0.10, gam, seed=4)
            + _diverging_rows("am_small", "amorphous", 200, 0.05, gam, seed=5))
    out = family_ratio(rows, "0.5", bootstrap=300)
    assert out["size_matched"] and out["left_out"] == ["am_small"]
    assert out["ratio"] == pytest.approx(1.2, rel=0.03)
    assert out["low"] < 1.2 < out["high"] and out["high"] - out["low"] < 0.2
    assert not out["single_network"]
    assert [p["V"] for p in out["pairs"]] == [492, 792]
    for p in out["pairs"]:
        assert p["low"] < 1.2 < p["high"]
    assert out["per_network"]["am_a"]["gamma_c"] == pytest.approx(0.10, abs=0.005)
    # each family's Gamma_c interval from the same resamples holds its true value
    assert out["family_interval"]["regular"][0] < 0.12 < out["family_interval"]["regular"][1]
    assert out["family_interval"]["amorphous"][0] < 0.10 < \
        out["family_interval"]["amorphous"][1]
    assert out["bootstrap_failed_fraction"] < 0.1
    # pooling the small network in would have moved the ratio far from 1.2
    one = family_ratio(rows[:4] + rows[8:12], "0.5", bootstrap=100)
    assert one["single_network"] and one["ratio"] == pytest.approx(1.2, rel=0.03)


def test_completion_time_is_measured_from_the_floor_and_stable_under_thinning():
    """Histograms of a mixture relaxing as a(t) = exp(-t / 0.4) from uniform to
    Maxwell-Boltzmann: delta_f's excess decays as a^2, so 95% of it has gone at
    t = 0.2 ln 20 = 0.599; thinning the counts to 1/4 (a quarter of the replicas) moves the
    completion time by little, although it raises the noise floor."""
    from springflow.analysis.speed_relaxation import relaxation_from_histograms

    rng = np.random.default_rng(1)
    edges = np.linspace(0, 4, 65)
    c = 0.5 * (edges[1:] + edges[:-1])
    mb = c ** 2 * np.exp(-c ** 2)
    mb /= mb.sum()
    uni = np.where(c < 2.5, 1.0, 0.0)
    uni /= uni.sum()
    times = np.arange(0, 6.01, 0.02)
    N = 400_000
    counts = np.array([np.append(rng.multinomial(N, (1 - np.exp(-t / 0.4)) * mb
                                                 + np.exp(-t / 0.4) * uni), 0)
                       for t in times], float)
    r = relaxation_from_histograms(times, counts, edges, np.ones(len(times)))
    assert r["completion_time"] == pytest.approx(0.2 * np.log(20), abs=0.04)
    for f, t in r["completion_time_thinned"].items():
        assert t == pytest.approx(r["completion_time"], rel=0.1), f


def test_spectra_claims_flag_crumpled_gammas_from_the_crumpling_runs():
    from springflow.products.tables.spectra_support import boot_ratio, crumpled

    p = {"crumpling": {"collapse": [
        {"name": "regular_p7_q0", "gamma": 0.14, "fraction_collapsed": 1.0},
        {"name": "regular_p7_q0", "gamma": 0.1, "fraction_collapsed": 0.0}]}}
    assert crumpled(p, "regular_p7_q0", 0.2) is True      # nearest Gamma below: 0.14
    assert crumpled(p, "regular_p7_q0", 0.12) is False
    assert crumpled(p, "regular_p7_q0", 0.01) is None     # never run that low
    assert crumpled(p, "amorphous_n492_s1", 0.2) is None
    hi = {f"n{k}": 1.0 + 0.01 * k for k in range(8)}
    lo = {f"n{k}": 1.0 for k in range(8)}
    u = boot_ratio(hi, lo)
    assert 0 < u < 0.05
    assert boot_ratio({"a": 1.0}, {"a": 1.0}) is None


def test_ultrasoft_modes_are_counted_against_each_window():
    """Known spectrum: six rigid zeros, then omega^2 = 1e-8, 1e-4, 1: below 2 pi / 100 (omega^2
    < 3.9e-3) two modes, below 2 pi / 1e4 (3.9e-7) one; the rigid ones never count."""
    from springflow.analysis.modes import ultrasoft_modes

    omega2 = [1e-16, -1e-16, 0.0, 2e-16, -3e-16, 1e-17, 1e-8, 1e-4, 1.0]
    rows = ultrasoft_modes(omega2, [100.0, 1e4])
    assert [r["count"] for r in rows] == [2, 1]
    assert rows[0]["omega_below"] == pytest.approx(2 * np.pi / 100)


def test_the_icosahedron_has_no_ultrasoft_mode():
    """The relaxed icosahedron (every spring at rest length, isostatic): its slowest
    vibrational mode has a period near 7 tau0, so no mode is too slow for a 100 tau0 window."""
    from springflow.analysis.modes import normal_modes, ultrasoft_modes
    from springflow.mesh import regular

    m = regular(1, 0)
    w2 = normal_modes(m.positions, m.bonds).omega2
    assert ultrasoft_modes(w2, [100.0, 1e6])[0]["count"] == 0


def test_the_weight_edge_of_a_two_line_spectrum():
    """A known spectrum: lines at omega 1 (amplitude 3, power 9) and 4 (amplitude 1, power
    1): 90% of the weight lies up to omega 1, all of it up to omega 4; no amplitude cut."""
    from springflow.analysis.spectra import Spectrum, weight_edge

    omega = np.linspace(0.0, 6.0, 61)
    amp = np.zeros_like(omega)
    amp[10], amp[40] = 3.0, 1.0
    spec = Spectrum(omega=omega, amplitude=amp)
    assert weight_edge(spec, 0.5) == pytest.approx(1.0)
    assert weight_edge(spec, 0.9) == pytest.approx(1.0)
    assert weight_edge(spec, 0.95) == pytest.approx(4.0)
    assert weight_edge(spec, 1.0) == pytest.approx(4.0)
    with pytest.raises(ValueError, match="fraction"):
        weight_edge(spec, 0.0)


def test_a_familys_interval_depends_on_its_own_families_runs_alone():
    """Each family resamples from its own streams: changing an amorphous network's collapse
    times leaves the regular family's interval (and its Monte Carlo extent) bitwise as it
    was, and moves the amorphous family's and the ratio's; the vectorised resampled fits
    are the scalar fit of each resample."""
    from springflow.analysis.gamma_c import _divergence_fit, _divergence_fits, family_ratio

    gam = [0.14, 0.16, 0.18, 0.20]
    reg = (_diverging_rows("reg_a", "regular", 492, 0.12, gam, seed=1)
           + _diverging_rows("reg_b", "regular", 792, 0.12, gam, seed=2))
    am = (_diverging_rows("am_a", "amorphous", 492, 0.10, gam, seed=3)
          + _diverging_rows("am_b", "amorphous", 792, 0.10, gam, seed=4))
    other = _diverging_rows("am_b", "amorphous", 792, 0.10, gam, seed=9)
    a = family_ratio(reg + am, "0.5", bootstrap=400)
    b = family_ratio(reg + am[:4] + other, "0.5", bootstrap=400)
    for key in ("family_interval", "family_mc_interval"):
        assert a[key]["regular"] == b[key]["regular"]
        assert a[key]["amorphous"] != b[key]["amorphous"]
    assert a["low"] != b["low"]
    assert a["pairs"][0]["low"] == b["pairs"][0]["low"]  # V = 492: neither pair member moved
    rng = np.random.default_rng(3)
    tau = rng.uniform(50.0, 3000.0, (500, 4))
    tau[rng.random(tau.shape) < 0.3] = np.nan
    np.testing.assert_allclose(_divergence_fits(np.array(gam), tau),
                               [_divergence_fit(np.array(gam), t) for t in tau],
                               rtol=1e-10, equal_nan=True)


def test_percentile_bounds_cover_the_percentile_they_bound():
    """The distribution-free 95% bounds on the 2.5th percentile of 500 normal draws hold the
    true one (-1.96) in about 95% of 400 samples, and the interval at its Monte Carlo
    extent contains the plain percentile interval."""
    from scipy.stats import norm

    from springflow.analysis.stats import bootstrap_interval, mc_interval, percentile_bounds

    rng = np.random.default_rng(11)
    q = norm.ppf(0.025)
    hits = 0
    for _ in range(400):
        x = rng.standard_normal(500)
        lo, hi = percentile_bounds(x, 2.5)
        hits += lo <= q <= hi
        plain, ext = bootstrap_interval(x), mc_interval(x)
        assert ext[0] <= plain[0] and plain[1] <= ext[1]
    assert 0.91 <= hits / 400 <= 0.99


def test_the_resamplings_own_noise_cannot_make_a_verdict_agree():
    """A statistic whose resamples are N(0, 1) draws: its 95% interval is [-1.96, 1.96],
    which straddles the band [-1.93, inf), so the answer is inconclusive. Judged on the
    plain percentile interval of 500 resamples it agrees in many draws (the resampling's
    noise decides it); judged on the interval at its Monte Carlo extent, as the report
    judges a bootstrap reading, it almost never agrees."""
    from springflow.analysis.stats import bootstrap_interval, mc_interval
    from springflow.products.tables import bootstrap_reading
    from springflow.report.base import Tolerance, verdict

    rng = np.random.default_rng(12)
    tol = Tolerance("min", 0.0)
    plain = extent = 0
    for _ in range(200):
        x = rng.standard_normal(500)
        lo, hi = bootstrap_interval(x)
        plain += verdict(0.0, -1.93, tol, own_interval=(lo, hi))[0] == "agrees"
        u, iv = bootstrap_reading(0.0, lo, hi, mc_interval(x))
        assert u == (hi - lo) / 4 and iv[0] < lo and hi < iv[1]
        extent += verdict(0.0, -1.93, tol, u, own_interval=iv)[0] == "agrees"
    assert plain >= 40
    assert extent <= 5
