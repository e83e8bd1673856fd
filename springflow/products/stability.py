"""Product ``stability``: the stiff and extreme cases (stiff and heterogeneous springs,
tiny and huge Gamma, the smallest and a large network, prestressed starts), each a real
LAMMPS run of :func:`springflow.numerics.stability_cases`, and how each failure is caught."""

from __future__ import annotations

from .. import layout
from .base import Product
from .page import table

NAME = "stability"
CATEGORY = "Numerics"
CAPTION = ('Stiff and extreme cases: dt against the velocity-Verlet limit 2/omega_max, outcome '
           'and energy error.')
"""Its caption in the Snakemake report (``snakemake --report``)."""
PAPER: dict = {}


def inputs(config: dict) -> dict[str, list[str]]:
    return {"rows": [layout.STABILITY_ROWS]}


def options(config: dict) -> dict:
    return {}


def measure(records: dict, options: dict) -> dict:
    return {"product": NAME, "rows": [r for f in records["rows"] for r in f["rows"]]}


def plot(result: dict):
    from ..plotting.precision import plot_stability

    return plot_stability(result["rows"])


def page(data: dict) -> list[str]:
    """Its section of the results page."""
    return ["## Stiff and extreme cases (`stability`)", "", *table(
        ["case", "dt (tau0)", "dt limit (tau0)", "outcome", "energy error", "detected by",
         "advice"],
        [[r["case"], r["dt"], r["dt_limit"], r["outcome"], r["max_rel_energy_error"],
          str(r.get("detected_by", "")).split(":")[0], r.get("advice", "")]
         for r in data["rows"]])]


PRODUCT = Product(name=NAME, category=CATEGORY, caption=CAPTION, inputs=inputs,
                  options=options, measure=measure, plot=plot, page=page, paper=PAPER)
"""The product (:class:`springflow.products.base.Product`)."""
