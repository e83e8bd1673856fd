"""Replica ensembles: R copies of one network in one LAMMPS data file, one molecule each."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import disturbances
from .disturbance import remove_rigid_motion, replica_rng


@dataclass(frozen=True)
class Ensemble:
    """R non-interacting replicas of a network (springs only, so they never interact).

    Attributes
    ----------
    positions, velocities : (R V, 3) arrays, replica r occupying rows r V .. (r+1) V - 1
    bonds : (R E, 2) int
    molecules : (R V,) int, replica r has molecule id r + 1
    replicas : int
    seeds : list of (seed, replica) pairs that generated each replica's velocities
    """

    positions: np.ndarray
    velocities: np.ndarray
    bonds: np.ndarray
    molecules: np.ndarray
    replicas: int
    seeds: list


def build_ensemble(positions: np.ndarray, bonds: np.ndarray, disturbance: dict,
                   replicas: int, seed: int, remove_momentum: bool | str = False,
                   first_replica: int = 0) -> Ensemble:
    """Replicas ``first_replica .. first_replica + replicas - 1`` of a disturbed network.

    Replica k's velocities come from :func:`replica_rng` (seed, k) only, so an ensemble and
    the single-replica runs of its members start from identical states.
    A ``breathing`` disturbance displaces every particle radially by ``amplitude`` (l0)
    with zero velocity instead. ``remove_momentum``: a protocol of
    :data:`springflow.analysis.energy.PROTOCOLS` (``none``, ``linear``,
    ``linear+angular``) or a boolean (true: both).
    """
    from ..analysis.energy import protocol

    proto = protocol(remove_momentum)
    if not isinstance(replicas, int) or replicas < 1:
        raise ValueError(f"replicas must be a positive integer, got {replicas!r}")
    from ..mesh.base import check_springs

    x, b = check_springs(positions, bonds)
    n = len(x)
    xs, vs, seeds = [], [], []
    for k in range(first_replica, first_replica + replicas):
        rng = replica_rng(seed, k)
        v = disturbances.velocities(n, disturbance, rng)
        xk = disturbances.displace(x, disturbance)
        if proto != "none":
            v = remove_rigid_motion(xk, v, angular=proto == "linear+angular")
        xs.append(xk)
        vs.append(v)
        seeds.append([int(seed), int(k)])
    R = replicas
    return Ensemble(
        positions=np.concatenate(xs),
        velocities=np.concatenate(vs),
        bonds=np.concatenate([b + r * n for r in range(R)]),
        molecules=np.repeat(np.arange(1, R + 1), n),
        replicas=R,
        seeds=seeds,
    )
