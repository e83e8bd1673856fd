"""The work_precision product's readings: the energy error at the paper's timestep."""

from __future__ import annotations

from . import collect, row

PAPER_DT = 1e-4
"""The paper's timestep (tau0)."""


def energy_error(data: dict, products: dict) -> list[dict]:
    """The largest relative energy error of the runs at the paper's dt (a bound over
    them), and the error extrapolated as k dt^2 from the sweep's timesteps."""
    out = []
    rows = data.get("paper_dt") or []
    if rows:
        r = max(rows, key=lambda r: r["max_rel_energy_error"])
        out.append(row("energy_error", "measured_max", r["max_rel_energy_error"], None,
                       f"measured: {r['name']}, Gamma = {r['gamma']:g}, dt = {r['dt']:g}, "
                       f"{r['steps']} steps, max|E(t) - E0|/(E0 - E_min)", n=len(rows),
                       setup="paper", dt=r["dt"]))
    k = data["fit"]["error_over_dt2_median"]
    lo, hi = min(r["dt"] for r in data["rows"]), max(r["dt"] for r in data["rows"])
    out.append(row("energy_error", "extrapolated", k * PAPER_DT ** 2, None,
                   f"extrapolated: {k:.3g} dt^2 at dt = 1e-4, extrapolated from dt = "
                   f"{lo:g}-{hi:g} (slope {data['slope']:.3f})", dt=PAPER_DT))
    return out


def readings(data: dict, products: dict) -> list[dict]:
    """The work_precision product's table of readings (:mod:`springflow.products.tables`)."""
    return collect(data, products, (energy_error,))
