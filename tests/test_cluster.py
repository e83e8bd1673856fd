"""The SLURM profile renders every job's submission resources (dry run, no cluster here)."""

import importlib.util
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


def _groups(out: str) -> dict[str, list[str]]:
    """{group: rules of its jobs} of a dry run's group jobs."""
    blocks = re.split(r"\n(?=\[[A-Z][a-z]{2} )", out)
    found: dict[str, list[str]] = {}
    for block in blocks:
        m = re.search(r"Group job (\S+)", block)
        if m:
            found.setdefault(m.group(1), []).extend(re.findall(r"\n\s+rule (\S+):", block))
    return found


@pytest.mark.parametrize("nprocs", [1, 2])
def test_only_jobs_smaller_than_a_cluster_job_share_group_jobs(tmp_path, root, nprocs):
    """On the SLURM profile the builds and the NVE jobs of a scene whose every job is
    estimated under costs.CLUSTER_JOB_SECONDS share group jobs; a scene with one long job
    keeps a cluster job per job, and so does every NVE job on more than one rank."""
    from springflow.costs import CLUSTER_JOB_SECONDS, nve_seconds

    quick = {"networks": ["r20", "chiral"], "disturbance": {"kind": "uniform",
                                                            "gamma": [0.1]},
             "replicas": 2, "duration": 20.0, "dt": 0.02, "energy_tolerance": 1e-3,
             "observables": {"energies": 1.0}}
    # one of its two jobs is long: 4000 replicas of 42 particles for 50,000 steps
    long = {**quick, "replicas": 4000, "duration": 1000.0, "networks": ["r20"]}
    assert nve_seconds(72, 2, 1000) < CLUSTER_JOB_SECONDS < nve_seconds(42, 4000, 50000)
    cfg = {"networks": {"r20": {"kind": "regular", "p": 2, "q": 0},
                        "chiral": {"kind": "regular", "p": 2, "q": 1}},
           "relaxation": {"dl_c": 1e-8}, "shapes": {"networks": ["r20"]},
           "lammps": {"nprocs": nprocs}, "scenes": {"quick": quick, "long": long},
           "energy_ratio": {"series_scene": "quick", "strain_scenes": ["quick", "long"],
                            "late_time": 5.0, "blocks": 4}}
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(cfg))
    proc = snakemake(tmp_path, root, "-n", profile=root / "profiles/slurm")
    assert proc.returncode == 0, proc.stderr[-2000:]
    groups = _groups(proc.stdout + proc.stderr)
    assert sorted(groups.get("small_build_0", [])) == ["build_mesh", "build_mesh"], groups
    assert groups.get("small_nve_0", []) == (["nve_quick", "nve_quick"] if nprocs == 1
                                             else []), groups
    assert set(groups) <= {"small_build_0", "small_nve_0"}, groups
    # a network outside the config's tree, named by hand: a group of its own, not chunk 0
    proc = snakemake(tmp_path, root, "-n", "results/meshes/regular_p3_q0/network.data",
                     profile=root / "profiles/slurm")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert _groups(proc.stdout + proc.stderr) == {"small_build_regular_p3_q0":
                                                  ["build_mesh"]}


def test_the_default_configs_small_jobs_come_in_chunks_of_at_most_group_jobs(tmp_path,
                                                                              root):
    """The default config's small jobs: every build in a small_build chunk, each chunk one
    group job of at most costs.GROUP_JOBS jobs, the chunks' sizes within one of each other
    (Snakemake's own group-components chunking would merge them all into one group job:
    it merges its chunks again at each update of the DAG)."""
    from springflow.costs import GROUP_JOBS

    (tmp_path / "config.yaml").write_text((root / "config.yaml").read_text())
    proc = snakemake(tmp_path, root, "-n", profile=root / "profiles/slurm")
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout + proc.stderr
    groups = _groups(out)
    n_builds = len(re.findall(r"\n\s+rule build_mesh:", out))
    assert n_builds > GROUP_JOBS  # the case the chunks are for
    for name in ("small_build", "small_nve"):
        sizes = [len(rules) for gid, rules in groups.items() if gid.startswith(name + "_")]
        assert len(sizes) > 1 and max(sizes) <= GROUP_JOBS, groups
        assert max(sizes) - min(sizes) <= 1, sizes
    assert sum(r.count("build_mesh") for g, r in groups.items()
               if g.startswith("small_build_")) == n_builds


def test_cluster_jobs_reads_squeue_times_and_names_group_jobs(root):
    """benchmarks/cluster_jobs.py: SLURM's elapsed times in seconds, a group job counted
    under its group and a job under its rule, allocation as CPUs x elapsed."""
    spec = importlib.util.spec_from_file_location("cluster_jobs",
                                                  root / "benchmarks/cluster_jobs.py")
    cj = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cj)
    assert [cj.seconds(t) for t in ("0:07", "1:02:03", "2-00:00:01")] == [7, 3723,
                                                                          172801]
    assert cj.kind("rule_small_nve_nve_crumple_nve_ratio") == "group small_nve"
    assert cj.kind("rule_small_build_build_mesh_plan") == "group small_build"
    assert cj.kind("rule_nve_crumple_wildcards_network=r20") == "nve_crumple"
    rows = [{"kind": "nve_crumple", "cpus": 2, "seconds": 5, "state": "COMPLETED"},
            {"kind": "nve_crumple", "cpus": 1, "seconds": 3, "state": "COMPLETED"},
            {"kind": "group small_nve", "cpus": 1, "seconds": 20, "state": "FAILED"}]
    s = cj.summary(rows)
    assert s["by_kind"]["nve_crumple"] == {"submissions": 2, "seconds": 8,
                                           "core_seconds": 13}
    assert s["total"] == {"submissions": 3, "seconds": 28, "core_seconds": 33}
    assert s["states"] == ["COMPLETED", "FAILED"]
