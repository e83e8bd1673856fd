"""The build and plan stages, and the checked reads of what they and the relax stage wrote."""

from __future__ import annotations

import json
import time
from pathlib import Path

from .. import networks
from ..io import sha256, verify, write_json
from ..lammps.datafile import read_data, write_data
from ..mesh.io import load_mesh, save_mesh
from ..mesh.topology import topology
from ..records import rel


def load_built(npz: str, topology_json: str):
    """The built mesh, checked against the checksum its build job recorded."""
    verify(npz, json.loads(Path(topology_json).read_text()), topology_json)
    return load_mesh(npz)


def read_relaxed(data: str, relax_json: str) -> tuple:
    """(relaxed data file, relax record), the file checked against its recorded checksum."""
    rec = json.loads(Path(relax_json).read_text())
    verify(data, rec, relax_json)
    return read_data(data), rec


def plan_files(npz: str, topology_json: str, out_json: str) -> dict:
    """omega_max of a network as built (sparse ARPACK), for the timestep of scenes that
    choose it from their energy budget; the NVE jobs read it."""
    from ..analysis.modes import largest_frequency

    mesh = load_built(npz, topology_json)
    rec = {"V": mesh.V, "omega_max_built": largest_frequency(mesh.positions, mesh.bonds),
           "method": "scipy.sparse.linalg.eigsh of the spring Hessian of the built network"}
    write_json(out_json, rec)
    return rec


def build_mesh_files(name: str, spec: dict, data: str, npz: str, info: str,
                     search_json: str | None = None) -> None:
    """Build network ``spec``; write its LAMMPS data file, mesh and topology JSON.

    A searched kind (``stressfree``) is built as the amorphous network of the seed its
    search job found (``search_json``)."""
    t0 = time.perf_counter()
    found = None
    if networks.searched(spec):
        from ..mesh.amorphous import amorphous

        if not search_json:
            raise ValueError(f"network {name}: a {spec['kind']} network needs its search file")
        found = json.loads(Path(search_json).read_text())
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
