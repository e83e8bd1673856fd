"""Failure injection, interruption and determinism."""

import json
import signal
import subprocess
import time

import numpy as np
import pytest
import yaml
from conftest import snakemake_cmd

from springflow.dynamics import build_ensemble
from springflow.lammps.datafile import write_data
from springflow.lammps.outputs import read_ave_time_vector
from springflow.lammps.runner import LammpsError, run_lammps
from springflow.mesh import amorphous, regular
from springflow.simulate import run_nve

pytestmark = pytest.mark.lammps


def _run_script(tmp_path, body: str, **kwargs):
    """Run a LAMMPS script of in.setup plus ``body`` on a small network."""
    m = regular(2, 0)
    data = write_data(tmp_path / "n.data", m.positions, m.bonds)
    script = tmp_path / "in.test"
    script.write_text("include ${inputs}/in.setup\n" + body)
    return run_lammps(script, {"data": data, "comm_cutoff": 10}, tmp_path / "t.log",
                      cwd=tmp_path, **kwargs)


def test_killed_lammps_run_is_a_failure_naming_the_signal(tmp_path):
    with pytest.raises(LammpsError, match="signal 9"):
        _run_script(tmp_path, 'shell "kill -KILL $PPID"\nrun 10\n')


def test_timeout_kills_and_reports(tmp_path):
    with pytest.raises(LammpsError, match="timeout"):
        _run_script(tmp_path, "fix 1 all nve\nrun 100000000\n", timeout=2)


def test_same_seed_same_numbers_different_seed_different(tmp_path):
    a, b = amorphous(60, 9), amorphous(60, 9)
    pa = write_data(tmp_path / "a.data", a.positions, a.bonds)
    pb = write_data(tmp_path / "b.data", b.positions, b.bonds)
    assert pa.read_bytes() == pb.read_bytes()
    m = regular(2, 1)
    out = []
    for k, seed in enumerate((4, 4, 5)):
        ens = build_ensemble(m.positions, m.bonds, {"kind": "uniform", "gamma": 0.1}, 2, seed)
        res = run_nve(ens, dt=0.01, steps=500, workdir=tmp_path / f"r{k}",
                      observables={"energies": 10})
        out.append(read_ave_time_vector(res.files["energies"])[1])
    np.testing.assert_array_equal(out[0], out[1])  # bitwise, one MPI rank
    assert not np.allclose(out[0], out[2])


def _numbers(d):
    """A product JSON without run-time measurements and paths (which differ between runs)."""
    volatile = {"wall_seconds", "loop_seconds", "atom_steps_per_second", "workdir", "runs",
                "run", "log", "data", "lammps_command", "minimized_data", "files",
                "provenance"}
    if isinstance(d, dict):
        return {k: _numbers(v) for k, v in d.items() if k not in volatile}
    if isinstance(d, list):
        return [_numbers(v) for v in d]
    return d


CFG = {
    "networks": {"ico": {"kind": "regular", "p": 1, "q": 0},
                 "r20": {"kind": "regular", "p": 2, "q": 0}},
    "relaxation": {"dl_c": 1e-10},
    "shapes": {"networks": ["ico", "r20"]},
    "scenes": {"ratio": {"networks": ["ico", "r20"],
                         "disturbance": {"kind": "uniform", "gamma": [0.05, 0.1, 0.15]},
                         "replicas": 2, "duration": 100.0, "dt": 0.01,
                         "energy_tolerance": 1e-3, "observables": {"energies": 0.1}}},
    "energy_ratio": {"series_scene": "ratio", "strain_scenes": ["ratio"], "late_time": 20.0,
                     "blocks": 4},
}


@pytest.mark.workflow
def test_interrupted_workflow_finishes_identically(tmp_path, root):
    runs = {}
    for name in ("straight", "interrupted"):
        work = tmp_path / name
        work.mkdir()
        (work / "config.yaml").write_text(yaml.safe_dump(CFG))
        cmd = snakemake_cmd(work, root)
        if name == "interrupted":
            # SIGINT at its default in the child: a test run started in the background by a
            # non-interactive shell inherits SIGINT ignored, and Snakemake would never stop
            proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                    preexec_fn=lambda: signal.signal(signal.SIGINT,
                                                                     signal.SIG_DFL))
            deadline = time.time() + 120
            # interrupt once the first dynamics job has finished and others are running
            while time.time() < deadline and not list(work.glob("results/ratio/*/*/run.json")):
                time.sleep(0.2)
            # Ctrl-C, pressed again until Snakemake stops (a single SIGINT that lands while
            # it finishes a job was seen to be ignored under load in CI)
            for _ in range(120):
                proc.send_signal(signal.SIGINT)
                try:
                    proc.wait(timeout=1)
                    break
                except subprocess.TimeoutExpired:
                    continue
            assert not (work / "results/figures/energy_ratio.json").exists()
        done = subprocess.run(cmd, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr[-2000:]
        runs[name] = {p: _numbers(json.loads((work / "results/figures" / p).read_text()))
                      for p in ("shapes.json", "energy_ratio.json")}
    assert runs["straight"] == runs["interrupted"]
