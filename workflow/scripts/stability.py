import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.precision import stability_cases, stability_product  # noqa: E402

p = snakemake.params  # noqa: F821
rows = stability_cases(p.workdir, budget=p.budget, c=p.c, large_p=p.large_p,
                       executable=p.executable)
stability_product(rows, snakemake.output.png, snakemake.output.pdf,  # noqa: F821
                  snakemake.output.json)  # noqa: F821
