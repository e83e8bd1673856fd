"""One scene job's ensemble, set up from what the job read, and what its run integrated.

The start is measured from the relaxed data file (never copied from a record; omega_max,
which needs ARPACK, is the relax job's measurement of the very bytes read, by checksum), the
replicas get their disturbance, and the timestep is checked against the measured
omega_max before anything is written (:func:`scene_start`); :func:`relaxed_virial` is the
residual-force term of the virial identity; :func:`atom_steps` counts what the run
integrated, a retired replica's atoms stopping at its retirement.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .ensemble import Ensemble, build_ensemble
from .start import Start, measure_start


@dataclass(frozen=True)
class SceneStart:
    """A scene job's start: the measured relaxed network, its ensemble and the momentum
    protocol (:func:`springflow.analysis.energy.protocol`)."""

    start: Start
    ensemble: Ensemble
    protocol: str


def scene_start(relaxed, disturbance: dict, replicas: int, seed: int, remove_momentum,
                dt: float, energy_tolerance: float, error_coefficient: float,
                label: str, omega_max: float | None = None) -> SceneStart:
    """Measure the start of ``relaxed`` (a :class:`springflow.lammps.datafile.DataFile`),
    build its ``replicas`` disturbed copies with ``seed`` and check ``dt`` (tau0) against
    the measured omega_max for ``energy_tolerance`` with the error model's coefficient
    (:func:`springflow.stability.check_dt`, which raises naming ``label``); ``omega_max``:
    the relax job's measurement of this data file, None to measure it here
    (:func:`springflow.dynamics.start.measure_start`)."""
    from ..analysis.energy import protocol
    from ..stability import check_dt

    start = measure_start(relaxed.positions, relaxed.bonds, relaxed.k0[0], relaxed.l0[0],
                          omega_max)
    proto = protocol(remove_momentum)
    ens = build_ensemble(relaxed.positions, relaxed.bonds, disturbance, int(replicas),
                         seed, remove_momentum=proto)
    check_dt(dt, start.omega_max, float(energy_tolerance), error_coefficient, where=label)
    return SceneStart(start, ens, proto)


def relaxed_virial(relaxed) -> float:
    """W0 = sum_b k0_b dl_b l_b of a relaxed data file's positions (k0 l0^2): the trace of
    its bond virial, zero at an exact minimum (springflow.analysis.virial)."""
    x, b = np.asarray(relaxed.positions), np.asarray(relaxed.bonds)
    types = np.asarray(relaxed.bond_types) - 1
    length = np.linalg.norm(x[b[:, 1]] - x[b[:, 0]], axis=1)
    k0, l0 = np.asarray(relaxed.k0)[types], np.asarray(relaxed.l0)[types]
    return float(np.sum(k0 * (length - l0) * length))


def atom_steps(molecules, steps: int, retired_at_step: list | None) -> int:
    """Atom-steps a run of ``steps`` integrated: each replica's atoms (``molecules``, one
    molecule id per atom, from 1) times its steps, a retired replica's up to its
    retirement (``retired_at_step``: per replica, None while it ran to the end)."""
    sizes = np.bincount(np.asarray(molecules) - 1)
    ends = retired_at_step or [None] * len(sizes)
    return int(sum(int(n) * (steps if s is None else min(s, steps))
                   for n, s in zip(sizes, ends, strict=True)))
