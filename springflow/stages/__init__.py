"""The workflow's stages: the one job runner (:mod:`.job`) of the stage registry
(:mod:`springflow.pipeline`) and the file adapters (build, plan, relax, modes, NVE,
numerics), each a function of one :class:`springflow.stages.job.Job`.

Each adapter reads its job's declared inputs, calls the library rooms
(:mod:`springflow.networks`, :mod:`springflow.relax`, :mod:`springflow.simulate`,
:mod:`springflow.analysis`) and writes its declared outputs atomically; the runner writes
the manifest. No product is made here (see :mod:`springflow.products`). The names below
are imported on first use, so that a job imports its own stage's modules alone.
"""

from __future__ import annotations

import importlib

_WHERE = {
    "build_mesh_files": "files", "load_built": "files", "plan_files": "files",
    "read_relaxed": "files", "RADIAL_OVERLAP_MAX_V": "modes", "modes_files": "modes",
    "stability_files": "numerics",
    "work_precision_files": "numerics", "nve_spec": "nve", "run_scene_files": "nve",
    "scene_timestep": "nve", "method_files": "relaxation", "relax_files": "relaxation",
    "relax_path_files": "relaxation", "relax_strategy": "relaxation",
    "search_files": "relaxation",
}

__all__ = sorted(_WHERE)


def __getattr__(name: str):
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
