import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.products import spectra_product  # noqa: E402

modes = {Path(p).parent.name: json.loads(Path(p).read_text())
         for p in snakemake.input.modes}  # noqa: F821
rule = {k: v for k, v in snakemake.params.rule.items() if v is not None}  # noqa: F821
spectra_product(snakemake.input.main, snakemake.input.table, snakemake.input.breathing,  # noqa: F821
                modes, rule, snakemake.output.png, snakemake.output.pdf,  # noqa: F821
                snakemake.output.json)  # noqa: F821
