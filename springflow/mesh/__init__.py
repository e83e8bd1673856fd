"""Network builders and topology."""

from .amorphous import amorphous, relax_on_sphere
from .base import Mesh, bonds_from_triangles, hull_triangles
from .regular import icosahedron, regular, triangulation_number
from .topology import (
    Topology,
    coordination,
    disclination_charges,
    floppy_modes,
    graph_distances,
    topology,
    validate_closed_manifold,
)

__all__ = [
    "Mesh", "Topology", "amorphous", "bonds_from_triangles", "coordination",
    "disclination_charges", "floppy_modes", "graph_distances", "hull_triangles",
    "icosahedron", "regular", "relax_on_sphere", "topology", "triangulation_number",
    "validate_closed_manifold",
]
