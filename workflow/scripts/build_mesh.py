import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.pipeline import build_mesh_files  # noqa: E402

build_mesh_files(snakemake.wildcards.network, snakemake.params.spec,  # noqa: F821
                 snakemake.output.data, snakemake.output.mesh, snakemake.output.info)  # noqa: F821
