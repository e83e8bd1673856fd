"""The SLURM profile run for real: every job through sbatch on a SLURM cluster (the one-node
cluster of profiles/slurm/local/start.sh in CI), products identical to a local run, the
failure paths of a cluster (run time, memory, scancel) and MPI ranks inside an allocation.

Skipped with the reason where no cluster answers, except under CI=true, where a missing
cluster is a failure (.ci/run starts one).
"""

import json
import os
import re
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import snakemake as run_snakemake

from springflow import networks
from springflow.compare import compare
from springflow.costs import nve_memory_mb
from springflow.costs import nve_minutes as estimated_minutes
from springflow.lammps.outputs import read_ave_time_vector

pytestmark = [pytest.mark.slurm, pytest.mark.workflow, pytest.mark.lammps]

DEFAULT_CONF = Path("/var/tmp/springflow-slurm/slurm.conf")
# the local cluster keeps no accounting database: poll with squeue, submit without an
# account, and check states every few seconds (a cluster's defaults: sacct, 40 s)
LOCAL_FLAGS = ["--slurm-status-command", "squeue", "--slurm-no-account",
               "--slurm-init-seconds-before-status-checks", "2"]


@pytest.fixture(scope="module")
def slurm_env():
    env = dict(os.environ)
    if "SLURM_CONF" not in env and DEFAULT_CONF.is_file():
        env["SLURM_CONF"] = str(DEFAULT_CONF)
    try:
        state = subprocess.run(["sinfo", "-h", "-o", "%T"], env=env, capture_output=True,
                               text=True, timeout=20)
        ok = state.returncode == 0 and re.search(r"idle|mixed|alloc", state.stdout)
        why = (state.stderr or state.stdout).strip()
    except (OSError, subprocess.TimeoutExpired) as exc:
        ok, why = False, str(exc)
    if not ok:
        msg = ("no SLURM cluster answers (start the local one: bash "
               f"profiles/slurm/local/start.sh; export SLURM_CONF={DEFAULT_CONF}): {why}")
        if os.environ.get("CI") == "true":
            pytest.fail(msg)
        pytest.skip(msg)
    return env


def snakemake(work: Path, root: Path, env: dict, *args: str, slurm: bool = True,
              wait: bool = True):
    """The tests' Snakemake (conftest) on the cluster's profile (``slurm``) or local."""
    if slurm:
        return run_snakemake(work, root, *LOCAL_FLAGS, *args, env=env, wait=wait,
                             stdout=subprocess.PIPE, timeout=1200,
                             profile=root / "profiles/slurm")
    return run_snakemake(work, root, *args, env=env, wait=wait, stdout=subprocess.PIPE,
                         timeout=1200)


def last_job_id(env) -> int:
    out = subprocess.run(["squeue", "--states=all", "-h", "-o", "%i"], env=env,
                         capture_output=True, text=True).stdout.split()
    return max([int(x) for x in out if x.isdigit()], default=0)


def jobs_since(env, first: int) -> list[dict]:
    """Jobs with ids above ``first``: id, comment (the plugin's rule name), CPUs, memory,
    time limit, state."""
    out = subprocess.run(["squeue", "--states=all", "-h", "-o", "%i|%k|%C|%m|%l|%T"], env=env,
                         capture_output=True, text=True).stdout
    rows = [dict(zip(("id", "comment", "cpus", "mem", "limit", "state"), ln.split("|"),
                     strict=True)) for ln in out.splitlines() if ln.strip()]
    return [r for r in rows if int(r["id"]) > first]


SMALL = {
    "networks": {"r20": {"kind": "regular", "p": 2, "q": 0},
                 "chiral": {"kind": "regular", "p": 2, "q": 1}},
    "relaxation": {"dl_c": 1e-10},
    "shapes": {"networks": ["r20", "chiral"]},
    "scenes": {
        "ratio": {"networks": ["r20", "chiral"],
                  "disturbance": {"kind": "uniform", "gamma": [0.05, 0.1]}, "replicas": 2,
                  "seed": 1, "duration": 20.0, "dt": 0.02, "energy_tolerance": 1e-3,
                  "observables": {"energies": 0.1}},
        "crumple": {"networks": ["r20"], "disturbance": {"kind": "uniform", "gamma": [0.4]},
                    "replicas": 3, "duration": 40.0, "dt": 0.02, "energy_tolerance": 1e-2,
                    "halt_below": 0.2, "observables": {"rg": 0.5}},
    },
    "energy_ratio": {"series_scene": "ratio", "strain_scenes": ["ratio"], "late_time": 5.0,
                     "blocks": 4},
    "crumpling": {"scenes": ["crumple"], "threshold": 0.5, "series_network": "r20"},
}


def test_profile_run_submits_every_job_and_matches_a_local_run(tmp_path, root, slurm_env):
    local, cluster = tmp_path / "local", tmp_path / "cluster"
    for work in (local, cluster):
        work.mkdir()
        (work / "config.yaml").write_text(yaml.safe_dump(SMALL))
    proc = snakemake(local, root, slurm_env, slurm=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    first = last_job_id(slurm_env)
    proc = snakemake(cluster, root, slurm_env)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    steps = int(re.findall(r"(\d+) of \d+ steps \(100%\) done", proc.stderr)[-1])
    jobs = jobs_since(slurm_env, first)
    assert all(j["state"] == "COMPLETED" for j in jobs), jobs
    rules = [j["comment"] for j in jobs]
    # the small jobs share group jobs (springflow.costs.small_on_cluster): the two builds
    # one, the five NVE jobs (2 x 2 ratio, 1 crumple) another; every other job but the
    # local target rule `all` went through sbatch alone
    assert sorted(r for r in rules if r.startswith("rule_small_")) == [
        "rule_small_build_0_build_mesh", "rule_small_nve_0_nve_crumple_nve_ratio"], rules
    assert len(jobs) == steps - 1 - (2 + 5) + 2, (steps, jobs)
    assert not any(r.startswith("rule_nve_") for r in rules), rules
    assert {"rule_minimize", "rule_modes", "rule_energy_ratio", "rule_crumpling",
            "rule_shapes", "rule_reproduction_report"} <= {r.split("_wildcards")[0]
                                                           for r in rules}
    # the resources the profile computes for the NVE group job: its jobs one after another
    # on one core, the runtime their estimates' sum, the memory their largest estimate
    nve = next(j for j in jobs if j["comment"].startswith("rule_small_nve"))
    sizes = {n: networks.size(networks.resolve(n, SMALL)) for n in ("r20", "chiral")}
    ratio = [(V, 2, 1000) for V in sizes.values() for _ in range(2)]
    crumple = [(sizes["r20"], 3, 2000)]
    assert nve["cpus"] == "1"
    assert nve["mem"] == f"{max(nve_memory_mb(V, r) for V, r, _ in ratio + crumple)}M"
    assert nve["limit"] == f"{sum(estimated_minutes(*job) for job in ratio + crumple)}:00"
    lines, same = compare(local, cluster)
    assert same, "\n".join(lines)


LONG = {
    "networks": {"r20": {"kind": "regular", "p": 2, "q": 0}},
    "relaxation": {"dl_c": 1e-10},
    "shapes": {"networks": ["r20"]},
    # 4000 replicas x 42 particles x 50,000 steps: about five minutes of LAMMPS
    "scenes": {"long": {"networks": ["r20"], "disturbance": {"kind": "uniform",
                                                             "gamma": [0.01]},
                        "replicas": 4000, "duration": 1000.0, "dt": 0.02,
                        "energy_tolerance": 1e-2, "observables": {"energies": 10.0}}},
    "energy_ratio": {"series_scene": "long", "strain_scenes": ["long"], "late_time": 500.0,
                     "blocks": 2},
}
RUN = "results/long/regular_p2_q0/gamma0.01/run.json"


def _failed(work: Path, proc_text: str, status: str, cause: str):
    """The NVE job failed with ``status``; its SLURM log names ``cause``; no run.json; no
    LAMMPS left running."""
    assert status in proc_text, proc_text[-3000:]
    logs = sorted((work / ".snakemake" / "slurm_logs").rglob("*.log"))
    nve_logs = [p for p in logs if "rule_nve" in str(p)]
    assert nve_logs, logs
    text = "\n".join(p.read_text(errors="replace") for p in nve_logs)
    assert re.search(cause, text), text[-3000:]
    assert not (work / RUN).exists()
    time.sleep(2)
    left = subprocess.run(["pgrep", "-f", str(work / "results")], capture_output=True,
                          text=True).stdout
    assert not left.strip(), f"processes of the failed job still running: {left}"


def _prepared(tmp_path, root, env, name) -> Path:
    work = tmp_path / name
    work.mkdir()
    (work / "config.yaml").write_text(yaml.safe_dump(LONG))
    # the relaxed network first, so that only the NVE job meets the cluster's limits
    proc = snakemake(work, root, env, "results/relaxed/regular_p2_q0/relax.json")
    assert proc.returncode == 0, proc.stderr[-3000:]
    return work


def test_job_over_its_runtime_fails_with_the_cause(tmp_path, root, slurm_env):
    work = _prepared(tmp_path, root, slurm_env, "runtime")
    proc = snakemake(work, root, slurm_env, RUN, "--set-resources", "nve_long:runtime=1")
    assert proc.returncode != 0
    _failed(work, proc.stdout + proc.stderr, "TIMEOUT", r"DUE TO TIME LIMIT")


def test_job_over_its_memory_fails_with_the_cause(tmp_path, root, slurm_env):
    work = _prepared(tmp_path, root, slurm_env, "memory")
    # above the job's Python (about 150 MB), below what LAMMPS adds for 168,000 particles
    proc = snakemake(work, root, slurm_env, RUN, "--set-resources", "nve_long:mem_mb=300")
    assert proc.returncode != 0
    _failed(work, proc.stdout + proc.stderr, "SLURM status is: '",
            r"Exceeded job memory limit|exceeded memory limit")


def test_cancelled_job_fails_with_the_cause(tmp_path, root, slurm_env):
    work = _prepared(tmp_path, root, slurm_env, "cancel")
    first = last_job_id(slurm_env)
    proc = snakemake(work, root, slurm_env, RUN, wait=False)
    deadline = time.time() + 120
    job = None
    while time.time() < deadline and job is None:
        time.sleep(1)
        job = next((j for j in jobs_since(slurm_env, first)
                    if j["comment"].startswith("rule_nve") and j["state"] == "RUNNING"), None)
    assert job, "the NVE job never ran"
    time.sleep(5)  # LAMMPS under way
    subprocess.run(["scancel", job["id"]], env=slurm_env, check=True)
    out, _ = proc.communicate(timeout=300)
    assert proc.returncode != 0
    _failed(work, out, "CANCELLED", r"CANCELLED")


def test_two_mpi_ranks_inside_the_allocation(tmp_path, root, slurm_env):
    cfg = {**SMALL, "scenes": {"ratio": {**SMALL["scenes"]["ratio"], "networks": ["chiral"],
                                         "disturbance": {"kind": "uniform",
                                                         "gamma": [0.1]}}},
           "shapes": {"networks": ["chiral"]}}
    del cfg["crumpling"]
    runs = {}
    for ranks in (1, 2):
        work = tmp_path / f"ranks{ranks}"
        work.mkdir()
        (work / "config.yaml").write_text(yaml.safe_dump({**cfg, "lammps": {"nprocs": ranks}}))
        first = last_job_id(slurm_env)
        run = "results/ratio/regular_p2_q1/gamma0.1/run.json"
        proc = snakemake(work, root, slurm_env, run)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
        # on one rank the scene's one short job is a small_nve group job of its own; on two
        # ranks it never is (costs.small_on_cluster)
        prefix = "rule_small_nve_0_nve_ratio" if ranks == 1 else "rule_nve_ratio"
        nve = next(j for j in jobs_since(slurm_env, first) if j["comment"].startswith(prefix))
        assert nve["cpus"] == str(ranks)
        rec = json.loads((work / run).read_text())
        log = (work / rec["log"]).read_text()
        assert f"on {ranks} procs" in log
        if ranks == 2:
            assert rec["provenance"]["lammps_command"].startswith("srun -n 2")
        runs[ranks] = read_ave_time_vector(work / rec["files"]["energies"])[1]
    a, b = runs[1], runs[2]
    assert a.shape == b.shape
    # the same trajectory to round-off over this short run (1000 steps)
    np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-12)
