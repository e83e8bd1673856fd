import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from _log import to_log  # noqa: E402

to_log(snakemake)  # noqa: F821

from springflow.io import write_json  # noqa: E402
from springflow.lammps.datafile import read_data  # noqa: E402
from springflow.precision import work_precision_rows  # noqa: E402

d = read_data(snakemake.input.data)  # noqa: F821
sw = snakemake.params.sweep  # noqa: F821
rows = work_precision_rows(snakemake.wildcards.network, snakemake.params.spec,  # noqa: F821
                           d.positions, d.bonds, sw["gamma"], sw["dt"], sw["duration"],
                           sw.get("thermo_every", 0.02), snakemake.params.workdir,  # noqa: F821
                           executable=snakemake.params.executable)  # noqa: F821
write_json(snakemake.output.rows, {"rows": rows})  # noqa: F821
