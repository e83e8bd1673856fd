"""Caspar--Klug (p, q) icosadeltahedra."""

from __future__ import annotations

import numpy as np

from .base import Mesh, bonds_from_triangles, check_int, check_l0, hull_triangles


def icosahedron() -> tuple[np.ndarray, np.ndarray]:
    """Vertices on the unit sphere and outward faces of the regular icosahedron."""
    phi = (1.0 + np.sqrt(5.0)) / 2.0
    v = []
    for s1 in (-1.0, 1.0):
        for s2 in (-1.0, 1.0):
            v += [(0.0, s1, s2 * phi), (s1, s2 * phi, 0.0), (s2 * phi, 0.0, s1)]
    v = np.array(v) / np.sqrt(1.0 + phi**2)
    return v, hull_triangles(v)


def _check_pq(p: int, q: int) -> tuple[int, int]:
    return check_int("p", p, 1), check_int("q", q, 0)


def triangulation_number(p: int, q: int) -> int:
    """T = p^2 + p q + q^2 of the Caspar--Klug construction."""
    p, q = _check_pq(p, q)
    return p * p + p * q + q * q


def regular(p: int, q: int = 0, l0: float = 1.0, flat: bool = False,
            blend: float | None = None) -> Mesh:
    """Caspar--Klug (p, q) icosadeltahedron with mean bond length ``l0``.

    The triangle with side G = p a + q b (a, b unit vectors of the triangular lattice
    at 60 degrees) is cut from the lattice; twenty copies are mapped onto the faces of an
    icosahedron by barycentric coordinates; the points are projected radially onto a
    sphere and bonded by the spherical Delaunay triangulation (convex hull), which on a
    Caspar--Klug point set is the lattice's own triangulation (checked: twelve five-fold
    vertices, all others six-fold, E = 30 T). The sphere's radius is then chosen so that
    the mean bond length is ``l0``. (p, q) and (q, p) are mirror images.

    Parameters
    ----------
    p : int, >= 1
    q : int, >= 0
    l0 : float, > 0
        Mean bond length after scaling, in units of the spring rest length.
    flat : bool
        Keep the points on the icosahedron's flat faces (not projected onto the sphere),
        scaled so that the mean bond is ``l0``: for q = 0 every bond lies in one face and
        has length ``l0`` exactly (a zero-energy polyhedron); for q > 0 bonds cross the
        folds and are not all equal.
    blend : None, or in [0, 1]: the points a fraction ``blend`` of the way from the flat
        faces (0, as ``flat``) to their projection onto the sphere (1), each point moved
        along its own ray to radius (1 - blend) |x_flat| + blend |x_sphere| (before the
        scaling to mean bond ``l0``): starts between the two shapes.

    Returns
    -------
    Mesh
        V = 10 T + 2 particles, E = 30 T bonds, F = 20 T outward triangles.
    """
    p, q = _check_pq(p, q)
    l0 = check_l0(l0)
    T = p * p + p * q + q * q
    a = np.array([1.0, 0.0])
    b = np.array([0.5, np.sqrt(3.0) / 2.0])
    g1 = p * a + q * b
    c60, s60 = 0.5, np.sqrt(3.0) / 2.0
    g2 = np.array([c60 * g1[0] - s60 * g1[1], s60 * g1[0] + c60 * g1[1]])
    basis_inv = np.linalg.inv(np.column_stack([g1, g2]))

    n = p + q
    i, j = np.meshgrid(np.arange(-n, 2 * n + 1), np.arange(-n, 2 * n + 1), indexing="ij")
    lattice = i.reshape(-1, 1) * a + j.reshape(-1, 1) * b
    lam = lattice @ basis_inv.T  # barycentric weights of g1 and g2
    lam0 = 1.0 - lam.sum(axis=1)
    eps = 1e-9
    inside = (lam[:, 0] >= -eps) & (lam[:, 1] >= -eps) & (lam0 >= -eps)
    w = np.column_stack([lam0[inside], lam[inside]])  # (k, 3)

    verts, faces = icosahedron()
    pts = np.concatenate([w @ verts[f] for f in faces])
    # Points on shared icosahedron edges and vertices appear on several faces: merge them.
    from scipy.spatial import cKDTree  # lazy: NVE jobs never build
    tree = cKDTree(pts)
    spacing = np.linalg.norm(verts[faces[0, 1]] - verts[faces[0, 0]]) / np.sqrt(T)
    pairs = tree.query_pairs(1e-6 * spacing, output_type="ndarray")
    keep = np.ones(len(pts), bool)
    keep[pairs.max(axis=1)] = False
    pts = pts[keep]
    flat_pts = pts.copy()
    pts /= np.linalg.norm(pts, axis=1, keepdims=True)
    if len(pts) != 10 * T + 2:
        raise RuntimeError(
            f"Caspar-Klug construction gave {len(pts)} points, expected {10 * T + 2}")

    tri = hull_triangles(pts)
    bonds = bonds_from_triangles(tri)
    z = np.bincount(bonds.ravel(), minlength=len(pts))
    if len(bonds) != 30 * T or np.count_nonzero(z == 5) != 12 or np.any((z != 5) & (z != 6)):
        raise RuntimeError(f"hull triangulation of ({p},{q}) is not the lattice triangulation")
    if blend is not None:
        if not 0.0 <= float(blend) <= 1.0:
            raise ValueError(f"blend must be in [0, 1], got {blend!r}")
        r_flat = np.linalg.norm(flat_pts, axis=1, keepdims=True)
        pts = pts * ((1.0 - blend) * r_flat + blend)  # pts is the unit projection here
    elif flat:  # the same points and bonds on the flat faces
        pts = flat_pts
    lengths = np.linalg.norm(pts[bonds[:, 1]] - pts[bonds[:, 0]], axis=1)
    pos = pts * (l0 / lengths.mean())
    kind = "blended" if blend is not None else "flatfaced" if flat else "regular"
    extra = {} if blend is None else {"blend": float(blend)}
    return Mesh(pos, bonds, tri, {"kind": kind, "p": p, "q": q, "T": T, "l0": l0, **extra})
