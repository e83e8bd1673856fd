import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.pipeline import run_scene_files  # noqa: E402

w = snakemake.wildcards  # noqa: F821
rec = run_scene_files(
    w.scene, snakemake.params.scene, w.network, snakemake.params.spec, w.case,  # noqa: F821
    snakemake.input.data, snakemake.input.relax, snakemake.output.run,  # noqa: F821
    snakemake.params.workdir, snakemake.config,  # noqa: F821
    executable=snakemake.params.executable, nprocs=snakemake.params.nprocs)  # noqa: F821
print(f"{w.scene}/{w.network}/{w.case}: {rec['steps_run']} steps, "
      f"energy error {rec['max_rel_energy_error']:.2e}")
