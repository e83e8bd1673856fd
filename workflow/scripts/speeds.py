import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.products import speeds_product  # noqa: E402

speeds_product(snakemake.input.runs, snakemake.params.kind, snakemake.output.png,  # noqa: F821
               snakemake.output.pdf, snakemake.output.json)  # noqa: F821
