"""The workflow's stages as file adapters: build, plan, relax, modes, NVE, numerics.

Each function reads its input files, calls the library rooms (:mod:`springflow.networks`,
:mod:`springflow.relax`, :mod:`springflow.simulate`, :mod:`springflow.analysis`), and
writes its outputs atomically. No product is made here (see :mod:`springflow.products`).
"""

from __future__ import annotations

from .files import build_mesh_files, load_built, plan_files, read_relaxed
from .modes import RADIAL_OVERLAP_MAX_V, modes_files
from .numerics import stability_files, stability_networks, work_precision_files
from .nve import nve_spec, run_scene_files, scene_timestep
from .relaxation import method_files, relax_files, relax_path_files, relax_strategy, search_files

__all__ = ["RADIAL_OVERLAP_MAX_V", "build_mesh_files", "load_built", "method_files",
           "modes_files", "nve_spec", "plan_files", "read_relaxed", "relax_files",
           "relax_path_files", "relax_strategy", "run_scene_files", "scene_timestep",
           "search_files", "stability_files", "stability_networks", "work_precision_files"]
