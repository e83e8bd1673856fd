# The one workflow script: the job's log first, then its stage (springflow.stages.job runs
# the adapter the stage registry names, and writes the manifest of its declared outputs).
from springflow.joblog import log_to

log_to(snakemake.log[0], workdir=snakemake.params.get("workdir"))  # noqa: F821

from springflow.stages.job import from_snakemake, run  # noqa: E402

run(from_snakemake(snakemake))  # noqa: F821
