# Cluster profile: `snakemake --profile profiles/slurm` submits every job to SLURM through
# snakemake-executor-plugin-slurm (install with `python -m pip install -e ".[cluster]"`).
# LAMMPS jobs run under MPI inside their allocation (`lammps.nprocs` ranks, srun-launched);
# per-rule resources (tasks, memory, runtime from atom-steps) are set in the rules.
executor: slurm
jobs: 100
# Jobs whose work costs less than a cluster job of their own (springflow.costs:
# small_on_cluster; 7 s of allocation for 0.4 s of work on the local cluster) share group
# jobs: the builds (rules build_mesh and plan, group small_build) and the NVE jobs of small
# scenes (group small_nve), laid out by the workflow in chunks of at most 20
# (costs.GROUP_JOBS; ids small_build_0, ...), one group job each, run one after another on
# one core (cores: the width Snakemake lays a group job's jobs out in; it limits nothing
# else here). The counts below apply to every chunk: at least a chunk's size makes it one
# group job; 1 turns the group off.
cores: 1
group-components:
  - small_build=20
  - small_nve=20
latency-wait: 60
rerun-incomplete: true
default-resources:
  slurm_partition: "compute"   # edit for your cluster
  slurm_account: ""            # edit for your cluster
  mem_mb: 2000
  runtime: 30
  tasks: 1
