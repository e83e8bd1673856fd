import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.pipeline import shapes_product  # noqa: E402

shapes_product(snakemake.params.names, snakemake.input.relax, snakemake.input.mesh,  # noqa: F821
               snakemake.input.data, snakemake.output.png, snakemake.output.pdf,  # noqa: F821
               snakemake.output.json)  # noqa: F821
