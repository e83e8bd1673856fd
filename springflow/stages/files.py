"""The build and plan stages, and the checked reads of what they and the relax stage wrote."""

from __future__ import annotations

import time
from pathlib import Path

from .. import networks
from ..integrity import checked, read_json, write_manifest
from ..io import sha256, write_json
from ..lammps.datafile import read_data, write_data
from ..mesh.io import load_mesh, save_mesh
from ..mesh.topology import topology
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


def plan_files(npz: str, topology_json: str, out_json: str,
               identity: dict | None = None) -> dict:
    """omega_max of a network as built (sparse ARPACK), for the timestep of scenes that
    choose it from their energy budget; the NVE jobs read it."""
    from ..analysis.modes import largest_frequency

    mesh = load_built(npz, topology_json)
    rec = {"V": mesh.V, "omega_max_built": largest_frequency(mesh.positions, mesh.bonds),
           "method": "scipy.sparse.linalg.eigsh of the spring Hessian of the built network"}
    write_json(out_json, rec)
    write_manifest(out_json, [], identity)
    return rec


def build_mesh_files(name: str, spec: dict, data: str, npz: str, info: str,
                     search_json: str | None = None, identity: dict | None = None) -> None:
    """Build network ``spec``; write its LAMMPS data file, mesh and topology JSON.

    A searched kind (``stressfree``) is built as the amorphous network of the seed its
    search job found (``search_json``)."""
    t0 = time.perf_counter()
    found = None
    if networks.searched(spec):
        from ..mesh.amorphous import amorphous

        if not search_json:
            raise ValueError(f"network {name}: a {spec['kind']} network needs its search file")
        found = read_json(search_json)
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
                      "checksums": {Path(p).name: sha256(p) for p in (data, npz)}})
    write_manifest(info, [data, npz], identity)
