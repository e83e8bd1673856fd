# Workflow script: the job's log first, then the stage (see springflow.stages).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input,  # noqa: F821
       workdir=snakemake.params.get("workdir"))  # noqa: F821

from springflow.stages import build_mesh_files  # noqa: E402

sm = snakemake  # noqa: F821
build_mesh_files(sm.wildcards.network, sm.params.spec, sm.output.data, sm.output.mesh,
                 sm.output.info, sm.input.search or None,
                 identity=sm.params.identity)
