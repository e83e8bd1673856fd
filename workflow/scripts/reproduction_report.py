# Workflow script: the job's log first, then the report (springflow.report).
from springflow.joblog import log_to

log_to(snakemake.log[0])  # noqa: F821

import json  # noqa: E402
from pathlib import Path  # noqa: E402

from springflow.io import atomic_path, write_json  # noqa: E402
from springflow.report import build_report, to_html, to_markdown  # noqa: E402

sm = snakemake  # noqa: F821
from springflow.provenance import provenance  # noqa: E402

rep = build_report({Path(p).stem: p for p in sm.input})
rep["provenance"] = provenance(sm.config, sorted({
    v for p in sm.input for v in [json.loads(Path(p).read_text()).get("provenance", {})
                                  .get("lammps_version")] if isinstance(v, str)}) or None)
md = to_markdown(rep)
for path, text in ((sm.output.md, md), (sm.output.html, to_html(md))):
    with atomic_path(path) as tmp:
        tmp.write_text(text)
write_json(sm.output.json, rep)
