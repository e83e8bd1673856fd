"""springflow: geometry and dynamics of spring networks of spherical topology.

The public API (see ``examples/tutorial.py``)::

    import springflow as sf
    mesh = sf.regular(7, 0)                      # Caspar-Klug (7,0), V = 492
    relaxed = sf.relax(mesh)                      # LAMMPS minimization
    ens = sf.build_ensemble(relaxed.positions, mesh.bonds,
                            {"kind": "uniform", "gamma": 0.1}, replicas=4, seed=1)
    run = sf.run_nve(ens, dt=0.01, steps=2000, workdir="run",
                     observables={"energies": 10})

Rooms of the library
--------------------
- :mod:`springflow.networks`  -- the registry of network kinds (names, builders, sizes);
- :mod:`springflow.mesh`      -- network builders (Caspar--Klug, amorphous) and topology;
- :mod:`springflow.lammps`    -- LAMMPS data files, running, log parsing;
- :mod:`springflow.relax`     -- relaxation to the lowest-energy shape with LAMMPS minimizers;
- :mod:`springflow.dynamics`, :mod:`springflow.simulate` -- disturbed NVE ensembles;
- :mod:`springflow.analysis`  -- observables (one module per observable);
- :mod:`springflow.products`  -- the workflow's products; :mod:`springflow.report`.

Units throughout: length l0 (spring rest length), mass m, time tau0 = sqrt(m/k0).
Names are imported on first use, so ``import springflow`` stays light.
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

_EXPORTS = {
    "Mesh": "springflow.mesh.base",
    "regular": "springflow.mesh.regular",
    "amorphous": "springflow.mesh.amorphous",
    "topology": "springflow.mesh.topology",
    "relax": "springflow.relax",
    "RelaxStrategy": "springflow.relax",
    "build_ensemble": "springflow.dynamics.ensemble",
    "run_nve": "springflow.simulate",
    "read_ave_time_vector": "springflow.lammps.outputs",
    "read_data": "springflow.lammps.datafile",
    "write_data": "springflow.lammps.datafile",
    "largest_frequency": "springflow.analysis.modes",
    "normal_modes": "springflow.analysis.modes",
    "dt_for_budget": "springflow.stability",
    "dt_limit": "springflow.stability",
    "runs": "springflow.runtable",
}
"""Public name -> the module that defines it."""

__all__ = ["__version__", *_EXPORTS]


def __getattr__(name: str):
    if name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'springflow' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_EXPORTS))
