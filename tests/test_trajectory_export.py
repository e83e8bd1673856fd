"""Trajectories everyone can open: a dump read by ASE and by MDAnalysis gives the same
positions; one replica alone; extended XYZ export."""

import numpy as np
import pytest
from ase.io import read

from springflow.dynamics import build_ensemble
from springflow.mesh import regular
from springflow.simulate import run_nve
from springflow.trajectory import export_extxyz, open_universe

pytestmark = pytest.mark.lammps


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    m = regular(2, 0)
    ens = build_ensemble(m.positions, m.bonds, {"kind": "uniform", "gamma": 0.1}, 3, 1)
    return run_nve(ens, dt=0.01, steps=200, workdir=tmp_path_factory.mktemp("traj"),
                   observables={"frames": 50, "velocities": 50})


def test_ase_and_mdanalysis_read_the_same_positions(run):
    frames = read(run.files["frames"], index=":", format="lammps-dump-text")
    u = open_universe(run.data, run.files["frames"], 0.01)
    assert len(frames) == len(u.trajectory) == 5
    for atoms, _ts in zip(frames, u.trajectory, strict=True):
        x_mda = u.atoms.positions.astype(float)
        x_ase = atoms.get_positions()
        # MDAnalysis shifts each frame's box to the origin: the same up to that translation
        shift = x_ase - x_mda
        np.testing.assert_allclose(shift - shift[0], 0.0, atol=1e-4)
        np.testing.assert_allclose(x_ase - x_ase[0], x_mda - x_mda[0], atol=1e-4)
    assert set(frames[0].get_atomic_numbers()) == {1}  # type 1, read by ASE


def test_velocities_are_read_alike(run):
    frames = read(run.files["velocities"], index=":", format="lammps-dump-text")
    u = open_universe(run.data, run.files["velocities"], 0.01)
    for atoms, _ts in zip(frames, u.trajectory, strict=True):
        np.testing.assert_allclose(atoms.get_velocities() / _ase_velocity_unit(),
                                   u.atoms.velocities, rtol=1e-5, atol=1e-6)


def _ase_velocity_unit():
    """ASE reads dump velocities as LAMMPS "metal" units (it knows no "lj"): dividing by this
    factor gives the numbers in the file, l0/tau0 (MDAnalysis takes them as they are)."""
    from ase.calculators.lammps.unitconvert import convert

    return convert(1.0, "velocity", "metal", "ASE")


def test_extxyz_export_of_one_replica(run, tmp_path):
    n = export_extxyz(run.data, run.files["frames"], 0.01, tmp_path / "r1.xyz", replica=1)
    frames = read(tmp_path / "r1.xyz", index=":")
    assert n == len(frames) == 5
    assert all(len(a) == 42 for a in frames)
    assert frames[-1].info["time"] == pytest.approx(2.0)
    assert set(frames[0].arrays["molecule"]) == {2}
    u = open_universe(run.data, run.files["frames"], 0.01)
    u.trajectory[-1]
    np.testing.assert_allclose(frames[-1].get_positions(),
                               u.select_atoms("resid 2").positions, atol=1e-5)
    with pytest.raises(ValueError, match="replica 7 is not in"):
        export_extxyz(run.data, run.files["frames"], 0.01, tmp_path / "x.xyz", replica=7)
