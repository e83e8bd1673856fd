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


def test_equipartition_ratio_counts_the_rigid_body_share():
    from springflow.analysis.energy import equipartition_prediction
    from springflow.analysis.modes import rigid_fraction

    V = 492
    # no momentum removed: the six rigid modes keep 2 E0/V -> (V + 2)/(V - 2)
    assert equipartition_ratio(V) == pytest.approx((V + 2) / (V - 2))
    for proto in ("none", "linear", "linear+angular"):
        assert equipartition_ratio(V, 0, rigid_fraction(V, proto)) == pytest.approx(
            equipartition_prediction(V, proto))
    # all 3V - 6 vibrational modes quartic, nothing rigid: <K> = 2 <U>
    assert equipartition_ratio(V, 3 * V - 6, 0.0) == pytest.approx(2.0)
    assert equipartition_ratio(V, 60) > equipartition_ratio(V)


def test_quartic_stiffness_matches_the_energy_along_a_soft_mode():
    """c4 = sum |D_perp|^4 / 8 against a finite evaluation of the spring energy along the
    lowest vibrational mode of a (3,1) network relaxed by scipy (no LAMMPS)."""
    import scipy.linalg
    import scipy.optimize

    from springflow.analysis.modes import crossover_gamma, quartic_stiffness
    from springflow.analysis.shape import spring_energy, spring_forces
    from springflow.mesh import regular

    m = regular(3, 1)
    res = scipy.optimize.minimize(
        lambda x: spring_energy(x.reshape(-1, 3), m.bonds), m.positions.ravel(),
        jac=lambda x: -spring_forces(x.reshape(-1, 3), m.bonds).ravel(), method="L-BFGS-B",
        options={"gtol": 1e-12, "ftol": 1e-16, "maxiter": 20000})
    x = res.x.reshape(-1, 3)
    H = hessian(x, m.bonds)
    w2, vec = scipy.linalg.eigh(H.toarray(), subset_by_index=[6, 6])
    u = vec[:, 0]
    c4 = quartic_stiffness(x, m.bonds, vec)[0]
    e0 = spring_energy(x, m.bonds)
    a = 0.05
    sym = (spring_energy(x + a * u.reshape(-1, 3), m.bonds)
           + spring_energy(x - a * u.reshape(-1, 3), m.bonds)) / 2 - e0
    assert sym == pytest.approx(w2[0] / 2 * a * a + c4 * a ** 4, rel=0.02)
    V = len(x)
    gx = crossover_gamma(w2, [c4], V)[0]
    assert gx == pytest.approx(np.sqrt(2 * (3 * V - 6) * w2[0] ** 2 / (4 * c4) / V))
    assert crossover_gamma([0.0], [1.0], V)[0] == 0.0


def test_rigid_body_kinetic_of_a_rotation_and_a_translation():
    from springflow.analysis.energy import rigid_body_kinetic
    from springflow.dynamics.disturbance import remove_rigid_motion
    from springflow.mesh import regular

    x = regular(2, 0).positions
    x = x - x.mean(axis=0)
    omega = np.array([0.1, -0.2, 0.3])
    v = np.cross(omega, x) + np.array([0.5, 0.0, 0.0])
    lin, rot = rigid_body_kinetic(x, v)
    assert lin == pytest.approx(0.5 * len(x) * 0.25)
    assert lin + rot == pytest.approx(0.5 * np.sum(v ** 2), rel=1e-12)  # all rigid
    rng = np.random.default_rng(0)
    w = rng.standard_normal(x.shape)
    lin_only = remove_rigid_motion(x, w, angular=False)
    assert rigid_body_kinetic(x, lin_only)[0] == pytest.approx(0.0, abs=1e-25)
    assert rigid_body_kinetic(x, lin_only)[1] > 0
    assert sum(rigid_body_kinetic(x, remove_rigid_motion(x, w))) == pytest.approx(0.0,
                                                                                abs=1e-25)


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
