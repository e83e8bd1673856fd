"""Collapse times: when each replica's R_g^2/R^2 first falls below a threshold.

Numpy alone: the sequential design's NVE jobs decide on these after every batch, and an
NVE job should not pay scipy's import for them.
"""

from __future__ import annotations

import numpy as np


def collapse_times(t: np.ndarray, rg2_over_R2: np.ndarray, threshold: float
                   ) -> tuple[np.ndarray, np.ndarray]:
    """tau_c per replica: the first time R_g^2/R^2 falls below ``threshold``.

    Parameters
    ----------
    t : (T,) tau0; rg2_over_R2 : (T, R)

    Returns
    -------
    times : (R,) collapse time, or the end of the window for a replica that did not collapse
    collapsed : (R,) bool; False marks a right-censored replica
    """
    y = np.asarray(rg2_over_R2)
    below = y < threshold
    collapsed = below.any(axis=0)
    first = np.argmax(below, axis=0)
    times = np.where(collapsed, np.asarray(t)[first], np.asarray(t)[-1])
    return times, collapsed
