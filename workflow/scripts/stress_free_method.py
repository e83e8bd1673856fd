# Workflow script: the job's log first, then the stage (see springflow.stages).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input)  # noqa: F821

from springflow.stages import method_files  # noqa: E402

sm = snakemake  # noqa: F821
method_files(sm.wildcards.method, int(sm.wildcards.size), sm.params.study, sm.params.relaxation,
             sm.output.json, sm.params.workdir, sm.config, lammps=sm.params.lammps,
             identity=sm.params.identity)
