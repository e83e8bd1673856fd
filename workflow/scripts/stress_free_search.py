# Workflow script: the job's log first, then the stage (see springflow.stages).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input,  # noqa: F821
       workdir=snakemake.params.get("workdir"))  # noqa: F821

from springflow.defaults import job_lammps  # noqa: E402
from springflow.stages import search_files  # noqa: E402

sm = snakemake  # noqa: F821
search_files(sm.wildcards.network, sm.params.spec, sm.output.json, sm.params.relaxation,
             sm.params.search, sm.params.workdir, sm.config,
             lammps=job_lammps(sm.params.lammps, sm.config),
             identity=sm.params.identity)
