"""The library half of an NVE job: its start, measured and checked, and its atom-steps."""

import numpy as np
import pytest

from springflow.analysis.modes import largest_frequency
from springflow.dynamics.scene import atom_steps, relaxed_virial, scene_start
from springflow.lammps.datafile import read_data, write_data
from springflow.mesh import regular
from springflow.stability import DtRefused


@pytest.fixture
def relaxed(tmp_path):
    """The (2,0) icosadeltahedron as built, written and read back as a LAMMPS data file."""
    mesh = regular(2, 0)
    return read_data(write_data(tmp_path / "r.data", mesh.positions, mesh.bonds))


def test_scene_start_measures_the_start_and_builds_the_replicas(relaxed):
    s = scene_start(relaxed, {"kind": "uniform", "gamma": 0.1}, 3, 7, True, 0.01, 1e-3,
                    0.08, "here")
    assert s.ensemble.replicas == 3 and s.start.V == len(relaxed.positions)
    assert s.start.omega_max == pytest.approx(largest_frequency(relaxed.positions,
                                                                relaxed.bonds), rel=1e-8)
    assert np.array_equal(np.bincount(np.asarray(s.ensemble.molecules))[1:], [42, 42, 42])


def test_scene_start_refuses_a_timestep_past_the_stability_limit_naming_the_job(relaxed):
    w = largest_frequency(relaxed.positions, relaxed.bonds)
    with pytest.raises(DtRefused, match="scene s, network n"):
        scene_start(relaxed, {"kind": "uniform", "gamma": 0.1}, 1, 1, True, 2.5 / w, 1e-3,
                    0.08, "scene s, network n")


def test_atom_steps_stop_a_retired_replica_at_its_retirement():
    molecules = [1, 1, 1, 2, 2, 3]
    assert atom_steps(molecules, 100, None) == 600
    assert atom_steps(molecules, 100, [None, 40, 250]) == 3 * 100 + 2 * 40 + 1 * 100


def test_the_virial_of_the_built_icosahedron_has_the_sign_of_its_strain(tmp_path):
    """W0 = sum k0 dl l: zero for unit bonds, the sum of l (l - 1) otherwise."""
    mesh = regular(1, 0)  # every bond at rest length
    assert relaxed_virial(read_data(write_data(tmp_path / "a.data", mesh.positions,
                                               mesh.bonds))) == pytest.approx(0, abs=1e-12)
    big = read_data(write_data(tmp_path / "b.data", 1.1 * mesh.positions, mesh.bonds))
    assert relaxed_virial(big) == pytest.approx(30 * 1.1 * 0.1, rel=1e-9)


def test_a_recorded_omega_max_is_taken_only_for_the_bytes_it_was_measured_on():
    from springflow.dynamics.start import recorded_omega_max

    rec = {"omega_max": 3.5, "omega_max_of": {"sha256": "ab"}}
    assert recorded_omega_max(rec, "ab") == 3.5
    assert recorded_omega_max(rec, "cd") is None  # another file's
    assert recorded_omega_max({"releasable_energy": 0.0}, "ab") is None  # an older record


def test_scene_start_takes_a_given_omega_max_and_still_checks_dt_against_it(relaxed):
    w = largest_frequency(relaxed.positions, relaxed.bonds)
    s = scene_start(relaxed, {"kind": "uniform", "gamma": 0.1}, 1, 1, True, 0.01, 1e-3,
                    0.08, "here", omega_max=w)
    assert s.start.omega_max == w
    with pytest.raises(DtRefused, match="here"):  # a larger recorded omega refuses the dt
        scene_start(relaxed, {"kind": "uniform", "gamma": 0.1}, 1, 1, True, 0.01, 1e-3,
                    0.08, "here", omega_max=2.5 / 0.01)
