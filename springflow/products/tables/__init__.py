"""Each product's table of readings: the numbers its claims are judged on, as data.

A product's ``readings(data, products)`` hook (its JSON, and every product's JSON of the
tree for the few readings that cross products) returns a list of rows, one per reading:
the observable, the network and the case (Gamma, family, protocol, ...), the statistic,
the value with its standard uncertainty and sample size, how it was measured in words,
whether it is the paper's setup or a sensitivity reading, whether it bounds the quantity
from below, and, for a reading judged against a prediction rather than the paper's value,
that reference. The report's claims are selectors into this table
(:class:`springflow.report.base.Select`), with no measuring code of their own; the
report publishes the whole table (``reproduction.json`` ``readings``).

The rows are computed from the product's JSON alone, so a tree's report is rebuilt from
its shipped product JSONs (:mod:`springflow.report.rebuild`), and a claim over a reading
an existing product holds needs no run.
"""

from __future__ import annotations

import math

ERRORS = (KeyError, IndexError, TypeError, ValueError, ZeroDivisionError)
"""What an older or partial product JSON raises where a table reads a key it lacks."""


def _finite(x) -> float | None:
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def row(observable: str, statistic: str, value, uncertainty=None, how: str = "", *,
        network: str | None = None, n: int | None = None, setup: str = "sensitivity",
        lower_bound: bool = False, reference: dict | None = None, unit: str | None = None,
        interval: list | None = None, **case) -> dict:
    """One reading of a product's table.

    Parameters
    ----------
    observable, statistic : str
        What is measured (``tau_c``) and how it is summarised (``mean_duration``).
    value, uncertainty : float or None
        The reading and its standard uncertainty, in the observable's unit (None: not
        finite, or no uncertainty: a count, a construction, one relaxed shape).
    how : str
        The definition in words, as the report prints it.
    network : str, optional
        The canonical network name the reading is about (None: several).
    n : int, optional
        The sample size behind the value (replicas, networks, runs).
    setup : {"paper", "sensitivity"}
        Whether the reading is the paper's setup (network, Gamma, statistic, protocol).
    lower_bound : bool
        The value bounds the quantity from below (censored at a window).
    reference : dict, optional
        ``{"value", "is", "tolerance": [kind, value]}`` for a reading judged against a
        prediction (:func:`reference`) rather than the claim's paper value and band.
    unit : str, optional
        The reading's unit where it is not its claim's.
    interval : [low, high], optional
        The reading's own 95% interval, where it is not the value +- 2 uncertainties (a
        percentile bootstrap at its Monte Carlo extent: :func:`bootstrap_reading`); the
        report judges it.
    **case
        The case keys (``gamma``, ``family``, ``remove_momentum``, ...).
    """
    return {"observable": observable, "statistic": statistic, "network": network,
            "case": case, "value": _finite(value), "uncertainty": _finite(uncertainty),
            "n": n, "how": how, "setup": setup, "lower_bound": bool(lower_bound),
            "reference": reference, "unit": unit,
            **({"interval": [float(x) for x in interval]} if interval else {})}


def bootstrap_reading(value, low, high, mc=None) -> tuple[float | None, list | None]:
    """(standard uncertainty, own 95% interval) of a reading whose interval is a 95%
    percentile bootstrap [``low``, ``high``]: the uncertainty a quarter of it, the interval
    at its Monte Carlo extent ``mc`` (the low end's lower and the high end's upper 95%
    bound, :func:`springflow.analysis.stats.mc_interval`), so that the resampling's own
    noise cannot decide a verdict, and widened to hold ``value`` where a biased bootstrap
    leaves it outside. (quarter, None) from a product that predates the extent: judged as
    the value +- 2 uncertainties, as it was; (None, None) without an interval."""
    if low is None or high is None or value is None:
        return None, None
    u = (high - low) / 4
    if not mc or mc[0] is None or mc[1] is None:
        return u, None
    return u, [min(mc[0], low, value), max(mc[1], high, value)]


def reference(value: float, what: str, kind: str, tolerance: float) -> dict:
    """A reading's own reference: the value it is judged against, what that value is (a
    prediction's name, or ``paper``), and its band (:class:`~springflow.report.base.Tolerance`
    kind and value)."""
    return {"value": float(value), "is": what, "tolerance": [kind, float(tolerance)]}


def collect(data: dict, products: dict, parts) -> list[dict]:
    """The rows of each function of ``parts`` (``f(data, products) -> rows``), each run on
    its own: one that fails on an older or partial JSON leaves an ``error`` row naming
    itself and the missing key, and the other parts still count."""
    out = []
    for f in parts:
        try:
            out += f(data, products)
        except ERRORS as exc:
            out.append(row("error", f.__name__, None,
                           how=f"not available ({type(exc).__name__}: {exc})"))
    return out


def table(products: dict) -> list[dict]:
    """Every product's rows, each with its product's name (``product``), in the order of
    :data:`springflow.products.PRODUCTS`."""
    from .. import PRODUCTS

    out = []
    for name, product in PRODUCTS.items():
        f = product.readings
        if f is None or name not in products:
            continue
        for r in f(products[name], products):
            out.append({"product": name, **r})
    return out
