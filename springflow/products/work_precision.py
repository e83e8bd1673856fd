"""Product ``work_precision``: the energy error against dt and against LAMMPS run time."""

from __future__ import annotations

import numpy as np

from .. import layout, networks
from ..analysis.precision import fit_slope

NAME = "work_precision"
CATEGORY = "Numerics"
CAPTION = ('Maximum relative energy error against timestep (dt^2 reference) and against LAMMPS '
           'loop time. The error is relative to the total energy, which for an amorphous '
           '(strained) network includes the energy stored in its relaxed minimum: at Gamma = '
           '1e-6 that stored energy is far larger than the disturbance, so those curves lie '
           'orders of magnitude lower (measuring above the minimum is an open issue).')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER = {"energy_error_at_dt_1e-4": 1e-8}
DEFINITION = ("max relative energy error over a fixed physical time against dt and against "
              "the LAMMPS loop time")


def inputs(config: dict) -> dict[str, list[str]]:
    names = networks.canonical_list(config["work_precision"]["networks"], config)
    return {"rows": [layout.WORK_PRECISION_ROWS.format(network=n) for n in names]}


def options(config: dict) -> dict:
    return {}


def measure(records: dict, options: dict) -> dict:
    rows = [r for f in records["rows"] for r in f["rows"]]
    groups = {}
    for r in rows:
        groups.setdefault((r["name"], r["gamma"]), []).append(r)
    per_case = [{"name": n, "gamma": g, **fit_slope(rs)} for (n, g), rs in groups.items()]
    slopes = [c["slope"] for c in per_case if c.get("slope") is not None]
    fit = {**fit_slope(rows), "slope": float(np.median(slopes)) if slopes else None,
           "slope_range": [min(slopes), max(slopes)] if slopes else None,
           "slope_definition": "median over (network, Gamma) of the least-squares exponent "
                               "of error against dt"}
    per = {name: fit_slope([r for r in rows if r["name"] == name])
           for name in dict.fromkeys(r["name"] for r in rows)}
    return {"product": NAME, "rows": rows, "slope": fit["slope"], "fit": fit,
            "fit_per_network": per, "fit_per_case": per_case, "definition": DEFINITION,
            "runs": [f.path for f in records["rows"]]}


def plot(result: dict):
    from ..plotting.precision import plot_work_precision

    return plot_work_precision(result["rows"], result["fit"])
