import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.pipeline import modes_files  # noqa: E402

modes_files(snakemake.input.mesh, snakemake.input.data, snakemake.output.json,  # noqa: F821
            snakemake.params.thresholds)  # noqa: F821
