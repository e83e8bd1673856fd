# Cluster profile: `snakemake --profile profiles/slurm` submits every job to SLURM through
# snakemake-executor-plugin-slurm (install with `python -m pip install -e ".[cluster]"`).
# LAMMPS jobs run under MPI inside their allocation (`lammps.nprocs` ranks, srun-launched);
# per-rule resources (tasks, memory, runtime from atom-steps) are set in the rules.
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
default-resources:
  slurm_partition: "compute"   # edit for your cluster
  slurm_account: ""            # edit for your cluster
  mem_mb: 2000
  runtime: 30
  tasks: 1
