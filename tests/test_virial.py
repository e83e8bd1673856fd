"""The virial identity <K'>/<E_P - E_min> = 1 + A + B on cases with a known answer: the
LAMMPS observables against direct sums over the dumped positions and velocities of a
prestressed network (the E_min form), and a stress-free network whose residual is the
integration error, shrinking as dt^2."""

import numpy as np
import pytest
from scipy.integrate import simpson
from scipy.optimize import minimize

from springflow.analysis.virial import centre_of_mass_frame, virial_terms
from springflow.dynamics import build_ensemble
from springflow.lammps.outputs import read_ave_time_vector
from springflow.mesh import regular
from springflow.simulate import run_nve

pytestmark = pytest.mark.lammps

REST = (1.0, 2.5)
"""Rest lengths of the two bond types of the prestressed icosahedron (k0 = 1 both)."""


def _energy(x, bonds, l0):
    x = x.reshape(-1, 3)
    d = x[bonds[:, 1]] - x[bonds[:, 0]]
    length = np.linalg.norm(d, axis=1)
    dl = length - l0
    grad = np.zeros_like(x)
    g = (dl / length)[:, None] * d
    np.add.at(grad, bonds[:, 1], g)
    np.add.at(grad, bonds[:, 0], -g)
    return 0.5 * float(dl @ dl), grad.ravel()


@pytest.fixture(scope="module")
def prestressed():
    """An icosahedron with one spring of rest length 2.5 l0 (the others l0): longer than
    the two other sides of either triangle it borders, so no shape has every spring at
    rest length (any other lengths near l0 would be realized: the icosahedron is
    isostatic) and its minimum stores E_min > 0."""
    m = regular(1, 0)
    b = np.asarray(m.bonds)
    types = np.ones(len(b), dtype=int)
    types[0] = 2
    l0 = np.array(REST)[types - 1]
    res = minimize(_energy, m.positions.ravel(), args=(b, l0), jac=True, method="BFGS",
                   options={"gtol": 1e-13, "maxiter": 20000})
    x = res.x.reshape(-1, 3)
    e_min, grad = _energy(res.x, b, l0)
    assert e_min > 1e-3 and np.abs(grad).max() < 1e-8  # W = sum r.F ~ 1e-8 at the minimum
    return x, b, types, l0, e_min


def _dump(path) -> dict[int, np.ndarray]:
    """{step: (N, columns after id mol type) sorted by id} of a LAMMPS text dump, parsed
    directly (no reader that might shift the box origin)."""
    out, lines = {}, open(path).read().splitlines()
    i = 0
    while i < len(lines):
        step, n = int(lines[i + 1]), int(lines[i + 3])
        rows = np.array([ln.split() for ln in lines[i + 9:i + 9 + n]], float)
        out[step] = rows[np.argsort(rows[:, 0])][:, 3:]
        i += 9 + n
    return out


def test_the_virial_observables_are_the_direct_sums(prestressed, tmp_path):
    """W, sum m r.v, the centre of mass and its velocity per replica, as LAMMPS writes them,
    against sums over the positions and velocities of the dumps at the same steps; the
    mean-extension term from W against l0-weighted bond sums with the relaxed strains
    dl0 (the E_min form: E_min > 0 here)."""
    x, b, types, l0, e_min = prestressed
    R = 2
    ens = build_ensemble(x, b, {"kind": "uniform", "gamma": 0.2}, replicas=R, seed=3)
    res = run_nve(ens, dt=0.005, steps=4000, workdir=tmp_path, observables={
        "energies": 20, "frames": 20, "velocities": 20}, k0=np.ones(2), l0=np.array(REST),
        bond_types=np.tile(types, R), minimum_energy=e_min)
    steps, vir = read_ave_time_vector(res.files["virial"])
    _, en = read_ave_time_vector(res.files["energies"])
    mol = np.asarray(ens.molecules) - 1
    eb = np.asarray(ens.bonds)
    l0e = np.tile(l0, R)
    d0 = np.linalg.norm(x[b[:, 1]] - x[b[:, 0]], axis=1) - l0  # relaxed strains dl0
    frames, vels = _dump(res.files["frames"]), _dump(res.files["velocities"])
    ext_num, ext_den = [], []
    for k, step in enumerate(steps):
        r, v = frames[step], vels[step][:, 3:6]
        d = r[eb[:, 1]] - r[eb[:, 0]]
        length = np.linalg.norm(d, axis=1)
        dl = length - l0e
        W = np.bincount(mol[eb[:, 0]], weights=dl * length, minlength=R)
        np.testing.assert_allclose(vir[k, :, 0], W, rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(vir[k, :, 1], np.bincount(mol, weights=(r * v).sum(1)),
                                   rtol=1e-5, atol=1e-6)
        for c in range(3):
            np.testing.assert_allclose(vir[k, :, 2 + c],
                                       np.bincount(mol, weights=r[:, c]) / 12, atol=1e-6)
            np.testing.assert_allclose(vir[k, :, 5 + c],
                                       np.bincount(mol, weights=v[:, c]) / 12, atol=1e-6)
        ext_num.append(np.bincount(mol[eb[:, 0]], weights=l0e * (dl - np.tile(d0, R)),
                                   minlength=R))
        ext_den.append(np.bincount(mol[eb[:, 0]], weights=dl ** 2 - np.tile(d0, R) ** 2,
                                   minlength=R))
    t = steps * 0.005
    vt = virial_terms(t, en[:, :, 0], en[:, :, 1], vir[:, :, 0], vir[:, :, 1],
                      vir[:, :, 2:5], vir[:, :, 5:8], 12.0, e_min, 0.0)
    direct = (simpson(np.array(ext_num), x=t, axis=0) /
              simpson(np.array(ext_den), x=t, axis=0))  # the time averages, as the identity
    np.testing.assert_allclose(vt.extension, direct, rtol=1e-4)
    # without E_min (the raw form) the split is another one: the E_min form is the one used
    raw = virial_terms(t, en[:, :, 0], en[:, :, 1], vir[:, :, 0], vir[:, :, 1],
                       vir[:, :, 2:5], vir[:, :, 5:8], 12.0, 0.0, 0.0)
    assert np.all(np.abs(raw.extension - direct) > 1e-2)
    assert np.all(np.abs(vt.residual) < 1e-3)


def test_the_identity_residual_is_the_integration_error(tmp_path):
    """A stress-free icosahedron from one start at dt and dt/2, sampled at the same times
    (every step at dt): the residual is the integration error, about 4 times smaller at
    dt/2, and far below 1e-3."""
    m = regular(1, 0)
    ens = build_ensemble(m.positions, m.bonds, {"kind": "uniform", "gamma": 0.05},
                         replicas=2, seed=5)
    out = {}
    for dt, every in ((0.02, 1), (0.01, 2)):
        res = run_nve(ens, dt=dt, steps=int(round(100 / dt)), workdir=tmp_path / f"{dt}",
                      observables={"energies": every})
        s, vir = read_ave_time_vector(res.files["virial"])
        _, en = read_ave_time_vector(res.files["energies"])
        out[dt] = virial_terms(s * dt, en[:, :, 0], en[:, :, 1], vir[:, :, 0],
                               vir[:, :, 1], vir[:, :, 2:5], vir[:, :, 5:8], 12.0, 0.0, 5.0)
    a, b = np.abs(out[0.02].residual), np.abs(out[0.01].residual)
    assert np.all(a < 1e-3) and np.all(b < a)
    assert np.all((a / b > 3.0) & (a / b < 5.5)), a / b


def test_centre_of_mass_frame_removes_the_drift():
    """K' and G of a rigidly translating pair: the drift carries all of E_K and r.v."""
    ek = np.array([[1.0]])
    vcm = np.array([[[1.0, 0.0, 0.0]]])
    com = np.array([[[2.0, 0.0, 0.0]]])
    kp, g = centre_of_mass_frame(ek, np.array([[4.0]]), com, vcm, 2.0)
    assert kp[0, 0] == pytest.approx(0.0) and g[0, 0] == pytest.approx(0.0)


def test_a_scene_writes_the_virial_observables_only_where_a_product_reads_them(root):
    """The energy_ratio series and window scenes write virial.txt (declared as the job's
    output, the job told so); a spectra scene, or any scene once energy_ratio is off, not."""
    import copy

    from snakemake.utils import validate

    from springflow import pipeline
    from springflow.config import merged_config

    cfg = merged_config(root / "config.yaml")
    validate(cfg, str(root / "workflow/schemas/config.schema.yaml"))
    from springflow.scenes import scene_cases

    for scene, writes in (("energy_ratio", True), ("energy_ratio_long", True),
                          ("spectra", False), ("spectra_table", False), ("strain_law", False)):
        assert pipeline.writes_virial(cfg, scene) is writes, scene
        assert ("virial_txt" in pipeline.outputs_of("nve", cfg, scene)) is writes, scene
        w = {"network": "regular_p7_q0", "case": next(iter(scene_cases(cfg["scenes"][scene])))}
        params = pipeline.stage_params("nve", cfg, scene=scene, **w)
        # named only when off: the runs that write them keep their identities
        assert ("virial" in params) is not writes and params.get("virial", True) is writes
    for scene in ("crumpling", "speeds", "energy_paper_dt"):  # no energies: nothing named
        case = next(iter(scene_cases(cfg["scenes"][scene])))
        params = pipeline.stage_params("nve", cfg, scene=scene, network="regular_p7_q0",
                                       case=case)
        assert "virial" not in params and not pipeline.writes_virial(cfg, scene), scene
    off = copy.deepcopy(cfg)
    off.pop("energy_ratio")
    assert not pipeline.writes_virial(off, "energy_ratio")
    assert "virial_txt" not in pipeline.outputs_of("nve", off, "energy_ratio")


@pytest.mark.parametrize("overlay", [None, ".test/config.yaml", "config.paper.yaml"])
def test_the_virial_readers_are_the_scenes_energy_ratio_reads_the_identity_of(root, overlay):
    """VIRIAL_READERS names exactly energy_ratio's series and window scenes (the runs
    its ratio_case reads the virial of), on the shipped configs."""
    from snakemake.utils import validate

    from springflow.config import merged_config
    from springflow.defaults import section
    from springflow.lammps.observables import virial_scenes
    from springflow.products.energy_ratio import series_scenes

    cfg = merged_config(root / "config.yaml", *([root / overlay] if overlay else []))
    validate(cfg, str(root / "workflow/schemas/config.schema.yaml"))
    window = section("energy_ratio", cfg)["window_scene"]
    assert virial_scenes(cfg) == {*series_scenes(cfg), *([window] if window else [])}
