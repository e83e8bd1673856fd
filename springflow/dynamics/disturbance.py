"""Random disturbances of a relaxed network: each replica's generator and the rigid motion
a start can have removed; the velocity draws of each kind are the registry's
(:mod:`springflow.disturbances`)."""

from __future__ import annotations

import numpy as np

from ..disturbances import gaussian_speed, uniform  # noqa: F401 - the draws, owned there


def replica_rng(seed: int, replica: int) -> np.random.Generator:
    """Generator of replica ``replica`` of a scene seeded with ``seed``.

    Depends only on (seed, replica), so a replica of an ensemble can be rerun alone.
    """
    if seed < 0 or replica < 0:
        raise ValueError(f"seed and replica must be >= 0, got seed={seed}, replica={replica}")
    return np.random.default_rng([int(seed), int(replica)])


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
