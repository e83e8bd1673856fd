# Workflow script: the job's log first, then the stage (see springflow.stages).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input)  # noqa: F821

from springflow.stages import stability_files  # noqa: E402

sm = snakemake  # noqa: F821
stability_files(sm.params.options, sm.params.meshes, sm.params.workdir, sm.output.rows,
                sm.params.error_coefficient, lammps=sm.params.lammps,
                identity=sm.params.identity)
