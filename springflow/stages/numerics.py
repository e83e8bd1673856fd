"""The numerical experiments' stages: work-precision sweeps and the stiff and extreme
cases (LAMMPS runs)."""

from __future__ import annotations

from pathlib import Path

from .. import costs, networks
from ..integrity import write_manifest
from ..io import write_json
from .files import load_built, read_relaxed


def work_precision_files(name: str, spec: dict, data: str, relax_json: str, sweep: dict,
                         workdir: str, out_json: str,
                         lammps: dict | None = None, identity: dict | None = None
                         ) -> list[dict]:
    """The work-precision sweep of one relaxed network (every Gamma x dt), as rows."""
    from ..numerics import work_precision_rows

    d = read_relaxed(data, relax_json)[0]
    rows = work_precision_rows(name, spec, d.positions, d.bonds, sweep["gamma"], sweep["dt"],
                               sweep["duration"], sweep["thermo_every"], workdir,
                               executable=(lammps or {}).get("executable"),
                               timeouts=costs.timeouts(lammps))
    write_json(out_json, {"rows": rows})
    write_manifest(out_json, [workdir], identity)
    return rows


def stability_networks(large_p: int) -> dict[str, str]:
    """{role: canonical name} of the networks the stability experiment runs."""
    from ..numerics import STABILITY_NETWORKS

    specs = {**STABILITY_NETWORKS, "large": {"kind": "regular", "p": large_p, "q": 0}}
    return {role: networks.canonical_name(s) for role, s in specs.items()}


def stability_files(options: dict, meshes: dict[str, str], workdir: str, out_json: str,
                    error_coefficient: float, lammps: dict | None = None,
                    identity: dict | None = None) -> list[dict]:
    """The stiff and extreme cases of the stability experiment, as rows; ``meshes``
    {role: mesh.npz} of :func:`stability_networks` (each beside its topology.json)."""
    from ..numerics import stability_cases

    built = {k: load_built(v, str(Path(v).with_name("topology.json")))
             for k, v in meshes.items()}
    rows = stability_cases(workdir, built,
                           budget=options["energy_budget"],
                           c=error_coefficient, large_p=options["large_p"],
                           executable=(lammps or {}).get("executable"),
                           timeouts=costs.timeouts(lammps))
    write_json(out_json, {"rows": rows})
    write_manifest(out_json, [workdir], identity)
    return rows
