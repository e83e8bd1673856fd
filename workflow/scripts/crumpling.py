import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.products import crumpling_product  # noqa: E402

p = snakemake.params  # noqa: F821
crumpling_product(snakemake.input.runs, p.threshold, p.series_network, p.snapshot_gamma,  # noqa: F821
                  snakemake.output.png, snakemake.output.pdf, snakemake.output.json)  # noqa: F821
