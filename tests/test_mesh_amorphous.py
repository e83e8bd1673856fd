import json
import os
import platform
import subprocess
import sys

import numpy as np
import pytest

from springflow.mesh import amorphous, relax_on_sphere, topology
from springflow.mesh.amorphous import ideal_spacing, random_points_on_sphere


@pytest.mark.parametrize("n,seed", [(4, 0), (12, 3), (30, 1), (100, 2), (250, 7), (500, 11)])
def test_amorphous_topology(n, seed):
    m = amorphous(n, seed)
    assert m.V == n
    topo = topology(m)  # raises unless closed, oriented 2-manifold
    assert topo.euler == 2
    assert topo.total_charge_over_pi3 == 12
    assert topo.floppy_3d == 0
    assert m.E == 3 * n - 6 and m.F == 2 * n - 4
    assert np.mean(m.bond_lengths()) == pytest.approx(1.0, rel=1e-12)
    assert m.meta["sphere_relaxation"]["max_tangential_force"] <= 1e-6


def test_amorphous_reproducible_and_seed_dependent():
    a, b, c = amorphous(80, 5), amorphous(80, 5), amorphous(80, 6)
    assert np.array_equal(a.positions, b.positions)
    assert np.array_equal(a.bonds, b.bonds)
    assert np.array_equal(a.triangles, b.triangles)
    assert not np.allclose(a.positions, c.positions)


def test_relaxation_makes_spacing_uniform():
    rng = np.random.default_rng(0)
    x0 = random_points_on_sphere(300, rng)
    x, info = relax_on_sphere(x0)
    assert np.allclose(np.linalg.norm(x, axis=1), 1.0, atol=1e-12)
    assert info.max_tangential_force <= 1e-6
    # nearest-neighbour distances become narrow around the LJ minimum (ideal spacing)
    from scipy.spatial import cKDTree

    d0 = cKDTree(x0).query(x0, k=2)[0][:, 1]
    d = cKDTree(x).query(x, k=2)[0][:, 1]
    a = ideal_spacing(300)
    assert d.std() < 0.3 * d0.std()
    assert abs(np.median(d) / a - 1) < 0.1


@pytest.mark.parametrize("n,seed,match", [(3, 0, "n must be >= 4"), (10, -1, "seed"),
                                          (10.0, 1, "n must be an integer"),
                                          (10, 1.5, "seed must be an integer")])
def test_bad_amorphous_input(n, seed, match):
    with pytest.raises(ValueError, match=match):
        amorphous(n, seed)


@pytest.mark.skipif(platform.machine() != "x86_64", reason="OpenBLAS x86 kernel names")
def test_the_build_names_the_blas_kernels_it_ran_on():
    """A build's record names the kernels OpenBLAS dispatched to, which the amorphous
    relaxation's round-off depends on (RESULTS.md section aa): forced to another kernel
    with ``OPENBLAS_CORETYPE`` before the library loads, the record says that one."""
    code = ("import json; from springflow.mesh import amorphous; "
            "from springflow.provenance import linear_algebra; amorphous(30, 1); "
            "print(json.dumps(linear_algebra()))")
    out = {}
    for core in ("Sandybridge", "Nehalem"):
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              env={**os.environ, "OPENBLAS_CORETYPE": core}, timeout=300)
        assert proc.returncode == 0, proc.stderr[-2000:]
        out[core] = json.loads(proc.stdout.splitlines()[-1])
    if not any(lib["api"] == "openblas" for lib in out["Nehalem"]):
        pytest.skip("numpy and scipy are not linked to OpenBLAS here")
    for core, libs in out.items():
        assert libs and all("/" not in lib["library"] for lib in libs)  # no machine path
        assert {lib["architecture"] for lib in libs if lib["api"] == "openblas"} == {core}
