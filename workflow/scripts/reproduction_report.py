# Workflow script: the job's log first, then the report (springflow.report).
from springflow.joblog import log_to

log_to(snakemake.log[0], inputs=snakemake.input,  # noqa: F821
       workdir=snakemake.params.get("workdir"))  # noqa: F821

from pathlib import Path  # noqa: E402

from springflow.report import write_report  # noqa: E402

sm = snakemake  # noqa: F821
write_report({Path(p).stem: p for p in sm.input}, sm.output.md, sm.output.html,
             sm.output.json, config=sm.config, summary_png=sm.output.summary)
