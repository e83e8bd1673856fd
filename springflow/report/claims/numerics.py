"""Claims of the paper's Sec. II on the integrator: energy conservation at its dt."""

from __future__ import annotations

from ..bands import band
from ..base import Claim, paper, select

PRODUCT = "work_precision"
"""The product the claims of this section read."""


CLAIMS = [
    Claim("energy_conservation", "II", "at dt = 1e-4 the relative energy variation is ~1e-8 "
          "(1e-6 %)", paper_value=paper(PRODUCT, "energy_error_at_dt_1e-4"),
          unit="1 (relative)", tolerance=band("at the order"), product=PRODUCT,
          primary=(select("energy_error", "measured_max"),
                   select("energy_error", "extrapolated")),
          readings=(select("energy_error"),),
          words="at the order",
          quote=("Specifically, for the typical spring network system consisting of about "
                 "1000 particles, the relative variation of the total energy is at the order "
                 "$10^{-6}\\%$ during ten million simulation steps."),
          statistic="one run of about 1000 particles, 1e7 steps at dt = 1e-4",
          exact="the largest relative energy error of one run: a bound, not an estimate"),
]
