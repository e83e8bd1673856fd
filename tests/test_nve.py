import numpy as np
import pytest

from springflow.dynamics import build_ensemble
from springflow.lammps.outputs import read_ave_time_vector
from springflow.lammps.runner import LammpsError
from springflow.mesh import regular
from springflow.relax import relax
from springflow.simulate import EnergyConservationError, run_nve
from springflow.trajectory import iter_velocities, open_universe

pytestmark = pytest.mark.lammps


@pytest.fixture(scope="module")
def relaxed(tmp_path_factory):
    m = regular(3, 1)
    r = relax(m, workdir=tmp_path_factory.mktemp("relax"))
    assert r.reached
    return m, r.positions


def test_ensemble_equals_single_replica_runs(tmp_path, relaxed):
    m, x = relaxed
    d = {"kind": "uniform", "gamma": 0.1}
    ens = build_ensemble(x, m.bonds, d, replicas=3, seed=11)
    big = run_nve(ens, dt=0.01, steps=2000, workdir=tmp_path / "ens",
                  observables={"energies": 10, "rg": 50})
    _, eb = read_ave_time_vector(big.files["energies"])
    _, gb = read_ave_time_vector(big.files["rg"])
    for k in range(3):
        one = build_ensemble(x, m.bonds, d, replicas=1, seed=11, first_replica=k)
        res = run_nve(one, dt=0.01, steps=2000, workdir=tmp_path / f"one{k}",
                      observables={"energies": 10, "rg": 50})
        _, e1 = read_ave_time_vector(res.files["energies"])
        _, g1 = read_ave_time_vector(res.files["rg"])
        # equal to printed precision (%.16e): the replicas never interact
        np.testing.assert_allclose(eb[:, k], e1[:, 0], rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(gb[:, k], g1[:, 0], rtol=1e-13)


def test_energy_conserved_and_only_requested_outputs(tmp_path, relaxed):
    m, x = relaxed
    ens = build_ensemble(x, m.bonds, {"kind": "uniform", "gamma": 0.1}, replicas=2, seed=1)
    res = run_nve(ens, dt=0.01, steps=3000, workdir=tmp_path, observables={"energies": 10},
                  energy_tolerance=1e-4)
    # velocity-Verlet: bounded error of order dt^2
    assert 0 < res.max_rel_energy_error < 1e-4
    assert set(res.files) == {"energies", "virial"}  # the virial observables ride on it
    produced = {p.name for p in tmp_path.iterdir()}
    assert not produced & {"velocities.dump", "frames.dump", "rg.txt"}
    log = (tmp_path / "nve.log").read_text()
    executed = [ln for ln in log.splitlines() if ln.split()[:1] in (["compute"], ["dump"],
                                                                      ["fix"])]
    assert not any("gyration/chunk" in ln or ln.startswith("dump") for ln in executed)
    assert any("reduce/chunk" in ln for ln in executed)
    # progress: simulated time against its total in the thermo output
    assert "v_t_total" in log and "v_progress" in log


def test_energy_tolerance_failure_names_dt(tmp_path, relaxed):
    m, x = relaxed
    ens = build_ensemble(x, m.bonds, {"kind": "uniform", "gamma": 0.1}, replicas=1, seed=1)
    with pytest.raises(EnergyConservationError, match=r"dt = 0.05.*relative energy error|"
                                                      r"relative energy error.*dt = 0.05"):
        run_nve(ens, dt=0.05, steps=400, workdir=tmp_path, observables={"energies": 10},
                energy_tolerance=1e-7, label="test")


def test_blow_up_is_a_failure(tmp_path, relaxed):
    m, x = relaxed
    ens = build_ensemble(x, m.bonds, {"kind": "uniform", "gamma": 0.1}, replicas=1, seed=1)
    # dt far beyond the velocity-Verlet limit 2/omega_max (about 0.8 tau0)
    with pytest.raises(LammpsError, match="nan.*blew up"):
        run_nve(ens, dt=2.0, steps=200, workdir=tmp_path, observables={"energies": 1},
                energy_tolerance=1e-3)
    # below the limit but too large a dt: runs, and is caught by the energy budget
    with pytest.raises(EnergyConservationError, match="exceeds the tolerance"):
        run_nve(ens, dt=0.5, steps=200, workdir=tmp_path, observables={"energies": 1},
                energy_tolerance=1e-3)


def test_mdanalysis_reads_velocity_dump(tmp_path, relaxed):
    m, x = relaxed
    ens = build_ensemble(x, m.bonds, {"kind": "uniform", "gamma": 0.1}, replicas=2, seed=3)
    res = run_nve(ens, dt=0.01, steps=500, workdir=tmp_path, observables={"velocities": 100,
                                                                          "frames": 250})
    frames = list(iter_velocities(res.data, res.files["velocities"], dt=0.01))
    assert [round(t, 9) for t, _, _ in frames] == [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    t0, mol, v0 = frames[0]
    np.testing.assert_allclose(v0, ens.velocities, atol=1e-9)
    assert set(mol) == {1, 2}
    u = open_universe(res.data, res.files["frames"], dt=0.01)
    assert len(u.trajectory) == 3 and len(u.bonds) == len(ens.bonds)


def test_log_spaced_velocity_dump_is_dense_early(tmp_path, relaxed):
    m, x = relaxed
    ens = build_ensemble(x, m.bonds, {"kind": "uniform", "gamma": 0.1}, replicas=1, seed=3)
    res = run_nve(ens, dt=0.01, steps=1000, workdir=tmp_path, observables={"velocities": 1},
                  velocity_log_per_decade=4)
    times = [t for t, _, _ in iter_velocities(res.data, res.files["velocities"], dt=0.01)]
    assert times[0] == 0.0 and times[-1] == pytest.approx(10.0)
    gaps = np.diff(times)
    assert gaps[0] < gaps[-1] / 10


def test_truncated_outputs_detected(tmp_path, relaxed):
    m, x = relaxed
    ens = build_ensemble(x, m.bonds, {"kind": "uniform", "gamma": 0.1}, replicas=2, seed=3)
    res = run_nve(ens, dt=0.01, steps=200, workdir=tmp_path, observables={"energies": 10,
                                                                          "velocities": 100})
    p = tmp_path / "energies.txt"
    lines = p.read_text().splitlines()
    p.write_text("\n".join(lines[:-1]) + "\n")
    with pytest.raises(ValueError, match="truncated"):
        read_ave_time_vector(p)
    d = tmp_path / "velocities.dump"
    text = d.read_text()
    d.write_text(text[: len(text) - 300])
    with pytest.raises(ValueError, match="truncated or corrupt"):
        list(iter_velocities(res.data, d, dt=0.01))


def test_retired_replicas_leave_every_other_trajectory_unchanged(tmp_path, relaxed):
    """Retirement (lammps_inputs/in.retire) changes nothing before a replica's own
    retirement: per-replica R_g and energies equal those of the run without it, to
    round-off; a retired replica's bonds are gone (E_P = 0), its atoms frozen, and it is
    retired within one segment of crossing the threshold."""
    from springflow.dynamics.retirement import mask_retired

    m, x = relaxed
    R = float(np.sqrt(np.mean(np.sum((x - x.mean(0)) ** 2, axis=1))))
    ens = build_ensemble(x, m.bonds, {"kind": "uniform", "gamma": 0.25}, replicas=6, seed=3)
    obs = {"energies": 20, "rg": 20, "frames": 200}
    kw = dict(dt=0.02, steps=20000, observables=obs, halt_rg=0.5 * R)
    plain = run_nve(ens, workdir=tmp_path / "plain", **kw)
    ret = run_nve(ens, workdir=tmp_path / "retire", retire_rg=0.5 * R, segment_steps=200, **kw)
    at = ret.retired_at_step
    assert all(s is not None for s in at) and len(set(at)) >= 2, at
    sp, gp = read_ave_time_vector(plain.files["rg"])
    sr, gr = read_ave_time_vector(ret.files["rg"])
    _, ep = read_ave_time_vector(plain.files["energies"])
    _, er = read_ave_time_vector(ret.files["energies"])
    for r, s in enumerate(at):
        upto = sr <= s
        np.testing.assert_array_equal(sp[: upto.sum()], sr[upto])
        np.testing.assert_allclose(gr[upto, r], gp[: upto.sum(), r], rtol=1e-13, atol=0)
        np.testing.assert_allclose(er[upto, r], ep[: upto.sum(), r], rtol=1e-13, atol=1e-15)
        after = sr > s
        assert np.all(er[after, r] == 0.0)  # E_K and E_P: velocities zeroed, bonds deleted
        crossed = sr[np.argmax(gr[:, r, 0] < 0.5 * R)]
        assert 0 <= s - crossed < 200
    masked = mask_retired(sr, gr, at)
    assert np.isnan(masked[sr > max(at)]).all() and not np.isnan(masked[0]).any()
    # the frames (read from the dump text) keep every atom; a retired replica's atoms
    # no longer move
    frames, lines = [], open(ret.files["frames"]).read().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            n = int(lines[i + 3])
            rows = np.array([r.split() for r in lines[i + 9:i + 9 + n]], float)
            frames.append((int(lines[i + 1]), rows))
    assert all(len(p) == len(ens.positions) for _, p in frames)
    first = min(at)
    mine = [p[p[:, 1] == at.index(first) + 1][:, 3:] for s, p in frames if s > first]
    assert len(mine) >= 2 and all(np.array_equal(mine[0], q) for q in mine[1:])
    assert ret.max_rel_energy_error < 1e-3 and ret.halted
    assert ret.loop_seconds > 0


def test_retirement_records_are_checked_against_the_log():
    """The retirements inferred from the R_g file must be those LAMMPS printed; without
    any retirement the segment energy error is the whole-run one."""
    from springflow.analysis.energy import relative_energy_error
    from springflow.dynamics import retirement as rt

    steps = np.array([0, 100, 200, 300])
    rg = np.array([[2.0, 2.0], [1.0, 2.0], [0.5, 1.5], [0.4, 0.9]])
    log = "SPRINGFLOW_RETIRE step 200 atoms 10\nSPRINGFLOW_RETIRE step 300 atoms 10\n"
    assert rt.retirement_steps(steps, rg, 1.0, [200, 300], np.array([10, 10]), log) \
        == [200, 300]
    with pytest.raises(ValueError, match="LAMMPS printed"):
        rt.retirement_steps(steps, rg, 1.0, [200, 300], np.array([10, 12]), log)
    E = np.array([5.0, 5.01, 4.99])
    blocks = [{"Step": np.array([0, 10, 20]), "TotEng": E}]
    assert rt.energy_error(blocks, [None, None], np.array([1.0, 2.0]), 1.0) == \
        pytest.approx(relative_energy_error(E, 2.0))
    # replica 0 (start energy 1 + minimum 1) retired at step 20: the next segment's total
    # is what replica 1 alone holds
    blocks.append({"Step": np.array([20, 30]), "TotEng": np.array([3.0, 3.02])})
    assert rt.energy_error(blocks, [20, None], np.array([1.0, 2.0]), 1.0) == \
        pytest.approx(0.02 / 2.0)
    assert rt.segment_steps(250, 100, 10000) == 300
    with pytest.raises(ValueError, match="rg observable"):
        rt.segment_steps(250, 0, 10000)
