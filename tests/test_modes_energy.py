import numpy as np
import pytest

from springflow.analysis.energy import late_ratio, mean_squared_strain, relative_energy_error
from springflow.analysis.modes import equipartition_ratio, hessian, largest_frequency, normal_modes
from springflow.mesh import regular


def test_two_body_spring_frequency():
    # two unit masses, one spring k0 = 1: omega = sqrt(2 k0 / m)
    x = np.array([[0.0, 0, 0], [1.0, 0, 0]])
    m = normal_modes(x, np.array([[0, 1]]))
    assert m.omega_max == pytest.approx(np.sqrt(2.0))
    assert np.count_nonzero(np.abs(m.omega2) < 1e-12) == 5


def test_hessian_matches_finite_differences():
    rng = np.random.default_rng(0)
    mesh = regular(1, 1)
    x = mesh.positions * 1.03 + 0.01 * rng.standard_normal(mesh.positions.shape)
    H = hessian(x, mesh.bonds).toarray()

    def grad(y):
        y = y.reshape(-1, 3)
        d = y[mesh.bonds[:, 1]] - y[mesh.bonds[:, 0]]
        ln = np.linalg.norm(d, axis=1)
        f = ((ln - 1.0) / ln)[:, None] * d
        g = np.zeros_like(y)
        np.add.at(g, mesh.bonds[:, 1], f)
        np.add.at(g, mesh.bonds[:, 0], -f)
        return g.ravel()

    h = 1e-6
    num = np.column_stack([(grad(x.ravel() + h * e) - grad(x.ravel() - h * e)) / (2 * h)
                           for e in np.eye(x.size)])
    np.testing.assert_allclose(H, num, atol=1e-6)
    assert np.allclose(H, H.T)


def test_icosahedron_has_six_zero_modes_and_sparse_agrees():
    m = regular(1, 0)
    modes = normal_modes(m.positions, m.bonds)
    assert modes.soft == 0  # f = 3V - 6 - E = 0: only rigid-body zero modes
    assert np.count_nonzero(modes.omega2 < 1e-10) == 6
    assert largest_frequency(m.positions, m.bonds) == pytest.approx(modes.omega_max, rel=1e-10)


def test_largest_frequency_is_reproducible_to_the_bit():
    m = regular(5, 2)
    dense = normal_modes(m.positions, m.bonds).omega_max
    runs = [largest_frequency(m.positions, m.bonds) for _ in range(3)]
    assert runs[0] == runs[1] == runs[2]  # seeded ARPACK start: dt from it is reproducible
    assert runs[0] == pytest.approx(dense, rel=1e-10)


def test_equipartition_ratio():
    assert equipartition_ratio(492, 1470) == pytest.approx(492 / 490)
    assert equipartition_ratio(492, 1470, soft=60) > 492 / 490


def test_late_ratio_block_error_on_synthetic_series():
    rng = np.random.default_rng(1)
    t = np.linspace(0, 100, 10001)
    ek = 1.1 + 0.05 * rng.standard_normal((t.size, 4))
    ep = 1.0 + 0.05 * rng.standard_normal((t.size, 4))
    lr = late_ratio(t, ek, ep, 50.0, blocks=10)
    assert lr.mean == pytest.approx(1.1, abs=5 * lr.error)
    assert 0 < lr.error < 0.01
    with pytest.raises(ValueError, match="late window"):
        late_ratio(t, ek, ep, 99.999, blocks=10)


def test_strain_and_energy_error_helpers():
    assert mean_squared_strain(np.array([3.0]), 6)[0] == pytest.approx(1.0)
    assert relative_energy_error(np.array([2.0, 2.1, 1.8])) == pytest.approx(0.1)
