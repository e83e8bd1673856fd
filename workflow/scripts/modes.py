# Workflow script: the job's log first, then the stage (see springflow.stages).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input,  # noqa: F821
       workdir=snakemake.params.get("workdir"))  # noqa: F821

from springflow.stages import modes_files  # noqa: E402

sm = snakemake  # noqa: F821
modes_files(sm.input.mesh, sm.input.topology, sm.input.data, sm.input.relax, sm.output.json,
            sm.params.thresholds, sm.params.quartic_below, identity=sm.params.identity)
