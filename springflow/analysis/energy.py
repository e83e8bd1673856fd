"""Energies: E_K/E_P, its late-time mean with block errors, bond strain, conservation."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def relative_energy_error(etotal: np.ndarray, minimum_energy: float | np.ndarray = 0.0) -> float:
    """max_t |E(t) - E(0)| / (E(0) - E_min) of a total-energy series.

    The error is measured against the energy *above the relaxed minimum*: a strained
    minimum stores E_min that no run can release while it stays in the minimum's basin,
    and dividing by E(0) with E_min in it would make the tolerance E_min/(E(0) - E_min)
    times too lax (1e6 times for an amorphous network at Gamma = 1e-6).

    Parameters
    ----------
    etotal : (T,) or (T, R) total energy, k0 l0^2 (per column, maximum over columns)
    minimum_energy : E_min of each column (or of the whole series), k0 l0^2

    NaN rows (a retired replica's, :mod:`springflow.dynamics.retirement`) are skipped.
    """
    E = np.asarray(etotal, float)
    above = E[0] - np.asarray(minimum_energy, float)
    return float(np.nanmax(np.abs(E - E[0]) / np.abs(above)))


def rigid_body_kinetic(positions: np.ndarray, velocities: np.ndarray,
                       masses: float | np.ndarray = 1.0) -> tuple[float, float]:
    """Kinetic energy of the centre-of-mass translation and of the rigid rotation.

    K_lin = |P|^2 / 2M and K_rot = L . I^-1 L / 2 about the centre of mass (k0 l0^2).
    Both are constants of a phantom network's NVE motion to the order that the inertia
    tensor I stays fixed (exactly for K_lin; to O(strain) for K_rot): the springs can
    never take this energy up.
    """
    x = np.asarray(positions, float)
    v = np.asarray(velocities, float)
    m = np.broadcast_to(np.asarray(masses, float), (len(x),))
    M = m.sum()
    P = (m[:, None] * v).sum(axis=0)
    r = x - (m[:, None] * x).sum(axis=0) / M
    L = np.sum(m[:, None] * np.cross(r, v - P / M), axis=0)
    inertia = np.einsum("i,ij,ik->jk", m, r, r)
    inertia = np.trace(inertia) * np.eye(3) - inertia
    omega = np.linalg.lstsq(inertia, L, rcond=None)[0]
    return float(P @ P / (2 * M)), float(0.5 * L @ omega)


PROTOCOLS = ("none", "linear", "linear+angular")
"""Momentum removal of a start: nothing (the paper's protocol), the centre-of-mass
velocity, or the centre-of-mass velocity and the rigid rotation."""


def protocol(remove_momentum) -> str:
    """The momentum-removal protocol named by a scene's ``remove_momentum``: a protocol
    name, or a boolean (false: ``none``; true: ``linear+angular``)."""
    if remove_momentum is True:
        return "linear+angular"
    if remove_momentum is False or remove_momentum is None:
        return "none"
    if remove_momentum not in PROTOCOLS:
        raise ValueError(f"remove_momentum must be one of {PROTOCOLS} or a boolean, got "
                         f"{remove_momentum!r}")
    return remove_momentum


def equipartition_prediction(V: int, protocol_name: str) -> float:
    """Ensemble-mean E_K/E_P of a harmonic network with six zero (rigid-body) modes.

    Every vibrational mode carries <K> = <U> late; the rigid-body kinetic energy K_rb keeps
    its initial value. A uniform start shares its energy evenly over the 3V velocity
    components, so K_rb holds 3/(3V) of it per rigid motion not removed:

    * ``none``: K_rb = 2 E0/V, E_K/E_P = 1 + 2 K_rb/(E0 - K_rb) = (V + 2)/(V - 2);
    * ``linear``: only the rotation, K_rb = E0'/(V - 1) of what is left: V/(V - 2)
      (the paper's value);
    * ``linear+angular``: K_rb = 0: exactly 1.
    """
    if protocol_name == "none":
        return (V + 2) / (V - 2)
    if protocol_name == "linear":
        return V / (V - 2)
    if protocol_name == "linear+angular":
        return 1.0
    raise ValueError(f"protocol must be one of {PROTOCOLS}, got {protocol_name!r}")


def rigid_body_prediction(k_rb: np.ndarray, e0: np.ndarray) -> tuple[np.ndarray, float]:
    """Harmonic E_K/E_P predicted from each replica's own rigid-body kinetic energy.

    Per replica 1 + 2 K_rb/(E0 - K_rb); pooled over replicas (the statistic
    <E_K>/<E_P> with sums over replicas) sum(K_rb + W/2) / sum(W/2), W = E0 - K_rb the
    vibrational energy.

    Parameters
    ----------
    k_rb : (R,) rigid-body kinetic energy of each replica's start (k0 l0^2)
    e0 : (R,) energy of each replica above its relaxed minimum (k0 l0^2)

    Returns
    -------
    (per-replica predictions (R,), pooled prediction)
    """
    k = np.asarray(k_rb, float)
    w = np.asarray(e0, float) - k
    return 1.0 + 2.0 * k / w, float(np.sum(k + w / 2) / np.sum(w / 2))


@dataclass(frozen=True)
class BlockMean:
    """Mean of a late-time observable with its statistical error.

    The window is cut into ``blocks`` blocks per replica; ``error`` is the standard error
    of the block values (blocks x replicas of them), each block value a ratio of means.
    """

    mean: float
    error: float
    blocks: int
    replicas: int
    t_start: float


def late_ratio(times: np.ndarray, ek: np.ndarray, ep: np.ndarray, t_start: float,
               blocks: int = 10, t_end: float | None = None) -> BlockMean:
    """Late-time <E_K>/<E_P> with block-average errors over time and replicas.

    Parameters
    ----------
    times : (T,) tau0; ek, ep : (T, R) per-replica kinetic and potential energy
    t_start : start of the late window, tau0; t_end : its end (default: the last sample)
    blocks : blocks per replica

    E_P here is what the caller passes: the products pass E_P - E_min (above the relaxed
    minimum), see :func:`above_minimum`.
    """
    t = np.asarray(times)
    sel = t >= t_start
    if t_end is not None:
        sel &= t <= t_end
    if np.count_nonzero(sel) < 2 * blocks:
        raise ValueError(f"late window t >= {t_start} holds {np.count_nonzero(sel)} samples, "
                         f"fewer than 2 x {blocks} blocks: lengthen the run or lower t_start")
    ek_l, ep_l = np.asarray(ek)[sel], np.asarray(ep)[sel]
    R = ek_l.shape[1]
    vals = []
    for chunk_k, chunk_p in zip(np.array_split(ek_l, blocks), np.array_split(ep_l, blocks),
                                strict=True):
        vals.extend(chunk_k.mean(axis=0) / chunk_p.mean(axis=0))
    vals = np.asarray(vals)
    return BlockMean(mean=float(ek_l.mean() / ep_l.mean()),
                     error=float(vals.std(ddof=1) / np.sqrt(len(vals))), blocks=blocks,
                     replicas=R, t_start=float(t_start))


def above_minimum(ep: np.ndarray, minimum_energy: float) -> np.ndarray:
    """E_P - E_min: the spring energy above the relaxed minimum (k0 l0^2).

    E_min is the energy stored in the relaxed network (zero for a stress-free one); a
    run that stays in its minimum's basin never goes below it, so a negative value
    means the run left the basin.
    """
    return np.asarray(ep, float) - float(minimum_energy)


def mean_squared_strain(ep: np.ndarray, n_bonds: int, k0: float = 1.0) -> np.ndarray:
    """<dl^2>/l0^2 from the spring energy E_P = (k0/2) sum dl^2 (exact for uniform k0, l0).

    Pass E_P - E_min to measure the strain the disturbance adds (to second order about
    a strained minimum) rather than the stored prestress."""
    return 2.0 * np.asarray(ep) / (k0 * n_bonds)
