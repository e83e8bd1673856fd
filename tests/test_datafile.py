import subprocess

import numpy as np
import pytest

from springflow.lammps.datafile import read_data, write_data
from springflow.lammps.runner import lammps_env
from springflow.mesh import amorphous, regular


@pytest.fixture(scope="module")
def net():
    return regular(3, 1)


@pytest.fixture
def datafile(tmp_path, net):
    rng = np.random.default_rng(4)
    v = 0.1 * rng.uniform(-1, 1, net.positions.shape)
    path = write_data(tmp_path / "net.data", net.positions, net.bonds, velocities=v)
    return path, v


def test_own_round_trip(datafile, net):
    path, v = datafile
    d = read_data(path)
    np.testing.assert_array_equal(d.positions, net.positions)  # %.16e is exact for doubles
    np.testing.assert_array_equal(d.bonds, net.bonds)
    np.testing.assert_array_equal(d.velocities, v)
    np.testing.assert_allclose(d.k0, [1.0])
    np.testing.assert_allclose(d.bond_coeffs, [[0.5, 1.0]])  # LAMMPS K = k0/2
    assert np.all(d.molecules == 1)


def test_heterogeneous_springs_and_molecules(tmp_path, net):
    types = 1 + (np.arange(net.E) % 3)
    mol = 1 + (np.arange(net.V) >= net.V // 2)
    path = write_data(tmp_path / "h.data", net.positions, net.bonds, k0=[1.0, 10.0, 100.0],
                      l0=[1.0, 1.1, 0.9], bond_types=types, molecules=mol)
    d = read_data(path)
    np.testing.assert_allclose(d.k0, [1.0, 10.0, 100.0])
    np.testing.assert_allclose(d.l0, [1.0, 1.1, 0.9])
    np.testing.assert_array_equal(d.bond_types, types)
    np.testing.assert_array_equal(d.molecules, mol)


def test_lammps_reads_back(tmp_path, datafile, net, lmp, root):
    path, v = datafile
    script = tmp_path / "in.read"
    script.write_text(
        f"include {root}/lammps_inputs/in.setup\n"
        "compute b all property/local batom1 batom2\n"
        "compute e all bond/local engpot\n"
        "dump a all custom 1 atoms.dump id mol x y z vx vy vz\n"
        "dump_modify a format float %.17g sort id\n"
        "dump l all local 1 bonds.dump c_b[1] c_b[2]\n"
        "thermo_style custom step pe ke\n"
        "thermo_modify format float %.17g\n"
        "run 0\n")
    subprocess.run([*lmp, "-in", str(script), "-log", "log.lammps", "-screen", "none",
                    "-var", "data", str(path), "-var", "comm_cutoff", "20"],
                   cwd=tmp_path, check=True, env=lammps_env(lmp))
    rows = np.loadtxt(tmp_path / "atoms.dump", skiprows=9)
    np.testing.assert_allclose(rows[:, 2:5], net.positions, rtol=0, atol=1e-13)
    np.testing.assert_allclose(rows[:, 5:8], v, rtol=0, atol=1e-15)
    b = np.loadtxt(tmp_path / "bonds.dump", skiprows=9).astype(int) - 1
    b = np.unique(np.sort(b, axis=1), axis=0)
    np.testing.assert_array_equal(b, net.bonds)
    # energies: LAMMPS's harmonic K (r-r0)^2 with K = k0/2 is the spring energy
    log = (tmp_path / "log.lammps").read_text().splitlines()
    i = next(k for k, ln in enumerate(log) if ln.split()[:1] == ["Step"])
    step, pe, ke = (float(t) for t in log[i + 1].split())
    dl = net.bond_lengths() - 1.0
    # LAMMPS thermo energies are per atom in lj units by default
    assert pe * net.V == pytest.approx(0.5 * np.sum(dl**2), rel=1e-10)
    assert ke * net.V == pytest.approx(0.5 * np.sum(v**2), rel=1e-10)


def test_mdanalysis_reads_back(datafile, net):
    import MDAnalysis as mda

    path, v = datafile
    u = mda.Universe(str(path), atom_style="id resid type x y z")
    assert len(u.atoms) == net.V
    np.testing.assert_allclose(u.atoms.positions, net.positions, atol=1e-5)  # float32
    np.testing.assert_array_equal(np.sort(u.bonds.indices, axis=1)[np.lexsort(
        np.sort(u.bonds.indices, axis=1).T[::-1])], net.bonds)
    # MDAnalysis reads data-file velocities as A/fs and converts them to its A/ps
    np.testing.assert_allclose(u.atoms.velocities / 1000.0, v, atol=1e-6)


def test_ase_reads_back(datafile, net):
    import ase.io

    path, _ = datafile
    atoms = ase.io.read(path, format="lammps-data", atom_style="bond", units="metal")
    np.testing.assert_allclose(atoms.positions, net.positions, atol=1e-12)
    pairs = set()
    for i, s in enumerate(atoms.arrays["bonds"]):
        if s != "_":
            for tok in s.split(","):
                j = int(tok.split("(")[0])
                pairs.add((min(i, j), max(i, j)))
    assert sorted(pairs) == [tuple(b) for b in net.bonds.tolist()]


def test_truncated_file_detected(tmp_path, datafile):
    path, _ = datafile
    lines = path.read_text().splitlines()
    (tmp_path / "cut.data").write_text("\n".join(lines[: len(lines) - 7]) + "\n")
    with pytest.raises(ValueError, match="Bonds.*header announces"):
        read_data(tmp_path / "cut.data")


def test_corrupt_row_detected(tmp_path, datafile):
    path, _ = datafile
    text = path.read_text().replace("\n5 1 1 ", "\n5 1 1 x", 1)
    (tmp_path / "bad.data").write_text(text)
    with pytest.raises(ValueError, match="corrupt"):
        read_data(tmp_path / "bad.data")


def test_write_is_atomic_on_bad_input(tmp_path, net):
    bad = net.positions.copy()
    bad[0, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        write_data(tmp_path / "x.data", bad, net.bonds)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("kwargs,match", [
    ({"k0": -1.0}, "k0"), ({"l0": 0.0}, "l0"), ({"mass": 0.0}, "mass"),
    ({"bond_types": np.full(5, 2)}, "bond_types"),
    ({"velocities": np.zeros((3, 3))}, "velocities"),
])
def test_write_rejects_bad_arguments(tmp_path, kwargs, match):
    m = amorphous(12, 0)
    if "bond_types" in kwargs:
        kwargs = {"bond_types": np.full(m.E, 2)}
    with pytest.raises(ValueError, match=match):
        write_data(tmp_path / "x.data", m.positions, m.bonds, **kwargs)


@pytest.mark.parametrize("edit, match", [
    # a duplicated bond line (one more bond announced): that spring's stiffness doubled
    (lambda t: t.replace("390 bonds", "391 bonds").replace("\n1 1 1 5\n",
                                                           "\n1 1 1 5\n391 1 5 1\n"),
     "bonded 2 times"),
    (lambda t: t.replace("\n1 1 1 5\n", "\n1 1 5 5\n"), "to itself"),
    (lambda t: t.replace("\n1 1 1 5\n", "\n1 2 1 5\n"), "type 2.*declares 1 bond types"),
])
def test_a_spring_network_file_with_a_bad_bond_is_refused(tmp_path, datafile, edit, match):
    """A duplicated bond, a self-bond and a bond of an undeclared type are refused by name:
    each reads as a valid LAMMPS file but is not the network written."""
    path, _ = datafile
    text = path.read_text()
    bad = edit(text)
    assert bad != text
    (tmp_path / "bad.data").write_text(bad)
    with pytest.raises(ValueError, match=match):
        read_data(tmp_path / "bad.data")
