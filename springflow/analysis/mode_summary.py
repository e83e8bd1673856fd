"""The normal-mode summary of a relaxed network the modes stage records: soft-mode counts,
lowest and largest frequencies, quartic crossovers and the breathing-like modes."""

from __future__ import annotations

import numpy as np

from ..defaults import DEFAULTS

RADIAL_OVERLAP_MAX_V = 800
"""Networks up to this size get every eigenpair (dense): the modes closest to a breathing
motion and the quartic coefficients from the eigenvectors."""


def modes_summary(positions: np.ndarray, bonds: np.ndarray, thresholds: list[float],
                  quartic_below: float = DEFAULTS["modes"]["quartic_below"],
                  dense_max_V: int = RADIAL_OVERLAP_MAX_V) -> dict:
    """The modes record of a relaxed network (positions l0, bonds (E, 2), unit springs).

    Every eigenvalue once (dense ``scipy.linalg.eigh`` of the sparse spring Hessian, with
    eigenvectors up to ``dense_max_V`` particles); frequencies in 1/tau0.
    """
    from .modes import (
        ZERO_MODE,
        breathing_rayleigh_omega,
        equipartition_ratio,
        hessian,
        normal_modes,
        radial_overlaps,
        soft_mode_counts,
        soft_modes_with_crossover,
    )

    x = np.asarray(positions, float)
    V, E = len(x), len(bonds)
    H = hessian(x, bonds)
    eig = None
    if V <= dense_max_V:  # every eigenpair, once, for all the uses below
        import scipy.linalg

        eig = scipy.linalg.eigh(H.toarray())
    m = normal_modes(x, bonds, soft_threshold=min(thresholds), H=H,
                     omega2=None if eig is None else eig[0])
    counts = soft_mode_counts(m.omega2, thresholds)
    return {"V": V, "E": E, "omega_max": m.omega_max,
            "dt_limit_verlet": 2.0 / m.omega_max,
            "lowest_nonzero_omegas": m.lowest_nonzero(5),
            "breathing_rayleigh_omega": breathing_rayleigh_omega(x, H),
            "soft_modes": counts,
            "predicted_ratio_soft": {t: equipartition_ratio(V, c) for t, c in counts.items()},
            "predicted_ratio_soft_protocol": "none (K_rb/W = 2/(V - 2))",
            "zero_modes": int(np.count_nonzero(m.omega2 < ZERO_MODE)) - 6,
            "zero_mode_threshold": ZERO_MODE,
            "quartic": soft_modes_with_crossover(x, bonds, H, m.omega2, quartic_below,
                                                 vectors=None if eig is None else eig[1]),
            "radial_overlap": radial_overlaps(x, H, eig=eig) if eig is not None else None,
            "predicted_ratio_paper": V / (V - 2),
            "omega2_histogram": np.histogram(np.log10(np.clip(m.omega2, 1e-16, None)),
                                             bins=np.arange(-16, 1.5, 0.5))[0].tolist(),
            "omega2": m.omega2.tolist(),
            "method": "dense scipy.linalg.eigvalsh of the sparse spring Hessian"}
