"""The build and plan stages, and the checked reads of what they and the relax stage wrote."""

from __future__ import annotations

import time
from pathlib import Path

from .. import networks
from ..integrity import checked, read_json
from ..io import sha256, write_json
from ..lammps.datafile import read_data, write_data
from ..mesh.io import load_mesh, save_mesh
from ..mesh.topology import topology
from ..provenance import linear_algebra
from ..records import rel


def load_built(npz: str, topology_json: str, config: dict | None = None):
    """The built mesh, vouched for by its build job's manifest (and, with ``config``,
    checked to be the build of the network its path names:
    :func:`springflow.integrity.checked`)."""
    read_json(topology_json, config)
    return load_mesh(checked(npz))


def read_relaxed(data: str, relax_json: str, config: dict | None = None) -> tuple:
    """(relaxed data file, relax record), both vouched for by the relax job's manifest."""
    rec = read_json(relax_json, config)
    return read_data(checked(data)), rec


def plan_files(job) -> dict:
    """omega_max of a network as built (sparse ARPACK), for the timestep of scenes that
    choose it from their energy budget; the NVE jobs read it."""
    from ..analysis.modes import largest_frequency

    mesh = load_built(job.input["mesh"], job.input["topology"], job.config)
    rec = {"V": mesh.V, "omega_max_built": largest_frequency(mesh.positions, mesh.bonds),
           "method": "scipy.sparse.linalg.eigsh of the spring Hessian of the built network"}
    write_json(job.output["json"], rec)
    print(f"{job.wildcards['network']}: omega_max as built = {rec['omega_max_built']:.6g}")
    return rec


def build_mesh_files(job) -> None:
    """Build the job's network; write its LAMMPS data file, mesh and topology JSON.

    A searched kind (``stressfree``) is built as the amorphous network of the seed its
    search job found (the job's ``search`` input)."""
    t0 = time.perf_counter()
    name, spec = job.wildcards["network"], job.params["spec"]
    data, npz, info = job.output["data"], job.output["mesh"], job.output["info"]
    search_json = job.input.get("search") or None
    found = None
    if networks.searched(spec):
        from ..mesh.amorphous import amorphous

        if not search_json:
            raise ValueError(f"network {name}: a {spec['kind']} network needs its search file")
        found = read_json(search_json, job.config)
        mesh = amorphous(int(found["n"]), int(found["seed"]))
        mesh.meta["search"] = {"seed": found["seed"], "tried": len(found["tried"]),
                               "file": rel(search_json)}
    else:
        mesh = networks.build(spec)
    topo = topology(mesh)
    write_data(data, mesh.positions, mesh.bonds, title=f"springflow network {name}")
    save_mesh(mesh, npz)
    write_json(info, {"network": {"name": name, **spec}, "topology": topo.as_dict(),
                      "meta": mesh.meta, "build_seconds": time.perf_counter() - t0,
                      "linear_algebra": linear_algebra(),  # the kernels the build ran on
                      "checksums": {Path(p).name: sha256(p) for p in (data, npz)}})
