"""The start of an NVE run, measured from the files it reads: the relaxed network's strain,
energy, forces, omega_max and size; each replica's disturbance energy, rigid-body kinetic
energy and speed histogram; and whether a run left the relaxed minimum's basin."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..analysis.shape import bond_strain
from .ensemble import Ensemble

SPEED_BINS = 64
"""Bins of the in-LAMMPS speed histograms (``lammps_inputs/obs.speeds``), plus one over."""


@dataclass(frozen=True)
class Start:
    """The relaxed network an NVE job starts from, measured from its data file.

    Attributes
    ----------
    max_strain : max|l - l0|/l0; energy : spring energy (k0 l0^2, the run's E_min per
    replica); residual_force : largest net force on a particle (k0 l0); omega_max : largest
    normal-mode frequency (1/tau0); R : radius of gyration (l0); V : particles
    """

    max_strain: float
    energy: float
    residual_force: float
    omega_max: float
    R: float
    V: int


def measure_start(positions: np.ndarray, bonds: np.ndarray, k0: float = 1.0,
                  l0: float = 1.0, omega_max: float | None = None) -> Start:
    """The :class:`Start` of a relaxed network (positions l0, bonds (E, 2)).

    ``omega_max`` (1/tau0): the relax job's measurement of this very file
    (:func:`recorded_omega_max`); None measures it here (ARPACK: scipy's import, about
    0.4 CPU-s, and the solve)."""
    from ..analysis.shape import radius_of_gyration, residual_force_max, spring_energy

    x = np.asarray(positions, float)
    if omega_max is None:
        from ..analysis.modes import largest_frequency

        omega_max = largest_frequency(x, bonds, k0, l0)
    return Start(max_strain=float(np.abs(bond_strain(x, bonds)).max()),
                 energy=spring_energy(x, bonds), residual_force=residual_force_max(x, bonds),
                 omega_max=float(omega_max), R=radius_of_gyration(x), V=int(x.shape[0]))


def recorded_omega_max(relax_record: dict, data_sha256: str) -> float | None:
    """The omega_max (1/tau0) a relax record measured on the data file whose SHA-256 is
    ``data_sha256``, or None when the record measured none or measured another file's
    (an older record, or a data file that is not the one it wrote)."""
    of = relax_record.get("omega_max_of") or {}
    if relax_record.get("omega_max") is None or of.get("sha256") != data_sha256:
        return None
    return float(relax_record["omega_max"])


def replica_start_energies(ens: Ensemble) -> tuple[list[float], list[tuple]]:
    """(initial kinetic energy, (linear, angular) rigid-body kinetic energy) per replica,
    k0 l0^2."""
    from ..analysis.energy import rigid_body_kinetic

    V = len(ens.positions) // ens.replicas
    ek0 = [0.5 * float(np.sum(ens.velocities[r * V:(r + 1) * V] ** 2))
           for r in range(ens.replicas)]
    k_rb = [rigid_body_kinetic(ens.positions[r * V:(r + 1) * V],
                               ens.velocities[r * V:(r + 1) * V]) for r in range(ens.replicas)]
    return ek0, k_rb


BASIN_TOLERANCE = 1e-9
"""E_P - E_min below -BASIN_TOLERANCE x max(E_min, disturbance energy) counts as having
left the relaxed minimum's basin (rounding of E_P is ~1e-16 of it)."""


def basin_record(pe_total: np.ndarray, ep: np.ndarray | None, minimum_energy: float,
                 disturbance: np.ndarray) -> dict:
    """min over t of E_P - E_min per replica (``ep`` (T, R), when the run wrote per-replica
    energies) and over the ensemble's thermo rows (``pe_total``), and whether the run went
    below its minimum, i.e. left the relaxed minimum's basin."""
    from ..analysis.energy import above_minimum

    R = len(disturbance)
    scale = BASIN_TOLERANCE * max(minimum_energy, float(np.min(disturbance)))
    # np.nanmin: a retired replica's rows after its retirement are NaN
    per = None if ep is None else np.nanmin(above_minimum(ep, minimum_energy), axis=0).tolist()
    total = float(np.min(above_minimum(pe_total, R * minimum_energy)))
    left = (min(per) < -scale) if per is not None else total < -R * scale
    return {"min_ep_above_minimum": per, "min_ep_above_minimum_total": total,
            "left_basin": bool(left)}


def initial_speeds(ensemble: Ensemble, width: float) -> dict:
    """The start's speed histogram on the bins of ``obs.speeds`` (bin floor(v/width), the
    last one everything above) and its sum of v^2."""
    sp = np.linalg.norm(np.asarray(ensemble.velocities, float), axis=1)
    counts = np.bincount(np.minimum(np.floor(sp / width), SPEED_BINS).astype(int),
                         minlength=SPEED_BINS + 1)
    return {"speed_width": width,
            "speeds_initial": {"counts": counts.tolist(), "sum_v2": float(np.sum(sp * sp))}}


def speed_bin_width(ensemble: Ensemble) -> float:
    """Bin width of the in-LAMMPS speed histograms: the 64 bins span 4 x the larger of the
    start's largest speed (x 1.5) and 3 x the Maxwell--Boltzmann v_p of its whole energy as
    kinetic (sqrt(2 <v^2>/3) x sqrt 2), so late and early speeds both fit; speeds above
    land in the overflow column."""
    v = np.linalg.norm(np.asarray(ensemble.velocities, float), axis=1)
    vp = np.sqrt(2.0 * np.mean(v * v) / 3.0) * np.sqrt(2.0)
    top = max(float(v.max()) * 1.5, 3.0 * vp)
    return top / SPEED_BINS if top > 0 else 1e-3


def disturbance_energies(ensemble: Ensemble, minimum_energy: float = 0.0,
                         k0: float | np.ndarray = 1.0, l0: float | np.ndarray = 1.0,
                         bond_types: np.ndarray | None = None) -> np.ndarray:
    """(R,) each replica's start energy above its relaxed minimum, k0 l0^2: kinetic
    energy plus spring energy minus ``minimum_energy``."""
    R = ensemble.replicas
    mol = np.asarray(ensemble.molecules) - 1
    ke = np.bincount(mol, 0.5 * np.sum(np.asarray(ensemble.velocities) ** 2, axis=1),
                     minlength=R)
    b = np.asarray(ensemble.bonds)
    t = np.zeros(len(b), int) if bond_types is None else np.asarray(bond_types) - 1
    k, r0 = np.atleast_1d(np.asarray(k0, float)), np.atleast_1d(np.asarray(l0, float))
    kb = k[t] if k.size > 1 else np.full(len(b), k[0])
    lb = r0[t] if r0.size > 1 else np.full(len(b), r0[0])
    dl = bond_strain(ensemble.positions, b, lb) * lb
    pe = np.bincount(mol[b[:, 0]], 0.5 * kb * dl * dl, minlength=R)
    return ke + pe - float(minimum_energy)
