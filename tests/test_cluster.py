"""The SLURM profile renders every job's submission resources (dry run, no cluster here)."""

import re

import pytest
import yaml
from conftest import snakemake

from springflow.costs import nve_minutes as estimated_minutes
from springflow.lammps.runner import mpi_launcher
from springflow.networks import size as network_size

pytestmark = pytest.mark.workflow


def test_slurm_dry_run_renders_resources(tmp_path, root):
    cfg = {"networks": {"r20": {"kind": "regular", "p": 2, "q": 0}},
           "relaxation": {"dl_c": 1e-8}, "shapes": {"networks": ["r20"]},
           "lammps": {"nprocs": 2},
           "scenes": {"s": {"networks": ["r20"], "disturbance": {"kind": "uniform",
                                                                  "gamma": [0.1]},
                            "replicas": 4, "duration": 1000.0, "dt": 0.01,
                            "energy_tolerance": 1e-3, "observables": {"energies": 1.0}}},
           "energy_ratio": {"series_scene": "s", "strain_scenes": ["s"]}}
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(cfg))
    proc = snakemake(tmp_path, root, "-n", profile=root / "profiles/slurm")
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout + proc.stderr
    nve = re.search(r"rule nve_s:.*?resources: ([^\n]+)", out, re.S)
    assert nve, out[-2000:]
    res = dict(kv.split("=", 1) for kv in nve.group(1).split(", "))
    assert res["tasks"] == "2"
    assert int(res["runtime"]) == estimated_minutes(42, 4, 100000)
    assert "slurm_partition" in res and int(res["mem_mb"]) > 0


def test_size_and_runtime_estimates(monkeypatch):
    assert network_size({"kind": "regular", "p": 7, "q": 3}) == 792
    assert network_size({"kind": "amorphous", "n": 100, "seed": 1}) == 100
    assert estimated_minutes(1000, 60, 150000) > estimated_minutes(1000, 1, 150000)
    monkeypatch.setenv("SLURM_JOB_ID", "1")
    monkeypatch.setenv("SPRINGFLOW_MPI_LAUNCHER", "srun --mpi=pmi2")
    assert mpi_launcher(4) == ["srun", "--mpi=pmi2", "-n", "4"]


def test_the_scenes_of_the_longest_jobs_get_the_highest_priority():
    """10 per decade of the largest job's atom-steps, 0 at or below a million."""
    from springflow.costs import nve_priority

    assert nve_priority(10, 1, 1000) == 0 and nve_priority(1000, 10, 100) == 0
    assert nve_priority(1000, 10, 1000) == 10 and nve_priority(1000, 100, 1000) == 20
    assert nve_priority(792, 60, 100000) > nve_priority(792, 4, 100000)
