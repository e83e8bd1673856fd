"""Geometry of relaxed shapes: strain, spring energy, Gaussian curvature, out-of-plane."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def bond_strain(positions: np.ndarray, bonds: np.ndarray, l0: float = 1.0) -> np.ndarray:
    """Strain (l - l0)/l0 of every spring."""
    x = np.asarray(positions, float)
    b = np.asarray(bonds)
    return np.linalg.norm(x[b[:, 1]] - x[b[:, 0]], axis=1) / l0 - 1.0


def spring_energy(positions: np.ndarray, bonds: np.ndarray, k0: float = 1.0,
                  l0: float = 1.0) -> float:
    """Total spring energy sum k0 (l - l0)^2 / 2, in k0 l0^2."""
    dl = bond_strain(positions, bonds, l0) * l0
    return float(0.5 * k0 * np.sum(dl * dl))


def spring_forces(positions: np.ndarray, bonds: np.ndarray, k0: float = 1.0,
                  l0: float = 1.0) -> np.ndarray:
    """(V, 3) spring force on every particle, -grad sum k0 (l - l0)^2 / 2 (k0 l0)."""
    x = np.asarray(positions, float)
    b = np.asarray(bonds)
    d = x[b[:, 1]] - x[b[:, 0]]
    ln = np.linalg.norm(d, axis=1)
    f = (k0 * (ln - l0) / ln)[:, None] * d
    F = np.zeros_like(x)
    np.add.at(F, b[:, 0], f)
    np.add.at(F, b[:, 1], -f)
    return F


def residual_force_max(positions: np.ndarray, bonds: np.ndarray) -> float:
    """Largest |F| over particles of a network of unit springs (k0 l0): zero at any
    minimum, stress-free or strained; k0 dl_c is the force of a spring deformed by dl_c."""
    return float(np.linalg.norm(spring_forces(positions, bonds), axis=1).max())


def radius_of_gyration(positions: np.ndarray) -> float:
    """Radius of gyration of equal-mass particles, sqrt(<|x - x_cm|^2>), l0."""
    x = np.asarray(positions, float)
    return float(np.sqrt(np.mean(np.sum((x - x.mean(axis=0)) ** 2, axis=1))))


def angle_deficits(positions: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Discrete Gaussian curvature K_p = 2 pi - (sum of the triangle angles at p).

    Intrinsic: it depends only on the angles of the triangles. Over a closed surface of
    spherical topology the deficits sum to 2 pi chi = 4 pi (discrete Gauss--Bonnet).

    Returns
    -------
    (V,) array, radians.
    """
    x = np.asarray(positions, float)
    t = np.asarray(triangles)
    total = np.zeros(len(x))
    for k in range(3):
        a, b, c = t[:, k], t[:, (k + 1) % 3], t[:, (k + 2) % 3]
        u = x[b] - x[a]
        v = x[c] - x[a]
        cos = np.einsum("ij,ij->i", u, v) / (np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1))
        total += np.bincount(a, np.arccos(np.clip(cos, -1.0, 1.0)), len(x))
    return 2.0 * np.pi - total


@dataclass(frozen=True)
class OutOfPlane:
    """Deviation of a regular network from its icosahedral frame.

    Attributes
    ----------
    distance : (V,) distance of each particle from the plane of its reference triangle
        (three adjacent five-fold disclinations), l0
    face : (V,) index of the reference triangle each particle belongs to
    frame : (20, 3) particle indices of the reference triangles
    """

    distance: np.ndarray
    face: np.ndarray
    frame: np.ndarray

    @property
    def max(self) -> float:
        return float(self.distance.max())

    @property
    def mean(self) -> float:
        return float(self.distance.mean())


def out_of_plane(positions: np.ndarray, disclinations: np.ndarray) -> OutOfPlane:
    """Distances of particles from the reference triangles of the icosahedral frame.

    The frame is the convex hull of the twelve five-fold disclinations (20 triangles).
    Each particle belongs to the frame triangle whose cone, seen from the centroid of
    the disclinations, contains it; its deviation is its distance from that triangle's
    plane.

    Parameters
    ----------
    positions : (V, 3) relaxed positions, l0
    disclinations : (12,) indices of the five-fold particles
    """
    x = np.asarray(positions, float)
    d = np.asarray(disclinations)
    if len(d) != 12:
        raise ValueError(f"an icosahedral frame needs 12 five-fold disclinations, got {len(d)}")
    centre = x[d].mean(axis=0)
    y = x - centre
    from scipy.spatial import ConvexHull  # lazy: scipy.spatial costs NVE jobs 0.1 s

    hull = ConvexHull(y[d])
    if len(hull.simplices) != 20:
        raise ValueError("the five-fold disclinations do not span an icosahedral frame")
    frame = d[hull.simplices]
    a, b, c = y[frame[:, 0]], y[frame[:, 1]], y[frame[:, 2]]
    # cone test: a particle is in face f when it is on the inner side of the three planes
    # through the centre and each frame edge (orientation-free via the opposite vertex)
    score = np.full((len(x), len(frame)), -np.inf)
    for f in range(len(frame)):
        tri = (a[f], b[f], c[f])
        s = np.full(len(x), np.inf)
        for k in range(3):
            p, q, r = tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]
            nrm = np.cross(p, q)
            nrm /= np.linalg.norm(nrm)
            if nrm @ r < 0:
                nrm = -nrm
            s = np.minimum(s, y @ nrm)
        score[:, f] = s
    face = np.argmax(score, axis=1)
    normal = np.cross(b - a, c - a)
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    dist = np.abs(np.einsum("ij,ij->i", y - a[face], normal[face]))
    return OutOfPlane(distance=dist, face=face, frame=frame)
