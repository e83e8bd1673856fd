"""The collective crossover model of the late E_K/E_P (springflow.analysis.crossover) on
cases with a known answer."""

import numpy as np
import pytest

from springflow.analysis.crossover import fit_crossover, predict, quartic_count
from springflow.analysis.modes import equipartition_ratio


def test_a_single_quartic_oscillator_has_kinetic_twice_potential():
    """The model's premise (the virial theorem for U = x^4/4): <K>/<U> = 2, measured by
    velocity-Verlet over many periods."""
    x, v, dt = 1.0, 0.0, 1e-3
    k_sum = u_sum = 0.0
    a = -x ** 3
    turns = 0
    while turns < 100:  # fifty whole periods: the average has no end effect
        v_old = v
        v += 0.5 * dt * a
        x += dt * v
        a = -x ** 3
        v += 0.5 * dt * a
        turns += (v_old != 0.0) and (v_old > 0) != (v > 0)
        k_sum += 0.5 * v * v
        u_sum += 0.25 * x ** 4
    assert k_sum / u_sum == pytest.approx(2.0, rel=1e-4)


def test_n_quartic_modes_with_momentum_removed():
    """2(3V - 6) / (2(3V - 6) - N) with no rigid-body energy; 1 with none quartic."""
    V = 100
    for n in (0, 10, 150):
        assert equipartition_ratio(V, n, 0.0) == pytest.approx(
            2 * (3 * V - 6) / (2 * (3 * V - 6) - n))


def _spectrum(V, seed):
    rng = np.random.default_rng(seed)
    return np.concatenate([np.zeros(6), np.sort(10 ** rng.uniform(-6, 0.5, 3 * V - 6))])


def _cases(name, V, w2, c_true, gammas=(1e-4, 1e-3, 1e-2, 5e-2), err=1e-3, seed=0):
    rng = np.random.default_rng(seed)
    out = []
    for g in gammas:
        row = {"name": name, "V": V, "gamma": g, "rigid_fraction": 0.0,
               "remove_momentum": "linear+angular", "late_ratio_err": err}
        row["late_ratio"] = predict(row, w2, c_true) + err * 0.3 * rng.standard_normal()
        out.append(row)
    return out


def test_c_fitted_on_one_network_predicts_another():
    """Ratios generated with c = 0.5 on two networks: c fitted on the first lies where the
    first's prediction equals the truth, and every case of the second is predicted within
    two standard errors."""
    wa, wb = _spectrum(200, 1), _spectrum(300, 2)
    cases = _cases("a", 200, wa, 0.5, seed=3) + _cases("b", 300, wb, 0.5, seed=4)
    f = fit_crossover(cases, {"a": wa, "b": wb}, ["a"])
    assert f.fit_set == ["a"] and f.test_set == ["b"]
    for g in (1e-4, 1e-3, 1e-2, 5e-2):
        assert quartic_count(wa, g, f.c) == quartic_count(wa, g, 0.5)
    assert f.supported, f.test
    assert abs(f.alpha_check - 1.0) < 0.3


def test_a_network_that_follows_another_c_is_not_supported():
    wa, wb = _spectrum(200, 1), _spectrum(300, 2)
    cases = _cases("a", 200, wa, 0.5, seed=3) + _cases("b", 300, wb, 20.0, seed=4)
    f = fit_crossover(cases, {"a": wa, "b": wb}, ["a"])
    assert not f.supported and "of 4 held-out cases" in f.held_out_fit
