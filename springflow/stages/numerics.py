"""The numerical experiments' stages: work-precision sweeps and the stiff and extreme
cases (LAMMPS runs)."""

from __future__ import annotations

from pathlib import Path

from .. import costs
from ..io import write_json
from .files import load_built, read_relaxed


def work_precision_files(job) -> list[dict]:
    """The work-precision sweep of one relaxed network (every Gamma x dt), as rows."""
    from ..numerics import work_precision_rows

    sweep, lammps = job.params["sweep"], job.lammps
    d = read_relaxed(job.input["data"], job.input["relax"], job.config)[0]
    rows = work_precision_rows(job.wildcards["network"], job.params["spec"], d.positions,
                               d.bonds, sweep["gamma"], sweep["dt"], sweep["duration"],
                               sweep["thermo_every"], job.workdir,
                               executable=lammps.get("executable"),
                               timeouts=costs.timeouts(lammps))
    write_json(job.output["rows"], {"rows": rows})
    return rows


def stability_files(job) -> list[dict]:
    """The stiff and extreme cases of the stability experiment, as rows; the job's inputs
    are {role: mesh.npz} of :func:`springflow.pipeline.stability_networks` (each
    beside its topology.json)
    and ``topologies``."""
    from ..numerics import stability_cases

    options, lammps = job.params["options"], job.lammps
    meshes = {k: v for k, v in job.named().items() if k != "topologies"}
    built = {k: load_built(v, str(Path(v).with_name("topology.json")), job.config)
             for k, v in meshes.items()}
    rows = stability_cases(job.workdir, built, budget=options["energy_budget"],
                           c=job.params["error_coefficient"], large_p=options["large_p"],
                           executable=lammps.get("executable"),
                           timeouts=costs.timeouts(lammps))
    write_json(job.output["rows"], {"rows": rows})
    return rows
