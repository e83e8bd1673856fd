"""Product ``stability``: the stiff and extreme cases (stiff and heterogeneous springs,
tiny and huge Gamma, the smallest and a large network, prestressed starts), each a real
LAMMPS run of :func:`springflow.numerics.stability_cases`, and how each failure is caught."""

from __future__ import annotations

from .. import layout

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
