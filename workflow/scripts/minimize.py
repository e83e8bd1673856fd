import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.pipeline import relax_files  # noqa: E402

rec = relax_files(
    snakemake.wildcards.network, snakemake.params.spec, snakemake.input.mesh,  # noqa: F821
    snakemake.output.data, snakemake.output.info, snakemake.params.relaxation,  # noqa: F821
    snakemake.params.workdir, snakemake.config,  # noqa: F821
    executable=snakemake.params.executable)  # noqa: F821
print(f"{snakemake.wildcards.network}: max|l-l0| = {rec['max_strain']:.3e} l0 "  # noqa: F821
      f"({rec['minimizer']}, {rec['iterations']} iterations, stress_free={rec['stress_free']})")
