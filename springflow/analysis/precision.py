"""Work-precision: the exponent of the energy error against dt."""

from __future__ import annotations

import numpy as np

ROUND_OFF = 1e-12
"""Errors at or below this are round-off, left out of the fits."""


def fit_slope(rows: list[dict]) -> dict:
    """Least-squares exponent of error against dt over the runs that succeeded with an error
    above round-off (:data:`ROUND_OFF`)."""
    ok = [r for r in rows if r["outcome"] == "ok" and r["max_rel_energy_error"]
          and r["max_rel_energy_error"] > ROUND_OFF]
    if len(ok) < 2:
        return {"slope": None}
    x = np.log([r["dt"] for r in ok])
    y = np.log([r["max_rel_energy_error"] for r in ok])
    slope, intercept = np.polyfit(x, y, 1)
    coef = [r["max_rel_energy_error"] / r["dt"] ** 2 for r in ok]
    return {"slope": float(slope), "prefactor": float(np.exp(intercept)),
            "error_over_dt2_median": float(np.median(coef)), "points": len(ok)}
