"""Claims of the paper's Sec. II on the integrator: energy conservation at its dt."""

from __future__ import annotations

from ..bands import band
from ..base import Claim, Reading, get, paper

PAPER_DT = 1e-4
"""The paper's timestep (tau0)."""

PRODUCT = "work_precision"
"""The product the claims of this section read."""


def _energy_measured_at_paper_dt(p, c):
    rows = get(p, PRODUCT).get("paper_dt") or []
    if not rows:
        return _energy_at_paper_dt(p, c)
    r = max(rows, key=lambda r: r["max_rel_energy_error"])
    return r["max_rel_energy_error"], None, (
        f"measured: {r['name']}, Gamma = {r['gamma']:g}, dt = {r['dt']:g}, {r['steps']} steps, "
        "max|E(t) - E0|/(E0 - E_min)")


def _energy_readings(p, c):
    m, u, how = _energy_at_paper_dt(p, c)
    return [Reading(f"extrapolated: {how}", m, u, c.paper_value, c.tolerance, c.unit)]


def _energy_at_paper_dt(p, c):
    wp = get(p, PRODUCT)
    k = wp["fit"]["error_over_dt2_median"]
    lo, hi = min(r["dt"] for r in wp["rows"]), max(r["dt"] for r in wp["rows"])
    return k * PAPER_DT ** 2, None, (f"{k:.3g} dt^2 at dt = 1e-4, extrapolated from dt = "
                                     f"{lo:g}-{hi:g} (slope {wp['slope']:.3f})")


CLAIMS = [
    Claim("energy_conservation", "II", "at dt = 1e-4 the relative energy variation is ~1e-8 "
          "(1e-6 %)", paper_value=paper(PRODUCT, "energy_error_at_dt_1e-4"),
          unit="1 (relative)", tolerance=band("at the order"), product=PRODUCT,
          measure=_energy_measured_at_paper_dt, readings=_energy_readings,
          words="at the order",
          quote=("Specifically, for the typical spring network system consisting of about "
                 "1000 particles, the relative variation of the total energy is at the order "
                 "$10^{-6}\\%$ during ten million simulation steps."),
          statistic="one run of about 1000 particles, 1e7 steps at dt = 1e-4",
          exact="the largest relative energy error of one run: a bound, not an estimate"),
]
