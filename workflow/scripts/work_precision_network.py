# Workflow script: the job's log first, then the stage (see springflow.stages).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input,  # noqa: F821
       workdir=snakemake.params.get("workdir"))  # noqa: F821

from springflow.defaults import job_lammps  # noqa: E402
from springflow.stages import work_precision_files  # noqa: E402

sm = snakemake  # noqa: F821
work_precision_files(sm.wildcards.network, sm.params.spec, sm.input.data, sm.input.relax,
                     sm.params.sweep, sm.params.workdir, sm.output.rows,
                     lammps=job_lammps(sm.params.lammps, sm.config), identity=sm.params.identity)
