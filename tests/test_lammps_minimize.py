import re
from pathlib import Path

import numpy as np
import pytest

from springflow.analysis.shape import (
    angle_deficits,
    bond_strain,
    out_of_plane,
    residual_force_max,
    spring_energy,
)
from springflow.lammps.runner import LammpsError, LammpsNotFound, find_lmp, run_lammps
from springflow.mesh import amorphous, coordination, regular
from springflow.relax import RelaxStrategy, minimize, relax

pytestmark = pytest.mark.lammps


@pytest.mark.parametrize("style", ["cg", "fire"])
def test_minimize_reaches_criterion_on_the_bonds(tmp_path, style):
    m = regular(2, 1)
    res = minimize(m.positions, m.bonds, dl_c=1e-8, style=style, workdir=tmp_path)
    assert res.stop.startswith("fix halt")
    dl = np.abs(bond_strain(res.positions, m.bonds))
    # measured on the springs of the written file, independently of LAMMPS's own number
    assert dl.max() < 1e-8
    assert dl.max() == pytest.approx(res.max_dl, rel=1e-6)
    assert spring_energy(res.positions, m.bonds) == pytest.approx(res.energy, rel=1e-6, abs=1e-25)
    assert res.lammps_version != "unknown"


def test_net_force_stop_checked_on_the_written_positions(tmp_path):
    """criterion="net_force" stops when the largest net force on a particle over k0 is below
    dl_c: measured from the written file's springs (independently of LAMMPS), the largest
    net force is below dl_c and equals LAMMPS's number, while the largest spring
    deformation, which that stop does not bound, is recorded beside it."""
    m = regular(2, 1)
    x = m.positions * 1.02
    res = minimize(x, m.bonds, dl_c=1e-6, style="cg", workdir=tmp_path, criterion="net_force")
    assert res.stop == "fix halt: max|F_i|/k0 < dl_c"
    f = residual_force_max(res.positions, m.bonds)
    assert f < 1e-6 and f == pytest.approx(res.max_force, rel=1e-6)
    assert res.max_dl == pytest.approx(np.abs(bond_strain(res.positions, m.bonds)).max(),
                                       rel=1e-6)
    with pytest.raises(ValueError, match="criterion must be one of"):
        minimize(x, m.bonds, dl_c=1e-6, workdir=tmp_path / "bad", criterion="force")


def test_a_network_that_cannot_be_stress_free_stops_when_force_free(tmp_path):
    """force_free_below stops a minimization that cannot reach dl_c (an amorphous network:
    its springs cannot all be at rest length) once the largest net force, measured from the
    written file's springs, is below it: far sooner than maxiter, at the energy and spring
    deformation of the full run to rounding level, and the stop says which halt fired."""
    m = amorphous(400, seed=1)
    full = minimize(m.positions, m.bonds, dl_c=1e-10, maxiter=20000, workdir=tmp_path / "a")
    # cannot be stress-free: CG goes on until its line search fails (8400 iterations here)
    assert full.max_dl > 1e-4 and not full.stop.startswith("fix halt")
    res = minimize(m.positions, m.bonds, dl_c=1e-10, maxiter=20000, workdir=tmp_path / "b",
                   force_free_below=1e-12)
    assert res.stop == "fix halt: max|F_i|/k0 < force_free_below (force-free)"
    assert res.iterations < full.iterations / 3
    assert residual_force_max(res.positions, m.bonds) < 1e-12
    assert spring_energy(res.positions, m.bonds) == pytest.approx(full.energy, rel=1e-12)
    assert np.abs(bond_strain(res.positions, m.bonds)).max() == pytest.approx(full.max_dl,
                                                                            rel=1e-9)
    # a network that reaches dl_c first stops on dl_c, as without the option
    r = regular(2, 1)
    ok = minimize(r.positions, r.bonds, dl_c=1e-8, workdir=tmp_path / "c",
                  force_free_below=1e-14)
    assert ok.stop == "fix halt: max|l - l0| < dl_c"
    with pytest.raises(ValueError, match="force_free_below must be a positive number"):
        minimize(r.positions, r.bonds, dl_c=1e-8, workdir=tmp_path / "d",
                 force_free_below=-1.0)


def test_steepest_descent_available(tmp_path):
    m = regular(1, 1)
    res = minimize(m.positions, m.bonds, dl_c=1e-5, style="sd", workdir=tmp_path)
    assert res.max_dl < 1e-5


def test_unmet_criterion_is_reported_not_hidden(tmp_path):
    m = regular(3, 0)
    res = minimize(m.positions, m.bonds, dl_c=1e-12, style="sd", maxiter=20, workdir=tmp_path)
    assert res.max_dl > 1e-12
    assert not res.stop.startswith("fix halt")
    out = relax(m, RelaxStrategy(dl_c=1e-12, minimizer="sd", polish=None, maxiter=20),
                tmp_path / "r")
    assert not out.reached and out.max_dl > 1e-12


def test_relax_regular_stress_free_with_disclination_curvature(tmp_path):
    m = regular(3, 1)
    out = relax(m, RelaxStrategy(dl_c=1e-10), tmp_path)
    assert out.reached
    x = out.positions
    assert np.abs(bond_strain(x, m.bonds)).max() < 1e-9
    z = coordination(m.bonds, m.V)
    K = angle_deficits(x, m.triangles)
    # Gauss-Bonnet holds for any closed polyhedron; stress-free equilateral triangles
    # put pi/3 exactly at each five-fold vertex and zero at each six-fold one
    assert K.sum() == pytest.approx(4 * np.pi, abs=1e-9)
    np.testing.assert_allclose(K[z == 5], np.pi / 3, atol=1e-7)
    np.testing.assert_allclose(K[z == 6], 0.0, atol=1e-7)
    oop = out_of_plane(x, np.flatnonzero(z == 5))
    assert oop.distance.shape == (m.V,) and oop.max >= oop.mean >= 0


def test_relax_amorphous_small(tmp_path):
    m = amorphous(40, 3)
    out = relax(m, RelaxStrategy(dl_c=1e-10, starts=4, anneal_steps=2000), tmp_path)
    assert out.attempts[0]["start"] == "built"
    assert out.max_dl == min(a["max_dl"] for a in out.attempts if "max_dl" in a)
    assert np.abs(bond_strain(out.positions, m.bonds)).max() == pytest.approx(out.max_dl,
                                                                              rel=1e-6)


def test_lammps_error_is_quoted(tmp_path):
    script = tmp_path / "in.bad"
    script.write_text("units lj\nthis_is_not_a_command 1 2\n")
    with pytest.raises(LammpsError, match=r"ERROR.*this_is_not_a_command"):
        run_lammps(script, {}, tmp_path / "bad.log", cwd=tmp_path)
    assert (tmp_path / "bad.log").is_file()  # the log is kept


def test_missing_data_file_is_quoted(tmp_path):
    with pytest.raises(LammpsError, match="ERROR"):
        run_lammps("in.minimize", {"data": tmp_path / "nope.data"}, tmp_path / "x.log",
                   cwd=tmp_path)


def test_missing_executable_named(clean_env):
    with pytest.raises(LammpsNotFound, match="no-such-lmp"):
        find_lmp("no-such-lmp")


def test_env_override(monkeypatch, lmp):
    monkeypatch.setenv("SPRINGFLOW_LMP", lmp[0])
    assert find_lmp() == [lmp[0]]
    monkeypatch.setenv("SPRINGFLOW_LMP", "/nonexistent/lmp")
    with pytest.raises(LammpsNotFound, match="SPRINGFLOW_LMP"):
        find_lmp()


@pytest.mark.parametrize("kwargs,match", [({"style": "newton"}, "minimizer"),
                                          ({"dl_c": 0.0}, "dl_c"), ({"maxiter": 0}, "maxiter")])
def test_minimize_bad_arguments(tmp_path, kwargs, match):
    m = regular(1, 0)
    args = {"dl_c": 1e-8, **kwargs}
    with pytest.raises(ValueError, match=match):
        minimize(m.positions, m.bonds, workdir=tmp_path, **args)


def test_multistart_cap_skips_extra_attempts(tmp_path):
    m = amorphous(60, 2)
    s = RelaxStrategy(dl_c=1e-14, starts=2, anneal_steps=200, maxiter=200, polish=None,
                      multistart_max_V=50)
    assert len(relax(m, s, tmp_path / "a").attempts) == 1


def test_wheel_binary_started_directly_matches_its_launcher(tmp_path, clean_env):
    """The compiled lmp started without the wheel's Python launcher gives the same run."""
    import shutil
    import sys
    from pathlib import Path

    from springflow.dynamics import build_ensemble
    from springflow.lammps.runner import wheel_binary
    from springflow.simulate import run_nve

    wheel = wheel_binary()
    launcher = Path(sys.executable).parent / "lmp"
    if wheel is None or not launcher.is_file():
        pytest.skip("the lammps wheel is not installed beside this Python")
    assert find_lmp() == [wheel[0]]
    m = regular(3, 1)
    ens = build_ensemble(m.positions, m.bonds, {"kind": "uniform", "gamma": 0.1}, 2, 3)
    runs = {}
    for name, exe, n in (("direct", None, 1), ("launcher", str(launcher), 1),
                         ("direct_np2", None, 2)):
        if n > 1 and shutil.which("mpiexec", path=str(launcher.parent)) is None:
            continue
        runs[name] = run_nve(ens, dt=0.01, steps=300, workdir=tmp_path / name,
                             observables={"energies": 10}, executable=exe, nprocs=n)
    assert runs["direct"].command[0] == wheel[0]
    np.testing.assert_array_equal(runs["direct"].etotal, runs["launcher"].etotal)
    if "direct_np2" in runs:  # MPI ranks: same physics to round-off
        np.testing.assert_allclose(runs["direct_np2"].etotal, runs["direct"].etotal,
                                   rtol=1e-12)


def test_relax_with_force_free_below_keeps_the_answer_for_less(tmp_path):
    """A relaxation with force_free_below reaches the shape of the one without it (an
    amorphous network, which cannot be stress-free: both force-free, the same spring
    energy and largest deformation to rounding level) in fewer iterations; the probe
    releases nothing either way. (Not every network: a soft one can stop while its shape
    still moves, benchmarks/RESULTS.md section u.)"""
    m = amorphous(400, seed=1)
    s = RelaxStrategy(dl_c=1e-10, minimizer="cg", polish="fire", maxiter=20000)
    full = relax(m, s, tmp_path / "a", on_unreached="ignore")
    fast = relax(m, RelaxStrategy(**{**s.__dict__, "force_free_below": 1e-13}),
                 tmp_path / "b", on_unreached="ignore")
    assert not full.reached and not fast.reached
    assert full.force_free and fast.force_free
    assert fast.iterations < full.iterations / 2
    assert fast.probe["iterations"] < full.probe["iterations"]
    assert spring_energy(fast.positions, m.bonds) == pytest.approx(
        spring_energy(full.positions, m.bonds), rel=1e-12)
    assert np.abs(bond_strain(fast.positions, m.bonds)).max() == pytest.approx(
        np.abs(bond_strain(full.positions, m.bonds)).max(), rel=1e-9)
    assert residual_force_max(fast.positions, m.bonds) < 1e-13
    with pytest.raises(ValueError, match="force_free_below must be > 0 or None"):
        RelaxStrategy(force_free_below=0.0)


def test_a_config_without_force_free_below_keeps_its_strategy_options():
    """The option has no default: a relaxation section without it gives the same options
    (so the same job identities) as before the option existed."""
    from springflow.stages.relaxation import relax_strategy

    strategy, opts, _ = relax_strategy({})
    assert "force_free_below" not in opts and strategy.force_free_below is None
    strategy, opts, _ = relax_strategy({"force_free_below": 1e-13})
    assert opts["force_free_below"] == 1e-13 and strategy.force_free_below == 1e-13


def test_the_force_free_stop_applies_only_to_the_networks_its_scope_admits():
    """force_free_kinds and force_free_min_V resolve per network: a network inside the
    scope is relaxed with the stop; one outside it (another kind, or fewer particles) gets
    the parameters, so the job identity, it had without the stop. The scope keys reach no
    relaxation unresolved."""
    from springflow import pipeline
    from springflow.stages.relaxation import relax_strategy

    plain = {"relaxation": {"dl_c": 1e-10}}
    scoped = {"relaxation": {"dl_c": 1e-10, "force_free_below": 1e-13,
                             "force_free_kinds": ["amorphous"], "force_free_min_V": 501}}
    for name, inside in (("amorphous_n800_s1", True), ("amorphous_n500_s1", False),
                         ("regular_p10_q0", False)):
        got = pipeline.stage_params("minimize", scoped, network=name)
        assert ("force_free_below" in got["relaxation"]) is inside, name
        assert not set(got["relaxation"]) & {"force_free_kinds", "force_free_min_V"}
        if not inside:
            assert got == pipeline.stage_params("minimize", plain, network=name)
    method = pipeline.stage_params("method", scoped, method="long_anneal", size="200")
    assert "force_free_below" not in method["relaxation"]
    with pytest.raises(ValueError, match="force_free_kinds"):
        relax_strategy(scoped["relaxation"])


def test_lammps_log_names_its_files_relative_to_the_run(tmp_path, monkeypatch):
    """LAMMPS echoes its commands into the log kept with the results: the run's files
    (``include``, ``read_data``, ``write_data``) appear there relative to its working
    directory, which is reached through a symbolic link here (``..`` is walked
    physically), and the minimization still reads and writes the right files."""
    from springflow.lammps.process import INPUTS_DIR
    from springflow.lammps.runner import relative_to_run

    real = tmp_path / "real" / "deep"
    real.mkdir(parents=True)
    (tmp_path / "link").symlink_to(real)
    monkeypatch.chdir(tmp_path)
    m = regular(2, 1)
    res = minimize(m.positions, m.bonds, dl_c=1e-8, style="cg", workdir=Path("link/run"))
    log = next((real / "run").glob("*.log")).read_text()
    assert "read_data" in log and "write_data" in log and "include" in log
    for absolute in (str(tmp_path), str(real)):
        assert absolute not in log
    # the package's scripts, outside this working directory, by a path that climbs to them
    assert not re.search(r"(?<![\w.])" + re.escape(str(INPUTS_DIR)), log)
    assert re.search(r"include\s+\.\./\S*lammps_inputs/in\.setup", log)
    assert np.abs(bond_strain(res.positions, m.bonds)).max() < 1e-8
    # the rule itself: only absolute paths change, a folder keeps its trailing slash
    assert relative_to_run(f"{real}/run/", real) == "run/"
    assert relative_to_run(real / "a.data", real / "run") == "../a.data"
    assert relative_to_run("1e-8", real) == "1e-8" and relative_to_run(3, real) == 3
