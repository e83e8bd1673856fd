"""The immutable network object shared by all builders."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def check_int(name: str, value, minimum: int, why: str = "") -> int:
    """``value`` as an int, or ValueError naming ``name`` if it is not an integer >= minimum."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    if value < minimum:
        raise ValueError(f"{name} must be >= {minimum}{why}, got {name}={value}")
    return int(value)


def check_l0(l0: float) -> float:
    if not (np.isfinite(l0) and l0 > 0):
        raise ValueError(f"l0 must be a positive finite number, got {l0!r}")
    return float(l0)


def check_springs(positions, bonds, k0=1.0, l0=1.0) -> tuple[np.ndarray, np.ndarray]:
    """(positions (V, 3) float, bonds (E, 2) int) of a spring network given to an API,
    refused with a ValueError naming the argument: positions finite, at least one bond,
    every bond joining two different particles in 0..V-1, k0 and l0 positive and finite
    (scalars or one per bond)."""
    x = np.asarray(positions, float)
    if x.ndim != 2 or x.shape[1] != 3:
        raise ValueError(f"positions must have shape (V, 3), got {x.shape}")
    if not np.isfinite(x).all():
        raise ValueError("positions contain NaN or inf")
    b = np.asarray(bonds)
    if b.ndim != 2 or b.shape[1] != 2 or len(b) == 0:
        raise ValueError(f"bonds must be a non-empty (E, 2) array of particle indices, got "
                         f"shape {b.shape}")
    if not np.issubdtype(b.dtype, np.integer):
        raise ValueError(f"bonds must hold integer particle indices, got {b.dtype}")
    if b.min() < 0 or b.max() >= len(x):
        raise ValueError(f"bonds index particles {int(b.min())}..{int(b.max())} outside "
                         f"0..{len(x) - 1}")
    if (b[:, 0] == b[:, 1]).any():
        raise ValueError("bonds join a particle to itself")
    for name, v in (("k0", k0), ("l0", l0)):
        a = np.asarray(v, float)
        if not (np.isfinite(a).all() and (a > 0).all()):
            raise ValueError(f"{name} must be positive and finite, got {v!r}")
    return x, b


def _frozen(a: np.ndarray, dtype) -> np.ndarray:
    out = np.array(a, dtype=dtype, copy=True)
    out.setflags(write=False)
    return out


@dataclass(frozen=True, eq=False)
class Mesh:
    """A closed triangulated spring network.

    Attributes
    ----------
    positions : (V, 3) float ndarray
        Particle positions in units of l0.
    bonds : (E, 2) int ndarray
        Unique bonds (springs), each row ``i < j``, rows sorted lexicographically.
    triangles : (F, 3) int ndarray
        Faces, oriented so that their normals point outward.
    meta : dict
        How the mesh was built (builder name, parameters, diagnostics).
    """

    positions: np.ndarray
    bonds: np.ndarray
    triangles: np.ndarray
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        pos = _frozen(self.positions, float)
        bonds = _frozen(self.bonds, np.int64)
        tri = _frozen(self.triangles, np.int64)
        if pos.ndim != 2 or pos.shape[1] != 3:
            raise ValueError(f"positions must have shape (V, 3), got {pos.shape}")
        if bonds.ndim != 2 or bonds.shape[1] != 2:
            raise ValueError(f"bonds must have shape (E, 2), got {bonds.shape}")
        if tri.ndim != 2 or tri.shape[1] != 3:
            raise ValueError(f"triangles must have shape (F, 3), got {tri.shape}")
        if not np.all(np.isfinite(pos)):
            raise ValueError("positions contain NaN or inf")
        for name, arr in (("bonds", bonds), ("triangles", tri)):
            if arr.size and (arr.min() < 0 or arr.max() >= len(pos)):
                raise ValueError(f"{name} index a particle outside 0..{len(pos) - 1}")
        object.__setattr__(self, "positions", pos)
        object.__setattr__(self, "bonds", bonds)
        object.__setattr__(self, "triangles", tri)
        object.__setattr__(self, "meta", dict(self.meta))

    @property
    def V(self) -> int:
        """Number of particles (vertices)."""
        return len(self.positions)

    @property
    def E(self) -> int:
        """Number of springs (edges)."""
        return len(self.bonds)

    @property
    def F(self) -> int:
        """Number of triangular faces."""
        return len(self.triangles)

    def bond_lengths(self, positions: np.ndarray | None = None) -> np.ndarray:
        """Lengths of all springs, in l0, for ``positions`` (default: the mesh's own)."""
        x = self.positions if positions is None else np.asarray(positions, float)
        return np.linalg.norm(x[self.bonds[:, 1]] - x[self.bonds[:, 0]], axis=1)

    def with_positions(self, positions: np.ndarray, **meta) -> Mesh:
        """A copy with new positions (same topology), ``meta`` updated with ``meta``."""
        return Mesh(positions, self.bonds, self.triangles, {**self.meta, **meta})


def bonds_from_triangles(triangles: np.ndarray) -> np.ndarray:
    """Unique sorted edges ``(i < j)`` of a triangle list.

    Parameters
    ----------
    triangles : (F, 3) int array

    Returns
    -------
    (E, 2) int64 ndarray, lexicographically sorted.
    """
    t = np.asarray(triangles, dtype=np.int64)
    e = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    e.sort(axis=1)
    return np.unique(e, axis=0)


def hull_triangles(points: np.ndarray) -> np.ndarray:
    """Outward-oriented triangles of the convex hull of points on a sphere.

    For points on a sphere the convex hull is the spherical Delaunay triangulation.
    Every point must be a hull vertex (true for points on a sphere).

    Parameters
    ----------
    points : (V, 3) float array, centred on the origin.

    Returns
    -------
    (F, 3) int64 ndarray of outward-oriented faces.
    """
    from scipy.spatial import ConvexHull

    pts = np.asarray(points, float)
    hull = ConvexHull(pts)
    if len(hull.vertices) != len(pts):
        raise ValueError(
            f"{len(pts) - len(hull.vertices)} point(s) are not on the convex hull: "
            "points must lie on a sphere and be distinct"
        )
    tri = hull.simplices.astype(np.int64)
    a, b, c = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
    normal = np.cross(b - a, c - a)
    inward = np.einsum("ij,ij->i", normal, a + b + c) < 0
    tri[inward] = tri[inward][:, [0, 2, 1]]
    return tri
