import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.pipeline import energy_ratio_product  # noqa: E402

modes = {name: json.loads(Path(p).read_text())
         for name, p in zip(snakemake.params.networks, snakemake.input.modes, strict=True)}  # noqa: F821
energy_ratio_product(snakemake.input.series, snakemake.input.strain, modes,  # noqa: F821
                     snakemake.params.late_time, snakemake.params.blocks,  # noqa: F821
                     snakemake.output.png, snakemake.output.pdf, snakemake.output.json)  # noqa: F821
