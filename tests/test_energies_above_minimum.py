"""Energies above the relaxed minimum, the residual check and the relaxation warnings,
on real LAMMPS runs of a strained amorphous minimum and of an unfinished relaxation."""

import warnings

import numpy as np
import pytest

from springflow.analysis.energy import above_minimum, relative_energy_error
from springflow.analysis.shape import spring_energy
from springflow.dynamics import build_ensemble
from springflow.lammps.outputs import read_ave_time_vector
from springflow.mesh import amorphous, regular
from springflow.relax import RelaxationError, RelaxationWarning, RelaxStrategy, relax
from springflow.simulate import run_nve
from springflow.stability import StartRefused

pytestmark = pytest.mark.lammps


@pytest.fixture(scope="module")
def strained(tmp_path_factory):
    """A force-free strained minimum: amorphous V = 100, seed 3, direct relaxation."""
    m = amorphous(100, seed=3)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RelaxationWarning)
        r = relax(m, RelaxStrategy(dl_c=1e-10), tmp_path_factory.mktemp("relax"))
    return m, r


def test_relax_warns_or_raises_and_tells_strained_from_unfinished(strained, tmp_path):
    m, r = strained
    assert not r.reached and r.force_free
    assert r.energy > 1e-5  # the stored energy of a strained minimum
    with pytest.warns(RelaxationWarning, match="force-free strained minimum"):
        relax(m, RelaxStrategy(dl_c=1e-10), tmp_path / "w")
    with pytest.raises(RelaxationError, match="did not reach dl_c"):
        relax(m, RelaxStrategy(dl_c=1e-10), tmp_path / "r", on_unreached="raise")


def test_strained_minimum_stored_energy_is_subtracted_exactly(strained, tmp_path):
    m, r = strained
    e_min = spring_energy(r.positions, m.bonds)
    ens = build_ensemble(r.positions, m.bonds, {"kind": "uniform", "gamma": 1e-4}, 4, 1)
    res = run_nve(ens, dt=0.01, steps=2000, workdir=tmp_path, observables={"energies": 1},
                  minimum_energy=e_min, releasable_energy=r.releasable_energy,
                  energy_tolerance=1e-4)
    steps, v = read_ave_time_vector(res.files["energies"])
    ek, ep = v[:, :, 0], v[:, :, 1]
    above = above_minimum(ep, e_min)
    ke0 = np.array([0.5 * np.sum(ens.velocities[k * 100:(k + 1) * 100] ** 2)
                    for k in range(4)])
    assert e_min / ke0.mean() > 100  # the stored energy dwarfs the disturbance
    # LAMMPS's E_P at the start is the relaxed data file's energy to rounding
    assert np.abs(above[0]).max() <= 1e-13 * e_min
    np.testing.assert_allclose(res.disturbance_energy, ke0, rtol=1e-9)
    # energy above the minimum: E_K + (E_P - E_min) is the disturbance energy
    np.testing.assert_allclose(ek[-1] + above[-1], ke0, rtol=1e-4)
    assert above.min() > -1e-9 * e_min  # stays in its basin
    # the energy error is relative to the energy above the minimum, not to E0 with E_min
    E = ek + ep
    assert res.max_rel_energy_error == pytest.approx(relative_energy_error(E, e_min), rel=1e-6)
    assert res.max_rel_energy_error > 50 * relative_energy_error(E)


def test_unfinished_relaxation_is_refused_and_a_strained_start_accepted(strained, tmp_path):
    loose = relax(regular(3, 1), RelaxStrategy(dl_c=1e-3, polish=None), tmp_path / "loose",
                  on_unreached="ignore")
    assert loose.releasable_energy > 1e-9
    ens = build_ensemble(loose.positions, regular(3, 1).bonds,
                         {"kind": "uniform", "gamma": 1e-6}, 1, 1)
    with pytest.raises(StartRefused, match=r"further minimization releases .* Tighten "
                                           r"relaxation.dl_c"):
        run_nve(ens, dt=0.01, steps=10, workdir=tmp_path / "refused",
                releasable_energy=loose.releasable_energy, label="loose (3,1)")
    assert not (tmp_path / "refused").exists()  # nothing written
    m, r = strained
    ens = build_ensemble(r.positions, m.bonds, {"kind": "uniform", "gamma": 1e-6}, 1, 1)
    res = run_nve(ens, dt=0.01, steps=10, workdir=tmp_path / "accepted",
                  releasable_energy=r.releasable_energy,
                  minimum_energy=spring_energy(r.positions, m.bonds))
    assert res.steps == 10
