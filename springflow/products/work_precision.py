"""Product ``work_precision``: the energy error against dt and against LAMMPS run time."""

from __future__ import annotations

import numpy as np

from .. import layout, networks
from ..analysis.precision import fit_slope
from ..defaults import section
from ..records import net_spec
from .base import Product
from .page import fmt
from .tables.work_precision import readings  # its table of readings

NAME = "work_precision"
CATEGORY = "Numerics"
CAPTION = ('Maximum relative energy error max|E(t) - E0|/(E0 - E_min), E_min the energy '
           'stored in the relaxed minimum, against timestep (dt^2 reference) and against '
           'LAMMPS loop time; the runs at the paper\'s dt = 1e-4 measured directly.')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER = {"energy_error_at_dt_1e-4": 1e-8}
DEFINITION = ("max relative energy error over a fixed physical time against dt and against "
              "the LAMMPS loop time")


def inputs(config: dict) -> dict[str, list[str]]:
    wp = section("work_precision", config)
    names = networks.canonical_list(wp["networks"], config)
    scene = wp.get("paper_dt_scene")
    return {"rows": [layout.WORK_PRECISION_ROWS.format(network=n) for n in names],
            "paper_dt": layout.scene_runs(config, scene) if scene else []}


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
    paper_dt = [{"name": r["network"]["name"], "network": net_spec(r), "V": r["V"],
                 "gamma": r["disturbance"].get("gamma"), "dt": r["dt"], "steps": r["steps_run"],
                 "duration": r["duration"], "replicas": r["replicas"],
                 "max_rel_energy_error": r["max_rel_energy_error"],
                 "predicted_from_fit": (fit.get("error_over_dt2_median") or float("nan"))
                 * r["dt"] ** 2, "run": r.path} for r in records.get("paper_dt", [])]
    return {"product": NAME, "rows": rows, "slope": fit["slope"], "fit": fit,
            "paper_dt": paper_dt,
            "fit_per_network": per, "fit_per_case": per_case, "definition": DEFINITION,
            "runs": [f.path for f in records["rows"]]
            + [r.path for r in records.get("paper_dt", [])]}


def plot(result: dict):
    from ..plotting.precision import plot_work_precision

    return plot_work_precision(result["rows"], result["fit"])


def extra_networks(config: dict) -> list[str]:
    """The networks this product builds (beyond the scenes')."""
    return list((config.get("work_precision") or {}).get("networks", []))


def check(config: dict) -> None:
    from ..checks import check_thermo, resolve_all

    if config.get("work_precision"):
        wp = section("work_precision", config)
        resolve_all("work_precision.networks", extra_networks(config), config)
        check_thermo("work_precision", wp["thermo_every"], wp["duration"])


def page(data: dict) -> list[str]:
    """Its section of the results page."""
    fit = data["fit"]
    return ["## Error against timestep (`work_precision`)", "",
            f"Exponent of the energy error in dt: {fmt(fit['slope'])} (median over "
            f"networks and Gamma; range {fmt((fit.get('slope_range') or [None])[0])}–"
            f"{fmt((fit.get('slope_range') or [None, None])[-1])}); error / dt^2: "
            f"{fmt(fit.get('error_over_dt2_median'))}.", ""]


PRODUCT = Product(name=NAME, category=CATEGORY, caption=CAPTION, inputs=inputs,
                  options=options, measure=measure, plot=plot, readings=readings,
                  check=check, page=page, extra_networks=extra_networks, paper=PAPER)
"""The product (:class:`springflow.products.base.Product`)."""
