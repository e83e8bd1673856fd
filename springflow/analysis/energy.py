"""Energies: E_K/E_P, its late-time mean with block errors, bond strain, conservation."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def relative_energy_error(etotal: np.ndarray) -> float:
    """max_t |E(t) - E(0)| / |E(0)| of a total-energy series (or (T, R) series, per column,
    maximum over columns)."""
    E = np.asarray(etotal, float)
    return float(np.max(np.abs(E - E[0]) / np.abs(E[0])))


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
               blocks: int = 10) -> BlockMean:
    """Late-time <E_K>/<E_P> with block-average errors over time and replicas.

    Parameters
    ----------
    times : (T,) tau0; ek, ep : (T, R) per-replica kinetic and potential energy
    t_start : start of the late window, tau0
    blocks : blocks per replica
    """
    t = np.asarray(times)
    sel = t >= t_start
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


def mean_squared_strain(ep: np.ndarray, n_bonds: int, k0: float = 1.0) -> np.ndarray:
    """<dl^2>/l0^2 from the spring energy E_P = (k0/2) sum dl^2 (exact for uniform k0, l0)."""
    return 2.0 * np.asarray(ep) / (k0 * n_bonds)
