# Workflow script: the job's log first, then the stage (see springflow.stages).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input,  # noqa: F821
       workdir=snakemake.params.get("workdir"))  # noqa: F821

from springflow.defaults import job_lammps  # noqa: E402
from springflow.stages import relax_files  # noqa: E402

sm = snakemake  # noqa: F821
rec = relax_files(sm.wildcards.network, sm.params.spec, sm.input.mesh, sm.input.topology,
                  sm.output.data, sm.output.info, sm.params.relaxation, sm.params.workdir,
                  sm.config, lammps=job_lammps(sm.params.lammps, sm.config),
                  identity=sm.params.identity)
print(f"{sm.wildcards.network}: max|l-l0| = {rec['max_strain']:.3e} l0 "
      f"({rec['minimizer']}, {rec['iterations']} iterations, stress_free={rec['stress_free']})")
