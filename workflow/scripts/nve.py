# Workflow script: the job's log first, then the stage (see springflow.stages).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input,  # noqa: F821
       workdir=snakemake.params.get("workdir"))  # noqa: F821

from springflow.defaults import job_lammps  # noqa: E402
from springflow.stages import run_scene_files  # noqa: E402

sm = snakemake  # noqa: F821
w = sm.wildcards
rec = run_scene_files(
    w.scene, sm.params.scene, w.network, sm.params.spec, w.case, sm.input.data,
    sm.input.relax, sm.output.run, sm.params.workdir, sm.config,
    plan_json=sm.input.get("plan"), lammps=job_lammps(sm.params.lammps, sm.config),
    error_coefficient=sm.params.error_coefficient, identity=sm.params.identity)
print(f"{w.scene}/{w.network}/{w.case}: {rec['steps_run']} steps, "
      f"energy error {rec['max_rel_energy_error']:.2e}")
