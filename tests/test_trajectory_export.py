"""Trajectories everyone can open: a dump read by ASE and by MDAnalysis gives the same
positions; one replica alone; extended XYZ export."""

import numpy as np
import pytest
from ase.io import read

from springflow.dynamics import build_ensemble
from springflow.mesh import regular
from springflow.simulate import run_nve
from springflow.trajectory import export_extxyz, open_universe, read_frames

pytestmark = pytest.mark.lammps


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    m = regular(2, 0)
    ens = build_ensemble(m.positions, m.bonds, {"kind": "uniform", "gamma": 0.1}, 3, 1)
    return run_nve(ens, dt=0.01, steps=200, workdir=tmp_path_factory.mktemp("traj"),
                   observables={"frames": 50, "velocities": 50})


def _parse(dump) -> list[tuple[int, np.ndarray, np.ndarray]]:
    """(step, molecule ids, positions) of every frame, by reading the dump's text: the
    source itself, not a second reader."""
    out = []
    for block in open(dump).read().split("ITEM: TIMESTEP\n")[1:]:
        lines = block.splitlines()
        step, n = int(lines[0]), int(lines[2])
        cols = lines[7].split()[2:]
        rows = sorted((ln.split() for ln in lines[8:8 + n]), key=lambda r: int(r[0]))
        x = np.array([[float(r[cols.index(c)]) for c in "xyz"] for r in rows])
        out.append((step, np.array([int(r[cols.index("mol")]) for r in rows]), x))
    return out


@pytest.fixture(scope="module")
def moving(tmp_path_factory):
    """A run long and strong enough that LAMMPS re-wraps the shrink-wrapped box."""
    m = regular(2, 0)
    ens = build_ensemble(m.positions, m.bonds, {"kind": "uniform", "gamma": 0.5}, 2, 1)
    return run_nve(ens, dt=0.01, steps=4000, workdir=tmp_path_factory.mktemp("moving"),
                   observables={"frames": 500})


def test_positions_are_the_dumps_own_frame_by_frame(moving, tmp_path):
    """No frame is shifted: open_universe (float32), read_frames (exact) and the extended
    XYZ export (8 decimals) give the dump's x y z, checked against its text."""
    run = moving
    text = _parse(run.files["frames"])
    box_lo = [f["box_lo"] for f in read_frames(run.files["frames"])]
    assert len({tuple(b) for b in box_lo}) > 1  # shrink-wrapped: the box moves
    u = open_universe(run.data, run.files["frames"], 0.01)
    for (step, mol, x), _ts, f in zip(text, u.trajectory, read_frames(run.files["frames"]),
                                      strict=True):
        np.testing.assert_allclose(u.atoms.positions, x, rtol=2e-7, atol=2e-6)
        assert f["step"] == step and np.array_equal(f["mol"], mol)
        assert np.array_equal(np.column_stack([f["x"], f["y"], f["z"]]), x)  # bitwise
    n = export_extxyz(run.data, run.files["frames"], 0.01, tmp_path / "all.xyz")
    frames = read(tmp_path / "all.xyz", index=":")
    assert n == len(frames) == len(text)
    for atoms, (step, mol, x) in zip(frames, text, strict=True):
        np.testing.assert_allclose(atoms.get_positions(), x, rtol=0, atol=5.1e-9)
        assert np.array_equal(atoms.arrays["molecule"], mol)  # the replica, for ASE
        assert atoms.info["time"] == pytest.approx(step * 0.01)


def test_ase_and_mdanalysis_read_the_same_positions(run):
    frames = read(run.files["frames"], index=":", format="lammps-dump-text")
    u = open_universe(run.data, run.files["frames"], 0.01)
    assert len(frames) == len(u.trajectory) == 5
    for atoms, _ts in zip(frames, u.trajectory, strict=True):
        x_mda = u.atoms.positions.astype(float)
        x_ase = atoms.get_positions()
        # ASE's reader may place the box differently: the same up to one translation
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


def test_ovito_shows_the_bonded_network_over_time(moving):
    """OVITO's Python module (the `ovito` extra) reads the data file and the dump through
    springflow.trajectory.ovito_pipeline: every frame has the dump's own positions (checked
    against its text), the data file's bonds and molecule ids; one replica can be kept."""
    import importlib.util
    import os

    if importlib.util.find_spec("ovito") is None:
        assert not os.environ.get("SPRINGFLOW_REQUIRE_OVITO"), "CI needs the ovito extra"
        pytest.skip("the ovito extra is not installed (pip install -e '.[ovito]'; "
                    ".ci/run installs it)")
    from springflow.trajectory import ovito_pipeline

    run = moving
    text = _parse(run.files["frames"])
    pipe = ovito_pipeline(run.data, run.files["frames"])
    assert pipe.modifiers[0].source.num_frames == len(text)  # the dump's frames
    V = regular(2, 0).V
    E = len(regular(2, 0).bonds)
    for k, (_step, mol, x) in enumerate(text):
        d = pipe.compute(k)
        order = np.argsort(d.particles.identifiers)
        # OVITO's own number parser: within an ulp of the dump's written digits
        np.testing.assert_allclose(np.asarray(d.particles.positions)[order], x, rtol=1e-14,
                                   atol=1e-15)
        np.testing.assert_array_equal(np.asarray(d.particles["Molecule Identifier"])[order],
                                      mol)
        assert d.particles.bonds.count == 2 * E
    one = ovito_pipeline(run.data, run.files["frames"], replica=1).compute(len(text) - 1)
    assert one.particles.count == V
    assert set(np.asarray(one.particles["Molecule Identifier"])) == {2}


def test_a_positions_only_universe_reads_the_same_frames_and_checks_the_atom_count(
        moving, tmp_path):
    """The dump's own topology (``positions_only``) gives the positions and times of the
    data-file topology to the bit, shifted or not, and a data file declaring another atom
    count is refused."""
    run = moving
    for shifted in (False, True):
        full = open_universe(run.data, run.files["frames"], 0.01, shifted=shifted)
        light = open_universe(run.data, run.files["frames"], 0.01, shifted=shifted,
                              positions_only=True)
        assert len(light.trajectory) == len(full.trajectory) > 1
        for a, b in zip(full.trajectory, light.trajectory, strict=True):
            assert a.time == b.time and np.array_equal(a.positions, b.positions)
    text = open(run.data).read()
    n = len(_parse(run.files["frames"])[0][2])
    wrong = tmp_path / "wrong.data"
    wrong.write_text(text.replace(f"\n{n} atoms\n", f"\n{n + 1} atoms\n", 1))
    with pytest.raises(ValueError, match=f"{n} atoms in the dump, {n + 1}"):
        open_universe(wrong, run.files["frames"], 0.01, positions_only=True)
