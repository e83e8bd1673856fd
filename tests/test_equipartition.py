"""Equipartition in the harmonic regime, from real LAMMPS runs: on the icosahedron (1,0),
whose Hessian has exactly six zero modes, each replica's late E_K/E_P is
1 + 2 K_rb/(E0 - K_rb) (its own rigid-body kinetic energy K_rb), and the ensemble tells the
three momentum-removal protocols apart: (V + 2)/(V - 2), V/(V - 2) and 1."""

import numpy as np
import pytest

from springflow.analysis.energy import (
    equipartition_prediction,
    rigid_body_kinetic,
    rigid_body_prediction,
)
from springflow.analysis.modes import normal_modes
from springflow.analysis.shape import spring_energy
from springflow.dynamics import build_ensemble
from springflow.lammps.outputs import read_ave_time_vector
from springflow.mesh import regular
from springflow.relax import relax
from springflow.simulate import run_nve

pytestmark = pytest.mark.lammps

R = 64
GAMMA = 1e-4


@pytest.fixture(scope="module")
def icosahedron(tmp_path_factory):
    m = regular(1, 0)
    x = relax(m, workdir=tmp_path_factory.mktemp("relax")).positions
    return x, m.bonds


def test_icosahedron_has_exactly_six_zero_modes(icosahedron):
    x, b = icosahedron
    w2 = normal_modes(x, b).omega2
    assert np.all(np.abs(w2[:6]) < 1e-10)
    assert w2[6] > 0.1  # the gap: no soft vibrational mode


@pytest.mark.parametrize("protocol", ["none", "linear", "linear+angular"])
def test_late_ratio_matches_the_rigid_body_prediction(icosahedron, tmp_path, protocol):
    x, b = icosahedron
    V = len(x)
    ens = build_ensemble(x, b, {"kind": "uniform", "gamma": GAMMA}, R, 11,
                         remove_momentum=protocol)
    e_min = spring_energy(x, b)
    res = run_nve(ens, dt=0.01, steps=100_000, workdir=tmp_path, observables={"energies": 10},
                  minimum_energy=e_min, energy_tolerance=1e-4, progress_every=10_000)
    steps, v = read_ave_time_vector(res.files["energies"])
    late = steps * 0.01 >= 100.0
    ek, ep = v[late, :, 0], v[late, :, 1] - e_min
    per_replica = ek.mean(axis=0) / ep.mean(axis=0)
    k_rb = np.array([sum(rigid_body_kinetic(ens.positions[k * V:(k + 1) * V],
                                            ens.velocities[k * V:(k + 1) * V]))
                     for k in range(R)])
    predicted, pooled = rigid_body_prediction(k_rb, res.disturbance_energy)
    # per replica: harmonic to O(Gamma^2), time averages over ~200 periods
    np.testing.assert_allclose(per_replica, predicted, rtol=2e-3)
    measured = ek.mean() / ep.mean()
    assert measured == pytest.approx(pooled, rel=2e-3)
    # the ensemble: its spread over replicas resolves the protocols (2/(V - 2) = 0.2 apart)
    err = per_replica.std(ddof=1) / np.sqrt(R)
    if protocol == "linear+angular":
        assert np.all(k_rb < 1e-20) and measured == pytest.approx(1.0, abs=2e-3)
        return
    assert err < 0.25 * 2 / (V - 2)
    expected = equipartition_prediction(V, protocol)
    other = equipartition_prediction(V, "linear" if protocol == "none" else "none")
    assert abs(per_replica.mean() - expected) < 3 * err + 0.02
    assert abs(per_replica.mean() - other) > 3 * err
