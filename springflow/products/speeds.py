"""Product ``speeds`` (paper Fig. 5, Sec. III D): relaxation of the speed distribution
after uniform starts; :data:`GAUSSIAN` (``speeds_gaussian``, paper Appendix, Fig. 6) is
the same product on the Gaussian-speed starts."""

from __future__ import annotations

from dataclasses import replace
from functools import partial

import numpy as np

from .. import disturbances, layout
from ..records import net_spec, provenance
from .base import Product, need_scenes, prestress_comparison
from .page import label, prestress, table
from .tables.speeds import readings  # its table of readings

NAME = "speeds"
CATEGORY = "Dynamics"
CAPTION = ('Speed distributions and their relaxation to Maxwell-Boltzmann from uniform starts '
           '(paper Fig. 5).')
"""Its caption in the Snakemake report (``snakemake --report``)."""
DISTURBANCE = "uniform"
PAPER = {"v_p": "15.99 (10,0) and 15.96 (amorphous) at Gamma = 0.1, units not stated",
         "relaxation_time": "about 1 tau0"}
DEFINITION = ("speeds: histograms made inside LAMMPS (the speeds observable; 64 bins and "
              "an overflow) or, from a velocity dump, 60 bins on [0, 1.1 x the largest 99.9% "
              "quantile]. gof_time: the earliest frame time after which a chi-square test of the "
              "binned speeds against Maxwell-Boltzmann (v_p^2 = 2<v^2>/3 of that frame, no "
              "fit; bins merged to >= 5 expected) rejects at alpha = 0.05 in at most 5% of "
              "the frames; noise_floor_time: the first time delta_f is within 2 standard "
              "deviations of the median of its last quarter. "
              "f_t: histogram density of the speeds of all particles of all "
              "replicas at time t; f0 = A v^2 exp(-v^2/v_p^2) fitted (least squares) "
              "to the pooled last five frames; delta_f = int (f_t - f0)^2 dv / int "
              "f0^2 dv; relaxation_time: first time delta_f falls to floor + "
              "(delta_f(0) - floor)/e, floor the median delta_f of the last quarter; "
              "completion_time: first time delta_f - floor is at most 5% of delta_f(0) - "
              "floor (95% relaxed), also on histograms thinned to 1/2 and 1/4 of the "
              "speeds (completion_time_thinned)")


def inputs(config: dict, name: str = NAME) -> dict[str, list[str]]:
    return {"runs": layout.scene_runs(config, config[name]["scene"])}


def options(config: dict) -> dict:
    return {}


def speed_case(run, r: dict) -> dict:
    d = run["disturbance"]
    case = {"network": net_spec(run), "name": run["network"]["name"], "V": run["V"],
            "replicas": run["replicas"], "v_p": r["v_p"],
            "v_p_equipartition": r["v_p_equipartition"],
            "relaxation_time": r["relaxation_time"],
            "completion_time": r["completion_time"],
            "completion_time_thinned": r["completion_time_thinned"],
            "gof_time": r["gof_time"], "noise_floor_time": r["noise_floor_time"],
            "chi2_rejected_fraction_late": float(np.mean(
                np.asarray(r["chi2_p_values"])[np.asarray(r["times"]) >= r["times"][-1] / 2]
                < 0.05)),
            "disturbance_energy_per_particle": float(np.mean(run["disturbance_energy"]))
            / run["V"] if run.get("disturbance_energy") else None,
            "delta_f_initial": float(r["delta_f"][0]),
            "delta_f_final": float(r["delta_f"][-1]),
            "stress_free": run["stress_free"], "max_strain": run["max_strain"],
            "run": run.path}
    case.update(disturbances.fields(d))
    return case


def measure(records: dict, options: dict, name: str = NAME,
            disturbance: str = DISTURBANCE) -> dict:
    from ..analysis.speed_relaxation import relaxation_from_histograms, speed_relaxation

    runs = records["runs"]
    results = [(run, relaxation_from_histograms(*run.speed_histograms()) if run.has("speeds")
                else speed_relaxation(run.universe("velocities"))) for run in runs]
    cases = [speed_case(run, r) for run, r in results]
    match = disturbances.match(disturbance)
    return {"product": name, "cases": cases,
            "prestress": {v: prestress_comparison(cases, v, match)
                          for v in ("relaxation_time", "v_p")},
            "definition": DEFINITION, "paper": PAPER, "runs": provenance(runs),
            "_results": results, "_disturbance": disturbance}


def plot(result: dict):
    from ..plotting.speeds import plot_speeds

    return plot_speeds(result["_results"], result["_disturbance"])


REPLICA_ROWS = "cases"
"""The rows whose replica counts the report shows beside the statistical claims."""


def check(config: dict, name: str = NAME, disturbance: str = DISTURBANCE) -> None:
    if pc := config.get(name):
        need_scenes(config, f"{name}.scene", [pc["scene"]], [disturbance],
                    ("speeds", "velocities"))


def page(data: dict, name: str = NAME) -> list[str]:
    """Its section of the results page."""
    return [f"## Speed relaxation (`{name}`)", "", *table(
        ["network", "disturbance", "v_p (v0)", "v_p from <v^2> (v0)",
         "relaxation time (tau0)"],
        [[label(c["network"]),
          disturbances.describe(c),
          c["v_p"], c["v_p_equipartition"], c["relaxation_time"]]
         for c in data["cases"]]),
        *[ln for v in (data.get("prestress") or {}).values() for ln in prestress(v)]]


PRODUCT = Product(name=NAME, category=CATEGORY, caption=CAPTION, inputs=inputs,
                  options=options, measure=measure, plot=plot, readings=readings,
                  check=check, page=page, replica_rows=REPLICA_ROWS, paper=PAPER)
"""The product (:class:`springflow.products.base.Product`)."""

GAUSSIAN = replace(
    PRODUCT, name="speeds_gaussian",
    caption="Relaxation of the speed distribution from isotropic Gaussian-speed starts "
            "(paper Fig. 6).",
    inputs=partial(inputs, name="speeds_gaussian"),
    measure=partial(measure, name="speeds_gaussian", disturbance="gaussian"),
    check=partial(check, name="speeds_gaussian", disturbance="gaussian"),
    page=partial(page, name="speeds_gaussian"))
"""Product ``speeds_gaussian``: :data:`PRODUCT` after isotropic Gaussian-speed starts."""
