import re

import numpy as np
import pytest
from scipy import stats

from springflow.dynamics import build_ensemble, gaussian_speed, remove_rigid_motion, uniform
from springflow.dynamics.disturbance import replica_rng
from springflow.mesh import regular

N = 200_000


def test_uniform_moments_and_isotropy():
    g = 0.2
    v = uniform(N, g, np.random.default_rng(1))
    assert v.shape == (N, 3) and np.abs(v).max() <= g
    # each component uniform on [-g, g]: mean 0, variance g^2/3 (sampling error ~ 1/sqrt(N))
    se_mean = g / np.sqrt(3 * N)
    assert np.all(np.abs(v.mean(axis=0)) < 5 * se_mean)
    var = v.var(axis=0)
    se_var = np.sqrt((g**4 / 5 - g**4 / 9) / N)
    assert np.all(np.abs(var - g * g / 3) < 5 * se_var)
    # components independent: off-diagonal covariances vanish
    c = np.cov(v.T)
    assert np.all(np.abs(c[~np.eye(3, dtype=bool)]) < 5 * g * g / 3 / np.sqrt(N))
    # mean kinetic energy per particle 3 g^2 / 6 = g^2 / 2, as the paper's E_K(0) = V g^2 / 2
    assert 0.5 * np.mean(np.sum(v * v, axis=1)) == pytest.approx(g * g / 2, rel=0.01)
    for k in range(3):
        assert stats.kstest(v[:, k], stats.uniform(-g, 2 * g).cdf).pvalue > 1e-3


def test_gaussian_speed_moments_and_isotropic_directions():
    mu, sigma = 0.1, 0.01
    v = gaussian_speed(N, mu, sigma, np.random.default_rng(2))
    s = np.linalg.norm(v, axis=1)
    assert abs(s.mean() - mu) < 5 * sigma / np.sqrt(N)
    assert abs(s.std() - sigma) < 5 * sigma / np.sqrt(2 * N)
    n = v / s[:, None]
    assert np.all(np.abs(n.mean(axis=0)) < 5 / np.sqrt(3 * N))
    # cos(theta) uniform on [-1, 1] and phi uniform on [0, 2 pi): directions uniform on sphere
    assert stats.kstest(n[:, 2], stats.uniform(-1, 2).cdf).pvalue > 1e-3
    phi = np.mod(np.arctan2(n[:, 1], n[:, 0]), 2 * np.pi)
    assert stats.kstest(phi, stats.uniform(0, 2 * np.pi).cdf).pvalue > 1e-3


def test_gaussian_no_cutoff_folds_negative_speeds():
    v = gaussian_speed(N, 0.1, 0.1, np.random.default_rng(3))
    s = np.linalg.norm(v, axis=1)
    # |N(mu, sigma)| is a folded normal: its mean is known in closed form
    mu, sig = 0.1, 0.1
    folded = sig * np.sqrt(2 / np.pi) * np.exp(-mu**2 / (2 * sig**2)) + mu * (
        1 - 2 * stats.norm.cdf(-mu / sig))
    assert s.mean() == pytest.approx(folded, rel=0.01)


def test_remove_rigid_motion():
    m = regular(3, 0)
    v = uniform(m.V, 0.1, np.random.default_rng(4))
    w = remove_rigid_motion(m.positions, v)
    r = m.positions - m.positions.mean(axis=0)
    assert np.abs(w.sum(axis=0)).max() < 1e-13
    assert np.abs(np.cross(r, w).sum(axis=0)).max() < 1e-12
    assert 0.5 * np.sum(w * w) < 0.5 * np.sum(v * v)


def test_replica_seeds_are_independent_of_ensemble_size():
    m = regular(2, 0)
    d = {"kind": "uniform", "gamma": 0.1}
    big = build_ensemble(m.positions, m.bonds, d, replicas=3, seed=7)
    one = build_ensemble(m.positions, m.bonds, d, replicas=1, seed=7, first_replica=2)
    np.testing.assert_array_equal(big.velocities[2 * m.V:], one.velocities)
    assert not np.allclose(big.velocities[:m.V], big.velocities[m.V:2 * m.V])
    assert np.array_equal(big.molecules, np.repeat([1, 2, 3], m.V))
    assert big.bonds.max() == 3 * m.V - 1


@pytest.mark.parametrize("call,match", [
    (lambda: uniform(10, 0.0, replica_rng(1, 0)), "gamma"),
    (lambda: uniform(10, -1.0, replica_rng(1, 0)), "gamma"),
    (lambda: gaussian_speed(10, 0.0, 0.1, replica_rng(1, 0)), "mu"),
    (lambda: gaussian_speed(10, 0.1, -0.1, replica_rng(1, 0)), "sigma"),
    (lambda: replica_rng(-1, 0), "seed"),
])
def test_bad_disturbance_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize("spec,match", [
    ({"kind": "uniform", "gamm": 0.1}, r"not \['gamm'\]; 'gamm': did you mean 'gamma'\?"),
    ({"kind": "uniform"}, r"missing \['gamma'\]"),
    ({"kind": "gaussian", "mu": 0.1, "sigmaa": 0.02}, "did you mean 'sigma'"),
    ({"kind": "uniform", "gamma": "0.1"}, "gamma must be a finite number"),
    ({"kind": "unifrm", "gamma": 0.1}, "disturbance kind must be"),
])
def test_an_api_typo_is_a_value_error_naming_the_key(spec, match):
    """The public API (build_ensemble) refuses a misspelt or missing case key with a
    ValueError naming it and the key it should be, not a KeyError."""
    from springflow import build_ensemble, regular

    m = regular(2, 1)
    with pytest.raises(ValueError, match="disturbance") as err:
        build_ensemble(m.positions, m.bonds, spec, replicas=2, seed=1)
    assert re.search(match, str(err.value)), str(err.value)


def test_disturbance_registry_is_the_schema_and_expands_every_kind(root):
    """One registry of disturbance kinds: the schema's blocks state its keys; each kind
    expands into labelled cases, disturbs a replica and labels it; other kinds refused."""
    import yaml

    from springflow import disturbances

    schema = yaml.safe_load((root / "workflow/schemas/config.schema.yaml").read_text())
    block = schema["properties"]["scenes"]["additionalProperties"]["properties"]["disturbance"]
    assert block["properties"]["kind"]["enum"] == list(disturbances.KINDS)
    then = {b["if"]["properties"]["kind"]["const"]: b["then"] for b in block["allOf"]}
    for kind, dk in disturbances.KINDS.items():
        assert set(then[kind]["required"]) == set(dk.keys), kind
        assert set(then[kind]["properties"]) - {"kind"} == set(dk.keys), kind

    x = np.random.default_rng(0).normal(size=(12, 3))
    rng = np.random.default_rng(1)
    cases = disturbances.cases({"kind": "gaussian", "mu": [0.1], "sigma_over_mu": [0.0, 0.5]})
    assert [c[0] for c in cases] == ["mu0.1_sigma0", "mu0.1_sigma0.05"]
    v = disturbances.velocities(12, cases[0][1], rng)
    assert np.allclose(np.linalg.norm(v, axis=1), 0.1)  # sigma 0: every speed mu
    (label, spec), = disturbances.cases({"kind": "breathing", "amplitude": [0.02]})
    assert label == "breathe0.02"
    assert not disturbances.velocities(12, spec, rng).any()
    r0 = np.linalg.norm(x - x.mean(0), axis=1)
    r1 = np.linalg.norm(disturbances.displace(x, spec) - x.mean(0), axis=1)
    assert np.allclose(r1 - r0, 0.02)
    (label, spec), = disturbances.cases({"kind": "uniform", "gamma": [0.1]})
    assert disturbances.fields(spec) == {"gamma": 0.1}
    assert disturbances.describe({"gamma": 0.1, "name": "x"}) == "Gamma = 0.1"
    assert disturbances.describe({"mu": 0.1, "sigma": 0.01}) == "mu = 0.1, sigma = 0.01"
    assert np.array_equal(disturbances.displace(x, spec), x)
    with pytest.raises(ValueError, match="disturbance kind must be uniform, gaussian, "
                                         "breathing, got 'kick'"):
        disturbances.cases({"kind": "kick", "gamma": [1]})
