"""Dynamics set-up: disturbances (initial velocities) and replica ensembles."""

from .disturbance import gaussian_speed, remove_rigid_motion, replica_rng, uniform
from .ensemble import Ensemble, build_ensemble

__all__ = ["Ensemble", "build_ensemble", "gaussian_speed", "remove_rigid_motion",
           "replica_rng", "uniform"]
