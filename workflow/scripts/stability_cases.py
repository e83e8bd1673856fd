# Workflow script: the job's log first, then the stage (see springflow.stages).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input,  # noqa: F821
       workdir=snakemake.params.get("workdir"))  # noqa: F821

from springflow.defaults import job_lammps  # noqa: E402
from springflow.stages import stability_files  # noqa: E402

sm = snakemake  # noqa: F821
stability_files(sm.params.options, sm.params.meshes, sm.params.workdir, sm.output.rows,
                sm.params.error_coefficient, lammps=job_lammps(sm.params.lammps, sm.config),
                identity=sm.params.identity)
