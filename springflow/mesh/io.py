"""Saving and loading meshes (positions, bonds, triangles, build metadata) as ``.npz``."""

from __future__ import annotations

import json
import os

import numpy as np

from ..io import atomic_path
from .base import Mesh


def save_mesh(mesh: Mesh, path: str | os.PathLike) -> None:
    """Save positions, bonds and triangles to an ``.npz`` file (atomically)."""
    with atomic_path(path) as tmp, open(tmp, "wb") as fh:
        np.savez(fh, positions=mesh.positions, bonds=mesh.bonds, triangles=mesh.triangles,
                 meta=json.dumps(mesh.meta))


def load_mesh(path: str | os.PathLike) -> Mesh:
    """Load a mesh saved by :func:`save_mesh`."""
    with np.load(path) as z:
        return Mesh(z["positions"], z["bonds"], z["triangles"], json.loads(str(z["meta"])))
