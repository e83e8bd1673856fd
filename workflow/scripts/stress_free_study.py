import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.pipeline import stress_free_study_product  # noqa: E402

stress_free_study_product(snakemake.input.relax, snakemake.input.topo,  # noqa: F821
                          snakemake.output.png, snakemake.output.pdf,  # noqa: F821
                          snakemake.output.json)  # noqa: F821
