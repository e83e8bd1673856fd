"""Topology of closed triangulated networks: counts, coordination, defects, rigidity."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np

from .base import Mesh


@dataclass(frozen=True)
class Topology:
    """Summary of a network's topology.

    Attributes
    ----------
    V, E, F : int
        Particles, springs and faces.
    euler : int
        Euler characteristic V - E + F (2 for a sphere).
    coordination_histogram : dict[int, int]
        {z: number of particles with z neighbours}.
    total_charge_over_pi3 : int
        Sum over particles of (6 - z); equals 6 chi = 12 on a sphere.
    floppy_3d : int
        f = 3V - 6 - E (0 for a closed triangulated sphere).
    floppy_sphere : int
        f = 2V - 6 - E when the particles are confined to a sphere (= -V).
    """

    V: int
    E: int
    F: int
    euler: int
    coordination_histogram: dict[int, int]
    total_charge_over_pi3: int
    floppy_3d: int
    floppy_sphere: int

    def as_dict(self) -> dict:
        d = dict(self.__dict__)
        d["coordination_histogram"] = {str(k): v for k, v in self.coordination_histogram.items()}
        return d


def coordination(bonds: np.ndarray, n_particles: int) -> np.ndarray:
    """Coordination number z of each particle (number of springs attached)."""
    return np.bincount(np.asarray(bonds).ravel(), minlength=n_particles)


def disclination_charges(z: np.ndarray) -> np.ndarray:
    """Topological charge q = (6 - z) pi / 3 of each particle, in radians."""
    return (6 - np.asarray(z)) * np.pi / 3.0


def floppy_modes(V: int, E: int, dim: int = 3) -> int:
    """Maxwell count of floppy modes: 3V - 6 - E in 3D, 2V - 6 - E on a sphere (dim=2)."""
    if dim == 3:
        return 3 * V - 6 - E
    if dim == 2:
        return 2 * V - 6 - E
    raise ValueError(f"dim must be 2 (on a sphere) or 3, got {dim}")


def validate_closed_manifold(triangles: np.ndarray, n_particles: int) -> None:
    """Raise ValueError unless the faces form a closed, consistently oriented 2-manifold.

    Checks: no degenerate face, every particle in some face, every undirected edge in
    exactly two faces, every directed edge exactly once (consistent orientation), and
    the faces around each vertex form a single cycle (no pinched vertices).
    """
    t = np.asarray(triangles, dtype=np.int64)
    if t.ndim != 2 or t.shape[1] != 3 or len(t) == 0:
        raise ValueError("triangles must be a non-empty (F, 3) array")
    if np.any((t[:, 0] == t[:, 1]) | (t[:, 1] == t[:, 2]) | (t[:, 0] == t[:, 2])):
        raise ValueError("degenerate face: a triangle repeats a vertex")
    used = np.zeros(n_particles, bool)
    used[t.ravel()] = True
    if not used.all():
        raise ValueError(f"{np.count_nonzero(~used)} particle(s) belong to no face")
    directed = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    counts = Counter(map(tuple, directed.tolist()))
    dup = [e for e, c in counts.items() if c > 1]
    if dup:
        raise ValueError(f"directed edge {dup[0]} occurs {counts[dup[0]]} times: "
                         "faces are inconsistently oriented or an edge has more than two faces")
    missing = [e for e in counts if (e[1], e[0]) not in counts]
    if missing:
        raise ValueError(f"edge {missing[0]} belongs to only one face: the surface is not closed")
    # Link of each vertex: the opposite edges of its faces must form one cycle.
    nxt: dict[tuple[int, int], int] = {}
    for a, b, c in t.tolist():
        nxt[(a, b)] = c
        nxt[(b, c)] = a
        nxt[(c, a)] = b
    star = Counter(t.ravel().tolist())
    start = {}
    for a, b, _ in t.tolist():
        start.setdefault(a, b)
    for v, first in start.items():
        # walk around v: from edge (v, w) the next neighbour is nxt[(v, w)]
        w, steps = first, 0
        while True:
            w = nxt[(v, w)]
            steps += 1
            if w == first or steps > star[v]:
                break
        if steps != star[v]:
            raise ValueError(f"particle {v} is a pinched (non-manifold) vertex")


def graph_distances(bonds: np.ndarray, n_particles: int, sources: np.ndarray) -> np.ndarray:
    """Graph (bond-count) distances from ``sources`` to every particle."""
    b = np.asarray(bonds)
    data = np.ones(2 * len(b))
    rows = np.concatenate([b[:, 0], b[:, 1]])
    cols = np.concatenate([b[:, 1], b[:, 0]])
    from scipy.sparse import csr_matrix  # here: a job that never asks pays no import
    from scipy.sparse.csgraph import shortest_path

    adj = csr_matrix((data, (rows, cols)), shape=(n_particles, n_particles))
    return shortest_path(adj, unweighted=True, indices=np.asarray(sources))


def topology(mesh: Mesh, validate: bool = True) -> Topology:
    """Topology summary of ``mesh``; with ``validate`` the manifold checks run first."""
    if validate:
        validate_closed_manifold(mesh.triangles, mesh.V)
    z = coordination(mesh.bonds, mesh.V)
    hist = dict(sorted(Counter(z.tolist()).items()))
    return Topology(
        V=mesh.V,
        E=mesh.E,
        F=mesh.F,
        euler=mesh.V - mesh.E + mesh.F,
        coordination_histogram=hist,
        total_charge_over_pi3=int(np.sum(6 - z)),
        floppy_3d=floppy_modes(mesh.V, mesh.E, 3),
        floppy_sphere=floppy_modes(mesh.V, mesh.E, 2),
    )
