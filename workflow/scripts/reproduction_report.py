import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.io import atomic_path, write_json  # noqa: E402
from springflow.report import build_report, to_html, to_markdown  # noqa: E402

rep = build_report({Path(p).stem: p for p in snakemake.input})  # noqa: F821
md = to_markdown(rep)
for path, text in ((snakemake.output.md, md), (snakemake.output.html, to_html(md))):  # noqa: F821
    with atomic_path(path) as tmp:
        tmp.write_text(text)
write_json(snakemake.output.json, rep)  # noqa: F821
