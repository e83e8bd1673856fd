"""Random disturbances of a relaxed network: initial velocities, in units of v0 = l0/tau0."""

from __future__ import annotations

import numpy as np


def replica_rng(seed: int, replica: int) -> np.random.Generator:
    """Generator of replica ``replica`` of a scene seeded with ``seed``.

    Depends only on (seed, replica), so a replica of an ensemble can be rerun alone.
    """
    if seed < 0 or replica < 0:
        raise ValueError(f"seed and replica must be >= 0, got seed={seed}, replica={replica}")
    return np.random.default_rng([int(seed), int(replica)])


def uniform(n: int, gamma: float, rng: np.random.Generator, v0: float = 1.0) -> np.ndarray:
    """The paper's disturbance v = Gamma v0 xi, components of xi iid uniform in [-1, 1].

    Parameters
    ----------
    n : number of particles
    gamma : Gamma > 0, dimensionless strength
    rng : numpy Generator
    v0 : characteristic speed l0/tau0 (1 in reduced units)

    Returns
    -------
    (n, 3) velocities. E_K(0) = n m v0^2 Gamma^2 / 2 on average.
    """
    if not (np.isfinite(gamma) and gamma > 0):
        raise ValueError(f"gamma must be a positive number, got {gamma!r}")
    if n < 1:
        raise ValueError(f"n must be >= 1, got {n}")
    return gamma * v0 * rng.uniform(-1.0, 1.0, size=(n, 3))


def gaussian_speed(n: int, mu: float, sigma: float, rng: np.random.Generator) -> np.ndarray:
    """Isotropic velocities with Gaussian speeds |v| ~ N(mu, sigma) (paper's Appendix).

    No cutoff: a negative draw reverses the direction, as a signed speed along a uniformly
    random axis. Directions are uniform on the sphere by inverse-transform sampling,
    theta = arccos(1 - 2u), phi uniform in [0, 2 pi).

    Returns
    -------
    (n, 3) velocities, v0.
    """
    if not (np.isfinite(mu) and mu > 0):
        raise ValueError(f"mu must be a positive number, got {mu!r}")
    if not (np.isfinite(sigma) and sigma >= 0):
        raise ValueError(f"sigma must be a non-negative number, got {sigma!r}")
    speed = rng.normal(mu, sigma, size=n)
    theta = np.arccos(1.0 - 2.0 * rng.uniform(0.0, 1.0, size=n))
    phi = rng.uniform(0.0, 2.0 * np.pi, size=n)
    direction = np.column_stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi),
                                 np.cos(theta)])
    return speed[:, None] * direction


def remove_rigid_motion(positions: np.ndarray, velocities: np.ndarray,
                        masses: np.ndarray | float = 1.0, angular: bool = True) -> np.ndarray:
    """Velocities with the total linear (and, with ``angular``, angular) momentum removed.

    Off by default in the workflow, as in the paper. Removing it takes out the kinetic
    energy of the centre-of-mass translation (and of the rigid rotation), which the
    springs can never take up: a harmonic network's late E_K/E_P is then V/(V - 2) with
    only the linear momentum removed and 1 with both, instead of (V + 2)/(V - 2)
    (:func:`springflow.analysis.energy.equipartition_prediction`). The total energy is
    lower than V Gamma^2 / 2 by the energy removed.
    """
    x = np.asarray(positions, float)
    v = np.array(velocities, float)
    m = np.broadcast_to(np.asarray(masses, float), (len(x),))
    M = m.sum()
    v -= (m[:, None] * v).sum(axis=0) / M
    if not angular:
        return v
    r = x - (m[:, None] * x).sum(axis=0) / M
    L = np.sum(m[:, None] * np.cross(r, v), axis=0)
    inertia = np.einsum("i,ij,ik->jk", m, r, r)
    inertia = np.trace(inertia) * np.eye(3) - inertia
    omega = np.linalg.lstsq(inertia, L, rcond=None)[0]
    return v - np.cross(omega, r)
