# The one workflow script: the job's log first, then its stage (springflow.stages.job runs
# the adapter the stage registry names, and writes the manifest of its declared outputs).
from springflow.joblog import log_to, remove_on_failure

log_to(snakemake.log[0])  # noqa: F821

from springflow.stages.job import from_snakemake, run  # noqa: E402

job = from_snakemake(snakemake)  # noqa: F821
remove_on_failure(job.workdir)
run(job)
