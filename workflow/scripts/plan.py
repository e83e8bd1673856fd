# Workflow script: the job's log first, then the stage (see springflow.stages).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input,  # noqa: F821
       workdir=snakemake.params.get("workdir"))  # noqa: F821

from springflow.stages import plan_files  # noqa: E402

sm = snakemake  # noqa: F821
rec = plan_files(sm.input.mesh, sm.input.topology, sm.output.json, sm.params.identity)
print(f"{sm.wildcards.network}: omega_max as built = {rec['omega_max_built']:.6g}")
