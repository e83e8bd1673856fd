# Workflow script: the job's log first, then the product (springflow.products).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input,  # noqa: F821
       workdir=snakemake.params.get("workdir"))  # noqa: F821

from springflow.products import PRODUCTS, make  # noqa: E402

sm = snakemake  # noqa: F821
make(PRODUCTS[sm.params.product], sm.params.inputs, sm.params.options, sm.output.png,
     sm.output.pdf, sm.output.json, config=sm.config, caption=sm.output.caption)
